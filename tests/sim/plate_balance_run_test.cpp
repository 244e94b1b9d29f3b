// Experiment D (paper section IV-D) in closed loop on conga's own plant: lift 20 cm, hold level,
// a push on one hand at t = 3 s, hold again. Thresholds from the issue; each figure is printed.
// The plant's default (stiff) grasp; a second run with a ten times softer grasp shows the loop
// does not depend on one stiffness.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/sanitizer.hpp"
#include "conga/robots/dual_panda_rig.hpp"
#include "conga/sim/plate_balance_run.hpp"
#include "conga/sim/plate_grasp_configuration.hpp"
#include "conga/sim/rigid_plate_plant.hpp"

namespace {

using namespace conga;

sim::RigidPlatePlantOptions soft_grasp() {
  sim::RigidPlatePlantOptions options;
  options.grasp.translational_stiffness = 5e3;
  options.grasp.rotational_stiffness = 100.0;
  options.grasp.translational_damping = 30.0;
  options.grasp.rotational_damping = 0.5;
  return options;
}

void lift_hold_push(const sim::RigidPlatePlantOptions& options) {
  const auto rig = robots::dual_panda_rig();
  const sim::DualVector q0 = sim::plate_grasp_configuration(rig);
  sim::RigidPlatePlant plant(options, rig);
  sim::PlateBalanceController controller(rig, q0);
  sim::PlateBalanceSettings settings;
  settings.duration = 5.0;
  sim::Disturbance push;
  push.target = sim::DisturbanceTarget::hand1;
  push.start = 3.0;
  push.duration = 0.5;
  push.force = Eigen::Vector3d(20.0, 0.0, 0.0);
  settings.push = push;
  const sim::PlateBalanceRun run = sim::run_plate_balance(plant, controller, q0, settings);
  const sim::PlateBalanceMetrics& m = run.metrics;
  std::printf(
      "hold tilt %.4f deg, push tilt %.3f deg, 1 s after %.4f deg, grasp %.2e m / %.2e rad, lift "
      "%.4f m, drift %.2e m, other arm %.3f rad, saturated %ld, MPC mean %.3f ms, rtf %.1f\n",
      m.hold_max_tilt_deg, m.push_max_tilt_deg, m.tilt_1s_after_push_deg, m.hold_max_grasp_error_m,
      m.hold_max_grasp_error_rad, m.lift_height_m, m.hold_drift_m, m.other_arm_motion_rad,
      m.torque_limit_violations, run.timing.mpc_mean_solve_ms, run.timing.realtime_factor);
  ASSERT_FALSE(run.aborted) << run.message << " (" << sim::to_string(run.status) << ")";
  EXPECT_LE(m.hold_max_tilt_deg, 1.0);
  EXPECT_LE(m.hold_max_grasp_error_m, 2e-3);
  EXPECT_LE(m.hold_max_grasp_error_rad, 0.01);
  EXPECT_GT(m.push_max_tilt_deg, m.hold_max_tilt_deg);  // the push is felt …
  EXPECT_LE(m.push_max_tilt_deg, 5.0);                  // … and the plate stays level enough
  EXPECT_LE(m.tilt_1s_after_push_deg, 1.0);
  EXPECT_GT(m.other_arm_motion_rad, 0.02);  // the other arm adapts
  EXPECT_NEAR(m.lift_height_m, 0.20, 0.005);
  EXPECT_EQ(m.torque_limit_violations, 0);
  EXPECT_EQ(m.mpc_failed_ticks, 0);
  EXPECT_EQ(m.mpc_ticks, 500);
}

TEST(PlateBalanceRun, LiftsHoldsLevelAndRecoversFromAPush) {
  lift_hold_push({});
}

TEST(PlateBalanceRun, ASoftGraspWorksToo) {
  CONGA_SKIP_UNDER_SANITIZERS("PlateBalanceRun.LiftsHoldsLevelAndRecoversFromAPush");
  lift_hold_push(soft_grasp());
}

TEST(PlateBalanceRun, UndisturbedHoldKeepsTheRobotsStill) {
  CONGA_SKIP_UNDER_SANITIZERS("PlateBalanceRun.LiftsHoldsLevelAndRecoversFromAPush");
  const auto rig = robots::dual_panda_rig();
  const sim::DualVector q0 = sim::plate_grasp_configuration(rig);
  sim::RigidPlatePlant plant({}, rig);
  sim::PlateBalanceParameters parameters;
  parameters.lift_height = 0.0;  // hold from the start: 5 s of pure hold after settling
  parameters.lift_duration = 0.5;
  sim::PlateBalanceController controller(rig, q0, parameters);
  sim::PlateBalanceSettings settings;
  settings.duration = 5.5;
  const sim::PlateBalanceRun run = sim::run_plate_balance(plant, controller, q0, settings);
  ASSERT_FALSE(run.aborted) << run.message;
  std::printf("undisturbed: drift %.2e m, tilt %.2e deg\n", run.metrics.hold_drift_m,
              run.metrics.hold_max_tilt_deg);
  EXPECT_LE(run.metrics.hold_drift_m, 1e-3);
  EXPECT_LE(run.metrics.hold_max_tilt_deg, 0.05);
  EXPECT_LE((plant.q() - q0).cwiseAbs().maxCoeff(), 0.01);
}

TEST(PlateBalanceRun, NonFiniteMeasurementStopsWithAMessage) {
  const auto rig = robots::dual_panda_rig();
  const sim::DualVector q0 = sim::plate_grasp_configuration(rig);
  sim::PlateBalanceController controller(rig, q0);
  sim::DualVector q = q0;
  q[3] = std::nan("");
  const sim::DualVector& tau = controller.torque(0.0, q, sim::DualVector::Zero());
  EXPECT_FALSE(controller.last_input_ok());
  EXPECT_TRUE(tau.allFinite());
  EXPECT_THROW(sim::PlateBalanceController(rig, q), std::invalid_argument);
}

}  // namespace
