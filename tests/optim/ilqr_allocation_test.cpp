// conga/optim/ilqr.hpp: once sized, solves (cold, warm, MPC ticks with shift, with control and
// state limits and constraints) allocate nothing. A program of its own: the counters replace the
// global allocation functions.
#include "common/allocation_counter.hpp"

#include <cmath>
#include <utility>
#include <vector>

#include "conga/optim/ilqr.hpp"

namespace conga::optim {
namespace {

using ::conga::test::no_traffic;
using ::conga::test::traffic_of;
using Model = OcpModel<14, 28, 14>;
using State = Vector<28>;
using Control = Vector<14>;

/// `regularized`: the velocity penalty as the model's diagonal state regularisation (with a
/// small pull of q towards 0.05) instead of a state residual.
Model dual_shaped_model(bool limits, bool regularized = false) {
  Model model(10, DoubleIntegrator{0.01});
  model.add_configuration_residual(
      14,
      [](const Vector<14>& q, ValueRef r, JacobianRef<14>* J) {
        for (int i = 0; i < 14; ++i) r[i] = std::sin(q[i]) - 0.3;
        if (J)
          for (int i = 0; i < 14; ++i) (*J)(i, i) = std::cos(q[i]);
      },
      NodeWeights{1.0, 10.0});
  if (regularized) {
    State reference = State::Zero(), weights = State::Ones();
    reference.head<14>().setConstant(0.05);
    weights.head<14>().setConstant(1e-2);
    model.set_state_regularization(reference, weights, NodeWeights{1.0, 2.0});
  } else {
    model.add_state_residual(14, [](const State& x, ValueRef r, JacobianRef<28>* J) {
      r = x.tail<14>();
      if (J) J->rightCols<14>().setIdentity();
    });
  }
  model.set_control_weight(1e-3);
  if (limits) {
    model.set_control_limits(Control::Constant(-20.0), Control::Constant(20.0));
    State lower = State::Constant(-1e9), upper = State::Constant(1e9);
    upper.head<14>().setConstant(0.25);
    model.set_state_limits(lower, upper);
    model.add_configuration_constraint(1, [](const Vector<14>& q, ValueRef c, JacobianRef<14>* J) {
      c[0] = q[0] - q[7];
      if (J) {
        (*J)(0, 0) = 1.0;
        (*J)(0, 7) = -1.0;
      }
    });
  }
  return model;
}

TEST(IlqrAllocation, SolvesAndMpcTicksAllocateNothingAfterWarmUp) {
  for (const auto& [limits, regularized] : {std::pair{false, false}, std::pair{true, false},
                                            std::pair{false, true}, std::pair{true, true}}) {
    const Model model = dual_shaped_model(limits, regularized);
    IlqrSolver<14, 28, 14> solver;
    IlqrSummary summary;
    State x0 = State::Zero();
    x0.head<14>().setConstant(0.05);
    solver.solve(model, x0, summary);  // warm-up: sizes everything
    ASSERT_TRUE(summary.status == IlqrStatus::converged ||
                summary.status == IlqrStatus::max_iterations)
        << summary.brief_report();
    EXPECT_TRUE(no_traffic(traffic_of([&] { solver.solve(model, x0, summary); })));
    IlqrOptions mpc;
    mpc.max_iterations = 2;
    solver.set_options(mpc);
    State x = x0;
    for (int tick = 0; tick < 5; ++tick) {
      Control u;
      EXPECT_TRUE(no_traffic(traffic_of([&] {
        solver.control_law(model, 0, x, u);
        State next;
        model.step(x, u, next, nullptr, nullptr);
        x = next;
        solver.shift();
        solver.solve(model, x, summary);
      }))) << (limits ? "with limits" : "without limits")
           << (regularized ? ", diagonal state regularisation" : "");
      EXPECT_NE(summary.status, IlqrStatus::numerical_failure);
    }
  }
}

TEST(IlqrAllocation, BadInputAndFailuresAllocateNothing) {
  const Model model = dual_shaped_model(false);
  IlqrSolver<14, 28, 14> solver;
  IlqrSummary summary;
  solver.solve(model, State::Zero(), summary);
  State bad = State::Zero();
  bad[3] = std::nan("");
  EXPECT_TRUE(no_traffic(traffic_of([&] { solver.solve(model, bad, summary); })));
  EXPECT_EQ(summary.status, IlqrStatus::bad_input);
}

}  // namespace
}  // namespace conga::optim
