#pragma once
// Experiment A of the paper (eq. 22, Fig. 3): two Pandas reach for a single point through the
// cooperative pointpair P = X1 ∧ X2. The residual X_t ∧ P (the circle through the target and
// both end effectors) vanishes when either end effector is at the target, so the problem itself
// decides which arm reaches. Posed as the smallest joint change subject to that residual (the
// pattern of eq. 23), the arm closer to the target moves and the other stays where it was. (Plain
// least squares on the residual alone moves both arms: the far arm's Jacobian columns are not
// zero.)
//
// X_t ∧ X1 ∧ X2 also vanishes when X1 = X2 anywhere (section III-B): with a target out of reach,
// the solver found that zero, bringing the two hands together and reporting success. Its norm is
// ½ d_t1 d_t2 d_12 (the Gram determinant of three null vectors, d the distances), so dividing by
// the end-effector distance d_12 removes exactly that spurious zero and keeps the two that matter:
//
//     min ½‖q − q0‖²  subject to  (X_t ∧ X1(q1) ∧ X2(q2)) / |x1 − x2| = 0.
//
// Near the start d_12 ≈ 1 m, so the scaling changes nothing there; where the hands coincide the
// constraint is undefined and says so (the solver then stops with numerical_failure).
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

/// The claim of experiment A, as the tests assert it.
struct ReachPointClaim {
  static constexpr double reach_tolerance = 1e-6;      ///< reaching end effector to target [m]
  static constexpr double other_arm_tolerance = 1e-5;  ///< other arm's ‖Δq‖∞ [rad]
};

/// One reaching task and what came of it.
struct ReachPointRun {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Configuration q_initial = Configuration::Zero();
  Configuration q = Configuration::Zero();
  optim::Summary summary;
  int reaching_arm = 0;         ///< the arm whose end effector ends closer to the target (1 or 2)
  double reach_error = 0;       ///< |x_reaching − target| [m]
  double other_arm_motion = 0;  ///< ‖Δq‖∞ of the other arm [rad]
  double reaching_arm_motion = 0;  ///< ‖Δq‖∞ of the reaching arm [rad]
  double initial_separation = 0;   ///< |x1 − x2| at the start [m]; 0 means P = 0 (degenerate)
  double final_separation = 0;     ///< |x1 − x2| at the result [m]

  [[nodiscard]] bool claim_holds() const {
    return summary.status == optim::Status::converged &&
           reach_error <= ReachPointClaim::reach_tolerance &&
           other_arm_motion <= ReachPointClaim::other_arm_tolerance;
  }
};

struct ReachPointExperiment {
  SolverBackend solver = SolverBackend::lm;
  std::vector<ReachPointRun> runs;

  [[nodiscard]] bool claims_hold() const {
    for (const auto& run : runs)
      if (!run.claim_holds()) return false;
    return !runs.empty();
  }
};

/// One target in front of each arm (the arms stand at y = ∓0.5 on the table top, z = 1).
std::array<Eigen::Vector3d, 2> reach_point_targets();

/// The constraint of experiment A: E = (X_t ∧ X1 ∧ X2) / d with d = |x1 − x2| (10 rows, the
/// grade-3 blades of X_t ∧ P), and its Jacobian J_E = (J − E ∂d) / d from the CDTS layer's
/// Jacobian J of X_t ∧ P and ∂d = (x1 − x2)ᵀ[∂x1 | −∂x2] / d. x_k and ∂x_k are the e1, e2, e3
/// rows of the end-effector points X_k = x_k + ½x_k² e∞ + e0 and their Jacobians (exact
/// differences, unlike d² = −2 X1·X2, whose cancellation leaves ~1e-16 m² of noise). Not
/// evaluable (returns false) when the end effectors are closer than 1 nm.
class SeparatedReachingResidual {
 public:
  SeparatedReachingResidual(const cdts::SharedWorkspace<double, 7, 7>& workspace,
                            const Eigen::Vector3d& target)
      : reach_(workspace, point(target)), workspace_(workspace) {}

  [[nodiscard]] static constexpr int rows() { return 10; }

  bool operator()(const Configuration& q, optim::ValueRef r, optim::JacobianRef<14>* J_r_q) const {
    // The Jacobian is formed in a fixed-size matrix and stored once: on the solver's block (run-
    // time rows and stride) each of the three passes over it ran coefficient by coefficient.
    Eigen::Matrix<double, 10, 14> J;
    if (!reach_(q, r, J_r_q != nullptr ? &J : nullptr)) return false;  // sets the workspace to q
    cdts::DualArmWorkspace<double, 7, 7>& ws = workspace_->for_this_thread();
    const Point<double>& X1 = ws.point1();
    const Point<double>& X2 = ws.point2();
    const Eigen::Vector3d difference(X1[0] - X2[0], X1[1] - X2[1], X1[2] - X2[2]);
    const double d = difference.norm();
    if (!(d > 1e-9)) return false;  // X1 = X2: eq. 22's residual is 0 for any target here
    r /= d;
    if (J_r_q != nullptr) {
      Eigen::Matrix<double, 1, 14> J_d_q;
      J_d_q.head<7>().noalias() = difference.transpose() * ws.point1_jacobian().topRows<3>() / d;
      J_d_q.tail<7>().noalias() = -difference.transpose() * ws.point2_jacobian().topRows<3>() / d;
      J.array() /= d;
      const Eigen::Matrix<double, 10, 1> value = r;
      J.noalias() -= value * (J_d_q / d);
      *J_r_q = J;
    }
    return true;
  }

 private:
  cdts::CooperativeReachingResidual<double, 7, 7> reach_;
  cdts::SharedWorkspace<double, 7, 7> workspace_;
};

/// Solver settings of experiment A (the defaults; see docs/experiments.md).
optim::Options reach_point_options();

/// Eq. 22 as posed here: min ½‖q − q0‖² subject to (X_t ∧ P) / |x1 − x2| = 0, joint limits as
/// bounds. The problem's terms share one workspace of `system` (owned through them).
Problem reach_point_problem(const System& system,
                            const Configuration& q0,
                            const Eigen::Vector3d& target);

/// Solves eq. 22 (reach_point_problem) for one target from q0.
ReachPointRun solve_reach_point(const System& system,
                                const Configuration& q0,
                                const Eigen::Vector3d& target,
                                SolverBackend backend,
                                const optim::Options& options = reach_point_options());

/// Both targets of reach_point_targets(), each from home.
ReachPointExperiment run_reach_point(const Rig& rig, SolverBackend backend);

/// The human summary: which arm reached, how close, how still the other arm stayed.
void print_reach_point(const ReachPointExperiment& experiment, const char* indent = "");

void write_reach_point_json(const ReachPointExperiment& experiment,
                            const Rig& rig,
                            const std::string& path);

#if defined(CONGA_EXAMPLES_HAVE_RENDER)
/// Fig. 3: one panel per target, each seen from the side of the arm that reaches; initial arms
/// white (translucent), final arms grey, the target red.
std::vector<Panel> reach_point_panels(const Rig& rig, const ReachPointExperiment& experiment);
#endif

/// Writes Fig. 3 to `path` (PNG); false (with a message) when this build or machine cannot draw.
bool save_reach_point_figure(const std::string& path,
                             const Rig& rig,
                             const ReachPointExperiment& experiment);

}  // namespace conga::examples
