// The definitions of reach_plane.hpp, compiled once into conga_example_experiments
// (examples/experiments/CMakeLists.txt) for the program, the demo and the tests that use them.
#include "reach_plane.hpp"

namespace conga::examples {

optim::Options reach_plane_options() {
  optim::Options options;
  options.min_diagonal = 0.1;
  return options;
}

Problem reach_plane_problem(const System& system, const PlaneTask& task, bool cooperative) {
  const Plane<double> plane_opns =
      plane(std::array{task.normal.x(), task.normal.y(), task.normal.z()}, task.distance);
  auto workspace = cdts::make_workspace(system);
  Problem problem;
  if (cooperative) {
    const cdts::ContainmentResidual pair_on_plane(workspace, plane_opns);
    problem.add_residual(pair_on_plane, 1.0, "plane x P");
  } else {
    const cdts::PrimitiveReachingResidual arm1_on_plane(workspace, cdts::Motion::arm1, plane_opns,
                                                        origin<double>());
    const cdts::PrimitiveReachingResidual arm2_on_plane(workspace, cdts::Motion::arm2, plane_opns,
                                                        origin<double>());
    problem.add_residual(arm1_on_plane, 1.0, "plane ^ X1");
    problem.add_residual(arm2_on_plane, 1.0, "plane ^ X2");
  }
  problem.set_bounds(system.lower_limits(), system.upper_limits());
  return problem;
}

ReachPlaneSolution solve_reach_plane(const System& system,
                                     const Configuration& q0,
                                     const PlaneTask& task,
                                     bool cooperative,
                                     SolverBackend backend,
                                     const optim::Options& options) {
  const Problem problem = reach_plane_problem(system, task, cooperative);
  ReachPlaneSolution solution;
  solution.q = q0;
  solution.summary = solve(backend, problem, solution.q, options);
  for (int k = 1; k <= 2; ++k)
    solution.plane_distance[k - 1] =
        task.signed_distance(end_effector_position(system, solution.q, k));
  solution.joint_motion = (solution.q - q0).cwiseAbs().maxCoeff();
  return solution;
}

ReachPlaneExperiment run_reach_plane(const Rig& rig, SolverBackend backend) {
  const System system(rig.arm1, rig.arm2);
  ReachPlaneExperiment e;
  e.solver = backend;
  e.q_initial = home_configuration();
  e.individual = solve_reach_plane(system, e.q_initial, e.plane, false, backend);
  e.cooperative = solve_reach_plane(system, e.q_initial, e.plane, true, backend);
  e.difference = (e.individual.q - e.cooperative.q).norm();
  return e;
}

void print_reach_plane(const ReachPlaneExperiment& e, const char* indent) {
  for (const auto& [name, s] :
       {std::pair{"individual", &e.individual}, std::pair{"cooperative", &e.cooperative}}) {
    std::printf(
        "%s%-11s: end effectors %.1e m and %.1e m from the plane (joints moved up to "
        "%.2f rad)\n",
        indent, name, std::abs(s->plane_distance[0]), std::abs(s->plane_distance[1]),
        s->joint_motion);
    std::printf("%s  %s: %s\n", indent, to_string(e.solver), s->summary.brief_report().c_str());
  }
  std::printf("%sthe two solutions differ by %.3f rad in joint space (2-norm). %s\n", indent,
              e.difference, e.claims_hold() ? "Claim holds." : "CLAIM NOT MET.");
}

void write_reach_plane_json(const ReachPlaneExperiment& e,
                            const Rig& rig,
                            const std::string& path) {
  JsonWriter json;
  json.begin_object();
  json.member("experiment", "reach_plane").member("equation", 19);
  json.member("solver", to_string(e.solver));
  write_rig(json, rig);
  json.key("plane").begin_object();
  json.member("normal", e.plane.normal).member("distance", e.plane.distance);
  json.end_object();
  for (const auto& [name, s] :
       {std::pair{"individual", &e.individual}, std::pair{"cooperative", &e.cooperative}}) {
    json.key(name).begin_object();
    write_solution(json, e.q_initial, s->q, s->summary);
    json.member("plane_distance", s->plane_distance);
    json.end_object();
  }
  json.member("joint_space_difference", e.difference);
  json.end_object();
  json.save(path);
}

#if defined(CONGA_EXAMPLES_HAVE_RENDER)
std::vector<Panel> reach_plane_panels(const Rig& rig, const ReachPlaneExperiment& e) {
  Panel panel;
  render::add_table(panel.scene, rig.table);
  add_arms(panel.scene, rig, e.individual.q, figure_colors::individual, "individual");
  add_arms(panel.scene, rig, e.cooperative.q, figure_colors::cooperative, "cooperative");
  add_arms(panel.scene, rig, e.q_initial, figure_colors::initial, "initial");
  panel.scene.add_plane(e.plane.normal, e.plane.distance, Eigen::Vector3d(0.35, 0.0, 1.3));
  panel.camera =
      render::Camera::look_at({2.6, -0.6, 2.5}, {0.2, 0.0, 1.38}, Eigen::Vector3d::UnitZ(), 32.0);
  return {std::move(panel)};
}
#endif

bool save_reach_plane_figure(const std::string& path,
                             const Rig& rig,
                             const ReachPlaneExperiment& e) {
#if defined(CONGA_EXAMPLES_HAVE_RENDER)
  return save_figure(path, "reach_plane", [&] { return reach_plane_panels(rig, e); });
#else
  (void)rig;
  (void)e;
  return report_no_renderer(path, "reach_plane");
#endif
}

}  // namespace conga::examples
