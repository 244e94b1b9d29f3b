#pragma once
/// Products and arithmetic operators. All return lazy expression nodes (see expression.hpp).
///
/// Operators: `a * b` geometric, `a ^ b` outer, `a | b` inner (= left contraction), `a + b`,
/// `a - b`, `-a`, `~a` reverse, `s * a`, `a * s`, `a / s`. Mind C++ precedence: `^` and `|` bind
/// more loosely than `+`, `-` and `==`, so write `(a ^ b) + c`.
#include "conga/algebra/expression.hpp"

namespace conga {

template <expression A, expression B>
[[nodiscard]] constexpr auto geometric(const A& a, const B& b) {
  return ProductExpr<ProductKind::geometric, A, B>{{}, a, b};
}
template <expression A, expression B>
[[nodiscard]] constexpr auto outer(const A& a, const B& b) {
  return ProductExpr<ProductKind::outer, A, B>{{}, a, b};
}
/// Left contraction a ⌋ b: the grade s−r part of a_r b_s. conga's `inner` is this product; for
/// two vectors it is the usual symmetric dot product.
template <expression A, expression B>
[[nodiscard]] constexpr auto left_contraction(const A& a, const B& b) {
  return ProductExpr<ProductKind::left_contraction, A, B>{{}, a, b};
}
template <expression A, expression B>
[[nodiscard]] constexpr auto right_contraction(const A& a, const B& b) {
  return ProductExpr<ProductKind::right_contraction, A, B>{{}, a, b};
}
template <expression A, expression B>
[[nodiscard]] constexpr auto inner(const A& a, const B& b) {
  return left_contraction(a, b);
}
/// Commutator product a × b = ½(ab − ba).
template <expression A, expression B>
[[nodiscard]] constexpr auto commutator(const A& a, const B& b) {
  return ProductExpr<ProductKind::commutator, A, B>{{}, a, b};
}
/// Scalar product ⟨ab⟩₀, evaluated.
template <expression A, expression B>
[[nodiscard]] constexpr typename A::scalar_type scalar_product(const A& a, const B& b) {
  return ProductExpr<ProductKind::scalar, A, B>{{}, a, b}.template eval<bit(blade::scalar)>().c[0];
}

template <expression A, expression B>
[[nodiscard]] constexpr auto operator*(const A& a, const B& b) {
  return geometric(a, b);
}
template <expression A, expression B>
[[nodiscard]] constexpr auto operator^(const A& a, const B& b) {
  return outer(a, b);
}
template <expression A, expression B>
[[nodiscard]] constexpr auto operator|(const A& a, const B& b) {
  return left_contraction(a, b);
}
template <expression A, expression B>
[[nodiscard]] constexpr auto operator+(const A& a, const B& b) {
  return SumExpr<A, B, +1>{{}, a, b};
}
template <expression A, expression B>
[[nodiscard]] constexpr auto operator-(const A& a, const B& b) {
  return SumExpr<A, B, -1>{{}, a, b};
}
template <expression A>
[[nodiscard]] constexpr auto operator-(const A& a) {
  return ScaleExpr<A>{{}, typename A::scalar_type(-1), a};
}
template <expression A>
[[nodiscard]] constexpr auto operator*(const typename A::scalar_type& s, const A& a) {
  return ScaleExpr<A>{{}, s, a};
}
template <expression A>
[[nodiscard]] constexpr auto operator*(const A& a, const typename A::scalar_type& s) {
  return ScaleExpr<A>{{}, s, a};
}
template <expression A>
[[nodiscard]] constexpr auto operator/(const A& a, const typename A::scalar_type& s) {
  return ScaleExpr<A>{{}, typename A::scalar_type(1) / s, a};
}

}  // namespace conga
