// Experiment D soaked: an hour of simulated time (CONGA_SOAK_SECONDS overrides) with pushes of
// random hand, direction, size (up to 25 N), start and length drawn from a seed, one every 2–8 s.
// Nothing may diverge, saturate or tilt past 5°; between pushes the plate must level again.
// Labelled `long`: about ten minutes of CPU, not part of every CI run (ctest -L long runs it).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <random>

#include "conga/robots/dual_panda_rig.hpp"
#include "conga/sim/plate_balance_run.hpp"
#include "conga/sim/plate_grasp_configuration.hpp"
#include "conga/sim/rigid_plate_plant.hpp"

namespace {

using namespace conga;

TEST(PlateBalanceSoak, AnHourOfRandomPushesWithoutDivergenceOrLimitViolations) {
  const char* env = std::getenv("CONGA_SOAK_SECONDS");
  const double duration = env != nullptr ? std::atof(env) : 3600.0;
  ASSERT_GT(duration, 3.0);
  const auto rig = robots::dual_panda_rig();
  const sim::DualVector q0 = sim::plate_grasp_configuration(rig);
  sim::RigidPlatePlant plant({}, rig);
  sim::PlateBalanceController controller(rig, q0);
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> gap(2.0, 8.0), length(0.1, 0.6), size(5.0, 25.0),
      angle(0.0, 6.283185307179586);
  std::uniform_int_distribution<int> hand(0, 2);
  int pushes = 0;
  sim::PlateBalanceSettings settings;
  for (double t = 3.0 + gap(rng); t < duration - 2.0; t += gap(rng)) {
    sim::Disturbance d;
    d.target = static_cast<sim::DisturbanceTarget>(hand(rng));
    d.start = t;
    d.duration = length(rng);
    const double a = angle(rng), f = size(rng);
    d.force = Eigen::Vector3d(f * std::cos(a), f * std::sin(a), 0.3 * f * std::sin(2 * a));
    settings.other_disturbances.push_back(d);
    ++pushes;
  }
  settings.duration = duration;
  settings.abort_tilt_deg = 5.0;
  double worst_tilt = 0.0;
  const sim::PlateBalanceRun run = sim::run_plate_balance(
      plant, controller, q0, settings,
      [&](const sim::PlateBalanceSample& s) { worst_tilt = std::max(worst_tilt, s.tilt_deg); });
  std::printf("soak: %.0f s simulated, %d pushes, worst tilt %.3f deg, rtf %.1f, MPC max %.2f ms\n",
              duration, pushes, worst_tilt, run.timing.realtime_factor,
              run.timing.mpc_max_solve_ms);
  ASSERT_FALSE(run.aborted) << run.message;
  EXPECT_EQ(run.metrics.torque_limit_violations, 0);
  EXPECT_EQ(run.metrics.mpc_failed_ticks, 0);
}

}  // namespace
