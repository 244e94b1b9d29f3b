// conga/optim/solver.hpp: problems with known solutions — linear least squares, Rosenbrock,
// bounded problems against brute-force KKT enumeration, constrained quadratics with known
// multipliers, minimal-joint-change reaching, infeasible constraints, NaN terms and bad input.
#include "conga/optim/solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>

#include "common/jacobian_tester.hpp"
#include "optim/small_solvers.hpp"
#include "optim/test_problems.hpp"

namespace conga::optim {
namespace solver_test {  // named: compiled with the module's other tests

using test::PlanarArm;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- helpers --------------------------------------------------------------------------------

/// r = M q − b as one residual term.
template <int N>
auto linear_term(const Eigen::MatrixXd& M, const Eigen::VectorXd& b) {
  return [M, b](const Vector<N>& q, ValueRef r, JacobianRef<N>* J) {
    r.noalias() = M * q;
    r -= b;
    if (J != nullptr) *J = M;
  };
}

/// ‖q − Π(q − ∇f)‖∞ of f = ½‖Mq − b‖² on [lower, upper]: the KKT residual of a bounded LS.
double bounded_ls_kkt(const Eigen::MatrixXd& M,
                      const Eigen::VectorXd& b,
                      const Eigen::VectorXd& q,
                      const Eigen::VectorXd& lower,
                      const Eigen::VectorXd& upper) {
  const Eigen::VectorXd g = M.transpose() * (M * q - b);
  return (q - (q - g).cwiseMax(lower).cwiseMin(upper)).lpNorm<Eigen::Infinity>();
}

/// Exact minimiser of ½‖Mq − b‖² on a box (M full column rank) by enumerating which variables
/// sit at which bound: the unique assignment whose solution is feasible and satisfies KKT.
Eigen::VectorXd bounded_ls_by_enumeration(const Eigen::MatrixXd& M,
                                          const Eigen::VectorXd& b,
                                          const Eigen::VectorXd& lower,
                                          const Eigen::VectorXd& upper) {
  const int n = static_cast<int>(M.cols());
  int combos = 1;
  for (int i = 0; i < n; ++i) combos *= 3;
  for (int code = 0; code < combos; ++code) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
    std::vector<int> free;
    int c = code;
    for (int i = 0; i < n; ++i, c /= 3) {
      if (c % 3 == 0) free.push_back(i);
      if (c % 3 == 1) q[i] = lower[i];
      if (c % 3 == 2) q[i] = upper[i];
    }
    if (!free.empty()) {
      Eigen::MatrixXd MF(M.rows(), static_cast<Eigen::Index>(free.size()));
      for (std::size_t k = 0; k < free.size(); ++k)
        MF.col(static_cast<Eigen::Index>(k)) = M.col(free[k]);
      const Eigen::VectorXd rhs = b - M * q;
      const Eigen::VectorXd qF = MF.householderQr().solve(rhs);
      for (std::size_t k = 0; k < free.size(); ++k) q[free[k]] = qF[static_cast<Eigen::Index>(k)];
    }
    if ((q.array() < lower.array() - 1e-12).any() || (q.array() > upper.array() + 1e-12).any())
      continue;
    if (bounded_ls_kkt(M, b, q, lower, upper) <= 1e-9) return q;
  }
  ADD_FAILURE() << "no KKT point found by enumeration";
  return Eigen::VectorXd::Zero(n);
}

// ---- the test problems' own Jacobians --------------------------------------------------------

TEST(TestProblems, JacobiansMatchCentralDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  PlanarArm<3> arm{{0.7, 0.5, 0.3}, {0.1, -0.2}};
  const auto check = [&](auto term, int rows, int n, const char* what) {
    for (int trial = 0; trial < 200; ++trial) {
      Eigen::VectorXd q(n);
      for (int i = 0; i < n; ++i) q[i] = u(rng);
      Eigen::VectorXd r(rows);
      StackedJacobian<Eigen::Dynamic> J = StackedJacobian<Eigen::Dynamic>::Zero(rows, n);
      JacobianRef<Eigen::Dynamic> ref(J);
      term(q, r, &ref);
      const Eigen::MatrixXd numeric = conga::test::central_difference(
          [&](const Eigen::VectorXd& x) {
            Eigen::VectorXd v(rows);
            term(x, v, nullptr);
            return v;
          },
          q);
      ASSERT_TRUE(conga::test::jacobian_near(J, numeric, 1e-7, what));
    }
  };
  check(test::rosenbrock_term<Eigen::Dynamic>(), 2, 2, "rosenbrock");
  check(test::reach_term<Eigen::Dynamic, 3>(arm, {0.5, 0.5}, 1), 2, 5, "planar reach");
  check(test::redundant_reach_term<Eigen::Dynamic, 3>(arm, {0.5, 0.5}, 3), 6, 3, "redundant reach");
}

// ---- unconstrained ---------------------------------------------------------------------------

TEST(Solver, LinearLeastSquaresMatchesQR) {
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  const Eigen::MatrixXd M = Eigen::MatrixXd::NullaryExpr(20, 6, [&] { return g(rng); });
  const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(20, [&] { return g(rng); });
  const Eigen::VectorXd exact = M.householderQr().solve(b);
  const double exact_cost = 0.5 * (M * exact - b).squaredNorm();

  Problem<> problem(6);
  problem.add_residual(20, linear_term<Eigen::Dynamic>(M, b));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  const Summary s = solve(problem, q);
  EXPECT_EQ(s.status, Status::converged) << s.brief_report();
  EXPECT_LE((q - exact).norm(), 1e-10 * (1.0 + exact.norm()));
  EXPECT_NEAR(s.final_cost, exact_cost, 1e-12 * exact_cost);
  EXPECT_LE(s.iterations, 6);

  // The fixed-size variant takes the same path.
  Problem<6> fixed;
  fixed.add_residual(20, linear_term<6>(M, b));
  Vector<6> q6 = Vector<6>::Zero();
  const Summary s6 = solve(fixed, q6);
  EXPECT_EQ(s6.status, Status::converged);
  EXPECT_LE((q6 - q).norm(), 1e-13);
  EXPECT_EQ(s6.iterations, s.iterations);
}

TEST(Solver, WeightsScaleTheTerms) {
  // f = ½·4‖q − a‖² + ½·1‖q − b‖²  →  q* = (4a + b) / 5.
  const Eigen::Vector3d a(1, 2, 3), b(-1, 0, 5);
  Problem<3> problem;
  problem.add_residual(3, test::displacement_term<3>(a), 4.0);
  problem.add_residual(3, test::displacement_term<3>(b), 1.0);
  Vector<3> q = Vector<3>::Zero();
  const Summary s = solve(problem, q);
  EXPECT_EQ(s.status, Status::converged);
  EXPECT_LE((q - (4.0 * a + b) / 5.0).norm(), 1e-12);
  EXPECT_NEAR(s.final_cost, 0.5 * 4.0 * (q - a).squaredNorm() + 0.5 * (q - b).squaredNorm(), 1e-14);
}

TEST(Solver, RosenbrockFromStandardStarts) {
  for (const Eigen::Vector2d& start :
       {Eigen::Vector2d(-1.2, 1.0), Eigen::Vector2d(-1.2, -1.0), Eigen::Vector2d(2.0, 2.0),
        Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(-1.5, 2.0)}) {
    Problem<2> problem;
    problem.add_residual(2, test::rosenbrock_term<2>());
    Vector<2> q = start;
    const Summary s = solve(problem, q);
    EXPECT_EQ(s.status, Status::converged) << start.transpose() << ": " << s.brief_report();
    EXPECT_LE((q - Eigen::Vector2d(1, 1)).norm(), 1e-9) << start.transpose();
    EXPECT_LE(s.final_cost, 1e-18);
    EXPECT_LE(s.iterations, 60);
    // The merit function of an unconstrained problem is f, so the history never increases.
    ASSERT_EQ(s.cost_history.size(), static_cast<std::size_t>(s.iterations) + 1);
    for (std::size_t k = 1; k < s.cost_history.size(); ++k)
      EXPECT_LE(s.cost_history[k], s.cost_history[k - 1]);
  }
}

TEST(Solver, ExtendedRosenbrockFixedAndDynamicAgree) {
  Problem<14> fixed;
  Problem<> dynamic(14);
  Vector<14> q_fixed;
  Eigen::VectorXd q_dynamic(14);
  for (int k = 0; k < 7; ++k) {
    fixed.add_residual(2, test::rosenbrock_term<14>(2 * k));
    dynamic.add_residual(2, test::rosenbrock_term<Eigen::Dynamic>(2 * k));
    q_fixed[2 * k] = q_dynamic[2 * k] = -1.2;
    q_fixed[2 * k + 1] = q_dynamic[2 * k + 1] = 1.0;
  }
  const Summary a = solve(fixed, q_fixed);
  const Summary b = solve(dynamic, q_dynamic);
  EXPECT_EQ(a.status, Status::converged) << a.brief_report();
  EXPECT_EQ(b.status, Status::converged) << b.brief_report();
  EXPECT_LE((q_fixed - Vector<14>::Ones()).norm(), 1e-9);
  EXPECT_LE((q_fixed - q_dynamic).norm(), 1e-12);
  EXPECT_EQ(a.iterations, b.iterations);
}

TEST(Solver, RedundantZeroResidualReach) {
  // Two rows, three joints: a reachable target is met exactly.
  PlanarArm<3> arm{{0.7, 0.5, 0.3}, {0, 0}};
  Problem<3> problem;
  problem.add_residual(2, test::reach_term<3, 3>(arm, {0.4, 0.9}));
  Vector<3> q(0.1, 0.2, 0.3);
  const Summary s = solve(problem, q);
  EXPECT_EQ(s.status, Status::converged) << s.brief_report();
  EXPECT_LE(s.final_cost, 1e-24);
}

TEST(Solver, FewerRowsThanVariablesTakesTheSameStepsAsTheFullSystem) {
  // m < n without constraints: the solver solves the m × m system (I + J E Jᵀ)u = r̃ instead of
  // the n × n one (docs/math/solvers.md §3). Appending zero rows (m ≥ n: the n × n path) leaves the
  // problem and every step mathematically the same, so both runs must take the same path, also
  // with bounds that clamp (the second set of bounds holds joints at their limits).
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  for (int instance = 0; instance < 20; ++instance) {
    PlanarArm<6> arm{{0.4, 0.35, 0.3, 0.25, 0.2, 0.15}, {0, 0}};
    const Eigen::Vector2d target(0.3 + 0.4 * angle(rng), 0.5 + 0.3 * angle(rng));
    Vector<6> lower = Vector<6>::Constant(-kInf), upper = Vector<6>::Constant(kInf);
    if (instance % 2 == 1) {
      lower = Vector<6>::Constant(-0.3);
      upper = Vector<6>::Constant(0.6);
    }
    Vector<6> start;
    for (int i = 0; i < 6; ++i) start[i] = 0.3 * angle(rng);
    Problem<6> dual, full;
    dual.add_residual(2, test::reach_term<6, 6>(arm, target));
    full.add_residual(2, test::reach_term<6, 6>(arm, target));
    full.add_residual(5, [](const Vector<6>&, ValueRef r, JacobianRef<6>* J) {
      r.setZero();
      if (J != nullptr) J->setZero();
    });
    dual.set_bounds(lower, upper);
    full.set_bounds(lower, upper);
    Vector<6> q_dual = start.cwiseMax(lower).cwiseMin(upper), q_full = q_dual;
    const Summary s_dual = solve(dual, q_dual);
    const Summary s_full = solve(full, q_full);
    // The same path: the cost after each of the first iterations, the status and the final
    // cost. Near the end rounding may take one iteration more or less (where the target is out
    // of reach inside the box the last steps run along a valley of f so flat that the stop point
    // moves by up to 1e-6 rad while f agrees to 1e-11).
    EXPECT_EQ(s_dual.status, s_full.status) << instance << ": " << s_dual.brief_report();
    // With bounds, a step the projection made vanish is rejected and λ raised until the step
    // turns inwards; when that happens rounding decides, so the counts may part there.
    const int iteration_gap = std::abs(s_dual.iterations - s_full.iterations);
    EXPECT_LE(instance % 2 == 0 ? iteration_gap : 0, 1) << instance;
    const std::size_t common = std::min<std::size_t>(
        {s_dual.cost_history.size(), s_full.cost_history.size(), std::size_t{4}});
    for (std::size_t k = 0; k < common; ++k)
      EXPECT_NEAR(s_dual.cost_history[k], s_full.cost_history[k],
                  1e-11 * std::max(1.0, s_full.cost_history[k]))
          << instance << ", iteration " << k;
    // Both stop where the step-size or cost-change test ends the run; along the flat valleys
    // of the bounded, out-of-reach instances those stop points differ by up to 1e-6 rad and
    // f by up to 2e-9 relative (measured with g++ and clang), so f is compared to 1e-8.
    EXPECT_NEAR(s_dual.final_cost, s_full.final_cost, 1e-8 * std::max(1.0, s_full.final_cost))
        << instance;
    // A converged bounded run is a KKT point: no joint at a bound has a gradient pulling it into
    // the box. (Before the vanishing-step rule three of these reaches stopped "converged" with
    // such a gradient of 0.2: the Newton step pushed the joints out of the box, the projection
    // clamped them and the rest of the step was ~0. Instance 3 now ends at cost 0.135, not
    // 0.184.) The free joints' gradient is left to the stop tests' own resolution.
    for (const auto& [summary, q] : {std::pair{&s_dual, &q_dual}, std::pair{&s_full, &q_full}}) {
      if (summary->status != Status::converged) continue;
      Eigen::Matrix<double, 2, 6> J;
      const Eigen::Vector2d r = arm.end_point(*q, &J) - target;
      const Vector<6> gradient = J.transpose() * r;
      for (int i = 0; i < 6; ++i) {
        const bool at_lower = (*q)[i] <= lower[i], at_upper = (*q)[i] >= upper[i];
        EXPECT_GE(at_lower ? gradient[i] : 0.0, -1e-6) << instance << ", joint " << i;
        EXPECT_LE(at_upper ? gradient[i] : 0.0, 1e-6) << instance << ", joint " << i;
      }
    }
    if (s_full.final_cost < 1e-20) {  // a reached target: the same point, to rounding
      EXPECT_LE((q_dual - q_full).cwiseAbs().maxCoeff(), 1e-10) << instance;
    }
  }
}

TEST(Solver, MaxIterationsStopsAndReportsHistory) {
  Problem<2> problem;
  problem.add_residual(2, test::rosenbrock_term<2>());
  Options options;
  options.max_iterations = 3;
  Vector<2> q(-1.2, 1.0);
  const Summary s = solve(problem, q, options);
  EXPECT_EQ(s.status, Status::max_iterations);
  EXPECT_EQ(s.iterations, 3);
  EXPECT_EQ(s.cost_history.size(), 4u);
  EXPECT_TRUE(q.allFinite());
  EXPECT_NEAR(s.final_cost, problem.cost(q), 1e-15);
  EXPECT_EQ(s.dominant_term, "residual 0");  // the only term carries all of the cost
  EXPECT_NEAR(s.dominant_value, s.final_cost, 1e-15);
}

// ---- box limits ------------------------------------------------------------------------------

TEST(Solver, InactiveBoundsChangeNothing) {
  Problem<2> free_problem, boxed;
  free_problem.add_residual(2, test::rosenbrock_term<2>());
  boxed.add_residual(2, test::rosenbrock_term<2>());
  boxed.set_bounds(Vector<2>(-5, -5), Vector<2>(5, 5));
  Vector<2> a(-1.2, 1.0), b(-1.2, 1.0);
  const Summary sa = solve(free_problem, a);
  const Summary sb = solve(boxed, b);
  EXPECT_EQ(sb.status, Status::converged);
  EXPECT_EQ(sb.active_bounds, 0);
  EXPECT_LE((a - b).norm(), 1e-12);
  EXPECT_EQ(sa.iterations, sb.iterations);
}

TEST(Solver, ActiveBoundIsAKktPoint) {
  // Rosenbrock with x ≤ 0.5: the minimiser is (0.5, 0.25), f = ½(1 − 0.5)², and ∂f/∂x < 0 there.
  Problem<2> problem;
  problem.add_residual(2, test::rosenbrock_term<2>());
  problem.set_bounds(Vector<2>(-kInf, -kInf), Vector<2>(0.5, kInf));
  Vector<2> q(-1.2, 1.0);
  const Summary s = solve(problem, q);
  EXPECT_EQ(s.status, Status::converged) << s.brief_report();
  EXPECT_EQ(q[0], 0.5);
  EXPECT_NEAR(q[1], 0.25, 1e-10);
  EXPECT_NEAR(s.final_cost, 0.125, 1e-12);
  EXPECT_EQ(s.active_bounds, 1);
  EXPECT_LE(s.gradient_norm, 1e-10);
}

TEST(Solver, BoundedLinearLeastSquaresMatchesEnumeration) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  int with_active = 0;
  for (int instance = 0; instance < 30; ++instance) {
    const Eigen::MatrixXd M = Eigen::MatrixXd::NullaryExpr(8, 5, [&] { return g(rng); });
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(8, [&] { return 2.0 * g(rng); });
    Eigen::VectorXd lower(5), upper(5);
    for (int i = 0; i < 5; ++i) {
      const double centre = 0.5 * g(rng), half = 0.2 + std::abs(0.5 * g(rng));
      lower[i] = centre - half;
      upper[i] = centre + half;
    }
    const Eigen::VectorXd exact = bounded_ls_by_enumeration(M, b, lower, upper);
    Problem<> problem(5);
    problem.add_residual(8, linear_term<Eigen::Dynamic>(M, b));
    problem.set_bounds(lower, upper);
    Eigen::VectorXd q = 0.5 * (lower + upper);
    const Summary s = solve(problem, q);
    EXPECT_EQ(s.status, Status::converged) << instance << ": " << s.brief_report();
    EXPECT_LE((q - exact).norm(), 1e-9) << instance;
    EXPECT_LE(bounded_ls_kkt(M, b, q, lower, upper), 1e-9) << instance;
    EXPECT_TRUE(((q.array() >= lower.array()) && (q.array() <= upper.array())).all());
    with_active += s.active_bounds > 0 ? 1 : 0;
  }
  EXPECT_GE(with_active, 15);  // the instances do exercise active bounds
}

TEST(Solver, StartOutsideTheBoxIsProjected) {
  Problem<2> problem;
  problem.add_residual(2, test::displacement_term<2>(Vector<2>(0, 0)));
  problem.set_bounds(Vector<2>(-2, -2), Vector<2>(2, 2));
  Vector<2> q(10, -10);
  const Summary s = solve(problem, q);
  EXPECT_DOUBLE_EQ(s.initial_cost, 0.5 * 8.0);
  EXPECT_EQ(s.status, Status::converged);
  EXPECT_LE(q.norm(), 1e-12);
}

// ---- equality constraints ----------------------------------------------------------------------

/// min ½‖q − a‖² s.t. Bq = d: q* = a − Bᵀy*, y* = (BBᵀ)⁻¹(Ba − d) for L = f + yᵀ(Bq − d).
TEST(Solver, ConstrainedQuadraticHasTheKnownKktSolution) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  for (int instance = 0; instance < 10; ++instance) {
    const Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(2, 5, [&] { return g(rng); });
    const Eigen::VectorXd a = Eigen::VectorXd::NullaryExpr(5, [&] { return g(rng); });
    const Eigen::VectorXd d = Eigen::VectorXd::NullaryExpr(2, [&] { return g(rng); });
    const Eigen::VectorXd y = (B * B.transpose()).ldlt().solve(B * a - d);
    const Eigen::VectorXd exact = a - B.transpose() * y;

    Problem<> problem(5);
    problem.add_residual(5, test::displacement_term<Eigen::Dynamic>(a));
    problem.add_constraint(2, linear_term<Eigen::Dynamic>(B, d));
    Solver<> solver;
    Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
    const Summary s = solver.solve(problem, q);
    EXPECT_EQ(s.status, Status::converged) << s.brief_report();
    EXPECT_LE(s.constraint_violation, 1e-10);
    EXPECT_LE((q - exact).norm(), 1e-9) << instance;
    EXPECT_LE((solver.multipliers() - y).norm(), 1e-7 * (1.0 + y.norm())) << instance;
  }
}

TEST(Solver, RankDeficientConstraintsGiveTheSameSolution) {
  // Rows [B; 2·B.row(0); B.row(0) + B.row(1)]: four rows of rank 2.
  std::mt19937 rng(6);
  std::normal_distribution<double> g;
  const Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(2, 5, [&] { return g(rng); });
  const Eigen::VectorXd a = Eigen::VectorXd::NullaryExpr(5, [&] { return g(rng); });
  const Eigen::VectorXd d = Eigen::VectorXd::NullaryExpr(2, [&] { return g(rng); });
  Eigen::MatrixXd B4(4, 5);
  B4 << B, 2.0 * B.row(0), B.row(0) + B.row(1);
  Eigen::VectorXd d4(4);
  d4 << d, 2.0 * d[0], d[0] + d[1];
  const Eigen::VectorXd exact = a - B.transpose() * (B * B.transpose()).ldlt().solve(B * a - d);

  Problem<> problem(5);
  problem.add_residual(5, test::displacement_term<Eigen::Dynamic>(a));
  problem.add_constraint(4, linear_term<Eigen::Dynamic>(B4, d4));
  Solver<> solver;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
  const Summary s = solver.solve(problem, q);
  EXPECT_EQ(s.status, Status::converged) << s.brief_report();
  EXPECT_LE(s.constraint_violation, 1e-10);
  EXPECT_LE((q - exact).norm(), 1e-9);
  // The multipliers are the minimum-norm ones: orthogonal to the null space of B4ᵀ.
  const Eigen::MatrixXd null_left = B4.transpose().fullPivLu().kernel();
  EXPECT_LE((null_left.transpose() * solver.multipliers()).norm(), 1e-6);
}

/// The SQP mode's first step from y = 0 solves the stabilised KKT system
///     [JᵀJ + λD  Aᵀ; A  −I/ρ′] (s, w) = −(Jᵀr, c/(1 + λ)),   ρ′ = (1 + λ)ρ₀,
/// (docs/math/solvers.md §4b), here with λ = 10⁻¹⁵, checked against a dense LU solve of that
/// (n + m)² system — also for a rank-deficient A, for which the system stays nonsingular.
TEST(Solver, SqpStepSolvesTheStabilisedKktSystem) {
  std::mt19937 rng(21);
  std::normal_distribution<double> g;
  for (const bool deficient : {false, true}) {
    const Eigen::MatrixXd M = Eigen::MatrixXd::NullaryExpr(7, 5, [&] { return g(rng); });
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(7, [&] { return g(rng); });
    const Eigen::MatrixXd B = Eigen::MatrixXd::NullaryExpr(2, 5, [&] { return g(rng); });
    const Eigen::VectorXd d = Eigen::VectorXd::NullaryExpr(2, [&] { return g(rng); });
    const int m = deficient ? 4 : 2;
    Eigen::MatrixXd A(m, 5);
    Eigen::VectorXd e(m);
    if (deficient) {
      A << B, 2.0 * B.row(0), B.row(0) + B.row(1);
      e << d, 2.0 * d[0], d[0] + d[1];
    } else {
      A = B;
      e = d;
    }
    Problem<> problem(5);
    problem.add_residual(7, linear_term<Eigen::Dynamic>(M, b));
    problem.add_constraint(m, linear_term<Eigen::Dynamic>(A, e));
    Options options;
    options.max_iterations = 1;
    options.initial_damping = options.min_damping;
    ASSERT_EQ(options.constraint_method, ConstraintMethod::sqp);  // the default
    const Eigen::VectorXd q0 = Eigen::VectorXd::NullaryExpr(5, [&] { return g(rng); });
    Eigen::VectorXd q = q0;
    const Summary s = Solver<>(options).solve(problem, q);
    ASSERT_EQ(s.accepted_steps, 1) << s.brief_report();

    const Eigen::MatrixXd JtJ = M.transpose() * M;
    const double lambda = options.initial_damping;
    const double rho = 10.0 * JtJ.diagonal().maxCoeff() / (A.transpose() * A).diagonal().maxCoeff();
    Eigen::VectorXd D = JtJ.diagonal();
    D = D.cwiseMax(options.min_relative_diagonal * D.maxCoeff());
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(5 + m, 5 + m);
    K.topLeftCorner(5, 5) = JtJ;
    K.topLeftCorner(5, 5).diagonal() += lambda * D;
    K.topRightCorner(5, m) = A.transpose();
    K.bottomLeftCorner(m, 5) = A;
    K.bottomRightCorner(m, m) = -Eigen::MatrixXd::Identity(m, m) / ((1.0 + lambda) * rho);
    Eigen::VectorXd rhs(5 + m);
    rhs << -M.transpose() * (M * q0 - b), -(A * q0 - e) / (1.0 + lambda);
    const Eigen::VectorXd kkt = K.fullPivLu().solve(rhs);
    EXPECT_LE((K * kkt - rhs).norm(), 1e-12 * (1.0 + rhs.norm()));
    EXPECT_LE((q - q0 - kkt.head(5)).norm(), 1e-10 * (1.0 + kkt.head(5).norm())) << deficient;
  }
}

/// Both constraint methods reach the same KKT points. (SQP is not always the faster one: it took
/// 24 iterations against 16 on one of these.)
TEST(Solver, NegativeCurvatureProbeLeavesASymmetricSaddle) {
  // min ½‖q‖² s.t. y + 4x² − 1 + 2y² = 0 from q = 0: symmetric in x, so every step of the
  // iteration keeps x = 0 exactly, where the constraint's point (0, 0.5) is a saddle (the cost
  // along the constraint curves down in x) and (0, −1) a farther KKT point. The minima are
  // x = ±√(5/32), y = 1/4 (multiplier −1/8), cost 7/64. The secant sees the Lagrangian curve
  // downwards along a step, the solver probes the Hessian of φ once (2 evaluations) and steps
  // along its negative-curvature direction (docs/math/solvers.md §4); before the probe the
  // solve ended at (0, −1), cost ½, in 7 iterations.
  for (const ConstraintMethod method :
       {ConstraintMethod::sqp, ConstraintMethod::augmented_lagrangian}) {
    SCOPED_TRACE(method == ConstraintMethod::sqp ? "sqp" : "augmented Lagrangian");
    Problem<2> problem;
    problem.add_residual(2, [](const Vector<2>& q, ValueRef r, JacobianRef<2>* J) {
      r = q;
      if (J != nullptr) J->setIdentity();
      return true;
    });
    problem.add_constraint(1, [](const Vector<2>& q, ValueRef c, JacobianRef<2>* J) {
      c[0] = q[1] + 4.0 * q[0] * q[0] - 1.0 + 2.0 * q[1] * q[1];
      if (J != nullptr) *J << 8.0 * q[0], 1.0 + 4.0 * q[1];
      return true;
    });
    Options options;
    options.constraint_method = method;
    Vector<2> q = Vector<2>::Zero();
    const Summary s = solve(problem, q, options);
    EXPECT_EQ(s.status, Status::converged) << s.brief_report();
    EXPECT_NEAR(std::abs(q[0]), std::sqrt(5.0 / 32.0), 1e-9) << s.brief_report();
    EXPECT_NEAR(q[1], 0.25, 1e-9) << s.brief_report();
    EXPECT_NEAR(s.final_cost, 7.0 / 64.0, 1e-10) << s.brief_report();  // ‖c‖ ≤ 1e-10
    EXPECT_GE(s.evaluations, s.iterations + 2) << s.brief_report();    // the probe's two
  }
}

TEST(Solver, SqpAndAugmentedLagrangianAgree) {
  PlanarArm<3> arm{{0.7, 0.5, 0.3}, {0, 0}};
  const Vector<3> q0(0.3, 0.6, -0.4);
  for (const Eigen::Vector2d& target :
       {Eigen::Vector2d(0.9, 0.6), Eigen::Vector2d(-0.4, 0.9), Eigen::Vector2d(0.2, -1.1)}) {
    Problem<3> problem;
    problem.add_residual(3, test::displacement_term<3>(q0));
    problem.add_constraint(16, test::redundant_reach_term<3, 3>(arm, target, 8));  // rank 2
    Options sqp, al;
    al.constraint_method = ConstraintMethod::augmented_lagrangian;
    Vector<3> a = q0, b = q0;
    const Summary sa = solve(problem, a, sqp);
    const Summary sb = solve(problem, b, al);
    EXPECT_EQ(sa.status, Status::converged) << sa.brief_report();
    EXPECT_EQ(sb.status, Status::converged) << sb.brief_report();
    EXPECT_LE((a - b).norm(), 1e-8) << target.transpose();
    EXPECT_LE(sa.gradient_norm, 1e-8) << sa.brief_report();
    EXPECT_LE(sa.iterations, 40) << sa.brief_report();
    EXPECT_LE(sb.iterations, 40) << sb.brief_report();
  }
}

TEST(Solver, ProjectionOntoTheUnitSphere) {
  // min ½‖q − a‖² s.t. ‖q‖² − 1 = 0  →  q* = a/‖a‖.
  const Eigen::Vector3d a(0.3, -2.0, 1.1);
  Problem<3> problem;
  problem.add_residual(3, test::displacement_term<3>(a));
  problem.add_constraint(1, [](const Vector<3>& q, ValueRef c, JacobianRef<3>* J) {
    c[0] = q.squaredNorm() - 1.0;
    if (J != nullptr) *J = 2.0 * q.transpose();
  });
  Vector<3> q(1.0, 0.0, 0.0);
  const Summary s = solve(problem, q);
  EXPECT_EQ(s.status, Status::converged) << s.brief_report();
  EXPECT_LE((q - a.normalized()).norm(), 1e-9);
  EXPECT_LE(s.constraint_violation, 1e-10);
}

TEST(Solver, HockSchittkowski6) {
  // min (1 − x₁)² s.t. 10(x₂ − x₁²) = 0 from (−1.2, 1): solution (1, 1), f = 0.
  Problem<2> problem;
  problem.add_residual(
      1,
      [](const Vector<2>& x, ValueRef r, JacobianRef<2>* J) {
        r[0] = 1.0 - x[0];
        if (J != nullptr) (*J)(0, 0) = -1.0;
      },
      2.0);
  problem.add_constraint(1, [](const Vector<2>& x, ValueRef c, JacobianRef<2>* J) {
    c[0] = 10.0 * (x[1] - x[0] * x[0]);
    if (J != nullptr) {
      (*J)(0, 0) = -20.0 * x[0];
      (*J)(0, 1) = 10.0;
    }
  });
  Vector<2> x(-1.2, 1.0);
  const Summary s = solve(problem, x);
  EXPECT_EQ(s.status, Status::converged) << s.brief_report();
  EXPECT_LE((x - Eigen::Vector2d(1, 1)).norm(), 1e-8);
  EXPECT_LE(s.constraint_violation, 1e-10);
}

TEST(Solver, ConstraintWithActiveBound) {
  // min ½‖q‖² s.t. q₀ + q₁ = 1, q₀ ≤ 0.2  →  (0.2, 0.8) (unbounded it would be (0.5, 0.5)).
  Problem<2> problem;
  problem.add_residual(2, test::displacement_term<2>(Vector<2>::Zero()));
  problem.add_constraint(1, [](const Vector<2>& q, ValueRef c, JacobianRef<2>* J) {
    c[0] = q[0] + q[1] - 1.0;
    if (J != nullptr) J->setOnes();
  });
  problem.set_upper_bound(0, 0.2);
  Vector<2> q(0.0, 0.0);
  const Summary s = solve(problem, q);
  EXPECT_EQ(s.status, Status::converged) << s.brief_report();
  EXPECT_EQ(q[0], 0.2);
  EXPECT_NEAR(q[1], 0.8, 1e-10);
  EXPECT_EQ(s.active_bounds, 1);
}

/// Minimal joint change subject to reaching (the eq. 23 pattern): at the solution c = 0 and
/// q − q0 ∈ range(Aᵀ), i.e. its component along the constraint surface vanishes.
TEST(Solver, MinimalJointChangeReachIsTightAndKkt) {
  PlanarArm<3> arm{{0.7, 0.5, 0.3}, {0, 0}};
  const Vector<3> q0(0.3, 0.6, -0.4);
  for (const Eigen::Vector2d& target :
       {Eigen::Vector2d(0.9, 0.6), Eigen::Vector2d(-0.4, 0.9), Eigen::Vector2d(0.2, -1.1)}) {
    Problem<3> problem;
    problem.add_residual(3, test::displacement_term<3>(q0));
    problem.add_constraint(2, test::reach_term<3, 3>(arm, target));
    Vector<3> q = q0;
    const Summary s = solve(problem, q);
    EXPECT_EQ(s.status, Status::converged) << target.transpose() << ": " << s.brief_report();
    EXPECT_LE(s.constraint_violation, 1e-10);
    Eigen::Matrix<double, 2, 3> A;
    arm.end_point(q, &A);
    const Eigen::Vector3d tangent = A.fullPivLu().kernel().col(0).normalized();
    EXPECT_LE(std::abs(tangent.dot(q - q0)), 1e-8) << target.transpose();
    EXPECT_LE(s.iterations, 40);
    // SQP (the default) converges only at a KKT point: before the cost-change stop asked for
    // the Lagrangian gradient, the second target ended "converged" with ‖∇L‖ = 5·10⁻⁹.
    EXPECT_LE(s.gradient_norm, Options{}.gradient_tolerance) << s.brief_report();
  }
}

/// The reach_point constraint in miniature: c = (x₁ − t)·|x₂ − t| vanishes when arm 1 reaches t
/// (or arm 2 does), and near arm 1's solution ∂c/∂q₂ = O(‖c‖), the degeneracy of
/// (X_t ∧ X1 ∧ X2)/d (docs/math/solvers.md §4). With min ½‖q − q₀‖², arm 2's joints are the
/// Lagrangian gradient's own components there, so arm 2 stays exactly where it was at the
/// solution, and its motion measures how far from it the solve stopped. Before the SQP mode's
/// cost-change and step-size stops asked for the least-squares Lagrangian gradient (≤
/// gradient_tolerance), they counted as converged whenever λ ≤ 1: (0.6, −1.1) and (0.3, 0.2)
/// stopped one step early (arm 2 moved 7·10⁻⁹ and 3.5·10⁻¹⁰ rad, ‖∇L‖ 7·10⁻⁹ and 3·10⁻¹⁰), and
/// (0.9, −0.2) ended "converged" on a vanishing step with ‖∇L‖ = 0.22, no solution at all.
TEST(Solver, SqpConvergesOnlyAtAKktPointOnADegenerateConstraint) {
  const PlanarArm<3> arm1{{0.7, 0.5, 0.3}, {0.0, -0.5}};
  const PlanarArm<3> arm2{{0.7, 0.5, 0.3}, {0.0, 0.5}};
  Vector<6> q0;
  q0 << 0.3, 0.6, -0.4, -0.3, -0.6, 0.4;
  struct Case {
    Eigen::Vector2d target;
    bool solved;  // whether the solve finds a solution from q0 (the first two: it does not)
  };
  for (const Case& task : {Case{{0.9, -0.2}, false}, Case{{1.0, -0.6}, false},
                           Case{{0.6, -1.1}, true}, Case{{0.3, 0.2}, true}}) {
    const Eigen::Vector2d t = task.target;
    Problem<6> problem;
    problem.add_residual(6, test::displacement_term<6>(q0));
    problem.add_constraint(2, [&arm1, &arm2, t](const Vector<6>& q, ValueRef c, JacobianRef<6>* J) {
      Eigen::Matrix<double, 2, 3> J1, J2;
      const Eigen::Vector2d e1 = arm1.end_point(q.head<3>(), &J1) - t;
      const Eigen::Vector2d e2 = arm2.end_point(q.tail<3>(), &J2) - t;
      const double d2 = e2.norm();
      c = e1 * d2;
      if (J != nullptr) {
        J->leftCols<3>() = d2 * J1;
        J->rightCols<3>() = e1 * (e2.transpose() * J2) / d2;
      }
    });
    SCOPED_TRACE(testing::Message() << "target " << t.transpose());
    Vector<6> q = q0;
    const Summary s = solve(problem, q);
    if (s.status == Status::converged) {
      EXPECT_LE(s.gradient_norm, Options{}.gradient_tolerance) << s.brief_report();
      EXPECT_LE(s.constraint_violation, Options{}.constraint_tolerance) << s.brief_report();
    }
    if (task.solved) {
      EXPECT_EQ(s.status, Status::converged) << s.brief_report();
      EXPECT_LE((q - q0).tail<3>().lpNorm<Eigen::Infinity>(), 1e-10) << s.brief_report();
    }
  }
}

TEST(Solver, RedundantMultivectorLikeConstraintMatchesTheIndependentOne) {
  PlanarArm<3> arm{{0.7, 0.5, 0.3}, {0, 0}};
  const Vector<3> q0(0.3, 0.6, -0.4);
  const Eigen::Vector2d target(0.9, 0.6);
  Problem<3> plain, redundant;
  plain.add_residual(3, test::displacement_term<3>(q0));
  plain.add_constraint(2, test::reach_term<3, 3>(arm, target));
  redundant.add_residual(3, test::displacement_term<3>(q0));
  redundant.add_constraint(16, test::redundant_reach_term<3, 3>(arm, target, 8));  // rank 2 of 16
  Vector<3> a = q0, b = q0;
  const Summary sa = solve(plain, a);
  const Summary sb = solve(redundant, b);
  EXPECT_EQ(sa.status, Status::converged);
  EXPECT_EQ(sb.status, Status::converged) << sb.brief_report();
  EXPECT_LE(sb.constraint_violation, 1e-10);
  EXPECT_LE((a - b).norm(), 1e-8);
}

TEST(Solver, UnconstrainedArmStaysPut) {
  // Two 3-joint arms, both in the displacement objective, only arm 1 in the constraint: arm 2
  // has no reason to move and must not (the paper's reach_point claim in miniature).
  PlanarArm<3> arm{{0.7, 0.5, 0.3}, {0, 0}};
  Vector<6> q0;
  q0 << 0.3, 0.6, -0.4, -0.2, 0.5, 0.1;
  Problem<6> problem;
  problem.add_residual(6, test::displacement_term<6>(q0));
  problem.add_constraint(2, test::reach_term<6, 3>(arm, {0.9, 0.6}, 0));
  Vector<6> q = q0;
  const Summary s = solve(problem, q);
  EXPECT_EQ(s.status, Status::converged) << s.brief_report();
  EXPECT_GE((q - q0).head<3>().norm(), 0.1);
  EXPECT_LE((q - q0).tail<3>().norm(), 1e-12);
}

/// The planar analogue of reach_circle (eq. 23): two 4-link arms keep the vector between their
/// end points while both end points move onto a circle. The pair fits on the circle rigidly, so
/// the minimum is 0 and the multipliers there are 0, while the first steps, far from the circle,
/// see large constraint forces. A BFGS curvature estimate that kept those forces' curvature made
/// the steps along the circle tiny: before S was scaled down with ‖ŷ‖, three of these five cases
/// ended at max_iterations (300).
TEST(Solver, ZeroMultiplierSolutionAfterLargeEarlyForces) {
  const PlanarArm<4> arm1{{0.4, 0.35, 0.3, 0.2}, {0.0, -0.5}};
  const PlanarArm<4> arm2{{0.4, 0.35, 0.3, 0.2}, {0.0, 0.5}};
  Vector<8> q0;
  q0 << 0.9, -0.6, -0.5, -0.3, -0.9, 0.6, 0.5, 0.3;
  const auto none = static_cast<Eigen::Matrix<double, 2, 4>*>(nullptr);
  const Eigen::Vector2d d0 =
      arm2.end_point(q0.tail<4>(), none) - arm1.end_point(q0.head<4>(), none);
  struct Case {
    double radius, center_x;
  };
  for (const Case& circle :
       {Case{0.55, 0.6}, Case{0.55, 0.9}, Case{0.6, 0.6}, Case{0.8, 0.6}, Case{0.8, 0.9}}) {
    const Eigen::Vector2d c(circle.center_x, 0.0);
    const double R = circle.radius;
    Problem<8> problem;
    problem.add_residual(2, [&](const Vector<8>& q, ValueRef r, JacobianRef<8>* J) {
      Eigen::Matrix<double, 2, 4> J1, J2;
      r = arm2.end_point(q.tail<4>(), &J2) - arm1.end_point(q.head<4>(), &J1) - d0;
      if (J != nullptr) {
        J->leftCols<4>() = -J1;
        J->rightCols<4>() = J2;
      }
    });
    problem.add_constraint(2, [&](const Vector<8>& q, ValueRef value, JacobianRef<8>* J) {
      Eigen::Matrix<double, 2, 4> J1, J2;
      const Eigen::Vector2d x1 = arm1.end_point(q.head<4>(), &J1) - c;
      const Eigen::Vector2d x2 = arm2.end_point(q.tail<4>(), &J2) - c;
      value[0] = x1.squaredNorm() - R * R;
      value[1] = x2.squaredNorm() - R * R;
      if (J != nullptr) {
        J->setZero();
        J->block<1, 4>(0, 0) = 2.0 * x1.transpose() * J1;
        J->block<1, 4>(1, 4) = 2.0 * x2.transpose() * J2;
      }
    });
    SCOPED_TRACE(testing::Message() << "radius " << R << ", centre x " << circle.center_x);
    Options options;
    options.max_iterations = 300;
    options.constraint_method = ConstraintMethod::augmented_lagrangian;
    Vector<8> q = q0;
    const Summary s = solve(problem, q, options);
    EXPECT_EQ(s.status, Status::converged) << s.brief_report();
    EXPECT_LE(s.final_cost, 1e-20);
    EXPECT_LE(s.constraint_violation, 1e-10);
    EXPECT_LE(s.iterations, 100);
    // The SQP mode converges on every case too, to a KKT point; on (0.8, 0.6) that point is a
    // local minimum of cost 0.104 instead of the rigid fit (docs/math/solvers.md §4).
    options.constraint_method = ConstraintMethod::sqp;
    Vector<8> p = q0;
    const Summary t = solve(problem, p, options);
    EXPECT_EQ(t.status, Status::converged) << t.brief_report();
    EXPECT_LE(t.constraint_violation, 1e-10);
    EXPECT_LE(t.gradient_norm, 1e-8) << t.brief_report();
    EXPECT_LE(t.iterations, 100);
    if (!(R == 0.8 && circle.center_x == 0.6)) {
      EXPECT_LE(t.final_cost, 1e-20) << t.brief_report();
    }
  }
}

TEST(Solver, UnreachableTargetIsInfeasibleWithBestEffort) {
  // Links 1 + 1 cannot reach (3, 0): the best effort stretches the arm towards it.
  PlanarArm<2> arm{{1.0, 1.0}, {0, 0}};
  Problem<2> problem;
  problem.add_residual(2, test::displacement_term<2>(Vector<2>(0.4, 0.8)));
  problem.add_constraint(2, test::reach_term<2, 2>(arm, {3.0, 0.0}));
  for (const auto method : {ConstraintMethod::sqp, ConstraintMethod::augmented_lagrangian}) {
    Options options;
    options.constraint_method = method;
    Vector<2> q(0.4, 0.8);
    const Summary s = solve(problem, q, options);
    EXPECT_EQ(s.status, Status::infeasible) << s.brief_report();
    EXPECT_EQ(s.dominant_term, "constraint 0");  // unnamed: by its index (issue 15)
    EXPECT_GE(s.dominant_value, 1.0 - 1e-9);
    EXPECT_NE(s.brief_report().find("dominated by 'constraint 0'"), std::string::npos);
    ASSERT_TRUE(q.allFinite());
    EXPECT_TRUE(std::isfinite(s.final_cost));
    EXPECT_GE(s.constraint_violation, 1.0 - 1e-9);
    const Eigen::Vector2d p = arm.end_point(q, static_cast<Eigen::Matrix2d*>(nullptr));
    EXPECT_LE((p - Eigen::Vector2d(2.0, 0.0)).norm(), 1e-3) << p.transpose();
  }
}

TEST(Solver, ContradictoryConstraintsAreInfeasible) {
  // q₀ = 1 and q₀ = 2 at once: the best effort is the least-squares compromise q₀ = 1.5.
  Problem<2> problem;
  problem.add_residual(2, test::displacement_term<2>(Vector<2>(0.0, 0.3)));
  problem.add_constraint(2, [](const Vector<2>& q, ValueRef c, JacobianRef<2>* J) {
    c[0] = q[0] - 1.0;
    c[1] = q[0] - 2.0;
    if (J != nullptr) J->col(0).setOnes();
  });
  for (const auto method : {ConstraintMethod::sqp, ConstraintMethod::augmented_lagrangian}) {
    Options options;
    options.constraint_method = method;
    Vector<2> q(0.0, 0.3);
    const Summary s = solve(problem, q, options);
    EXPECT_EQ(s.status, Status::infeasible) << s.brief_report();
    EXPECT_NEAR(q[0], 1.5, 1e-3);
    EXPECT_TRUE(std::isfinite(s.final_cost));
  }
}

// ---- non-finite terms ---------------------------------------------------------------------------

TEST(Solver, NanAtTheStartIsANumericalFailure) {
  Problem<2> problem;
  problem.add_residual(2, [](const Vector<2>&, ValueRef r, JacobianRef<2>* J) {
    r.setConstant(kNaN);
    if (J != nullptr) J->setZero();
  });
  Vector<2> q(0.5, 0.5);
  const Summary s = solve(problem, q);
  EXPECT_EQ(s.status, Status::numerical_failure);
  EXPECT_EQ(q, Vector<2>(0.5, 0.5));
  EXPECT_EQ(s.evaluations, 1);
}

TEST(Solver, NanJacobianAtTheStartIsANumericalFailure) {
  Problem<2> problem;
  problem.add_residual(2, [](const Vector<2>& q, ValueRef r, JacobianRef<2>* J) {
    r = q;
    if (J != nullptr) J->setConstant(kNaN);
  });
  Vector<2> q(0.5, 0.5);
  EXPECT_EQ(solve(problem, q).status, Status::numerical_failure);
}

TEST(Solver, NanEverywhereButTheStartReturnsTheStart) {
  const Vector<2> start(-1.2, 1.0);
  Problem<2> problem;
  problem.add_residual(2, [start](const Vector<2>& q, ValueRef r, JacobianRef<2>* J) {
    test::rosenbrock_term<2>()(q, r, J);
    if (q != start) r[0] = kNaN;
  });
  Vector<2> q = start;
  const Summary s = solve(problem, q);
  EXPECT_EQ(s.status, Status::numerical_failure) << s.brief_report();
  EXPECT_EQ(q, start);
  EXPECT_GE(s.iterations, 1);
  EXPECT_TRUE(std::isfinite(s.final_cost));
}

TEST(Solver, RefusingTermIsLikeNan) {
  Problem<2> problem;
  problem.add_residual(2, [](const Vector<2>& q, ValueRef r, JacobianRef<2>* J) {
    test::rosenbrock_term<2>()(q, r, J);
    return q[0] < -1.0;  // refuses everywhere right of x = −1
  });
  Vector<2> q(-1.2, 1.0);
  const Summary s = solve(problem, q);
  EXPECT_TRUE(s.status == Status::numerical_failure || s.status == Status::stalled ||
              s.status == Status::converged)
      << s.brief_report();
  EXPECT_TRUE(q.allFinite());
  EXPECT_LT(q[0], -1.0);
}

TEST(Solver, StepSizeStopAtTheEdgeOfATermsDomainIsNotConvergence) {
  // Regression (issue 17): r = q − 2 cannot be evaluated beyond q = 1.5, so the iterate creeps
  // up to the edge with ever larger damping until the step vanishes, where |∇f| = 0.5. That was
  // reported as `converged (step size)`; it is no KKT point.
  Problem<1> problem;
  problem.add_residual(1, [](const Vector<1>& q, ValueRef r, JacobianRef<1>* J) {
    r[0] = q[0] - 2.0;
    if (J != nullptr) (*J)(0, 0) = 1.0;
    return q[0] <= 1.5;
  });
  Vector<1> q(0.0);
  const Summary s = solve(problem, q);
  EXPECT_NE(s.status, Status::converged) << s.brief_report();
  EXPECT_EQ(s.status, Status::stalled) << s.brief_report();
  EXPECT_LE(q[0], 1.5);
  EXPECT_GT(q[0], 1.49);
  EXPECT_NEAR(s.gradient_norm, 2.0 - q[0], 1e-12);
}

TEST(Solver, HugeIterationLimitReservesABoundedHistory) {
  // Regression (issue 17): max_iterations = INT_MAX reserved 2 × 16 GB of history.
  Problem<3> problem;
  problem.add_residual(3, [](const Vector<3>& q, ValueRef r, JacobianRef<3>* J) {
    r = q - Vector<3>(1.0, 2.0, 3.0);
    if (J != nullptr) J->setIdentity();
  });
  problem.add_constraint(1, [](const Vector<3>& q, ValueRef c, JacobianRef<3>* A) {
    c[0] = q.sum() - 1.0;
    if (A != nullptr) A->setOnes();
  });
  Options options;
  options.max_iterations = std::numeric_limits<int>::max();
  Vector<3> q = Vector<3>::Zero();
  const Summary s = solve(problem, q, options);
  EXPECT_EQ(s.status, Status::converged) << s.brief_report();
  EXPECT_LE(s.cost_history.capacity(), static_cast<std::size_t>(Summary::kMaxHistory));
  EXPECT_LE(s.constraint_history.capacity(), static_cast<std::size_t>(Summary::kMaxHistory));
  EXPECT_EQ(s.cost_history.size(), static_cast<std::size_t>(s.iterations) + 1);
}

TEST(Solver, NanRegionOnThePathIsStepped) {
  // The residual is NaN for x < −1.25; the start is beside it and the minimum far from it.
  Problem<2> problem;
  problem.add_residual(2, [](const Vector<2>& q, ValueRef r, JacobianRef<2>* J) {
    test::rosenbrock_term<2>()(q, r, J);
    if (q[0] < -1.25) r[1] = kNaN;
  });
  Vector<2> q(-1.2, 1.0);
  const Summary s = solve(problem, q);
  EXPECT_EQ(s.status, Status::converged) << s.brief_report();
  EXPECT_LE((q - Eigen::Vector2d(1, 1)).norm(), 1e-8);
}

TEST(Solver, NanConstraintDuringIterations) {
  Problem<2> problem;
  problem.add_residual(2, test::displacement_term<2>(Vector<2>(0, 0)));
  problem.add_constraint(1, [](const Vector<2>& q, ValueRef c, JacobianRef<2>* J) {
    c[0] = q[0] + q[1] - 1.0;
    if (J != nullptr) J->setOnes();
    if (q[0] > 0.1) c[0] = kNaN;  // the solution (0.5, 0.5) lies in the NaN region
  });
  Vector<2> q(0.0, 0.0);
  const Summary s = solve(problem, q);
  EXPECT_NE(s.status, Status::converged);
  EXPECT_TRUE(q.allFinite());
  EXPECT_LE(q[0], 0.1);
  EXPECT_TRUE(std::isfinite(s.final_cost));
}

// ---- bad input --------------------------------------------------------------------------------

TEST(Solver, BadInputIsReportedWithoutEvaluating) {
  int calls = 0;
  const auto counted = [&calls](const Eigen::VectorXd& q, ValueRef r,
                                JacobianRef<Eigen::Dynamic>* J) {
    ++calls;
    r = q;
    if (J != nullptr) J->setIdentity();
  };
  const auto expect_bad = [&](Problem<>& problem, Eigen::VectorXd q, const Options& options,
                              const char* what) {
    calls = 0;
    const Eigen::VectorXd before = q;
    const Summary s = solve(problem, q, options);
    EXPECT_EQ(s.status, Status::bad_input) << what;
    EXPECT_FALSE(s.message.empty()) << what;
    EXPECT_EQ(calls, 0) << what;
    EXPECT_EQ(s.evaluations, 0) << what;
    EXPECT_TRUE(before.size() == q.size() &&
                (before.array() == q.array() || before.array().isNaN()).all())
        << what;
    EXPECT_NE(s.brief_report().find("bad_input"), std::string::npos);
  };
  Problem<> problem(3);
  problem.add_residual(3, counted);
  const Options ok;
  expect_bad(problem, Eigen::VectorXd::Zero(2), ok, "start of the wrong size");
  expect_bad(problem, Eigen::Vector3d(0, kNaN, 0), ok, "NaN start");
  expect_bad(problem, Eigen::Vector3d(0, kInf, 0), ok, "infinite start");
  Options bad_options;
  bad_options.initial_damping = -1.0;
  expect_bad(problem, Eigen::VectorXd::Zero(3), bad_options, "invalid options");

  Problem<> crossed(3);
  crossed.add_residual(3, counted);
  crossed.set_bounds(Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 0, 1));
  expect_bad(crossed, Eigen::VectorXd::Zero(3), ok, "lower > upper");

  Problem<> nan_bound(3);
  nan_bound.add_residual(3, counted);
  nan_bound.set_lower_bound(1, kNaN);
  expect_bad(nan_bound, Eigen::VectorXd::Zero(3), ok, "NaN bound");

  Problem<> wrong_bounds(3);
  wrong_bounds.add_residual(3, counted);
  wrong_bounds.set_bounds(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2));
  expect_bad(wrong_bounds, Eigen::VectorXd::Zero(3), ok, "bounds of the wrong size");

  Problem<> empty(3);
  expect_bad(empty, Eigen::VectorXd::Zero(3), ok, "no terms");
}

TEST(Solver, OneSolverServesProblemsOfDifferentShapes) {
  Solver<> solver;
  Problem<> small(2), large(14);
  small.add_residual(2, test::rosenbrock_term<Eigen::Dynamic>());
  for (int k = 0; k < 7; ++k) large.add_residual(2, test::rosenbrock_term<Eigen::Dynamic>(2 * k));
  Eigen::VectorXd a = Eigen::Vector2d(-1.2, 1.0), b = Eigen::VectorXd::Constant(14, 0.5);
  Summary summary;
  solver.solve(small, a, summary);
  EXPECT_EQ(summary.status, Status::converged);
  solver.solve(large, b, summary);
  EXPECT_EQ(summary.status, Status::converged);
  EXPECT_LE((b - Eigen::VectorXd::Ones(14)).norm(), 1e-9);
  a = Eigen::Vector2d(2.0, 2.0);
  solver.solve(small, a, summary);
  EXPECT_EQ(summary.status, Status::converged);
  EXPECT_LE((a - Eigen::Vector2d(1, 1)).norm(), 1e-9);
}

}  // namespace solver_test
}  // namespace conga::optim
