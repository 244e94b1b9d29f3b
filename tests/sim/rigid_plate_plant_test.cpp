// conga/sim/rigid_plate_plant.hpp: the two Pandas and the plate in compliant grasps.
#include "conga/sim/rigid_plate_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "sim/plant_fixtures.hpp"

namespace conga::sim {
namespace {

using test::HoldController;
using test::home;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double distance(const Pose& a, const Pose& b) {
  return (a.position - b.position).norm();
}

/// Runs `steps` steps of the hold controller around q_ref; returns the first non-ok status (or ok).
PlantStatus hold(RigidPlatePlant& plant, HoldController& ctl, const DualVector& q_ref, int steps) {
  for (int k = 0; k < steps; ++k) {
    const PlantStatus s = plant.step(ctl.torque(plant, q_ref));
    if (s != PlantStatus::ok) return s;
  }
  return PlantStatus::ok;
}

TEST(RigidPlatePlant, ResetPlacesALevelPlateBetweenTheHandsWithUnstrainedGrasps) {
  RigidPlatePlant plant;
  EXPECT_EQ(plant.status(), PlantStatus::not_reset);
  ASSERT_EQ(plant.reset(home(), DualVector::Zero()), PlantStatus::ok);
  EXPECT_EQ(plant.time(), 0.0);
  EXPECT_DOUBLE_EQ(plant.time_step(), 0.001);
  const Pose h1 = plant.hand_pose(0), h2 = plant.hand_pose(1), p = plant.plate_pose();
  // Home TCP: (0.30689, 0, 0.48688) from each base, bases at (0, ∓0.5, 1).
  EXPECT_NEAR(h1.position.x(), 0.30689, 1e-4);
  EXPECT_NEAR(h1.position.y(), -0.5, 1e-9);
  EXPECT_NEAR(h1.position.z(), 1.48688, 1e-4);
  EXPECT_LT((p.position - 0.5 * (h1.position + h2.position)).norm(), 1e-12);
  EXPECT_NEAR(plant.plate_tilt(), 0.0, 1e-12);
  // The plate's x axis (its long side) runs from hand 1 to hand 2.
  EXPECT_NEAR((p.orientation * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0.0,
              1e-12);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(plant.grasp_error(i).translation, 1e-12);
    EXPECT_LT(plant.grasp_error(i).rotation, 1e-7);
    EXPECT_TRUE(plant.grasp_active(i));
  }
  EXPECT_EQ(plant.plate_velocity(), Eigen::Vector3d::Zero());
  EXPECT_THROW((void)plant.hand_pose(2), std::out_of_range);
}

TEST(RigidPlatePlant, InvalidOptionsThrowAtConstruction) {
  RigidPlatePlantOptions o;
  o.plate.mass = -1.0;
  EXPECT_THROW(RigidPlatePlant{o}, std::invalid_argument);
  o = {};
  o.substeps = 0;
  EXPECT_THROW(RigidPlatePlant{o}, std::invalid_argument);
  o = {};
  o.grasp.rotational_stiffness = kNaN;
  EXPECT_THROW(RigidPlatePlant{o}, std::invalid_argument);
  EXPECT_TRUE(RigidPlatePlantOptions{}.is_valid());
}

TEST(RigidPlatePlant, GravityCompensatedHoldKeepsArmsAndPlateStill) {
  // Three seconds here; rigid_plate_plant_long_test.cpp holds for ten (label `long`).
  test::expect_still_hold(3000);
}

TEST(RigidPlatePlant, WithoutTheHoldingTorquesTheArmsAndThePlateFall) {
  // The counterpart of the hold test: the same start under τ = 0 moves by centimetres.
  RigidPlatePlant plant;
  ASSERT_EQ(plant.reset(home(), DualVector::Zero()), PlantStatus::ok);
  const Pose start = plant.plate_pose();
  for (int k = 0; k < 300; ++k) (void)plant.step(DualVector::Zero());
  EXPECT_GT(distance(plant.plate_pose(), start), 0.02);
  EXPECT_LT(plant.plate_pose().position.z(), start.position.z() - 0.02);
}

/// A joint offset of joints 2, 4, 6 that moves the hand in its vertical plane without turning it
/// (their axes are parallel at home), so that equal offsets on both arms move both hands alike.
DualVector translating_offset(const RigidPlatePlant& plant, double a, double b) {
  const Eigen::Matrix<double, 6, 7> J = plant.arm(0).geometric_jacobian(home().head<7>());
  const Eigen::Vector3d w2 = J.col(1).tail<3>(), w4 = J.col(3).tail<3>(), w6 = J.col(5).tail<3>();
  EXPECT_LT(w2.cross(w4).norm() + w2.cross(w6).norm(), 1e-9);
  const double c = -(a * w2.dot(w6) + b * w4.dot(w6)) / w6.squaredNorm();
  DualVector d = DualVector::Zero();
  d[1] = d[8] = a;
  d[3] = d[10] = b;
  d[5] = d[12] = c;
  return d;
}

TEST(RigidPlatePlant, EqualHandMotionsCarryThePlate) {
  RigidPlatePlant plant;
  ASSERT_EQ(plant.reset(home(), DualVector::Zero()), PlantStatus::ok);
  HoldController ctl(plant, 400.0, 40.0);
  const Pose plate0 = plant.plate_pose(), hand0 = plant.hand_pose(0);
  const DualVector target = home() + translating_offset(plant, 0.1, 0.1);
  double worst_error = 0.0;
  for (int k = 0; k < 1500; ++k) {
    // A smooth ramp to the target over the first second.
    const double s = std::min(1.0, k / 1000.0);
    const double blend = s * s * (3.0 - 2.0 * s);
    ASSERT_EQ(plant.step(ctl.torque(plant, home() + blend * (target - home()))), PlantStatus::ok);
    worst_error =
        std::max({worst_error, plant.grasp_error(0).translation, plant.grasp_error(1).translation});
  }
  const Eigen::Vector3d hand_moved = plant.hand_pose(0).position - hand0.position;
  const Eigen::Vector3d plate_moved = plant.plate_pose().position - plate0.position;
  ASSERT_GT(hand_moved.norm(), 0.03);  // the hands really travelled
  EXPECT_LT((plate_moved - hand_moved).norm(), 1e-3);
  EXPECT_LT(worst_error, 1e-3);
  EXPECT_LT(plant.plate_tilt(), 1e-3);
}

TEST(RigidPlatePlant, TiltingBothHandsTiltsThePlate) {
  RigidPlatePlant plant;
  ASSERT_EQ(plant.reset(home(), DualVector::Zero()), PlantStatus::ok);
  HoldController ctl(plant, 400.0, 40.0);
  // Joint 6's axis is horizontal along world y at home: turning it on both arms rolls both hands
  // about the line through them, the plate's long axis.
  const Eigen::Matrix<double, 6, 7> J = plant.arm(0).geometric_jacobian(home().head<7>());
  ASSERT_NEAR(std::abs(J(4, 5)), 1.0, 1e-9);
  DualVector target = home();
  target[5] += 0.1;
  target[12] += 0.1;
  ASSERT_EQ(hold(plant, ctl, target, 1500), PlantStatus::ok);
  EXPECT_NEAR(plant.plate_tilt(), 0.1, 0.01);
  EXPECT_LT(plant.grasp_error(0).rotation, 0.01);
}

TEST(RigidPlatePlant, ARelativeMotionStrainsTheGraspsAndTheirWrenchPullsBack) {
  RigidPlatePlant plant;
  ASSERT_EQ(plant.reset(home(), DualVector::Zero()), PlantStatus::ok);
  HoldController ctl(plant, 1000.0, 8.0);
  ASSERT_EQ(hold(plant, ctl, home(), 500), PlantStatus::ok);
  const double settled = plant.grasp_error(0).translation;
  // Arm 1 alone turns about its base axis: hand 1 moves sideways (along world x) while arm 2 holds.
  DualVector target = home();
  target[0] += 0.05;
  ASSERT_EQ(hold(plant, ctl, target, 500), PlantStatus::ok);
  const double strained = plant.grasp_error(0).translation;
  EXPECT_LT(settled, 1.2e-4);  // the weight's sag, m g / (2 k_t) = 0.1 mm
  EXPECT_GT(strained, 4.0 * settled);
  EXPECT_GT(strained, 4e-4);
  const Vector6d s = plant.grasp_deflection(0);
  const Vector6d w = plant.grasp_wrench(0);
  // The restoring force opposes the deflection, and on arm 1 it resists the commanded turn.
  EXPECT_LT(w.head<3>().dot(s.head<3>()), 0.0);
  const Eigen::Matrix<double, 6, 7> J = plant.arm(0).geometric_jacobian(plant.q().head<7>());
  EXPECT_LT((J.transpose() * w)[0], -1.0);
  // Undo the motion: the strain relaxes back.
  ASSERT_EQ(hold(plant, ctl, home(), 1000), PlantStatus::ok);
  EXPECT_LT(plant.grasp_error(0).translation, 2.0 * settled);
}

TEST(RigidPlatePlant, TorquesSaturateAtTheEffortLimits) {
  RigidPlatePlantOptions o;
  o.with_plate = false;
  RigidPlatePlant plant(o);
  ASSERT_EQ(plant.reset(home(), DualVector::Zero()), PlantStatus::ok);
  DualVector tau = DualVector::Constant(500.0);
  tau[3] = -500.0;
  tau[9] = 5.0;  // within its limit
  ASSERT_EQ(plant.step(tau), PlantStatus::ok);
  DualVector expected;
  expected << 87, 87, 87, -87, 12, 12, 12, 87, 87, 5, 87, 12, 12, 12;
  EXPECT_EQ(plant.applied_torque(), expected);
  EXPECT_EQ(plant.counters().saturated_steps, 1);
  ASSERT_EQ(plant.step(DualVector::Constant(1.0)), PlantStatus::ok);
  EXPECT_EQ(plant.applied_torque(), DualVector::Constant(1.0));
  EXPECT_EQ(plant.counters().saturated_steps, 1);
  EXPECT_EQ(plant.counters().steps, 2);
}

TEST(RigidPlatePlant, APositionLimitStopsTheJointInelastically) {
  RigidPlatePlantOptions o;
  o.with_plate = false;
  RigidPlatePlant plant(o);
  DualVector q = home();
  q[0] = 2.85;  // joint 1's limit is 2.8973
  ASSERT_EQ(plant.reset(q, DualVector::Zero()), PlantStatus::ok);
  HoldController ctl(plant, 100.0, 10.0);
  DualVector target = q;
  target[0] = 3.5;  // beyond the stop
  ASSERT_EQ(hold(plant, ctl, target, 1000), PlantStatus::ok);
  EXPECT_EQ(plant.q()[0], 2.8973);
  EXPECT_EQ(plant.qd()[0], 0.0);
  EXPECT_GT(plant.counters().position_limit_steps, 500);
  EXPECT_LE(plant.counters().position_limit_steps, 1000);
  // Pulling away leaves the stop.
  ASSERT_EQ(hold(plant, ctl, q, 300), PlantStatus::ok);
  EXPECT_LT(plant.q()[0], 2.8973 - 0.01);
}

TEST(RigidPlatePlant, JointSpeedsAreClampedToTheVelocityLimits) {
  RigidPlatePlantOptions o;
  o.with_plate = false;
  RigidPlatePlant plant(o);
  ASSERT_EQ(plant.reset(home(), DualVector::Zero()), PlantStatus::ok);
  HoldController ctl(plant, 100.0, 10.0);
  double fastest = 0.0;
  for (int k = 0; k < 400; ++k) {
    DualVector tau = ctl.torque(plant, home());
    tau[6] = 12.0;  // joint 7 of arm 1, full torque: its small inertia spins it up fast
    ASSERT_EQ(plant.step(tau), PlantStatus::ok);
    fastest = std::max(fastest, std::abs(plant.qd()[6]));
  }
  EXPECT_EQ(fastest, 2.61);
  EXPECT_GT(plant.counters().velocity_limit_steps, 10);
}

TEST(RigidPlatePlant, MeasurementNoiseIsSeededAndDeterministic) {
  RigidPlatePlantOptions o;
  o.position_noise_std = 1e-3;
  o.velocity_noise_std = 1e-2;
  o.noise_seed = 42;
  RigidPlatePlant a(o), b(o);
  o.noise_seed = 43;
  RigidPlatePlant c(o);
  for (RigidPlatePlant* p : {&a, &b, &c})
    ASSERT_EQ(p->reset(home(), DualVector::Zero()), PlantStatus::ok);
  HoldController ca(a, 100.0, 10.0), cb(b, 100.0, 10.0), cc(c, 100.0, 10.0);
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int k = 0; k < 500; ++k) {
    ASSERT_EQ(a.step(ca.torque(a, home())), PlantStatus::ok);
    ASSERT_EQ(b.step(cb.torque(b, home())), PlantStatus::ok);
    ASSERT_EQ(c.step(cc.torque(c, home())), PlantStatus::ok);
    // The controllers read the noisy joints, so the noise feeds back into the trajectory.
    ASSERT_EQ(a.q(), b.q()) << k;
    ASSERT_EQ(a.measured_q(), b.measured_q()) << k;
    ASSERT_EQ(a.measured_qd(), b.measured_qd()) << k;
    ASSERT_EQ(a.plate_pose().position, b.plate_pose().position) << k;
    const DualVector e = a.measured_q() - a.q();
    sum += e.sum();
    sum2 += e.squaredNorm();
    n += dual_arm_dof;
  }
  EXPECT_NE(a.measured_q(), c.measured_q());
  EXPECT_NE(a.q(), c.q());
  const double mean = sum / n, std = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 1e-4);
  EXPECT_NEAR(std, 1e-3, 0.05e-3);
  // A reset restarts the noise sequence.
  ASSERT_EQ(a.reset(home(), DualVector::Zero()), PlantStatus::ok);
  ASSERT_EQ(b.reset(home(), DualVector::Zero()), PlantStatus::ok);
  (void)a.step(DualVector::Zero());
  RigidPlatePlantOptions fresh_options = a.options();
  RigidPlatePlant fresh(fresh_options);
  ASSERT_EQ(fresh.reset(home(), DualVector::Zero()), PlantStatus::ok);
  (void)fresh.step(DualVector::Zero());
  EXPECT_EQ(a.measured_q(), fresh.measured_q());
}

TEST(RigidPlatePlant, ADisturbanceActsExactlyInItsWindow) {
  RigidPlatePlant reference, pushed;
  Disturbance d;
  d.target = DisturbanceTarget::plate;
  d.start = 0.1;
  d.duration = 0.05;
  d.force = Eigen::Vector3d(20.0, 0.0, 0.0);
  pushed.add_disturbance(d);
  ASSERT_EQ(reference.reset(home(), DualVector::Zero()), PlantStatus::ok);
  ASSERT_EQ(pushed.reset(home(), DualVector::Zero()), PlantStatus::ok);
  HoldController cr(reference, 400.0, 40.0), cp(pushed, 400.0, 40.0);
  for (int k = 0; k < 300; ++k) {
    ASSERT_EQ(reference.step(cr.torque(reference, home())), PlantStatus::ok);
    ASSERT_EQ(pushed.step(cp.torque(pushed, home())), PlantStatus::ok);
    // Identical up to t = 0.1 s (100 steps); the 101st step (from 0.100 to 0.101 s) is pushed.
    if (k < 100) {
      ASSERT_EQ(reference.plate_pose().position, pushed.plate_pose().position) << k;
    } else if (k == 100) {
      ASSERT_GT(pushed.plate_pose().position.x(), reference.plate_pose().position.x());
    }
  }
  EXPECT_GT(pushed.plate_pose().position.x() - reference.plate_pose().position.x(), -1.0);
  // A push on hand 2 moves hand 2 along the push.
  RigidPlatePlantOptions o;
  o.with_plate = false;
  RigidPlatePlant free_ref(o), free_pushed(o);
  d.target = DisturbanceTarget::hand2;
  d.start = 0.0;
  d.force = Eigen::Vector3d(0.0, 0.0, 30.0);
  free_pushed.add_disturbance(d);
  ASSERT_EQ(free_ref.reset(home(), DualVector::Zero()), PlantStatus::ok);
  ASSERT_EQ(free_pushed.reset(home(), DualVector::Zero()), PlantStatus::ok);
  HoldController fr(free_ref, 100.0, 10.0), fp(free_pushed, 100.0, 10.0);
  for (int k = 0; k < 50; ++k) {
    ASSERT_EQ(free_ref.step(fr.torque(free_ref, home())), PlantStatus::ok);
    ASSERT_EQ(free_pushed.step(fp.torque(free_pushed, home())), PlantStatus::ok);
  }
  EXPECT_GT(free_pushed.hand_pose(1).position.z() - free_ref.hand_pose(1).position.z(), 1e-3);
  EXPECT_LT((free_pushed.hand_pose(0).position - free_ref.hand_pose(0).position).norm(), 1e-12);
  pushed.clear_disturbances();
  const Disturbance negative{DisturbanceTarget::plate, 0.0, -1.0, Eigen::Vector3d::Zero(),
                             Eigen::Vector3d::Zero()};
  EXPECT_THROW(pushed.add_disturbance(negative), std::invalid_argument);
}

TEST(RigidPlatePlant, ANonFiniteTorqueIsRefusedAndLeavesTheStateAlone) {
  RigidPlatePlant plant;
  ASSERT_EQ(plant.step(DualVector::Zero()), PlantStatus::not_reset);
  ASSERT_EQ(plant.reset(home(), DualVector::Zero()), PlantStatus::ok);
  HoldController ctl(plant, 100.0, 10.0);
  ASSERT_EQ(hold(plant, ctl, home(), 10), PlantStatus::ok);
  const DualVector q = plant.q(), qd = plant.qd();
  const Pose plate = plant.plate_pose();
  for (double bad : {kNaN, kInf, -kInf}) {
    DualVector tau = ctl.torque(plant, home());
    tau[9] = bad;
    EXPECT_EQ(plant.step(tau), PlantStatus::non_finite_input);
    EXPECT_EQ(plant.status(), PlantStatus::non_finite_input);
    EXPECT_EQ(plant.q(), q);
    EXPECT_EQ(plant.qd(), qd);
    EXPECT_EQ(plant.plate_pose().position, plate.position);
    EXPECT_DOUBLE_EQ(plant.time(), 0.01);
  }
  EXPECT_EQ(plant.step(ctl.torque(plant, home())), PlantStatus::ok);  // not latched
}

TEST(RigidPlatePlant, ABadResetIsRefused) {
  RigidPlatePlant plant;
  DualVector q = home();
  q[4] = kNaN;
  EXPECT_EQ(plant.reset(q, DualVector::Zero()), PlantStatus::non_finite_state);
  EXPECT_EQ(plant.step(DualVector::Zero()), PlantStatus::not_reset);
  q = home();
  q[3] = 0.0;  // joint 4's upper limit is −0.0698
  EXPECT_EQ(plant.reset(q, DualVector::Zero()), PlantStatus::out_of_limits);
  DualVector qd = DualVector::Zero();
  qd[8] = 3.0;
  EXPECT_EQ(plant.reset(home(), qd), PlantStatus::out_of_limits);
  qd[8] = kInf;
  EXPECT_EQ(plant.reset(home(), qd), PlantStatus::non_finite_state);
  EXPECT_EQ(plant.step(DualVector::Zero()), PlantStatus::not_reset);
}

TEST(RigidPlatePlant, AMegaNewtonPushIsReportedAndNothingTurnsNaN) {
  RigidPlatePlant plant;
  Disturbance d;
  d.target = DisturbanceTarget::plate;
  d.start = 0.05;
  d.duration = 0.01;
  d.force = Eigen::Vector3d(0.0, 1e6, 0.0);
  plant.add_disturbance(d);
  ASSERT_EQ(plant.reset(home(), DualVector::Zero()), PlantStatus::ok);
  HoldController ctl(plant, 100.0, 10.0);
  PlantStatus s = PlantStatus::ok;
  int k = 0;
  for (; k < 200 && s != PlantStatus::diverged; ++k) {
    s = plant.step(ctl.torque(plant, home()));
    if (k < 50) {
      ASSERT_EQ(s, PlantStatus::ok);
    }
  }
  // Within the 10 ms window the plate leaves the sane range; the plant says so and stops.
  EXPECT_EQ(s, PlantStatus::diverged);
  EXPECT_LE(k, 60);
  EXPECT_TRUE(plant.q().allFinite());
  EXPECT_TRUE(plant.qd().allFinite());
  EXPECT_TRUE(plant.plate_pose().position.allFinite());
  const DualVector q = plant.q();
  const double t = plant.time();
  EXPECT_EQ(plant.step(DualVector::Zero()), PlantStatus::diverged);  // latched
  EXPECT_EQ(plant.q(), q);
  EXPECT_EQ(plant.time(), t);
  // A reset recovers.
  plant.clear_disturbances();
  EXPECT_EQ(plant.reset(home(), DualVector::Zero()), PlantStatus::ok);
  EXPECT_EQ(plant.step(ctl.torque(plant, home())), PlantStatus::ok);
}

TEST(RigidPlatePlant, AMegaNewtonPushOnAHandIsReported) {
  RigidPlatePlant plant;
  plant.add_disturbance({DisturbanceTarget::hand1, 0.0, 0.01, Eigen::Vector3d(0.0, 0.0, 1e6),
                         Eigen::Vector3d::Zero()});
  ASSERT_EQ(plant.reset(home(), DualVector::Zero()), PlantStatus::ok);
  HoldController ctl(plant, 100.0, 10.0);
  PlantStatus s = PlantStatus::ok;
  for (int k = 0; k < 100 && s == PlantStatus::ok; ++k) s = plant.step(ctl.torque(plant, home()));
  // The hand is yanked at its speed limits and the plate flung: either the grasp breaks first or
  // the plate leaves the sane range first; both are reported, nothing is NaN.
  EXPECT_TRUE(s == PlantStatus::grasp_lost || s == PlantStatus::diverged) << to_string(s);
  EXPECT_GT(plant.counters().velocity_limit_steps, 0);
  EXPECT_TRUE(plant.plate_pose().position.allFinite());
  EXPECT_TRUE(plant.q().allFinite());
}

TEST(RigidPlatePlant, APlateTooHeavyForTheArmsSaturatesThemAndDrops) {
  RigidPlatePlantOptions o;
  o.plate.mass = 200.0;  // 1 kN per hand; the shoulders give 87 N·m
  RigidPlatePlant plant(o);
  ASSERT_EQ(plant.reset(home(), DualVector::Zero()), PlantStatus::ok);
  HoldController ctl(plant, 100.0, 10.0);
  const double z0 = plant.plate_pose().position.z();
  PlantStatus s = PlantStatus::ok;
  int k = 0;
  for (; k < 3000 && s == PlantStatus::ok; ++k) s = plant.step(ctl.torque(plant, home()));
  EXPECT_TRUE(s == PlantStatus::grasp_lost || s == PlantStatus::diverged) << to_string(s);
  EXPECT_GT(plant.counters().saturated_steps, k / 2);
  EXPECT_LT(plant.plate_pose().position.z(), z0 - 0.05);
  EXPECT_TRUE(plant.plate_pose().position.allFinite());
}

TEST(RigidPlatePlant, ALostGraspReleasesThePlateWhichThenFalls) {
  RigidPlatePlantOptions o;
  o.grasp.break_translation = 5e-4;
  RigidPlatePlant plant(o);
  ASSERT_EQ(plant.reset(home(), DualVector::Zero()), PlantStatus::ok);
  HoldController ctl(plant, 1000.0, 8.0);
  DualVector target = home();
  target[0] += 0.05;
  PlantStatus s = PlantStatus::ok;
  for (int k = 0; k < 1000 && s == PlantStatus::ok; ++k) s = plant.step(ctl.torque(plant, target));
  ASSERT_EQ(s, PlantStatus::grasp_lost);
  const int still_holding = plant.grasp_active(0) + plant.grasp_active(1);
  EXPECT_EQ(still_holding, 1);
  EXPECT_EQ(plant.step(ctl.torque(plant, target)), PlantStatus::grasp_lost);  // every later step
}

TEST(RigidPlatePlant, TheImplicitStepAgreesWithSubSteppedExplicitEuler) {
  // The explicit route passes the grasp wrenches through dynamics::forward_dynamics' external
  // wrench; the implicit one maps them with Jᵀ itself. Both integrate the same model.
  RigidPlatePlantOptions explicit_options;
  explicit_options.integrator = Integrator::semi_implicit_euler;
  explicit_options.substeps = 10;
  RigidPlatePlant implicit_plant, explicit_plant(explicit_options);
  ASSERT_EQ(implicit_plant.reset(home(), DualVector::Zero()), PlantStatus::ok);
  ASSERT_EQ(explicit_plant.reset(home(), DualVector::Zero()), PlantStatus::ok);
  HoldController ci(implicit_plant, 1000.0, 8.0), ce(explicit_plant, 1000.0, 8.0);
  DualVector target = home();
  target[0] += 0.02;
  target[12] += 0.1;
  for (int k = 0; k < 500; ++k) {
    ASSERT_EQ(implicit_plant.step(ci.torque(implicit_plant, target)), PlantStatus::ok);
    ASSERT_EQ(explicit_plant.step(ce.torque(explicit_plant, target)), PlantStatus::ok);
  }
  EXPECT_LT((implicit_plant.q() - explicit_plant.q()).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT(distance(implicit_plant.plate_pose(), explicit_plant.plate_pose()), 1e-4);
  EXPECT_NEAR(implicit_plant.grasp_error(0).translation, explicit_plant.grasp_error(0).translation,
              1e-4);
  EXPECT_GT(implicit_plant.grasp_error(0).translation, 2.5e-4);  // the comparison has substance
}

TEST(RigidPlatePlant, EnergyIsKeptWithoutDampingOrGravity) {
  // A gentle push in zero gravity, then a free motion of the closed chain: with the grasp
  // dampers off the total energy (kinetic + spring) should stay put up to the integrator's O(Δt).
  RigidPlatePlantOptions o;
  o.gravity.setZero();
  o.grasp.translational_damping = 0.0;
  o.grasp.rotational_damping = 0.0;
  o.enforce_joint_limits = false;
  RigidPlatePlant plant(o);
  ASSERT_EQ(plant.reset(home(), DualVector::Zero()), PlantStatus::ok);
  DualVector push = DualVector::Zero();
  push[0] = push[7] = 0.6;
  push[3] = push[10] = -0.6;
  push[5] = push[12] = 0.1;
  for (int k = 0; k < 300; ++k) ASSERT_EQ(plant.step(push), PlantStatus::ok);
  const double e0 = plant.energy().total();
  ASSERT_GT(e0, 0.1);
  double worst = 0.0;
  for (int k = 0; k < 3000; ++k) {
    ASSERT_EQ(plant.step(DualVector::Zero()), PlantStatus::ok);
    worst = std::max(worst, std::abs(plant.energy().total() - e0));
  }
  EXPECT_LT(worst, 0.01 * e0);
  EXPECT_GT(plant.qd().norm(), 0.1);  // still moving
}

TEST(RigidPlatePlant, JointFrictionDissipates) {
  RigidPlatePlantOptions o;
  o.with_plate = false;
  o.gravity.setZero();
  RigidPlatePlant plain(o);
  o.friction = dynamics::FrictionModel::sigmoid;
  RigidPlatePlant rubbing(o);
  DualVector qd = DualVector::Zero();
  qd[0] = 1.0;
  ASSERT_EQ(plain.reset(home(), qd), PlantStatus::ok);
  ASSERT_EQ(rubbing.reset(home(), qd), PlantStatus::ok);
  const double e_start = plain.energy().total();
  for (int k = 0; k < 500; ++k) {
    ASSERT_EQ(plain.step(DualVector::Zero()), PlantStatus::ok);
    ASSERT_EQ(rubbing.step(DualVector::Zero()), PlantStatus::ok);
  }
  const double e_plain = plain.energy().total(), e_rubbing = rubbing.energy().total();
  EXPECT_NEAR(e_plain, e_start, 1e-3 * e_start);
  EXPECT_LT(e_rubbing, 0.8 * e_plain);
  EXPECT_LT(rubbing.qd()[0], plain.qd()[0] - 0.2);
}

TEST(RigidPlatePlant, PlateLoadWrenchesBalanceTheWeight) {
  const Eigen::Vector3d center(0.3, 0.0, 1.5);
  const std::array<Eigen::Vector3d, 2> hands{Eigen::Vector3d(0.3, -0.4, 1.5),
                                             Eigen::Vector3d(0.3, 0.2, 1.5)};
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  const std::array<Vector6d, 2> w = plate_load_wrenches(center, 2.0, g, hands, GraspParameters{});
  // The plate feels −w_i at hand i: its weight and those forces are in equilibrium.
  Eigen::Vector3d force = 2.0 * g, moment = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < 2; ++i) {
    force -= w[i].head<3>();
    moment -= w[i].tail<3>() + (hands[i] - center).cross(w[i].head<3>());
  }
  EXPECT_LT(force.norm(), 1e-9);
  EXPECT_LT(moment.norm(), 1e-9);
  // The nearer hand carries more.
  EXPECT_LT(w[1].z(), w[0].z());
  const std::array<Vector6d, 2> one =
      plate_load_wrenches(center, 2.0, g, hands, GraspParameters{}, {false, true});
  EXPECT_EQ(one[0], Vector6d::Zero());
  EXPECT_NEAR(one[1].z(), 2.0 * g.z(), 1e-9);
}

}  // namespace
}  // namespace conga::sim
