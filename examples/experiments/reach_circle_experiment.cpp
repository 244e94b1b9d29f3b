// The definitions of reach_circle.hpp, compiled once into conga_example_experiments
// (examples/experiments/CMakeLists.txt) for the program, the demo and the tests that use them.
#include "reach_circle.hpp"

namespace conga::examples {

double distance_to_circle(const Eigen::Vector3d& x, const CircleTask& circle) {
  const Eigen::Vector3d d = x - circle.center;
  const double height = d.dot(circle.normal);
  const double radial = (d - height * circle.normal).norm();
  return std::hypot(radial - circle.radius, height);
}

optim::Options reach_circle_options() {
  optim::Options options;
  options.max_iterations = 300;
  return options;
}

ReachCircleExperiment solve_reach_circle(const System& system,
                                         const Configuration& q0,
                                         const CircleTask& task,
                                         SolverBackend backend,
                                         const optim::Options& options,
                                         double regularisation) {
  const auto as_array = [](const Eigen::Vector3d& v) { return std::array{v.x(), v.y(), v.z()}; };
  const Circle<double> C = circle(as_array(task.center), as_array(task.normal), task.radius);
  auto workspace = cdts::make_workspace(system);
  workspace->set_configuration(q0);
  const Motor<double> initial_relative = workspace->relative_motor();
  const cdts::MotorTargetResidual keep_relative(workspace, cdts::Motion::relative,
                                                initial_relative);
  const cdts::ContainmentResidual on_circle(workspace, C);

  Problem problem;
  problem.add_residual(keep_relative, 1.0, "log(M~r(q0) Mr(q))");
  if (regularisation > 0)
    problem.add_residual(optim::JointChangeResidual<14>(q0), regularisation, "joint change");
  problem.add_constraint(on_circle.rows(), on_circle, "C x P");
  problem.set_bounds(system.lower_limits(), system.upper_limits());

  ReachCircleExperiment result;
  result.solver = backend;
  result.circle = task;
  result.q_initial = q0;
  result.q = q0;
  result.summary = solve(backend, problem, result.q, options);
  for (int k = 1; k <= 2; ++k)
    result.distance_to_circle[static_cast<std::size_t>(k - 1)] =
        distance_to_circle(end_effector_position(system, result.q, k), task);
  keep_relative(result.q, result.relative_change, static_cast<optim::JacobianRef<14>*>(nullptr));
  workspace->set_configuration(result.q);
  const Motor<double> change = reverse(initial_relative) * workspace->relative_motor();
  result.relative_rotation =
      2 *
      std::atan2(std::sqrt(change[1] * change[1] + change[2] * change[2] + change[3] * change[3]),
                 std::abs(change[0]));
  result.relative_translation = translation_vector(change).norm();
  result.joint_motion = (result.q - q0).cwiseAbs().maxCoeff();
  return result;
}

ReachCircleExperiment run_reach_circle(const Rig& rig, SolverBackend backend) {
  return solve_reach_circle(System(rig.arm1, rig.arm2), home_configuration(), CircleTask{},
                            backend);
}

void print_reach_circle(const ReachCircleExperiment& e, const char* indent) {
  std::printf(
      "%scircle centre (%.2f, %.2f, %.2f), radius %.2f m: end effectors on it to %.1e m "
      "and %.1e m; relative motor changed by |log| = %.1e (%.1e rad, %.1e m). %s\n",
      indent, e.circle.center.x(), e.circle.center.y(), e.circle.center.z(), e.circle.radius,
      e.distance_to_circle[0], e.distance_to_circle[1], e.relative_change.norm(),
      e.relative_rotation, e.relative_translation,
      e.claims_hold() ? "Claim holds." : "CLAIM NOT MET.");
  std::printf("%s  %s: %s\n", indent, to_string(e.solver), e.summary.brief_report().c_str());
}

void write_reach_circle_json(const ReachCircleExperiment& e,
                             const Rig& rig,
                             const std::string& path) {
  JsonWriter json;
  json.begin_object();
  json.member("experiment", "reach_circle").member("equation", 23);
  json.member("solver", to_string(e.solver));
  write_rig(json, rig);
  write_solution(json, e.q_initial, e.q, e.summary);
  json.member("circle_center", e.circle.center).member("circle_normal", e.circle.normal);
  json.member("circle_radius", e.circle.radius);
  json.member("regularisation", reach_circle_regularisation);
  json.member("distance_to_circle",
              Eigen::Vector2d(e.distance_to_circle[0], e.distance_to_circle[1]));
  json.member("relative_motor_log", e.relative_change);
  json.member("relative_rotation", e.relative_rotation);
  json.member("relative_translation", e.relative_translation);
  json.end_object();
  json.save(path);
}

#if defined(CONGA_EXAMPLES_HAVE_RENDER)
std::vector<Panel> reach_circle_panels(const Rig& rig, const ReachCircleExperiment& e) {
  Panel panel;
  render::add_table(panel.scene, rig.table);
  add_arms(panel.scene, rig, e.q, figure_colors::final_arm, "final");
  add_arms(panel.scene, rig, e.q_initial, figure_colors::initial, "initial");
  panel.scene.add_circle(e.circle.center, e.circle.normal, e.circle.radius);
  const System system(rig.arm1, rig.arm2);
  panel.scene.add_point_pair(end_effector_position(system, e.q, 1),
                             end_effector_position(system, e.q, 2));
  panel.camera =
      render::Camera::look_at({2.2, -1.4, 2.3}, {0.3, 0.0, 1.45}, Eigen::Vector3d::UnitZ(), 34.0);
  return {std::move(panel)};
}
#endif

bool save_reach_circle_figure(const std::string& path,
                              const Rig& rig,
                              const ReachCircleExperiment& e) {
#if defined(CONGA_EXAMPLES_HAVE_RENDER)
  return save_figure(path, "reach_circle", [&] { return reach_circle_panels(rig, e); });
#else
  (void)rig;
  (void)e;
  return report_no_renderer(path, "reach_circle");
#endif
}

}  // namespace conga::examples
