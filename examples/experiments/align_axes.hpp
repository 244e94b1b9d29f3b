#pragma once
// Experiment C of the paper (Fig. 5): aligning axes fixed in the end effectors.
//  - eq. 24: E = M1 L1 M̃1 × M2 L2 M̃2 with L1 = L2 the x axis of the end-effector frame
//    (e0 ∧ (e0 + e1 + ½e∞) ∧ e∞): the two x axes become one line;
//  - eq. 25: E = T_a L T̃_a × M_a L M̃_a with L the z axis: the absolute frame's z axis becomes
//    vertical (started from a pose where it is tilted).
// Each is posed as the smallest joint change that makes E vanish (the pattern of eq. 23):
//     min ½‖q − q0‖²  subject to  E(q) = 0.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

// Relative includes, so that a benchmark or test can include this header without examples/ on
// its include path.
#include "../common/experiment.hpp"
#include "../common/figure.hpp"

namespace conga::examples {

/// The claim of experiment C, as the tests assert it.
struct AlignAxesClaim {
  static constexpr double angle_tolerance = 1e-6;     ///< eq. 24: angle between the lines [rad]
  static constexpr double distance_tolerance = 1e-6;  ///< eq. 24: distance between the lines [m]
  static constexpr double tilt_tolerance = 1e-6;      ///< eq. 25: absolute z axis from vertical
};

/// A line by a point on it (the one closest to the origin) and a unit direction.
struct LineReport {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
};

inline LineReport describe(const Line<double>& L) {
  return {to_vector(closest_point_to_origin(L)), to_vector(direction(L))};
}

/// Angle between two lines' directions, either orientation [rad], in [0, π/2].
inline double angle_between_lines(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b)));
}

/// Distance of the point p from the line through x with unit direction d [m].
inline double distance_from_line(const Eigen::Vector3d& p,
                                 const Eigen::Vector3d& x,
                                 const Eigen::Vector3d& d) {
  return (p - x - (p - x).dot(d) * d).norm();
}

/// One of the two alignment tasks and what came of it.
struct AlignAxesRun {
  int equation = 24;  ///< 24: x axes collinear; 25: absolute z axis vertical
  Configuration q_initial = Configuration::Zero();
  Configuration q = Configuration::Zero();
  optim::Summary summary;
  // eq. 24
  LineReport line1, line2;  ///< the end effectors' x-axis lines at the result
  LineReport line1_initial, line2_initial;
  double angle = 0;     ///< between line1 and line2 [rad]
  double distance = 0;  ///< of line2's point from line1 (parallel lines: their distance) [m]
  // eq. 25
  LineReport absolute_z;    ///< the absolute frame's z-axis line at the result
  double initial_tilt = 0;  ///< angle of the absolute z axis from vertical at the start [rad]
  double tilt = 0;          ///< ... at the result [rad]
  double joint_motion = 0;  ///< ‖q − q0‖∞ [rad]

  [[nodiscard]] bool claim_holds() const {
    if (summary.status != optim::Status::converged) return false;
    if (equation == 24)
      return angle <= AlignAxesClaim::angle_tolerance &&
             distance <= AlignAxesClaim::distance_tolerance;
    return tilt <= AlignAxesClaim::tilt_tolerance;
  }
};

struct AlignAxesExperiment {
  SolverBackend solver = SolverBackend::lm;
  std::vector<AlignAxesRun> runs;  ///< eq. 24, then eq. 25

  [[nodiscard]] bool claims_hold() const {
    for (const auto& run : runs)
      if (!run.claim_holds()) return false;
    return !runs.empty();
  }
};

inline Line<double> end_effector_x_axis() {
  return line(std::array{0.0, 0.0, 0.0}, std::array{1.0, 0.0, 0.0});
}
inline Line<double> end_effector_z_axis() {
  return line(std::array{0.0, 0.0, 0.0}, std::array{0.0, 0.0, 1.0});
}

/// The start of eq. 25: home with both hands pitched forward and arm 1's wrist turned, so the
/// absolute z axis (the normal of a plate held by both hands) is tilted by ≈ 0.5 rad.
inline Configuration tilted_start() {
  Configuration q0 = home_configuration();
  q0(5) += 0.45;   // arm 1, joint 6
  q0(12) += 0.45;  // arm 2, joint 6
  q0(4) += 0.30;   // arm 1, joint 5
  return q0;
}

/// Solver settings of experiment C. λ₀ = 1 instead of the default 1e-4: with nearly undamped
/// first steps our solver jumps towards a farther solution of eq. 24 (joint change 1.94 rad
/// instead of 1.25) and stalls there at |c| ≈ 1e-8 ("infeasible"); damped first steps follow
/// the nearest one, in ≈ 115 iterations, hence the limit of 300. Ceres (trust radius 1/λ₀)
/// reaches the nearest one either way.
inline optim::Options align_axes_options() {
  optim::Options options;
  options.initial_damping = 1.0;
  options.max_iterations = 300;
  return options;
}

/// eq. 24 from q0: the end effectors' x axes become one line.
inline AlignAxesRun solve_align_x_axes(const System& system,
                                       const Configuration& q0,
                                       SolverBackend backend,
                                       const optim::Options& options = align_axes_options()) {
  const Line<double> x_axis = end_effector_x_axis();
  auto workspace = cdts::make_workspace(system);
  const cdts::LineAlignmentResidual align(workspace, x_axis, x_axis);
  const Problem problem =
      minimal_change_problem(system, q0, align.rows(), align, "M1 L1 M1~ x M2 L2 M2~");

  AlignAxesRun run;
  run.equation = 24;
  run.q_initial = q0;
  run.q = q0;
  run.summary = solve(backend, problem, run.q, options);
  workspace->set_configuration(q0);
  run.line1_initial = describe(apply(workspace->motor1(), x_axis));
  run.line2_initial = describe(apply(workspace->motor2(), x_axis));
  workspace->set_configuration(run.q);
  run.line1 = describe(apply(workspace->motor1(), x_axis));
  run.line2 = describe(apply(workspace->motor2(), x_axis));
  run.angle = angle_between_lines(run.line1.direction, run.line2.direction);
  run.distance = distance_from_line(run.line2.point, run.line1.point, run.line1.direction);
  run.joint_motion = (run.q - q0).cwiseAbs().maxCoeff();
  return run;
}

/// eq. 25 from q0: the absolute frame's z axis becomes vertical.
inline AlignAxesRun solve_level_absolute_z(const System& system,
                                           const Configuration& q0,
                                           SolverBackend backend,
                                           const optim::Options& options = align_axes_options()) {
  const Line<double> z_axis = end_effector_z_axis();
  auto workspace = cdts::make_workspace(system);
  workspace->set_configuration(q0);
  const auto absolute_z_direction = [&] {
    return to_vector(direction(apply(workspace->absolute_motor(), z_axis)));
  };
  AlignAxesRun run;
  run.equation = 25;
  run.q_initial = q0;
  run.q = q0;
  run.initial_tilt = angle_between_lines(absolute_z_direction(), Eigen::Vector3d::UnitZ());

  const cdts::AbsoluteLineResidual level(workspace, z_axis);
  const Problem problem =
      minimal_change_problem(system, q0, level.rows(), level, "Ta L Ta~ x Ma L Ma~");
  run.summary = solve(backend, problem, run.q, options);
  workspace->set_configuration(run.q);
  run.absolute_z = describe(apply(workspace->absolute_motor(), z_axis));
  run.tilt = angle_between_lines(run.absolute_z.direction, Eigen::Vector3d::UnitZ());
  run.joint_motion = (run.q - q0).cwiseAbs().maxCoeff();
  return run;
}

inline AlignAxesExperiment run_align_axes(const Rig& rig, SolverBackend backend) {
  const System system(rig.arm1, rig.arm2);
  AlignAxesExperiment experiment;
  experiment.solver = backend;
  experiment.runs.push_back(solve_align_x_axes(system, home_configuration(), backend));
  experiment.runs.push_back(solve_level_absolute_z(system, tilted_start(), backend));
  return experiment;
}

inline void print_align_axes(const AlignAxesExperiment& experiment, const char* indent = "") {
  for (const AlignAxesRun& run : experiment.runs) {
    if (run.equation == 24)
      std::printf(
          "%seq. 24: the two end-effector x axes are %.1e rad and %.1e m apart "
          "(joints moved up to %.2f rad). %s\n",
          indent, run.angle, run.distance, run.joint_motion,
          run.claim_holds() ? "Claim holds." : "CLAIM NOT MET.");
    else
      std::printf(
          "%seq. 25: the absolute z axis is %.1e rad from vertical (was %.3f rad; joints "
          "moved up to %.2f rad). %s\n",
          indent, run.tilt, run.initial_tilt, run.joint_motion,
          run.claim_holds() ? "Claim holds." : "CLAIM NOT MET.");
    std::printf("%s  %s: %s\n", indent, to_string(experiment.solver),
                run.summary.brief_report().c_str());
  }
}

inline void write_line(JsonWriter& json, const char* name, const LineReport& line) {
  json.key(name).begin_object();
  json.member("point", line.point).member("direction", line.direction);
  json.end_object();
}

inline void write_align_axes_json(const AlignAxesExperiment& experiment,
                                  const Rig& rig,
                                  const std::string& path) {
  JsonWriter json;
  json.begin_object();
  json.member("experiment", "align_axes").member("solver", to_string(experiment.solver));
  write_rig(json, rig);
  json.key("runs").begin_array();
  for (const AlignAxesRun& run : experiment.runs) {
    json.begin_object().member("equation", run.equation);
    write_solution(json, run.q_initial, run.q, run.summary);
    if (run.equation == 24) {
      write_line(json, "line1", run.line1);
      write_line(json, "line2", run.line2);
      json.member("angle", run.angle).member("distance", run.distance);
    } else {
      write_line(json, "absolute_z_axis", run.absolute_z);
      json.member("initial_tilt", run.initial_tilt).member("tilt", run.tilt);
    }
    json.end_object();
  }
  json.end_array().end_object();
  json.save(path);
}

#if defined(CONGA_EXAMPLES_HAVE_RENDER)
/// Thicker lines and longer frame axes than the defaults: they are what Fig. 5 is about.
inline render::PrimitiveSizes align_axes_sizes() {
  render::PrimitiveSizes sizes = Panel::figure_sizes();
  sizes.segment_radius = 0.006;
  sizes.frame_axis_length = 0.16;
  sizes.frame_axis_radius = 0.008;
  return sizes;
}

/// Fig. 5: (a) eq. 24, the two end-effector x axes made one line (teal), with both end-effector
/// frames (x red, y green, z blue); (b) eq. 25, the absolute frame's z axis made vertical, with
/// the absolute frame. Initial arms white (translucent), final grey.
inline std::vector<Panel> align_axes_panels(const Rig& rig, const AlignAxesExperiment& experiment) {
  std::vector<Panel> panels;
  const System system(rig.arm1, rig.arm2);
  for (const AlignAxesRun& run : experiment.runs) {
    Panel panel;
    panel.scene = render::Scene(align_axes_sizes());
    render::add_table(panel.scene, rig.table);
    add_arms(panel.scene, rig, run.q, figure_colors::final_arm, "final");
    add_arms(panel.scene, rig, run.q_initial, figure_colors::initial, "initial");
    auto workspace = cdts::make_workspace(system);
    workspace->set_configuration(run.q);
    if (run.equation == 24) {
      // The initial x axes (white, parallel) and the common final one (teal).
      panel.scene.add_line(run.line1_initial.point, run.line1_initial.direction, render::Color{});
      panel.scene.add_line(run.line2_initial.point, run.line2_initial.direction, render::Color{});
      const Eigen::Vector3d middle =
          0.5 * (translation_vector(workspace->motor1()) + translation_vector(workspace->motor2()));
      panel.scene.add_line(middle, run.line1.direction, render::colors::line);
      panel.scene.add_frame(workspace->motor1());
      panel.scene.add_frame(workspace->motor2());
    } else {
      // The absolute frame's z axis at the start (white, tilted) and at the result (teal).
      const Line<double> z_axis = end_effector_z_axis();
      workspace->set_configuration(run.q_initial);
      const Motor<double> initial_absolute = workspace->absolute_motor();
      panel.scene.add_line(translation_vector(initial_absolute),
                           to_vector(direction(apply(initial_absolute, z_axis))), render::Color{});
      workspace->set_configuration(run.q);
      const Motor<double> absolute = workspace->absolute_motor();
      panel.scene.add_line(translation_vector(absolute), run.absolute_z.direction,
                           render::colors::line);
      panel.scene.add_frame(absolute);
    }
    panel.camera = render::Camera::look_at({2.6, -1.0, 2.2}, {0.2, -0.05, 1.42},
                                           Eigen::Vector3d::UnitZ(), 38.0);
    panels.push_back(std::move(panel));
  }
  return panels;
}
#endif

inline bool save_align_axes_figure(const std::string& path,
                                   const Rig& rig,
                                   const AlignAxesExperiment& experiment) {
#if defined(CONGA_EXAMPLES_HAVE_RENDER)
  return save_figure(path, "align_axes", [&] { return align_axes_panels(rig, experiment); });
#else
  (void)rig;
  (void)experiment;
  return report_no_renderer(path, "align_axes");
#endif
}

}  // namespace conga::examples
