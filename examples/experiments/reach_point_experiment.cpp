// The definitions of reach_point.hpp, compiled once into conga_example_experiments
// (examples/experiments/CMakeLists.txt) for the program, the demo and the tests that use them.
#include "reach_point.hpp"

namespace conga::examples {

std::array<Eigen::Vector3d, 2> reach_point_targets() {
  return {Eigen::Vector3d(0.45, -0.30, 1.30), Eigen::Vector3d(0.40, 0.65, 1.20)};
}

optim::Options reach_point_options() {
  return optim::Options{};
}

Problem reach_point_problem(const System& system,
                            const Configuration& q0,
                            const Eigen::Vector3d& target) {
  auto workspace = cdts::make_workspace(system);
  const SeparatedReachingResidual reach(workspace, target);
  return minimal_change_problem(system, q0, reach.rows(), reach, "X_target ^ P / |x1 - x2|");
}

ReachPointRun solve_reach_point(const System& system,
                                const Configuration& q0,
                                const Eigen::Vector3d& target,
                                SolverBackend backend,
                                const optim::Options& options) {
  const Problem problem = reach_point_problem(system, q0, target);

  ReachPointRun run;
  run.target = target;
  run.q_initial = q0;
  run.q = q0;
  run.initial_separation =
      (end_effector_position(system, q0, 1) - end_effector_position(system, q0, 2)).norm();
  run.summary = solve(backend, problem, run.q, options);
  const double d1 = (end_effector_position(system, run.q, 1) - target).norm();
  const double d2 = (end_effector_position(system, run.q, 2) - target).norm();
  run.reaching_arm = d1 <= d2 ? 1 : 2;
  run.reach_error = std::min(d1, d2);
  const double motion1 = (run.q.head<7>() - q0.head<7>()).cwiseAbs().maxCoeff();
  const double motion2 = (run.q.tail<7>() - q0.tail<7>()).cwiseAbs().maxCoeff();
  run.final_separation =
      (end_effector_position(system, run.q, 1) - end_effector_position(system, run.q, 2)).norm();
  run.reaching_arm_motion = run.reaching_arm == 1 ? motion1 : motion2;
  run.other_arm_motion = run.reaching_arm == 1 ? motion2 : motion1;
  return run;
}

ReachPointExperiment run_reach_point(const Rig& rig, SolverBackend backend) {
  const System system(rig.arm1, rig.arm2);
  ReachPointExperiment experiment;
  experiment.solver = backend;
  for (const Eigen::Vector3d& target : reach_point_targets())
    experiment.runs.push_back(solve_reach_point(system, home_configuration(), target, backend));
  return experiment;
}

void print_reach_point(const ReachPointExperiment& experiment, const char* indent) {
  for (const ReachPointRun& run : experiment.runs) {
    if (run.summary.status == optim::Status::converged)
      std::printf(
          "%starget (%.2f, %.2f, %.2f): arm %d reaches it to %.1e m (moving up to %.2f "
          "rad); arm %d moves %.1e rad. %s\n",
          indent, run.target.x(), run.target.y(), run.target.z(), run.reaching_arm, run.reach_error,
          run.reaching_arm_motion, 3 - run.reaching_arm, run.other_arm_motion,
          run.claim_holds() ? "Claim holds." : "CLAIM NOT MET.");
    else  // e.g. out of reach: say so, and what the best effort is
      std::printf(
          "%starget (%.2f, %.2f, %.2f): NOT REACHED (solver: %s); best effort: arm %d "
          "ends %.3g m from it, arm %d moves %.1e rad.\n",
          indent, run.target.x(), run.target.y(), run.target.z(),
          std::string(optim::to_string(run.summary.status)).c_str(), run.reaching_arm,
          run.reach_error, 3 - run.reaching_arm, run.other_arm_motion);
    if (run.initial_separation < 1e-9)
      std::printf(
          "%s  the end effectors coincide at the start (P = 0), where eq. 22 is undefined "
          "(X_t ^ P = 0 for any target): separate them first\n",
          indent);
    std::printf("%s  %s: %s\n", indent, to_string(experiment.solver),
                run.summary.brief_report().c_str());
  }
}

void write_reach_point_json(const ReachPointExperiment& experiment,
                            const Rig& rig,
                            const std::string& path) {
  JsonWriter json;
  json.begin_object();
  json.member("experiment", "reach_point").member("equation", 22);
  json.member("constraint", "(X_target ^ X1 ^ X2) / |x1 - x2| = 0");
  json.member("solver", to_string(experiment.solver));
  write_rig(json, rig);
  json.key("runs").begin_array();
  for (const ReachPointRun& run : experiment.runs) {
    json.begin_object();
    write_solution(json, run.q_initial, run.q, run.summary);
    json.member("target", run.target);
    json.member("reaching_arm", run.reaching_arm);
    json.member("reach_error", run.reach_error);
    json.member("reaching_arm_motion", run.reaching_arm_motion);
    json.member("other_arm_motion", run.other_arm_motion);
    json.member("initial_separation", run.initial_separation);
    json.member("final_separation", run.final_separation);
    json.end_object();
  }
  json.end_array().end_object();
  json.save(path);
}

#if defined(CONGA_EXAMPLES_HAVE_RENDER)
std::vector<Panel> reach_point_panels(const Rig& rig, const ReachPointExperiment& experiment) {
  std::vector<Panel> panels;
  for (const ReachPointRun& run : experiment.runs) {
    Panel panel;
    render::add_table(panel.scene, rig.table);
    add_arms(panel.scene, rig, run.q, figure_colors::final_arm, "final");
    add_arms(panel.scene, rig, run.q_initial, figure_colors::initial, "initial");
    panel.scene.add(point(run.target), render::colors::point);
    const double side = run.reaching_arm == 2 ? 1.0 : -1.0;  // arm 1 stands at y = −0.5
    panel.camera = render::Camera::look_at({1.9, 2.0 * side, 2.05}, {0.25, 0.1 * side, 1.45},
                                           Eigen::Vector3d::UnitZ(), 34.0);
    panels.push_back(std::move(panel));
  }
  return panels;
}
#endif

bool save_reach_point_figure(const std::string& path,
                             const Rig& rig,
                             const ReachPointExperiment& experiment) {
#if defined(CONGA_EXAMPLES_HAVE_RENDER)
  return save_figure(path, "reach_point", [&] { return reach_point_panels(rig, experiment); });
#else
  (void)rig;
  (void)experiment;
  return report_no_renderer(path, "reach_point");
#endif
}

}  // namespace conga::examples
