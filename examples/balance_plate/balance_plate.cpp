// Experiment D of the paper (section IV-D, eq. 26): two Pandas lift a plate 20 cm and keep it
// level with MPC at 100 Hz feeding inverse dynamics at 1 kHz; a push on one hand at t = 3 s,
// one arm yields and the other adapts while the plate stays level.
//
//   balance_plate [--duration 6] [--push 1 20 0 0 3 0.5] [--csv run.csv] [--json run.json]
//                 [--plots plots/] [--video run.mp4] [--realtime-check] [--plant own|mujoco]
//
// Exit status: 0 the run completed and the claims hold, 1 a claim failed or the run aborted,
// 2 bad arguments, 3 an output could not be written, 4 --realtime-check found an MPC tick over
// its 10 ms budget.
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <conga/robots/dual_panda_rig.hpp>
#include <conga/sim/json_writer.hpp>
#include <conga/sim/log.hpp>
#include <conga/sim/plate_balance_run.hpp>
#include <conga/sim/plate_grasp_configuration.hpp>
#include <conga/sim/rigid_plate_plant.hpp>
#if defined(CONGA_EXAMPLES_HAVE_MUJOCO)
#include <conga/mujoco/mujoco_plant.hpp>
#endif
#include <memory>

#include "balance_plate/options.hpp"
#include "balance_plate/plots.hpp"
#if defined(CONGA_EXAMPLES_HAVE_RENDER)
#include "balance_plate/video.hpp"
#endif

namespace {

using namespace conga;

const char* hand_name(sim::DisturbanceTarget t) {
  return t == sim::DisturbanceTarget::hand1   ? "hand1"
         : t == sim::DisturbanceTarget::hand2 ? "hand2"
                                              : "plate";
}

void write_summary(const std::string& path,
                   const balance_plate::Options& o,
                   const sim::PlateBalanceRun& run,
                   const robots::DualArmRig<double, 7, 7>& rig) {
  const sim::PlateBalanceMetrics& m = run.metrics;
  sim::JsonWriter j;
  j.begin_object();
  j.member("experiment", "D: balancing a plate (paper section IV-D, eq. 26)");
  j.member("completed", !run.aborted).member("message", run.message);
  j.member("plant", o.plant).member("plant_status", sim::to_string(run.status));
  j.member("simulated_seconds", run.simulated_seconds);
  j.member("hold_max_tilt_deg", m.hold_max_tilt_deg)
      .member("push_max_tilt_deg", m.push_max_tilt_deg);
  j.member("tilt_1s_after_push_deg", m.tilt_1s_after_push_deg);
  j.member("hold_max_grasp_error_m", m.hold_max_grasp_error_m);
  j.member("hold_max_grasp_error_rad", m.hold_max_grasp_error_rad);
  j.member("lift_height_m", m.lift_height_m).member("hold_drift_m", m.hold_drift_m);
  j.member("other_arm_motion_rad", m.other_arm_motion_rad);
  j.member("torque_limit_violations", m.torque_limit_violations);
  j.member("mpc_ticks", m.mpc_ticks).member("mpc_failed_ticks", m.mpc_failed_ticks);
  j.member("realtime_factor", run.timing.realtime_factor);
  j.member("mpc_max_solve_ms", run.timing.mpc_max_solve_ms);
  j.member("mpc_mean_solve_ms", run.timing.mpc_mean_solve_ms);
  j.key("push");
  if (o.push) {
    j.begin_object().member("start", o.push->start).member("duration", o.push->duration);
    j.member("hand", hand_name(o.push->target)).member("force", o.push->force).end_object();
  } else {
    j.value(std::string_view("none"));
  }
  const auto motor_vector = [](const Motor<double>& M) {
    Eigen::Matrix<double, 8, 1> v;
    for (int i = 0; i < 8; ++i) v[i] = M[i];
    return v;
  };
  j.key("rig").begin_object();
  j.member("base1", motor_vector(rig.base1())).member("base2", motor_vector(rig.base2()));
  j.member("flange_to_ee", motor_vector(rig.arm1.tool())).end_object();
  j.member("seed", static_cast<unsigned long long>(o.seed));
  j.end_object();
  j.save(path);
}

}  // namespace

int main(int argc, char** argv) {
  balance_plate::Options o;
  try {
    o = balance_plate::parse(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "balance_plate: %s\n%s", e.what(), balance_plate::usage());
    return 2;
  }
  const auto rig = robots::dual_panda_rig();
  const sim::DualVector q0 = sim::plate_grasp_configuration(rig);
  sim::PlateParameters plate_parameters;
  plate_parameters.mass = o.plate_mass;
  std::unique_ptr<sim::Plant> plant_storage;
  if (o.plant == "mujoco") {
#if defined(CONGA_EXAMPLES_HAVE_MUJOCO)
    mujoco::MujocoPlantOptions mujoco_options;
    mujoco_options.noise_seed = o.seed;
    mujoco_options.position_noise_std = o.noise;
    mujoco_options.velocity_noise_std = 10.0 * o.noise;
    mujoco_options.scene.plate = plate_parameters;
    mujoco_options.scene.grasp_configuration = q0;
    try {
      plant_storage = std::make_unique<mujoco::MujocoPlant>(mujoco_options, rig);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "balance_plate: %s\n", e.what());
      return 2;
    }
#else
    std::fprintf(stderr,
                 "balance_plate: this build has no MuJoCo plant (component conga::mujoco; "
                 "Debian: libmujoco-dev), so no --plant mujoco\n");
    return 2;
#endif
  } else {
    sim::RigidPlatePlantOptions plant_options;
    plant_options.noise_seed = o.seed;
    plant_options.position_noise_std = o.noise;
    plant_options.velocity_noise_std = 10.0 * o.noise;
    plant_options.plate = plate_parameters;
    plant_storage = std::make_unique<sim::RigidPlatePlant>(plant_options, rig);
  }
  sim::Plant& plant = *plant_storage;
  sim::PlateBalanceParameters parameters;
  parameters.plate_mass = o.plate_mass;
  sim::PlateBalanceController controller(rig, q0, parameters);
  sim::PlateBalanceSettings settings;
  settings.duration = o.duration;
  settings.push = o.push;

  sim::SampleLog log(o.duration, plant.time_step());
  std::vector<balance_plate::TickTime> ticks;
  ticks.reserve(static_cast<std::size_t>(o.duration * 100.0) + 2);
#if defined(CONGA_EXAMPLES_HAVE_RENDER)
  std::vector<balance_plate::Frame> frames;
  if (!o.video.empty())
    frames.reserve(static_cast<std::size_t>(o.duration * balance_plate::frames_per_second) + 2);
#endif
  std::printf(
      "balance_plate: lift %.0f cm, hold, %s; %.1f s simulated at 1 kHz, MPC at 100 Hz, on %s\n",
      100.0 * controller.parameters().lift_height, o.push ? "push on one hand" : "no push",
      o.duration,
      o.plant == "mujoco" ? "MuJoCo (plate held by finger friction)" : "conga's own plant");
  const sim::PlateBalanceRun run = sim::run_plate_balance(
      plant, controller, q0, settings,
      [&]([[maybe_unused]] const sim::PlateBalanceSample& s) {
        log.record(plant);  // solve times stay out of the CSV: the log is bit-reproducible
#if defined(CONGA_EXAMPLES_HAVE_RENDER)
        if (!o.video.empty() &&
            s.t + 1e-9 >= static_cast<double>(frames.size()) / balance_plate::frames_per_second) {
          balance_plate::Frame f{*s.q, s.plate};
          if (o.push && s.t >= o.push->start && s.t < o.push->start + o.push->duration) {
            f.pushing = true;
            f.push_force = o.push->force;
            f.push_point =
                o.push->target == sim::DisturbanceTarget::plate
                    ? s.plate.position
                    : plant.hand_pose(o.push->target == sim::DisturbanceTarget::hand1 ? 0 : 1)
                          .position;
          }
          frames.push_back(f);
        }
#endif
      },
      [&](double t, double ms) {
        ticks.push_back({t, ms});
      });

  const sim::PlateBalanceMetrics& m = run.metrics;
  // A claim is judged only when the run covered its phase (a short run may end before the hold).
  const double hold_start =
      controller.parameters().lift_start + controller.parameters().lift_duration + settings.settle;
  const bool judged_hold = run.simulated_seconds >= hold_start;
  const bool judged_push =
      o.push && run.simulated_seconds >= o.push->start + o.push->duration + settings.recovery;
  const auto figure = [](double v, const char* format) {
    char text[64];
    if (std::isfinite(v))
      std::snprintf(text, sizeof text, format, v);
    else
      std::snprintf(text, sizeof text, "n/a");
    return std::string(text);
  };
  std::printf("  run: %s (plant %s), %.2f s simulated, real-time factor %.1f\n", run.message,
              sim::to_string(run.status), run.simulated_seconds, run.timing.realtime_factor);
  std::printf("  lift: %s mm (claim 200 ± 5)\n", figure(1e3 * m.lift_height_m, "%.1f").c_str());
  std::printf(
      "  hold: tilt ≤ %.4f° (claim ≤ 1°), grasp error ≤ %.3f mm / %.4f rad (claim ≤ 2 mm / 0.01 "
      "rad)\n",
      m.hold_max_tilt_deg, 1e3 * m.hold_max_grasp_error_m, m.hold_max_grasp_error_rad);
  if (o.push)
    std::printf(
        "  push: peak tilt %s° (claim ≤ 5°), 1 s later %s° (claim ≤ 1°), other arm moved %.3f "
        "rad\n",
        figure(m.push_max_tilt_deg, "%.3f").c_str(),
        figure(m.tilt_1s_after_push_deg, "%.4f").c_str(), m.other_arm_motion_rad);
  std::printf(
      "  torque saturations: %ld steps; MPC: %ld ticks, %ld failed, solve mean %.3f ms, max %.3f "
      "ms\n",
      m.torque_limit_violations, m.mpc_ticks, m.mpc_failed_ticks, run.timing.mpc_mean_solve_ms,
      run.timing.mpc_max_solve_ms);
  bool claims = !run.aborted && m.torque_limit_violations == 0;
  if (judged_hold)
    claims = claims && std::abs(m.lift_height_m - 0.2) <= 0.005 && m.hold_max_tilt_deg <= 1.0 &&
             m.hold_max_grasp_error_m <= 2e-3 && m.hold_max_grasp_error_rad <= 0.01;
  if (judged_push) claims = claims && m.push_max_tilt_deg <= 5.0 && m.tilt_1s_after_push_deg <= 1.0;
  std::printf("  claims: %s%s\n", claims ? "hold" : "FAIL",
              !judged_hold ? " (the run ended before the hold: lift and hold not judged)"
              : o.push && !judged_push
                  ? " (the run ended before the push was over: push not judged)"
                  : "");

  int status = claims ? 0 : 1;
  try {
    if (!o.csv.empty()) {
      log.write_csv(o.csv);
      std::printf("  wrote %s (%zu samples)\n", o.csv.c_str(), log.size());
    }
    if (!o.json.empty()) {
      write_summary(o.json, o, run, rig);
      std::printf("  wrote %s\n", o.json.c_str());
    }
    if (!o.plots.empty()) {
      Eigen::Matrix<double, 14, 1> limits;
      limits << rig.arm1.effort_limits(), rig.arm2.effort_limits();
      balance_plate::write_plots(o.plots, log, ticks, limits);
      std::printf(
          "  wrote plots into %s: tilt, grasp_error, height, torques, mpc_solve_time (.png)\n",
          o.plots.c_str());
    }
    if (!o.video.empty()) {
#if defined(CONGA_EXAMPLES_HAVE_RENDER)
      const sim::PlateParameters& plate = plate_parameters;
      const std::string where = balance_plate::write_video(
          o.video, rig, frames, Eigen::Vector3d(plate.length, plate.width, plate.thickness));
      std::printf("  wrote video %s (%zu frames)\n", where.c_str(), frames.size());
#else
      throw std::runtime_error("this build has no renderer (conga::render), so no --video");
#endif
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "balance_plate: %s\n", e.what());
    return 3;
  }
  if (o.realtime_check && run.timing.mpc_max_solve_ms > 10.0) {
    std::fprintf(stderr, "balance_plate: an MPC tick took %.2f ms, over its 10 ms budget\n",
                 run.timing.mpc_max_solve_ms);
    return 4;
  }
  return status;
}
