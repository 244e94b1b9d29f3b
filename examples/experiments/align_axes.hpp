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

LineReport describe(const Line<double>& L);

/// Angle between two lines' directions, either orientation [rad], in [0, π/2].
double angle_between_lines(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// Distance of the point p from the line through x with unit direction d [m].
double distance_from_line(const Eigen::Vector3d& p,
                          const Eigen::Vector3d& x,
                          const Eigen::Vector3d& d);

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

Line<double> end_effector_x_axis();
Line<double> end_effector_z_axis();

/// The start of eq. 25: home with both hands pitched forward and arm 1's wrist turned, so the
/// absolute z axis (the normal of a plate held by both hands) is tilted by ≈ 0.5 rad.
Configuration tilted_start();

/// Solver settings of experiment C: the defaults (SQP mode, λ₀ = 1e-4) with a budget of 300
/// iterations instead of 100. eq. 24 takes 33: its mirror-symmetric path heads for a saddle of a
/// farther solution branch (cost ≈ 1.9) until the solver's negative-curvature probe leaves it at
/// iteration 3 for the nearest solution, cost 0.784 (71 iterations before the probe;
/// docs/math/solvers.md §4). The augmented-Lagrangian mode needs λ₀ = 1 here (with undamped first
/// steps it ends on the farther branch) and 65 iterations.
optim::Options align_axes_options();

/// eq. 24 from q0: the end effectors' x axes become one line.
AlignAxesRun solve_align_x_axes(const System& system,
                                const Configuration& q0,
                                SolverBackend backend,
                                const optim::Options& options = align_axes_options());

/// eq. 25 from q0: the absolute frame's z axis becomes vertical.
AlignAxesRun solve_level_absolute_z(const System& system,
                                    const Configuration& q0,
                                    SolverBackend backend,
                                    const optim::Options& options = align_axes_options());

AlignAxesExperiment run_align_axes(const Rig& rig, SolverBackend backend);

void print_align_axes(const AlignAxesExperiment& experiment, const char* indent = "");

void write_line(JsonWriter& json, const char* name, const LineReport& line);

void write_align_axes_json(const AlignAxesExperiment& experiment,
                           const Rig& rig,
                           const std::string& path);

#if defined(CONGA_EXAMPLES_HAVE_RENDER)
/// Thicker lines and longer frame axes than the defaults: they are what Fig. 5 is about.
render::PrimitiveSizes align_axes_sizes();

/// Fig. 5: (a) eq. 24, the two end-effector x axes made one line (teal), with both end-effector
/// frames (x red, y green, z blue); (b) eq. 25, the absolute frame's z axis made vertical, with
/// the absolute frame. Initial arms white (translucent), final grey.
std::vector<Panel> align_axes_panels(const Rig& rig, const AlignAxesExperiment& experiment);
#endif

bool save_align_axes_figure(const std::string& path,
                            const Rig& rig,
                            const AlignAxesExperiment& experiment);

}  // namespace conga::examples
