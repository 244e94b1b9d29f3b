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
double distance_to_circle(const Eigen::Vector3d& x, const CircleTask& circle);

optim::Options reach_circle_options();

/// Solves eq. 23 for `circle` from q0.
ReachCircleExperiment solve_reach_circle(const System& system,
                                         const Configuration& q0,
                                         const CircleTask& task,
                                         SolverBackend backend,
                                         const optim::Options& options = reach_circle_options(),
                                         double regularisation = reach_circle_regularisation);

ReachCircleExperiment run_reach_circle(const Rig& rig, SolverBackend backend);

void print_reach_circle(const ReachCircleExperiment& e, const char* indent = "");

void write_reach_circle_json(const ReachCircleExperiment& e,
                             const Rig& rig,
                             const std::string& path);

#if defined(CONGA_EXAMPLES_HAVE_RENDER)
/// Fig. 4: initial arms white (translucent), final arms grey, the circle orange and the final
/// cooperative pointpair (both end effectors, on the circle) magenta.
std::vector<Panel> reach_circle_panels(const Rig& rig, const ReachCircleExperiment& e);
#endif

bool save_reach_circle_figure(const std::string& path,
                              const Rig& rig,
                              const ReachCircleExperiment& e);

}  // namespace conga::examples
