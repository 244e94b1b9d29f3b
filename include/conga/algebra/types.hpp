#pragma once
/// Named multivector types: a primitive or a versor is a multivector with a fixed blade set.
///
/// Primitives are in outer-product (OPNS) form, as in the paper: a point pair is P1 ∧ P2, a
/// circle P1 ∧ P2 ∧ P3, a sphere P1 ∧ P2 ∧ P3 ∧ P4, a line P1 ∧ P2 ∧ e∞, a plane
/// P1 ∧ P2 ∧ P3 ∧ e∞. Their inner-product (dual) forms are named Dual*.
#include "conga/algebra/multivector.hpp"

namespace conga {

/// The blade sets of the named types, as enumerators so that compiler messages show their names.
enum class Mask : std::uint32_t {
  none = 0,
  scalar = bits_of(bit(blade::scalar)),
  vector = bits_of(bit(blade::e1) | bit(blade::e2) | bit(blade::e3)),  ///< Euclidean vector
  point = bits_of(grade_mask(1)),
  dual_plane = vector | bits_of(bit(blade::einf)),
  point_pair = bits_of(grade_mask(2)),
  flat_point =
      bits_of(bit(blade::e1inf) | bit(blade::e2inf) | bit(blade::e3inf) | bit(blade::e0inf)),
  circle = bits_of(grade_mask(3)),
  line = bits_of(bit(blade::e23inf) | bit(blade::e31inf) | bit(blade::e12inf) | bit(blade::e01inf) |
                 bit(blade::e02inf) | bit(blade::e03inf)),
  sphere = bits_of(grade_mask(4)),
  plane = bits_of(bit(blade::e123inf) | bit(blade::e023inf) | bit(blade::e031inf) |
                  bit(blade::e012inf)),
  pseudoscalar = bits_of(bit(blade::e1230inf)),
  rotation_bivector = bits_of(bit(blade::e23) | bit(blade::e31) | bit(blade::e12)),
  translation_bivector = bits_of(bit(blade::e1inf) | bit(blade::e2inf) | bit(blade::e3inf)),
  motor_bivector = rotation_bivector | translation_bivector,
  rotor = scalar | rotation_bivector,
  translator = scalar | translation_bivector,
  motor = rotor | translation_bivector | bits_of(bit(blade::e123inf)),
  all = 0xffffffffu,
};

namespace masks {
inline constexpr Mask scalar = Mask::scalar;
inline constexpr Mask vector = Mask::vector;
inline constexpr Mask point = Mask::point;
inline constexpr Mask dual_plane = Mask::dual_plane;
inline constexpr Mask point_pair = Mask::point_pair;
inline constexpr Mask flat_point = Mask::flat_point;
inline constexpr Mask circle = Mask::circle;
inline constexpr Mask line = Mask::line;
inline constexpr Mask sphere = Mask::sphere;
inline constexpr Mask plane = Mask::plane;
inline constexpr Mask pseudoscalar = Mask::pseudoscalar;
inline constexpr Mask rotation_bivector = Mask::rotation_bivector;
inline constexpr Mask translation_bivector = Mask::translation_bivector;
inline constexpr Mask motor_bivector = Mask::motor_bivector;
inline constexpr Mask rotor = Mask::rotor;
inline constexpr Mask translator = Mask::translator;
inline constexpr Mask motor = Mask::motor;
inline constexpr Mask all = Mask::all;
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
