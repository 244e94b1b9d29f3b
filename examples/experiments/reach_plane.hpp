#pragma once
// Fig. 2 of the paper: two Pandas reach a plane, once individually (the residuals Π ∧ X1 and
// Π ∧ X2 stacked) and once cooperatively (Π × P with the cooperative pointpair, eq. 19), from the
// same start and with the same solver:
//
//     individual:   min ½(‖Π ∧ X1(q1)‖² + ‖Π ∧ X2(q2)‖²)
//     cooperative:  min ½‖Π × (X1(q1) ∧ X2(q2))‖²
//
// Both put both end effectors on the plane, but the solutions differ: through P, each arm's
// Jacobian depends on where the other one is, so the Gauss–Newton steps differ. (Posed as minimal
// joint change subject to either residual, both would find the same point: the two residuals have
// the same zero set near the start. The difference is in the least-squares path, as in the paper.)
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

// Relative includes, so that a benchmark or test can include this header without examples/ on
// its include path.
#include "../common/experiment.hpp"
#include "../common/figure.hpp"

namespace conga::examples {

/// The claim of Fig. 2, as the tests assert it.
struct ReachPlaneClaim {
  static constexpr double plane_tolerance = 1e-6;  ///< each end effector's distance [m]
  /// The two solutions must differ by more than this in joint space (2-norm) [rad].
  static constexpr double min_difference = 0.1;
};

/// The plane n·x = d (n a unit vector, d in metres).
struct PlaneTask {
  Eigen::Vector3d normal = Eigen::Vector3d(0.25, 0.1, 1.0).normalized();
  double distance = normal.dot(Eigen::Vector3d(0.45, 0.0, 1.25));

  [[nodiscard]] double signed_distance(const Eigen::Vector3d& x) const {
    return normal.dot(x) - distance;
  }
};

/// One of the two solutions.
struct ReachPlaneSolution {
  Configuration q = Configuration::Zero();
  optim::Summary summary;
  Eigen::Vector2d plane_distance = Eigen::Vector2d::Zero();  ///< signed, end effectors 1, 2 [m]
  double joint_motion = 0;                                   ///< ‖q − q0‖∞ [rad]
};

struct ReachPlaneExperiment {
  SolverBackend solver = SolverBackend::lm;
  PlaneTask plane;
  Configuration q_initial = Configuration::Zero();
  ReachPlaneSolution individual, cooperative;
  double difference = 0;  ///< ‖q_individual − q_cooperative‖₂ [rad]

  [[nodiscard]] bool claims_hold() const {
    for (const ReachPlaneSolution* s : {&individual, &cooperative})
      if (s->summary.status != optim::Status::converged ||
          s->plane_distance.cwiseAbs().maxCoeff() > ReachPlaneClaim::plane_tolerance)
        return false;
    return difference > ReachPlaneClaim::min_difference;
  }
};

/// Solver settings of Fig. 2. Marquardt's scaling D = diag(JᵀJ) hardly damps joints that barely
/// move the end effectors, so nearly undamped steps swing them far: Ceres (which has only this
/// scaling) moves a joint by 2.0 rad for a plane 0.15-0.24 m away. An absolute floor of 0.1 on
/// D (the diagonal of a joint with a ≈ 0.3 m lever) keeps the motion natural (≤ 0.45 rad per
/// joint) with both back-ends; our solver's relative floor (Options::min_relative_diagonal)
/// already does most of that on its own. The result still reaches the plane to rounding error.
inline optim::Options reach_plane_options() {
  optim::Options options;
  options.min_diagonal = 0.1;
  return options;
}

/// The individual (false: Π ∧ X1 and Π ∧ X2 stacked) or cooperative (true: Π × P) problem of
/// Fig. 2, joint limits as bounds; the terms share one workspace of `system`.
inline Problem reach_plane_problem(const System& system, const PlaneTask& task, bool cooperative) {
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

/// Solves the individual (false) or cooperative (true) problem of Fig. 2 from q0.
inline ReachPlaneSolution solve_reach_plane(const System& system,
                                            const Configuration& q0,
                                            const PlaneTask& task,
                                            bool cooperative,
                                            SolverBackend backend,
                                            const optim::Options& options = reach_plane_options()) {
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

inline ReachPlaneExperiment run_reach_plane(const Rig& rig, SolverBackend backend) {
  const System system(rig.arm1, rig.arm2);
  ReachPlaneExperiment e;
  e.solver = backend;
  e.q_initial = home_configuration();
  e.individual = solve_reach_plane(system, e.q_initial, e.plane, false, backend);
  e.cooperative = solve_reach_plane(system, e.q_initial, e.plane, true, backend);
  e.difference = (e.individual.q - e.cooperative.q).norm();
  return e;
}

inline void print_reach_plane(const ReachPlaneExperiment& e, const char* indent = "") {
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

inline void write_reach_plane_json(const ReachPlaneExperiment& e,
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
/// Fig. 2, seen from the front: initial arms white (translucent), the individual solution green,
/// the cooperative one blue, the plane translucent red.
inline std::vector<Panel> reach_plane_panels(const Rig& rig, const ReachPlaneExperiment& e) {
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

inline bool save_reach_plane_figure(const std::string& path,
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
