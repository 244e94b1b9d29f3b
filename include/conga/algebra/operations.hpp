#pragma once
/// Unary operations: involutions, grade selection, duality, norms, inverse, meet.
#include <cmath>

#include "conga/algebra/products.hpp"

namespace conga {

/// Reverse X̃: the order of the vectors of every blade reversed.
template <expression E>
[[nodiscard]] constexpr auto reverse(const E& e) {
  return InvolutionExpr<E, Involution::reverse>{{}, e};
}
template <expression E>
[[nodiscard]] constexpr auto operator~(const E& e) {
  return reverse(e);
}
/// Grade involution X̂: blades of odd grade change sign.
template <expression E>
[[nodiscard]] constexpr auto involute(const E& e) {
  return InvolutionExpr<E, Involution::grade_involution>{{}, e};
}
/// Clifford conjugate: reverse of the grade involution.
template <expression E>
[[nodiscard]] constexpr auto conjugate(const E& e) {
  return InvolutionExpr<E, Involution::clifford_conjugate>{{}, e};
}

/// Keeps the blades of E that are in Keep.
template <Mask Keep, expression E>
[[nodiscard]] constexpr auto project(const E& e) {
  return ProjectExpr<E, Keep>{{}, e};
}
/// The grade-G part ⟨E⟩_G.
template <int G, expression E>
[[nodiscard]] constexpr auto grade(const E& e) {
  return project<grade_mask(G)>(e);
}

/// The unit pseudoscalar I = e1∧e2∧e3∧e0∧e∞ (I² = −1, checked in the tests).
template <class T>
[[nodiscard]] constexpr Multivector<T, bit(blade::e1230inf)> pseudoscalar() {
  return Multivector<T, bit(blade::e1230inf)>{{T(1)}};
}

namespace detail {
inline constexpr double pseudoscalar_square = [] {
  const TermList t = basis_product(blade::e1230inf, blade::e1230inf);
  return t.coef[0];
}();
}  // namespace detail

/// Dual X* = X I⁻¹. Maps the outer-product (OPNS) form of a primitive to its inner-product form.
template <expression E>
[[nodiscard]] constexpr auto dual(const E& e) {
  using T = typename E::scalar_type;
  return geometric(e, Multivector<T, bit(blade::e1230inf)>{{T(1.0 / detail::pseudoscalar_square)}});
}
/// Undual: the inverse of dual, X I.
template <expression E>
[[nodiscard]] constexpr auto undual(const E& e) {
  using T = typename E::scalar_type;
  return geometric(e, Multivector<T, bit(blade::e1230inf)>{{T(1)}});
}
/// Regressive product (meet) A ∨ B = (A* ∧ B*) I: the intersection of two outer-product
/// primitives, e.g. two planes meet in a line.
template <expression A, expression B>
[[nodiscard]] constexpr auto meet(const A& a, const B& b) {
  return undual(outer(eval(dual(a)), eval(dual(b))));
}

/// ⟨X X̃⟩₀. Positive for Euclidean blades and rotors; for CGA primitives its sign says whether
/// a round is real (see the primitive headers).
template <expression E>
[[nodiscard]] constexpr typename E::scalar_type squared_norm(const E& e) {
  const auto x = eval(e);
  return scalar_product(x, reverse(x));
}
/// sqrt(|⟨X X̃⟩₀|).
template <expression E>
[[nodiscard]] typename E::scalar_type norm(const E& e) {
  using std::abs;
  using std::sqrt;
  return sqrt(abs(squared_norm(e)));
}

/// Inverse of a versor or a blade, X⁻¹ = X̃ / ⟨X X̃⟩₀. (For a general multivector X X̃ is not a
/// scalar and this is not its inverse.) A null blade has no inverse: the result is then
/// infinite, as the division says.
template <expression E>
[[nodiscard]] constexpr auto inverse(const E& e) {
  const auto x = eval(e);
  return eval(reverse(x) / squared_norm(x));
}

}  // namespace conga
