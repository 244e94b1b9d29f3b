// conga/cdts/residual.hpp: what every CDTS residual shares. Here: one const optim::Problem whose
// residuals share a workspace, solved from 8 threads at once, gives the configurations that the
// same solves give one after another (label `concurrency`: the ThreadSanitizer stage runs it).
#include "conga/cdts/residual.hpp"

#include <gtest/gtest.h>

#include <random>
#include <thread>
#include <vector>

#include "conga/cdts/distance_residual.hpp"
#include "conga/cdts/motor_target_residual.hpp"
#include "conga/optim/solver.hpp"
#include "panda_rig.hpp"

namespace conga {
namespace {

using Configuration = optim::Vector<14>;

struct SolveResult {
  Configuration q;
  optim::Status status = optim::Status::bad_input;
};

TEST(ResidualConcurrency, OneConstProblemSolvedFromEightThreadsGivesTheSerialResults) {
  // Regression (issue 17): the residuals wrote the kinematics of every thread's q into one shared
  // DualArmWorkspace, so most concurrent solves returned wrong configurations (ThreadSanitizer:
  // races in set_configuration).
  std::mt19937 rng(1717);
  const auto system = test::panda_system();
  auto ws = cdts::make_workspace(system);
  const Configuration q_goal = test::random_configuration(rng, system);
  ws->set_configuration(q_goal);
  const Motor<double> absolute = ws->absolute_motor();
  const Motor<double> relative = ws->relative_motor();
  optim::Problem<14> built;
  const cdts::MotorTargetResidual absolute_term(ws, cdts::Motion::absolute, absolute);
  const cdts::MotorTargetResidual relative_term(ws, cdts::Motion::relative, relative);
  const cdts::EndEffectorDistanceResidual distance_term(ws, 0.4);
  built.add_residual(absolute_term.rows(), absolute_term);
  built.add_residual(relative_term.rows(), relative_term);
  built.add_residual(distance_term.rows(), distance_term, 1e-2);
  built.set_bounds(system.lower_limits(), system.upper_limits());
  const optim::Problem<14>& problem = built;

  constexpr int threads = 8;
  constexpr int starts_per_thread = 3;
  constexpr int rounds = 4;
  std::vector<Configuration> starts;
  for (int i = 0; i < threads * starts_per_thread; ++i)
    starts.push_back(test::random_configuration(rng, system));

  // One after another, on this thread.
  std::vector<SolveResult> serial(starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    optim::Solver<14> solver;
    serial[i].q = starts[i];
    serial[i].status = solver.solve(problem, serial[i].q).status;
  }

  // All at once: every thread solves its starts `rounds` times with a solver of its own.
  std::vector<std::vector<SolveResult>> concurrent(threads);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      optim::Solver<14> solver;
      for (int round = 0; round < rounds; ++round) {
        for (int k = 0; k < starts_per_thread; ++k) {
          SolveResult run;
          run.q = starts[static_cast<std::size_t>(t * starts_per_thread + k)];
          run.status = solver.solve(problem, run.q).status;
          concurrent[static_cast<std::size_t>(t)].push_back(run);
        }
      }
    });
  }
  for (std::thread& thread : pool) thread.join();

  int wrong = 0;
  for (int t = 0; t < threads; ++t) {
    for (int round = 0; round < rounds; ++round) {
      for (int k = 0; k < starts_per_thread; ++k) {
        const SolveResult& got =
            concurrent[static_cast<std::size_t>(t)]
                      [static_cast<std::size_t>(round * starts_per_thread + k)];
        const SolveResult& want = serial[static_cast<std::size_t>(t * starts_per_thread + k)];
        // The same solve in another workspace: equal up to the bits that the kinematics caches'
        // history may change (a value computed without and then with its Jacobian).
        const bool same = got.status == want.status && (got.q - want.q).norm() <= 1e-9;
        if (!same) ++wrong;
        EXPECT_TRUE(same) << "thread " << t << ", start " << k << ", round " << round << ": "
                          << optim::to_string(got.status) << " vs " << optim::to_string(want.status)
                          << ", |dq| = " << (got.q - want.q).norm();
      }
    }
  }
  EXPECT_EQ(wrong, 0);
  int converged = 0;
  for (const SolveResult& run : serial) converged += run.status == optim::Status::converged ? 1 : 0;
  EXPECT_GT(converged, 0);  // the comparison is between real solves
}

}  // namespace
}  // namespace conga
