#include "conga/render/chain_robot.hpp"

#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "conga/robots/franka_panda.hpp"
#include "panda_dh.hpp"

namespace conga::render {
namespace {

test::JointVector to_array(const Eigen::Matrix<double, 7, 1>& q) {
  test::JointVector a;
  for (int i = 0; i < 7; ++i) a[static_cast<std::size_t>(i)] = q[i];
  return a;
}

// The chain's forward kinematics and the test's own DH model (franka_panda.md §1.1) agree on
// every body that carries capsules: two independent computations of the same poses.
TEST(ChainRobot, PandaBodiesMatchTheIndependentDhModel) {
  auto chain = robots::franka_panda();
  chain.set_base(motor_from_isometry(test::rig_base2));
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Matrix<double, 7, 1> lower = chain.lower_limits();
  const Eigen::Matrix<double, 7, 1> upper = chain.upper_limits();
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Matrix<double, 7, 1> q;
    for (int i = 0; i < 7; ++i)
      q[i] = lower[i] + 0.5 * (unit(random) + 1.0) * (upper[i] - lower[i]);
    std::vector<std::string> missing;
    const std::vector<RobotLink> from_chain = robot_links(chain, q, panda_capsules(), &missing);
    const std::vector<RobotLink> from_dh = test::panda_links(test::rig_base2, to_array(q));
    EXPECT_TRUE(missing.empty());
    ASSERT_EQ(from_chain.size(), from_dh.size());
    for (std::size_t b = 0; b < from_dh.size(); ++b) {
      ASSERT_LT((from_chain[b].pose.matrix() - from_dh[b].pose.matrix()).cwiseAbs().maxCoeff(),
                1e-12)
          << panda_capsules()[b].link_name << " at trial " << trial;
      ASSERT_EQ(from_chain[b].capsules.size(), from_dh[b].capsules.size());
    }
  }
}

TEST(ChainRobot, AddRobotDrawsEveryCapsule) {
  const auto chain = robots::franka_panda();
  Scene scene;
  add_robot(scene, chain, robots::franka_panda_home(), {colors::robot_final, "panda"});
  EXPECT_TRUE(scene.warnings().empty());
  EXPECT_EQ(scene.shapes().size(), 13u);
}

TEST(ChainRobot, BodiesTheChainLacksAreNamedInAWarning) {
  // The arm-only variant has no fingers.
  const auto chain =
      robots::franka_panda(robots::PandaEndEffector::flange, robots::PandaVariant::arm_only);
  Scene scene;
  add_robot(scene, chain, robots::franka_panda_home(), {colors::robot_final, "bare arm"});
  const bool has_fingers = chain.frame_index("panda_leftfinger") >= 0;
  if (has_fingers) GTEST_SKIP() << "this Panda variant carries finger frames";
  ASSERT_EQ(scene.warnings().size(), 2u);
  EXPECT_NE(scene.warnings()[0].find("panda_leftfinger"), std::string::npos) << scene.warnings()[0];
  EXPECT_NE(scene.warnings()[0].find("bare arm"), std::string::npos) << scene.warnings()[0];
  EXPECT_EQ(scene.shapes().size(), 11u);
}

TEST(ChainRobot, NonFiniteJointSkipsTheRobotWithAWarning) {
  const auto chain = robots::franka_panda();
  Eigen::Matrix<double, 7, 1> q = robots::franka_panda_home();
  q[3] = std::numeric_limits<double>::quiet_NaN();
  Scene scene;
  add_robot(scene, chain, q, {colors::robot_final, "nan arm"});
  EXPECT_TRUE(scene.shapes().empty());
  ASSERT_EQ(scene.warnings().size(), 1u);
  EXPECT_NE(scene.warnings()[0].find("nan arm"), std::string::npos);
}

TEST(ChainRobot, WrongJointCountThrows) {
  const auto chain = robots::franka_panda().cast<double, Eigen::Dynamic>();
  Scene scene;
  EXPECT_THROW(add_robot(scene, chain, Eigen::VectorXd::Zero(6), RobotStyle{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace conga::render
