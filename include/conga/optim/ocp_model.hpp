#pragma once
/// A discrete-time optimal control problem (paper eq. 26) over N running nodes and a terminal
/// node:
///
///     minimise   Σₖ₌₀ᴺ⁻¹ lₖ(xₖ, uₖ) + l_N(x_N)
///     subject to xₖ₊₁ = f(xₖ, uₖ),  x₀ given,
///                u_lower ≤ uₖ ≤ u_upper                  (control limits, in the backward pass)
///                x_lower ≤ xₖ ≤ x_upper, cₖ(qₖ) = 0      (state limits, equality constraints:
///                                                         augmented Lagrangian, k ≥ 1)
///     lₖ(x, u) = ½ Σᵢ wᵢₖ‖rᵢ(q)‖² + ½ Σⱼ wⱼₖ‖sⱼ(x)‖² + ½ σₖ Σₘ dₘ(xₘ − x̂ₘ)² + ½ uᵀ diag(R) u,
///     q = x[0 : n_q]
///
/// Configuration terms rᵢ(q) have the callable shape of conga::optim::Problem — `bool f(q,
/// ValueRef value, JacobianRef<NQ>* J_value_q)` — so every CDTS residual plugs in unchanged; a
/// term may also take the node index first, `bool f(int node, q, value, J)`, for references that
/// move along the horizon. State terms sⱼ(x) take the whole state. The diagonal state
/// regularisation ½σₖ Σₘ dₘ(xₘ − x̂ₘ)² (set_state_regularization) is the cheap form of a state
/// term with an identity Jacobian: the solver adds its derivatives in O(n_x). Each term has a
/// weight per node (0 switches it off there). All terms of one node are evaluated one after the
/// other at the same q, so CDTS residuals that share a DualArmWorkspace compute the kinematics once
/// per node.
///
/// The model is read-only during a solve; the solver keeps all scratch (IlqrSolver). A model is
/// safe to share between threads only if its terms are: CDTS residuals built on one shared
/// workspace are not (give each thread its own model and workspace).
#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "conga/optim/problem.hpp"

namespace conga::optim {

/// n_x = 2 n_q for a state [q; q̇].
[[nodiscard]] constexpr int state_size(int configuration_size) noexcept {
  return configuration_size == Eigen::Dynamic ? Eigen::Dynamic : 2 * configuration_size;
}

/// How the double integrator q̈ = u is discretised over one step Δt.
enum class Discretization {
  exact,  ///< q' = q + Δt q̇ + ½Δt² u,  q̇' = q̇ + Δt u (u constant over the step)
  semi_implicit_euler,  ///< q̇' = q̇ + Δt u, q' = q + Δt q̇' (Crocoddyl's IntegratedActionModelEuler)
};

/// x = [q; q̇], u = q̈: the paper's "second order system dynamics". Linear, so A and B are
/// constant; the solver uses their block structure and never forms them.
struct DoubleIntegrator {
  double dt = 0.01;
  Discretization discretization = Discretization::exact;
  /// b in q' = q + Δt q̇ + b u.
  [[nodiscard]] double position_gain() const noexcept {
    return discretization == Discretization::exact ? 0.5 * dt * dt : dt * dt;
  }
};

template <int NX, int NU>
using StateMatrix = Eigen::Matrix<double, NX, NX>;
template <int NX, int NU>
using InputMatrix = Eigen::Matrix<double, NX, NU>;

/// General dynamics: `ok = f(x, u, next, f_x, f_u)` writes x' and, when the pointers are not
/// null, ∂x'/∂x (n_x × n_x) and ∂x'/∂u (n_x × n_u). Returning false means "cannot step here".
template <int NX, int NU>
using DynamicsFunction = std::function<bool(const Vector<NX>& x,
                                            const Vector<NU>& u,
                                            Vector<NX>& next,
                                            StateMatrix<NX, NU>* f_x,
                                            InputMatrix<NX, NU>* f_u)>;

/// A term as the model stores it: node index first.
template <int N>
using NodeTermFunction =
    std::function<bool(int node, const Vector<N>& v, ValueRef value, JacobianRef<N>* J)>;

template <int N>
struct OcpTerm {
  NodeTermFunction<N> evaluate;
  int rows = 0;
  std::vector<double> weights;  ///< one per node 0 … N (terminal last); 0 = not evaluated there
  std::string name;
};

/// Weights of a term on the running nodes 0 … N−1 and on the terminal node N.
struct NodeWeights {
  double running = 1.0;
  double terminal = 1.0;
};

template <int NQ = Eigen::Dynamic, int NX = state_size(NQ), int NU = NQ>
class OcpModel {
 public:
  using Configuration = Vector<NQ>;
  using State = Vector<NX>;
  using Control = Vector<NU>;

  /// Double-integrator dynamics, x = [q; q̇] ∈ R²ⁿ, u = q̈ ∈ Rⁿ.
  OcpModel(int horizon, DoubleIntegrator dynamics, int configuration_size = NQ)
      : OcpModel(horizon, configuration_size, 2 * configuration_size, configuration_size) {
    static_assert(NX == Eigen::Dynamic || NQ == Eigen::Dynamic || NX == 2 * NQ,
                  "a double integrator has n_x = 2 n_q");
    static_assert(NU == Eigen::Dynamic || NQ == Eigen::Dynamic || NU == NQ,
                  "a double integrator has n_u = n_q");
    if (!(dynamics.dt > 0.0) || !std::isfinite(dynamics.dt))
      throw std::invalid_argument("conga::optim::OcpModel: dt must be positive and finite");
    double_integrator_ = dynamics;
    has_double_integrator_ = true;
  }

  /// General dynamics x' = f(x, u); the first `configuration_size` entries of x are q.
  OcpModel(int horizon,
           int configuration_size,
           int state_size,
           int control_size,
           DynamicsFunction<NX, NU> dynamics)
      : OcpModel(horizon, configuration_size, state_size, control_size) {
    if (!dynamics) throw std::invalid_argument("conga::optim::OcpModel: empty dynamics callable");
    dynamics_ = std::move(dynamics);
  }

  [[nodiscard]] int horizon() const noexcept { return horizon_; }
  [[nodiscard]] int configuration_size() const noexcept { return nq_; }
  [[nodiscard]] int state_size() const noexcept { return nx_; }
  [[nodiscard]] int control_size() const noexcept { return nu_; }
  [[nodiscard]] bool has_double_integrator() const noexcept { return has_double_integrator_; }
  [[nodiscard]] const DoubleIntegrator& double_integrator() const noexcept {
    return double_integrator_;
  }

  /// Adds ½ wₖ‖r(q)‖² at every node. `f(q, value, J)` or `f(node, q, value, J)`, returning bool
  /// or void. Returns the term's index. Throws std::invalid_argument on rows ≤ 0, a negative or
  /// non-finite weight, or an empty callable.
  template <class F>
  int add_configuration_residual(int rows, F&& f, NodeWeights weights = {}, std::string name = {}) {
    configuration_terms_.push_back(
        make_term<NQ>(rows, std::forward<F>(f), weights, std::move(name), "residual"));
    return static_cast<int>(configuration_terms_.size()) - 1;
  }
  /// The same, rows taken from the residual (CDTS residuals know theirs).
  template <class R>
  requires requires(const R& r) { r.rows(); }
  int add_configuration_residual(R residual, NodeWeights weights = {}, std::string name = {}) {
    const int rows = residual.rows();
    return add_configuration_residual(rows, std::move(residual), weights, std::move(name));
  }

  /// Adds ½ wₖ‖s(x)‖², s a function of the whole state (e.g. a velocity penalty).
  template <class F>
  int add_state_residual(int rows, F&& f, NodeWeights weights = {}, std::string name = {}) {
    state_terms_.push_back(
        make_term<NX>(rows, std::forward<F>(f), weights, std::move(name), "state residual"));
    return static_cast<int>(state_terms_.size()) - 1;
  }

  /// Sets the diagonal state regularisation ½ σₖ Σₘ dₘ (xₘ − x̂ₘ)² at every node k, with
  /// x̂ = `reference`, d = `weights` (entries ≥ 0; 0 leaves a coordinate out) and σₖ =
  /// `scale.running` on nodes 0 … N−1, `scale.terminal` on node N. The same cost as
  /// add_state_residual with r = diag(√d)(x − x̂) and weights `scale`, but the solver adds its
  /// derivatives directly (lₓ += σ d∘(x − x̂), diag(lₓₓ) += σ d) without a Jacobian. A second
  /// call replaces the first. Throws std::invalid_argument on a wrong size, a non-finite entry or
  /// a negative weight or scale.
  void set_state_regularization(const State& reference,
                                const State& weights,
                                NodeWeights scale = {}) {
    const char* who = "conga::optim::OcpModel::set_state_regularization: ";
    if (reference.size() != nx_ || weights.size() != nx_)
      throw std::invalid_argument(std::string(who) + "reference and weights need n_x entries");
    if (!reference.allFinite())
      throw std::invalid_argument(std::string(who) + "the reference is not finite");
    if (!weights.allFinite() || (weights.array() < 0.0).any())
      throw std::invalid_argument(std::string(who) + "the weights must be non-negative and finite");
    const auto bad = [](double w) { return !(w >= 0.0) || !std::isfinite(w); };
    if (bad(scale.running) || bad(scale.terminal))
      throw std::invalid_argument(std::string(who) + "the scale must be non-negative and finite");
    state_reference_ = reference;
    state_regularization_weights_ = weights;
    state_regularization_scale_.assign(static_cast<std::size_t>(horizon_) + 1, scale.running);
    state_regularization_scale_.back() = scale.terminal;
    has_state_regularization_ = true;
  }
  /// σₖ of the state regularisation at node k (0 … N). Throws std::logic_error if none is set,
  /// std::out_of_range for a bad node, std::invalid_argument for a negative or non-finite σ.
  void set_state_regularization_scale(int node, double scale) {
    const char* who = "conga::optim::OcpModel::set_state_regularization_scale: ";
    if (!has_state_regularization_)
      throw std::logic_error(std::string(who) + "no state regularisation is set");
    if (node < 0 || node > horizon_)
      throw std::out_of_range(std::string(who) + "node index out of range");
    if (!(scale >= 0.0) || !std::isfinite(scale))
      throw std::invalid_argument(std::string(who) + "the scale must be non-negative and finite");
    state_regularization_scale_[static_cast<std::size_t>(node)] = scale;
  }
  /// Removes the state regularisation.
  void clear_state_regularization() noexcept {
    has_state_regularization_ = false;
    state_regularization_scale_.clear();
  }

  /// Equality constraint c(q) = 0 at the running nodes 1 … N−1 (if `running`) and at the
  /// terminal node (if `terminal`); node 0 is fixed by x₀ and never constrained.
  template <class F>
  int add_configuration_constraint(
      int rows, F&& f, bool running = true, bool terminal = true, std::string name = {}) {
    constraint_terms_.push_back(make_term<NQ>(
        rows, std::forward<F>(f), NodeWeights{running ? 1.0 : 0.0, terminal ? 1.0 : 0.0},
        std::move(name), "constraint"));
    constraint_terms_.back().weights[0] = 0.0;
    return static_cast<int>(constraint_terms_.size()) - 1;
  }

  /// Node-dependent weight of a configuration or state term (node 0 … N). Throws
  /// std::out_of_range for a bad index, std::invalid_argument for a negative or non-finite w.
  void set_configuration_weight(int term, int node, double weight) {
    set_weight(configuration_terms_, term, node, weight, "set_configuration_weight");
  }
  void set_state_weight(int term, int node, double weight) {
    set_weight(state_terms_, term, node, weight, "set_state_weight");
  }

  /// R of ½uᵀdiag(R)u at every running node; entries ≥ 0. Default: all 0.
  void set_control_weight(const Control& diagonal) { control_weight_ = diagonal; }
  void set_control_weight(double weight) { control_weight_.setConstant(nu_, weight); }
  /// Control limits (±infinity for none). Checked by the solver (lower ≤ upper, no NaN).
  void set_control_limits(const Control& lower, const Control& upper) {
    control_lower_ = lower;
    control_upper_ = upper;
    has_control_limits_ = true;
  }
  /// State limits on nodes 1 … N, e.g. joint position and velocity limits (±infinity for none).
  void set_state_limits(const State& lower, const State& upper) {
    state_lower_ = lower;
    state_upper_ = upper;
    has_state_limits_ = true;
  }

  [[nodiscard]] const std::vector<OcpTerm<NQ>>& configuration_terms() const noexcept {
    return configuration_terms_;
  }
  [[nodiscard]] const std::vector<OcpTerm<NX>>& state_terms() const noexcept {
    return state_terms_;
  }
  [[nodiscard]] const std::vector<OcpTerm<NQ>>& constraint_terms() const noexcept {
    return constraint_terms_;
  }
  [[nodiscard]] const Control& control_weight() const noexcept { return control_weight_; }
  [[nodiscard]] bool has_state_regularization() const noexcept { return has_state_regularization_; }
  /// x̂, d and σₖ (one per node 0 … N) of the state regularisation (meaningful if set).
  [[nodiscard]] const State& state_reference() const noexcept { return state_reference_; }
  [[nodiscard]] const State& state_regularization_weights() const noexcept {
    return state_regularization_weights_;
  }
  [[nodiscard]] const std::vector<double>& state_regularization_scale() const noexcept {
    return state_regularization_scale_;
  }
  [[nodiscard]] bool has_control_limits() const noexcept { return has_control_limits_; }
  [[nodiscard]] bool has_state_limits() const noexcept { return has_state_limits_; }
  [[nodiscard]] const Control& control_lower() const noexcept { return control_lower_; }
  [[nodiscard]] const Control& control_upper() const noexcept { return control_upper_; }
  [[nodiscard]] const State& state_lower() const noexcept { return state_lower_; }
  [[nodiscard]] const State& state_upper() const noexcept { return state_upper_; }
  [[nodiscard]] bool constrained() const noexcept {
    return has_state_limits_ || !constraint_terms_.empty();
  }

  /// x' = f(x, u) with its Jacobians on request (the double integrator's are its constant A, B).
  bool step(const State& x,
            const Control& u,
            State& next,
            StateMatrix<NX, NU>* f_x,
            InputMatrix<NX, NU>* f_u) const {
    if (!has_double_integrator_) return dynamics_(x, u, next, f_x, f_u);
    const double h = double_integrator_.dt, b = double_integrator_.position_gain();
    const int n = nq_;
    next.head(n) = x.head(n) + h * x.tail(n) + b * u;
    next.tail(n) = x.tail(n) + h * u;
    if (f_x != nullptr) {
      f_x->setIdentity(nx_, nx_);
      f_x->topRightCorner(n, n).diagonal().setConstant(h);
    }
    if (f_u != nullptr) {
      f_u->setZero(nx_, nu_);
      f_u->topRows(n).diagonal().setConstant(b);
      f_u->bottomRows(n).diagonal().setConstant(h);
    }
    return true;
  }

  /// Empty when the model and x₀ can start a solve; otherwise what is wrong (a literal).
  [[nodiscard]] std::string_view check(const State& x0) const noexcept {
    if (horizon_ < 1) return "the horizon has no running node";
    if (x0.size() != nx_) return "x0 has the wrong size";
    if (!x0.allFinite()) return "x0 is not finite";
    if (control_weight_.size() != nu_) return "the control weight has the wrong size";
    if (!control_weight_.allFinite() || (control_weight_.array() < 0.0).any())
      return "the control weight is negative or not finite";
    if (has_state_regularization_ &&
        state_regularization_scale_.size() != static_cast<std::size_t>(horizon_) + 1)
      return "the state regularisation does not fit the horizon";
    if (has_control_limits_) {
      if (control_lower_.size() != nu_ || control_upper_.size() != nu_)
        return "control limits have the wrong size";
      if (control_lower_.hasNaN() || control_upper_.hasNaN()) return "control limits contain NaN";
      if ((control_lower_.array() > control_upper_.array()).any())
        return "a lower control limit exceeds its upper limit";
    }
    if (has_state_limits_) {
      if (state_lower_.size() != nx_ || state_upper_.size() != nx_)
        return "state limits have the wrong size";
      if (state_lower_.hasNaN() || state_upper_.hasNaN()) return "state limits contain NaN";
      if ((state_lower_.array() > state_upper_.array()).any())
        return "a lower state limit exceeds its upper limit";
    }
    return {};
  }

 private:
  OcpModel(int horizon, int nq, int nx, int nu) : horizon_(horizon), nq_(nq), nx_(nx), nu_(nu) {
    const auto fixed = [](int compile_time, int value) {
      return compile_time == Eigen::Dynamic || compile_time == value;
    };
    if (nq <= 0 || nx < nq || nu <= 0)
      throw std::invalid_argument("conga::optim::OcpModel: sizes must be positive with n_x ≥ n_q");
    if (!fixed(NQ, nq) || !fixed(NX, nx) || !fixed(NU, nu))
      throw std::invalid_argument(
          "conga::optim::OcpModel: sizes differ from the compile-time ones");
    if (horizon < 0)
      throw std::invalid_argument("conga::optim::OcpModel: the horizon must not be negative");
    control_weight_ = Control::Zero(nu);
  }

  // Out of line and built by appending: g++ 12's -Warray-bounds misfires on an inlined
  // "literal" + std::string chain here (as in IlqrSolver::node_out_of_range).
  [[gnu::noinline]] static std::string term_label(const char* what, const std::string& name) {
    std::string who = "conga::optim::OcpModel: ";
    who += what;
    if (!name.empty()) {
      who += " '";
      who += name;
      who += "'";
    }
    return who;
  }

  template <int N, class F>
  OcpTerm<N> make_term(
      int rows, F&& f, NodeWeights weights, std::string name, const char* what) const {
    using Fn = std::decay_t<F>;
    const std::string who = term_label(what, name);
    if (rows <= 0) throw std::invalid_argument(who + ": rows must be positive");
    const auto bad = [](double w) { return !(w >= 0.0) || !std::isfinite(w); };
    if (bad(weights.running) || bad(weights.terminal))
      throw std::invalid_argument(who + ": weights must be non-negative and finite");
    if constexpr (std::is_constructible_v<bool, const Fn&>) {
      if (!static_cast<bool>(f)) throw std::invalid_argument(who + ": empty callable");
    }
    OcpTerm<N> term;
    term.rows = rows;
    term.name = std::move(name);
    term.weights.assign(static_cast<std::size_t>(horizon_) + 1, weights.running);
    term.weights.back() = weights.terminal;
    constexpr bool with_node =
        std::is_invocable_v<Fn&, int, const Vector<N>&, ValueRef, JacobianRef<N>*>;
    constexpr bool without_node =
        std::is_invocable_v<Fn&, const Vector<N>&, ValueRef, JacobianRef<N>*>;
    static_assert(with_node || without_node,
                  "a term is callable as f(v, ValueRef value, JacobianRef<N>* J) or "
                  "f(int node, v, value, J)");
    term.evaluate = [fn = Fn(std::forward<F>(f))](int node, const Vector<N>& v, ValueRef value,
                                                  JacobianRef<N>* J) mutable -> bool {
      if constexpr (with_node) {
        using Result = std::invoke_result_t<Fn&, int, const Vector<N>&, ValueRef, JacobianRef<N>*>;
        if constexpr (std::is_void_v<Result>) {
          fn(node, v, value, J);
          return true;
        } else {
          return static_cast<bool>(fn(node, v, value, J));
        }
      } else {
        using Result = std::invoke_result_t<Fn&, const Vector<N>&, ValueRef, JacobianRef<N>*>;
        if constexpr (std::is_void_v<Result>) {
          fn(v, value, J);
          return true;
        } else {
          return static_cast<bool>(fn(v, value, J));
        }
      }
    };
    return term;
  }

  template <int N>
  void set_weight(
      std::vector<OcpTerm<N>>& terms, int term, int node, double weight, const char* where) {
    if (term < 0 || term >= static_cast<int>(terms.size()) || node < 0 || node > horizon_)
      throw std::out_of_range(std::string("conga::optim::OcpModel::") + where +
                              ": term or node index out of range");
    if (!(weight >= 0.0) || !std::isfinite(weight))
      throw std::invalid_argument(std::string("conga::optim::OcpModel::") + where +
                                  ": the weight must be non-negative and finite");
    terms[static_cast<std::size_t>(term)].weights[static_cast<std::size_t>(node)] = weight;
  }

  int horizon_;
  int nq_, nx_, nu_;
  bool has_double_integrator_ = false;
  DoubleIntegrator double_integrator_{};
  DynamicsFunction<NX, NU> dynamics_;
  std::vector<OcpTerm<NQ>> configuration_terms_;
  std::vector<OcpTerm<NX>> state_terms_;
  std::vector<OcpTerm<NQ>> constraint_terms_;
  Control control_weight_;
  bool has_control_limits_ = false;
  bool has_state_limits_ = false;
  Control control_lower_, control_upper_;
  State state_lower_, state_upper_;
  bool has_state_regularization_ = false;
  State state_reference_, state_regularization_weights_;
  std::vector<double> state_regularization_scale_;
};

}  // namespace conga::optim
