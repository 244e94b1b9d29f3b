// dynamics::Model from a kinematics Chain, and the correspondence between the dynamics module's
// spatial vectors and the kinematics module's bivector screws.
#include "conga/dynamics/from_chain.hpp"

#include <gtest/gtest.h>

#include "conga/dynamics/crba.hpp"
#include "conga/dynamics/rnea.hpp"
#include "conga/kinematics/chain.hpp"
#include "conga/robots/franka_panda.hpp"
#include "dynamics/reference_fixture.hpp"
#include "dynamics/test_util.hpp"

namespace {

using conga::dynamics::Data;
using conga::dynamics::ExternalWrench;
using conga::dynamics::WrenchFrame;
using conga::test::PandaVariant;
using conga::test::Vec7;

// The built-in robot and our own reading of the reference sheet give the same model: joint
// geometry to round-off, inertias to round-off (two different merge formulas for the hand).
TEST(FromChain, BuiltInPandaEqualsTheModelBuiltFromTheReferenceSheet) {
  for (auto variant : {PandaVariant::arm_hand, PandaVariant::arm_only}) {
    const auto a = conga::test::panda_dynamics_model<double>(variant);
    const auto b = conga::test::panda_dynamics_model_from_sheet<double>(variant);
    for (int i = 0; i < 7; ++i) {
      SCOPED_TRACE(i);
      const auto& x = a.body(i);
      const auto& y = b.body(i);
      EXPECT_EQ(x.type, y.type);
      EXPECT_LT((x.axis - y.axis).cwiseAbs().maxCoeff(), 1e-15);
      EXPECT_LT((x.origin_rotation - y.origin_rotation).cwiseAbs().maxCoeff(), 1e-15);
      EXPECT_LT((x.origin_translation - y.origin_translation).cwiseAbs().maxCoeff(), 1e-15);
      EXPECT_NEAR(x.inertia.mass, y.inertia.mass, 1e-15);
      EXPECT_LT((x.inertia.first_moment - y.inertia.first_moment).cwiseAbs().maxCoeff(), 1e-15);
      EXPECT_LT((x.inertia.rotational - y.inertia.rotational).cwiseAbs().maxCoeff(), 1e-15);
    }
    EXPECT_LT((a.tool_translation() - b.tool_translation()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((a.tool_rotation() - b.tool_rotation()).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(FromChain, TotalMovingMassMatchesTheOracle) {
  const auto& ref = conga::test::pinocchio_reference();
  for (auto variant : {PandaVariant::arm_hand, PandaVariant::arm_only}) {
    const auto model = conga::test::panda_dynamics_model<double>(variant);
    double m = 0;
    for (int i = 0; i < 7; ++i) m += model.body(i).inertia.mass;
    EXPECT_NEAR(m,
                ref["variants"][conga::test::variant_key(variant)]["total_moving_mass"].as_number(),
                1e-12);
  }
}

TEST(FromChain, BaseAndToolMotorsCarryOver) {
  auto chain = conga::robots::franka_panda<double>(conga::robots::PandaEndEffector::tcp);
  const Eigen::Quaterniond r(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  chain.set_base(conga::motor_from_quaternion_translation(r, Eigen::Vector3d(0.1, -0.5, 1.0)));
  const auto model = conga::dynamics::model_from_chain(chain);
  EXPECT_LT((model.base_rotation() - r.toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((model.base_translation() - Eigen::Vector3d(0.1, -0.5, 1.0)).cwiseAbs().maxCoeff(),
            1e-15);
  // Independent FK of the dynamics model (Eigen transforms) = the chain's end-effector motor.
  std::mt19937 rng(51);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec7 q = conga::test::random_panda_q(rng);
    const Eigen::Isometry3d X = conga::test::world_T_tool(model, q);
    const Eigen::Isometry3d Y = conga::to_isometry(chain.end_effector(q));
    EXPECT_LT((X.matrix() - Y.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// A tool wrench through the chain's own geometric Jacobian (the kinematics module's, not a finite
// difference): τ(w) − τ(0) = −Jᵀ w in both frames, on a tilted base.
TEST(FromChain, ExternalWrenchAgreesWithTheChainsGeometricJacobian) {
  auto chain = conga::robots::franka_panda<double>(conga::robots::PandaEndEffector::tcp);
  const Eigen::Quaterniond r(Eigen::AngleAxisd(0.9, Eigen::Vector3d(-1, 0.5, 0.2).normalized()));
  chain.set_base(conga::motor_from_quaternion_translation(r, Eigen::Vector3d(0.0, 0.5, 1.0)));
  const auto model = conga::dynamics::model_from_chain(chain);
  Data<double, 7> data(model);
  std::mt19937 rng(52);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec7 q = conga::test::random_panda_q(rng);
    const Vec7 v = conga::test::random_vector(rng, 2.0);
    const Vec7 a = conga::test::random_vector(rng, 5.0);
    Eigen::Matrix<double, 6, 1> w;
    for (int i = 0; i < 6; ++i) w[i] = std::uniform_real_distribution<double>(-20, 20)(rng);
    const Vec7 tau0 = rnea(model, data, q, v, a);
    for (auto frame : {WrenchFrame::world_aligned, WrenchFrame::body}) {
      const auto J = chain.geometric_jacobian(q, frame == WrenchFrame::body
                                                     ? conga::JacobianFrame::body
                                                     : conga::JacobianFrame::world_aligned);
      const ExternalWrench<double> ext{w, frame};
      const Vec7 tau = rnea(model, data, q, v, a, &ext);
      EXPECT_LT((tau - tau0 + J.transpose() * w).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

// docs/math/dynamics.md §2: joint i's motion axis as a spatial vector [ω; v₀] (angular; velocity
// of the point at the base origin) is the bivector screw S_i = −½ (ω·(e23, e31, e12) + v₀·(e1∞,
// e2∞, e3∞)) that the kinematics module computes. Built here from the joint transforms in data:
// base_T_i chained, u_i its rotation's third column (every Panda axis is z), v₀ = o_i × u_i.
TEST(FromChain, JointAxesAreTheKinematicsScrewsTimesMinusTwo) {
  const auto chain = conga::robots::franka_panda<double>();
  const auto model = conga::dynamics::model_from_chain(chain);
  Data<double, 7> data(model);
  conga::Kinematics<double, 7> kin;
  conga::KinematicsRequest request;
  request.motor_jacobian = true;
  std::mt19937 rng(53);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec7 q = conga::test::random_panda_q(rng);
    chain.evaluate(q, kin, request);
    update_joint_transforms(model, data, q);
    Eigen::Matrix3d base_R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d base_p = Eigen::Vector3d::Zero();
    for (int i = 0; i < 7; ++i) {
      const auto k = static_cast<std::size_t>(i);
      ASSERT_TRUE(model.joint_cache(i).axis_is_z) << i;
      base_p += base_R * data.translation[k];
      base_R = base_R * data.rotation[k];
      const Eigen::Vector3d u = base_R.col(2);
      Eigen::Matrix<double, 6, 1> screw;
      screw << u, base_p.cross(u);
      EXPECT_LT((-0.5 * screw - kin.joint_screws.col(i)).cwiseAbs().maxCoeff(), 1e-14) << i;
    }
  }
}

TEST(FromChain, RunTimeSizedChainAndOtherScalars) {
  const auto chain = conga::robots::franka_panda<double>(conga::robots::PandaEndEffector::flange);
  const auto dynamic_chain = chain.cast<double, Eigen::Dynamic>();
  const auto fixed = conga::dynamics::model_from_chain(chain);
  const auto dynamic = conga::dynamics::model_from_chain(dynamic_chain);
  const auto single = conga::dynamics::model_from_chain(chain.cast<float>());
  Data<double, 7> df(fixed);
  Data<double> dd(dynamic);
  Data<float, 7> ds(single);
  const Vec7 q = conga::robots::franka_panda_home<double>();
  const Eigen::VectorXd qx = q;
  const Vec7 g = gravity_torque(fixed, df, q);
  EXPECT_LT((g - gravity_torque(dynamic, dd, qx)).cwiseAbs().maxCoeff(), 1e-14);
  const Eigen::Matrix<float, 7, 1> gf = gravity_torque(single, ds, q.cast<float>());
  EXPECT_LT(conga::test::mixed_error(gf.cast<double>(), g), 1e-5);
}

TEST(FromChain, PrismaticJointsCarryOver) {
  conga::ChainDefinition<double> def;
  def.name = "slider_arm";
  conga::LinkInertial<double> link;
  link.mass = 2.0;
  link.com = Eigen::Vector3d(0.1, 0, 0);
  link.inertia = Eigen::Vector3d(0.01, 0.02, 0.03).asDiagonal();
  def.joints.push_back(conga::Joint<double>::prismatic(
      "slide", conga::identity_motor<double>(), Eigen::Vector3d::UnitX(), {}, link, "carriage"));
  def.joints.push_back(conga::Joint<double>::revolute(
      "turn", conga::motor(conga::rotor(1.0, 0.0, 0.0, 0.3), 0.0, 0.2, 0.0),
      Eigen::Vector3d::UnitZ(), {}, link, "arm"));
  const conga::Chain<double, 2> chain(def);
  const auto model = conga::dynamics::model_from_chain(chain);
  EXPECT_EQ(model.body(0).type, conga::dynamics::JointType::prismatic);
  EXPECT_EQ(model.body(1).type, conga::dynamics::JointType::revolute);
  Data<double, 2> data(model);
  const Eigen::Vector2d q(0.3, -0.7);
  const Eigen::Vector2d g = gravity_torque(model, data, q);
  // Gravity along −z; the slide is along x: the prismatic joint feels no gravity force.
  EXPECT_NEAR(g[0], 0.0, 1e-14);
}

}  // namespace
