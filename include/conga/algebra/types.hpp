#pragma once
/// Named multivector types: a primitive or a versor is a multivector with a fixed blade set.
///
/// Primitives are in outer-product (OPNS) form, as in the paper: a point pair is P1 ∧ P2, a
/// circle P1 ∧ P2 ∧ P3, a sphere P1 ∧ P2 ∧ P3 ∧ P4, a line P1 ∧ P2 ∧ e∞, a plane
/// P1 ∧ P2 ∧ P3 ∧ e∞. Their inner-product (dual) forms are named Dual*.
#include "conga/algebra/multivector.hpp"

namespace conga {

namespace masks {
using namespace blade;
inline constexpr Mask scalar = bit(blade::scalar);
inline constexpr Mask vector = bit(e1) | bit(e2) | bit(e3);  ///< Euclidean vector
inline constexpr Mask point = grade_mask(1);
inline constexpr Mask dual_plane = vector | bit(einf);
inline constexpr Mask point_pair = grade_mask(2);
inline constexpr Mask flat_point = bit(e1inf) | bit(e2inf) | bit(e3inf) | bit(e0inf);
inline constexpr Mask circle = grade_mask(3);
inline constexpr Mask line =
    bit(e23inf) | bit(e31inf) | bit(e12inf) | bit(e01inf) | bit(e02inf) | bit(e03inf);
inline constexpr Mask sphere = grade_mask(4);
inline constexpr Mask plane = bit(e123inf) | bit(e023inf) | bit(e031inf) | bit(e012inf);
inline constexpr Mask pseudoscalar = bit(e1230inf);
inline constexpr Mask rotation_bivector = bit(e23) | bit(e31) | bit(e12);
inline constexpr Mask translation_bivector = bit(e1inf) | bit(e2inf) | bit(e3inf);
inline constexpr Mask motor_bivector = rotation_bivector | translation_bivector;
inline constexpr Mask rotor = scalar | rotation_bivector;
inline constexpr Mask translator = scalar | translation_bivector;
inline constexpr Mask motor = rotor | translation_bivector | bit(e123inf);
inline constexpr Mask all = ~Mask{0};
}  // namespace masks

template <class T>
using Scalar = Multivector<T, masks::scalar>;
template <class T>
using Vector = Multivector<T, masks::vector>;
/// Conformal point X = x + ½|x|² e∞ + e0 (and, with the same blades, a dual sphere).
template <class T>
using Point = Multivector<T, masks::point>;
template <class T>
using DualSphere = Multivector<T, masks::point>;
/// n + d e∞: the plane n·x = d in inner-product form.
template <class T>
using DualPlane = Multivector<T, masks::dual_plane>;
template <class T>
using PointPair = Multivector<T, masks::point_pair>;
template <class T>
using FlatPoint = Multivector<T, masks::flat_point>;
template <class T>
using Circle = Multivector<T, masks::circle>;
template <class T>
using Line = Multivector<T, masks::line>;
template <class T>
using Sphere = Multivector<T, masks::sphere>;
template <class T>
using Plane = Multivector<T, masks::plane>;
template <class T>
using Rotor = Multivector<T, masks::rotor>;
template <class T>
using Translator = Multivector<T, masks::translator>;
/// Motor: coefficients {1, e23, e31, e12, e1∞, e2∞, e3∞, e123∞}, in this order.
template <class T>
using Motor = Multivector<T, masks::motor>;
/// Generator of a motor (M = exp(B)): coefficients {e23, e31, e12, e1∞, e2∞, e3∞}.
template <class T>
using MotorBivector = Multivector<T, masks::motor_bivector>;
/// A general multivector with all 32 blades.
template <class T>
using Dense = Multivector<T, masks::all>;

/// e0 (origin) and e∞ (infinity) as typed constants.
template <class T>
[[nodiscard]] constexpr Multivector<T, bit(blade::e0)> origin() {
  return Multivector<T, bit(blade::e0)>{{T(1)}};
}
template <class T>
[[nodiscard]] constexpr Multivector<T, bit(blade::einf)> infinity() {
  return Multivector<T, bit(blade::einf)>{{T(1)}};
}

}  // namespace conga
