// The DualArm workspace on two Pandas: every Jacobian it serves against central finite
// differences at ≥ 200 random configurations within the joint limits, on the standard rig, with
// tilted and rotated bases, on a 7 + 6 system, at hard relative rotations (0, 1e-6, π − 1e-3) and
// at nearly coincident end effectors; caching consistency; no NaN/Inf.
#include "conga/cdts/dual_arm.hpp"

#include <gtest/gtest.h>

#include "panda_rig.hpp"

namespace conga {
namespace {

using cdts::Chart;

template <class System>
void expect_all_jacobians_match(const System& system,
                                const typename System::Configuration& q,
                                const std::string& what) {
  using Workspace = cdts::DualArmWorkspace<double, System::Chain1::joints_at_compile_time,
                                           System::Chain2::joints_at_compile_time>;
  Workspace ws(system);
  ws.set_configuration(q);
  Workspace probe(system);
  const auto numeric = [&](auto quantity) {
    const auto f = [&](const Eigen::VectorXd& x) {
      probe.set_configuration(x);
      return test::coefficients(quantity(probe));
    };
    return test::central_difference(f, q);
  };
  const double tol = 1e-7;
  EXPECT_TRUE(test::jacobian_near(ws.relative_motor_jacobian(),
                                  numeric([](Workspace& w) { return w.relative_motor(); }), tol,
                                  what + " J_mr_q"));
  for (const Chart chart : {Chart::decoupled, Chart::screw}) {
    const std::string c = chart == Chart::decoupled ? " decoupled" : " screw";
    EXPECT_TRUE(test::jacobian_near(ws.absolute_motor_jacobian(chart),
                                    numeric([&](Workspace& w) { return w.absolute_motor(chart); }),
                                    tol, what + c + " J_ma_q"));
    EXPECT_TRUE(
        test::jacobian_near(ws.absolute_translator_jacobian(chart),
                            numeric([&](Workspace& w) { return w.absolute_translator(chart); }),
                            tol, what + c + " J_ta_q"));
  }
  EXPECT_TRUE(test::jacobian_near(ws.cooperative_pointpair_jacobian(),
                                  numeric([](Workspace& w) { return w.cooperative_pointpair(); }),
                                  tol, what + " J_p_q"));
  for (const cdts::Motion m : {cdts::Motion::arm1, cdts::Motion::arm2}) {
    EXPECT_TRUE(test::jacobian_near(ws.motor_jacobian(m),
                                    numeric([&](Workspace& w) { return w.motor(m); }), tol,
                                    what + " padded arm Jacobian"));
  }
  // Twist Jacobians: compare with finite differences of the pose.
  const auto twist = [&](auto pose, JacobianFrame frame) {
    Eigen::MatrixXd J(6, q.size());
    const double h = 1e-6;
    probe.set_configuration(q);
    const Eigen::Isometry3d X0 = to_isometry(pose(probe));
    for (Eigen::Index j = 0; j < q.size(); ++j) {
      Eigen::VectorXd qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      probe.set_configuration(qp);
      const Eigen::Isometry3d Xp = to_isometry(pose(probe));
      probe.set_configuration(qm);
      const Eigen::Isometry3d Xm = to_isometry(pose(probe));
      const Eigen::Vector3d dt = (Xp.translation() - Xm.translation()) / (2 * h);
      const Eigen::Matrix3d dR = (Xp.linear() - Xm.linear()) / (2 * h);
      const Eigen::Matrix3d Rt = X0.linear().transpose();
      const Eigen::Matrix3d W = frame == JacobianFrame::world_aligned ? Eigen::Matrix3d(dR * Rt)
                                                                      : Eigen::Matrix3d(Rt * dR);
      const Eigen::Vector3d v =
          frame == JacobianFrame::world_aligned ? dt : Eigen::Vector3d(Rt * dt);
      J.col(j) << v, W(2, 1), W(0, 2), W(1, 0);
    }
    return J;
  };
  for (const JacobianFrame frame : {JacobianFrame::world_aligned, JacobianFrame::body}) {
    const std::string f(to_string(frame));
    EXPECT_TRUE(test::jacobian_near(ws.relative_twist_jacobian(frame),
                                    twist([](Workspace& w) { return w.relative_motor(); }, frame),
                                    1e-6, what + " relative twist " + f));
    EXPECT_TRUE(test::jacobian_near(ws.absolute_twist_jacobian(Chart::decoupled, frame),
                                    twist([](Workspace& w) { return w.absolute_motor(); }, frame),
                                    1e-6, what + " absolute twist " + f));
  }
}

TEST(DualArmWorkspace, AllJacobiansMatchFiniteDifferencesOnTheRig) {
  std::mt19937 rng(51);
  const auto system = test::panda_system();
  for (int trial = 0; trial < 200; ++trial)
    expect_all_jacobians_match(system, test::random_configuration(rng, system),
                               "rig #" + std::to_string(trial));
}

TEST(DualArmWorkspace, TiltedAndRotatedBases) {
  std::mt19937 rng(52);
  for (int trial = 0; trial < 50; ++trial) {
    const auto system = test::tilted_panda_system(rng);
    expect_all_jacobians_match(system, test::random_configuration(rng, system),
                               "tilted #" + std::to_string(trial));
  }
}

TEST(DualArmWorkspace, SevenPlusSixJoints) {
  std::mt19937 rng(53);
  const auto system = test::panda_7_6_system();
  for (int trial = 0; trial < 50; ++trial)
    expect_all_jacobians_match(system, test::random_configuration(rng, system),
                               "7+6 #" + std::to_string(trial));
}

TEST(DualArmWorkspace, HardRelativeRotations) {
  std::mt19937 rng(54);
  const auto rig = test::panda_system();
  for (const double angle : {0.0, 1e-12, 1e-6, 1e-3, 2.3, test::pi - 1e-2, test::pi - 1e-3}) {
    for (int trial = 0; trial < 6; ++trial) {
      const auto q = test::random_configuration(rng, rig);
      const auto system =
          test::with_relative_motor(rig, q, test::relative_motor_with_angle(rng, angle));
      expect_all_jacobians_match(system, q, "angle " + std::to_string(angle));
      cdts::DualArmWorkspace<double, 7, 7> ws(system);
      ws.set_configuration(q);
      // The relative motor is the prescribed one, up to its sign.
      const Rotor<double> R = rotor_part(ws.relative_motor());
      const double angle_measured = 2 * std::acos(std::min(1.0, std::abs(R[0])));
      EXPECT_NEAR(angle_measured, angle, 1e-6);
    }
  }
}

TEST(DualArmWorkspace, NearlyCoincidentEndEffectors) {
  std::mt19937 rng(55);
  const auto rig = test::panda_system();
  for (const double gap : {1e-4, 1e-7, 0.0}) {
    for (int trial = 0; trial < 6; ++trial) {
      const auto q = test::random_configuration(rng, rig);
      const Motor<double> M_r =
          motor(rotor(1.0, 2.0, 3.0, 2.0), std::array<double, 3>{gap, 0.0, 0.0});
      const auto system = test::with_relative_motor(rig, q, M_r);
      expect_all_jacobians_match(system, q, "gap " + std::to_string(gap));
    }
  }
}

TEST(DualArmWorkspace, ValueOnlyAndJacobianPathsAgreeAndCachesAreConsistent) {
  std::mt19937 rng(56);
  const auto system = test::panda_system();
  cdts::DualArmWorkspace<double, 7, 7> lazy(system), eager(system);
  for (int trial = 0; trial < 20; ++trial) {
    const auto q = test::random_configuration(rng, system);
    lazy.set_configuration(q);
    eager.set_configuration(q);
    // Values first, Jacobians later on one workspace; Jacobians first on the other.
    const Motor<double> M_a = lazy.absolute_motor();
    const PointPair<double> P = lazy.cooperative_pointpair();
    eager.evaluate_all(true);
    (void)lazy.absolute_motor_jacobian();
    (void)lazy.cooperative_pointpair_jacobian();
    for (int k = 0; k < 8; ++k) EXPECT_EQ(M_a[k], eager.absolute_motor()[k]);
    for (int k = 0; k < 10; ++k) EXPECT_EQ(P[k], eager.cooperative_pointpair()[k]);
    EXPECT_EQ((lazy.absolute_motor_jacobian() - eager.absolute_motor_jacobian()).norm(), 0.0);
    // The same q again keeps the caches (the references stay the same objects and values).
    const double* before = lazy.cooperative_pointpair_jacobian().data();
    lazy.set_configuration(Eigen::Matrix<double, 14, 1>(q));
    EXPECT_EQ(lazy.cooperative_pointpair_jacobian().data(), before);
    // The absolute position is the midpoint of the two end effectors (decoupled chart).
    const Eigen::Vector3d mid =
        0.5 * (translation_vector(eager.motor1()) + translation_vector(eager.motor2()));
    EXPECT_LT((translation_vector(eager.absolute_motor()) - mid).norm(), 1e-12);
  }
}

TEST(DualArmWorkspace, RequestedJacobiansComeWithTheValuesAndChangeNoResult) {
  // request_jacobians(): the value accessors compute each arm's FK with its Jacobian, so the
  // Jacobians asked for afterwards are already there; every result is the Jacobian-first
  // workspace's, bit for bit. A new q drops the request.
  std::mt19937 rng(58);
  const auto system = test::panda_system();
  cdts::DualArmWorkspace<double, 7, 7> requested(system), eager(system);
  for (int trial = 0; trial < 20; ++trial) {
    const auto q = test::random_configuration(rng, system);
    requested.set_configuration(q);
    requested.request_jacobians();
    eager.set_configuration(q);
    const Point<double> X1 = requested.point1();
    const double* J_x1 = requested.point1_jacobian().data();
    const Motor<double> M2 = requested.motor2();
    EXPECT_EQ(requested.point1_jacobian().data(), J_x1);
    eager.evaluate_all();
    for (int k = 0; k < 5; ++k) EXPECT_EQ(X1[k], eager.point1()[k]);
    for (int k = 0; k < 8; ++k) EXPECT_EQ(M2[k], eager.motor2()[k]);
    EXPECT_EQ((requested.cooperative_pointpair_jacobian() - eager.cooperative_pointpair_jacobian())
                  .norm(),
              0.0);
    EXPECT_EQ(
        (requested.motor_jacobian(cdts::Motion::arm2) - eager.motor_jacobian(cdts::Motion::arm2))
            .norm(),
        0.0);
  }
}

// Issue 15: the workspace's arm1_kinematics() (FK and Jacobian of arm 1) is what the old,
// misleading arm1() computed; the deprecated name still forwards to it for one release.
TEST(DualArmWorkspace, ArmKinematicsAreTheChainsEndEffectorAndJacobian) {
  std::mt19937 rng(57);
  const auto system = test::panda_system();
  cdts::DualArmWorkspace<double, 7, 7> ws(system);
  const auto q = test::random_configuration(rng, system);
  ws.set_configuration(q);
  Chain<double, 7>::MotorJacobian J1, J2;
  const Motor<double> M1 = system.arm1().end_effector(q.head<7>(), &J1);
  const Motor<double> M2 = system.arm2().end_effector(q.tail<7>(), &J2);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(ws.arm1_kinematics().motor[k], M1[k]);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(ws.arm2_kinematics().motor[k], M2[k]);
  EXPECT_EQ(ws.arm1_kinematics().jacobian, J1);
  EXPECT_EQ(ws.arm2_kinematics().jacobian, J2);
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  EXPECT_EQ(&ws.arm1(), &ws.arm1_kinematics());
  EXPECT_EQ(&ws.arm2(), &ws.arm2_kinematics());
#pragma GCC diagnostic pop
}

// Issue 15: motor_jacobian(Motion::arm1|arm2) is the matrix the chain computes arm k's Jacobian
// into (no padded copy): arm k's columns are bit for bit the chain's own Jacobian and the other
// arm's columns exactly +0, whichever quantity asked for the arms' FK first, over several
// configurations; a NaN in arm 1's q reaches arm 1's columns only (as NaNs: their sign and
// payload may differ between the workspace's compiled chain call and this one).
template <class System>
void expect_arm_jacobians_in_their_own_columns(const System& system, std::mt19937& rng) {
  cdts::DualArmWorkspace<double, System::Chain1::joints_at_compile_time,
                         System::Chain2::joints_at_compile_time>
      ws(system);
  const int n1 = system.dof1(), n2 = system.dof2();
  const Eigen::MatrixXd zero1 = Eigen::MatrixXd::Zero(8, n1), zero2 = Eigen::MatrixXd::Zero(8, n2);
  for (int trial = 0; trial < 10; ++trial) {
    auto q = test::random_configuration(rng, system);
    if (trial == 9) q[0] = std::numeric_limits<double>::quiet_NaN();
    ws.set_configuration(q);
    if (trial % 2 == 1) (void)ws.absolute_motor_jacobian();  // FK with Jacobians asked elsewhere
    typename System::Chain1::MotorJacobian J1;
    typename System::Chain2::MotorJacobian J2;
    const Motor<double> M1 = system.arm1().end_effector(q.head(n1), &J1);
    const Motor<double> M2 = system.arm2().end_effector(q.tail(n2), &J2);
    const auto& padded1 = ws.motor_jacobian(cdts::Motion::arm1);
    const auto& padded2 = ws.motor_jacobian(cdts::Motion::arm2);
    EXPECT_TRUE(test::same_bits_or_both_nan(padded1.leftCols(n1), J1)) << trial;
    EXPECT_TRUE(test::same_bits(padded2.rightCols(n2), J2)) << trial;
    EXPECT_TRUE(test::same_bits(padded1.rightCols(n2), zero2)) << trial;
    EXPECT_TRUE(test::same_bits(padded2.leftCols(n1), zero1)) << trial;
    for (int k = 0; k < 8; ++k) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(ws.motor(cdts::Motion::arm1)[k]),
                std::bit_cast<std::uint64_t>(M1[k]));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(ws.motor(cdts::Motion::arm2)[k]),
                std::bit_cast<std::uint64_t>(M2[k]));
    }
    EXPECT_TRUE(test::same_bits_or_both_nan(ws.arm1_kinematics().jacobian, J1)) << trial;
    EXPECT_TRUE(test::same_bits(ws.arm2_kinematics().jacobian, J2)) << trial;
  }
  // White box: the stacked matrix is where the chain writes. After a new configuration, a
  // quantity that needs the arms' Jacobians (here M_r's) leaves arm 1's new Jacobian in it, before
  // motor_jacobian(Motion::arm1) is asked again (a padded copy would still hold the old one).
  const auto& padded1 = ws.motor_jacobian(cdts::Motion::arm1);
  const auto q = test::random_configuration(rng, system);
  ws.set_configuration(q);
  (void)ws.relative_motor_jacobian();
  typename System::Chain1::MotorJacobian J1;
  (void)system.arm1().end_effector(q.head(n1), &J1);
  EXPECT_TRUE(test::same_bits(padded1.leftCols(n1), J1));
  EXPECT_EQ(&padded1, &ws.motor_jacobian(cdts::Motion::arm1));
}

TEST(DualArmWorkspace, ArmMotorJacobiansAreTheChainsJacobiansInTheirOwnColumns) {
  std::mt19937 rng(59);
  expect_arm_jacobians_in_their_own_columns(test::panda_system(), rng);
  expect_arm_jacobians_in_their_own_columns(test::panda_7_6_system(), rng);
  const auto rig = test::panda_system();
  const cdts::DualArm<double, Eigen::Dynamic, Eigen::Dynamic> dynamic(
      rig.arm1().cast<double, Eigen::Dynamic>(), rig.arm2().cast<double, Eigen::Dynamic>());
  expect_arm_jacobians_in_their_own_columns(dynamic, rng);
  const cdts::DualArm<double, 7, Eigen::Dynamic> mixed(
      rig.arm1(), test::six_joint_panda().cast<double, Eigen::Dynamic>());
  expect_arm_jacobians_in_their_own_columns(mixed, rng);
}

TEST(DualArmWorkspace, BadInputGivesClearErrorsOrDocumentedNaN) {
  const auto system = test::panda_system();
  cdts::DualArmWorkspace<double, 7, 7> ws(system);
  EXPECT_THROW((void)ws.relative_motor(), std::logic_error);
  EXPECT_THROW(ws.set_configuration(Eigen::VectorXd::Zero(13)), std::invalid_argument);
  Eigen::Matrix<double, 14, 1> q = Eigen::Matrix<double, 14, 1>::Zero();
  q[3] = std::numeric_limits<double>::quiet_NaN();
  ws.set_configuration(q);
  EXPECT_TRUE(std::isnan(ws.relative_motor()[0]));  // NaN propagates, nothing crashes
  (void)ws.cooperative_pointpair_jacobian();
  EXPECT_FALSE(ws.cooperative_pointpair_jacobian().leftCols<7>().allFinite());
  EXPECT_TRUE(ws.point2_jacobian().allFinite());  // arm 2 is untouched by arm 1's NaN
}

}  // namespace
}  // namespace conga
