// Experiment A (examples/experiments/reach_point.hpp, eq. 22, Fig. 3): the program's claim with
// both solvers, recomputed from its JSON; and the edge cases of a pointpair reaching task, through
// the experiment's own function: a target out of reach, a singular (stretched) start, and
// coincident end effectors at the start (P = 0).
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <cstdlib>

#include "common/jacobian_tester.hpp"
#include "examples/example_runner.hpp"
#include "experiments/reach_point.hpp"

namespace {

using namespace conga;
using namespace conga::test;
using conga::examples::Configuration;
using conga::examples::ReachPointClaim;
using conga::examples::ReachPointRun;
using conga::examples::SolverBackend;

// ---- the program -----------------------------------------------------------------------------

/// The claim for every run of a reach_point JSON: the arm that starts closer to the target reaches
/// it within 1e-6 m, the other one moves at most 1e-5 rad (each joint), as recomputed here.
void expect_reach_point_claim(const json& result, const std::string& solver) {
  ASSERT_TRUE(result.is_object());
  EXPECT_EQ(result.at("experiment"), "reach_point");
  EXPECT_EQ(result.at("solver"), solver);
  const JsonRig rig(result.at("rig"));
  const json& runs = result.at("runs");
  ASSERT_EQ(runs.size(), 2u);
  int expected_arm = 1;  // the first target lies in front of arm 1, the second in front of arm 2
  for (const json& run : runs) {
    const std::string what = solver + ", target " + run.at("target").dump();
    expect_valid_solution(run, rig, what);
    const Eigen::Vector3d target = vector3(run.at("target"));
    const Joints q[2] = {joints(run.at("q1")), joints(run.at("q2"))};
    const Joints q0[2] = {joints(run.at("q1_initial")), joints(run.at("q2_initial"))};
    const double initial_distance[2] = {(rig.position(1, q0[0]) - target).norm(),
                                        (rig.position(2, q0[1]) - target).norm()};
    ASSERT_LT(initial_distance[expected_arm - 1], initial_distance[2 - expected_arm]) << what;
    const int reaching = expected_arm;
    const int other = 3 - reaching;
    const double reach_error = (rig.position(reaching, q[reaching - 1]) - target).norm();
    const double other_motion = (q[other - 1] - q0[other - 1]).cwiseAbs().maxCoeff();
    EXPECT_EQ(run.at("reaching_arm").get<int>(), reaching) << what;
    EXPECT_LE(reach_error, ReachPointClaim::reach_tolerance) << what;
    EXPECT_LE(other_motion, ReachPointClaim::other_arm_tolerance) << what;
    EXPECT_EQ(run.at("status"), "converged") << what;
    // The reaching arm really moved (the target is 0.2-0.3 m from its start).
    EXPECT_GT((q[reaching - 1] - q0[reaching - 1]).cwiseAbs().maxCoeff(), 0.1) << what;
    // The program's own figures agree with ours.
    EXPECT_NEAR(run.at("reach_error").get<double>(), reach_error, 1e-12) << what;
    EXPECT_NEAR(run.at("other_arm_motion").get<double>(), other_motion, 1e-12) << what;
    ++expected_arm;
  }
}

TEST(ReachPointProgram, LevenbergMarquardtTheCloserArmReachesTheOtherStays) {
  const auto dir = scratch_directory("reach_point_lm");
  ProgramRun run;
  const json result = run_example(CONGA_REACH_POINT_PROGRAM, "lm", dir, &run);
  expect_reach_point_claim(result, "lm");
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

TEST(ReachPointProgram, CeresReachesTheSameClaim) {
  if (!examples::have_ceres_backend()) GTEST_SKIP() << "conga::ceres was not built";
  const auto dir = scratch_directory("reach_point_ceres");
  ProgramRun run;
  const json lm = run_example(CONGA_REACH_POINT_PROGRAM, "lm", dir);
  const json ceres = run_example(CONGA_REACH_POINT_PROGRAM, "ceres", dir, &run);
  expect_reach_point_claim(ceres, "ceres");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  // Same problem, same minimiser: the constrained minimal joint change agrees between solvers.
  for (std::size_t i = 0; i < 2; ++i) {
    const json& a = lm.at("runs").at(i);
    const json& b = ceres.at("runs").at(i);
    EXPECT_NEAR(a.at("final_cost").get<double>(), b.at("final_cost").get<double>(), 1e-6);
  }
}

TEST(ReachPointProgram, DrawsFigureThree) {
  const auto dir = scratch_directory("reach_point_png");
  const auto png = dir / "reach_point.png";
  const ProgramRun run =
      run_program("'" + std::string(CONGA_REACH_POINT_PROGRAM) + "' --png '" + png.string() + "'");
  if (!examples::have_renderer()) {
    EXPECT_EQ(run.exit_code, 3) << run.output;
    EXPECT_NE(run.output.find("no renderer"), std::string::npos) << run.output;
    return;
  }
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto size = png_size(png);
  EXPECT_EQ(size[0], 960);  // two panels of 480 × 480, one per target
  EXPECT_EQ(size[1], 480);
}

TEST(ReachPointProgram, RejectsUnknownOptions) {
  const ProgramRun run = run_program("'" + std::string(CONGA_REACH_POINT_PROGRAM) + "' --solver x");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("unknown solver 'x'"), std::string::npos) << run.output;
}

TEST(ReachPointProgram, RejectsAnEmptyPathAndOnePathForBothOutputs) {
  // Regression (issue 17): `--json ""` was silently ignored, and `--json X --png X` overwrote one
  // output with the other.
  const std::string program = "'" + std::string(CONGA_REACH_POINT_PROGRAM) + "'";
  ProgramRun run = run_program(program + " --json ''");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("--json needs a non-empty path"), std::string::npos) << run.output;
  run = run_program(program + " --png ''");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  const auto dir = scratch_directory("reach_point_same_path");
  const std::string same = (dir / "out").string();
  run =
      run_program(program + " --json '" + same + "' --png '" + (dir / "." / "out").string() + "'");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("--json and --png name the same file"), std::string::npos)
      << run.output;
  EXPECT_FALSE(std::filesystem::exists(same));
}

// ---- edge cases --------------------------------------------------------------------------------

const examples::Rig& rig() {
  static const examples::Rig r = examples::experiment_rig();
  return r;
}
const examples::System& dual_arm() {
  static const examples::System s(rig().arm1, rig().arm2);
  return s;
}

/// Everything a solve returns is a number: no NaN or Inf anywhere, joints inside the limits.
void expect_finite(const ReachPointRun& run, const examples::System& system) {
  EXPECT_TRUE(run.q.allFinite()) << run.q.transpose();
  EXPECT_TRUE(std::isfinite(run.summary.final_cost));
  EXPECT_TRUE(std::isfinite(run.summary.constraint_violation));
  EXPECT_TRUE(std::isfinite(run.summary.gradient_norm));
  EXPECT_TRUE(std::isfinite(run.reach_error));
  EXPECT_TRUE(std::isfinite(run.other_arm_motion));
  EXPECT_TRUE(((run.q - system.lower_limits()).array() >= 0).all() &&
              ((system.upper_limits() - run.q).array() >= 0).all())
      << run.q.transpose();
  for (double c : run.summary.cost_history) EXPECT_TRUE(std::isfinite(c));
}

std::vector<SolverBackend> backends() {
  std::vector<SolverBackend> b{SolverBackend::lm};
  if (examples::have_ceres_backend()) b.push_back(SolverBackend::ceres);
  return b;
}

// ---- the constraint -----------------------------------------------------------------------------

// E = (X_t ∧ X1 ∧ X2) / |x1 − x2| against central differences at 200 random configurations
// within the joint limits.
TEST(SeparatedReachingResidual, JacobianMatchesCentralDifferences) {
  auto workspace = cdts::make_workspace(dual_arm());
  const Eigen::Vector3d target = examples::reach_point_targets()[1];
  const examples::SeparatedReachingResidual residual(workspace, target);
  std::srand(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Configuration random = Configuration::Random();
    const Configuration q = dual_arm().lower_limits() +
                            (0.5 * (random.array() + 1.0) *
                             (dual_arm().upper_limits() - dual_arm().lower_limits()).array())
                                .matrix();
    Eigen::VectorXd r(10);
    Eigen::Matrix<double, Eigen::Dynamic, 14> J(10, 14);
    optim::JacobianRef<14> J_ref(J);
    ASSERT_TRUE(residual(q, r, &J_ref));
    const auto f = [&](const Eigen::VectorXd& x) {
      Eigen::VectorXd value(10);
      EXPECT_TRUE(residual(Configuration(x), value, nullptr));
      return value;
    };
    EXPECT_TRUE(conga::test::jacobian_near(J, conga::test::central_difference(f, q), 1e-7,
                                           "d(X_t ^ P / |x1 - x2|)/dq"))
        << "trial " << trial;
  }
}

// 2 m in front of arm 1: the Panda reaches ≈ 0.86 m from its shoulder.
TEST(ReachPointEdgeCases, TargetOutOfReachIsReportedWithAFiniteBestEffort) {
  const Eigen::Vector3d target(2.0, -0.5, 1.3);
  const Configuration q0 = examples::home_configuration();
  for (SolverBackend backend : backends()) {
    SCOPED_TRACE(examples::to_string(backend));
    const ReachPointRun run = examples::solve_reach_point(dual_arm(), q0, target, backend);
    expect_finite(run, dual_arm());
    EXPECT_NE(run.summary.status, optim::Status::converged) << run.summary.brief_report();
    EXPECT_NE(run.summary.status, optim::Status::numerical_failure) << run.summary.brief_report();
    EXPECT_FALSE(run.claim_holds());
    // Not the trap of section III-B: the hands did not meet each other instead.
    EXPECT_GT(run.final_separation, 0.1);
    // Best effort: the arm in front of the target stretches towards it.
    const double start = (examples::end_effector_position(dual_arm(), q0, 1) - target).norm();
    EXPECT_EQ(run.reaching_arm, 1);
    EXPECT_LT(run.reach_error, start - 0.2) << "start " << start << ", end " << run.reach_error;
    EXPECT_GT(run.reach_error, 0.9);  // it cannot get there: 2 m − reach
  }
}

/// Arm 1 stretched straight up in its most extended pose within the limits: q2 = 0, q4 at its
/// upper limit −0.0698 (the elbow cannot straighten further), q6 = 2.7765 (the value that puts
/// the TCP farthest from the shoulder, 0.933 m; found by a scan in steps of 1e-3 rad). Joints 1,
/// 3, 5 and 7 are then nearly coaxial and the arm can hardly move its hand along itself.
Configuration stretched_start() {
  Configuration q0 = examples::home_configuration();
  q0.head<7>() << 0.0, 0.0, 0.0, -0.0698, 0.0, 2.7765, 0.0;
  return q0;
}

// Near-singular: the smallest singular value of the 6 × 7 Jacobian is 0.032 there against 0.221
// at home, and of the 3 × 7 position Jacobian 0.051 against 0.283 (exact singularity needs
// q4 = 0, outside the limits).
TEST(ReachPointEdgeCases, StretchedStartIsNearlySingular) {
  const auto smallest = [](const Eigen::Matrix<double, 6, 7>& J) {
    return Eigen::JacobiSVD<Eigen::Matrix<double, 6, 7>>(J).singularValues()(5);
  };
  const double stretched = smallest(rig().arm1.geometric_jacobian(stretched_start().head<7>()));
  const double home =
      smallest(rig().arm1.geometric_jacobian(examples::home_configuration().head<7>()));
  EXPECT_LT(stretched, 0.2 * home) << stretched << " vs " << home;
}

TEST(ReachPointEdgeCases, SingularStretchedStartStillReachesTheTarget) {
  const Eigen::Vector3d target = examples::reach_point_targets()[0];  // in front of arm 1
  for (SolverBackend backend : backends()) {
    SCOPED_TRACE(examples::to_string(backend));
    const ReachPointRun run =
        examples::solve_reach_point(dual_arm(), stretched_start(), target, backend);
    expect_finite(run, dual_arm());
    EXPECT_EQ(run.reaching_arm, 1);
    EXPECT_LE(run.reach_error, ReachPointClaim::reach_tolerance) << run.summary.brief_report();
    EXPECT_LE(run.other_arm_motion, ReachPointClaim::other_arm_tolerance);
    EXPECT_EQ(run.summary.status, optim::Status::converged) << run.summary.brief_report();
  }
}

// P = 0 exactly: both arms on the same base at the same configuration, so X1 and X2 are the same
// numbers and X_t ∧ X1 ∧ X2 = 0 for any target (section III-B). The example's constraint divides
// by |x1 − x2| and refuses to evaluate there, so both solvers stop at once with
// numerical_failure ("not evaluable at the start point") and return the start unchanged: no NaN,
// no crash, and no false success. The example also flags the start (initial_separation = 0).
TEST(ReachPointEdgeCases, CoincidentEndEffectorsAtTheStartStopWithoutNaN) {
  examples::Rig same_base = examples::experiment_rig();
  same_base.arm2.set_base(same_base.arm1.base());
  const examples::System system(same_base.arm1, same_base.arm2);
  const Configuration q0 = examples::home_configuration();
  const Eigen::Vector3d target = examples::reach_point_targets()[0];
  for (SolverBackend backend : backends()) {
    SCOPED_TRACE(examples::to_string(backend));
    const ReachPointRun run = examples::solve_reach_point(system, q0, target, backend);
    EXPECT_EQ(run.initial_separation, 0.0);
    EXPECT_EQ(run.summary.status, optim::Status::numerical_failure) << run.summary.brief_report();
    EXPECT_TRUE(run.q.allFinite());
    EXPECT_EQ(run.q, q0);
    EXPECT_FALSE(run.claim_holds());
  }
}

// Nearly coincident on the real rig: both TCPs first brought to one point between the arms (to
// ~1e-13 m), then asked to reach a target. The constraint is not evaluable below 1 nm of
// separation, so again the solve stops at the start with numerical_failure; no NaN.
TEST(ReachPointEdgeCases, NearlyCoincidentEndEffectorsOnTheRigStopWithoutNaN) {
  const Eigen::Vector3d meeting_point(0.55, 0.0, 1.3);
  auto workspace = cdts::make_workspace(dual_arm());
  const cdts::PrimitiveReachingResidual arm1_there(workspace, cdts::Motion::arm1,
                                                   point(meeting_point), origin<double>());
  const cdts::PrimitiveReachingResidual arm2_there(workspace, cdts::Motion::arm2,
                                                   point(meeting_point), origin<double>());
  examples::Problem meet;
  meet.add_residual(arm1_there.rows(), arm1_there, 1.0, "X1 at p");
  meet.add_residual(arm2_there.rows(), arm2_there, 1.0, "X2 at p");
  meet.set_bounds(dual_arm().lower_limits(), dual_arm().upper_limits());
  Configuration q0 = examples::home_configuration();
  const optim::Summary met = optim::solve(meet, q0);
  const double separation = (examples::end_effector_position(dual_arm(), q0, 1) -
                             examples::end_effector_position(dual_arm(), q0, 2))
                                .norm();
  ASSERT_LT(separation, 1e-9) << met.brief_report();

  for (SolverBackend backend : backends()) {
    SCOPED_TRACE(examples::to_string(backend));
    const ReachPointRun run =
        examples::solve_reach_point(dual_arm(), q0, examples::reach_point_targets()[0], backend);
    EXPECT_TRUE(run.q.allFinite());
    EXPECT_EQ(run.summary.status, optim::Status::numerical_failure) << run.summary.brief_report();
    EXPECT_EQ(run.q, q0);
    EXPECT_FALSE(run.claim_holds());
  }
}

}  // namespace
