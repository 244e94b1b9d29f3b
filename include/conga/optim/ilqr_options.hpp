#pragma once
/// Settings of the iLQR solver (docs/math/ilqr.md). The defaults suit the paper's MPC problem
/// (eq. 26): two Pandas, horizon 10, Δt = 0.01 s, costs in metres and motor-log units.
#include <cmath>

namespace conga::optim {

struct IlqrOptions {
  // ---- stopping --------------------------------------------------------------------------
  /// Upper bound on iterations (backward pass + line search), over all augmented-Lagrangian
  /// rounds. In MPC, a small fixed number (1–3) per tick with a warm start; the summary then
  /// says `max_iterations` unless the gradient test passed first.
  int max_iterations = 50;
  /// Converged when every node's projected gradient of the total cost with respect to its
  /// control, ‖u − Π(u − ∂J/∂u)‖∞, is at most gradient_tolerance (the first-order condition of
  /// the control-limited problem). Absolute, in cost units per unit of control.
  double gradient_tolerance = 1e-8;
  /// Also converged when no trial step decreases the cost, the backward pass predicts less than
  /// this fraction of the cost, and the gradient is below gradient_tolerance · 1e3: the remaining
  /// change is rounding.
  double rounding_tolerance = 1e-13;

  // ---- regularisation (Levenberg, on Q_uu) --------------------------------------------------
  /// μ₀ added to the diagonal of Q_uu. 0 (the default) keeps an LQR problem exact in one
  /// iteration; the first failure raises μ to min_regularization.
  double initial_regularization = 0.0;
  double min_regularization = 1e-9;  ///< a decrease below this sets μ to 0
  double max_regularization = 1e10;  ///< μ above this: status `stalled`
  /// On failure (Q_uu not positive definite, or no step accepted) μ ← max(μ_min, μ·Δ) with
  /// Δ ← max(factor, Δ·factor); on success Δ ← min(1/factor, Δ/factor), μ ← μ·Δ (Tassa's
  /// quadratic schedule, which recovers fast from a one-off failure).
  double regularization_factor = 1.6;

  // ---- line search --------------------------------------------------------------------------
  /// A step α is accepted when actual / expected decrease ≥ min_decrease_ratio. Trials α = 1,
  /// ½, ¼, … down to min_step.
  double min_decrease_ratio = 0.1;
  double min_step = 1.0 / 1024.0;

  // ---- control limits: projected Newton on each node's box QP --------------------------------
  int box_qp_max_iterations = 100;
  double box_qp_tolerance = 1e-12;  ///< on the free part of the QP's gradient

  // ---- state limits and equality constraints: augmented Lagrangian -------------------------
  /// ρ₀ of the augmented-Lagrangian terms ½ρ‖c + λ/ρ‖² and ½ρ‖max(0, g + μ/ρ)‖².
  double initial_penalty = 100.0;
  double penalty_increase_factor = 10.0;
  double max_penalty = 1e8;
  /// Constraints count as met when every equality |cᵢ| and every limit violation is ≤ this.
  double constraint_tolerance = 1e-6;
  /// An outer round ends when the inner projected gradient is below this (then multipliers or ρ
  /// are updated), or after inner_max_iterations.
  double inner_gradient_tolerance = 1e-6;
  int inner_max_iterations = 20;

  /// True when every field is in its meaningful range (the solver returns bad_input if not).
  [[nodiscard]] bool is_valid() const noexcept {
    const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
    const auto non_negative = [](double v) { return v >= 0.0 && std::isfinite(v); };
    return max_iterations >= 0 && non_negative(gradient_tolerance) &&
           non_negative(rounding_tolerance) && non_negative(initial_regularization) &&
           positive(min_regularization) && positive(max_regularization) &&
           initial_regularization <= max_regularization &&
           min_regularization <= max_regularization && regularization_factor > 1.0 &&
           std::isfinite(regularization_factor) && min_decrease_ratio > 0.0 &&
           min_decrease_ratio < 1.0 && min_step > 0.0 && min_step <= 1.0 &&
           box_qp_max_iterations >= 1 && non_negative(box_qp_tolerance) &&
           positive(initial_penalty) && penalty_increase_factor > 1.0 &&
           std::isfinite(penalty_increase_factor) && positive(max_penalty) &&
           initial_penalty <= max_penalty && positive(constraint_tolerance) &&
           non_negative(inner_gradient_tolerance) && inner_max_iterations >= 1;
  }
};

}  // namespace conga::optim
