// Tests of conga/robots/dual_panda_rig.hpp: base motors, table and the two arms.
#include "conga/robots/dual_panda_rig.hpp"

#include <gtest/gtest.h>

#include "conga/algebra/eigen.hpp"

namespace conga {
namespace {

TEST(DualPandaRig, BasesAndTableAreTheDualPandaExample) {
  const auto rig = robots::dual_panda_rig();
  EXPECT_EQ(rig.name, "dual_panda");
  const Eigen::Matrix4d B1 = to_matrix(rig.base1()), B2 = to_matrix(rig.base2());
  Eigen::Matrix4d E1 = Eigen::Matrix4d::Identity(), E2 = Eigen::Matrix4d::Identity();
  E1.topRightCorner<3, 1>() = Eigen::Vector3d(0, -0.5, 1);
  E2.topRightCorner<3, 1>() = Eigen::Vector3d(0, 0.5, 1);
  EXPECT_LT((B1 - E1).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((B2 - E2).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((to_matrix(robots::dual_panda_base1()) - E1).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(rig.table.center, Eigen::Vector3d(0, 0, 0.5));
  EXPECT_EQ(rig.table.size, Eigen::Vector3d(1, 2, 1));
  EXPECT_EQ(rig.table.center.z() + 0.5 * rig.table.size.z(), 1.0);  // arms stand on the top face
}

TEST(DualPandaRig, ArmsAreMountedPandas) {
  const auto rig = robots::dual_panda_rig();
  const Chain<double, 7> panda = robots::franka_panda();
  const auto q = robots::franka_panda_home();
  const Eigen::Matrix4d M = to_matrix(panda.end_effector(q));
  Eigen::Matrix4d expected1 = M, expected2 = M;
  expected1(1, 3) -= 0.5;
  expected1(2, 3) += 1.0;
  expected2(1, 3) += 0.5;
  expected2(2, 3) += 1.0;
  EXPECT_LT((to_matrix(rig.arm1.end_effector(q)) - expected1).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((to_matrix(rig.arm2.end_effector(q)) - expected2).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_EQ(rig.arm1.tool_name(), "panda_hand_tcp");
  const auto flange_rig =
      robots::dual_panda_rig(robots::PandaEndEffector::flange, robots::PandaVariant::arm_only);
  EXPECT_EQ(flange_rig.arm2.tool_name(), "panda_link8");
  const auto float_rig = robots::dual_panda_rig<float>();
  EXPECT_FLOAT_EQ(float_rig.base2()[5], -0.25f);  // T = 1 − ½ t e∞, t_y = 0.5
}

}  // namespace
}  // namespace conga
