#pragma once
/// sin and cos of one angle together: the library's one kernel, used by the forward kinematics'
/// joint loop and by every dynamics algorithm (with glibc's sincos a call per joint is about half
/// of a 7-joint FK or joint-transform pass).
///
/// For double (and float, evaluated in double and rounded once): Cody–Waite reduction by π/2
/// with a three-part constant (the first two parts have 33 significant bits, so k·part is exact
/// for |k| < 2^20), the reduced argument carried as r + r_tail (the rounding of the second
/// subtraction recovered by Fast2Sum), Taylor polynomials on |r| ≤ π/4 to r^17 (sin) and r^18
/// (cos), whose truncation (< 1e-19) is far below an ulp, and the quadrant chosen by selects, so
/// that a loop over several angles vectorises. Within 2 ulp of the correctly rounded values
/// (tests/common/sincos_test.cpp).
///
/// |x| > 1e5 and non-finite x go to std::sin/std::cos (NaN and ±∞ give NaN, as there). Other
/// scalar types (ceres::Jet…) use their own sin and cos, found by argument-dependent lookup.
#include <cmath>
#include <type_traits>

namespace conga::detail {

/// The kernel for |x| ≤ 1e5 (callers check `sincos_in_range` first), without branches. V is
/// double, or a g++/clang generic vector of doubles (conga::Lanes): the same operations on every
/// element, so each element gets the bits of the double call.
template <class V>
inline void sincos_reduced(const V& x, V& s, V& c) {
  constexpr double two_over_pi = 0.6366197723675814;
  constexpr double pio2_1 = 1.5707963267341256;      // π/2, first 33 bits
  constexpr double pio2_2 = 6.077100506303966e-11;   // next 33 bits
  constexpr double pio2_3 = 2.0222662487959506e-21;  // the rest
  constexpr double round = 6755399441055744.0;       // 1.5·2^52: forces rounding to an integer
  const V k = (x * two_over_pi + round) - round;
  // r + r_tail = x − k π/2: x − k·p1 is exact, Fast2Sum recovers the rounding of − k·p2.
  const V t = x - k * pio2_1;
  const V kp2 = k * pio2_2;
  const V r = t - kp2;
  const V r_tail = ((t - r) - kp2) - k * pio2_3;
  // sin r = r (1 + z S(z)), cos r = 1 + z C(z), z = r², Taylor coefficients ∓1/n!, Horner in z.
  constexpr double sin_taylor[8] = {
      -1.0 / 6,        1.0 / 120,        -1.0 / 5040,          1.0 / 362880,
      -1.0 / 39916800, 1.0 / 6227020800, -1.0 / 1307674368000, 1.0 / 355687428096000};
  constexpr double cos_taylor[9] = {-1.0 / 2,
                                    1.0 / 24,
                                    -1.0 / 720,
                                    1.0 / 40320,
                                    -1.0 / 3628800,
                                    1.0 / 479001600,
                                    -1.0 / 87178291200,
                                    1.0 / 20922789888000,
                                    -1.0 / 6402373705728000};
  const V z = r * r;
  V ps = V{} + sin_taylor[7];  // V{} + c: c in every element (folded, exact)
  for (int i = 6; i >= 0; --i) ps = sin_taylor[i] + z * ps;
  V pc = V{} + cos_taylor[8];
  for (int i = 7; i >= 0; --i) pc = cos_taylor[i] + z * pc;
  const V sr = r + r * z * ps;
  const V cr = 1.0 + z * pc;
  // sin(r + δ) ≈ sin r + δ cos r, cos(r + δ) ≈ cos r − δ sin r for |δ| ≲ 1e-16.
  const V sin_r = sr + r_tail * cr;
  const V cos_r = cr - r_tail * sr;
  // Quadrant j = k − 4·round(k/4) in {−2, −1, 0, 1, 2}, without an integer conversion:
  // j = 0: (s, c); ±1: (±c, ∓s); ±2: (−s, −c).
  // | rather than ||: the same for bools, element by element for vectors (then `odd` is a mask
  // and ?: a blend).
  const V j = k - 4.0 * ((k * 0.25 + round) - round);
  const auto odd = (j == 1.0) | (j == -1.0);
  const V sign_s = ((j == 0.0) | (j == 1.0)) ? 1.0 : -1.0;
  const V sign_c = ((j == 0.0) | (j == -1.0)) ? 1.0 : -1.0;
  s = sign_s * (odd ? cos_r : sin_r);
  c = sign_c * (odd ? sin_r : cos_r);
}

/// Whether `sincos_reduced` applies (false for |x| > 1e5 and for NaN/±∞).
inline bool sincos_in_range(double x) {
  return std::abs(x) <= 1e5;
}

/// sin(x) and cos(x); T is taken from the outputs, so sincos(INFINITY, s, c) with double s, c
/// evaluates in double.
template <class T>
inline void sincos(const std::type_identity_t<T>& x, T& s, T& c) {
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, float>) {
    const double xd = static_cast<double>(x);
    double sd, cd;
    if (sincos_in_range(xd)) {
      sincos_reduced(xd, sd, cd);
    } else {
      sd = std::sin(xd);
      cd = std::cos(xd);
    }
    s = static_cast<T>(sd);
    c = static_cast<T>(cd);
  } else if constexpr (requires { sincos_lanes(x, s, c); }) {
    sincos_lanes(x, s, c);  // conga::Lanes: the kernel above in every lane at once
  } else {
    using std::cos;
    using std::sin;
    s = sin(x);
    c = cos(x);
  }
}

/// s[i], c[i] = sin, cos of (scale · q(i)) for i < n: one pass of the kernel over all angles
/// (vectorisable), then the rare out-of-range angles redone by the library.
template <class T, class Q>
inline void sincos_all(const Q& q, int n, T scale, T* s, T* c) {
  if constexpr (std::is_same_v<T, double>) {
    for (int i = 0; i < n; ++i) sincos_reduced(scale * q(i), s[i], c[i]);
    for (int i = 0; i < n; ++i)
      if (!sincos_in_range(scale * q(i))) {
        s[i] = std::sin(scale * q(i));
        c[i] = std::cos(scale * q(i));
      }
  } else {
    for (int i = 0; i < n; ++i) sincos<T>(T(scale * q(i)), s[i], c[i]);
  }
}

}  // namespace conga::detail
