// Tests of conga/kinematics/chain.hpp: folding, forward kinematics, analytic and geometric
// Jacobians against central differences, the one-pass workspace, sizes and bad input.
#include "conga/kinematics/chain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "common/jacobian_tester.hpp"
#include "conga/algebra/eigen.hpp"
#include "kinematics/test_chains.hpp"

namespace conga {
namespace {

using test::coefficients;
using test::random_configuration;
using test::random_six_joint_definition;
using test::reference_end_effector;

constexpr double kPoseTol = 1e-12;
constexpr double kJacobianTol = 1e-7;

/// All-revolute 7-joint chain with random axes and origins (no fixed joints).
ChainDefinition<double> random_seven_revolute(unsigned seed) {
  std::mt19937 rng(seed);
  ChainDefinition<double> def;
  def.name = "random7";
  def.base = test::random_motor(rng, 0.5);
  for (int i = 0; i < 7; ++i) {
    JointLimits<double> lim;
    lim.lower = -3.0;
    lim.upper = 3.0;
    def.joints.push_back(Joint<double>::revolute("r" + std::to_string(i), test::random_motor(rng),
                                                 test::random_unit(rng), lim));
  }
  def.tool = test::random_motor(rng, 0.2);
  return def;
}

/// Finite-difference geometric Jacobian of the end effector: linear = ∂t/∂q, angular from
/// (∂R/∂q) Rᵀ; both rotated into the body frame when asked.
template <class C>
Eigen::MatrixXd numeric_geometric_jacobian(const C& chain,
                                           const Eigen::VectorXd& q,
                                           JacobianFrame frame) {
  const double h = 1e-6;
  Eigen::MatrixXd J(6, chain.dof());
  const Eigen::Isometry3d X = to_isometry(chain.end_effector(q));
  for (int i = 0; i < chain.dof(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Eigen::Isometry3d Xp = to_isometry(chain.end_effector(qp));
    const Eigen::Isometry3d Xm = to_isometry(chain.end_effector(qm));
    const Eigen::Vector3d v = (Xp.translation() - Xm.translation()) / (2 * h);
    const Eigen::Matrix3d W = (Xp.linear() - Xm.linear()) / (2 * h) * X.linear().transpose();
    Eigen::Vector3d w(0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)),
                      0.5 * (W(1, 0) - W(0, 1)));
    if (frame == JacobianFrame::body) {
      J.col(i).head<3>() = X.linear().transpose() * v;
      J.col(i).tail<3>() = X.linear().transpose() * w;
    } else {
      J.col(i).head<3>() = v;
      J.col(i).tail<3>() = w;
    }
  }
  return J;
}

template <class C>
void check_jacobians_at(const C& chain, const Eigen::VectorXd& q, const std::string& what) {
  typename C::MotorJacobian J_m_q;
  (void)chain.end_effector(q, &J_m_q);
  const Eigen::MatrixXd numeric = test::central_difference(
      [&](const Eigen::VectorXd& x) { return coefficients(chain.end_effector(x)); }, q);
  EXPECT_TRUE(test::jacobian_near(J_m_q, numeric, kJacobianTol, what + " motor"));
  for (JacobianFrame frame : {JacobianFrame::world_aligned, JacobianFrame::body}) {
    typename C::GeometricJacobian J_twist_q;
    (void)chain.end_effector(q, &J_twist_q, frame);
    EXPECT_TRUE(test::jacobian_near(J_twist_q, numeric_geometric_jacobian(chain, q, frame),
                                    kJacobianTol,
                                    what + " geometric " + std::string(to_string(frame))));
  }
}

TEST(Chain, FoldsFixedJointsAndKeepsTheirFrames) {
  const auto def = random_six_joint_definition(7);
  const Chain<double> chain(def);
  ASSERT_EQ(chain.dof(), 6);
  EXPECT_EQ(chain.name(), "random6");
  EXPECT_EQ(chain.base_link(), "root");
  EXPECT_EQ(chain.joint_names(), (std::vector<std::string>{"j0", "j1", "j2", "j3", "j4", "j5"}));
  EXPECT_EQ(chain.link_names(), (std::vector<std::string>{"l0", "l1", "l2", "l3", "l4", "l5"}));
  const int weld = chain.frame_index("welded");
  ASSERT_GE(weld, 0);
  EXPECT_EQ(chain.frames()[static_cast<std::size_t>(weld)].body, 3);
  EXPECT_EQ(chain.frame_index("nothing"), -1);
  // The folded fixed origin now sits in joint 4's origin.
  EXPECT_NEAR((as_eigen(chain.joint(4).origin) -
               as_eigen(eval(def.joints[4].origin * def.joints[5].origin)))
                  .norm(),
              0.0, 1e-15);
}

TEST(Chain, ForwardKinematicsMatchesIsometryProduct) {
  const auto def = random_six_joint_definition(11);
  const Chain<double> chain(def);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = random_configuration(chain, rng);
    EXPECT_LT(test::pose_error(to_isometry(chain.end_effector(q)), reference_end_effector(def, q)),
              kPoseTol);
  }
}

TEST(Chain, LinkAndFrameMotorsMatchPartialProducts) {
  const auto def = random_six_joint_definition(5);
  const Chain<double> chain(def);
  std::mt19937 rng(9);
  const Eigen::VectorXd q = random_configuration(chain, rng);
  const auto links = chain.link_motors(q);
  // Link i: truncate the definition after moving joint i (fixed joints before it included).
  for (int i = 0; i < 6; ++i) {
    ChainDefinition<double> partial = def;
    int moving = 0;
    std::size_t end = 0;
    for (; end < partial.joints.size(); ++end)
      if (partial.joints[end].type != JointType::fixed && moving++ == i) break;
    partial.joints.resize(end + 1);
    partial.tool = identity_motor<double>();
    EXPECT_LT(test::pose_error(to_isometry(links[static_cast<std::size_t>(i)]),
                               reference_end_effector(partial, q.head(i + 1))),
              kPoseTol)
        << "link " << i;
    EXPECT_LT(test::pose_error(to_isometry(chain.frame_motor(q, "l" + std::to_string(i))),
                               to_isometry(links[static_cast<std::size_t>(i)])),
              1e-15);
  }
  // The welded frame: link 3 times the fixed origin.
  EXPECT_LT(test::pose_error(to_isometry(chain.frame_motor(q, "welded")),
                             to_isometry(eval(links[3] * def.joints[4].origin))),
            kPoseTol);
  EXPECT_LT(test::pose_error(to_isometry(chain.frame_motor(q, "root")), to_isometry(def.base)),
            1e-15);
  EXPECT_LT(test::pose_error(to_isometry(chain.frame_motor(q, "end_effector")),
                             to_isometry(chain.end_effector(q))),
            1e-15);
  EXPECT_THROW((void)chain.frame_motor(q, "nowhere"), std::invalid_argument);
}

TEST(Chain, JacobiansMatchCentralDifferencesOnRandomSixJointChain) {
  for (unsigned seed : {1u, 2u, 3u, 4u}) {
    const Chain<double> chain(random_six_joint_definition(seed));
    std::mt19937 rng(100 + seed);
    for (int trial = 0; trial < 60; ++trial)
      check_jacobians_at(chain, random_configuration(chain, rng),
                         "seed " + std::to_string(seed) + " trial " + std::to_string(trial));
    check_jacobians_at(chain, chain.lower_limits(), "lower limits");
    check_jacobians_at(chain, chain.upper_limits(), "upper limits");
  }
}

TEST(Chain, JacobiansMatchCentralDifferencesOnRandomSevenJointChain) {
  const Chain<double, 7> chain(random_seven_revolute(21));
  std::mt19937 rng(22);
  for (int trial = 0; trial < 200; ++trial)
    check_jacobians_at(chain, random_configuration(chain, rng), "trial " + std::to_string(trial));
}

TEST(Chain, JointScrewsAreTheColumnsOfTheSpatialJacobian) {
  const Chain<double> chain(random_six_joint_definition(8));
  std::mt19937 rng(1);
  const Eigen::VectorXd q = random_configuration(chain, rng);
  Kinematics<double> kin;
  chain.evaluate(q, kin);
  for (int i = 0; i < 6; ++i) {
    MotorBivector<double> S;
    for (int k = 0; k < 6; ++k) S[k] = kin.joint_screws(k, i);
    const Motor<double> d = S * kin.end_effector;
    EXPECT_NEAR((as_eigen(d) - kin.J_m_q.col(i)).norm(), 0.0, 1e-15);
  }
}

TEST(Chain, EvaluateEqualsTheSeparateCalls) {
  const Chain<double, 7> chain(random_seven_revolute(4));
  std::mt19937 rng(5);
  Kinematics<double, 7> kin;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Matrix<double, 7, 1> q = random_configuration(chain, rng);
    for (JacobianFrame frame : {JacobianFrame::world_aligned, JacobianFrame::body}) {
      chain.evaluate(q, kin, {true, true, true, frame});
      EXPECT_EQ(as_eigen(kin.end_effector), as_eigen(chain.end_effector(q)));
      EXPECT_EQ(kin.J_m_q, chain.motor_jacobian(q));
      EXPECT_EQ(kin.J_twist_q, chain.geometric_jacobian(q, frame));
      EXPECT_EQ(kin.frame, frame);
      const auto links = chain.link_motors(q);
      for (int i = 0; i < 7; ++i)
        EXPECT_EQ(as_eigen(kin.link_motors[static_cast<std::size_t>(i)]),
                  as_eigen(links[static_cast<std::size_t>(i)]));
    }
  }
  // Nothing requested: only the motor.
  chain.evaluate(Eigen::Matrix<double, 7, 1>::Zero(), kin, {false, false, false});
  EXPECT_EQ(as_eigen(kin.end_effector),
            as_eigen(chain.end_effector(Eigen::Matrix<double, 7, 1>::Zero())));
}

// Conventions §3: a chain writes its Jacobian straight into a block of a stacked Jacobian
// (Eigen::Ref), with the same bits as the standalone call and the other columns untouched.
TEST(Chain, JacobiansWrittenIntoBlocksEqualTheStandaloneCalls) {
  const Chain<double, 7> fixed(random_seven_revolute(8));
  const Chain<double> dynamic = fixed.cast<double, Eigen::Dynamic>();
  std::mt19937 rng(9);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Matrix<double, 7, 1> q = random_configuration(fixed, rng);
    Chain<double, 7>::MotorJacobian J_m;
    Chain<double, 7>::GeometricJacobian J_t;
    const Motor<double> M = fixed.end_effector(q, &J_m);
    // Two arms side by side: arm 1 in the left columns, a sentinel elsewhere.
    Eigen::Matrix<double, 8, 14> stacked = Eigen::Matrix<double, 8, 14>::Constant(-7.0);
    const Motor<double> M_block = fixed.end_effector(q, stacked.rightCols<7>());
    EXPECT_EQ(as_eigen(M_block), as_eigen(M));
    EXPECT_EQ((Eigen::Matrix<double, 8, 7>(stacked.rightCols<7>())), J_m);
    EXPECT_TRUE((stacked.leftCols<7>().array() == -7.0).all());
    // A run-time sized block and a dynamic chain give the same numbers.
    Eigen::MatrixXd big = Eigen::MatrixXd::Zero(10, 9);
    (void)dynamic.end_effector(Eigen::VectorXd(q), big.block(1, 2, 8, 7));
    EXPECT_EQ(Eigen::MatrixXd(big.block(1, 2, 8, 7)), Eigen::MatrixXd(J_m));
    for (JacobianFrame frame : {JacobianFrame::world_aligned, JacobianFrame::body}) {
      (void)fixed.end_effector(q, &J_t, frame);
      Eigen::Matrix<double, 12, 7> rows = Eigen::Matrix<double, 12, 7>::Zero();
      (void)fixed.end_effector(q, rows.bottomRows<6>(), frame);
      EXPECT_EQ((Eigen::Matrix<double, 6, 7>(rows.bottomRows<6>())), J_t);
      EXPECT_TRUE(rows.topRows<6>().isZero(0.0));
      // Any named frame, into a block.
      Chain<double, 7>::GeometricJacobian J_f;
      const std::string link = fixed.link_names()[3];
      const Motor<double> Mf = fixed.frame_motor(q, link, &J_f, frame);
      Eigen::Matrix<double, 6, 9> wide = Eigen::Matrix<double, 6, 9>::Zero();
      const Motor<double> Mf_block = fixed.frame_motor(q, link, wide.middleCols<7>(1), frame);
      EXPECT_EQ(as_eigen(Mf_block), as_eigen(Mf));
      EXPECT_EQ((Eigen::Matrix<double, 6, 7>(wide.middleCols<7>(1))), J_f);
    }
  }
  // A block of the wrong run-time size is refused before anything is written.
  Eigen::MatrixXd wrong = Eigen::MatrixXd::Constant(8, 6, 3.0);
  EXPECT_THROW((void)dynamic.end_effector(Eigen::VectorXd::Zero(7), wrong.leftCols(6)),
               std::invalid_argument);
  EXPECT_TRUE((wrong.array() == 3.0).all());
  Eigen::MatrixXd six = Eigen::MatrixXd::Zero(5, 7);
  EXPECT_THROW(
      (void)dynamic.end_effector(Eigen::VectorXd::Zero(7), six.topRows(5), JacobianFrame::body),
      std::invalid_argument);
}

TEST(Chain, FixedAndDynamicSizesAgree) {
  const Chain<double, 7> fixed(random_seven_revolute(6));
  const Chain<double> dynamic = fixed.cast<double, Eigen::Dynamic>();
  const Chain<double, 7> back = dynamic.cast<double, 7>();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix<double, 7, 1> q = random_configuration(fixed, rng);
    const Eigen::VectorXd qd = q;
    Chain<double, 7>::MotorJacobian Jf;
    Chain<double>::MotorJacobian Jd;
    const Motor<double> Mf = fixed.end_effector(q, &Jf);
    const Motor<double> Md = dynamic.end_effector(qd, &Jd);
    EXPECT_EQ(as_eigen(Mf), as_eigen(Md));
    EXPECT_EQ(Eigen::MatrixXd(Jf), Eigen::MatrixXd(Jd));
    EXPECT_EQ(Eigen::MatrixXd(fixed.geometric_jacobian(q, JacobianFrame::body)),
              Eigen::MatrixXd(dynamic.geometric_jacobian(qd, JacobianFrame::body)));
    EXPECT_EQ(as_eigen(back.end_effector(q)), as_eigen(Mf));
    // A dynamic vector into the fixed chain is accepted when its size is right.
    EXPECT_EQ(as_eigen(fixed.end_effector(qd)), as_eigen(Mf));
  }
  // The dynamic workspace is sized on first use and reused.
  Kinematics<double> kin;
  dynamic.evaluate(Eigen::VectorXd::Zero(7), kin, {true, true, true});
  const double* storage = kin.J_m_q.data();
  dynamic.evaluate(Eigen::VectorXd::Ones(7), kin, {true, true, true});
  EXPECT_EQ(storage, kin.J_m_q.data());
  EXPECT_THROW((void)(dynamic.cast<double, 6>()), std::invalid_argument);
}

TEST(Chain, BaseAndToolComposeAsDocumented) {
  Chain<double> chain(random_six_joint_definition(12));
  std::mt19937 rng(13);
  const Eigen::VectorXd q = random_configuration(chain, rng);
  const Motor<double> M = chain.end_effector(q);
  const Motor<double> B = test::random_motor(rng, 1.0), Tl = test::random_motor(rng, 0.3);
  const Motor<double> old_base = chain.base(), old_tool = chain.tool();
  chain.set_base(B);
  chain.set_tool(Tl, "gripper");
  const Motor<double> expected = B * ~old_base * M * ~old_tool * Tl;
  EXPECT_LT(test::pose_error(to_isometry(chain.end_effector(q)), to_isometry(expected)), kPoseTol);
  EXPECT_EQ(chain.tool_name(), "gripper");
  check_jacobians_at(chain, q, "after set_base/set_tool");
}

TEST(Chain, LimitsClampAndWithin) {
  const Chain<double> chain(random_six_joint_definition(2));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  EXPECT_TRUE(chain.within(q));
  q[1] = 0.31;  // prismatic, limit 0.3
  EXPECT_FALSE(chain.within(q));
  EXPECT_TRUE(chain.within(q, 0.02));
  const Eigen::VectorXd c = chain.clamp(q);
  EXPECT_EQ(c[1], 0.3);
  EXPECT_TRUE(chain.within(c));
  q[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(chain.within(q));
  EXPECT_TRUE(std::isnan(chain.clamp(q)[0]));
  EXPECT_EQ(chain.lower_limits()[0], -2.5);
  EXPECT_EQ(chain.upper_limits()[1], 0.3);
  EXPECT_TRUE(std::isinf(chain.velocity_limits()[0]));
  EXPECT_TRUE(std::isinf(chain.acceleration_limits()[0]));
  EXPECT_TRUE(std::isinf(chain.effort_limits()[0]));
}

TEST(Chain, WrongSizeThrowsNamingTheSizes) {
  const Chain<double> chain(random_six_joint_definition(3));
  const Chain<double, 7> fixed(random_seven_revolute(3));
  Chain<double>::MotorJacobian J;
  Kinematics<double> kin;
  try {
    (void)chain.end_effector(Eigen::VectorXd::Zero(5));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("random6"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("6 joints"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)chain.end_effector(Eigen::VectorXd::Zero(7), &J), std::invalid_argument);
  EXPECT_THROW(chain.evaluate(Eigen::VectorXd::Zero(0), kin), std::invalid_argument);
  EXPECT_THROW((void)chain.link_motors(Eigen::VectorXd::Zero(2)), std::invalid_argument);
  EXPECT_THROW((void)fixed.end_effector(Eigen::VectorXd::Zero(6)), std::invalid_argument);
  EXPECT_THROW((void)chain.within(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

TEST(Chain, NonFiniteJointValuesPropagateAndValidateNamesTheJoint) {
  const Chain<double> chain(random_six_joint_definition(4));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[2] = std::numeric_limits<double>::quiet_NaN();
  Chain<double>::MotorJacobian J;
  const Motor<double> M = chain.end_effector(q, &J);  // documented: no throw, NaN out
  EXPECT_TRUE(std::isnan(M[0]) || std::isnan(M[1]));
  EXPECT_FALSE(J.allFinite());
  // Every column S_i M contains M, so NaN reaches every column: nothing silently finite.
  try {
    chain.validate(q);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'j2'"), std::string::npos) << e.what();
  }
  q[2] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(chain.validate(q), std::invalid_argument);
  EXPECT_NO_THROW(chain.validate(Eigen::VectorXd::Zero(6)));
}

TEST(Chain, ConstructionRejectsBadDefinitions) {
  const auto expect_error = [](ChainDefinition<double> def, const std::string& fragment) {
    try {
      const Chain<double> chain(std::move(def));
      ADD_FAILURE() << "no exception, expected one mentioning " << fragment;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  auto def = random_six_joint_definition(1);
  def.joints[0].axis = Eigen::Vector3d::Zero();
  expect_error(def, "'j0': the axis");
  def = random_six_joint_definition(1);
  def.joints[1].axis[0] = std::numeric_limits<double>::quiet_NaN();
  expect_error(def, "'j1': the axis");
  def = random_six_joint_definition(1);
  def.joints[2].origin[0] = 2.0;
  expect_error(def, "origin of joint 'j2' is not a unit motor");
  def = random_six_joint_definition(1);
  def.base[4] += 0.3;  // breaks M M~ = 1 in the dual part
  expect_error(def, "base motor is not a unit motor");
  def = random_six_joint_definition(1);
  def.joints[0].limits.lower = 1.0;
  def.joints[0].limits.upper = -1.0;
  expect_error(def, "'j0': position limits");
  def = random_six_joint_definition(1);
  def.joints[0].limits.velocity = -1.0;
  expect_error(def, "'j0': velocity");
  def = random_six_joint_definition(1);
  def.joints[0].inertial.mass = -1.0;
  expect_error(def, "'j0': inertial");
  def = random_six_joint_definition(1);
  def.frames.push_back({"far", 6, identity_motor<double>()});
  expect_error(def, "frame 'far' refers to body 6");
  def = random_six_joint_definition(1);
  def.joints.clear();
  expect_error(def, "at least one moving joint");
  try {
    const Chain<double, 7> wrong(random_six_joint_definition(1));
    ADD_FAILURE() << "no exception for 6 joints in a Chain<double, 7>";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("6 moving joints"), std::string::npos) << e.what();
  }
}

TEST(Chain, DefinitionRoundTrips) {
  const Chain<double> chain(random_six_joint_definition(14));
  const Chain<double> again(chain.definition());
  std::mt19937 rng(15);
  const Eigen::VectorXd q = random_configuration(chain, rng);
  EXPECT_EQ(as_eigen(chain.end_effector(q)), as_eigen(again.end_effector(q)));
  EXPECT_EQ(again.frames().size(), chain.frames().size());
}

TEST(Chain, FixedJointInertialsMergeIntoTheCarryingLink) {
  ChainDefinition<double> def;
  def.name = "weld";
  LinkInertial<double> link;
  link.mass = 2.0;
  link.inertia = Eigen::Matrix3d::Identity() * 0.1;
  LinkInertial<double> payload;
  payload.mass = 1.0;
  def.joints.push_back(
      Joint<double>::revolute("a", identity_motor<double>(), Eigen::Vector3d::UnitZ(), {}, link));
  def.joints.push_back(
      Joint<double>::fixed("w", translator(0.3, 0.0, 0.0) * identity_motor<double>(), payload));
  def.joints.push_back(Joint<double>::fixed("before", identity_motor<double>(), payload));
  const Chain<double> chain(def);
  const LinkInertial<double>& I = chain.joint(0).inertial;
  EXPECT_DOUBLE_EQ(I.mass, 4.0);
  EXPECT_NEAR(I.com.x(), 0.15, 1e-15);  // two payloads at x = 0.3, link mass at 0
  // A fixed joint before the first moving joint merges into the base inertial.
  ChainDefinition<double> def2 = def;
  def2.joints = {def.joints[2], def.joints[0]};
  const Chain<double> chain2(def2);
  EXPECT_DOUBLE_EQ(chain2.base_inertial().mass, 1.0);
}

// Issue 15: a Jacobian of any named frame (only the tool had one: users copied the chain and
// called set_tool). Checked against central differences of the frame's pose, both frames.
TEST(Chain, JacobianOfAnyNamedFrameMatchesCentralDifferences) {
  ChainDefinition<double> def = random_six_joint_definition(23);
  std::mt19937 rng(29);
  def.frames.push_back({"on_base", -1, test::random_motor(rng)});
  def.frames.push_back({"on_l1", 1, test::random_motor(rng)});
  const Chain<double> chain(def);
  const Eigen::VectorXd q = random_configuration(chain, rng);
  for (const std::string name :
       {"root", "l0", "l2", "l5", "welded", "on_base", "on_l1", "end_effector"}) {
    const auto pose = [&](const Eigen::VectorXd& x) {
      return to_isometry(chain.frame_motor(x, name));
    };
    // Numeric [v; ω] in world axes: v = ∂t/∂q_k, [ω]× = ∂R/∂q_k Rᵀ.
    Eigen::MatrixXd numeric(6, chain.dof());
    const Eigen::Isometry3d X = pose(q);
    for (int k = 0; k < chain.dof(); ++k) {
      const double h = 1e-6;
      Eigen::VectorXd qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      const Eigen::Isometry3d Xp = pose(qp), Xm = pose(qm);
      numeric.col(k).head<3>() = (Xp.translation() - Xm.translation()) / (2 * h);
      const Eigen::Matrix3d W = (Xp.linear() - Xm.linear()) / (2 * h) * X.linear().transpose();
      numeric.col(k).tail<3>() = Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0));
    }
    Chain<double>::GeometricJacobian J_world, J_body;
    const Motor<double> M = chain.frame_motor(q, name, &J_world, JacobianFrame::world_aligned);
    (void)chain.frame_motor(q, name, &J_body, JacobianFrame::body);
    EXPECT_EQ(coefficients(M), coefficients(chain.frame_motor(q, name))) << name;
    EXPECT_TRUE(test::jacobian_near(J_world, numeric, 1e-7, name + " world_aligned"));
    Eigen::MatrixXd numeric_body(6, chain.dof());
    numeric_body.topRows<3>() = X.linear().transpose() * numeric.topRows<3>();
    numeric_body.bottomRows<3>() = X.linear().transpose() * numeric.bottomRows<3>();
    EXPECT_TRUE(test::jacobian_near(J_body, numeric_body, 1e-7, name + " body"));
  }
  // The tool's is the end-effector Jacobian.
  Chain<double>::GeometricJacobian J_tool;
  (void)chain.frame_motor(q, "end_effector", &J_tool);
  EXPECT_EQ(J_tool, chain.geometric_jacobian(q));
  EXPECT_THROW((void)chain.frame_motor(q, "nowhere", &J_tool), std::invalid_argument);
}

}  // namespace
}  // namespace conga
