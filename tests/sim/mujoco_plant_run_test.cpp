// conga/mujoco/mujoco_plant.hpp in the closed loop: experiment D (sim/plate_balance_run.hpp) on
// MuJoCo, the plate held by the fingers' friction only, and the same run on conga's own plant
// for comparison. In a file of its own: the controller costs its translation unit ~35 s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "conga/mujoco/mujoco_plant.hpp"
#include "conga/sim/plate_balance_run.hpp"
#include "conga/sim/plate_grasp_configuration.hpp"
#include "conga/sim/rigid_plate_plant.hpp"

namespace conga::mujoco {
namespace {

/// The default run of examples/balance_plate: 6 s, 20 N along +x on hand 1 at t = 3 s for 0.5 s.
sim::PlateBalanceSettings default_run() {
  sim::PlateBalanceSettings settings;
  sim::Disturbance push;
  push.target = sim::DisturbanceTarget::hand1;
  push.start = 3.0;
  push.duration = 0.5;
  push.force = Eigen::Vector3d(20.0, 0.0, 0.0);
  settings.push = push;
  return settings;
}

struct Trace {
  std::vector<double> tilt_deg;
  std::vector<sim::DualVector> tau;
  double max_slip = 0.0;
  sim::PlateBalanceRun run;
};

Trace run_on(sim::Plant& plant, const MujocoPlant::Rig& rig, const sim::DualVector& q0) {
  sim::PlateBalanceController controller(rig, q0);
  Trace trace;
  trace.tilt_deg.reserve(6000);
  trace.tau.reserve(6000);
  trace.run = sim::run_plate_balance(
      plant, controller, q0, default_run(), [&](const sim::PlateBalanceSample& s) {
        trace.tilt_deg.push_back(s.tilt_deg);
        trace.tau.push_back(*s.tau);
        trace.max_slip = std::max({trace.max_slip, s.grasp[0].translation, s.grasp[1].translation});
      });
  return trace;
}

TEST(MujocoPlantRun, ExperimentDLiftsHoldsLevelAndKeepsThePlateThroughThePush) {
  const auto rig = robots::dual_panda_rig<double>();
  const sim::DualVector q0 = sim::plate_grasp_configuration(rig);
  MujocoPlant mujoco_plant({}, rig);
  const Trace mj = run_on(mujoco_plant, rig, q0);
  const sim::PlateBalanceMetrics& m = mj.run.metrics;
  std::printf(
      "MuJoCo: %s (%s), lift %.1f mm, hold tilt %.3f deg, push tilt %.3f deg, 1 s after "
      "%.3f deg, slip %.3f mm, saturated steps %ld, failed ticks %ld, rt factor %.1f\n",
      mj.run.message, sim::to_string(mj.run.status), 1e3 * m.lift_height_m, m.hold_max_tilt_deg,
      m.push_max_tilt_deg, m.tilt_1s_after_push_deg, 1e3 * mj.max_slip, m.torque_limit_violations,
      m.mpc_failed_ticks, mj.run.timing.realtime_factor);
  EXPECT_FALSE(mj.run.aborted) << mj.run.message;
  EXPECT_EQ(mj.run.status, sim::PlantStatus::ok);  // never grasp_lost: not dropped
  EXPECT_NEAR(m.lift_height_m, 0.2, 0.005);
  EXPECT_LE(m.hold_max_tilt_deg, 2.0);
  EXPECT_LE(m.push_max_tilt_deg, 2.0);
  EXPECT_LE(mj.max_slip, 5e-3);
  EXPECT_GE(mujoco_plant.finger_plate_contacts(), 4);

  // The same run on conga's own plant: how far the traces are apart.
  sim::RigidPlatePlant own_plant({}, rig);
  const Trace own = run_on(own_plant, rig, q0);
  ASSERT_FALSE(own.run.aborted);
  const std::size_t n = std::min(own.tilt_deg.size(), mj.tilt_deg.size());
  double tilt_difference = 0.0, torque_max = 0.0, torque_sq = 0.0, torque_hold_max = 0.0;
  int torque_max_joint = 0;
  for (std::size_t k = 0; k < n; ++k) {
    tilt_difference = std::max(tilt_difference, std::abs(own.tilt_deg[k] - mj.tilt_deg[k]));
    const sim::DualVector d = own.tau[k] - mj.tau[k];
    Eigen::Index j = 0;
    const double largest = d.cwiseAbs().maxCoeff(&j);
    if (largest > torque_max) {
      torque_max = largest;
      torque_max_joint = static_cast<int>(j);
    }
    torque_sq += d.squaredNorm() / sim::dual_arm_dof;
    if (k >= 2500 && k < 3000) torque_hold_max = std::max(torque_hold_max, largest);
  }
  std::printf(
      "own plant: hold tilt %.4f deg, push tilt %.3f deg; own vs MuJoCo over %zu samples: "
      "tilt differs by <= %.3f deg, torques by <= %.3f N m (joint %d), rms %.4f N m, "
      "hold (2.5-3 s) <= %.3f N m\n",
      own.run.metrics.hold_max_tilt_deg, own.run.metrics.push_max_tilt_deg, n, tilt_difference,
      torque_max, torque_max_joint, std::sqrt(torque_sq / n), torque_hold_max);
  RecordProperty("tilt_difference_deg", std::to_string(tilt_difference));
  RecordProperty("torque_difference_max", std::to_string(torque_max));
}

}  // namespace
}  // namespace conga::mujoco
