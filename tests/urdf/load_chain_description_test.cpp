#include <conga/urdf/load_chain_description.hpp>

#include <console_bridge/console.h>
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace load_chain_description_test {  // named: compiled with the module's other tests

using conga::urdf::ChainDescription;
using JointType = conga::urdf::JointDescription::Type;
using conga::urdf::load_chain_description;
using conga::urdf::load_chain_description_from_string;
using conga::urdf::LoadError;
using conga::urdf::LoadOptions;

constexpr double kPi = std::numbers::pi;

const std::string kPanda = std::string(CONGA_ROBOTS_DIR) + "/franka_panda/panda.urdf";
const std::string kGood = std::string(CONGA_TEST_DATA_DIR) + "/urdf/good/";
const std::string kBad = std::string(CONGA_TEST_DATA_DIR) + "/urdf/bad/";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// URDF origin: translation xyz, rotation R = Rz(yaw) Ry(pitch) Rx(roll) (fixed-axis rpy).
Eigen::Isometry3d urdf_pose(double x, double y, double z, double roll, double pitch, double yaw) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  out.translation() = Eigen::Vector3d(x, y, z);
  return out;
}

Eigen::Isometry3d rot_z(double angle) {
  return urdf_pose(0, 0, 0, 0, 0, angle);
}
Eigen::Isometry3d rot_x(double angle) {
  return urdf_pose(0, 0, 0, angle, 0, 0);
}
Eigen::Isometry3d trans(double x, double y, double z) {
  return urdf_pose(x, y, z, 0, 0, 0);
}

::testing::AssertionResult poses_near(const Eigen::Isometry3d& actual,
                                      const Eigen::Isometry3d& expected,
                                      double tolerance) {
  const double error = (actual.matrix() - expected.matrix()).cwiseAbs().maxCoeff();
  if (error <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "max |difference| " << error << " > " << tolerance << "\nactual:\n"
         << actual.matrix() << "\nexpected:\n"
         << expected.matrix();
}

LoadOptions panda_to_tcp() {
  LoadOptions options;
  options.tip_link = "panda_hand_tcp";
  return options;
}

LoadOptions panda_arm_hand() {  // the Pinocchio oracle's `arm_hand` variant
  LoadOptions options = panda_to_tcp();
  options.lock_joints = {{"panda_finger_joint1", 0.0}, {"panda_finger_joint2", 0.0}};
  return options;
}

// ================================================================================ Franka Panda ==

// franka_panda.md §1.2: joint origins (xyz, rpy) in the parent link frame; every axis is z.
struct PandaJointRow {
  const char* name;
  double x, y, z, roll, pitch, yaw;
  double lower, upper, velocity, effort;  // §3.1
};
constexpr PandaJointRow kPandaJoints[] = {
    {"panda_joint1", 0, 0, 0.333, 0, 0, 0, -2.8973, 2.8973, 2.1750, 87},
    {"panda_joint2", 0, 0, 0, -kPi / 2, 0, 0, -1.7628, 1.7628, 2.1750, 87},
    {"panda_joint3", 0, -0.316, 0, kPi / 2, 0, 0, -2.8973, 2.8973, 2.1750, 87},
    {"panda_joint4", 0.0825, 0, 0, kPi / 2, 0, 0, -3.0718, -0.0698, 2.1750, 87},
    {"panda_joint5", -0.0825, 0.384, 0, -kPi / 2, 0, 0, -2.8973, 2.8973, 2.6100, 12},
    {"panda_joint6", 0, 0, 0, kPi / 2, 0, 0, -0.0175, 3.7525, 2.6100, 12},
    {"panda_joint7", 0.088, 0, 0, kPi / 2, 0, 0, -2.8973, 2.8973, 2.6100, 12},
};

TEST(PandaUrdf, JointsMatchTheReferenceTable) {
  const ChainDescription panda = load_chain_description(kPanda, panda_to_tcp());
  EXPECT_EQ(panda.robot_name, "franka_panda");
  EXPECT_EQ(panda.root_link, "panda_link0");
  EXPECT_EQ(panda.tip_link, "panda_hand_tcp");
  ASSERT_EQ(panda.dof(), 7u);
  EXPECT_TRUE(poses_near(panda.base, Eigen::Isometry3d::Identity(), 0.0));
  for (std::size_t i = 0; i < 7; ++i) {
    const PandaJointRow& row = kPandaJoints[i];
    const auto& joint = panda.joints[i];
    SCOPED_TRACE(row.name);
    EXPECT_EQ(joint.name, row.name);
    EXPECT_EQ(joint.type, JointType::revolute);
    EXPECT_EQ(joint.parent_link, "panda_link" + std::to_string(i));
    EXPECT_EQ(joint.child_link, "panda_link" + std::to_string(i + 1));
    EXPECT_TRUE(poses_near(joint.origin,
                           urdf_pose(row.x, row.y, row.z, row.roll, row.pitch, row.yaw), 1e-15));
    EXPECT_EQ(joint.axis, Eigen::Vector3d::UnitZ());
    EXPECT_EQ(joint.limits.lower, row.lower);
    EXPECT_EQ(joint.limits.upper, row.upper);
    EXPECT_EQ(joint.limits.velocity, row.velocity);
    EXPECT_EQ(joint.limits.effort, row.effort);
  }
  // Flange 0.107 along z of link 7, hand turned −π/4, TCP 0.1034 along the hand's z.
  EXPECT_TRUE(
      poses_near(panda.tool, trans(0, 0, 0.107) * rot_z(-kPi / 4) * trans(0, 0, 0.1034), 1e-15));
  ASSERT_NE(panda.find_frame("panda_link8"), nullptr);
  EXPECT_EQ(panda.find_frame("panda_link8")->body, 6);
  EXPECT_TRUE(poses_near(panda.find_frame("panda_link8")->offset, trans(0, 0, 0.107), 0.0));
  ASSERT_NE(panda.find_frame("panda_hand"), nullptr);
  EXPECT_TRUE(poses_near(panda.find_frame("panda_hand")->offset,
                         trans(0, 0, 0.107) * rot_z(-kPi / 4), 1e-15));
}

// Craig / modified DH (franka_panda.md §1.1): ^{i-1}T_i = RotX(α) TransX(a) RotZ(q) TransZ(d).
Eigen::Isometry3d panda_flange_by_dh(const Eigen::VectorXd& q) {
  struct Row {
    double a, d, alpha;
  };
  constexpr Row rows[] = {{0, 0.333, 0},        {0, 0, -kPi / 2},           {0, 0.316, kPi / 2},
                          {0.0825, 0, kPi / 2}, {-0.0825, 0.384, -kPi / 2}, {0, 0, kPi / 2},
                          {0.088, 0, kPi / 2}};
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    const Row& row = rows[i];
    pose = pose * rot_x(row.alpha) * trans(row.a, 0, 0) * rot_z(q[i]) * trans(0, 0, row.d);
  }
  return pose * trans(0, 0, 0.107);
}

TEST(PandaUrdf, FlangeEqualsModifiedDhAtRandomConfigurations) {
  const ChainDescription panda = load_chain_description(kPanda, panda_to_tcp());
  std::srand(7);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd q = 3.0 * Eigen::VectorXd::Random(7);
    EXPECT_TRUE(poses_near(panda.frame_pose("panda_link8", q), panda_flange_by_dh(q), 1e-12));
  }
}

TEST(PandaUrdf, HomePoseOfFlangeAndTcp) {
  const ChainDescription panda = load_chain_description(kPanda, panda_to_tcp());
  Eigen::VectorXd home(7);
  home << 0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4;
  // franka_panda.md §2 gives these to 5 decimals.
  const Eigen::Isometry3d flange = panda.frame_pose("panda_link8", home);
  const Eigen::Isometry3d tcp = panda.tip_pose(home);
  EXPECT_TRUE(flange.translation().isApprox(Eigen::Vector3d(0.30689, 0, 0.59028), 1e-5))
      << flange.translation().transpose();
  EXPECT_NEAR((tcp.translation() - Eigen::Vector3d(0.30689, 0, 0.48688)).norm(), 0.0, 1e-5);
  EXPECT_NEAR((tcp.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-12);
}

TEST(PandaUrdf, FingersOffThePathAreUnmodelledUnlessLocked) {
  const ChainDescription free_fingers = load_chain_description(kPanda, panda_to_tcp());
  EXPECT_EQ(free_fingers.unmodelled_links,
            (std::vector<std::string>{"panda_leftfinger", "panda_rightfinger"}));
  EXPECT_NEAR(free_fingers.joints[6].body.mass, 0.735522 + 0.73, 1e-15);
  EXPECT_NEAR(free_fingers.moving_mass(), 16.062132 + 0.73, 1e-12);

  const ChainDescription locked = load_chain_description(kPanda, panda_arm_hand());
  EXPECT_TRUE(locked.unmodelled_links.empty());
  // The oracle's arm_hand variant: 16.822132 kg moving.
  EXPECT_NEAR(locked.moving_mass(), 16.822132, 1e-12);
  EXPECT_EQ(locked.joints[6].body.links,
            (std::vector<std::string>{"panda_link7", "panda_link8", "panda_hand", "panda_hand_tcp",
                                      "panda_leftfinger", "panda_rightfinger"}));
  EXPECT_NEAR(locked.base_body.mass, 0.629769, 1e-15);
  EXPECT_EQ(locked.base_body.links, (std::vector<std::string>{"panda_link0"}));
}

TEST(PandaUrdf, ArmOnlyByExcludingTheHand) {
  LoadOptions options;
  options.tip_link = "panda_link8";
  options.exclude_links = {"panda_hand"};
  const ChainDescription arm = load_chain_description(kPanda, options);
  EXPECT_NEAR(arm.moving_mass(), 16.062132, 1e-12);  // the oracle's arm_only variant
  EXPECT_TRUE(poses_near(arm.tool, trans(0, 0, 0.107), 0.0));
  EXPECT_EQ(arm.unmodelled_links.size(), 4u);  // hand, its TCP and both fingers
  EXPECT_EQ(arm.find_frame("panda_hand"), nullptr);
}

// The hand and both fingers welded to link 7, computed independently: inertia about the link-7
// origin summed over parts, then moved to the common centre of mass.
TEST(PandaUrdf, HandAndFingerInertiaMergedIntoLinkSeven) {
  const ChainDescription panda = load_chain_description(kPanda, panda_arm_hand());
  struct Part {
    double mass;
    Eigen::Isometry3d frame;  // part frame in link 7
    Eigen::Vector3d com;      // in the part frame
    Eigen::Vector3d diagonal;
    Eigen::Vector3d off_diagonal;  // xy, xz, yz
  };
  const Eigen::Isometry3d hand = trans(0, 0, 0.107) * rot_z(-kPi / 4);
  const std::vector<Part> parts = {
      {0.735522,
       Eigen::Isometry3d::Identity(),
       {1.0517e-02, -4.252e-03, 6.1597e-02},
       {1.2516e-02, 1.0027e-02, 4.8150e-03},
       {-4.2800e-04, -1.1960e-03, -7.4100e-04}},
      {0.73, hand, {-0.01, 0, 0.03}, {0.001, 0.0025, 0.0017}, {0, 0, 0}},
      {0.015, hand * trans(0, 0, 0.0584), {0, 0, 0}, {2.375e-06, 2.375e-06, 7.5e-07}, {0, 0, 0}},
      {0.015, hand * trans(0, 0, 0.0584), {0, 0, 0}, {2.375e-06, 2.375e-06, 7.5e-07}, {0, 0, 0}},
  };
  double mass = 0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d about_origin = Eigen::Matrix3d::Zero();
  const auto point_inertia = [](double m, const Eigen::Vector3d& c) -> Eigen::Matrix3d {
    return m * (c.dot(c) * Eigen::Matrix3d::Identity() - c * c.transpose());
  };
  for (const Part& part : parts) {
    Eigen::Matrix3d tensor;
    tensor << part.diagonal[0], part.off_diagonal[0], part.off_diagonal[1],  //
        part.off_diagonal[0], part.diagonal[1], part.off_diagonal[2],        //
        part.off_diagonal[1], part.off_diagonal[2], part.diagonal[2];
    const Eigen::Matrix3d r = part.frame.linear();
    const Eigen::Vector3d c = part.frame * part.com;
    mass += part.mass;
    first_moment += part.mass * c;
    about_origin += r * tensor * r.transpose() + point_inertia(part.mass, c);
  }
  const Eigen::Vector3d com = first_moment / mass;
  const Eigen::Matrix3d about_com = about_origin - point_inertia(mass, com);

  const auto& body = panda.joints[6].body;
  EXPECT_NEAR(body.mass, 1.495522, 1e-15);
  EXPECT_NEAR((body.com - com).norm(), 0.0, 1e-15);
  EXPECT_NEAR((body.inertia - about_com).cwiseAbs().maxCoeff(), 0.0, 1e-15) << body.inertia;
}

TEST(PandaUrdf, LockingTheLeadingFingerLocksItsMimic) {
  LoadOptions options = panda_to_tcp();
  options.lock_joints = {{"panda_finger_joint1", 0.03}};
  const ChainDescription panda = load_chain_description(kPanda, options);
  ASSERT_NE(panda.find_frame("panda_rightfinger"), nullptr);
  const Eigen::Isometry3d hand = trans(0, 0, 0.107) * rot_z(-kPi / 4);
  EXPECT_TRUE(poses_near(panda.find_frame("panda_leftfinger")->offset,
                         hand * trans(0, 0, 0.0584) * trans(0, 0.03, 0), 1e-15));
  EXPECT_TRUE(poses_near(panda.find_frame("panda_rightfinger")->offset,
                         hand * trans(0, 0, 0.0584) * trans(0, -0.03, 0), 1e-15));
}

// ======================================================================== options and sources ==

TEST(LoadChainDescription, StringAndFileGiveTheSameChain) {
  const ChainDescription from_file = load_chain_description(kPanda, panda_arm_hand());
  const ChainDescription from_text =
      load_chain_description_from_string(read_text(kPanda), panda_arm_hand());
  EXPECT_EQ(from_file.source, kPanda);
  EXPECT_EQ(from_text.source, "<string>");
  ASSERT_EQ(from_text.dof(), from_file.dof());
  EXPECT_EQ(from_text.joint_names(), from_file.joint_names());
  for (std::size_t i = 0; i < from_file.dof(); ++i) {
    EXPECT_TRUE(poses_near(from_text.joints[i].origin, from_file.joints[i].origin, 0.0));
    EXPECT_EQ(from_text.joints[i].body.inertia, from_file.joints[i].body.inertia);
  }
  EXPECT_TRUE(poses_near(from_text.tool, from_file.tool, 0.0));

  const ChainDescription named =
      load_chain_description_from_string(read_text(kPanda), panda_arm_hand(), "memory:panda");
  EXPECT_EQ(named.source, "memory:panda");
}

TEST(LoadChainDescription, ErrorsFromStringsNameTheGivenSource) {
  try {
    (void)load_chain_description_from_string("<robot name='r'><link name='a'/>", {});
    FAIL() << "no exception";
  } catch (const LoadError& error) {
    EXPECT_EQ(error.source(), "<string>");
    EXPECT_EQ(error.element(), "XML");
    EXPECT_EQ(std::string(error.what()).rfind("<string>: XML: ", 0), 0u) << error.what();
  }
  try {
    (void)load_chain_description_from_string("", {}, "my buffer");
    FAIL() << "no exception";
  } catch (const LoadError& error) {
    EXPECT_EQ(error.source(), "my buffer");
  }
}

TEST(LoadChainDescription, RootAndTipSelectASubChain) {
  LoadOptions options;
  options.root_link = "panda_link2";
  options.tip_link = "panda_link5";
  const ChainDescription middle = load_chain_description(kPanda, options);
  EXPECT_EQ(middle.joint_names(),
            (std::vector<std::string>{"panda_joint3", "panda_joint4", "panda_joint5"}));
  EXPECT_TRUE(poses_near(middle.base, Eigen::Isometry3d::Identity(), 0.0));
  EXPECT_TRUE(poses_near(middle.tool, Eigen::Isometry3d::Identity(), 0.0));
  EXPECT_NEAR(middle.base_body.mass, 0.646926, 1e-15);  // link 2 only: the root does not move
  // Bodies below the tip ride on the last body: links 6, 7, hand... are behind movable joints.
  EXPECT_EQ(middle.unmodelled_links.size(), 7u);

  LoadOptions flange;
  flange.root_link = "panda_link7";
  flange.tip_link = "panda_hand";
  const ChainDescription fixed_only = load_chain_description(kPanda, flange);
  EXPECT_EQ(fixed_only.dof(), 0u);
  EXPECT_TRUE(poses_near(fixed_only.base, trans(0, 0, 0.107) * rot_z(-kPi / 4), 1e-15));
  EXPECT_TRUE(poses_near(fixed_only.tip_pose(Eigen::VectorXd(0)), fixed_only.base, 0.0));
}

TEST(LoadChainDescription, DefaultTipIsTheOnlyLeaf) {
  LoadOptions options;
  options.exclude_links = {"panda_leftfinger", "panda_rightfinger"};
  const ChainDescription panda = load_chain_description(kPanda, options);
  EXPECT_EQ(panda.tip_link, "panda_hand_tcp");
  EXPECT_EQ(panda.dof(), 7u);
}

TEST(LoadChainDescription, LockingAJointOnThePathFoldsIt) {
  const ChainDescription full = load_chain_description(kPanda, panda_to_tcp());
  LoadOptions options = panda_to_tcp();
  options.lock_joints = {{"panda_joint4", -1.0}};
  const ChainDescription locked = load_chain_description(kPanda, options);
  ASSERT_EQ(locked.dof(), 6u);
  EXPECT_EQ(locked.joints[3].name, "panda_joint5");
  Eigen::VectorXd q7(7);
  q7 << 0.1, -0.2, 0.3, -1.0, 0.5, 1.2, -0.7;
  Eigen::VectorXd q6(6);
  q6 << 0.1, -0.2, 0.3, 0.5, 1.2, -0.7;
  EXPECT_TRUE(poses_near(locked.tip_pose(q6), full.tip_pose(q7), 1e-15));
  // Link 4 now rides on joint 3's body, with the mass of links 3 and 4 together.
  EXPECT_NEAR(locked.joints[2].body.mass, 3.228604 + 3.587895, 1e-14);
}

TEST(LoadChainDescription, BadOptionsNameTheOption) {
  const auto expect_option_error = [](const LoadOptions& options, const std::string& element,
                                      const std::string& detail) {
    try {
      (void)load_chain_description(kPanda, options);
      ADD_FAILURE() << "no exception for " << element;
    } catch (const LoadError& error) {
      EXPECT_EQ(error.source(), kPanda);
      EXPECT_NE(error.element().find(element), std::string::npos) << error.what();
      EXPECT_NE(error.detail().find(detail), std::string::npos) << error.what();
    }
  };
  LoadOptions unknown_root;
  unknown_root.root_link = "panda_link99";
  expect_option_error(unknown_root, "option root_link", "'panda_link99'");
  LoadOptions unknown_tip;
  unknown_tip.tip_link = "gripper";
  expect_option_error(unknown_tip, "option tip_link", "'gripper'");
  LoadOptions upside_down;
  upside_down.root_link = "panda_link5";
  upside_down.tip_link = "panda_link2";
  expect_option_error(upside_down, "option tip_link", "no path from root link 'panda_link5'");
  LoadOptions sideways = panda_to_tcp();
  sideways.root_link = "panda_leftfinger";
  expect_option_error(sideways, "option tip_link", "no path");
  LoadOptions several_leaves;
  expect_option_error(several_leaves, "option tip_link",
                      "3 leaves ('panda_hand_tcp', 'panda_leftfinger', 'panda_rightfinger')");
  LoadOptions lock_unknown = panda_to_tcp();
  lock_unknown.lock_joints = {{"panda_joint9", 0.0}};
  expect_option_error(lock_unknown, "option lock_joints", "'panda_joint9'");
  LoadOptions lock_fixed = panda_to_tcp();
  lock_fixed.lock_joints = {{"panda_joint8", 0.0}};
  expect_option_error(lock_fixed, "option lock_joints", "not a revolute");
  LoadOptions lock_outside = panda_to_tcp();
  lock_outside.lock_joints = {{"panda_joint4", 0.0}};
  expect_option_error(lock_outside, "option lock_joints", "outside its limits");
  LoadOptions lock_nan = panda_to_tcp();
  lock_nan.lock_joints = {{"panda_joint1", std::nan("")}};
  expect_option_error(lock_nan, "option lock_joints", "not finite");
  LoadOptions exclude_path = panda_to_tcp();
  exclude_path.exclude_links = {"panda_link4"};
  expect_option_error(exclude_path, "option exclude_links", "on the path");
  LoadOptions exclude_unknown = panda_to_tcp();
  exclude_unknown.exclude_links = {"panda_link44"};
  expect_option_error(exclude_unknown, "option exclude_links", "'panda_link44'");
  LoadOptions exclude_root = panda_to_tcp();
  exclude_root.exclude_links = {"panda_link0"};
  expect_option_error(exclude_root, "option exclude_links", "root link");
}

// ====================================================================== folding fixed joints ==

TEST(LoadChainDescription, FixedJointsFoldIntoNeighbouringOrigins) {
  const std::string file = kGood + "folding.urdf";
  LoadOptions options;
  options.tip_link = "tool";
  const ChainDescription chain = load_chain_description(file, options);
  ASSERT_EQ(chain.joint_names(), (std::vector<std::string>{"shoulder", "slide"}));
  const Eigen::Isometry3d mount = urdf_pose(0.1, -0.2, 0.3, 0.1, 0.2, 0.3);
  const Eigen::Isometry3d shoulder = urdf_pose(0, 0, 0.5, 0, 0.4, 0);
  const Eigen::Isometry3d elbow_offset = urdf_pose(0.25, 0, 0, -0.5, 0, 1.0);
  const Eigen::Isometry3d bracket_turn = urdf_pose(0, 0.05, 0, 0, 0, -0.7);
  const Eigen::Isometry3d slide = urdf_pose(0.02, 0.03, 0.04, 0.3, -0.2, 0.1);
  const Eigen::Isometry3d tool_mount = urdf_pose(0, 0, 0.12, 3.14159, 0, 0);

  EXPECT_TRUE(poses_near(chain.base, mount, 1e-15));
  EXPECT_TRUE(poses_near(chain.joints[0].origin, shoulder, 1e-15));
  EXPECT_TRUE(poses_near(chain.joints[1].origin, elbow_offset * bracket_turn * slide, 1e-15));
  EXPECT_TRUE(poses_near(chain.tool, tool_mount, 1e-15));
  EXPECT_EQ(chain.joints[0].axis, Eigen::Vector3d::UnitZ());  // "0 0 2" normalised
  EXPECT_NEAR((chain.joints[1].axis - Eigen::Vector3d(1, 1, 0) / std::sqrt(2.0)).norm(), 0, 1e-16);
  EXPECT_EQ(chain.joints[1].type, JointType::prismatic);
  EXPECT_EQ(chain.joints[1].limits.upper, 0.3);

  // Every link frame by hand at one configuration.
  const double q1 = 0.7;
  const double q2 = 0.11;
  Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
  turn.linear() = Eigen::AngleAxisd(q1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Isometry3d push = Eigen::Isometry3d::Identity();
  push.translation() = q2 * Eigen::Vector3d(1, 1, 0) / std::sqrt(2.0);
  const Eigen::Isometry3d upper = mount * shoulder * turn;
  const Eigen::Isometry3d slider = upper * elbow_offset * bracket_turn * slide * push;
  const Eigen::Vector2d q(q1, q2);
  EXPECT_TRUE(poses_near(chain.tip_pose(q), slider * tool_mount, 1e-15));
  EXPECT_TRUE(poses_near(chain.frame_pose("bracket", q), upper * elbow_offset, 1e-15));
  EXPECT_TRUE(poses_near(chain.frame_pose("sensor", q), upper * trans(0, 0.1, 0), 1e-15));
  EXPECT_TRUE(poses_near(chain.frame_pose("world", q), Eigen::Isometry3d::Identity(), 0.0));
  EXPECT_EQ(chain.unmodelled_links, (std::vector<std::string>{"flap"}));
}

TEST(LoadChainDescription, ContinuousJointHasUnboundedPosition) {
  LoadOptions options;
  options.tip_link = "flap";
  const ChainDescription chain = load_chain_description(kGood + "folding.urdf", options);
  ASSERT_EQ(chain.dof(), 3u);
  const auto& flap = chain.joints[2];
  EXPECT_EQ(flap.type, JointType::continuous);
  EXPECT_TRUE(std::isinf(flap.limits.lower) && flap.limits.lower < 0);
  EXPECT_TRUE(std::isinf(flap.limits.upper) && flap.limits.upper > 0);
  EXPECT_TRUE(std::isinf(flap.limits.velocity));
  EXPECT_TRUE(std::isinf(flap.limits.effort));
}

// ============================================================================ inertia merging ==

TEST(LoadChainDescription, InertiaMergeMatchesHandComputation) {
  LoadOptions options;
  options.tip_link = "carrier";
  const ChainDescription chain = load_chain_description(kGood + "inertia_merge.urdf", options);
  ASSERT_EQ(chain.dof(), 1u);
  const auto& body = chain.joints[0].body;
  // Worked out in the comment of inertia_merge.urdf.
  EXPECT_NEAR(body.mass, 2.0, 1e-15);
  EXPECT_NEAR((body.com - Eigen::Vector3d(0.5, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((body.inertia - Eigen::Vector3d(3, 2.5, 4.5).asDiagonal().toDenseMatrix())
                  .cwiseAbs()
                  .maxCoeff(),
              0.0, 1e-15)
      << body.inertia;
  EXPECT_EQ(body.links, (std::vector<std::string>{"carrier", "payload"}));
  EXPECT_EQ(chain.unmodelled_links, (std::vector<std::string>{"ballast"}));
  EXPECT_NEAR(chain.base_body.mass, 5.0, 0.0);
  EXPECT_NEAR((chain.base_body.com - Eigen::Vector3d(0, 0, -0.1)).norm(), 0.0, 1e-17);
}

TEST(LoadChainDescription, LockedBodyWithTurnedInertialFrameIsMerged) {
  LoadOptions options;
  options.tip_link = "carrier";
  options.lock_joints = {{"ballast_pivot", 0.3}};
  const ChainDescription chain = load_chain_description(kGood + "inertia_merge.urdf", options);
  const auto& body = chain.joints[0].body;

  // The ballast's inertial frame, seen from the carrier.
  const Eigen::Isometry3d ballast_link = trans(0, 0.5, 0) * rot_x(0.3);
  const Eigen::Isometry3d inertial_frame = ballast_link * urdf_pose(0.1, 0.2, 0.3, 0.3, -0.4, 0.5);
  Eigen::Matrix3d ballast_tensor;
  ballast_tensor << 0.02, 0.001, -0.002, 0.001, 0.03, 0.003, -0.002, 0.003, 0.025;
  const Eigen::Matrix3d r = inertial_frame.linear();
  const Eigen::Vector3d ballast_com = inertial_frame.translation();
  // Parts: carrier+payload (already checked: m 2 at (0.5,0,0), diag(3,2.5,4.5)) and the ballast.
  const double mass = 2.0 + 0.5;
  const Eigen::Vector3d com = (2.0 * Eigen::Vector3d(0.5, 0, 0) + 0.5 * ballast_com) / mass;
  const auto shift = [](double m, const Eigen::Vector3d& d) -> Eigen::Matrix3d {
    return m * (d.dot(d) * Eigen::Matrix3d::Identity() - d * d.transpose());
  };
  const Eigen::Matrix3d expected = Eigen::Vector3d(3, 2.5, 4.5).asDiagonal().toDenseMatrix() +
                                   shift(2.0, Eigen::Vector3d(0.5, 0, 0) - com) +
                                   r * ballast_tensor * r.transpose() +
                                   shift(0.5, ballast_com - com);
  EXPECT_NEAR(body.mass, mass, 1e-15);
  EXPECT_NEAR((body.com - com).norm(), 0.0, 1e-15);
  EXPECT_NEAR((body.inertia - expected).cwiseAbs().maxCoeff(), 0.0, 1e-15) << body.inertia;
  EXPECT_TRUE(chain.unmodelled_links.empty());
}

// ================================================================= the malformed-URDF corpus ==
// One test per file of tests/data/urdf/bad/: the message must name the file and the element.

void expect_bad(const std::string& file,
                const std::string& element,
                const std::string& detail,
                const LoadOptions& options = {}) {
  const std::string path = kBad + file;
  try {
    (void)load_chain_description(path, options);
    ADD_FAILURE() << path << " loaded without error";
  } catch (const LoadError& error) {
    const std::string what = error.what();
    EXPECT_EQ(error.source(), path);
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
    EXPECT_NE(error.element().find(element), std::string::npos)
        << "element '" << error.element() << "' does not contain '" << element << "'\n"
        << what;
    EXPECT_NE(error.detail().find(detail), std::string::npos)
        << "detail does not contain '" << detail << "'\n"
        << what;
  } catch (const std::exception& error) {
    ADD_FAILURE() << path << " threw something other than LoadError: " << error.what();
  }
}

TEST(BadUrdf, NotXml) {
  expect_bad("not_xml.urdf", "XML", "not well-formed XML");
}
TEST(BadUrdf, Truncated) {
  expect_bad("truncated.urdf", "XML", "not well-formed XML");
}
TEST(BadUrdf, NotARobot) {
  expect_bad("not_a_robot.urdf", "<robot>", "found <sdf>");
}
TEST(BadUrdf, NoLinks) {
  expect_bad("no_links.urdf", "<robot>", "No link elements");
}
TEST(BadUrdf, DeepNesting) {
  expect_bad("deep_nesting.urdf", "XML", "nested deeper than 256");
}
TEST(BadUrdf, FloatingJointOnPath) {
  expect_bad("floating_joint.urdf", "joint 'free_flyer' (line 6)", "floating joint on the path");
}
TEST(BadUrdf, PlanarJointOnPath) {
  expect_bad("planar_joint.urdf", "joint 'glide'", "planar joint on the path");
}
TEST(BadUrdf, MimicJointOnPath) {
  expect_bad("mimic_on_path.urdf", "joint 'follower'", "mimics joint 'leader'");
}
TEST(BadUrdf, NanInertia) {
  expect_bad("nan_inertia.urdf", "link 'arm'", "inertia element ixx is not a valid double");
}
TEST(BadUrdf, NegativeMass) {
  expect_bad("negative_mass.urdf", "link 'arm'", "negative mass");
}
TEST(BadUrdf, IndefiniteInertia) {
  expect_bad("indefinite_inertia.urdf", "link 'arm'", "not positive semi-definite");
}
TEST(BadUrdf, TriangleInequality) {
  expect_bad("triangle_inequality.urdf", "link 'arm'", "triangle inequality");
}
TEST(BadUrdf, ZeroAxis) {
  expect_bad("zero_axis.urdf", "joint 'spin'", "zero vector");
}
TEST(BadUrdf, NanOrigin) {
  expect_bad("nan_origin.urdf", "joint 'j1'", "[nan]");
}
TEST(BadUrdf, DuplicateLink) {
  expect_bad("duplicate_link.urdf", "link 'arm'", "not unique");
}
TEST(BadUrdf, TwoParents) {
  expect_bad("two_parents.urdf", "link 'elbow'", "child of two joints, 'j2' and 'shortcut'");
}
TEST(BadUrdf, Cycle) {
  expect_bad("cycle.urdf", "link 'ring_", "cycle");
}
TEST(BadUrdf, SelfLoop) {
  expect_bad("self_loop.urdf", "joint 'twist'", "to itself");
}
TEST(BadUrdf, SeveralLeaves) {
  expect_bad("several_leaves.urdf", "option tip_link", "('left_hand', 'right_hand')");
}
TEST(BadUrdf, MissingLimits) {
  expect_bad("missing_limits.urdf", "joint 'j1'", "does not specify limits");
}
TEST(BadUrdf, InvertedLimits) {
  expect_bad("inverted_limits.urdf", "joint 'j1'", "lower 1.5 is above upper -1.5");
}
TEST(BadUrdf, NegativeVelocity) {
  expect_bad("negative_velocity.urdf", "joint 'j1'", "negative velocity");
}
TEST(BadUrdf, UnknownJointType) {
  expect_bad("unknown_joint_type.urdf", "joint 'j1'", "no known type [spherical]");
}
TEST(BadUrdf, MissingChildLink) {
  expect_bad("missing_child_link.urdf", "joint 'j1'", "child link [forearm]");
}

// ======================================================================= files and robustness ==

TEST(LoadChainDescription, MissingFileOrDirectory) {
  const std::string missing = kBad + "does_not_exist.urdf";
  try {
    (void)load_chain_description(missing);
    FAIL() << "no exception";
  } catch (const LoadError& error) {
    EXPECT_STREQ(error.what(), (missing + ": file: does not exist").c_str());
  }
  try {
    (void)load_chain_description(kBad);
    FAIL() << "no exception";
  } catch (const LoadError& error) {
    EXPECT_EQ(error.element(), "file");
    EXPECT_EQ(error.detail(), "is a directory");
  }
}

TEST(LoadChainDescription, HostileStringsGiveErrorsNotCrashes) {
  // 10^5 nested elements overflow TinyXML's recursion; the depth scan stops them first.
  std::string deep = "<robot name='r'><link name='a'/>";
  for (int i = 0; i < 100000; ++i) deep += "<a>";
  EXPECT_THROW((void)load_chain_description_from_string(deep), LoadError);
  std::string hidden = "<robot name='r'>";  // a start tag whose '>' hides in quotes counts
  for (int i = 0; i < 100000; ++i) hidden += "<a b='/>'>";
  EXPECT_THROW((void)load_chain_description_from_string(hidden), LoadError);
  EXPECT_THROW((void)load_chain_description_from_string(std::string("<robot\0>", 8)), LoadError);
  EXPECT_THROW((void)load_chain_description_from_string(""), LoadError);
  EXPECT_THROW((void)load_chain_description_from_string("<robot name='r'/>"), LoadError);
  EXPECT_THROW((void)load_chain_description_from_string("<robot name='r' version='x.y'/>"),
               LoadError);
  // Finite but enormous numbers must not turn into Inf or NaN unnoticed.
  const std::string huge =
      "<robot name='r'><link name='a'/><link name='b'/><link name='c'/>"
      "<joint name='f' type='fixed'><parent link='a'/><child link='b'/>"
      "<origin xyz='1e308 0 0'/></joint>"
      "<joint name='g' type='fixed'><parent link='b'/><child link='c'/>"
      "<origin xyz='1e308 0 0'/></joint></robot>";
  EXPECT_THROW((void)load_chain_description_from_string(huge), LoadError);
}

TEST(LoadChainDescription, UrdfdomConsoleOutputIsCapturedAndHandlerRestored) {
  console_bridge::OutputHandler* before = console_bridge::getOutputHandler();
  const console_bridge::LogLevel level_before = console_bridge::getLogLevel();
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  EXPECT_THROW((void)load_chain_description(kBad + "nan_origin.urdf"), LoadError);
  EXPECT_THROW((void)load_chain_description(kBad + "duplicate_link.urdf"), LoadError);
  const std::string out = ::testing::internal::GetCapturedStdout();
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
  EXPECT_EQ(console_bridge::getOutputHandler(), before);
  EXPECT_EQ(console_bridge::getLogLevel(), level_before);
}

TEST(LoadChainDescription, ConcurrentLoadsAreSafe) {
  std::vector<std::thread> threads;
  std::vector<int> good(4, 0);
  std::vector<int> bad(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 10; ++i) {
        if (load_chain_description(kPanda, panda_arm_hand()).dof() == 7) ++good[t];
        try {
          (void)load_chain_description(kBad + "nan_inertia.urdf");
        } catch (const LoadError& error) {
          if (error.element().find("link 'arm'") != std::string::npos) ++bad[t];
        }
      }
    });
  }
  for (auto& thread : threads) thread.join();
  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(good[t], 10);
    EXPECT_EQ(bad[t], 10);
  }
}

// ---- issue 17: corners that were accepted without a word
// ------------------------------------------

/// A three-joint chain a → b → c → d whose first joint's axis is `axis`; joint `follower` mimics
/// `leader` with the given multiplier.
std::string corner_urdf(const std::string& axis, double multiplier, const std::string& tail = "") {
  return "<robot name='r'>\n"
         "  <link name='a'/><link name='b'/><link name='c'/><link name='d'/>\n"
         "  <joint name='leader' type='revolute'><parent link='a'/><child link='b'/>\n"
         "    <axis xyz='" +
         axis +
         "'/><limit lower='-1' upper='1' velocity='1' effort='1'/></joint>\n"
         "  <joint name='follower' type='revolute'><parent link='b'/><child link='c'/>\n"
         "    <axis xyz='0 0 1'/><limit lower='-1' upper='1' velocity='1' effort='1'/>\n"
         "    <mimic joint='leader' multiplier='" +
         std::to_string(multiplier) +
         "' offset='0'/></joint>\n"
         "  <joint name='free' type='revolute'><parent link='c'/><child link='d'/>\n"
         "    <axis xyz='0 1 0'/><limit lower='-1' upper='1' velocity='1' effort='1'/></joint>\n"
         "</robot>\n" +
         tail;
}

void expect_load_error(const std::string& xml,
                       const LoadOptions& options,
                       const std::string& element,
                       const std::string& detail) {
  try {
    (void)load_chain_description_from_string(xml, options);
    ADD_FAILURE() << "loaded without error:\n" << xml;
  } catch (const LoadError& error) {
    EXPECT_NE(error.element().find(element), std::string::npos) << error.what();
    EXPECT_NE(error.detail().find(detail), std::string::npos) << error.what();
  }
}

TEST(LoadChainDescriptionCorners, AHugeAxisIsNormalisedNotZeroed) {
  // Regression (issue 17): "1e308 1e308 0" became (0, 0, 0): its length overflowed. The leader is
  // locked (its rotation about the axis is folded into the next origin) and so is its follower;
  // the tip pose then shows which axis was used. An axis shorter than 1e-12 stays an error.
  LoadOptions options;
  options.lock_joints = {{"leader", 0.25}};
  const ChainDescription plain =
      load_chain_description_from_string(corner_urdf("1 1 0", 1.0), options);
  const ChainDescription huge =
      load_chain_description_from_string(corner_urdf("1e308 1e308 0", 1.0), options);
  Eigen::VectorXd q(1);
  q << 0.3;
  EXPECT_TRUE(poses_near(huge.tip_pose(q), plain.tip_pose(q), 1e-15));
  expect_load_error(corner_urdf("1e-300 1e-300 0", 1.0), options, "joint 'leader'",
                    "<axis> is the zero vector");
}

TEST(LoadChainDescriptionCorners, AMimicFollowerLockedOutsideItsLimitsIsAnError) {
  // Regression (issue 17): leader locked at 0.8 with multiplier 2 held the follower at 1.6,
  // outside its limits [-1, 1].
  LoadOptions options;
  options.lock_joints = {{"leader", 0.8}};
  expect_load_error(corner_urdf("0 0 1", 2.0), options, "joint 'follower'", "outside its limits");
  options.lock_joints = {{"leader", 0.4}};
  EXPECT_NO_THROW((void)load_chain_description_from_string(corner_urdf("0 0 1", 2.0), options));
}

TEST(LoadChainDescriptionCorners, OnlyOneTopLevelRobotAndNothingAfterIt) {
  // Regression (issue 17): a second <robot> element or trailing garbage was ignored.
  LoadOptions options;
  options.lock_joints = {{"leader", 0.2}};
  EXPECT_NO_THROW((void)load_chain_description_from_string(
      "<?xml version='1.0'?>\n<!-- a comment -->\n" + corner_urdf("0 0 1", 1.0, "<!-- after -->\n"),
      options));
  expect_load_error(corner_urdf("0 0 1", 1.0, "<robot name='second'/>\n"), options, "<robot>",
                    "a second top-level element <robot> (line 11)");
  expect_load_error("<other/>\n" + corner_urdf("0 0 1", 1.0), options, "<robot>",
                    "a second top-level element <other>");
  expect_load_error(corner_urdf("0 0 1", 1.0, "trailing garbage\n"), options, "<robot>",
                    "text after the <robot> element (line 11)");
}

TEST(LoadChainDescriptionCorners, AFifoIsRefusedInsteadOfBlocking) {
  // Regression (issue 17): opening a FIFO blocked forever waiting for a writer.
  const std::string fifo = ::testing::TempDir() + "conga_urdf_fifo_" + std::to_string(::getpid());
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  try {
    (void)load_chain_description(fifo);
    ADD_FAILURE() << "no exception";
  } catch (const LoadError& error) {
    EXPECT_EQ(error.element(), "file");
    EXPECT_NE(error.detail().find("not a regular file"), std::string::npos) << error.what();
  }
  ::unlink(fifo.c_str());
  try {
    (void)load_chain_description("/dev/zero");
    ADD_FAILURE() << "no exception";
  } catch (const LoadError& error) {
    EXPECT_NE(error.detail().find("not a regular file"), std::string::npos) << error.what();
  }
}

}  // namespace load_chain_description_test
