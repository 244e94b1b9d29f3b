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
optim::Options reach_plane_options();

/// The individual (false: Π ∧ X1 and Π ∧ X2 stacked) or cooperative (true: Π × P) problem of
/// Fig. 2, joint limits as bounds; the terms share one workspace of `system`.
Problem reach_plane_problem(const System& system, const PlaneTask& task, bool cooperative);

/// Solves the individual (false) or cooperative (true) problem of Fig. 2 from q0.
ReachPlaneSolution solve_reach_plane(const System& system,
                                     const Configuration& q0,
                                     const PlaneTask& task,
                                     bool cooperative,
                                     SolverBackend backend,
                                     const optim::Options& options = reach_plane_options());

ReachPlaneExperiment run_reach_plane(const Rig& rig, SolverBackend backend);

void print_reach_plane(const ReachPlaneExperiment& e, const char* indent = "");

void write_reach_plane_json(const ReachPlaneExperiment& e, const Rig& rig, const std::string& path);

#if defined(CONGA_EXAMPLES_HAVE_RENDER)
/// Fig. 2, seen from the front: initial arms white (translucent), the individual solution green,
/// the cooperative one blue, the plane translucent red.
std::vector<Panel> reach_plane_panels(const Rig& rig, const ReachPlaneExperiment& e);
#endif

bool save_reach_plane_figure(const std::string& path,
                             const Rig& rig,
                             const ReachPlaneExperiment& e);

}  // namespace conga::examples
