#pragma once
/// Mass properties of one rigid link: data only, the dynamics module interprets them.
#include <type_traits>

#include <Eigen/Core>

#include "conga/kinematics/motor_parts.hpp"
#include "conga/kinematics/scalar.hpp"

namespace conga {

/// Mass, centre of mass and inertia tensor of one link, all expressed in the link's own frame
/// (for a moving link: the frame of the joint that moves it, i.e. the URDF child-link frame).
/// Invariants (checked by `validate`): mass ≥ 0 and finite; com finite; `inertia` symmetric,
/// positive semi-definite, taken about the centre of mass with axes parallel to the link frame
/// (the URDF `<inertial>` convention with rpy = 0). Units: kg, m, kg·m².
template <class T>
struct LinkInertial {
  T mass = T(0);
  Eigen::Matrix<T, 3, 1> com = Eigen::Matrix<T, 3, 1>::Zero();
  Eigen::Matrix<T, 3, 3> inertia = Eigen::Matrix<T, 3, 3>::Zero();

  template <class U>
  [[nodiscard]] LinkInertial<U> cast() const {
    LinkInertial<U> out;
    out.mass = U(mass);
    out.com = com.template cast<U>();
    out.inertia = inertia.template cast<U>();
    return out;
  }
};

/// The inertial of two rigidly joined bodies, in the frame of `a`. `b` is given in its own frame,
/// whose pose in a's frame is (rotation R_ab, translation p_ab). Parallel-axis theorem:
/// I = I_a + m_a [c_a − c]ₓᵀ[c_a − c]ₓ + R I_b Rᵀ + m_b [c_b' − c]ₓᵀ[c_b' − c]ₓ about the joint
/// centre of mass c. Two massless bodies give a massless body at the origin.
template <class T>
[[nodiscard]] LinkInertial<T> combine(const LinkInertial<T>& a,
                                      const LinkInertial<T>& b,
                                      const std::type_identity_t<Eigen::Matrix<T, 3, 3>>& R_ab,
                                      const std::type_identity_t<Eigen::Matrix<T, 3, 1>>& p_ab) {
  using Vec3 = Eigen::Matrix<T, 3, 1>;
  using Mat3 = Eigen::Matrix<T, 3, 3>;
  const T mass = a.mass + b.mass;
  LinkInertial<T> out;
  out.mass = mass;
  if (!(kinematics_detail::value_of(mass) > 0.0)) return out;
  const Vec3 cb = R_ab * b.com + p_ab;
  const Vec3 c = (a.mass * a.com + b.mass * cb) / mass;
  // Inertia of a point mass m at offset d about the origin: m (|d|² 1 − d dᵀ).
  const auto shift = [](const T& m, const Vec3& d) -> Mat3 {
    return m * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  };
  out.com = c;
  out.inertia = a.inertia + shift(a.mass, a.com - c) + R_ab * b.inertia * R_ab.transpose() +
                shift(b.mass, cb - c);
  return out;
}

/// The same, with the pose of b's frame in a's frame given as a unit motor.
template <class T>
[[nodiscard]] LinkInertial<T> combine(const LinkInertial<T>& a,
                                      const LinkInertial<T>& b,
                                      const Motor<T>& a_from_b) {
  return combine(a, b, kinematics_detail::rotation_of(a_from_b),
                 kinematics_detail::translation_of(a_from_b));
}

}  // namespace conga
