// The robot files we ship (robots/franka_panda/panda.urdf, robots/dual_panda/dual_panda_rig.urdf)
// against independent references:
//  - the Pinocchio oracle (tests/data/panda_pinocchio_reference.json): frame poses of link 7,
//    flange, hand and TCP and the link poses, at all five configurations, for both variants; and,
//    to check the merged inertials the loader hands to the dynamics module, the gravity torque and
//    the mass matrix computed here from the loaded mass data with plain Eigen (Jacobian sums);
//  - the numbers of franka_panda.md §6 and the built-in rig for the dual-arm file.
// Everything here uses plain Eigen on the ChainDescription, not the kinematics module.
#include <conga/urdf/load_chain_description.hpp>

#include <gtest/gtest.h>
#include <conga/algebra/eigen.hpp>
#include <conga/robots/dual_panda_rig.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <vector>

namespace robot_files_test {  // named: compiled with the module's other tests

using conga::urdf::ChainDescription;
using conga::urdf::load_chain_description;
using conga::urdf::LoadOptions;
using nlohmann::json;

const std::string kPanda = std::string(CONGA_ROBOTS_DIR) + "/franka_panda/panda.urdf";
const std::string kRig = std::string(CONGA_ROBOTS_DIR) + "/dual_panda/dual_panda_rig.urdf";
const std::string kOracle = std::string(CONGA_TEST_DATA_DIR) + "/panda_pinocchio_reference.json";

const json& oracle() {
  static const json data = [] {
    std::ifstream in(kOracle);
    if (!in) throw std::runtime_error("cannot open " + kOracle);
    return json::parse(in);
  }();
  return data;
}

Eigen::MatrixXd matrix_from_rows(const json& rows) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(rows.size()),
                      static_cast<Eigen::Index>(rows.at(0).size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      out(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c].get<double>();
    }
  }
  return out;
}

Eigen::VectorXd vector_from(const json& values) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) {
    out[static_cast<Eigen::Index>(i)] = values[i].get<double>();
  }
  return out;
}

// How each oracle variant is read out of our URDF (see robots/franka_panda/README.md).
ChainDescription load_variant(const std::string& variant) {
  LoadOptions options;
  if (variant == "arm_hand") {
    // Pinocchio's buildReducedModel with both fingers locked at q = 0: the fingers ride on the
    // hand, the hand on the flange, the flange on link 7.
    options.tip_link = "panda_hand_tcp";
    options.lock_joints = {{"panda_finger_joint1", 0.0}, {"panda_finger_joint2", 0.0}};
  } else {
    // The oracle removed hand, TCP and fingers from the URDF; excluding the hand does the same.
    options.tip_link = "panda_link8";
    options.exclude_links = {"panda_hand"};
  }
  return load_chain_description(kPanda, options);
}

// Rigid-body gravity torque and mass matrix of a revolute chain from its bodies' mass data, with
// the world-frame Jacobians of each body's centre of mass: column k of body i (k ≤ i) is
// z_k × (c_i − o_k) (linear) and z_k (angular). g(q) = −Σ_i m_i J_v,iᵀ g_world;
// M(q) = Σ_i m_i J_v,iᵀ J_v,i + J_ω,iᵀ R_i I_i R_iᵀ J_ω,i.
struct RigidBodyTerms {
  Eigen::VectorXd gravity_torque;
  Eigen::MatrixXd mass_matrix;
};

RigidBodyTerms rigid_body_terms(const ChainDescription& chain, const Eigen::VectorXd& q) {
  const Eigen::Index n = static_cast<Eigen::Index>(chain.dof());
  const std::vector<Eigen::Isometry3d> bodies = chain.body_poses(q);
  const Eigen::Vector3d gravity(0, 0, -9.81);
  RigidBodyTerms out{Eigen::VectorXd::Zero(n), Eigen::MatrixXd::Zero(n, n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& body = chain.joints[static_cast<std::size_t>(i)].body;
    const Eigen::Isometry3d& pose = bodies[static_cast<std::size_t>(i)];
    const Eigen::Vector3d com = pose * body.com;
    Eigen::MatrixXd linear = Eigen::MatrixXd::Zero(3, n);
    Eigen::MatrixXd angular = Eigen::MatrixXd::Zero(3, n);
    for (Eigen::Index k = 0; k <= i; ++k) {
      const Eigen::Isometry3d& joint_frame = bodies[static_cast<std::size_t>(k)];
      const Eigen::Vector3d axis =
          joint_frame.linear() * chain.joints[static_cast<std::size_t>(k)].axis;
      angular.col(k) = axis;
      linear.col(k) = axis.cross(com - joint_frame.translation());
    }
    const Eigen::Matrix3d inertia_world = pose.linear() * body.inertia * pose.linear().transpose();
    out.gravity_torque -= body.mass * linear.transpose() * gravity;
    out.mass_matrix +=
        body.mass * linear.transpose() * linear + angular.transpose() * inertia_world * angular;
  }
  return out;
}

double max_abs(const Eigen::MatrixXd& m) {
  return m.cwiseAbs().maxCoeff();
}

class PinocchioOracle : public ::testing::TestWithParam<std::string> {};

TEST_P(PinocchioOracle, FramePosesAtEveryConfiguration) {
  const std::string variant = GetParam();
  const ChainDescription chain = load_variant(variant);
  const json& configs = oracle().at("variants").at(variant).at("configs");
  ASSERT_EQ(configs.size(), 5u);
  for (const auto& [name, config] : configs.items()) {
    SCOPED_TRACE(variant + " / " + name);
    const Eigen::VectorXd q = vector_from(config.at("q"));
    for (const auto& [frame, pose] : config.at("frame_pose").items()) {
      EXPECT_LE(max_abs(chain.frame_pose(frame, q).matrix() - matrix_from_rows(pose)), 1e-9)
          << frame;
    }
    for (const auto& [link, pose] : config.at("link_pose").items()) {
      EXPECT_LE(max_abs(chain.frame_pose(link, q).matrix() - matrix_from_rows(pose)), 1e-9) << link;
    }
    if (variant == "arm_hand") {
      EXPECT_LE(max_abs(chain.tip_pose(q).matrix() -
                        matrix_from_rows(config.at("frame_pose").at("panda_hand_tcp"))),
                1e-9);
    }
  }
}

TEST_P(PinocchioOracle, MergedInertialsGiveTheOraclesGravityAndMassMatrix) {
  const std::string variant = GetParam();
  const ChainDescription chain = load_variant(variant);
  EXPECT_NEAR(chain.moving_mass(),
              oracle().at("variants").at(variant).at("total_moving_mass").get<double>(), 1e-12);
  for (const auto& [name, config] : oracle().at("variants").at(variant).at("configs").items()) {
    SCOPED_TRACE(variant + " / " + name);
    const RigidBodyTerms terms = rigid_body_terms(chain, vector_from(config.at("q")));
    EXPECT_LE(max_abs(terms.gravity_torque - vector_from(config.at("gravity_torque"))), 1e-9)
        << terms.gravity_torque.transpose();
    EXPECT_LE(max_abs(terms.mass_matrix - matrix_from_rows(config.at("mass_matrix"))), 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Variants,
                         PinocchioOracle,
                         ::testing::Values("arm_hand", "arm_only"),
                         [](const auto& info) { return info.param; });

// ============================================================================== dual-arm rig ==

Eigen::Isometry3d mount(const std::string& link) {
  LoadOptions options;
  options.root_link = "world";
  options.tip_link = link;
  return load_chain_description(kRig, options).base;
}

TEST(DualPandaRig, MountsAsInTheReferenceSheet) {
  Eigen::Isometry3d arm1 = Eigen::Isometry3d::Identity();
  arm1.translation() = Eigen::Vector3d(0, -0.5, 1);
  Eigen::Isometry3d arm2 = Eigen::Isometry3d::Identity();
  arm2.translation() = Eigen::Vector3d(0, 0.5, 1);
  Eigen::Isometry3d table = Eigen::Isometry3d::Identity();
  table.translation() = Eigen::Vector3d(0, 0, 0.5);
  EXPECT_LE(max_abs(mount("arm1_mount").matrix() - arm1.matrix()), 0.0);
  EXPECT_LE(max_abs(mount("arm2_mount").matrix() - arm2.matrix()), 0.0);
  EXPECT_LE(max_abs(mount("table").matrix() - table.matrix()), 0.0);
}

TEST(DualPandaRig, FileAgreesWithTheBuiltInRig) {
  const auto rig = conga::robots::dual_panda_rig<double>();
  EXPECT_LE(max_abs(conga::to_matrix(rig.base1()) - mount("arm1_mount").matrix()), 1e-15);
  EXPECT_LE(max_abs(conga::to_matrix(rig.base2()) - mount("arm2_mount").matrix()), 1e-15);
  EXPECT_LE((rig.table.center - mount("table").translation()).norm(), 1e-15);
  EXPECT_EQ(rig.table.size, Eigen::Vector3d(1, 2, 1));  // the <box size> of dual_panda_rig.urdf
}

TEST(DualPandaRig, ArmMountedOnTheRigReachesWhereExpected) {
  LoadOptions options;
  options.tip_link = "panda_hand_tcp";
  ChainDescription arm2 = load_chain_description(kPanda, options);
  arm2.base = mount("arm2_mount") * arm2.base;
  Eigen::VectorXd home(7);
  home << 0, -EIGEN_PI / 4, 0, -3 * EIGEN_PI / 4, 0, EIGEN_PI / 2, EIGEN_PI / 4;
  // franka_panda.md §2: TCP at (0.30689, 0, 0.48688) above the arm's base.
  EXPECT_LE((arm2.tip_pose(home).translation() - Eigen::Vector3d(0.30689, 0.5, 1.48688)).norm(),
            1e-5);
}

}  // namespace robot_files_test
