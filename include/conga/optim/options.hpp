#pragma once
/// Settings of the Levenberg–Marquardt / augmented-Lagrangian solver (docs/math/solvers.md).
/// Every default is chosen for the inverse-kinematics problems of the paper: joint vectors in
/// radians, residuals in metres or motor-log units, solutions wanted to near machine precision.
#include <cmath>

namespace conga::optim {

/// How equality constraints c(q) = 0 are enforced (docs/math/solvers.md §4).
enum class ConstraintMethod {
  /// Sequential quadratic programming: each step solves the damped model subject to the
  /// linearised constraints (normal + tangential step), globalised by the ℓ2 exact-penalty
  /// merit f + ν‖c‖₂. Few iterations; the default.
  sqp,
  /// Augmented Lagrangian: the penalty function f + yᵀc + ½ρ‖c‖² minimised by the same
  /// Levenberg–Marquardt iteration, multipliers and penalty updated between steps.
  augmented_lagrangian,
};

struct Options {
  // ---- stopping --------------------------------------------------------------------------
  /// Upper bound on iterations (each iteration is one linear solve and one evaluation). The
  /// Summary's histories keep at most Summary::kMaxHistory entries whatever this is.
  int max_iterations = 100;
  /// Converged when an accepted step changes the merit function by less than
  /// function_tolerance · (its value), or when the model predicts less than that from any
  /// step (the remaining decrease is below rounding). Relative, dimensionless.
  double function_tolerance = 1e-14;
  /// Converged when ‖q − Π(q − ∇L)‖∞ ≤ gradient_tolerance, Π the projection onto the box and
  /// L = f + yᵀc the Lagrangian. This is the first-order (KKT) condition with bounds and
  /// constraints; absolute, in units of cost per unit of q.
  double gradient_tolerance = 1e-10;
  /// Converged when an accepted step has ‖Δq‖₂ ≤ parameter_tolerance · (‖q‖₂ +
  /// parameter_tolerance). This and the function_tolerance test give `converged` only at a point
  /// whose projected gradient is small as well (Solver::kStationarity), else `stalled`.
  double parameter_tolerance = 1e-12;
  /// Constraints count as met when ‖c‖∞ ≤ constraint_tolerance; no status is `converged`
  /// before that. Absolute, in the constraint's units.
  double constraint_tolerance = 1e-10;

  // ---- Levenberg–Marquardt damping --------------------------------------------------------
  /// λ₀ of the step (K + λD)Δq = −∇, D = diag(K) clamped to [min_diagonal, max_diagonal]
  /// (Marquardt's scaling, so λ is dimensionless). Ceres' default trust radius 1e4 ≙ 1e-4.
  double initial_damping = 1e-4;
  /// After a rejected step λ ← λ·ν and then ν ← 2ν, starting from ν = damping_increase_factor.
  double damping_increase_factor = 2.0;
  /// After an accepted step with gain ratio ϱ, λ ← λ·max(damping_decrease_factor,
  /// 1 − (2ϱ − 1)³) (Nielsen's rule): a perfect model divides λ by 1/damping_decrease_factor.
  double damping_decrease_factor = 1.0 / 3.0;
  double min_damping = 1e-15;  ///< λ never drops below this
  double max_damping = 1e16;   ///< λ above this means no descent is left: status stalled
  double min_diagonal = 1e-6;  ///< lower clamp of Marquardt's diag(K), keeps flat directions damped
  double max_diagonal = 1e32;  ///< upper clamp of diag(K)
  /// Dᵢᵢ is at least this fraction of the largest diag(K) entry. Pure Marquardt scaling (0)
  /// favours joints that barely move the residual, which on a redundant arm means first steps of
  /// several radians; 0.3 measured fewest iterations on our IK and Rosenbrock set (1 = Levenberg).
  double min_relative_diagonal = 0.3;
  /// A step is accepted when actual / predicted decrease of the merit function exceeds this.
  double min_relative_decrease = 1e-3;
  /// Consecutive trial points whose terms were non-finite or refused before numerical_failure.
  int max_invalid_steps = 12;

  // ---- equality constraints ------------------------------------------------------------------
  /// SQP or augmented Lagrangian; without constraints both are the same Levenberg–Marquardt.
  ConstraintMethod constraint_method = ConstraintMethod::sqp;

  // ---- equality constraints: augmented Lagrangian ------------------------------------------
  /// ρ₀ of φ = f + yᵀc + ½ρ‖c‖²; 0 chooses ρ₀ = 10·max(1, f(q₀)) / max(1, ½‖c(q₀)‖²).
  double initial_penalty = 0.0;
  /// ρ ← ρ·penalty_increase_factor when a multiplier update did not shrink ‖c‖∞ by
  /// feasibility_decrease.
  double penalty_increase_factor = 10.0;
  double max_penalty = 1e12;  ///< ρ never exceeds this (conditioning of K = JᵀJ + ρAᵀA)
  /// Required shrink factor of ‖c‖∞ between two multiplier updates before ρ grows.
  double feasibility_decrease = 0.25;
  /// Infeasibility test: when φ is minimised for the current (y, ρ) but ‖c‖∞ did not shrink by
  /// feasibility_decrease, ρ is raised; if the previous raise already failed to reduce ‖c‖∞ by
  /// this fraction (or ρ is at max_penalty) and no first-order direction reduces ‖c‖ any more,
  /// the constraints are judged infeasible.
  double infeasibility_tolerance = 1e-2;

  /// True when every field is in its meaningful range (the solver returns bad_input if not).
  [[nodiscard]] bool is_valid() const noexcept {
    const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
    const auto non_negative = [](double v) { return v >= 0.0 && std::isfinite(v); };
    return max_iterations >= 0 && non_negative(function_tolerance) &&
           non_negative(gradient_tolerance) && non_negative(parameter_tolerance) &&
           non_negative(constraint_tolerance) && positive(initial_damping) &&
           damping_increase_factor > 1.0 && std::isfinite(damping_increase_factor) &&
           damping_decrease_factor > 0.0 && damping_decrease_factor < 1.0 &&
           positive(min_damping) && positive(max_damping) && min_damping <= initial_damping &&
           initial_damping <= max_damping && positive(min_diagonal) && positive(max_diagonal) &&
           min_diagonal <= max_diagonal && min_relative_diagonal >= 0.0 &&
           min_relative_diagonal <= 1.0 && min_relative_decrease > 0.0 &&
           min_relative_decrease < 1.0 && max_invalid_steps >= 1 && non_negative(initial_penalty) &&
           penalty_increase_factor > 1.0 && std::isfinite(penalty_increase_factor) &&
           positive(max_penalty) && initial_penalty <= max_penalty && feasibility_decrease > 0.0 &&
           feasibility_decrease < 1.0 && infeasibility_tolerance > 0.0 &&
           infeasibility_tolerance < 1.0;
  }
};

}  // namespace conga::optim
