#pragma once
/// Lanes<W>: W doubles computed side by side, one per independent input, with the arithmetic of
/// a scalar. Code written for a scalar type T (the algebra's products, Chain's forward kinematics
/// and Jacobians) instantiated with T = Lanes<4> evaluates four configurations at once in
/// structure-of-arrays form: each operation is a fixed-length loop over the lanes, which the
/// compiler turns into SIMD instructions (one AVX2 instruction for W = 4, two SSE2 ones
/// otherwise). Lane k computes exactly what the scalar code computes for input k, operation for
/// operation, so without FMA contraction its bits are the scalar call's.
///
/// Only what the kinematics needs is defined: + − × ÷, sqrt, sin, cos, and, for the checks a
/// chain makes when it is built (where every lane holds the same constant), comparisons that
/// hold when they hold in every lane and `detail::value_of` reading lane 0.
#include <cmath>

#include <Eigen/Core>

#include "conga/common/detail/sincos.hpp"

/// CONGA_LANES_INLINE: every pack operation is forced inline, so that a pack never crosses a
/// call (and its lanes stay in one SIMD register).
#if defined(__GNUC__) || defined(__clang__)
#define CONGA_LANES_INLINE [[gnu::always_inline]] inline
#else
#define CONGA_LANES_INLINE inline
#endif

namespace conga {

/// The pack width that fills the build's widest SIMD register with doubles: 8 with AVX-512, 4
/// with AVX (AVX2), 2 otherwise (SSE2, NEON, or no vectors at all). Any width gives the same
/// results; a pack wider than the registers is a poor choice, not a wrong one (g++ splits its
/// generic vector operations through memory: Lanes<8> with AVX2 only, or Lanes<4> with SSE2
/// only, measured 2–3× slower per configuration than the native width), and a narrower one
/// leaves half of each instruction idle (Lanes<4> under AVX-512: 1.8× slower than Lanes<8>,
/// docs/benchmarks.md).
#if defined(__AVX512F__)
inline constexpr int native_lanes = 8;
#elif defined(__AVX__)
inline constexpr int native_lanes = 4;
#else
inline constexpr int native_lanes = 2;
#endif

namespace detail {
#if defined(__GNUC__) || defined(__clang__)
// The generic vector of W doubles, named at namespace scope: g++ drops the vector attribute of a
// typedef that depends on a template parameter when it deduces a template argument from it.
typedef double lanes_vector2 __attribute__((vector_size(16)));
typedef double lanes_vector4 __attribute__((vector_size(32)));
typedef double lanes_vector8 __attribute__((vector_size(64)));
template <int W>
struct LanesVector {};
template <>
struct LanesVector<2> {
  using type = lanes_vector2;
};
template <>
struct LanesVector<4> {
  using type = lanes_vector4;
};
template <>
struct LanesVector<8> {
  using type = lanes_vector8;
};
#endif
}  // namespace detail

template <int W>
struct Lanes {
  static_assert(W > 0, "at least one lane");
  static constexpr int lanes = W;

  /// A double's alignment only: Eigen aligns its fixed-size arrays by its own rule, which an
  /// over-aligned scalar would contradict (clang rejects it); unaligned vector loads of packs
  /// cost the same as aligned ones on the CPUs that have AVX2.
  double v[W];

  Lanes() = default;
  /// Every lane set to x (constants of a chain, literals such as T(0.5) in templated code).
  CONGA_LANES_INLINE Lanes(double x) {  // NOLINT: implicit, as a scalar literal is
    for (int k = 0; k < W; ++k) v[k] = x;
  }

  CONGA_LANES_INLINE double& operator[](int k) { return v[k]; }
  CONGA_LANES_INLINE const double& operator[](int k) const { return v[k]; }

#if defined(__GNUC__) || defined(__clang__)
  // The arithmetic through the compilers' generic vectors (one SIMD instruction per operation,
  // or two at half the width), loaded from and stored to the plain array: a pack stays a struct
  // of doubles, so no function signature carries a vector type and the calling convention does
  // not depend on the instruction set a translation unit is compiled for.
  using Vector = typename detail::LanesVector<W>::type;  // W = 2, 4 or 8
  static_assert(sizeof(Vector) == 8 * W, "a generic vector of W doubles");
#define CONGA_LANES_ASSIGN(op)                                                  \
  CONGA_LANES_INLINE Lanes& operator op##=(const Lanes& other) {                \
    Vector a, b;                                                                \
    __builtin_memcpy(&a, v, sizeof a);                                          \
    __builtin_memcpy(&b, other.v, sizeof b);                                    \
    a op## = b;                                                                 \
    __builtin_memcpy(v, &a, sizeof a);                                          \
    return *this;                                                               \
  }                                                                             \
  CONGA_LANES_INLINE friend Lanes operator op(const Lanes& a, const Lanes& b) { \
    Lanes out = a;                                                              \
    out op## = b;                                                               \
    return out;                                                                 \
  }
#else
#define CONGA_LANES_ASSIGN(op)                                                  \
  CONGA_LANES_INLINE Lanes& operator op##=(const Lanes& other) {                \
    for (int k = 0; k < W; ++k) v[k] op## = other.v[k];                         \
    return *this;                                                               \
  }                                                                             \
  CONGA_LANES_INLINE friend Lanes operator op(const Lanes& a, const Lanes& b) { \
    Lanes out = a;                                                              \
    out op## = b;                                                               \
    return out;                                                                 \
  }
#endif
  CONGA_LANES_ASSIGN(+)
  CONGA_LANES_ASSIGN(-)
  CONGA_LANES_ASSIGN(*)
  CONGA_LANES_ASSIGN(/)
#undef CONGA_LANES_ASSIGN

  CONGA_LANES_INLINE friend Lanes operator-(const Lanes& a) {
    Lanes out;
    for (int k = 0; k < W; ++k) out.v[k] = -a.v[k];
    return out;
  }
  CONGA_LANES_INLINE friend Lanes operator+(const Lanes& a) {
    return a;
  }

  /// True when every lane compares so (construction-time checks on broadcast constants).
  friend bool operator==(const Lanes& a, const Lanes& b) {
    for (int k = 0; k < W; ++k)
      if (!(a.v[k] == b.v[k])) return false;
    return true;
  }
  friend bool operator!=(const Lanes& a, const Lanes& b) {
    return !(a == b);
  }

  CONGA_LANES_INLINE friend Lanes sqrt(const Lanes& a) {
    Lanes out;
    for (int k = 0; k < W; ++k) out.v[k] = std::sqrt(a.v[k]);
    return out;
  }
  friend Lanes abs(const Lanes& a) {
    Lanes out;
    for (int k = 0; k < W; ++k) out.v[k] = std::abs(a.v[k]);
    return out;
  }
  /// The library's sin/cos kernel lane by lane (detail::sincos: the same bits as for a double).
  /// sin and cos of the same argument share their range reduction once inlined.
  CONGA_LANES_INLINE friend Lanes sin(const Lanes& a) {
    Lanes s, c;
    sincos_lanes(a, s, c);
    return s;
  }
  CONGA_LANES_INLINE friend Lanes cos(const Lanes& a) {
    Lanes s, c;
    sincos_lanes(a, s, c);
    return c;
  }
  /// sin and cos of every lane: the branch-free kernel over all lanes first (a vector loop),
  /// then the rare lanes outside its range (|x| > 1e5, NaN, ±∞) redone by the library.
  CONGA_LANES_INLINE friend void sincos_lanes(const Lanes& x, Lanes& s, Lanes& c) {
#if defined(__GNUC__) || defined(__clang__)
    Vector xv, sv, cv;
    __builtin_memcpy(&xv, x.v, sizeof xv);
    detail::sincos_reduced(xv, sv, cv);
    __builtin_memcpy(s.v, &sv, sizeof sv);
    __builtin_memcpy(c.v, &cv, sizeof cv);
    // The range test of all lanes as one vector comparison and one branch (false for NaN, as
    // sincos_in_range): lane by lane it was a compare and a branch per lane, which in a batch
    // (throughput-bound, unlike the single call) measured about 5 % of FK + Jacobian.
    const auto in_range = (xv <= 1e5) & (xv >= -1e5);
    long long all_in_range = -1;
    for (int k = 0; k < W; ++k) all_in_range &= in_range[k];
    if (all_in_range != 0) return;
#else
    for (int k = 0; k < W; ++k) detail::sincos_reduced(x.v[k], s.v[k], c.v[k]);
#endif
    for (int k = 0; k < W; ++k)
      if (!detail::sincos_in_range(x.v[k])) {
        s.v[k] = std::sin(x.v[k]);
        c.v[k] = std::cos(x.v[k]);
      }
  }
};

}  // namespace conga

namespace Eigen {

/// Lanes<W> as an Eigen scalar (matrices of packs: the Jacobians of a batch), after the pattern
/// of ceres::Jet's traits.
template <int W>
struct NumTraits<conga::Lanes<W>> : NumTraits<double> {
  using Real = conga::Lanes<W>;
  using NonInteger = conga::Lanes<W>;
  using Nested = conga::Lanes<W>;
  using Literal = conga::Lanes<W>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 0,
    ReadCost = W,
    AddCost = W,
    MulCost = W
  };
  static Real epsilon() { return Real(NumTraits<double>::epsilon()); }
  static Real dummy_precision() { return Real(NumTraits<double>::dummy_precision()); }
  static Real highest() { return Real(NumTraits<double>::highest()); }
  static Real lowest() { return Real(NumTraits<double>::lowest()); }
  static int digits10() { return NumTraits<double>::digits10(); }
};

}  // namespace Eigen
