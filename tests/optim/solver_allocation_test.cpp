// conga/optim/solver.hpp: after a warm-up solve has sized the workspace and the Summary's
// history, further solves of same-shaped problems allocate nothing.
//
// Three independent counters watch the heap while solve() runs:
//  1. a replacement of the global operator new family (standard C++; counts std:: containers,
//     std::function and anything else that uses new);
//  2. on glibc outside sanitizer builds, interposed malloc/calloc/realloc/aligned allocation that
//     forward to glibc's __libc_* entry points (counts Eigen's own aligned_malloc too);
//  3. Eigen's run-time check (EIGEN_RUNTIME_NO_MALLOC), with eigen_assert redefined to count
//     instead of abort so that it also works in release builds.
// This translation unit is a program of its own because the replacements are global.
#include "common/allocation_counter.hpp"

#include <vector>

#include "conga/optim/solver.hpp"
#include "optim/test_problems.hpp"

namespace conga::optim {
namespace {

using ::conga::test::no_traffic;
using ::conga::test::Traffic;
using ::conga::test::traffic_of;
using test::PlanarArm;

TEST(SolverAllocation, TheCountersSeeAllocations) {
  // Proof that the harness works: each counter notices an allocation of its kind.
  const Traffic by_new = traffic_of([] {
    std::vector<double> v(100, 1.0);
    EXPECT_EQ(v[99], 1.0);
  });
  EXPECT_GE(by_new.new_calls, 1);
  const Traffic by_eigen = traffic_of([] {
    Eigen::VectorXd v = Eigen::VectorXd::Ones(50);
    EXPECT_EQ(v[49], 1.0);
  });
  EXPECT_GE(by_eigen.eigen_refusals, 1);
#if defined(CONGA_TEST_COUNTS_MALLOC)
  EXPECT_GE(by_eigen.malloc_calls, 1);
#endif
}

/// Two planar 7-joint arms in one 14-vector (the dual-arm shape), reaching a target each.
struct DualPlanar {
  PlanarArm<7> arm1{{0.30, 0.25, 0.20, 0.15, 0.12, 0.10, 0.08}, {0.0, 0.0}};
  PlanarArm<7> arm2{{0.30, 0.25, 0.20, 0.15, 0.12, 0.10, 0.08}, {1.2, 0.0}};
  Vector<14> q0 = Vector<14>::Constant(0.2);
  Vector<14> lower = Vector<14>::Constant(-2.8);
  Vector<14> upper = Vector<14>::Constant(2.8);
  DualPlanar() { upper[3] = 0.25; }  // a joint limit that becomes active
};

TEST(SolverAllocation, UnconstrainedFixedSizeSolveIsAllocationFree) {
  const DualPlanar rig;
  Problem<14> problem;
  problem.add_residual(2, test::reach_term<14, 7>(rig.arm1, {0.5, 0.6}, 0));
  problem.add_residual(2, test::reach_term<14, 7>(rig.arm2, {0.9, 0.7}, 7), 2.0);
  problem.set_bounds(rig.lower, rig.upper);
  Solver<14> solver;
  Summary summary;
  Vector<14> q = rig.q0;
  solver.solve(problem, q, summary);  // warm-up: sizes workspace and history
  ASSERT_EQ(summary.status, Status::converged) << summary.brief_report();
  for (double offset : {0.0, 0.1, -0.3}) {
    q = rig.q0 + Vector<14>::Constant(offset);
    EXPECT_TRUE(no_traffic(traffic_of([&] { solver.solve(problem, q, summary); })));
    EXPECT_EQ(summary.status, Status::converged) << summary.brief_report();
    EXPECT_GT(summary.iterations, 2);
  }
}

TEST(SolverAllocation, ConstrainedRankDeficientFixedSizeSolveIsAllocationFree) {
  // Minimal joint change subject to a 16-row, rank-2 reaching constraint, with an active bound:
  // exercises the penalty and multiplier updates, the projection, BFGS and bound handling.
  const DualPlanar rig;
  Problem<14> problem;
  problem.add_residual(14, test::displacement_term<14>(rig.q0));
  problem.add_constraint(16, test::redundant_reach_term<14, 7>(rig.arm1, {0.5, 0.6}, 8, 0));
  problem.set_bounds(rig.lower, rig.upper);
  Solver<14> solver;
  Summary summary;
  Vector<14> q = rig.q0;
  solver.solve(problem, q, summary);
  ASSERT_EQ(summary.status, Status::converged) << summary.brief_report();
  for (double offset : {0.0, 0.05, -0.1}) {
    q = rig.q0 + Vector<14>::Constant(offset);
    EXPECT_TRUE(no_traffic(traffic_of([&] { solver.solve(problem, q, summary); })));
    EXPECT_EQ(summary.status, Status::converged) << summary.brief_report();
    EXPECT_LE(summary.constraint_violation, 1e-10);
  }
}

TEST(SolverAllocation, DynamicSizeConstrainedSolveIsAllocationFree) {
  const DualPlanar rig;
  const Eigen::VectorXd q0 = rig.q0;
  Problem<> problem(14);
  problem.add_residual(14, test::displacement_term<Eigen::Dynamic>(q0));
  problem.add_constraint(2, test::reach_term<Eigen::Dynamic, 7>(rig.arm1, {0.5, 0.6}, 0));
  problem.add_constraint(2, test::reach_term<Eigen::Dynamic, 7>(rig.arm2, {0.9, 0.7}, 7));
  problem.set_bounds(rig.lower, rig.upper);
  Solver<> solver;
  Summary summary;
  Eigen::VectorXd q = q0;
  solver.solve(problem, q, summary);
  ASSERT_EQ(summary.status, Status::converged) << summary.brief_report();
  for (double offset : {0.0, 0.05}) {
    q = q0 + Eigen::VectorXd::Constant(14, offset);  // (allocates: outside the window)
    EXPECT_TRUE(no_traffic(traffic_of([&] { solver.solve(problem, q, summary); })));
    EXPECT_EQ(summary.status, Status::converged) << summary.brief_report();
  }
}

TEST(SolverAllocation, InfeasibleAndFailingSolvesAreAllocationFree) {
  const DualPlanar rig;
  Problem<14> infeasible;
  infeasible.add_residual(14, test::displacement_term<14>(rig.q0));
  infeasible.add_constraint(2, test::reach_term<14, 7>(rig.arm1, {3.0, 0.0}, 0));  // out of reach
  Problem<14> failing;
  failing.add_residual(2, [](const Vector<14>& q, ValueRef r, JacobianRef<14>* J) {
    r = q.head<2>();
    if (J != nullptr) J->leftCols<2>().setIdentity();
    if (q[0] != 0.2) r[0] = std::numeric_limits<double>::quiet_NaN();
  });
  Solver<14> solver;
  Summary summary;
  Vector<14> q = rig.q0;
  solver.solve(infeasible, q, summary);
  ASSERT_EQ(summary.status, Status::infeasible) << summary.brief_report();
  q = rig.q0;
  EXPECT_TRUE(no_traffic(traffic_of([&] { solver.solve(infeasible, q, summary); })));
  EXPECT_EQ(summary.status, Status::infeasible);
  Solver<14> other;  // a different shape: warmed up on its own
  q = rig.q0;
  other.solve(failing, q, summary);
  ASSERT_EQ(summary.status, Status::numerical_failure) << summary.brief_report();
  q = rig.q0;
  EXPECT_TRUE(no_traffic(traffic_of([&] { other.solve(failing, q, summary); })));
  EXPECT_EQ(summary.status, Status::numerical_failure);
  EXPECT_EQ(q, rig.q0);
}

}  // namespace
}  // namespace conga::optim
