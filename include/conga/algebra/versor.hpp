#pragma once
/// Applying a versor V to a multivector X: the sandwich V X Ṽ, with the concrete result type.
///
/// The result keeps the grades of X (a versor sandwich preserves grade), and when every blade of
/// X contains e∞ (X is a flat: line, plane, flat point, dual plane...) so does the result, since a
/// motor fixes e∞. So a moved line is a Line, a moved point a Point, a moved circle a Circle.
#include "conga/algebra/detail/sandwich_table.hpp"
#include "conga/algebra/operations.hpp"
#include "conga/algebra/types.hpp"

namespace conga {

namespace detail {
constexpr Mask grades_of(Mask m) {
  Mask out{};
  for (int g = 0; g <= 5; ++g)
    if (!empty(m & grade_mask(g))) out |= grade_mask(g);
  return out;
}
constexpr Mask sandwich_mask(Mask versor, Mask x) {
  Mask structural =
      product_mask(ProductKind::geometric, product_mask(ProductKind::geometric, versor, x), versor);
  structural &= grades_of(x);
  if (empty(x & ~infinity_mask())) structural &= infinity_mask();
  return structural;
}
}  // namespace detail

/// V X Ṽ for a versor V that fixes e∞ (rotor, translator, motor). Each operand is evaluated
/// once; only the blades of the result are computed. For V within the motor blades and X of at
/// most 10 blades (every primitive) this is the fused product of detail::SandwichTable — for a
/// motor 2–4× faster than the two products (V X) Ṽ — and the same polynomial, so equal to them
/// up to rounding for every V; otherwise it is the two products.
template <expression V, expression X>
[[nodiscard]] constexpr auto apply(const V& versor, const X& x) {
  constexpr Mask out = detail::sandwich_mask(V::mask, X::mask);
  const auto v = eval(versor);
  const auto y = eval(x);
  if constexpr (empty(V::mask & ~masks::motor) && mask_size(X::mask) <= 10) {
    using T = typename V::scalar_type;
    using Table = detail::SandwichTable<V::mask, X::mask, out>;
    std::array<T, Table::entry_count> a{};
    Table::matrix(v.c.data(), a.data());
    Multivector<T, out> result;
    Table::apply(a.data(), y.c.data(), result.c.data());
    return result;
  } else {
    return geometric(geometric(v, y), reverse(v)).template eval<out>();
  }
}

/// apply(V, X) for code that must get the fused form: it refuses (static_assert) the operands
/// that apply() takes by the two products.
template <expression V, expression X>
[[nodiscard]] constexpr auto apply_fused(const V& versor, const X& x) {
  static_assert(empty(V::mask & ~masks::motor), "apply_fused takes a rotor, translator or motor");
  static_assert(mask_size(X::mask) <= 10, "apply_fused takes operands of at most 10 blades");
  return apply(versor, x);
}

/// The sandwich X ↦ V X Ṽ of one versor, for many operands of the mask MX: the matrix is built
/// once (stage 1 and 2 of detail::SandwichTable), each call is one sparse matrix-vector product.
/// operator() equals apply_fused(V, X) bit for bit (same operations in the same order).
template <class T, Mask MV, Mask MX>
class SandwichMap {
  static_assert(empty(MV & ~masks::motor), "SandwichMap takes a rotor, translator or motor");
  static_assert(mask_size(MX) <= 10, "SandwichMap takes operands of at most 10 blades");

 public:
  static constexpr Mask result_mask = detail::sandwich_mask(MV, MX);
  using Table = detail::SandwichTable<MV, MX, result_mask>;

  constexpr explicit SandwichMap(const Multivector<T, MV>& v) {
    Table::matrix(v.c.data(), a_.data());
  }

  [[nodiscard]] constexpr Multivector<T, result_mask> operator()(
      const Multivector<T, MX>& x) const {
    Multivector<T, result_mask> y;
    Table::apply(a_.data(), x.c.data(), y.c.data());
    return y;
  }

 private:
  std::array<T, Table::entry_count> a_{};
};

}  // namespace conga
