#pragma once
/// Joints of a serial chain: revolute, prismatic and fixed, with limits and the inertial of the
/// link they move.
///
/// A joint sits between a parent frame (the previous link, or the chain's base) and its own
/// frame, which is also the frame of the link it moves (the URDF child link). At q = 0 the joint
/// frame is the parent frame moved by the fixed `origin` motor; the joint then moves about (or
/// along) its unit `axis`, given in the joint frame, so the axis does not move with q:
///
///     M_i(q) = origin · exp(q · B),   B = −½ (n1 e23 + n2 e31 + n3 e12)   revolute   (eq. 4)
///                                     B = −½ (n1 e1∞ + n2 e2∞ + n3 e3∞)   prismatic
///
/// so that exp(qB) is the rotor R = cos(q/2) − sin(q/2) n·(e23, e31, e12) (right-handed rotation
/// by q [rad]) or the translator T = 1 − ½ q n e∞ (translation by q [m] along n), and
/// dM_i/dq = M_i(q) · B. A continuous joint is a revolute joint with infinite position limits.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include <Eigen/Core>

#include "conga/algebra/motor.hpp"
#include "conga/algebra/products.hpp"
#include "conga/algebra/rotor.hpp"
#include "conga/algebra/translator.hpp"
#include "conga/algebra/types.hpp"
#include "conga/common/detail/scalar.hpp"
#include "conga/kinematics/joint_type.hpp"
#include "conga/kinematics/link_inertial.hpp"

namespace conga {

/// Limits of one joint, in rad, rad/s, rad/s², N·m for a revolute joint and m, m/s, m/s², N for
/// a prismatic joint (jerk in rad/s³ or m/s³, effort rate in N·m/s or N/s). An unknown bound is an
/// infinity (the defaults): a continuous joint has lower = −∞, upper = +∞. Invariant: lower ≤
/// upper, velocity/acceleration/effort ≥ 0, no NaN.
template <class T>
struct JointLimits {
  T lower = T(-std::numeric_limits<double>::infinity());
  T upper = T(std::numeric_limits<double>::infinity());
  T velocity = T(std::numeric_limits<double>::infinity());
  T acceleration = T(std::numeric_limits<double>::infinity());
  T effort = T(std::numeric_limits<double>::infinity());
  T jerk = T(std::numeric_limits<double>::infinity());         ///< rad/s³ or m/s³
  T effort_rate = T(std::numeric_limits<double>::infinity());  ///< N·m/s or N/s

  /// True when both position bounds are finite (false for a continuous joint).
  [[nodiscard]] bool has_position_limits() const {
    using detail::value_of;
    return std::isfinite(value_of(lower)) && std::isfinite(value_of(upper));
  }
  /// q moved into [lower, upper]. NaN stays NaN.
  [[nodiscard]] T clamp(const T& q) const {
    if (q < lower) return lower;
    if (q > upper) return upper;
    return q;
  }
  /// lower − tolerance ≤ q ≤ upper + tolerance (false for NaN).
  [[nodiscard]] bool within(const T& q, double tolerance = 0.0) const {
    using detail::value_of;
    const double v = value_of(q);
    return v >= value_of(lower) - tolerance && v <= value_of(upper) + tolerance;
  }

  template <class U>
  [[nodiscard]] JointLimits<U> cast() const {
    return JointLimits<U>{U(lower),  U(upper), U(velocity),   U(acceleration),
                          U(effort), U(jerk),  U(effort_rate)};
  }
};

/// One joint and the link it moves. Plain data; `Chain` validates it at construction.
template <class T>
struct Joint {
  std::string name;  ///< e.g. "panda_joint1"
  std::string link;  ///< name of the link (frame) this joint moves, e.g. "panda_link1"
  JointType type = JointType::revolute;
  /// Pose of the joint frame in the parent frame at q = 0 (a unit motor).
  Motor<T> origin = identity_motor<T>();
  /// Unit axis in the joint frame (ignored for a fixed joint).
  Eigen::Matrix<T, 3, 1> axis = Eigen::Matrix<T, 3, 1>::UnitZ();
  JointLimits<T> limits;
  /// Mass properties of `link`, in the joint frame. For a fixed joint: the rigidly attached
  /// link's inertial, which `Chain` merges into the moving link it is welded to.
  LinkInertial<T> inertial;

  [[nodiscard]] static Joint revolute(std::string name,
                                      const Motor<T>& origin,
                                      const Eigen::Matrix<T, 3, 1>& axis,
                                      const JointLimits<T>& limits = {},
                                      const LinkInertial<T>& inertial = {},
                                      std::string link = {}) {
    return Joint{std::move(name), std::move(link), JointType::revolute, origin, axis,
                 limits,          inertial};
  }
  [[nodiscard]] static Joint prismatic(std::string name,
                                       const Motor<T>& origin,
                                       const Eigen::Matrix<T, 3, 1>& axis,
                                       const JointLimits<T>& limits = {},
                                       const LinkInertial<T>& inertial = {},
                                       std::string link = {}) {
    return Joint{std::move(name), std::move(link), JointType::prismatic, origin, axis,
                 limits,          inertial};
  }
  [[nodiscard]] static Joint fixed(std::string name,
                                   const Motor<T>& origin,
                                   const LinkInertial<T>& inertial = {},
                                   std::string link = {}) {
    return Joint{std::move(name),
                 std::move(link),
                 JointType::fixed,
                 origin,
                 Eigen::Matrix<T, 3, 1>::UnitZ(),
                 JointLimits<T>{},
                 inertial};
  }

  /// The generator B of the joint motion exp(qB), coefficients {e23, e31, e12, e1∞, e2∞, e3∞}
  /// (zero for a fixed joint).
  [[nodiscard]] MotorBivector<T> generator() const {
    MotorBivector<T> B;
    for (auto& b : B.c) b = T(0);
    if (type == JointType::revolute) {
      for (int k = 0; k < 3; ++k) B[k] = T(-0.5) * axis[k];
    } else if (type == JointType::prismatic) {
      for (int k = 0; k < 3; ++k) B[3 + k] = T(-0.5) * axis[k];
    }
    return B;
  }

  /// exp(q B): the motion of the joint frame relative to its q = 0 pose.
  [[nodiscard]] Motor<T> motion(const T& q) const {
    switch (type) {
      case JointType::revolute: {
        using std::cos;
        using std::sin;
        const T s = sin(T(0.5) * q), c = cos(T(0.5) * q);
        return Motor<T>{{c, -s * axis[0], -s * axis[1], -s * axis[2], T(0), T(0), T(0), T(0)}};
      }
      case JointType::prismatic:
        return translator(q * axis[0], q * axis[1], q * axis[2]) * identity_motor<T>();
      case JointType::fixed:
        break;
    }
    return identity_motor<T>();
  }

  /// M_i(q) = origin · exp(q B): the joint frame in the parent frame.
  [[nodiscard]] Motor<T> transform(const T& q) const { return origin * motion(q); }

  template <class U>
  [[nodiscard]] Joint<U> cast() const {
    Motor<U> o;
    for (int k = 0; k < 8; ++k) o[k] = U(origin[k]);
    return Joint<U>{name,
                    link,
                    type,
                    o,
                    axis.template cast<U>(),
                    limits.template cast<U>(),
                    inertial.template cast<U>()};
  }
};

}  // namespace conga
