#pragma once
/// Iterative LQR for OcpModel (paper eq. 26; docs/math/ilqr.md derives each step):
///
/// - Gauss–Newton costs: lₓₓ = JᵀWJ, so only first derivatives of the terms are needed.
/// - Backward pass: the Riccati recursion on Q = l + V'∘f, with Levenberg regularisation μI on
///   Q_uu (Tassa's quadratic schedule). For the double integrator A and B are never formed: Q is
///   assembled from the n_q × n_q blocks of V' (O(n_q²) per node instead of O(n_x³)).
/// - Control limits: each node's step solves a box QP (projected Newton, box_qp.hpp); clamped
///   controls get zero feedback rows (control-limited DDP).
/// - Forward pass: u = ū + αk + K(x − x̄), clamped to the limits, rolled out through the
///   dynamics; α = 1, ½, … accepted when actual ≥ min_decrease_ratio × expected decrease.
/// - State limits and equality constraints: an augmented-Lagrangian outer loop whose terms enter
///   the node costs as Gauss–Newton residuals (PHR form for the inequalities).
/// - Converged: the projected gradient of the total cost with respect to every control (from the
///   adjoint recursion λₖ = lₓ + Aᵀλₖ₊₁, ∂J/∂uₖ = l_u + Bᵀλₖ₊₁) is below tolerance and the
///   constraints are met — a KKT point, never a step-size stop.
///
/// MPC: `solve` starts from the solver's current controls (zero at first), so a tick is
/// `shift()` (drop the first node, repeat the last control) then `solve(model, x_measured, s)`
/// with a small max_iterations. The result holds x̄ₖ, ūₖ and the gains Kₖ: between solves a
/// fast loop applies u = ūₖ + Kₖ(x − x̄ₖ).
///
/// Never throws and allocates nothing per iteration once sized (the first solve of a model shape,
/// or `resize`); the terms' own code aside. Not thread-safe: one solver per thread.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "conga/optim/box_qp.hpp"
#include "conga/optim/ilqr_options.hpp"
#include "conga/optim/ilqr_summary.hpp"
#include "conga/optim/ocp_model.hpp"

namespace conga::optim {

template <int NQ = Eigen::Dynamic, int NX = state_size(NQ), int NU = NQ>
class IlqrSolver {
 public:
  using Model = OcpModel<NQ, NX, NU>;
  using State = Vector<NX>;
  using Control = Vector<NU>;
  using Configuration = Vector<NQ>;
  using StateMatrixType = StateMatrix<NX, NU>;
  using InputMatrixType = InputMatrix<NX, NU>;
  using GainMatrix = Eigen::Matrix<double, NU, NX>;
  using ControlMatrix = Eigen::Matrix<double, NU, NU>;

  explicit IlqrSolver(const IlqrOptions& options = IlqrOptions{}) : options_(options) {}

  [[nodiscard]] const IlqrOptions& options() const noexcept { return options_; }
  void set_options(const IlqrOptions& options) noexcept { options_ = options; }

  /// Sizes every buffer for `model` (the first solve does this too). Allocates.
  void resize(const Model& model) {
    const int N = model.horizon(), nx = model.state_size(), nu = model.control_size();
    const int nq = model.configuration_size();
    if (N == horizon_ && nx == nx_ && nu == nu_ && nq == nq_ && fits(model)) return;
    horizon_ = N;
    nx_ = nx;
    nu_ = nu;
    nq_ = nq;
    const auto n_nodes = static_cast<std::size_t>(std::max(N, 0) + 1);
    const auto n_steps = static_cast<std::size_t>(std::max(N, 0));
    x_.assign(n_nodes, State::Zero(nx));
    x_trial_ = x_;
    lx_.assign(n_nodes, State::Zero(nx));
    lxx_.assign(n_nodes, StateMatrixType::Zero(nx, nx));
    u_.assign(n_steps, Control::Zero(nu));
    u_trial_ = u_;
    k_.assign(n_steps, Control::Zero(nu));
    gradient_.assign(n_steps, Control::Zero(nu));
    K_.assign(n_steps, GainMatrix::Zero(nu, nx));
    if (!model.has_double_integrator()) {
      A_.assign(n_steps, StateMatrixType::Zero(nx, nx));
      B_.assign(n_steps, InputMatrixType::Zero(nx, nu));
    } else {
      A_.clear();
      B_.clear();
    }
    // Scratch for the stacked terms of one node.
    int rows_q = 0, rows_x = 0, rows_c = 0;
    for (const auto& t : model.configuration_terms()) rows_q += t.rows;
    for (const auto& t : model.state_terms()) rows_x += t.rows;
    for (const auto& t : model.constraint_terms()) rows_c += t.rows;
    rq_.resize(rows_q);
    Jq_.resize(rows_q, nq);
    rx_.resize(rows_x);
    Jx_.resize(rows_x, nx);
    rc_.resize(rows_c);
    force_.resize(rows_c);
    Jc_.resize(rows_c, nq);
    constraint_rows_ = rows_c;
    configuration_rows_ = rows_q;
    state_rows_ = rows_x;
    equality_multipliers_.assign(n_nodes, Eigen::VectorXd::Zero(rows_c));
    lower_multipliers_.assign(n_nodes, State::Zero(nx));
    upper_multipliers_.assign(n_nodes, State::Zero(nx));
    q_.resize(nq);
    Vx_.resize(nx);
    Vxx_.resize(nx, nx);
    Qx_.resize(nx);
    Qxx_.resize(nx, nx);
    Qu_.resize(nu);
    Quu_.resize(nu, nu);
    Quu_regularized_.resize(nu, nu);
    Qux_.resize(nu, nx);
    work_ux_.resize(nu, nx);
    adjoint_.resize(nx);
    adjoint_next_.resize(nx);
    gradient_u_.resize(nu);
    lower_delta_.resize(nu);
    upper_delta_.resize(nu);
    box_qp_.resize(nu, nx);
    has_solution_ = false;
  }

  /// Sets the controls the next solve starts from (e.g. a warm start); sizes the solver.
  /// Returns false (and changes nothing) if the count or sizes do not match the model.
  bool set_controls(const Model& model, const std::vector<Control>& controls) {
    if (static_cast<int>(controls.size()) != model.horizon()) return false;
    for (const Control& u : controls)
      if (u.size() != model.control_size()) return false;
    resize(model);
    for (std::size_t k = 0; k < u_.size(); ++k) u_[k] = controls[k];
    return true;
  }

  /// MPC warm start: drops node 0 of the last solution and repeats the last control (and its
  /// gains and multipliers) at the end. No allocation.
  void shift() {
    if (u_.empty()) return;
    const auto rotate_left = [](auto& v) {
      std::rotate(v.begin(), v.begin() + 1, v.end());
      if (v.size() >= 2) v.back() = v[v.size() - 2];
    };
    rotate_left(u_);
    rotate_left(x_);
    rotate_left(K_);
    rotate_left(k_);
    rotate_left(equality_multipliers_);
    rotate_left(lower_multipliers_);
    rotate_left(upper_multipliers_);
  }

  /// Minimises `model` from x₀, starting from the current controls. Never throws.
  IlqrSummary solve(const Model& model, const State& x0) {
    IlqrSummary summary;
    solve(model, x0, summary);
    return summary;
  }

  /// As above, with a warm start `controls` (N entries); bad_input if it does not fit.
  void solve(const Model& model,
             const State& x0,
             const std::vector<Control>& controls,
             IlqrSummary& summary) {
    summary.reset();
    if (!set_controls(model, controls)) {
      summary.message = "the warm start has the wrong number or size of controls";
      return;
    }
    solve(model, x0, summary);
  }

  /// As above, into a caller-owned summary whose history storage is reused.
  void solve(const Model& model, const State& x0, IlqrSummary& summary);

  /// Rolls out the current controls from x₀ (open loop), linearises there and runs one backward
  /// pass: afterwards states(), gains() and feedforward() belong to that trajectory, and
  /// cost_gradient() holds ∂J/∂uₖ. For a fast loop that wants gains at the returned solution,
  /// and for diagnostics. False (nothing usable) on bad input or a numerical failure.
  bool compute_gains(const Model& model, const State& x0) {
    if (!options_.is_valid() || !model.check(x0).empty()) return false;
    resize(model);
    augmented_ = model.constrained();
    if (rho_ <= 0.0 && augmented_) rho_ = options_.initial_penalty;
    has_solution_ = false;
    double merit = 0.0, plain = 0.0;
    if (!rollout(model, x0, 0.0, merit, plain)) return false;
    x_.swap(x_trial_);
    u_.swap(u_trial_);
    has_solution_ = true;
    if (!linearize(model)) return false;
    (void)projected_gradient(model);
    return backward_pass(model);
  }

  /// Merit (cost plus augmented-Lagrangian terms) of the roll-out u = ū + αk + K(x − x̄) with
  /// the current gains, and the decrease the last backward pass predicts for it. NaN if the
  /// roll-out fails. For tests of the line search.
  double trial_cost(const Model& model, const State& x0, double alpha) {
    double merit = 0.0, plain = 0.0;
    if (!rollout(model, x0, alpha, merit, plain)) return std::numeric_limits<double>::quiet_NaN();
    return merit;
  }
  [[nodiscard]] double predicted_decrease(double alpha) const noexcept {
    return -(alpha * expected_linear_ + alpha * alpha * expected_quadratic_);
  }
  /// ∂J/∂uₖ of the total cost (merit) at the trajectory of the last linearisation.
  [[nodiscard]] const std::vector<Control>& cost_gradient() const noexcept { return gradient_; }

  // ---- the solution (valid after a solve that did not return bad_input) ---------------------
  [[nodiscard]] const std::vector<State>& states() const noexcept { return x_; }
  [[nodiscard]] const std::vector<Control>& controls() const noexcept { return u_; }
  /// Kₖ of u = ūₖ + Kₖ(x − x̄ₖ) (n_u × n_x), from the last backward pass.
  [[nodiscard]] const std::vector<GainMatrix>& gains() const noexcept { return K_; }
  /// The feed-forward steps kₖ of the last backward pass (zero-length steps at convergence).
  [[nodiscard]] const std::vector<Control>& feedforward() const noexcept { return k_; }
  /// The control law of node k at state x: ūₖ + Kₖ(x − x̄ₖ), clamped to the model's limits.
  /// Throws std::out_of_range unless 0 ≤ k < controls().size().
  template <class Out>
  void control_law(const Model& model, int k, const State& x, Out& u) const {
    check_node(k, u_.size(), "control_law");
    u = u_[static_cast<std::size_t>(k)];
    u.noalias() += K_[static_cast<std::size_t>(k)] * (x - x_[static_cast<std::size_t>(k)]);
    if (model.has_control_limits())
      u = u.cwiseMax(model.control_lower()).cwiseMin(model.control_upper());
  }
  /// Equality-constraint multipliers of node k (stacked rows of all constraint terms). Throws
  /// std::out_of_range for a k outside the last solve's nodes.
  [[nodiscard]] const Eigen::VectorXd& equality_multipliers(int k) const {
    check_node(k, equality_multipliers_.size(), "equality_multipliers");
    return equality_multipliers_[static_cast<std::size_t>(k)];
  }

 private:
  static void check_node(int k, std::size_t count, const char* where) {
    if (k < 0 || static_cast<std::size_t>(k) >= count) node_out_of_range(k, count, where);
  }
  // Out of line and built by appending: g++ 12's -Warray-bounds misfires on an inlined
  // "literal" + std::string chain here.
  [[noreturn, gnu::noinline, gnu::cold]] static void node_out_of_range(int k,
                                                                       std::size_t count,
                                                                       const char* where) {
    std::string message = "conga::optim::IlqrSolver::";
    message += where;
    message += ": node ";
    message += std::to_string(k);
    message += " of ";
    message += std::to_string(count);
    throw std::out_of_range(message);
  }

  [[nodiscard]] bool fits(const Model& model) const {
    int rows_q = 0, rows_x = 0, rows_c = 0;
    for (const auto& t : model.configuration_terms()) rows_q += t.rows;
    for (const auto& t : model.state_terms()) rows_x += t.rows;
    for (const auto& t : model.constraint_terms()) rows_c += t.rows;
    return rows_q == configuration_rows_ && rows_x == state_rows_ && rows_c == constraint_rows_ &&
           (model.has_double_integrator() || A_.size() == u_.size());
  }

  /// Writes √wᵢ rᵢ (and, with derivatives, √wᵢ Jᵢ) of the terms active at node k, evaluated at
  /// v, one below the other into r / J. Returns the rows written, or −1 if a term refused.
  template <int N>
  static Eigen::Index stack_terms(const std::vector<OcpTerm<N>>& terms,
                                  int k,
                                  const Vector<N>& v,
                                  bool derivatives,
                                  Eigen::VectorXd& r,
                                  StackedJacobian<N>& J) {
    const auto node = static_cast<std::size_t>(k);
    Eigen::Index row = 0;
    for (const auto& term : terms) {
      const double w = term.weights[node];
      if (w == 0.0) continue;
      ValueRef value = r.segment(row, term.rows);
      bool ok;
      if (derivatives) {
        JacobianRef<N> block = J.middleRows(row, term.rows);
        block.setZero();
        ok = term.evaluate(k, v, value, &block);
        block *= std::sqrt(w);
      } else {
        ok = term.evaluate(k, v, value, nullptr);
      }
      if (!ok) return -1;
      value *= std::sqrt(w);
      row += term.rows;
    }
    return row;
  }

  /// Cost of node k at (x, u) (u ignored at the terminal node), with the augmented-Lagrangian
  /// terms when `augmented`; if `derivatives`, also lx_[k], lxx_[k] (the control part is
  /// diag(R), added in the backward pass). False if a term refused or is not finite.
  bool node_cost(const Model& model,
                 int k,
                 const State& x,
                 const Control* u,
                 bool derivatives,
                 double& cost,
                 double* plain_cost);

  /// Rolls out u = ū + αk + K(x − x̄) from x₀ into x_trial_/u_trial_; the merit into `cost`.
  bool rollout(const Model& model, const State& x0, double alpha, double& cost, double& plain);
  /// Derivatives at (x_, u_) and, for general dynamics, A_, B_.
  bool linearize(const Model& model);
  /// ∂J/∂u from the adjoint recursion; returns the projected ∞-norm.
  double projected_gradient(const Model& model);
  /// Riccati recursion with regularisation mu_; false if some Q_uu + μI is not positive
  /// definite on its free controls.
  bool backward_pass(const Model& model);
  /// c of every constraint term at node k of x_ into rc_ (rows of terms inactive there: 0).
  /// False if a term refused or is not finite.
  bool constraint_values(const Model& model, int k) {
    const auto node = static_cast<std::size_t>(k);
    q_ = x_[node].head(nq_);
    Eigen::Index row = 0;
    for (const auto& term : model.constraint_terms()) {
      ValueRef c = rc_.segment(row, term.rows);
      row += term.rows;
      if (term.weights[node] == 0.0) {
        c.setZero();
        continue;
      }
      if (!term.evaluate(k, q_, c, nullptr) || !c.allFinite()) return false;
    }
    return true;
  }
  /// Worst constraint violation along x_.
  double constraint_violation(const Model& model);
  /// λ ← λ + ρc, μ ← max(0, μ + ρg) along x_.
  void update_multipliers(const Model& model);

  void increase_regularization() {
    delta_ = std::max(options_.regularization_factor, delta_ * options_.regularization_factor);
    mu_ = std::max(options_.min_regularization, mu_ * delta_);
  }
  void decrease_regularization() {
    delta_ =
        std::min(1.0 / options_.regularization_factor, delta_ / options_.regularization_factor);
    mu_ *= delta_;
    if (mu_ < options_.min_regularization) mu_ = 0.0;
  }

  IlqrOptions options_;
  int horizon_ = -1, nx_ = -1, nu_ = -1, nq_ = -1;
  int configuration_rows_ = 0, state_rows_ = 0, constraint_rows_ = 0;
  bool has_solution_ = false;
  bool augmented_ = false;
  double mu_ = 0.0, delta_ = 1.0, rho_ = 0.0;
  double expected_linear_ = 0.0, expected_quadratic_ = 0.0;

  std::vector<State> x_, x_trial_, lx_;
  std::vector<StateMatrixType> lxx_, A_;
  std::vector<InputMatrixType> B_;
  std::vector<Control> u_, u_trial_, k_, gradient_;
  std::vector<GainMatrix> K_;
  std::vector<Eigen::VectorXd> equality_multipliers_;
  std::vector<State> lower_multipliers_, upper_multipliers_;

  Eigen::VectorXd rq_, rx_, rc_, force_;
  StackedJacobian<NQ> Jq_, Jc_;
  StackedJacobian<NX> Jx_;
  Configuration q_;
  State Vx_, Qx_, adjoint_, adjoint_next_;
  StateMatrixType Vxx_, Qxx_;
  Control Qu_, gradient_u_, lower_delta_, upper_delta_;
  ControlMatrix Quu_, Quu_regularized_;
  GainMatrix Qux_, work_ux_;
  BoxQp<NU> box_qp_;
};

// ---- implementation ---------------------------------------------------------------------------

template <int NQ, int NX, int NU>
bool IlqrSolver<NQ, NX, NU>::node_cost(const Model& model,
                                       int k,
                                       const State& x,
                                       const Control* u,
                                       bool derivatives,
                                       double& cost,
                                       double* plain_cost) {
  const auto node = static_cast<std::size_t>(k);
  State* lx = derivatives ? &lx_[node] : nullptr;
  StateMatrixType* lxx = derivatives ? &lxx_[node] : nullptr;
  if (derivatives) {
    lx->setZero();
    lxx->setZero();
  }
  double value = 0.0;
  q_ = x.head(nq_);
  // Configuration terms, then state terms, each stacked with √w so that one rank update gives
  // JᵀWJ (the lower triangle only: half the work; a non-finite entry of J shows on its diagonal).
  const Eigen::Index rows_q =
      stack_terms(model.configuration_terms(), k, q_, derivatives, rq_, Jq_);
  if (rows_q < 0) return false;
  if (rows_q > 0) {
    const auto r = rq_.head(rows_q);
    if (!r.allFinite()) return false;
    value += 0.5 * r.squaredNorm();
    if (derivatives) {
      const auto J = Jq_.topRows(rows_q);
      lx->head(nq_).noalias() += J.transpose() * r;
      lxx->topLeftCorner(nq_, nq_).template selfadjointView<Eigen::Lower>().rankUpdate(
          J.transpose());
      if (!lxx->diagonal().head(nq_).allFinite()) return false;
    }
  }
  const Eigen::Index rows_x = stack_terms(model.state_terms(), k, x, derivatives, rx_, Jx_);
  if (rows_x < 0) return false;
  if (rows_x > 0) {
    const auto r = rx_.head(rows_x);
    if (!r.allFinite()) return false;
    value += 0.5 * r.squaredNorm();
    if (derivatives) {
      const auto J = Jx_.topRows(rows_x);
      lx->noalias() += J.transpose() * r;
      lxx->template selfadjointView<Eigen::Lower>().rankUpdate(J.transpose());
      if (!lxx->diagonal().allFinite()) return false;
    }
  }
  // Diagonal state regularisation ½σ Σ d(x − x̂)²: O(n_x), no Jacobian (x, x̂, d are finite).
  if (model.has_state_regularization()) {
    const double sigma = model.state_regularization_scale()[node];
    if (sigma != 0.0) {
      const auto e = x - model.state_reference();
      const State& d = model.state_regularization_weights();
      value += 0.5 * sigma * d.dot(e.cwiseAbs2());
      if (derivatives) {
        lx->noalias() += sigma * d.cwiseProduct(e);
        lxx->diagonal().noalias() += sigma * d;
      }
    }
  }
  if (derivatives) {  // mirror the lower triangle the rank updates wrote (n_q × n_q without
                      // state terms at this node: the rest of lₓₓ is zero or diagonal)
    const Eigen::Index mirrored = rows_x > 0 ? nx_ : nq_;
    for (Eigen::Index j = 1; j < mirrored; ++j)
      for (Eigen::Index i = 0; i < j; ++i) (*lxx)(i, j) = (*lxx)(j, i);
  }
  if (u != nullptr) value += 0.5 * model.control_weight().dot(u->cwiseAbs2());
  if (plain_cost != nullptr) *plain_cost += value;

  // Augmented-Lagrangian terms (nodes ≥ 1): λᵀc + ½ρ‖c‖² and (‖max(0, μ + ρg)‖² − ‖μ‖²)/2ρ.
  if (augmented_ && k >= 1) {
    if (constraint_rows_ > 0) {
      Eigen::Index row = 0;
      bool any = false;
      for (const auto& term : model.constraint_terms()) {
        ValueRef c = rc_.segment(row, term.rows);
        if (term.weights[node] == 0.0) {
          c.setZero();
          if (derivatives) Jc_.middleRows(row, term.rows).setZero();
          row += term.rows;
          continue;
        }
        any = true;
        bool ok;
        if (derivatives) {
          JacobianRef<NQ> J = Jc_.middleRows(row, term.rows);
          J.setZero();
          ok = term.evaluate(k, q_, c, &J);
        } else {
          ok = term.evaluate(k, q_, c, nullptr);
        }
        if (!ok) return false;
        row += term.rows;
      }
      if (any) {
        if (!rc_.allFinite()) return false;
        const Eigen::VectorXd& lambda = equality_multipliers_[node];
        value += lambda.dot(rc_) + 0.5 * rho_ * rc_.squaredNorm();
        if (derivatives) {
          if (!Jc_.allFinite()) return false;
          // ∇ = Aᵀ(λ + ρc), Gauss–Newton Hessian ρAᵀA, as (√ρA)ᵀ((λ + ρc)/√ρ) and (√ρA)ᵀ(√ρA)
          // so that no temporary is allocated.
          const double root = std::sqrt(rho_);
          Jc_ *= root;
          force_ = (lambda + rho_ * rc_) / root;
          lx->head(nq_).noalias() += Jc_.transpose() * force_;
          lxx->topLeftCorner(nq_, nq_).noalias() += Jc_.transpose() * Jc_;
        }
      }
    }
    if (model.has_state_limits()) {
      const State& lower = model.state_lower();
      const State& upper = model.state_upper();
      for (int i = 0; i < nx_; ++i) {
        // g = lower − x ≤ 0 and g = x − upper ≤ 0, each with its own multiplier.
        if (std::isfinite(lower[i])) {
          const double m = lower_multipliers_[node][i];
          const double shifted = std::max(0.0, m + rho_ * (lower[i] - x[i]));
          value += (shifted * shifted - m * m) / (2.0 * rho_);
          if (derivatives && shifted > 0.0) {
            (*lx)[i] -= shifted;
            (*lxx)(i, i) += rho_;
          }
        }
        if (std::isfinite(upper[i])) {
          const double m = upper_multipliers_[node][i];
          const double shifted = std::max(0.0, m + rho_ * (x[i] - upper[i]));
          value += (shifted * shifted - m * m) / (2.0 * rho_);
          if (derivatives && shifted > 0.0) {
            (*lx)[i] += shifted;
            (*lxx)(i, i) += rho_;
          }
        }
      }
    }
  }
  if (!std::isfinite(value)) return false;
  cost += value;
  return true;
}

template <int NQ, int NX, int NU>
bool IlqrSolver<NQ, NX, NU>::rollout(
    const Model& model, const State& x0, double alpha, double& cost, double& plain) {
  cost = 0.0;
  plain = 0.0;
  x_trial_[0] = x0;
  const bool limited = model.has_control_limits();
  for (int k = 0; k < horizon_; ++k) {
    const auto n = static_cast<std::size_t>(k);
    Control& u = u_trial_[n];
    u = u_[n];
    if (alpha != 0.0 || has_solution_) {
      u += alpha * k_[n];
      u.noalias() += K_[n] * (x_trial_[n] - x_[n]);
    }
    if (limited) u = u.cwiseMax(model.control_lower()).cwiseMin(model.control_upper());
    if (!u.allFinite()) return false;
    if (!node_cost(model, k, x_trial_[n], &u, false, cost, &plain)) return false;
    if (!model.step(x_trial_[n], u, x_trial_[n + 1], nullptr, nullptr)) return false;
    if (!x_trial_[n + 1].allFinite()) return false;
  }
  return node_cost(model, horizon_, x_trial_.back(), nullptr, false, cost, &plain);
}

template <int NQ, int NX, int NU>
bool IlqrSolver<NQ, NX, NU>::linearize(const Model& model) {
  double cost = 0.0;
  for (int k = 0; k <= horizon_; ++k) {
    const auto n = static_cast<std::size_t>(k);
    if (!node_cost(model, k, x_[n], k < horizon_ ? &u_[n] : nullptr, true, cost, nullptr))
      return false;
    if (k < horizon_ && !model.has_double_integrator()) {
      if (!model.step(x_[n], u_[n], x_trial_[n + 1], &A_[n], &B_[n])) return false;
      if (!A_[n].allFinite() || !B_[n].allFinite()) return false;
    }
  }
  return true;
}

template <int NQ, int NX, int NU>
double IlqrSolver<NQ, NX, NU>::projected_gradient(const Model& model) {
  const bool structured = model.has_double_integrator();
  const int n = nq_;
  const double h = model.double_integrator().dt, b = model.double_integrator().position_gain();
  adjoint_ = lx_.back();
  double worst = 0.0;
  for (int k = horizon_ - 1; k >= 0; --k) {
    const auto s = static_cast<std::size_t>(k);
    // ∂J/∂uₖ = l_u + Bᵀλₖ₊₁, then λₖ = lₓ + Aᵀλₖ₊₁.
    gradient_u_ = model.control_weight().cwiseProduct(u_[s]);
    if (structured) {
      gradient_u_ += b * adjoint_.head(n) + h * adjoint_.tail(n);
      adjoint_next_ = lx_[s];
      adjoint_next_.head(n) += adjoint_.head(n);
      adjoint_next_.tail(n) += h * adjoint_.head(n) + adjoint_.tail(n);
    } else {
      gradient_u_.noalias() += B_[s].transpose() * adjoint_;
      adjoint_next_ = lx_[s];
      adjoint_next_.noalias() += A_[s].transpose() * adjoint_;
    }
    adjoint_.swap(adjoint_next_);
    gradient_[s] = gradient_u_;
    for (int i = 0; i < nu_; ++i) {
      double moved = u_[s][i] - gradient_u_[i];
      if (model.has_control_limits())
        moved = std::clamp(moved, model.control_lower()[i], model.control_upper()[i]);
      worst = std::max(worst, std::abs(u_[s][i] - moved));
    }
  }
  return worst;
}

template <int NQ, int NX, int NU>
bool IlqrSolver<NQ, NX, NU>::backward_pass(const Model& model) {
  const bool structured = model.has_double_integrator();
  const bool limited = model.has_control_limits();
  const int n = nq_;
  const double h = model.double_integrator().dt, b = model.double_integrator().position_gain();
  Vx_ = lx_.back();
  Vxx_ = lxx_.back();
  expected_linear_ = expected_quadratic_ = 0.0;
  for (int k = horizon_ - 1; k >= 0; --k) {
    const auto s = static_cast<std::size_t>(k);
    const Control& u = u_[s];
    if (structured) {
      // A = [I hI; 0 I], B = [bI; hI]; V' = [P S; Sᵀ W] in n_q × n_q blocks.
      const auto P = Vxx_.topLeftCorner(n, n);
      const auto S = Vxx_.topRightCorner(n, n);
      const auto W = Vxx_.bottomRightCorner(n, n);
      const auto vq = Vx_.head(n);
      const auto vv = Vx_.tail(n);
      Qx_ = lx_[s];
      Qx_.head(n) += vq;
      Qx_.tail(n) += h * vq + vv;
      Qu_.noalias() = b * vq + h * vv;
      Qxx_ = lxx_[s];
      Qxx_.topLeftCorner(n, n) += P;
      Qxx_.topRightCorner(n, n) += h * P + S;
      Qxx_.bottomRightCorner(n, n) += (h * h) * P + h * (S + S.transpose()) + W;
      Qxx_.bottomLeftCorner(n, n) = Qxx_.topRightCorner(n, n).transpose();
      Qux_.leftCols(n) = b * P + h * S.transpose();
      Qux_.rightCols(n) = (b * h) * P + b * S + (h * h) * S.transpose() + h * W;
      Quu_ = (b * b) * P + (b * h) * (S + S.transpose()) + (h * h) * W;
    } else {
      const StateMatrixType& A = A_[s];
      const InputMatrixType& B = B_[s];
      Qx_ = lx_[s];
      Qx_.noalias() += A.transpose() * Vx_;
      Qu_.noalias() = B.transpose() * Vx_;
      // Vxx_ is used as V' here and overwritten with Vₖ below; work_ux_ = BᵀV'.
      work_ux_.noalias() = B.transpose() * Vxx_;
      Qux_.noalias() = work_ux_ * A;
      Quu_.noalias() = work_ux_ * B;
      Qxx_ = lxx_[s];
      Qxx_.noalias() += A.transpose() * (Vxx_ * A);
    }
    Qu_ += model.control_weight().cwiseProduct(u);
    Quu_.diagonal() += model.control_weight();
    Quu_regularized_ = Quu_;
    Quu_regularized_.diagonal().array() += mu_;

    Control& kff = k_[s];
    bool ok;
    if (limited) {
      lower_delta_ = model.control_lower() - u;
      upper_delta_ = model.control_upper() - u;
      if (!has_solution_ || !kff.allFinite()) kff.setZero();
      ok = box_qp_.solve(Quu_regularized_, Qu_, lower_delta_, upper_delta_, kff,
                         options_.box_qp_max_iterations, options_.box_qp_tolerance);
    } else {
      ok = box_qp_.solve_unconstrained(Quu_regularized_, Qu_, kff);
    }
    if (!ok || !kff.allFinite()) return false;
    box_qp_.gains(Qux_, K_[s]);
    const GainMatrix& K = K_[s];

    expected_linear_ += kff.dot(Qu_);
    expected_quadratic_ += 0.5 * kff.dot(Quu_ * kff);
    // Vₖ with the unregularised Q_uu: Vx = Qx + Kᵀ(Q_uu k + Q_u) + Q_uxᵀk,
    // Vxx = Qxx + Kᵀ(Q_uu K + Q_ux) + Q_uxᵀK.
    Qu_.noalias() += Quu_ * kff;
    Vx_ = Qx_;
    Vx_.noalias() += K.transpose() * Qu_;
    Vx_.noalias() += Qux_.transpose() * kff;
    // Qxx + KᵀQuuK + KᵀQux + QuxᵀK = Qxx + sym(Kᵀ(Quu K + 2 Qux)): one n_x × n_u × n_x product.
    work_ux_ = 2.0 * Qux_;
    work_ux_.noalias() += Quu_ * K;
    Vxx_ = Qxx_;
    Vxx_.noalias() += K.transpose() * work_ux_;
    Vxx_ = 0.5 * (Vxx_ + Vxx_.transpose()).eval();
    if (!Vx_.allFinite() || !Vxx_.allFinite()) return false;
  }
  return true;
}

template <int NQ, int NX, int NU>
double IlqrSolver<NQ, NX, NU>::constraint_violation(const Model& model) {
  double worst = 0.0;
  for (int k = 1; k <= horizon_; ++k) {
    const auto node = static_cast<std::size_t>(k);
    const State& x = x_[node];
    if (constraint_rows_ > 0) {
      if (!constraint_values(model, k)) return std::numeric_limits<double>::infinity();
      worst = std::max(worst, rc_.cwiseAbs().maxCoeff());
    }
    if (model.has_state_limits()) {
      worst = std::max(worst, (model.state_lower() - x).maxCoeff());
      worst = std::max(worst, (x - model.state_upper()).maxCoeff());
    }
  }
  return worst;
}

template <int NQ, int NX, int NU>
void IlqrSolver<NQ, NX, NU>::update_multipliers(const Model& model) {
  for (int k = 1; k <= horizon_; ++k) {
    const auto node = static_cast<std::size_t>(k);
    const State& x = x_[node];
    if (constraint_rows_ > 0 && constraint_values(model, k))
      equality_multipliers_[node] += rho_ * rc_;  // inactive rows are 0 in rc_
    if (model.has_state_limits()) {
      for (int i = 0; i < nx_; ++i) {
        double& lo = lower_multipliers_[node][i];
        double& hi = upper_multipliers_[node][i];
        if (std::isfinite(model.state_lower()[i]))
          lo = std::max(0.0, lo + rho_ * (model.state_lower()[i] - x[i]));
        if (std::isfinite(model.state_upper()[i]))
          hi = std::max(0.0, hi + rho_ * (x[i] - model.state_upper()[i]));
      }
    }
  }
}

template <int NQ, int NX, int NU>
void IlqrSolver<NQ, NX, NU>::solve(const Model& model, const State& x0, IlqrSummary& summary) {
  summary.reset();
  if (!options_.is_valid()) {
    summary.message = "invalid options";
    return;
  }
  if (const std::string_view problem = model.check(x0); !problem.empty()) {
    summary.message = problem;
    return;
  }
  resize(model);
  for (const Control& u : u_)
    if (!u.allFinite()) {
      summary.message = "the warm-start controls are not finite";
      return;
    }
  summary.reserve(options_.max_iterations);
  const IlqrOptions& o = options_;
  augmented_ = model.constrained();
  rho_ = augmented_ ? o.initial_penalty : 0.0;
  mu_ = o.initial_regularization;
  delta_ = 1.0;

  // The start: roll out the current controls open loop (the previous gains are not trusted
  // against a new x₀ in general, so α = 0 with K = 0 here).
  has_solution_ = false;
  double merit = 0.0, plain = 0.0;
  if (model.has_control_limits())
    for (Control& u : u_) u = u.cwiseMax(model.control_lower()).cwiseMin(model.control_upper());
  if (!rollout(model, x0, 0.0, merit, plain)) {
    summary.status = IlqrStatus::numerical_failure;
    summary.message = "a term or the dynamics refused or was not finite along the start roll-out";
    return;
  }
  x_.swap(x_trial_);
  u_.swap(u_trial_);
  has_solution_ = true;
  for (GainMatrix& K : K_) K.setZero();
  for (Control& k : k_) k.setZero();
  summary.initial_cost = plain;
  summary.record(merit);

  double violation = augmented_ ? constraint_violation(model) : 0.0;
  double previous_violation = violation;
  int inner_iterations = 0;
  summary.status = IlqrStatus::max_iterations;
  summary.message = "iteration limit";
  while (true) {
    // The budget is spent: the returned trajectory needs no further linearisation (its
    // gradient is reported from the one before the last step).
    if (summary.iterations >= o.max_iterations && summary.iterations > 0) break;
    if (!linearize(model)) {
      summary.status = IlqrStatus::numerical_failure;
      summary.message = "a derivative was not finite at the current trajectory";
      break;
    }
    const double gradient = projected_gradient(model);
    summary.gradient_norm = gradient;
    const bool met = violation <= o.constraint_tolerance;
    if (gradient <= o.gradient_tolerance && met) {
      summary.status = IlqrStatus::converged;
      summary.message = "gradient";
      break;
    }
    // Augmented Lagrangian: end of an inner round → update multipliers, maybe the penalty.
    if (augmented_ &&
        (gradient <= o.inner_gradient_tolerance || inner_iterations >= o.inner_max_iterations)) {
      if (summary.outer_iterations > o.max_iterations + 32) break;  // a bound, whatever happens
      ++summary.outer_iterations;
      inner_iterations = 0;
      if (!met) {
        update_multipliers(model);
        if (violation > 0.25 * previous_violation) {
          if (rho_ >= o.max_penalty) {
            summary.status = IlqrStatus::infeasible;
            summary.message = "constraints still violated at the maximum penalty";
            break;
          }
          rho_ = std::min(o.max_penalty, rho_ * o.penalty_increase_factor);
        }
        previous_violation = violation;
        has_solution_ = true;
        if (!rollout(model, x0, 0.0, merit, plain)) {
          summary.status = IlqrStatus::numerical_failure;
          summary.message = "the trajectory stopped being evaluable after a multiplier update";
          break;
        }
        continue;  // relinearise with the new multipliers
      }
    }
    if (summary.iterations >= o.max_iterations) break;

    // Backward pass, raising μ until every Q_uu + μI is positive definite.
    bool factored = backward_pass(model);
    while (!factored) {
      ++summary.backward_failures;
      increase_regularization();
      if (mu_ > o.max_regularization) break;
      factored = backward_pass(model);
    }
    if (!factored) {
      summary.status = IlqrStatus::stalled;
      summary.message = "Q_uu not positive definite at the maximum regularisation";
      break;
    }
    ++summary.iterations;
    ++inner_iterations;
    const double expected_full = -(expected_linear_ + expected_quadratic_);
    summary.expected_decrease = expected_full;

    // Line search on actual vs expected decrease.
    bool accepted = false;
    double trial_merit = 0.0, trial_plain = 0.0;
    for (double alpha = 1.0; alpha >= o.min_step; alpha *= 0.5) {
      if (!rollout(model, x0, alpha, trial_merit, trial_plain)) continue;
      const double expected = -(alpha * expected_linear_ + alpha * alpha * expected_quadratic_);
      const double actual = merit - trial_merit;
      if (expected > 0.0 ? actual >= o.min_decrease_ratio * expected : actual > 0.0) {
        accepted = true;
        summary.last_step = alpha;
        break;
      }
    }
    if (accepted) {
      x_.swap(x_trial_);
      u_.swap(u_trial_);
      merit = trial_merit;
      plain = trial_plain;
      ++summary.accepted_steps;
      decrease_regularization();
      if (augmented_) violation = constraint_violation(model);
    } else {
      // No step helps: if the model predicts less than rounding, this is as far as the
      // arithmetic goes (accepted as converged only with a nearly vanishing gradient).
      if (expected_full <= o.rounding_tolerance * std::max(1.0, std::abs(merit)) &&
          gradient <= 1e3 * o.gradient_tolerance && met) {
        summary.status = IlqrStatus::converged;
        summary.message = "no decrease possible: predicted decrease below rounding";
        summary.record(merit);
        break;
      }
      increase_regularization();
      if (mu_ > o.max_regularization) {
        summary.status = IlqrStatus::stalled;
        summary.message = "no step decreases the cost at the maximum regularisation";
        break;
      }
    }
    summary.record(merit);
  }
  summary.final_cost = plain;
  summary.constraint_violation = violation;
  summary.regularization = mu_;
  summary.penalty = rho_;
  int active = 0;
  if (model.has_control_limits())
    for (const Control& u : u_)
      for (int i = 0; i < nu_; ++i)
        if (u[i] <= model.control_lower()[i] || u[i] >= model.control_upper()[i]) ++active;
  summary.active_control_limits = active;
}

// The problem sizes conga::precompiled compiles the iLQR solver and its model for: the dual-arm
// MPC of eq. 26 (14 joints, state 28: conga::sim's plate controller) and run-time sizes (any
// other problem, at the cost of heap-sized blocks). Each size costs the library ~20 s of
// compiler time, so fixed sizes are added only where a component uses them. One list for the
// declarations below and src/precompiled/ilqr.cpp.
#define CONGA_OPTIM_PRECOMPILED_ILQR_SIZES(X) \
  X(14, 28, 14) X(Eigen::Dynamic, Eigen::Dynamic, Eigen::Dynamic)

#if defined(CONGA_PRECOMPILED)
// A program linking conga::precompiled does not compile the solver's passes for these sizes: with
// fixed 28 x 28 blocks, the backward and forward passes are the largest instantiation of a
// dual-arm MPC program (docs/benchmarks.md, compile time).
#define CONGA_OPTIM_EXTERN_ILQR(NQ, NX, NU)   \
  extern template class OcpModel<NQ, NX, NU>; \
  extern template class IlqrSolver<NQ, NX, NU>;
CONGA_OPTIM_PRECOMPILED_ILQR_SIZES(CONGA_OPTIM_EXTERN_ILQR)
#undef CONGA_OPTIM_EXTERN_ILQR
#endif

}  // namespace conga::optim
