#pragma once
/// Applying a versor V to a multivector X: the sandwich V X Ṽ, with the concrete result type.
///
/// The result keeps the grades of X (a versor sandwich preserves grade), and when every blade of
/// X contains e∞ (X is a flat: line, plane, flat point, dual plane...) so does the result, since a
/// motor fixes e∞. So a moved line is a Line, a moved point a Point, a moved circle a Circle.
#include "conga/algebra/operations.hpp"

namespace conga {

namespace detail {
constexpr Mask grades_of(Mask m) {
  Mask out = 0;
  for (int g = 0; g <= 5; ++g)
    if (m & grade_mask(g)) out |= grade_mask(g);
  return out;
}
constexpr Mask sandwich_mask(Mask versor, Mask x) {
  Mask structural =
      product_mask(ProductKind::geometric, product_mask(ProductKind::geometric, versor, x), versor);
  structural &= grades_of(x);
  if ((x & ~infinity_mask()) == 0) structural &= infinity_mask();
  return structural;
}
}  // namespace detail

/// V X Ṽ for a versor V that fixes e∞ (rotor, translator, motor). Each operand is evaluated
/// once; only the blades of the result are computed.
template <expression V, expression X>
[[nodiscard]] constexpr auto apply(const V& versor, const X& x) {
  constexpr Mask out = detail::sandwich_mask(V::mask, X::mask);
  const auto v = eval(versor);
  const auto y = eval(x);
  return geometric(geometric(v, y), reverse(v)).template eval<out>();
}

}  // namespace conga
