#pragma once
/// Compile-time tables of the products between two sparse multivector types.
///
/// For a product kind and the blade masks of both operands, `ProductTable` lists every non-zero
/// term (i, j, k, coefficient): out[k] += coefficient · a[i] · b[j], with i, j, k storage indices.
/// Only the output blades that the caller asks for are listed, and the table says which operand
/// blades those terms read, so that sub-expressions are evaluated only where they are needed.
/// `run` unrolls the table with a fold expression: no loop, no branch, no table load at run time.
#include <algorithm>
#include <array>
#include <utility>

#include "conga/algebra/basis.hpp"

namespace conga {

enum class ProductKind {
  geometric,
  outer,              ///< grade r+s part of a_r b_s
  left_contraction,   ///< grade s−r part (zero when r > s); `inner` in conga
  right_contraction,  ///< grade r−s part (zero when s > r)
  scalar,             ///< grade 0 part
  commutator,         ///< ½(ab − ba)
};

namespace detail {

constexpr TermList pair_product(ProductKind kind, int i, int j) {
  if (kind == ProductKind::commutator) {
    const TermList ab = basis_product(i, j), ba = basis_product(j, i);
    TermList diff, out;
    for (int r = 0; r < ab.size; ++r) diff.add(ab.bits[r], 0.5 * ab.coef[r]);
    for (int r = 0; r < ba.size; ++r) diff.add(ba.bits[r], -0.5 * ba.coef[r]);
    for (int r = 0; r < diff.size; ++r)
      if (diff.coef[r] != 0.0) out.add(diff.bits[r], diff.coef[r]);
    return out;
  }
  const TermList ab = basis_product(i, j);
  const int gi = grade_of(i), gj = grade_of(j);
  int wanted = -1;
  switch (kind) {
    case ProductKind::geometric:
      return ab;
    case ProductKind::outer:
      wanted = gi + gj;
      break;
    case ProductKind::left_contraction:
      wanted = gj - gi;
      break;
    case ProductKind::right_contraction:
      wanted = gi - gj;
      break;
    case ProductKind::scalar:
      wanted = 0;
      break;
    case ProductKind::commutator:
      break;
  }
  TermList out;
  for (int r = 0; r < ab.size; ++r)
    if (grade_of(static_cast<int>(ab.bits[r])) == wanted) out.add(ab.bits[r], ab.coef[r]);
  return out;
}

/// Structural result mask of a product: every blade some pair of operand blades reaches.
constexpr Mask product_mask(ProductKind kind, Mask a, Mask b) {
  Mask out{};
  for (int i = 0; i < 32; ++i) {
    if (!contains(a, i)) continue;
    for (int j = 0; j < 32; ++j) {
      if (!contains(b, j)) continue;
      const TermList t = pair_product(kind, i, j);
      for (int r = 0; r < t.size; ++r) out |= bit(static_cast<int>(t.bits[r]));
    }
  }
  return out;
}

struct ProductTerm {
  int i, j, k;
  double coef;
  bool first;  ///< first term that writes out[k]: assign instead of accumulate
};

struct UsedBlades {
  Mask a{}, b{};
  int count = 0;
};

constexpr UsedBlades used_blades(ProductKind kind, Mask a, Mask b, Mask out) {
  UsedBlades u;
  for (int i = 0; i < 32; ++i) {
    if (!contains(a, i)) continue;
    for (int j = 0; j < 32; ++j) {
      if (!contains(b, j)) continue;
      const TermList t = pair_product(kind, i, j);
      for (int r = 0; r < t.size; ++r)
        if (contains(out, static_cast<int>(t.bits[r]))) {
          u.a |= bit(i);
          u.b |= bit(j);
          ++u.count;
        }
    }
  }
  return u;
}

template <ProductKind Kind, Mask A, Mask B, Mask Out>
struct ProductTable {
  static constexpr UsedBlades used = used_blades(Kind, A, B, Out);
  static constexpr Mask used_a = used.a;
  static constexpr Mask used_b = used.b;

  static constexpr std::array<ProductTerm, static_cast<std::size_t>(used.count)> make() {
    std::array<ProductTerm, static_cast<std::size_t>(used.count)> terms{};
    Mask written{};
    int n = 0;
    for (int i = 0; i < 32; ++i) {
      if (!contains(A, i)) continue;
      for (int j = 0; j < 32; ++j) {
        if (!contains(B, j)) continue;
        const TermList t = pair_product(Kind, i, j);
        for (int r = 0; r < t.size; ++r) {
          const int k = static_cast<int>(t.bits[r]);
          if (!contains(Out, k)) continue;
          terms[static_cast<std::size_t>(n++)] = {storage_index(used_a, i),
                                                  storage_index(used_b, j), storage_index(Out, k),
                                                  t.coef[r], !contains(written, k)};
          written |= bit(k);
        }
      }
    }
    return terms;
  }
  static constexpr auto terms = make();
  // The terms run in table order (a blade's first term assigns, the others accumulate), as comma
  // folds of at most `chunk` terms each: a full 32 × 32 product has 1024 terms, and clang limits
  // the nesting of one fold expression to 256 (-fbracket-depth), g++ does not.
  static constexpr std::size_t chunk = 128;
  template <std::size_t Offset, class T, std::size_t... I>
  static constexpr void run_chunk([[maybe_unused]] const T* a,
                                  [[maybe_unused]] const T* b,
                                  [[maybe_unused]] T* out,
                                  std::index_sequence<I...>) {
    constexpr auto& t = terms;
    ((t[Offset + I].first ? void(out[t[Offset + I].k] = scaled(
                                     t[Offset + I].coef, a[t[Offset + I].i] * b[t[Offset + I].j]))
                          : void(out[t[Offset + I].k] += scaled(
                                     t[Offset + I].coef, a[t[Offset + I].i] * b[t[Offset + I].j]))),
     ...);
  }
  template <class T, std::size_t... C>
  static constexpr void run_chunks([[maybe_unused]] const T* a,
                                   [[maybe_unused]] const T* b,
                                   [[maybe_unused]] T* out,
                                   std::index_sequence<C...>) {
    (run_chunk<C * chunk>(a, b, out,
                          std::make_index_sequence<std::min(chunk, terms.size() - C * chunk)>{}),
     ...);
  }
  template <class T>
  static constexpr void run(const T* a, const T* b, T* out) {
    run_chunks(a, b, out, std::make_index_sequence<(terms.size() + chunk - 1) / chunk>{});
  }

  // The coefficient is a constant of the table, so after inlining the tests below fold away and
  // ±1 costs nothing (x·1 and x·(−1) are exact, so the compiler may drop them without -ffast-math).
  template <class T>
  static constexpr T scaled(double c, const T& x) {
    if (c == 1.0) return x;
    if (c == -1.0) return -x;
    return x * static_cast<T>(c);
  }
};

}  // namespace detail
}  // namespace conga
