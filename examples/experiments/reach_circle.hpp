#pragma once
// Experiment B of the paper (eq. 23, Fig. 4): both end effectors reach a circle while the
// relative motor stays as close as possible to its initial value:
//
//     min ‖log(M̃_r(q0) M_r(q))‖²  subject to  C × P(q) = 0,
//
// with P the cooperative pointpair and × the commutator (eq. 19). Keeping M_r also keeps the two
// end effectors apart, which avoids the coincident-point singularity of section III-B.
//
// Here the circle's diameter (1.1 m) exceeds the end effectors' distance at home (1.0 m), so a
// rigid motion of the pair puts both on it without changing M_r: the minimum of eq. 23 is 0 and
// the claim is that the solver finds it (|log| at rounding level). The objective is flat along
// the 8 joint directions that move both arms together and keep M_r, so the minimisers form a
// family; the solver's path picks one. (An optional joint-change term, `regularisation`, would
// pick the one nearest the start at the price of some relative motion; the example uses 0.)
#include <Eigen/Core>
#include <algorithm>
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

/// The claim of experiment B, as the tests assert it.
struct ReachCircleClaim {
  static constexpr double circle_tolerance = 1e-6;  ///< each end effector's distance [m]
  /// Bounds on the change of the relative motor, M̃_r(q0) M_r(q): its rotation angle [rad] and
  /// translation [m]. The minimum of eq. 23 is no change at all here; 1e-6 is far above the
  /// solver's precision yet far below anything visible.
  static constexpr double relative_rotation_tolerance = 1e-6;
  static constexpr double relative_translation_tolerance = 1e-6;
};

/// The circle of the experiment: centre, unit normal, radius (world, metres).
struct CircleTask {
  Eigen::Vector3d center = Eigen::Vector3d(0.63, 0.0, 1.30);
  Eigen::Vector3d normal = Eigen::Vector3d(0.0, 0.0, 1.0);
  double radius = 0.55;
};

/// Weight of the optional joint-change term (0: eq. 23 exactly).
inline constexpr double reach_circle_regularisation = 0.0;

struct ReachCircleExperiment {
  SolverBackend solver = SolverBackend::lm;
  CircleTask circle;
  Configuration q_initial = Configuration::Zero();
  Configuration q = Configuration::Zero();
  optim::Summary summary;
  std::array<double, 2> distance_to_circle{};  ///< end effectors 1, 2 [m]
  /// log(M̃_r(q0) M_r(q)) in the screw chart (the residual of eq. 23's objective)
  Eigen::Matrix<double, 6, 1> relative_change = Eigen::Matrix<double, 6, 1>::Zero();
  double relative_rotation = 0;     ///< rotation angle of M̃_r(q0) M_r(q) [rad]
  double relative_translation = 0;  ///< translation of M̃_r(q0) M_r(q) [m]
  double joint_motion = 0;          ///< ‖q − q0‖∞ [rad]

  [[nodiscard]] bool claims_hold() const {
    return summary.status == optim::Status::converged &&
           std::max(distance_to_circle[0], distance_to_circle[1]) <=
               ReachCircleClaim::circle_tolerance &&
           relative_rotation <= ReachCircleClaim::relative_rotation_tolerance &&
           relative_translation <= ReachCircleClaim::relative_translation_tolerance;
  }
};

/// Distance from x to the circle of centre c, unit normal n and radius r [m].
inline double distance_to_circle(const Eigen::Vector3d& x, const CircleTask& circle) {
  const Eigen::Vector3d d = x - circle.center;
  const double height = d.dot(circle.normal);
  const double radial = (d - height * circle.normal).norm();
  return std::hypot(radial - circle.radius, height);
}

inline optim::Options reach_circle_options() {
  optim::Options options;
  options.max_iterations = 300;
  return options;
}

/// Solves eq. 23 for `circle` from q0.
inline ReachCircleExperiment solve_reach_circle(
    const System& system,
    const Configuration& q0,
    const CircleTask& task,
    SolverBackend backend,
    const optim::Options& options = reach_circle_options(),
    double regularisation = reach_circle_regularisation) {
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

inline ReachCircleExperiment run_reach_circle(const Rig& rig, SolverBackend backend) {
  return solve_reach_circle(System(rig.arm1, rig.arm2), home_configuration(), CircleTask{},
                            backend);
}

inline void print_reach_circle(const ReachCircleExperiment& e, const char* indent = "") {
  std::printf(
      "%scircle centre (%.2f, %.2f, %.2f), radius %.2f m: end effectors on it to %.1e m "
      "and %.1e m; relative motor changed by |log| = %.1e (%.1e rad, %.1e m). %s\n",
      indent, e.circle.center.x(), e.circle.center.y(), e.circle.center.z(), e.circle.radius,
      e.distance_to_circle[0], e.distance_to_circle[1], e.relative_change.norm(),
      e.relative_rotation, e.relative_translation,
      e.claims_hold() ? "Claim holds." : "CLAIM NOT MET.");
  std::printf("%s  %s: %s\n", indent, to_string(e.solver), e.summary.brief_report().c_str());
}

inline void write_reach_circle_json(const ReachCircleExperiment& e,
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
/// Fig. 4: initial arms white (translucent), final arms grey, the circle orange and the final
/// cooperative pointpair (both end effectors, on the circle) magenta.
inline std::vector<Panel> reach_circle_panels(const Rig& rig, const ReachCircleExperiment& e) {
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

inline bool save_reach_circle_figure(const std::string& path,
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
