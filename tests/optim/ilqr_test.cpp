// conga/optim/ilqr.hpp: exactness on LQR problems against dense solves, derivatives against
// finite differences, the line search's model, the augmented Lagrangian, MPC use, bad input.
#include <gtest/gtest.h>

#include <stdexcept>

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "common/jacobian_tester.hpp"
#include "conga/optim/ilqr.hpp"
#include "optim/exhaustive_box_qp.hpp"

namespace {

using namespace conga::optim;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr int kNq = 2, kNx = 4, kNu = 2;
using Model = OcpModel<kNq, kNx, kNu>;
using Solver = IlqrSolver<kNq, kNx, kNu>;
using State = Vector<kNx>;
using Control = Vector<kNu>;

/// A linear-quadratic problem: linear residuals of q and x, control weight, linear dynamics.
struct Lqr {
  Eigen::Matrix<double, 3, kNq> C;  // configuration residual C q − d
  Eigen::Vector3d d;
  Eigen::Matrix<double, 2, kNx> E;  // state residual E x − e
  Eigen::Vector2d e;
  Eigen::Matrix<double, kNx, kNx> A;
  Eigen::Matrix<double, kNx, kNu> B;
  State c;  // affine part of the dynamics
  Control R;
  double running = 0.7, terminal = 5.0;

  explicit Lqr(unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n;
    const auto fill = [&](auto& m) {
      for (Eigen::Index i = 0; i < m.rows(); ++i)
        for (Eigen::Index j = 0; j < m.cols(); ++j) m(i, j) = n(rng);
    };
    fill(C);
    fill(d);
    fill(E);
    fill(e);
    fill(B);
    fill(c);
    fill(A);
    A = Eigen::Matrix<double, kNx, kNx>::Identity() + 0.2 * A;
    B *= 0.3;
    c *= 0.1;
    R << 0.3, 0.5;
  }

  void add_costs(Model& model) const {
    model.add_configuration_residual(
        3,
        [this](const Vector<kNq>& q, ValueRef r, JacobianRef<kNq>* J) {
          r = C * q - d;
          if (J) *J = C;
        },
        NodeWeights{running, terminal}, "C q - d");
    model.add_state_residual(
        2,
        [this](const State& x, ValueRef r, JacobianRef<kNx>* J) {
          r = E * x - e;
          if (J) *J = E;
        },
        NodeWeights{1.0, 2.0}, "E x - e");
    model.set_control_weight(R);
  }

  Model general_model(int horizon) const {
    Model model(horizon, kNq, kNx, kNu,
                [this](const State& x, const Control& u, State& next, StateMatrix<kNx, kNu>* fx,
                       InputMatrix<kNx, kNu>* fu) {
                  next = A * x + B * u + c;
                  if (fx) *fx = A;
                  if (fu) *fu = B;
                  return true;
                });
    add_costs(model);
    return model;
  }
};

/// Dense KKT solve of an LQR problem given by its dynamics (A, B, c per step) and stacked
/// linear residual rows per node: minimise ½‖M z − m‖² s.t. x_{k+1} = A x_k + B u_k + c, with
/// z = [x_1 … x_N, u_0 … u_{N−1}]. Residual rows of node k are built from (Cq, Es, R).
struct DenseLqr {
  int N;
  MatrixXd M;
  VectorXd m;
  MatrixXd G;  // equality constraints G z = h
  VectorXd h;

  DenseLqr(const Lqr& p,
           int horizon,
           const MatrixXd& A,
           const MatrixXd& B,
           const VectorXd& c,
           const State& x0)
      : N(horizon) {
    const int nz = N * (kNx + kNu);
    const int rows_per_node = 3 + 2 + kNu;
    M = MatrixXd::Zero((N + 1) * rows_per_node, nz);
    m = VectorXd::Zero(M.rows());
    const auto xcol = [&](int k) { return (k - 1) * kNx; };  // k ≥ 1
    const auto ucol = [&](int k) { return N * kNx + k * kNu; };
    for (int k = 0; k <= N; ++k) {
      const int row = k * rows_per_node;
      const double wq = std::sqrt(k < N ? p.running : p.terminal);
      const double wx = std::sqrt(k < N ? 1.0 : 2.0);
      // configuration rows √w (C q_k − d), state rows √w (E x_k − e)
      if (k == 0) {
        m.segment(row, 3) = -wq * (p.C * x0.head(kNq) - p.d);
        m.segment(row + 3, 2) = -wx * (p.E * x0 - p.e);
      } else {
        M.block(row, xcol(k), 3, kNq) = wq * p.C;
        m.segment(row, 3) = wq * p.d;
        M.block(row + 3, xcol(k), 2, kNx) = wx * p.E;
        m.segment(row + 3, 2) = wx * p.e;
      }
      if (k < N) M.block(row + 5, ucol(k), kNu, kNu) = p.R.cwiseSqrt().asDiagonal();
    }
    G = MatrixXd::Zero(N * kNx, nz);
    h = VectorXd::Zero(N * kNx);
    for (int k = 0; k < N; ++k) {
      // x_{k+1} − A x_k − B u_k = c
      G.block(k * kNx, xcol(k + 1), kNx, kNx) = MatrixXd::Identity(kNx, kNx);
      if (k == 0)
        h.segment(0, kNx) = c + A * x0;
      else {
        G.block(k * kNx, xcol(k), kNx, kNx) = -A;
        h.segment(k * kNx, kNx) = c;
      }
      G.block(k * kNx, ucol(k), kNx, kNu) = -B;
    }
  }

  /// The stacked optimum [x_1 … x_N, u_0 … u_{N−1}].
  VectorXd solve() const {
    const int nz = static_cast<int>(M.cols()), nc = static_cast<int>(G.rows());
    MatrixXd K = MatrixXd::Zero(nz + nc, nz + nc);
    K.topLeftCorner(nz, nz) = M.transpose() * M;
    K.topRightCorner(nz, nc) = G.transpose();
    K.bottomLeftCorner(nc, nz) = G;
    VectorXd rhs(nz + nc);
    rhs << M.transpose() * m, h;
    return K.fullPivLu().solve(rhs).head(nz);
  }
};

double worst_difference(const Solver& solver, const VectorXd& z, int N) {
  double worst = 0.0;
  for (int k = 1; k <= N; ++k)
    worst =
        std::max(worst, (solver.states()[k] - z.segment((k - 1) * kNx, kNx)).cwiseAbs().maxCoeff());
  for (int k = 0; k < N; ++k)
    worst = std::max(
        worst, (solver.controls()[k] - z.segment(N * kNx + k * kNu, kNu)).cwiseAbs().maxCoeff());
  return worst;
}

TEST(Ilqr, OneIterationSolvesAnLqrProblemExactly_GeneralDynamics) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Lqr p(seed);
    const int N = 8;
    const Model model = p.general_model(N);
    const State x0 = State(0.3, -0.2, 0.5, 0.1) * static_cast<double>(seed);
    Solver solver;
    const IlqrSummary s = solver.solve(model, x0);
    EXPECT_EQ(s.status, IlqrStatus::converged) << s.brief_report();
    EXPECT_EQ(s.iterations, 1) << s.brief_report();
    const DenseLqr dense(p, N, p.A, p.B, p.c, x0);
    EXPECT_LT(worst_difference(solver, dense.solve(), N), 1e-10) << "seed " << seed;
  }
}

TEST(Ilqr, OneIterationSolvesAnLqrProblemExactly_DoubleIntegrator) {
  for (const Discretization discretization :
       {Discretization::exact, Discretization::semi_implicit_euler}) {
    const Lqr p(11);
    const int N = 10;
    const DoubleIntegrator di{0.05, discretization};
    Model model(N, di);
    p.add_costs(model);
    const State x0(0.4, -0.3, 0.2, 0.6);
    Solver solver;
    const IlqrSummary s = solver.solve(model, x0);
    EXPECT_EQ(s.status, IlqrStatus::converged) << s.brief_report();
    EXPECT_EQ(s.iterations, 1);
    const double h = di.dt, b = di.position_gain();
    MatrixXd A = MatrixXd::Identity(kNx, kNx), B = MatrixXd::Zero(kNx, kNu);
    A.topRightCorner(kNq, kNq) = h * MatrixXd::Identity(kNq, kNq);
    B.topRows(kNq) = b * MatrixXd::Identity(kNq, kNq);
    B.bottomRows(kNq) = h * MatrixXd::Identity(kNq, kNq);
    const DenseLqr dense(p, N, A, B, VectorXd::Zero(kNx), x0);
    EXPECT_LT(worst_difference(solver, dense.solve(), N), 1e-10);
  }
}

TEST(Ilqr, DoubleIntegratorStepAndJacobiansMatchItsDefinition) {
  for (const Discretization discretization :
       {Discretization::exact, Discretization::semi_implicit_euler}) {
    const DoubleIntegrator di{0.01, discretization};
    const Model model(3, di);
    const State x(0.1, -0.2, 0.3, 0.4);
    const Control u(2.0, -1.0);
    State next;
    StateMatrix<kNx, kNu> fx;
    InputMatrix<kNx, kNu> fu;
    ASSERT_TRUE(model.step(x, u, next, &fx, &fu));
    // Definition: exact q' = q + h q̇ + ½h²u; semi-implicit q̇' = q̇ + h u, q' = q + h q̇'.
    const double h = di.dt;
    const Vector<2> qd_next = x.tail<2>() + h * u;
    const Vector<2> q_next = discretization == Discretization::exact
                                 ? Vector<2>(x.head<2>() + h * x.tail<2>() + 0.5 * h * h * u)
                                 : Vector<2>(x.head<2>() + h * qd_next);
    EXPECT_LT((next.head<2>() - q_next).norm(), 1e-15);
    EXPECT_LT((next.tail<2>() - qd_next).norm(), 1e-15);
    const auto f_of_x = [&](const VectorXd& v) {
      State n2;
      model.step(State(v), u, n2, nullptr, nullptr);
      return VectorXd(n2);
    };
    const auto f_of_u = [&](const VectorXd& v) {
      State n2;
      model.step(x, Control(v), n2, nullptr, nullptr);
      return VectorXd(n2);
    };
    EXPECT_TRUE(conga::test::jacobian_near(fx, conga::test::central_difference(f_of_x, x), 1e-9));
    EXPECT_TRUE(conga::test::jacobian_near(fu, conga::test::central_difference(f_of_u, u), 1e-9));
  }
}

/// A nonlinear problem: the configuration should reach a point on a circle (residual nonlinear
/// in q), with a velocity penalty, on a double integrator.
Model nonlinear_model(int N, Discretization discretization = Discretization::exact) {
  Model model(N, DoubleIntegrator{0.05, discretization});
  model.add_configuration_residual(
      2,
      [](const Vector<kNq>& q, ValueRef r, JacobianRef<kNq>* J) {
        r[0] = std::sin(q[0]) + 0.5 * q[1] * q[1] - 0.3;
        r[1] = q[0] * q[1] - 0.2;
        if (J) {
          (*J)(0, 0) = std::cos(q[0]);
          (*J)(0, 1) = q[1];
          (*J)(1, 0) = q[1];
          (*J)(1, 1) = q[0];
        }
      },
      NodeWeights{1.0, 10.0}, "curve");
  model.add_state_residual(
      2,
      [](const State& x, ValueRef r, JacobianRef<kNx>* J) {
        r = x.tail<2>();
        if (J) J->rightCols<2>().setIdentity();
      },
      NodeWeights{0.1, 1.0}, "velocity");
  model.set_control_weight(1e-2);
  return model;
}

/// Asserts ∂J/∂u of the solver against central differences of the total cost at random
/// controls (each J(U) by an independent solver's roll-out).
void expect_cost_gradient_matches_finite_differences(const Model& model,
                                                     const State& x0,
                                                     unsigned seed) {
  const int N = model.horizon();
  std::vector<Control> U(static_cast<std::size_t>(N));
  std::mt19937 rng(seed);
  std::normal_distribution<double> n;
  for (auto& u : U) u = Control(n(rng), n(rng));
  Solver solver;
  ASSERT_TRUE(solver.set_controls(model, U));
  ASSERT_TRUE(solver.compute_gains(model, x0));
  VectorXd analytic(N * kNu);
  for (int k = 0; k < N; ++k) analytic.segment(k * kNu, kNu) = solver.cost_gradient()[k];
  const auto total_cost = [&](const VectorXd& flat) {
    Solver other;
    std::vector<Control> V(static_cast<std::size_t>(N));
    for (int k = 0; k < N; ++k) V[k] = flat.segment(k * kNu, kNu);
    other.set_controls(model, V);
    other.compute_gains(model, x0);
    VectorXd out(1);
    out[0] = other.trial_cost(model, x0, 0.0);
    return out;
  };
  VectorXd flat(N * kNu);
  for (int k = 0; k < N; ++k) flat.segment(k * kNu, kNu) = U[k];
  const MatrixXd numeric = conga::test::central_difference(total_cost, flat);
  EXPECT_TRUE(conga::test::jacobian_near(analytic.transpose(), numeric, 1e-7));
}

TEST(Ilqr, CostGradientMatchesFiniteDifferences) {
  for (const Discretization discretization :
       {Discretization::exact, Discretization::semi_implicit_euler})
    expect_cost_gradient_matches_finite_differences(nonlinear_model(6, discretization),
                                                    State(0.2, 0.9, -0.5, 0.3), 3);
}

TEST(Ilqr, PredictedDecreaseIsExactForLqrAndFirstOrderExactOtherwise) {
  {  // Quadratic cost, linear dynamics: the model is the cost, for every step length.
    const Lqr p(5);
    const Model model = p.general_model(6);
    const State x0(1.0, -1.0, 0.5, 0.0);
    Solver solver;
    ASSERT_TRUE(solver.compute_gains(model, x0));
    const double start = solver.trial_cost(model, x0, 0.0);
    for (double alpha : {1.0, 0.5, 0.1, 0.01}) {
      const double actual = start - solver.trial_cost(model, x0, alpha);
      EXPECT_NEAR(actual, solver.predicted_decrease(alpha), 1e-12 * std::max(1.0, start));
    }
  }
  {  // Nonlinear residuals (Gauss–Newton model): relative error of the prediction → 0 as α → 0.
    const Model model = nonlinear_model(8);
    const State x0(0.2, 0.9, -0.5, 0.3);
    Solver solver;
    ASSERT_TRUE(solver.compute_gains(model, x0));
    const double start = solver.trial_cost(model, x0, 0.0);
    double previous = std::numeric_limits<double>::infinity();
    for (double alpha : {0.1, 0.01, 0.001}) {
      const double actual = start - solver.trial_cost(model, x0, alpha);
      const double predicted = solver.predicted_decrease(alpha);
      ASSERT_GT(predicted, 0.0);
      const double relative = std::abs(actual - predicted) / predicted;
      EXPECT_LT(relative, 0.5 * previous + 1e-9) << "alpha " << alpha;
      previous = relative;
    }
    EXPECT_LT(previous, 1e-2);
  }
}

TEST(Ilqr, NonlinearProblemConvergesWithAMonotoneCostHistory) {
  const Model model = nonlinear_model(20);
  const State x0(0.2, 0.9, -0.5, 0.3);
  Solver solver;
  const IlqrSummary s = solver.solve(model, x0);
  EXPECT_EQ(s.status, IlqrStatus::converged) << s.brief_report();
  EXPECT_LE(s.gradient_norm, 1e-8);
  ASSERT_GE(s.cost_history.size(), 2u);
  for (std::size_t i = 1; i < s.cost_history.size(); ++i)
    EXPECT_LE(s.cost_history[i], s.cost_history[i - 1]) << "iteration " << i;
  EXPECT_LT(s.final_cost, s.initial_cost);
  EXPECT_EQ(s.brief_report().rfind("converged", 0), 0u);
}

/// Condensed box-constrained LQR: x = Φx₀ + ΓU built by simulating unit controls, then every
/// active set of U tried (exhaustive, independent of the backward pass).
VectorXd dense_box_lqr(
    const Model& model, const State& x0, int N, const Lqr& p, double lo, double hi) {
  const int nU = N * kNu;
  const auto simulate = [&](const VectorXd& U) {
    std::vector<State> X(N + 1);
    X[0] = x0;
    for (int k = 0; k < N; ++k)
      model.step(X[k], Control(U.segment(k * kNu, kNu)), X[k + 1], nullptr, nullptr);
    return X;
  };
  // Residual vector ρ(U) = F U + f0 (linear), rows per node as in DenseLqr.
  const auto residuals = [&](const VectorXd& U) {
    const std::vector<State> X = simulate(U);
    VectorXd r((N + 1) * 7);
    for (int k = 0; k <= N; ++k) {
      const double wq = std::sqrt(k < N ? p.running : p.terminal);
      const double wx = std::sqrt(k < N ? 1.0 : 2.0);
      r.segment(k * 7, 3) = wq * (p.C * X[k].head<kNq>() - p.d);
      r.segment(k * 7 + 3, 2) = wx * (p.E * X[k] - p.e);
      r.segment(k * 7 + 5, 2) =
          k < N ? VectorXd(p.R.cwiseSqrt().cwiseProduct(U.segment(k * kNu, kNu)))
                : VectorXd::Zero(2);
    }
    return r;
  };
  const VectorXd f0 = residuals(VectorXd::Zero(nU));
  MatrixXd F(f0.size(), nU);
  for (int i = 0; i < nU; ++i) F.col(i) = residuals(VectorXd::Unit(nU, i)) - f0;
  const MatrixXd H = F.transpose() * F;
  const VectorXd g = F.transpose() * f0;
  return conga::test::exhaustive_box_qp(H, g, VectorXd::Constant(nU, lo),
                                        VectorXd::Constant(nU, hi));
}

TEST(Ilqr, ControlLimitsMatchADenseBoxConstrainedSolve) {
  const int N = 4;
  for (unsigned seed : {2u, 9u, 21u}) {
    const Lqr p(seed);
    Model model(N, DoubleIntegrator{0.1});
    p.add_costs(model);
    const double lo = -0.8, hi = 0.6;
    model.set_control_limits(Control::Constant(lo), Control::Constant(hi));
    const State x0(1.5, -1.0, 0.5, 0.8);
    IlqrOptions options;
    options.gradient_tolerance = 1e-12;
    Solver solver(options);
    const IlqrSummary s = solver.solve(model, x0);
    EXPECT_EQ(s.status, IlqrStatus::converged) << s.brief_report();
    EXPECT_GT(s.active_control_limits, 0) << "seed " << seed << ": the limits must be active";
    const VectorXd reference = dense_box_lqr(model, x0, N, p, lo, hi);
    ASSERT_EQ(reference.size(), N * kNu);
    for (int k = 0; k < N; ++k)
      EXPECT_LT((solver.controls()[k] - reference.segment(k * kNu, kNu)).cwiseAbs().maxCoeff(),
                1e-10)
          << "seed " << seed << " node " << k;
    // Clamped controls have no feedback.
    for (int k = 0; k < N; ++k) {
      for (int i = 0; i < kNu; ++i) {
        if (solver.controls()[k][i] <= lo || solver.controls()[k][i] >= hi) {
          EXPECT_EQ(solver.gains()[k].row(i).norm(), 0.0);
        }
      }
    }
  }
}

TEST(Ilqr, StateLimitsAreMetByTheAugmentedLagrangian) {
  // Reach q = (1, 1) quickly; the position limit q₀ ≤ 0.6 is in the way.
  Model model(15, DoubleIntegrator{0.05});
  model.add_configuration_residual(
      2,
      [](const Vector<kNq>& q, ValueRef r, JacobianRef<kNq>* J) {
        r = q - Vector<kNq>(1.0, 1.0);
        if (J) J->setIdentity();
      },
      NodeWeights{1.0, 10.0});
  model.set_control_weight(1e-3);
  const double inf = std::numeric_limits<double>::infinity();
  model.set_state_limits(State(-inf, -inf, -inf, -inf), State(0.6, inf, inf, inf));
  Solver solver;
  const IlqrSummary s = solver.solve(model, State::Zero());
  EXPECT_EQ(s.status, IlqrStatus::converged) << s.brief_report();
  EXPECT_GT(s.outer_iterations, 0);
  double worst = -inf;
  for (const State& x : solver.states()) worst = std::max(worst, x[0]);
  EXPECT_LE(worst, 0.6 + 1e-6);
  EXPECT_GT(worst, 0.6 - 1e-3);  // and the limit is active: the solution presses against it
  EXPECT_NEAR(solver.states().back()[1], 1.0, 0.05);
}

TEST(Ilqr, EqualityConstraintHoldsAtTheTerminalNode) {
  Model model(10, DoubleIntegrator{0.05});
  model.add_state_residual(
      2,
      [](const State& x, ValueRef r, JacobianRef<kNx>* J) {
        r = x.tail<2>();
        if (J) J->rightCols<2>().setIdentity();
      },
      NodeWeights{0.01, 0.01});
  model.set_control_weight(1e-2);
  // q₀² + q₁² = 0.25 at the terminal node only.
  model.add_configuration_constraint(
      1,
      [](const Vector<kNq>& q, ValueRef c, JacobianRef<kNq>* J) {
        c[0] = q.squaredNorm() - 0.25;
        if (J) *J = 2.0 * q.transpose();
      },
      false, true, "circle");
  Solver solver;
  const IlqrSummary s = solver.solve(model, State(0.1, 0.05, 0.0, 0.0));
  EXPECT_EQ(s.status, IlqrStatus::converged) << s.brief_report();
  EXPECT_NEAR(solver.states().back().head<2>().squaredNorm(), 0.25, 1e-6);
  EXPECT_LE(s.constraint_violation, 1e-6);
}

TEST(Ilqr, ImpossibleConstraintEndsInfeasibleNotConverged) {
  Model model(5, DoubleIntegrator{0.05});
  model.set_control_weight(1e-2);
  model.add_configuration_constraint(
      1,
      [](const Vector<kNq>& q, ValueRef c, JacobianRef<kNq>* J) {
        c[0] = q.squaredNorm() + 1.0;  // never zero
        if (J) *J = 2.0 * q.transpose();
      },
      true, true);
  IlqrOptions options;
  options.max_iterations = 300;
  Solver solver(options);
  const IlqrSummary s = solver.solve(model, State(0.1, 0.1, 0, 0));
  EXPECT_NE(s.status, IlqrStatus::converged) << s.brief_report();
  EXPECT_GT(s.constraint_violation, 0.5);
}

TEST(Ilqr, NodeIndicesAreChecked) {
  // Issue 17 (every index a user passes is checked): control_law(model, k, …) and
  // equality_multipliers(k) read past the per-node storage for a k outside the horizon.
  const Model model = nonlinear_model(10);
  State x = State(0.2, 0.9, -0.5, 0.3);
  Solver solver;
  IlqrSummary s;
  solver.solve(model, x, s);
  Control u;
  EXPECT_NO_THROW(solver.control_law(model, 9, x, u));
  EXPECT_THROW(solver.control_law(model, 10, x, u), std::out_of_range);
  EXPECT_THROW(solver.control_law(model, -1, x, u), std::out_of_range);
  EXPECT_THROW((void)solver.equality_multipliers(1000), std::out_of_range);
}

TEST(Ilqr, MpcWarmStartNeedsFewIterationsAndKeepsGains) {
  const Model model = nonlinear_model(10);
  State x = State(0.2, 0.9, -0.5, 0.3);
  Solver solver;
  IlqrSummary s;
  solver.solve(model, x, s);
  ASSERT_EQ(s.status, IlqrStatus::converged) << s.brief_report();
  const int cold = s.iterations;
  // Apply the first control, shift, re-solve from the new state with one iteration.
  IlqrOptions mpc;
  mpc.max_iterations = 1;
  solver.set_options(mpc);
  for (int tick = 0; tick < 5; ++tick) {
    Control u;
    solver.control_law(model, 0, x, u);
    State next;
    model.step(x, u, next, nullptr, nullptr);
    x = next;
    solver.shift();
    solver.solve(model, x, s);
    EXPECT_TRUE(s.status == IlqrStatus::converged || s.status == IlqrStatus::max_iterations)
        << s.brief_report();
    EXPECT_LE(s.iterations, 1);
    EXPECT_EQ(solver.gains().size(), 10u);
    EXPECT_TRUE(solver.gains()[0].allFinite());
  }
  // Back to full convergence from the warm start: fewer iterations than the cold solve.
  solver.set_options(IlqrOptions{});
  solver.solve(model, x, s);
  EXPECT_EQ(s.status, IlqrStatus::converged);
  EXPECT_LE(s.iterations, cold);
}

TEST(Ilqr, BadInputGetsAStatusNeverAThrowOrNaN) {
  const Model model = nonlinear_model(5);
  Solver solver;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver.solve(model, State(nan, 0, 0, 0)).status, IlqrStatus::bad_input);
  // Wrong warm start size.
  IlqrSummary s;
  solver.solve(model, State::Zero(), std::vector<Control>(3, Control::Zero()), s);
  EXPECT_EQ(s.status, IlqrStatus::bad_input);
  // Lower > upper.
  Model limited = nonlinear_model(5);
  limited.set_control_limits(Control::Constant(1.0), Control::Constant(-1.0));
  EXPECT_EQ(solver.solve(limited, State::Zero()).status, IlqrStatus::bad_input);
  // Invalid options.
  IlqrOptions bad;
  bad.min_decrease_ratio = 2.0;
  Solver bad_solver(bad);
  EXPECT_EQ(bad_solver.solve(model, State::Zero()).status, IlqrStatus::bad_input);
  // Zero horizon.
  Model empty(0, DoubleIntegrator{0.01});
  EXPECT_EQ(solver.solve(empty, State::Zero()).status, IlqrStatus::bad_input);
  // A residual that refuses to evaluate, and one that returns NaN.
  Model refusing(5, DoubleIntegrator{0.01});
  refusing.add_configuration_residual(1, [](const Vector<kNq>&, ValueRef r, JacobianRef<kNq>*) {
    r[0] = 0.0;
    return false;
  });
  EXPECT_EQ(solver.solve(refusing, State::Zero()).status, IlqrStatus::numerical_failure);
  Model nan_term(5, DoubleIntegrator{0.01});
  nan_term.add_configuration_residual(
      1, [nan](const Vector<kNq>&, ValueRef r, JacobianRef<kNq>*) { r[0] = nan; });
  const IlqrSummary ns = solver.solve(nan_term, State::Zero());
  EXPECT_EQ(ns.status, IlqrStatus::numerical_failure);
  for (const Control& u : solver.controls()) EXPECT_TRUE(u.allFinite());
  // Dynamic sizes: an x0 of the wrong length.
  OcpModel<> dynamic(4, DoubleIntegrator{0.01}, 3);
  IlqrSolver<> dynamic_solver;
  EXPECT_EQ(dynamic_solver.solve(dynamic, VectorXd::Zero(5)).status, IlqrStatus::bad_input);
  EXPECT_EQ(dynamic_solver.solve(dynamic, VectorXd::Zero(6)).status, IlqrStatus::converged);
}

TEST(Ilqr, TermsFailingOnlyAwayFromTheStartAreStepsRefusedNotFailures) {
  // The residual refuses beyond q₀ > 0.5 while its minimum is at q₀ = 1: the solver must stop
  // honestly (not `converged`) and keep a finite trajectory.
  Model model(10, DoubleIntegrator{0.05});
  model.add_configuration_residual(1, [](const Vector<kNq>& q, ValueRef r, JacobianRef<kNq>* J) {
    r[0] = q[0] - 1.0;
    if (J) (*J)(0, 0) = 1.0;
    return q[0] <= 0.5;
  });
  model.set_control_weight(1e-3);
  Solver solver;
  const IlqrSummary s = solver.solve(model, State::Zero());
  EXPECT_NE(s.status, IlqrStatus::converged) << s.brief_report();
  for (const State& x : solver.states()) EXPECT_LE(x[0], 0.5);
}

TEST(IlqrOptions, DefaultsAreValidAndBadValuesAreNot) {
  EXPECT_TRUE(IlqrOptions{}.is_valid());
  IlqrOptions o;
  o.max_iterations = -1;
  EXPECT_FALSE(o.is_valid());
  o = IlqrOptions{};
  o.regularization_factor = 1.0;
  EXPECT_FALSE(o.is_valid());
  o = IlqrOptions{};
  o.initial_penalty = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(o.is_valid());
}

TEST(OcpModel, SetUpErrorsThrowClearly) {
  EXPECT_THROW(Model(-1, DoubleIntegrator{0.01}), std::invalid_argument);
  EXPECT_THROW(Model(5, DoubleIntegrator{0.0}), std::invalid_argument);
  Model model(5, DoubleIntegrator{0.01});
  const auto f = [](const Vector<kNq>& q, ValueRef r, JacobianRef<kNq>*) { r = q; };
  EXPECT_THROW(model.add_configuration_residual(0, f), std::invalid_argument);
  EXPECT_THROW(model.add_configuration_residual(2, f, NodeWeights{-1.0, 1.0}),
               std::invalid_argument);
  const int t = model.add_configuration_residual(2, f);
  EXPECT_THROW(model.set_configuration_weight(t, 6, 1.0), std::out_of_range);
  EXPECT_THROW(model.set_configuration_weight(t + 1, 0, 1.0), std::out_of_range);
  EXPECT_THROW(model.set_configuration_weight(t, 0, std::nan("")), std::invalid_argument);
  EXPECT_THROW(OcpModel<>(5, DoubleIntegrator{0.01}, 0), std::invalid_argument);
}

TEST(OcpModel, NodeIndexedTermsSeeTheirNode) {
  Model model(4, DoubleIntegrator{0.01});
  std::vector<int> seen;
  model.add_configuration_residual(
      1, [&seen](int node, const Vector<kNq>&, ValueRef r, JacobianRef<kNq>*) {
        seen.push_back(node);
        r[0] = 0.0;
      });
  Solver solver;
  IlqrOptions o;
  o.max_iterations = 0;
  solver.set_options(o);
  solver.solve(model, State::Zero());
  ASSERT_GE(seen.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(seen[k], k);
}

// ---- the diagonal state regularisation
// ------------------------------------------------------------

/// The nonlinear problem without its velocity term, plus ½σ Σ d(x − x̂)² either as the model's
/// diagonal regularisation or as the equivalent state residual diag(√d)(x − x̂) with weights σ.
struct Regularized {
  State reference{0.1, -0.4, 0.3, -0.2};
  State weights{0.5, 0.0, 2.0, 0.25};  // one coordinate left out
  NodeWeights scale{0.3, 4.0};

  Model model(int N, bool diagonal, Discretization discretization = Discretization::exact) const {
    Model m = nonlinear_model(N, discretization);
    m.set_state_weight(0, N, 0.0);  // switch the velocity term off
    for (int k = 0; k < N; ++k) m.set_state_weight(0, k, 0.0);
    if (diagonal) {
      m.set_state_regularization(reference, weights, scale);
    } else {
      m.add_state_residual(
          kNx,
          [this](const State& x, ValueRef r, JacobianRef<kNx>* J) {
            const State root = weights.cwiseSqrt();
            r = root.cwiseProduct(x - reference);
            if (J) *J = root.asDiagonal();
          },
          scale, "diag(sqrt d)(x - ref)");
    }
    return m;
  }
};

TEST(OcpModel, StateRegularizationGivesTheSolutionOfTheEquivalentStateResidual) {
  const Regularized p;
  for (const Discretization discretization :
       {Discretization::exact, Discretization::semi_implicit_euler}) {
    const int N = 12;
    const State x0(0.2, 0.9, -0.5, 0.3);
    const Model diagonal = p.model(N, true, discretization);
    const Model residual = p.model(N, false, discretization);
    Solver a, b;
    const IlqrSummary sa = a.solve(diagonal, x0), sb = b.solve(residual, x0);
    ASSERT_EQ(sa.status, IlqrStatus::converged) << sa.brief_report();
    ASSERT_EQ(sb.status, IlqrStatus::converged) << sb.brief_report();
    EXPECT_EQ(sa.iterations, sb.iterations);
    EXPECT_NEAR(sa.final_cost, sb.final_cost, 1e-12 * std::abs(sb.final_cost));
    for (int k = 0; k < N; ++k) {
      EXPECT_LT((a.controls()[k] - b.controls()[k]).cwiseAbs().maxCoeff(), 1e-12) << k;
      EXPECT_LT((a.gains()[k] - b.gains()[k]).cwiseAbs().maxCoeff(), 1e-12) << k;
    }
    for (int k = 0; k <= N; ++k)
      EXPECT_LT((a.states()[k] - b.states()[k]).cwiseAbs().maxCoeff(), 1e-12) << k;
    // The same cost along an arbitrary trajectory too, and a node-dependent scale.
    std::vector<Control> U(N);
    for (int k = 0; k < N; ++k) U[k] = Control(std::sin(0.4 * k), std::cos(0.9 * k));
    Model d2 = p.model(N, true, discretization), r2 = p.model(N, false, discretization);
    d2.set_state_regularization_scale(5, 7.0);
    r2.set_state_weight(1, 5, 7.0);
    Solver c, e;
    ASSERT_TRUE(c.set_controls(d2, U) && e.set_controls(r2, U));
    ASSERT_TRUE(c.compute_gains(d2, x0) && e.compute_gains(r2, x0));
    const double cost_c = c.trial_cost(d2, x0, 0.0), cost_e = e.trial_cost(r2, x0, 0.0);
    EXPECT_NEAR(cost_c, cost_e, 1e-12 * std::abs(cost_e));
    for (int k = 0; k < N; ++k)
      EXPECT_LT((c.cost_gradient()[k] - e.cost_gradient()[k]).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(OcpModel, StateRegularizationCostGradientMatchesFiniteDifferences) {
  const Regularized p;
  expect_cost_gradient_matches_finite_differences(
      p.model(6, true, Discretization::semi_implicit_euler), State(0.2, 0.9, -0.5, 0.3), 7);
}

TEST(OcpModel, StateRegularizationRejectsBadArguments) {
  Model model(5, DoubleIntegrator{0.01});
  const State ok = State::Constant(1.0);
  State nan = ok;
  nan[2] = std::nan("");
  State negative = ok;
  negative[1] = -1e-3;
  State inf = ok;
  inf[3] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(model.set_state_regularization(nan, ok), std::invalid_argument);
  EXPECT_THROW(model.set_state_regularization(inf, ok), std::invalid_argument);
  EXPECT_THROW(model.set_state_regularization(ok, nan), std::invalid_argument);
  EXPECT_THROW(model.set_state_regularization(ok, negative), std::invalid_argument);
  EXPECT_THROW(model.set_state_regularization(ok, inf), std::invalid_argument);
  EXPECT_THROW(model.set_state_regularization(ok, ok, NodeWeights{-1.0, 1.0}),
               std::invalid_argument);
  EXPECT_THROW(model.set_state_regularization(ok, ok, NodeWeights{1.0, std::nan("")}),
               std::invalid_argument);
  EXPECT_THROW(model.set_state_regularization_scale(0, 1.0), std::logic_error);  // none set
  EXPECT_FALSE(model.has_state_regularization());
  model.set_state_regularization(ok, ok, NodeWeights{0.5, 2.0});
  EXPECT_TRUE(model.has_state_regularization());
  EXPECT_EQ(model.state_regularization_scale().size(), 6u);
  EXPECT_EQ(model.state_regularization_scale().back(), 2.0);
  EXPECT_THROW(model.set_state_regularization_scale(6, 1.0), std::out_of_range);
  EXPECT_THROW(model.set_state_regularization_scale(-1, 1.0), std::out_of_range);
  EXPECT_THROW(model.set_state_regularization_scale(2, -1.0), std::invalid_argument);
  EXPECT_TRUE(model.check(State::Zero()).empty());
  // Dynamic sizes: a wrong length throws at set-up, the model stays as it was.
  OcpModel<> dynamic(5, DoubleIntegrator{0.01}, 2);
  EXPECT_THROW(dynamic.set_state_regularization(VectorXd::Zero(3), VectorXd::Ones(4)),
               std::invalid_argument);
  EXPECT_THROW(dynamic.set_state_regularization(VectorXd::Zero(4), VectorXd::Ones(5)),
               std::invalid_argument);
  EXPECT_FALSE(dynamic.has_state_regularization());
  dynamic.set_state_regularization(VectorXd::Zero(4), VectorXd::Ones(4));
  IlqrSolver<> solver;
  EXPECT_EQ(solver.solve(dynamic, VectorXd::Constant(4, 0.1)).status, IlqrStatus::converged);
}

}  // namespace
