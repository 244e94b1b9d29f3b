// Time to solve synthetic 14-variable problems, ours beside Ceres in the same run:
//  - Rosenbrock14: the extended Rosenbrock function (7 pairs) from (−1.2, 1, …): pure solver cost.
//  - DualPlanarReach: two planar 7-joint arms in one 14-vector reaching a point each (4 rows,
//    redundant, zero residual) — the shape of the dual-arm IK problems, with cheap kinematics.
//  - DualPlanarMinChange: minimal joint change subject to both reaching constraints (eq. 23
//    pattern; Ceres through its augmented-Lagrangian outer loop).
// Each iteration solves from the same start with a warm solver (workspace and Summary reused,
// the allocation-free path). "CeresAdapter" is solve_with_ceres as a user calls it (builds the
// ceres::Problem each time); "CeresSolveOnly" reuses one ceres::Problem and times ceres::Solve.
// Counters: iterations and final cost of the last solve.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include "conga/optim/solver.hpp"
#if defined(CONGA_HAVE_CERES_BACKEND)
#include "conga/optim/ceres.hpp"
#endif

namespace {

using namespace conga::optim;
using Q = Vector<14>;

/// Planar arm of 7 revolute joints: end point and its 2×7 Jacobian.
struct PlanarArm7 {
  std::array<double, 7> lengths{0.30, 0.25, 0.20, 0.15, 0.12, 0.10, 0.08};
  Eigen::Vector2d base = Eigen::Vector2d::Zero();
  template <class Segment>
  Eigen::Vector2d end_point(const Segment& theta, Eigen::Matrix<double, 2, 7>* J) const {
    std::array<Eigen::Vector2d, 7> link;
    Eigen::Vector2d p = base;
    double phi = 0.0;
    for (std::size_t i = 0; i < 7; ++i) {
      phi += theta[static_cast<Eigen::Index>(i)];
      link[i] = lengths[i] * Eigen::Vector2d(std::cos(phi), std::sin(phi));
      p += link[i];
    }
    if (J != nullptr) {
      Eigen::Vector2d tail = Eigen::Vector2d::Zero();
      for (int j = 6; j >= 0; --j) {
        tail += link[static_cast<std::size_t>(j)];
        J->col(j) << -tail.y(), tail.x();
      }
    }
    return p;
  }
};

auto reach(const PlanarArm7& arm, const Eigen::Vector2d& target, int offset) {
  return [arm, target, offset](const Q& q, ValueRef r, JacobianRef<14>* J) {
    Eigen::Matrix<double, 2, 7> Jp;
    r = arm.end_point(q.segment<7>(offset), J != nullptr ? &Jp : nullptr) - target;
    if (J != nullptr) J->middleCols<7>(offset) = Jp;
  };
}

auto displacement(const Q& q0) {
  return [q0](const Q& q, ValueRef r, JacobianRef<14>* J) {
    r = q - q0;
    if (J != nullptr) J->setIdentity();
  };
}

auto rosenbrock(int first) {
  return [first](const Q& q, ValueRef r, JacobianRef<14>* J) {
    const double x = q[first], y = q[first + 1];
    r << 10.0 * (y - x * x), 1.0 - x;
    if (J != nullptr) {
      (*J)(0, first) = -20.0 * x;
      (*J)(0, first + 1) = 10.0;
      (*J)(1, first) = -1.0;
    }
  };
}

struct Case {
  Problem<14> problem;
  Q start;
};

Case rosenbrock14() {
  Case c;
  for (int k = 0; k < 7; ++k) {
    c.problem.add_residual(2, rosenbrock(2 * k));
    c.start[2 * k] = -1.2;
    c.start[2 * k + 1] = 1.0;
  }
  return c;
}

PlanarArm7 left_arm() {
  return PlanarArm7{};
}
PlanarArm7 right_arm() {
  PlanarArm7 arm;
  arm.base = Eigen::Vector2d(1.2, 0.0);
  return arm;
}

Case dual_planar_reach() {
  Case c;
  c.start = Q::Constant(0.2);
  c.problem.add_residual(2, reach(left_arm(), {0.5, 0.6}, 0));
  c.problem.add_residual(2, reach(right_arm(), {0.9, 0.7}, 7));
  c.problem.set_bounds(Q::Constant(-2.8), Q::Constant(2.8));
  return c;
}

Case dual_planar_min_change() {
  Case c;
  c.start = Q::Constant(0.2);
  c.problem.add_residual(14, displacement(c.start));
  c.problem.add_constraint(2, reach(left_arm(), {0.5, 0.6}, 0));
  c.problem.add_constraint(2, reach(right_arm(), {0.9, 0.7}, 7));
  c.problem.set_bounds(Q::Constant(-2.8), Q::Constant(2.8));
  return c;
}

void report(benchmark::State& state, const Summary& summary) {
  state.counters["iterations"] = summary.iterations;
  state.counters["final_cost"] = summary.final_cost;
  state.counters["converged"] = summary.success() ? 1.0 : 0.0;
}

void solve_ours(benchmark::State& state, Case (*make)()) {
  const Case c = make();
  Solver<14> solver;
  Summary summary;
  Q q = c.start;
  solver.solve(c.problem, q, summary);  // warm-up: sizes the workspace
  for (auto _ : state) {
    q = c.start;
    solver.solve(c.problem, q, summary);
    benchmark::DoNotOptimize(q.data());
  }
  report(state, summary);
}

/// One evaluation of all terms with Jacobians: the cost per iteration that is not the solver's.
void evaluate_terms(benchmark::State& state, Case (*make)()) {
  const Case c = make();
  Eigen::VectorXd r(c.problem.num_residual_rows()), k(c.problem.num_constraint_rows());
  StackedJacobian<14> J(c.problem.num_residual_rows(), 14), A(c.problem.num_constraint_rows(), 14);
  for (auto _ : state) {
    c.problem.evaluate_residuals(c.start, r, &J);
    c.problem.evaluate_constraints(c.start, k, &A);
    benchmark::DoNotOptimize(J.data());
    benchmark::DoNotOptimize(A.data());
  }
}

#if defined(CONGA_HAVE_CERES_BACKEND)
void solve_ceres_adapter(benchmark::State& state, Case (*make)()) {
  const Case c = make();
  Summary summary;
  for (auto _ : state) {
    Q q = c.start;
    summary = solve_with_ceres(c.problem, q);
    benchmark::DoNotOptimize(q.data());
  }
  report(state, summary);
}

/// ceres::Solve alone on a ceres::Problem built once (unconstrained cases only).
void solve_ceres_only(benchmark::State& state, Case (*make)()) {
  const Case c = make();
  Q q = c.start;
  ceres::Problem problem;
  for (const Term<14>& term : c.problem.residual_terms())
    problem.AddResidualBlock(new conga::optim::detail::TermCost<14>(term, 14, nullptr, nullptr),
                             nullptr, q.data());
  for (int i = 0; i < 14; ++i) {
    if (std::isfinite(c.problem.lower_bounds()[i]))
      problem.SetParameterLowerBound(q.data(), i, c.problem.lower_bounds()[i]);
    if (std::isfinite(c.problem.upper_bounds()[i]))
      problem.SetParameterUpperBound(q.data(), i, c.problem.upper_bounds()[i]);
  }
  const ceres::Solver::Options options =
      conga::optim::detail::solver_options(Options{}, CeresOptions{});
  ceres::Solver::Summary ceres_summary;
  for (auto _ : state) {
    q = c.start;
    ceres::Solve(options, &problem, &ceres_summary);
    benchmark::DoNotOptimize(q.data());
  }
  state.counters["iterations"] = static_cast<double>(ceres_summary.iterations.size() - 1);
  state.counters["final_cost"] = ceres_summary.final_cost;
}
#endif

}  // namespace

BENCHMARK_CAPTURE(evaluate_terms, Rosenbrock14, rosenbrock14);
BENCHMARK_CAPTURE(solve_ours, Rosenbrock14, rosenbrock14);
BENCHMARK_CAPTURE(evaluate_terms, DualPlanarReach, dual_planar_reach);
BENCHMARK_CAPTURE(solve_ours, DualPlanarReach, dual_planar_reach);
BENCHMARK_CAPTURE(evaluate_terms, DualPlanarMinChange, dual_planar_min_change);
BENCHMARK_CAPTURE(solve_ours, DualPlanarMinChange, dual_planar_min_change);
#if defined(CONGA_HAVE_CERES_BACKEND)
BENCHMARK_CAPTURE(solve_ceres_adapter, Rosenbrock14, rosenbrock14);
BENCHMARK_CAPTURE(solve_ceres_only, Rosenbrock14, rosenbrock14);
BENCHMARK_CAPTURE(solve_ceres_adapter, DualPlanarReach, dual_planar_reach);
BENCHMARK_CAPTURE(solve_ceres_only, DualPlanarReach, dual_planar_reach);
BENCHMARK_CAPTURE(solve_ceres_adapter, DualPlanarMinChange, dual_planar_min_change);
#endif

BENCHMARK_MAIN();
