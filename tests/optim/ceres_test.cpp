// conga/optim/ceres.hpp: the Ceres back-end reaches the costs of our solver (1e-10) on
// unconstrained problems, meets constraints through its augmented-Lagrangian loop, reports
// infeasibility and bad input the same way; autodiff through ceres::Jet reproduces analytic
// Jacobians.
#include "conga/optim/ceres.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "conga/optim/solver.hpp"
#include "optim/small_solvers.hpp"
#include "optim/test_problems.hpp"

namespace conga::optim {
namespace ceres_test {  // named: compiled with the module's other tests

using test::PlanarArm;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A templated planar 3-link reaching residual, for ceres::Jet.
struct PlanarReachFunctor {
  std::array<double, 3> lengths{0.7, 0.5, 0.3};
  double tx = 0.4, ty = 0.9;
  template <class T>
  bool operator()(const T* q, T* r) const {
    using std::cos;
    using std::sin;
    T phi(0.0), x(0.0), y(0.0);
    for (int i = 0; i < 3; ++i) {
      phi += q[i];
      x += lengths[static_cast<std::size_t>(i)] * cos(phi);
      y += lengths[static_cast<std::size_t>(i)] * sin(phi);
    }
    r[0] = x - tx;
    r[1] = y - ty;
    return true;
  }
};

/// Rosenbrock in least-squares form, templated.
struct RosenbrockFunctor {
  template <class T>
  bool operator()(const T* q, T* r) const {
    r[0] = 10.0 * (q[1] - q[0] * q[0]);
    r[1] = 1.0 - q[0];
    return true;
  }
};

/// Both solvers from the same start; returns |f_ours − f_ceres|.
template <int N>
double cost_gap(const Problem<N>& problem,
                const Vector<N>& start,
                Status* ours_status = nullptr,
                Status* ceres_status = nullptr) {
  Vector<N> a = start, b = start;
  const Summary ours = solve(problem, a);
  const Summary theirs = solve_with_ceres(problem, b);
  if (ours_status != nullptr) *ours_status = ours.status;
  if (ceres_status != nullptr) *ceres_status = theirs.status;
  EXPECT_EQ(ours.status, Status::converged) << ours.brief_report();
  EXPECT_EQ(theirs.status, Status::converged) << theirs.brief_report();
  EXPECT_NEAR(theirs.final_cost, problem.cost(b), 1e-14 * (1.0 + theirs.final_cost));
  return std::abs(ours.final_cost - theirs.final_cost);
}

TEST(Ceres, UnconstrainedCostsAgreeWithOurSolver) {
  // Linear least squares with a non-zero optimum.
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  const Eigen::MatrixXd M = Eigen::MatrixXd::NullaryExpr(20, 6, [&] { return g(rng); });
  const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(20, [&] { return g(rng); });
  Problem<6> linear;
  linear.add_residual(20, [M, b](const Vector<6>& q, ValueRef r, JacobianRef<6>* J) {
    r.noalias() = M * q;
    r -= b;
    if (J != nullptr) *J = M;
  });
  EXPECT_LE(cost_gap(linear, Vector<6>(Vector<6>::Zero())), 1e-10);

  // Rosenbrock and its extended 14-variable form.
  Problem<2> rosenbrock;
  rosenbrock.add_residual(2, test::rosenbrock_term<2>());
  EXPECT_LE(cost_gap(rosenbrock, Vector<2>(-1.2, 1.0)), 1e-10);
  Problem<14> extended;
  Vector<14> start;
  for (int k = 0; k < 7; ++k) {
    extended.add_residual(2, test::rosenbrock_term<14>(2 * k));
    start[2 * k] = -1.2;
    start[2 * k + 1] = 1.0;
  }
  EXPECT_LE(cost_gap(extended, start), 1e-10);

  // Two planar 7-joint arms reaching a point each while a weak pull keeps them near the start:
  // a nonlinear problem with a non-zero optimum.
  PlanarArm<7> arm{{0.30, 0.25, 0.20, 0.15, 0.12, 0.10, 0.08}, {0.0, 0.0}};
  PlanarArm<7> arm2 = arm;
  arm2.base = Eigen::Vector2d(1.2, 0.0);
  Problem<14> arms;
  arms.add_residual(2, test::reach_term<14, 7>(arm, {0.5, 0.6}, 0));
  arms.add_residual(2, test::reach_term<14, 7>(arm2, {0.9, 0.7}, 7), 3.0);
  arms.add_residual(14, test::displacement_term<14>(Vector<14>::Constant(0.1)), 1e-2);
  EXPECT_LE(cost_gap(arms, Vector<14>(Vector<14>::Constant(0.1))), 1e-10);
}

TEST(Ceres, WithAnActiveBoundOursReachesTheKktPointCeresStopsShort) {
  // Rosenbrock with x ≤ 0.5, minimiser (0.5, 0.25), f = 0.125. Ceres 2.1 projects its LM step
  // onto the box and then crawls along the bound: it stops on its step or cost tolerance near
  // y ≈ 0.2524, f ≈ 0.1253, with a projected gradient of 0.2 (measured here). Ours holds x at
  // the bound (active set) and solves for y.
  Problem<2> problem;
  problem.add_residual(2, test::rosenbrock_term<2>());
  problem.set_bounds(Vector<2>(-kInf, -kInf), Vector<2>(0.5, kInf));
  Vector<2> ours(-1.2, 1.0), theirs(-1.2, 1.0);
  const Summary s_ours = solve(problem, ours);
  const Summary s_theirs = solve_with_ceres(problem, theirs);
  EXPECT_EQ(s_ours.status, Status::converged);
  EXPECT_NEAR(s_ours.final_cost, 0.125, 1e-12);
  EXPECT_LE(s_ours.gradient_norm, 1e-10);
  EXPECT_LE(theirs[0], 0.5);  // Ceres respects the bound
  EXPECT_NEAR(theirs[0], 0.5, 1e-12);
  EXPECT_LE(s_ours.final_cost, s_theirs.final_cost + 1e-12);
  EXPECT_LE(s_theirs.final_cost, 0.126);
  EXPECT_EQ(s_theirs.active_bounds, 1);
}

TEST(Ceres, InactiveBoundsCostsAgree) {
  Problem<2> problem;
  problem.add_residual(2, test::rosenbrock_term<2>());
  problem.set_bounds(Vector<2>(-5.0, -5.0), Vector<2>(5.0, 5.0));
  EXPECT_LE(cost_gap(problem, Vector<2>(-1.2, 1.0)), 1e-10);
}

TEST(Ceres, AutodiffTermReproducesTheAnalyticJacobian) {
  const PlanarReachFunctor functor;
  const auto autodiff = autodiff_term<2, 3>(functor);
  const PlanarArm<3> arm{{0.7, 0.5, 0.3}, {0.0, 0.0}};
  const auto analytic = test::reach_term<3, 3>(arm, {functor.tx, functor.ty});
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector<3> q(u(rng), u(rng), u(rng));
    Eigen::VectorXd r_auto(2), r_analytic(2);
    StackedJacobian<3> J_auto = StackedJacobian<3>::Zero(2, 3);
    StackedJacobian<3> J_analytic = StackedJacobian<3>::Zero(2, 3);
    JacobianRef<3> ref_auto(J_auto), ref_analytic(J_analytic);
    ASSERT_TRUE(autodiff(q, r_auto, &ref_auto));
    analytic(q, r_analytic, &ref_analytic);
    EXPECT_LE((r_auto - r_analytic).norm(), 1e-15);
    EXPECT_LE((J_auto - J_analytic).norm(), 1e-14);
    Eigen::VectorXd r_value(2);
    ASSERT_TRUE(autodiff(q, r_value, nullptr));
    EXPECT_EQ(r_value, r_auto);
  }
}

TEST(Ceres, AutodiffThroughJetMatchesOurAnalyticSolve) {
  // Ceres with its own AutoDiffCostFunction (ceres::Jet) on the templated Rosenbrock, against our
  // solver with the analytic Jacobian and with autodiff_term.
  double x[2] = {-1.2, 1.0};
  ceres::Problem ceres_problem;
  ceres_problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<RosenbrockFunctor, 2, 2>(new RosenbrockFunctor), nullptr, x);
  ceres::Solver::Options options;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-14;
  options.linear_solver_type = ceres::DENSE_QR;
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(options, &ceres_problem, &ceres_summary);
  ASSERT_TRUE(ceres_summary.IsSolutionUsable());

  Problem<2> analytic, automatic;
  analytic.add_residual(2, test::rosenbrock_term<2>());
  automatic.add_residual(2, autodiff_term<2, 2>(RosenbrockFunctor{}));
  Vector<2> a(-1.2, 1.0), b(-1.2, 1.0);
  const Summary sa = solve(analytic, a);
  const Summary sb = solve(automatic, b);
  EXPECT_EQ(sa.status, Status::converged);
  EXPECT_EQ(sb.status, Status::converged);
  EXPECT_LE(std::abs(sa.final_cost - ceres_summary.final_cost), 1e-10);
  EXPECT_LE((a - Eigen::Vector2d(x[0], x[1])).norm(), 1e-6);
  EXPECT_LE((a - b).norm(), 1e-12);
  EXPECT_EQ(sa.iterations, sb.iterations);
}

TEST(Ceres, ConstrainedQuadraticThroughTheAugmentedLagrangian) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  const Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(2, 5, [&] { return g(rng); });
  const Eigen::VectorXd a = Eigen::VectorXd::NullaryExpr(5, [&] { return g(rng); });
  const Eigen::VectorXd d = Eigen::VectorXd::NullaryExpr(2, [&] { return g(rng); });
  const Eigen::VectorXd exact = a - B.transpose() * (B * B.transpose()).ldlt().solve(B * a - d);
  Problem<> problem(5);
  problem.add_residual(5, test::displacement_term<Eigen::Dynamic>(a));
  problem.add_constraint(
      2, [B, d](const Eigen::VectorXd& q, ValueRef c, JacobianRef<Eigen::Dynamic>* J) {
        c.noalias() = B * q;
        c -= d;
        if (J != nullptr) *J = B;
      });
  Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
  ceres::Solver::Summary last;
  CeresOptions ceres_options;
  ceres_options.last_ceres_summary = &last;
  const Summary s = solve_with_ceres(problem, q, Options{}, ceres_options);
  EXPECT_EQ(s.status, Status::converged) << s.brief_report();
  EXPECT_LE(s.constraint_violation, 1e-10);
  EXPECT_LE((q - exact).norm(), 1e-8);
  EXPECT_GE(s.constraint_history.size(), 2u);
  EXPECT_TRUE(last.IsSolutionUsable());
}

TEST(Ceres, MinimalJointChangeReachAgreesWithOurSolver) {
  PlanarArm<3> arm{{0.7, 0.5, 0.3}, {0, 0}};
  const Vector<3> q0(0.3, 0.6, -0.4);
  Problem<3> problem;
  problem.add_residual(3, test::displacement_term<3>(q0));
  problem.add_constraint(16, test::redundant_reach_term<3, 3>(arm, {0.9, 0.6}, 8));
  Vector<3> a = q0, b = q0;
  const Summary ours = solve(problem, a);
  const Summary theirs = solve_with_ceres(problem, b);
  EXPECT_EQ(ours.status, Status::converged);
  EXPECT_EQ(theirs.status, Status::converged) << theirs.brief_report();
  EXPECT_LE(theirs.constraint_violation, 1e-10);
  EXPECT_LE((a - b).norm(), 1e-7);
  EXPECT_NEAR(ours.final_cost, theirs.final_cost, 1e-10);
}

TEST(Ceres, UnreachableTargetIsInfeasible) {
  PlanarArm<2> arm{{1.0, 1.0}, {0, 0}};
  Problem<2> problem;
  problem.add_residual(2, test::displacement_term<2>(Vector<2>(0.4, 0.8)));
  problem.add_constraint(2, test::reach_term<2, 2>(arm, {3.0, 0.0}));
  Vector<2> q(0.4, 0.8);
  const Summary s = solve_with_ceres(problem, q);
  EXPECT_EQ(s.status, Status::infeasible) << s.brief_report();
  EXPECT_TRUE(q.allFinite());
  EXPECT_GE(s.constraint_violation, 1.0 - 1e-9);
}

TEST(Ceres, BadInputAndNonFiniteStart) {
  Problem<2> problem;
  problem.add_residual(2, test::rosenbrock_term<2>());
  Vector<2> nan_start(std::numeric_limits<double>::quiet_NaN(), 0.0);
  EXPECT_EQ(solve_with_ceres(problem, nan_start).status, Status::bad_input);
  Options invalid;
  invalid.max_iterations = -1;
  Vector<2> q(0.0, 0.0);
  EXPECT_EQ(solve_with_ceres(problem, q, invalid).status, Status::bad_input);
  EXPECT_EQ(q, Vector<2>(0.0, 0.0));

  Problem<2> nan_problem;
  nan_problem.add_residual(2, [](const Vector<2>&, ValueRef r, JacobianRef<2>*) {
    r.setConstant(std::numeric_limits<double>::quiet_NaN());
  });
  q = Vector<2>(0.5, 0.5);
  const Summary s = solve_with_ceres(nan_problem, q);
  EXPECT_EQ(s.status, Status::numerical_failure);
  EXPECT_EQ(q, Vector<2>(0.5, 0.5));
}

TEST(Ceres, OptionsCeresRejectsComeBackWithCeresOwnReason) {
  // Regression (issue 17): initial_damping = 1e40 passes Options::is_valid() but gives Ceres an
  // initial trust radius below its minimum; that came back as "terms not finite", with glog's
  // error on stderr.
  Problem<2> problem;
  problem.add_residual(2, test::rosenbrock_term<2>());
  Options options;
  options.initial_damping = 1e40;
  options.max_damping = 1e41;
  ASSERT_TRUE(options.is_valid());
  Vector<2> q(-1.2, 1.0);
  testing::internal::CaptureStderr();
  const Summary s = solve_with_ceres(problem, q, options);
  const std::string logged = testing::internal::GetCapturedStderr();
  EXPECT_EQ(s.status, Status::bad_input) << s.brief_report();
  EXPECT_EQ(s.message, "ceres rejected the options");
  EXPECT_NE(s.detail.find("trust_region_radius"), std::string::npos) << s.detail;
  EXPECT_NE(s.brief_report().find(s.detail), std::string::npos);
  EXPECT_EQ(q, Vector<2>(-1.2, 1.0));
  EXPECT_EQ(logged, "");
}

}  // namespace ceres_test
}  // namespace conga::optim
