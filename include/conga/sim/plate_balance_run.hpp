#pragma once
/// The closed loop of experiment D: a plant stepped at 1 kHz by the PlateBalanceController, with
/// an optional push, and the figures the paper's claims are judged by.
///
///   RigidPlatePlant plant(rig);            // or any other Plant
///   PlateBalanceController controller(rig, q_start);
///   PlateBalanceRun run = run_plate_balance(plant, controller, q_start, settings);
///
/// Phases (times in s): lift [lift_start, lift_end), settle for `settle` seconds, then hold. The
/// push window [push.start, push.start + push.duration) and the recovery second after it are
/// the "push" phase; every other time after settling is "hold". Deterministic: the same plant,
/// settings and seed give the same samples bit for bit (wall-clock figures are kept apart, in
/// PlateBalanceRun::timing).
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <vector>

#include "conga/sim/plant.hpp"
#include "conga/sim/plate_balance_controller.hpp"

namespace conga::sim {

struct PlateBalanceSettings {
  double duration = 6.0;            ///< simulated seconds
  std::optional<Disturbance> push;  ///< none: an undisturbed run
  /// Further disturbances (a soak's random pushes), applied but not measured as "the push".
  std::vector<Disturbance> other_disturbances;
  double settle = 0.5;    ///< after the lift, before "hold" counts [s]
  double recovery = 1.0;  ///< after the push, still counted as "push" [s]
  /// Stop (status not ok) when the tilt exceeds this [deg]: the plate is as good as dropped.
  double abort_tilt_deg = 45.0;
};

/// One 1 kHz sample (what the log records).
struct PlateBalanceSample {
  double t = 0.0;
  const DualVector* q = nullptr;
  const DualVector* qd = nullptr;
  const DualVector* tau = nullptr;  ///< applied (after saturation)
  Pose plate;
  double tilt_deg = 0.0;
  GraspError grasp[2];
};

struct PlateBalanceMetrics {
  double hold_max_tilt_deg = 0.0;
  double push_max_tilt_deg = 0.0;
  double tilt_1s_after_push_deg = 0.0;  ///< at push end + recovery (NaN without a push)
  double hold_max_grasp_error_m = 0.0;
  double hold_max_grasp_error_rad = 0.0;
  double lift_height_m = 0.0;   ///< plate height at the end of settling − at the start
  double final_height_m = 0.0;  ///< plate height at the end − at the start
  double hold_drift_m = 0.0;    ///< largest plate displacement during hold vs its position
                                ///< when hold began (without a push: the drift)
  /// The other arm's largest joint motion during the push phase [rad] (it adapts).
  double other_arm_motion_rad = 0.0;
  long torque_limit_violations = 0;  ///< steps in which a commanded torque was saturated
  long mpc_ticks = 0;
  long mpc_failed_ticks = 0;
};

struct PlateBalanceTiming {
  double wall_seconds = 0.0;
  double realtime_factor = 0.0;  ///< simulated / wall time
  double mpc_max_solve_ms = 0.0;
  double mpc_mean_solve_ms = 0.0;
};

struct PlateBalanceRun {
  PlantStatus status = PlantStatus::not_reset;  ///< of the last step (ok for a full run)
  bool aborted = false;                         ///< stopped early (status, tilt, bad input)
  const char* message = "not run";
  double simulated_seconds = 0.0;
  PlateBalanceMetrics metrics;
  PlateBalanceTiming timing;
};

/// Tilt of a pose's z axis against world z [deg].
[[nodiscard]] inline double tilt_degrees(const Pose& pose) {
  const Eigen::Vector3d n = pose.orientation * Eigen::Vector3d::UnitZ();
  return std::acos(std::clamp(std::abs(n.z()) / n.norm(), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

/// Runs the loop; `on_sample` (may be empty) sees every 1 ms sample, `on_tick` every MPC tick
/// with its wall-clock solve time [ms]. Never throws on the loop's path.
inline PlateBalanceRun run_plate_balance(
    Plant& plant,
    PlateBalanceController& controller,
    const DualVector& q_start,
    const PlateBalanceSettings& settings,
    const std::function<void(const PlateBalanceSample&)>& on_sample = {},
    const std::function<void(double t, double solve_ms)>& on_tick = {}) {
  PlateBalanceRun run;
  plant.clear_disturbances();
  if (settings.push) plant.add_disturbance(*settings.push);
  for (const Disturbance& d : settings.other_disturbances) plant.add_disturbance(d);
  run.status = plant.reset(q_start, DualVector::Zero());
  if (run.status != PlantStatus::ok) {
    run.aborted = true;
    run.message = "the plant refused the start state";
    return run;
  }
  const PlateBalanceParameters& p = controller.parameters();
  const double lift_end = p.lift_start + p.lift_duration;
  const double hold_start = lift_end + settings.settle;
  const bool pushed = settings.push.has_value();
  const double push_start = pushed ? settings.push->start : 0.0;
  const double push_end = pushed ? settings.push->start + settings.push->duration : 0.0;
  const int other_arm = pushed && settings.push->target == DisturbanceTarget::hand1 ? 1 : 0;
  const double start_height = plant.plate_pose().position.z();
  PlateBalanceMetrics& m = run.metrics;
  m.tilt_1s_after_push_deg = pushed ? std::numeric_limits<double>::quiet_NaN() : 0.0;
  bool hold_anchor_set = false;
  Eigen::Vector3d hold_anchor = Eigen::Vector3d::Zero();
  DualVector q_before_push = q_start;
  long previous_ticks = 0;
  double solve_sum = 0.0;
  const double dt = plant.time_step();
  const long steps = std::lround(settings.duration / dt);
  const long saturated_before = plant.counters().saturated_steps;
  const auto wall_begin = std::chrono::steady_clock::now();
  run.message = "completed";
  for (long k = 0; k < steps; ++k) {
    const double t = plant.time();
    const DualVector& tau = controller.torque(t, plant.measured_q(), plant.measured_qd());
    if (controller.ticks() != previous_ticks) {
      previous_ticks = controller.ticks();
      const double ms = controller.last_solve_ms();
      run.timing.mpc_max_solve_ms = std::max(run.timing.mpc_max_solve_ms, ms);
      solve_sum += ms;
      if (on_tick) on_tick(t, ms);
    }
    run.status = plant.step(tau);
    if (run.status != PlantStatus::ok) {
      run.aborted = true;
      run.message = "the plant reported a failure";
      break;
    }
    const double now = plant.time();
    const Pose plate = plant.plate_pose();
    const double tilt = tilt_degrees(plate);
    const GraspError g0 = plant.grasp_error(0), g1 = plant.grasp_error(1);
    if (on_sample) {
      PlateBalanceSample s;
      s.t = now;
      s.q = &plant.q();
      s.qd = &plant.qd();
      s.tau = &plant.applied_torque();
      s.plate = plate;
      s.tilt_deg = tilt;
      s.grasp[0] = g0;
      s.grasp[1] = g1;
      on_sample(s);
    }
    const bool in_push = pushed && now >= push_start && now < push_end + settings.recovery;
    if (pushed && now < push_start) q_before_push = plant.q();
    if (in_push) {
      m.push_max_tilt_deg = std::max(m.push_max_tilt_deg, tilt);
      const double motion =
          (plant.q().segment<7>(7 * other_arm) - q_before_push.segment<7>(7 * other_arm))
              .cwiseAbs()
              .maxCoeff();
      m.other_arm_motion_rad = std::max(m.other_arm_motion_rad, motion);
    }
    if (pushed && std::isnan(m.tilt_1s_after_push_deg) && now >= push_end + settings.recovery)
      m.tilt_1s_after_push_deg = tilt;
    if (now >= hold_start && !in_push) {
      if (!hold_anchor_set) {
        hold_anchor = plate.position;
        hold_anchor_set = true;
        m.lift_height_m = plate.position.z() - start_height;
      }
      m.hold_max_tilt_deg = std::max(m.hold_max_tilt_deg, tilt);
      m.hold_max_grasp_error_m =
          std::max({m.hold_max_grasp_error_m, g0.translation, g1.translation});
      m.hold_max_grasp_error_rad = std::max({m.hold_max_grasp_error_rad, g0.rotation, g1.rotation});
      if (!pushed || now < push_start)
        m.hold_drift_m = std::max(m.hold_drift_m, (plate.position - hold_anchor).norm());
    }
    if (!controller.last_input_ok()) {
      run.aborted = true;
      run.message = "the measured state was not finite";
      break;
    }
    if (!(tilt <= settings.abort_tilt_deg)) {
      run.aborted = true;
      run.message = "the plate tilted beyond the abort angle";
      break;
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_begin).count();
  run.simulated_seconds = plant.time();
  m.final_height_m = plant.plate_pose().position.z() - start_height;
  m.torque_limit_violations = plant.counters().saturated_steps - saturated_before;
  m.mpc_ticks = controller.ticks();
  m.mpc_failed_ticks = controller.failed_ticks();
  run.timing.wall_seconds = wall;
  run.timing.realtime_factor = wall > 0.0 ? run.simulated_seconds / wall : 0.0;
  run.timing.mpc_mean_solve_ms =
      m.mpc_ticks > 0 ? solve_sum / static_cast<double>(m.mpc_ticks) : 0.0;
  return run;
}

}  // namespace conga::sim
