// The definitions of align_axes.hpp, compiled once into conga_example_experiments
// (examples/experiments/CMakeLists.txt) for the program, the demo and the tests that use them.
#include "align_axes.hpp"

namespace conga::examples {

LineReport describe(const Line<double>& L) {
  return {to_vector(closest_point_to_origin(L)), to_vector(direction(L))};
}

double angle_between_lines(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b)));
}

double distance_from_line(const Eigen::Vector3d& p,
                          const Eigen::Vector3d& x,
                          const Eigen::Vector3d& d) {
  return (p - x - (p - x).dot(d) * d).norm();
}

Line<double> end_effector_x_axis() {
  return line(std::array{0.0, 0.0, 0.0}, std::array{1.0, 0.0, 0.0});
}

Line<double> end_effector_z_axis() {
  return line(std::array{0.0, 0.0, 0.0}, std::array{0.0, 0.0, 1.0});
}

Configuration tilted_start() {
  Configuration q0 = home_configuration();
  q0(5) += 0.45;   // arm 1, joint 6
  q0(12) += 0.45;  // arm 2, joint 6
  q0(4) += 0.30;   // arm 1, joint 5
  return q0;
}

optim::Options align_axes_options() {
  optim::Options options;
  options.max_iterations = 300;
  return options;
}

AlignAxesRun solve_align_x_axes(const System& system,
                                const Configuration& q0,
                                SolverBackend backend,
                                const optim::Options& options) {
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

AlignAxesRun solve_level_absolute_z(const System& system,
                                    const Configuration& q0,
                                    SolverBackend backend,
                                    const optim::Options& options) {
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

AlignAxesExperiment run_align_axes(const Rig& rig, SolverBackend backend) {
  const System system(rig.arm1, rig.arm2);
  AlignAxesExperiment experiment;
  experiment.solver = backend;
  experiment.runs.push_back(solve_align_x_axes(system, home_configuration(), backend));
  experiment.runs.push_back(solve_level_absolute_z(system, tilted_start(), backend));
  return experiment;
}

void print_align_axes(const AlignAxesExperiment& experiment, const char* indent) {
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

void write_line(JsonWriter& json, const char* name, const LineReport& line) {
  json.key(name).begin_object();
  json.member("point", line.point).member("direction", line.direction);
  json.end_object();
}

void write_align_axes_json(const AlignAxesExperiment& experiment,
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
render::PrimitiveSizes align_axes_sizes() {
  render::PrimitiveSizes sizes = Panel::figure_sizes();
  sizes.segment_radius = 0.006;
  sizes.frame_axis_length = 0.16;
  sizes.frame_axis_radius = 0.008;
  return sizes;
}
#endif

#if defined(CONGA_EXAMPLES_HAVE_RENDER)
std::vector<Panel> align_axes_panels(const Rig& rig, const AlignAxesExperiment& experiment) {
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

bool save_align_axes_figure(const std::string& path,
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
