#include <conga/urdf/load_chain.hpp>

#include <gtest/gtest.h>
#include <conga/robots/franka_panda.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

namespace load_chain_test {  // named: compiled with the module's other tests

using conga::robots::PandaEndEffector;
using conga::robots::PandaVariant;
using conga::urdf::load_chain;
using conga::urdf::load_chain_description;
using conga::urdf::LoadError;
using conga::urdf::LoadOptions;

const std::string kPanda = std::string(CONGA_ROBOTS_DIR) + "/franka_panda/panda.urdf";
const std::string kGood = std::string(CONGA_TEST_DATA_DIR) + "/urdf/good/";

// Poses compared as 4×4 matrices: a motor and its negative are the same pose.
double pose_difference(const conga::Motor<double>& a, const conga::Motor<double>& b) {
  return (conga::to_matrix(a) - conga::to_matrix(b)).cwiseAbs().maxCoeff();
}

LoadOptions arm_hand_to(const std::string& tip) {
  LoadOptions options;
  options.tip_link = tip;
  options.lock_joints = {{"panda_finger_joint1", 0.0}, {"panda_finger_joint2", 0.0}};
  return options;
}

// The built-in model (no file) and our URDF must describe the same robot.
void expect_same_panda(const conga::Chain<double, 7>& loaded,
                       const conga::Chain<double, 7>& built_in) {
  EXPECT_EQ(loaded.name(), built_in.name());
  EXPECT_EQ(loaded.base_link(), built_in.base_link());
  EXPECT_EQ(loaded.tool_name(), built_in.tool_name());
  EXPECT_EQ(loaded.joint_names(), built_in.joint_names());
  EXPECT_EQ(loaded.link_names(), built_in.link_names());
  EXPECT_LE(pose_difference(loaded.base(), built_in.base()), 1e-15);
  EXPECT_LE(pose_difference(loaded.tool(), built_in.tool()), 1e-15);
  for (int i = 0; i < 7; ++i) {
    SCOPED_TRACE(built_in.joint(i).name);
    const auto& a = loaded.joint(i);
    const auto& b = built_in.joint(i);
    EXPECT_EQ(a.type, b.type);
    EXPECT_LE(pose_difference(a.origin, b.origin), 1e-15);
    EXPECT_LE((a.axis - b.axis).norm(), 1e-15);
    EXPECT_EQ(a.limits.lower, b.limits.lower);
    EXPECT_EQ(a.limits.upper, b.limits.upper);
    EXPECT_EQ(a.limits.velocity, b.limits.velocity);
    EXPECT_EQ(a.limits.effort, b.limits.effort);
    // URDF has no acceleration, jerk or effort-rate limits: the loaded chain leaves them at +∞.
    EXPECT_TRUE(std::isinf(a.limits.acceleration));
    EXPECT_TRUE(std::isinf(a.limits.jerk));
    EXPECT_TRUE(std::isinf(a.limits.effort_rate));
    EXPECT_NEAR(a.inertial.mass, b.inertial.mass, 1e-15);
    EXPECT_LE((a.inertial.com - b.inertial.com).norm(), 1e-15);
    EXPECT_LE((a.inertial.inertia - b.inertial.inertia).cwiseAbs().maxCoeff(), 1e-15);
  }
  EXPECT_NEAR(loaded.base_inertial().mass, built_in.base_inertial().mass, 0.0);
  EXPECT_LE(
      (loaded.base_inertial().inertia - built_in.base_inertial().inertia).cwiseAbs().maxCoeff(),
      0.0);

  std::srand(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix<double, 7, 1> q = 2.5 * Eigen::Matrix<double, 7, 1>::Random();
    EXPECT_LE(pose_difference(loaded.end_effector(q), built_in.end_effector(q)), 1e-14);
    for (const auto& frame : built_in.frames()) {
      EXPECT_LE(
          pose_difference(loaded.frame_motor(q, frame.name), built_in.frame_motor(q, frame.name)),
          1e-14)
          << frame.name;
    }
  }
}

TEST(LoadChain, PandaUrdfEqualsBuiltInModelWithHand) {
  expect_same_panda(
      load_chain<double, 7>(kPanda, arm_hand_to("panda_hand_tcp")),
      conga::robots::franka_panda<double>(PandaEndEffector::tcp, PandaVariant::arm_hand));
  expect_same_panda(
      load_chain<double, 7>(kPanda, arm_hand_to("panda_hand")),
      conga::robots::franka_panda<double>(PandaEndEffector::hand, PandaVariant::arm_hand));
}

TEST(LoadChain, PandaUrdfEqualsBuiltInModelArmOnly) {
  LoadOptions options;
  options.tip_link = "panda_link8";
  options.exclude_links = {"panda_hand"};
  const auto loaded = load_chain<double, 7>(kPanda, options);
  const auto built_in =
      conga::robots::franka_panda<double>(PandaEndEffector::flange, PandaVariant::arm_only);
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(loaded.joint(i).inertial.mass, built_in.joint(i).inertial.mass, 0.0);
    EXPECT_LE((loaded.joint(i).inertial.inertia - built_in.joint(i).inertial.inertia)
                  .cwiseAbs()
                  .maxCoeff(),
              0.0);
  }
  const Eigen::Matrix<double, 7, 1> q = conga::robots::franka_panda_home<double>();
  EXPECT_LE(pose_difference(loaded.end_effector(q), built_in.end_effector(q)), 1e-15);
}

TEST(LoadChain, DynamicChainMatchesDescription) {
  LoadOptions options;
  options.tip_link = "tool";
  const auto description = load_chain_description(kGood + "folding.urdf", options);
  const auto chain = load_chain<double>(kGood + "folding.urdf", options);
  ASSERT_EQ(chain.dof(), 2);
  EXPECT_EQ(chain.joint(1).type, conga::JointType::prismatic);
  EXPECT_EQ(chain.base_link(), "world");
  EXPECT_GE(chain.frame_index("sensor"), 0);
  EXPECT_GE(chain.frame_index("bracket"), 0);
  std::srand(5);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = Eigen::VectorXd::Random(2);
    const Eigen::Matrix4d expected = description.tip_pose(q).matrix();
    EXPECT_LE((conga::to_matrix(chain.end_effector(q)) - expected).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LE((conga::to_matrix(chain.frame_motor(q, "sensor")) -
               description.frame_pose("sensor", q).matrix())
                  .cwiseAbs()
                  .maxCoeff(),
              1e-14);
  }
}

TEST(LoadChain, FloatChainFromUrdf) {
  const auto chain = load_chain<float, 7>(kPanda, arm_hand_to("panda_hand_tcp"));
  const auto reference = load_chain<double, 7>(kPanda, arm_hand_to("panda_hand_tcp"));
  const Eigen::Matrix<double, 7, 1> q = conga::robots::franka_panda_home<double>();
  const Eigen::Matrix4d a = conga::to_matrix(chain.end_effector(q.cast<float>())).cast<double>();
  const Eigen::Matrix4d b = conga::to_matrix(reference.end_effector(q));
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(LoadChain, WrongJointCountOrNoJointIsALoadError) {
  try {
    (void)load_chain<double, 6>(kPanda, arm_hand_to("panda_hand_tcp"));
    FAIL() << "no exception";
  } catch (const LoadError& error) {
    EXPECT_EQ(error.source(), kPanda);
    EXPECT_EQ(error.element(), "chain panda_link0 -> panda_hand_tcp");
    EXPECT_NE(error.detail().find("has 7 movable joints, but a Chain<T, 6>"), std::string::npos)
        << error.what();
  }
  LoadOptions fixed_only;
  fixed_only.root_link = "panda_link8";
  fixed_only.tip_link = "panda_hand_tcp";
  EXPECT_THROW((void)load_chain<double>(kPanda, fixed_only), LoadError);
}

}  // namespace load_chain_test
