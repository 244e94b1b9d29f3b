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
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>

namespace allocation_test {
inline std::atomic<bool> counting{false};
inline std::atomic<long> new_calls{0};
inline std::atomic<long> malloc_calls{0};
inline std::atomic<long> eigen_refusals{0};
}  // namespace allocation_test

#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x)                                     \
  do {                                                      \
    if (!(x)) allocation_test::eigen_refusals.fetch_add(1); \
  } while (false)

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <vector>

#include "conga/optim/solver.hpp"
#include "optim/test_problems.hpp"

// ---- 1. operator new ---------------------------------------------------------------------------
namespace {
void* counted_new(std::size_t n) {
  if (allocation_test::counting.load()) allocation_test::new_calls.fetch_add(1);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* counted_aligned_new(std::size_t n, std::align_val_t alignment) {
  if (allocation_test::counting.load()) allocation_test::new_calls.fetch_add(1);
  const std::size_t a = static_cast<std::size_t>(alignment);
  if (void* p = std::aligned_alloc(a, ((n == 0 ? 1 : n) + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
}  // namespace
void* operator new(std::size_t n) {
  return counted_new(n);
}
void* operator new[](std::size_t n) {
  return counted_new(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  return counted_aligned_new(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return counted_aligned_new(n, a);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}

// ---- 2. malloc (glibc, not under sanitizers, which own malloc themselves) ----------------------
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__) || defined(__SANITIZE_MEMORY__)
#define CONGA_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define CONGA_TEST_SANITIZED 1
#endif
#endif
#if defined(__GLIBC__) && !defined(CONGA_TEST_SANITIZED)
#define CONGA_TEST_COUNTS_MALLOC 1
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
static void count_malloc() {
  if (allocation_test::counting.load()) allocation_test::malloc_calls.fetch_add(1);
}
void* malloc(std::size_t n) noexcept {
  count_malloc();
  return __libc_malloc(n);
}
void* calloc(std::size_t count, std::size_t n) noexcept {
  count_malloc();
  return __libc_calloc(count, n);
}
void* realloc(void* p, std::size_t n) noexcept {
  count_malloc();
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) noexcept {
  count_malloc();
  return __libc_memalign(alignment, n);
}
void* memalign(std::size_t alignment, std::size_t n) noexcept {
  count_malloc();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** p, std::size_t alignment, std::size_t n) noexcept {
  count_malloc();
  *p = __libc_memalign(alignment, n);
  return *p != nullptr ? 0 : ENOMEM;
}
}
#endif

namespace conga::optim {
namespace {

using test::PlanarArm;

/// Heap traffic of `f()`, as seen by the three counters.
struct Traffic {
  long new_calls = 0, malloc_calls = 0, eigen_refusals = 0;
  [[nodiscard]] long total() const { return new_calls + malloc_calls + eigen_refusals; }
};
template <class F>
Traffic traffic_of(F&& f) {
  allocation_test::new_calls = allocation_test::malloc_calls = allocation_test::eigen_refusals = 0;
  Eigen::internal::set_is_malloc_allowed(false);
  allocation_test::counting = true;
  f();
  allocation_test::counting = false;
  Eigen::internal::set_is_malloc_allowed(true);
  return {allocation_test::new_calls.load(), allocation_test::malloc_calls.load(),
          allocation_test::eigen_refusals.load()};
}

::testing::AssertionResult no_traffic(const Traffic& t) {
  if (t.total() == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "operator new " << t.new_calls << ", malloc "
                                       << t.malloc_calls << ", Eigen " << t.eigen_refusals;
}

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
