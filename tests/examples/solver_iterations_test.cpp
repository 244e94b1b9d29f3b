// The solver on the paper's constrained experiments with default options (issue 16): every run
// converges to the claim with Options{} — no per-problem settings, the default λ₀ also for
// align_axes — and the SQP mode (the default) stays within the iteration counts measured when it
// was introduced (docs/benchmarks.md, optim), with a margin of a few iterations. The
// augmented-Lagrangian mode is checked on the same runs with the experiments' own settings.
#include <gtest/gtest.h>

#include <algorithm>

#include "experiments/align_axes.hpp"
#include "experiments/reach_circle.hpp"
#include "experiments/reach_point.hpp"

namespace solver_iterations_test {  // named: compiled with the module's other tests

using namespace conga;
using conga::examples::SolverBackend;

const examples::System& dual_arm() {
  static const examples::Rig rig = examples::experiment_rig();
  static const examples::System system(rig.arm1, rig.arm2);
  return system;
}

optim::Options with_method(optim::Options options, optim::ConstraintMethod method) {
  options.constraint_method = method;
  return options;
}

TEST(SqpOnTheExperiments, ReachPointConvergesInAtMostFifteenIterations) {
  for (const Eigen::Vector3d& target : examples::reach_point_targets()) {
    const examples::ReachPointRun run = examples::solve_reach_point(
        dual_arm(), examples::home_configuration(), target, SolverBackend::lm, optim::Options{});
    EXPECT_TRUE(run.claim_holds()) << run.summary.brief_report();
    EXPECT_LE(run.summary.iterations, 15) << run.summary.brief_report();  // measured 12 and 14
    // Measured 13 and 15: the start and one per iteration (no second-order correction at the
    // rounding level, no curvature probe: the secant never shows negative curvature here).
    EXPECT_LE(run.summary.evaluations, run.summary.iterations + 1) << run.summary.brief_report();
    // A converged solve is a KKT point: the cost-change stop asks for the least-squares
    // Lagrangian gradient. Before it did, both runs stopped one step early, at ‖∇L‖ ≈ 2e-10
    // with the other arm moved by 1.3e-10 rad (now 2e-12 / 2e-11 and 2e-13 / 5e-12 rad).
    EXPECT_LE(run.summary.gradient_norm, optim::Options{}.gradient_tolerance)
        << run.summary.brief_report();
    EXPECT_LE(run.other_arm_motion, 2e-11) << run.summary.brief_report();
  }
}

TEST(SqpOnTheExperiments, ReachCircleConvergesWithDefaultOptions) {
  const examples::ReachCircleExperiment e =
      examples::solve_reach_circle(dual_arm(), examples::home_configuration(),
                                   examples::CircleTask{}, SolverBackend::lm, optim::Options{});
  EXPECT_TRUE(e.claims_hold()) << e.summary.brief_report();
  // Measured 8 (AL: 24); 23 (AL: 60) before the step dropped the structured curvature S where
  // K + λD′ did not factor, instead of rejecting six steps and raising λ to 8 (issue 16).
  EXPECT_LE(e.summary.iterations, 11) << e.summary.brief_report();
  EXPECT_LE(e.summary.gradient_norm, 1e-8) << e.summary.brief_report();
}

TEST(SqpOnTheExperiments, AlignAxesConvergesWithTheDefaultDamping) {
  // eq. 24 from home with λ₀ = 1e-4: the augmented Lagrangian ended on a farther branch there
  // (cost ≈ 1.8, not converged in 100); SQP reaches the nearest solution, cost 0.7844.
  const examples::AlignAxesRun eq24 = examples::solve_align_x_axes(
      dual_arm(), examples::home_configuration(), SolverBackend::lm, optim::Options{});
  EXPECT_TRUE(eq24.claim_holds()) << eq24.summary.brief_report();
  EXPECT_NEAR(eq24.summary.final_cost, 0.7844232677, 1e-9);
  // Measured 33 (48 evaluations); 71 (84) before the negative-curvature probe left the
  // mirror-symmetric saddle at iteration 3 instead of waiting for rounding to break the symmetry.
  EXPECT_LE(eq24.summary.iterations, 38) << eq24.summary.brief_report();
  // At a KKT point, not one step before it (then 5e-14 rad and 3e-14 m; now 4e-16 and 2e-16).
  EXPECT_LE(eq24.summary.gradient_norm, optim::Options{}.gradient_tolerance);
  EXPECT_LE(eq24.angle, 1e-14) << eq24.summary.brief_report();
  EXPECT_LE(eq24.distance, 1e-14) << eq24.summary.brief_report();
  const examples::AlignAxesRun eq25 = examples::solve_level_absolute_z(
      dual_arm(), examples::tilted_start(), SolverBackend::lm, optim::Options{});
  EXPECT_TRUE(eq25.claim_holds()) << eq25.summary.brief_report();
  EXPECT_LE(eq25.summary.iterations, 12) << eq25.summary.brief_report();  // measured 9 (10 ev.)
  EXPECT_LE(eq25.summary.gradient_norm, optim::Options{}.gradient_tolerance);
}

TEST(AugmentedLagrangianOnTheExperiments, StillMeetsEveryClaim) {
  const auto al = optim::ConstraintMethod::augmented_lagrangian;
  for (const Eigen::Vector3d& target : examples::reach_point_targets()) {
    const examples::ReachPointRun run = examples::solve_reach_point(
        dual_arm(), examples::home_configuration(), target, SolverBackend::lm,
        with_method(examples::reach_point_options(), al));
    EXPECT_TRUE(run.claim_holds()) << run.summary.brief_report();
  }
  const examples::ReachCircleExperiment circle = examples::solve_reach_circle(
      dual_arm(), examples::home_configuration(), examples::CircleTask{}, SolverBackend::lm,
      with_method(examples::reach_circle_options(), al));
  EXPECT_TRUE(circle.claims_hold()) << circle.summary.brief_report();
  optim::Options damped = with_method(examples::align_axes_options(), al);
  damped.initial_damping = 1.0;  // what this mode needs on eq. 24 (see align_axes.hpp)
  const examples::AlignAxesRun eq24 = examples::solve_align_x_axes(
      dual_arm(), examples::home_configuration(), SolverBackend::lm, damped);
  EXPECT_TRUE(eq24.claim_holds()) << eq24.summary.brief_report();
  EXPECT_NEAR(eq24.summary.final_cost, 0.7844232677, 1e-9);
}

TEST(SqpOnTheExperiments, UnreachableTargetStopsHonestly) {
  // 2 m in front of arm 1 (it reaches ≈ 0.86 m): not converged, finite, for both methods.
  for (const auto method :
       {optim::ConstraintMethod::sqp, optim::ConstraintMethod::augmented_lagrangian}) {
    optim::Options options;
    options.constraint_method = method;
    const examples::ReachPointRun run =
        examples::solve_reach_point(dual_arm(), examples::home_configuration(),
                                    Eigen::Vector3d(2.0, -0.5, 1.3), SolverBackend::lm, options);
    EXPECT_NE(run.summary.status, optim::Status::converged) << run.summary.brief_report();
    EXPECT_TRUE(run.q.allFinite());
    EXPECT_TRUE(std::isfinite(run.summary.final_cost));
    EXPECT_TRUE(std::isfinite(run.summary.gradient_norm));
    EXPECT_GT(run.summary.constraint_violation, 1e-3);
    EXPECT_EQ(run.summary.dominant_term, "X_target ^ P / |x1 - x2|");
  }
}

}  // namespace solver_iterations_test
