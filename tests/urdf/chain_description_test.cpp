#include <conga/urdf/chain_description.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using conga::urdf::ChainDescription;
using conga::urdf::FrameDescription;
using conga::urdf::JointDescription;
using JointType = conga::urdf::JointDescription::Type;

Eigen::Isometry3d pose(double x, double y, double z, double angle, const Eigen::Vector3d& axis) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  out.translation() = Eigen::Vector3d(x, y, z);
  return out;
}

// base · [origin1 · Rot(axis1, q1)] · [origin2 · Trans(axis2 q2)] · tool, written out here.
ChainDescription two_joint_chain() {
  ChainDescription chain;
  chain.robot_name = "two";
  chain.base = pose(0.1, 0.2, 0.3, 0.4, Eigen::Vector3d(1, 2, 3));
  JointDescription revolute;
  revolute.name = "turn";
  revolute.type = JointType::revolute;
  revolute.origin = pose(0, 0, 0.5, -0.3, Eigen::Vector3d(0, 1, 0));
  revolute.axis = Eigen::Vector3d(0, 0, 1);
  JointDescription prismatic;
  prismatic.name = "push";
  prismatic.type = JointType::prismatic;
  prismatic.origin = pose(0.2, 0, 0, 0.7, Eigen::Vector3d(1, 0, 0));
  prismatic.axis = Eigen::Vector3d(1, 1, 0).normalized();
  chain.joints = {revolute, prismatic};
  chain.tool = pose(0, 0, 0.1, 1.0, Eigen::Vector3d(0, 0, 1));
  chain.frames = {FrameDescription{"root", -1, Eigen::Isometry3d::Identity()},
                  FrameDescription{"mid", 0, pose(0.3, 0, 0, 0.2, Eigen::Vector3d(0, 0, 1))},
                  FrameDescription{"tip", 1, chain.tool}};
  chain.joints[0].body.mass = 1.5;
  chain.joints[1].body.mass = 0.25;
  return chain;
}

TEST(ChainDescription, TipPoseComposesOriginsAndMotions) {
  const ChainDescription chain = two_joint_chain();
  const double q1 = 0.8;
  const double q2 = 0.15;
  Eigen::Isometry3d rotation = Eigen::Isometry3d::Identity();
  rotation.linear() = Eigen::AngleAxisd(q1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Isometry3d translation = Eigen::Isometry3d::Identity();
  translation.translation() = q2 * Eigen::Vector3d(1, 1, 0).normalized();
  const Eigen::Isometry3d expected = chain.base * chain.joints[0].origin * rotation *
                                     chain.joints[1].origin * translation * chain.tool;
  const Eigen::Isometry3d actual = chain.tip_pose(Eigen::Vector2d(q1, q2));
  EXPECT_TRUE(actual.matrix().isApprox(expected.matrix(), 1e-14)) << actual.matrix();

  const auto bodies = chain.body_poses(Eigen::Vector2d(q1, q2));
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_TRUE((bodies[1] * chain.tool).matrix().isApprox(expected.matrix(), 1e-14));
  EXPECT_TRUE(
      chain.frame_pose("tip", Eigen::Vector2d(q1, q2)).matrix().isApprox(expected.matrix(), 1e-14));
  EXPECT_TRUE(chain.frame_pose("mid", Eigen::Vector2d(q1, q2))
                  .matrix()
                  .isApprox((bodies[0] * chain.frames[1].offset).matrix(), 1e-14));
  EXPECT_TRUE(chain.frame_pose("root", Eigen::Vector2d(q1, q2)).matrix().isIdentity(0.0));
}

TEST(ChainDescription, NamesMassAndLookups) {
  const ChainDescription chain = two_joint_chain();
  EXPECT_EQ(chain.dof(), 2u);
  EXPECT_EQ(chain.joint_names(), (std::vector<std::string>{"turn", "push"}));
  EXPECT_DOUBLE_EQ(chain.moving_mass(), 1.75);
  ASSERT_NE(chain.find_frame("mid"), nullptr);
  EXPECT_EQ(chain.find_frame("mid")->body, 0);
  EXPECT_EQ(chain.find_frame("nowhere"), nullptr);
}

TEST(ChainDescription, WrongSizeOrUnknownFrameThrows) {
  const ChainDescription chain = two_joint_chain();
  EXPECT_THROW((void)chain.tip_pose(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_THROW((void)chain.body_poses(Eigen::VectorXd::Zero(1)), std::invalid_argument);
  EXPECT_THROW((void)chain.frame_pose("nowhere", Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

TEST(ChainDescription, NoJointsMeansTipIsBase) {
  ChainDescription chain;
  chain.base = pose(1, 2, 3, 0.5, Eigen::Vector3d(0, 1, 0));
  EXPECT_TRUE(chain.tip_pose(Eigen::VectorXd(0)).matrix().isApprox(chain.base.matrix(), 0.0));
}

TEST(ChainDescription, DefaultLimitsAreUnbounded) {
  const conga::urdf::JointDescription::Limits limits;
  EXPECT_TRUE(std::isinf(limits.lower) && limits.lower < 0);
  EXPECT_TRUE(std::isinf(limits.upper) && limits.upper > 0);
  EXPECT_TRUE(std::isinf(limits.velocity));
  EXPECT_TRUE(std::isinf(limits.effort));
}

TEST(JointDescriptionType, ToString) {
  EXPECT_EQ(conga::urdf::to_string(JointType::revolute), "revolute");
  EXPECT_EQ(conga::urdf::to_string(JointType::continuous), "continuous");
  EXPECT_EQ(conga::urdf::to_string(JointType::prismatic), "prismatic");
}

}  // namespace
