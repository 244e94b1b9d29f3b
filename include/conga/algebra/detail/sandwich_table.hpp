#pragma once
/// Compile-time table of the sandwich Y = ⟨V X Ṽ⟩_Out as one fused quadratic form.
///
/// The sandwich is linear in X and quadratic in V: with storage indices i, l (V), j (X), k (Y),
///   y_k = Σ_j x_j A_kj,   A_kj = Σ_{i ≤ l} c_kjil v_i v_l,
/// where c_kjil = [e_i e_j ẽ_l]_k + [e_l e_j ẽ_i]_k for i < l and [e_i e_j ẽ_i]_k for i = l.
/// This is the same polynomial as the two-product evaluation (V X) Ṽ, so the result is equal up to
/// rounding for every V, unit or not. Evaluated in three unrolled stages:
///   1. the products q_p = v_i v_l of the pairs that occur (at most 36 for a motor),
///   2. the entries A_e = Σ c q_p of the matrix of the map X ↦ Y (for a motor and a point: the
///      3 × 3 rotation, the translation column, |R|² on e0 and e∞, ...),
///   3. y_k = Σ_j A_kj x_j.
/// Stage 3 alone applies one versor to many operands of the same type (SandwichMap).
#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>

#include "conga/algebra/basis.hpp"

/// The matrix and apply stages are forced inline: where one unit calls them from two places (an
/// apply() and a SandwichMap of the same types), g++ kept them out of line, and the operands and
/// the matrix went through memory — the point's sandwich took twice as long (docs/benchmarks.md).
#if defined(__GNUC__) || defined(__clang__)
#define CONGA_SANDWICH_INLINE [[gnu::always_inline]] inline
#else
#define CONGA_SANDWICH_INLINE inline
#endif

namespace conga::detail {

struct SandwichPair {
  int i, l;  ///< storage indices in V
};
struct SandwichEntryTerm {
  int e, p;  ///< entry index, pair index
  double coef;
  bool first;  ///< first term of entry e: assign
};
struct SandwichApplyTerm {
  int k, j, e;  ///< output storage index, operand storage index, entry index
  bool first;   ///< first term of output k: assign
};

struct SandwichCounts {
  int pairs = 0, entry_terms = 0, entries = 0;
  unsigned long long pair_used = 0;  ///< bit i·8 + l: the pair (i, l) occurs
};

template <Mask V, Mask X, Mask Out>
struct SandwichTable {
  static constexpr int nv = mask_size(V), nx = mask_size(X), ny = mask_size(Out);

  /// c_kjil for storage indices, i ≤ l; computed once per instantiation.
  struct Coefficients {
    // [k][j][pair], pair (i ≤ l) in triangular order; apply() uses this table only for V within
    // the motor blades (nv ≤ 8).
    static constexpr int np = nv * (nv + 1) / 2;
    std::array<double, static_cast<std::size_t>(ny* nx* np)> c{};
    static constexpr int pair_of(int i, int l) { return i * nv - i * (i - 1) / 2 + (l - i); }
    constexpr double& at(int k, int j, int i, int l) {
      return c[static_cast<std::size_t>((k * nx + j) * np + pair_of(i, l))];
    }
    constexpr double at(int k, int j, int i, int l) const {
      return c[static_cast<std::size_t>((k * nx + j) * np + pair_of(i, l))];
    }
  };
  static constexpr int blade_of(Mask m, int n) {
    for (int b = 0; b < 32; ++b)
      if (contains(m, b) && n-- == 0) return b;
    return -1;
  }
  static constexpr Coefficients make_coefficients() {
    // e_i e_j once per pair, and (mid blade) ẽ_l once per mid blade and l: as many basis products
    // as the two-product tables need, distributed over the output blades.
    TermList right[32][8] = {};
    bool right_done[32] = {};
    Coefficients t;
    for (int i = 0; i < nv; ++i)
      for (int j = 0; j < nx; ++j) {
        const TermList ij = basis_product(blade_of(V, i), blade_of(X, j));
        for (int r = 0; r < ij.size; ++r) {
          const int mid = static_cast<int>(ij.bits[r]);
          if (!right_done[mid]) {
            for (int l = 0; l < nv; ++l) {
              const int bl = blade_of(V, l), gl = grade_of(bl);
              const double reverse_sign = ((gl * (gl - 1) / 2) % 2) ? -1.0 : 1.0;
              right[mid][l] = basis_product(mid, bl);
              for (int s = 0; s < right[mid][l].size; ++s) right[mid][l].coef[s] *= reverse_sign;
            }
            right_done[mid] = true;
          }
          for (int l = 0; l < nv; ++l) {
            const TermList& ijl = right[mid][l];
            for (int s = 0; s < ijl.size; ++s) {
              const int bk = static_cast<int>(ijl.bits[s]);
              if (!contains(Out, bk)) continue;
              // v_i v_l and v_l v_i are the same pair: store it under (min, max).
              t.at(storage_index(Out, bk), j, std::min(i, l), std::max(i, l)) +=
                  ij.coef[r] * ijl.coef[s];
            }
          }
        }
      }
    return t;
  }
  static constexpr Coefficients coefficients = make_coefficients();

  static constexpr SandwichCounts make_counts() {
    SandwichCounts n;
    for (int k = 0; k < ny; ++k)
      for (int j = 0; j < nx; ++j) {
        bool entry = false;
        for (int i = 0; i < nv; ++i)
          for (int l = i; l < nv; ++l)
            if (coefficients.at(k, j, i, l) != 0.0) {
              ++n.entry_terms;
              entry = true;
              n.pair_used |= 1ull << (i * 8 + l);
            }
        if (entry) ++n.entries;
      }
    for (int b = 0; b < 64; ++b)
      if ((n.pair_used >> b) & 1ull) ++n.pairs;
    return n;
  }
  static constexpr SandwichCounts counts = make_counts();

  struct Tables {
    std::array<SandwichPair, static_cast<std::size_t>(counts.pairs)> pairs{};
    std::array<SandwichEntryTerm, static_cast<std::size_t>(counts.entry_terms)> entry_terms{};
    std::array<SandwichApplyTerm, static_cast<std::size_t>(counts.entries)> apply_terms{};
  };
  static constexpr Tables make_tables() {
    Tables t;
    int pair_index[8][8] = {};
    int np = 0;
    for (int i = 0; i < nv; ++i)
      for (int l = i; l < nv; ++l)
        if ((counts.pair_used >> (i * 8 + l)) & 1ull) {
          pair_index[i][l] = np;
          t.pairs[static_cast<std::size_t>(np++)] = {i, l};
        }
    int ne = 0, nt = 0;
    for (int k = 0; k < ny; ++k) {
      bool k_written = false;
      for (int j = 0; j < nx; ++j) {
        bool first = true;
        for (int i = 0; i < nv; ++i)
          for (int l = i; l < nv; ++l) {
            const double c = coefficients.at(k, j, i, l);
            if (c == 0.0) continue;
            t.entry_terms[static_cast<std::size_t>(nt++)] = {ne, pair_index[i][l], c, first};
            first = false;
          }
        if (!first) {
          t.apply_terms[static_cast<std::size_t>(ne)] = {k, j, ne, !k_written};
          k_written = true;
          ++ne;
        }
      }
    }
    return t;
  }
  static constexpr Tables tables = make_tables();

  // ---- stage 1: q_p = v_i v_l ----
  template <class T, std::size_t... P>
  static constexpr void pair_products(const T* v, T* q, std::index_sequence<P...>) {
    ((q[P] = v[tables.pairs[P].i] * v[tables.pairs[P].l]), ...);
  }
  // ---- stage 2: A_e = Σ c q_p ----
  template <std::size_t Offset, class T, std::size_t... I>
  static constexpr void entries(const T* q, T* a, std::index_sequence<I...>) {
    constexpr auto& t = tables.entry_terms;
    ((t[Offset + I].first
          ? void(a[t[Offset + I].e] = scaled(t[Offset + I].coef, q[t[Offset + I].p]))
          : void(a[t[Offset + I].e] += scaled(t[Offset + I].coef, q[t[Offset + I].p]))),
     ...);
  }
  // ---- stage 3: y_k = Σ_j A_kj x_j ----
  template <std::size_t Offset, class T, std::size_t... I>
  static constexpr void apply_entries(const T* a, const T* x, T* y, std::index_sequence<I...>) {
    constexpr auto& t = tables.apply_terms;
    ((t[Offset + I].first ? void(y[t[Offset + I].k] = a[t[Offset + I].e] * x[t[Offset + I].j])
                          : void(y[t[Offset + I].k] += a[t[Offset + I].e] * x[t[Offset + I].j])),
     ...);
  }
  // Folds of at most `chunk` terms each: clang limits the nesting of one fold expression to 256
  // (-fbracket-depth), and a 16-blade operand has a few thousand entry terms.
  static constexpr std::size_t chunk = 128;
  static constexpr std::size_t entry_term_count = static_cast<std::size_t>(counts.entry_terms);
  template <class T, std::size_t... C>
  static constexpr void entry_chunks(const T* q, T* a, std::index_sequence<C...>) {
    (entries<C * chunk>(q, a,
                        std::make_index_sequence<std::min(chunk, entry_term_count - C * chunk)>{}),
     ...);
  }
  template <class T, std::size_t... C>
  static constexpr void apply_chunks(const T* a, const T* x, T* y, std::index_sequence<C...>) {
    (apply_entries<C * chunk>(a, x, y,
                              std::make_index_sequence<std::min(chunk, entry_count - C * chunk)>{}),
     ...);
  }

  static constexpr std::size_t entry_count = static_cast<std::size_t>(counts.entries);

  /// The entries of the matrix of X ↦ ⟨V X Ṽ⟩_Out (sparse, in table order).
  template <class T>
  CONGA_SANDWICH_INLINE static constexpr void matrix(const T* v, T* a) {
    std::array<T, static_cast<std::size_t>(counts.pairs)> q{};
    pair_products(v, q.data(), std::make_index_sequence<static_cast<std::size_t>(counts.pairs)>{});
    entry_chunks(q.data(), a, std::make_index_sequence<(entry_term_count + chunk - 1) / chunk>{});
  }
  /// y = A x. Outputs no term reaches are left as they are (callers zero-initialise).
  template <class T>
  CONGA_SANDWICH_INLINE static constexpr void apply(const T* a, const T* x, T* y) {
    apply_chunks(a, x, y, std::make_index_sequence<(entry_count + chunk - 1) / chunk>{});
  }

  template <class T>
  static constexpr T scaled(double c, const T& x) {
    if (c == 1.0) return x;
    if (c == -1.0) return -x;
    if (c == 2.0) return x + x;
    if (c == -2.0) return -(x + x);
    return x * static_cast<T>(c);
  }
};

}  // namespace conga::detail
