#pragma once
/// A constant motor stored as typed sparse factors, for the joint loop of the forward kinematics.
///
/// K = T R with the translator T and the rotor R each either absent, along/about one coordinate
/// axis (two coefficients: {1, e_k∞} or {cos, e_jk}) or general. Multiplying a motor by an axis
/// factor costs 16 multiplications instead of the 48 of a motor product, and robot descriptions
/// are full of such origins (the Panda's are a rotation by ±π/2 about x after a translation along
/// one or two axes). The algebra's sparse types do the work once the factor is typed.
#include <array>
#include <cmath>
#include <limits>

#include "conga/algebra/motor.hpp"
#include "conga/algebra/products.hpp"
#include "conga/algebra/types.hpp"
#include "conga/common/detail/scalar.hpp"
#include "conga/kinematics/detail/inline.hpp"
#include "conga/kinematics/motor_parts.hpp"

namespace conga::detail {

enum class FactorKind : unsigned char { none, x, y, z, general };

template <class T>
struct SparseMotor {
  FactorKind translation = FactorKind::none;
  FactorKind rotation = FactorKind::none;
  /// Translator coefficients on (e1∞, e2∞, e3∞) (= −½ t); for an axis factor only t[0] is used.
  std::array<T, 3> t{};
  /// Rotor coefficients {1, e23, e31, e12}; for an axis factor r[0] (cos) and r[1] (its blade).
  std::array<T, 4> r{};
  /// The motor the factors multiply to, T R (K up to the rounding noise that `split` removed).
  Motor<T> motor = identity_motor<T>();
};

/// Splits a unit motor into typed factors. Coefficients below 8 ulp of their scale are treated as
/// exact zeros (rounding noise of composed origins); the rotor is then renormalised and `motor`
/// recomposed from the factors, so forward kinematics and `motor` agree exactly.
template <class T>
SparseMotor<T> split(const Motor<T>& K) {
  using std::sqrt;
  const double eps = 8.0 * (std::is_same_v<T, float> ? std::numeric_limits<float>::epsilon()
                                                     : std::numeric_limits<double>::epsilon());
  SparseMotor<T> out;
  std::array<T, 4> R{K[0], K[1], K[2], K[3]};
  int zeros = 0;
  for (int k = 1; k < 4; ++k) {
    if (std::abs(value_of(R[k])) <= eps) {
      R[k] = T(0);
      ++zeros;
    }
  }
  const T norm = sqrt(R[0] * R[0] + R[1] * R[1] + R[2] * R[2] + R[3] * R[3]);
  for (auto& c : R) c = c / norm;
  if (zeros == 3 && value_of(R[0]) == 1.0) {
    out.rotation = FactorKind::none;
  } else if (zeros >= 2) {
    const int k = value_of(R[1]) != 0.0   ? 1
                  : value_of(R[2]) != 0.0 ? 2
                  : value_of(R[3]) != 0.0 ? 3
                                          : 1;
    out.rotation = k == 1 ? FactorKind::x : k == 2 ? FactorKind::y : FactorKind::z;
    out.r = {R[0], R[k], T(0), T(0)};
  } else {
    out.rotation = FactorKind::general;
    out.r = R;
  }
  Eigen::Matrix<T, 3, 1> t = translation_of(K);
  double scale = 1.0;
  for (int k = 0; k < 3; ++k) scale = std::max(scale, std::abs(value_of(t[k])));
  int nonzero = 0, axis = 0;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(value_of(t[k])) <= eps * scale) {
      t[k] = T(0);
    } else {
      ++nonzero;
      axis = k;
    }
  }
  if (nonzero == 0) {
    out.translation = FactorKind::none;
  } else if (nonzero == 1) {
    out.translation = axis == 0 ? FactorKind::x : axis == 1 ? FactorKind::y : FactorKind::z;
    out.t = {T(-0.5) * t[axis], T(0), T(0)};
  } else {
    out.translation = FactorKind::general;
    out.t = {T(-0.5) * t[0], T(-0.5) * t[1], T(-0.5) * t[2]};
  }
  out.motor = translator(t[0], t[1], t[2]) * Rotor<T>{{R[0], R[1], R[2], R[3]}};
  return out;
}

/// P · K, one typed product per factor.
template <class T>
CONGA_KINEMATICS_ALWAYS_INLINE Motor<T> times(const Motor<T>& P, const SparseMotor<T>& K) {
  Motor<T> out = P;
  switch (K.translation) {
    case FactorKind::none:
      break;
    case FactorKind::x:
      out = out * Multivector<T, masks::scalar | bit(blade::e1inf)>{{T(1), K.t[0]}};
      break;
    case FactorKind::y:
      out = out * Multivector<T, masks::scalar | bit(blade::e2inf)>{{T(1), K.t[0]}};
      break;
    case FactorKind::z:
      out = out * Multivector<T, masks::scalar | bit(blade::e3inf)>{{T(1), K.t[0]}};
      break;
    case FactorKind::general:
      out = out * Translator<T>{{T(1), K.t[0], K.t[1], K.t[2]}};
      break;
  }
  switch (K.rotation) {
    case FactorKind::none:
      break;
    case FactorKind::x:
      out = out * Multivector<T, masks::scalar | bit(blade::e23)>{{K.r[0], K.r[1]}};
      break;
    case FactorKind::y:
      out = out * Multivector<T, masks::scalar | bit(blade::e31)>{{K.r[0], K.r[1]}};
      break;
    case FactorKind::z:
      out = out * Multivector<T, masks::scalar | bit(blade::e12)>{{K.r[0], K.r[1]}};
      break;
    case FactorKind::general:
      out = out * Rotor<T>{{K.r[0], K.r[1], K.r[2], K.r[3]}};
      break;
  }
  return out;
}

}  // namespace conga::detail
