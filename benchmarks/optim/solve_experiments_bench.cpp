// Time to solve two of the paper's experiments from home, exactly as the example programs pose
// them (examples/experiments/*.hpp), our solver beside Ceres in the same run:
//  - ReachPoint: experiment A (eq. 22), the first target (in front of arm 1), minimal joint change
//    subject to (X_t ∧ P)/|x1 − x2| = 0 — a constrained problem (14 variables, 10 constraint rows);
//  - ReachPlaneCooperative: Fig. 2's cooperative problem, least squares on Π × P (unconstrained).
// "Ours" is the default SQP mode, "OursAugmentedLagrangian" the augmented-Lagrangian mode; "Ours"
// reuses one Solver and one Summary (the allocation-free warm path); "Ceres" calls
// solve_with_ceres as a user does (it builds its ceres::Problem each time). Counters: iterations
// and final cost of the last solve, and whether it converged.
#include <benchmark/benchmark.h>

#include "../../examples/experiments/reach_plane.hpp"
#include "../../examples/experiments/reach_point.hpp"

#if defined(CONGA_HAVE_CERES_BACKEND)
#include <conga/optim/ceres.hpp>
#endif

namespace {

using namespace conga;
using namespace conga::examples;

const System& dual_arm() {
  static const Rig rig = experiment_rig();
  static const System system(rig.arm1, rig.arm2);
  return system;
}

void report(benchmark::State& state, const optim::Summary& summary) {
  state.counters["iterations"] = summary.iterations;
  state.counters["evaluations"] = summary.evaluations;
  state.counters["final_cost"] = summary.final_cost;
  state.counters["converged"] = summary.status == optim::Status::converged ? 1 : 0;
}

template <class MakeProblem>
void solve_ours(benchmark::State& state, MakeProblem make_problem, const optim::Options& options) {
  const Configuration q0 = home_configuration();
  const Problem problem = make_problem();
  optim::Solver<14> solver(options);
  optim::Summary summary;
  Configuration q = q0;
  solver.solve(problem, q, summary);  // sizes the workspace
  for (auto _ : state) {
    q = q0;
    solver.solve(problem, q, summary);
    benchmark::DoNotOptimize(q.data());
  }
  report(state, summary);
}

#if defined(CONGA_HAVE_CERES_BACKEND)
template <class MakeProblem>
void solve_ceres(benchmark::State& state, MakeProblem make_problem, const optim::Options& options) {
  const Configuration q0 = home_configuration();
  const Problem problem = make_problem();
  optim::Summary summary;
  Configuration q = q0;
  for (auto _ : state) {
    q = q0;
    summary = optim::solve_with_ceres(problem, q, options);
    benchmark::DoNotOptimize(q.data());
  }
  report(state, summary);
}
#endif

auto reach_point() {
  return [] {
    return reach_point_problem(dual_arm(), home_configuration(), reach_point_targets()[0]);
  };
}
auto reach_plane_cooperative() {
  return [] { return reach_plane_problem(dual_arm(), PlaneTask{}, true); };
}

void BM_ReachPoint_Ours(benchmark::State& state) {
  solve_ours(state, reach_point(), reach_point_options());
}
// The same problem with the augmented-Lagrangian mode (the default before the SQP mode).
void BM_ReachPoint_OursAugmentedLagrangian(benchmark::State& state) {
  optim::Options options = reach_point_options();
  options.constraint_method = optim::ConstraintMethod::augmented_lagrangian;
  solve_ours(state, reach_point(), options);
}
void BM_ReachPlaneCooperative_Ours(benchmark::State& state) {
  solve_ours(state, reach_plane_cooperative(), reach_plane_options());
}
// One evaluation of every term with its Jacobian at the start point: what each solve pays per
// trial point, the rest being the solver's own linear algebra. Two configurations alternate, so
// that the workspace's cache of the last configuration does not answer.
template <class MakeProblem>
void evaluate_terms(benchmark::State& state, MakeProblem make_problem) {
  const Configuration q0 = home_configuration();
  const Configuration q1 = q0 + Configuration::Constant(1e-3);
  const Problem problem = make_problem();
  bool first = true;
  Eigen::VectorXd r(problem.num_residual_rows()), c(problem.num_constraint_rows());
  optim::StackedJacobian<14> J(r.size(), 14), A(c.size(), 14);
  for (auto _ : state) {
    const Configuration& q = first ? q0 : q1;
    first = !first;
    problem.evaluate_residuals(q, r, &J);
    if (c.size() > 0) problem.evaluate_constraints(q, c, &A);
    benchmark::DoNotOptimize(J.data());
    benchmark::DoNotOptimize(A.data());
  }
}
void BM_ReachPoint_Evaluate(benchmark::State& state) {
  evaluate_terms(state, reach_point());
}
void BM_ReachPlaneCooperative_Evaluate(benchmark::State& state) {
  evaluate_terms(state, reach_plane_cooperative());
}
BENCHMARK(BM_ReachPoint_Evaluate)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReachPlaneCooperative_Evaluate)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReachPoint_Ours)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReachPoint_OursAugmentedLagrangian)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReachPlaneCooperative_Ours)->Unit(benchmark::kMicrosecond);

#if defined(CONGA_HAVE_CERES_BACKEND)
void BM_ReachPoint_Ceres(benchmark::State& state) {
  solve_ceres(state, reach_point(), reach_point_options());
}
void BM_ReachPlaneCooperative_Ceres(benchmark::State& state) {
  solve_ceres(state, reach_plane_cooperative(), reach_plane_options());
}
BENCHMARK(BM_ReachPoint_Ceres)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReachPlaneCooperative_Ceres)->Unit(benchmark::kMicrosecond);
#endif

}  // namespace

BENCHMARK_MAIN();
