#pragma once
/// \file
/// The dual-arm rig of conga/robots/dual_panda_rig.hpp as a picture: its table and both arms.

#include "conga/render/chain_robot.hpp"
#include "conga/render/scene.hpp"
#include "conga/robots/dual_panda_rig.hpp"

namespace conga::render {

/// The rig's table (an axis-aligned box).
inline void add_table(Scene& scene, const robots::Box<double>& table, Color color = colors::table) {
  scene.add_table(table.center, table.size, color);
}

/// Table, arm 1 at q1 and arm 2 at q2. Overlays (initial/final as in the paper's figures) add
/// further arms with add_robot(scene, rig.arm1, q, style).
template <int N1, int N2, class Derived1, class Derived2>
void add_rig(Scene& scene,
             const robots::DualArmRig<double, N1, N2>& rig,
             const Eigen::MatrixBase<Derived1>& q1,
             const Eigen::MatrixBase<Derived2>& q2,
             const RobotStyle& arm1 = {colors::robot_orange, "arm1"},
             const RobotStyle& arm2 = {colors::robot_cooperative, "arm2"}) {
  add_table(scene, rig.table);
  add_robot(scene, rig.arm1, q1, arm1);
  add_robot(scene, rig.arm2, q2, arm2);
}

}  // namespace conga::render
