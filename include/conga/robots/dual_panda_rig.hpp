#pragma once
/// The dual-arm rig of the paper's experiments: two Pandas on a table (franka_ros'
/// `dual_panda_example`, numbers in robots/dual_panda/ too; a test keeps both identical).
///
/// World frame: the floor under the table centre, z up. The table is a box 1 × 2 × 1 m (x × y × z)
/// centred at (0, 0, 0.5), so its top face is at z = 1. Arm 1 stands at (0, −0.5, 1), arm 2 at
/// (0, +0.5, 1), both with rpy = 0, i.e. the base motors are pure translations.
#include <string>

#include <Eigen/Core>

#include "conga/algebra/motor.hpp"
#include "conga/kinematics/chain.hpp"
#include "conga/robots/franka_panda.hpp"

namespace conga::robots {

/// An axis-aligned box in world coordinates [m].
template <class T>
struct Box {
  Eigen::Matrix<T, 3, 1> center = Eigen::Matrix<T, 3, 1>::Zero();
  Eigen::Matrix<T, 3, 1> size = Eigen::Matrix<T, 3, 1>::Zero();  ///< full edge lengths x, y, z
};

/// Two chains with their base motors set (world ← base link) and the table they stand on.
template <class T, int N1 = 7, int N2 = 7>
struct DualArmRig {
  std::string name;
  Chain<T, N1> arm1;
  Chain<T, N2> arm2;
  Box<T> table;

  [[nodiscard]] const Motor<T>& base1() const noexcept { return arm1.base(); }
  [[nodiscard]] const Motor<T>& base2() const noexcept { return arm2.base(); }
};

/// The world ← base motors of the two arms (pure translations).
template <class T = double>
[[nodiscard]] Motor<T> dual_panda_base1() {
  return translator(T(0), T(-0.5), T(1)) * identity_motor<T>();
}
template <class T = double>
[[nodiscard]] Motor<T> dual_panda_base2() {
  return translator(T(0), T(0.5), T(1)) * identity_motor<T>();
}

/// Two Pandas (see franka_panda()) on the table, arm 1 at y = −0.5, arm 2 at y = +0.5.
template <class T = double>
[[nodiscard]] DualArmRig<T, 7, 7> dual_panda_rig(PandaEndEffector ee = PandaEndEffector::tcp,
                                                 PandaVariant variant = PandaVariant::arm_hand) {
  DualArmRig<T, 7, 7> rig{"dual_panda", franka_panda<T>(ee, variant), franka_panda<T>(ee, variant),
                          Box<T>{}};
  rig.arm1.set_base(dual_panda_base1<T>());
  rig.arm2.set_base(dual_panda_base2<T>());
  rig.table.center = Eigen::Matrix<T, 3, 1>(T(0), T(0), T(0.5));
  rig.table.size = Eigen::Matrix<T, 3, 1>(T(1), T(2), T(1));
  return rig;
}

}  // namespace conga::robots
