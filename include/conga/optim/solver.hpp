#pragma once
/// Levenberg–Marquardt with box limits, and equality constraints by an augmented Lagrangian,
/// allocation-free after set-up. docs/math/solvers.md derives and justifies every step; in short:
///
/// - Unconstrained: f(q) = ½‖r̃(q)‖² (r̃ the weighted stacked residual) is minimised by
///   Levenberg–Marquardt, step (JᵀJ + λD)Δq = −Jᵀr̃ with D = diag(JᵀJ) clamped below at
///   min_relative_diagonal of its largest entry, gain-ratio acceptance and Nielsen's damping
///   update; below the rounding level of f the model, not the ratio, decides.
/// - Box limits: variables at a bound whose descent direction leaves the box are held (active
///   set); the free ones are solved for, the result is projected onto the box, and every free
///   variable the projection clamps is held at its bound and the system re-solved. The gain
///   ratio is evaluated for the projected step. Converged means ‖q − Π(q − ∇L)‖∞ small, the
///   first-order (KKT) condition of the box-constrained problem.
/// - Constraints c(q) = 0 (paper eq. 23): φ(q) = f + yᵀc + ½ρ‖c‖² is a least-squares function
///   and is minimised by the same iteration, with K = JᵀJ + S + ρAᵀA, S a structured BFGS
///   estimate of the constraint curvature Σ ŷᵢ∇²cᵢ that Gauss–Newton leaves out. K + λD' is
///   positive definite for λ > 0 whatever the rank of A, so redundant constraint rows need no
///   special treatment; multipliers are kept minimum-norm. y ← y + ρc whenever ‖c‖ has shrunk
///   enough since the last update; when φ is stationary without that, ρ grows tenfold; when
///   that no longer reduces ‖c‖, the status is `infeasible` (best effort returned).
/// - SQP mode (Options::constraint_method, the default): the same step is the solution of the
///   stabilised KKT system [H Aᵀ; A −I/ρ](s, y⁺) = −(∇f, c + y/ρ); after each accepted step whose
///   KKT residual η halved since the last update, y ← y⁺ = y + ρ(c + As) and ρ ← max(ρ, ρ₀/√η),
///   so the relaxation 1/ρ vanishes with the residual (superlinear, also for degenerate
///   constraints such as reach_point's). Otherwise the augmented-Lagrangian rules above apply.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>

#include "conga/common/detail/cholesky.hpp"
#include "conga/common/detail/symmetric_eigen.hpp"
#include "conga/optim/options.hpp"
#include "conga/optim/problem.hpp"
#include "conga/optim/summary.hpp"

namespace conga::optim {

/// Solver for Problem<N>. Holds the workspace of the last solve; the first solve of a problem
/// shape sizes it, and later solves of same-shaped problems into a reused Summary allocate
/// nothing (the terms' own code aside).
template <int N = Eigen::Dynamic>
class Solver {
 public:
  /// Relative size of a change of φ that is indistinguishable from its rounding (≈ 64 ulp).
  static constexpr double kRoundingLevel = 64.0 * std::numeric_limits<double>::epsilon();
  /// ‖c‖ counts as stationary (no first-order direction reduces it) when ‖A_Fᵀc‖∞ is below this
  /// fraction of ‖A‖_F‖c‖₂ (see violation_stationarity). Only then may a solve end `infeasible`.
  static constexpr double kStationaryViolation = 1e-6;
  /// A vanishing step or cost change is convergence when the damping did not make it small
  /// (λ ≤ kUndampedDamping: with Marquardt's scaling λD is then at most about the curvature, so
  /// the step is within a factor of about two of the Gauss–Newton step, and that vanishing is
  /// stationarity in the model's metric), or else when the projected gradient is below this
  /// fraction of the start's (at least of 1; with constraints, or below ρ‖Aᵀc‖∞). A step also
  /// vanishes when λ has grown because trial points beyond the edge of a term's domain were
  /// refused, and that point is no KKT point. ≈ √ε, the resolution of a least-squares gradient.
  static constexpr double kStationarity = 1e-8;
  static constexpr double kUndampedDamping = 1.0;
  /// SQP mode: a cost-change or step-size stop is `converged` only when the Lagrangian gradient
  /// with the least-squares multipliers, ‖q − Π(q − ∇f − Aᵀŷ)‖∞, is at most gradient_tolerance
  /// or, for a large ∇f, this fraction of ‖∇f‖∞: at a KKT point ∇f and Aᵀŷ cancel, and their
  /// sum keeps no more than about 12 of its 16 digits (docs/math/solvers.md §6).
  static constexpr double kGradientResolution = 1e-12;
  /// Negative-curvature probe (docs/math/solvers.md §4): forward-difference step of
  /// the one-time Hessian of φ, relative to max(1, |qᵢ|) (≈ √ε, the usual choice).
  static constexpr double kProbeStep = 1.5e-8;
  /// An eigenvalue of the probed Hessian counts as negative below −this × its largest modulus
  /// (well above the ≈ 10⁻⁸ relative error of the forward differences).
  static constexpr double kNegativeCurvature = 1e-6;
  /// The negative-curvature direction d is one the iteration does not explore when the
  /// gradient has almost no component along it, |∇φᵀd| ≤ this × ‖∇φ‖ (a direction the gradient
  /// moves along is explored by the steps themselves, and BFGS learns its curvature).
  static constexpr double kUnexplored = 1e-3;

  using VectorType = Vector<N>;
  using MatrixType = Eigen::Matrix<double, N, N>;
  using JacobianType = StackedJacobian<N>;

  explicit Solver(const Options& options = Options{}) : options_(options) {}

  [[nodiscard]] const Options& options() const noexcept { return options_; }
  void set_options(const Options& options) noexcept { options_ = options; }

  /// Minimises `problem` from `q`, which is overwritten with the result (the last accepted
  /// iterate, always finite). Never throws: bad data gives Status::bad_input and leaves q as it
  /// was; a start point outside the box is projected into it first.
  Summary solve(const Problem<N>& problem, VectorType& q) {
    Summary summary;
    solve(problem, q, summary);
    return summary;
  }

  /// As above, into a caller-owned Summary whose history storage is reused.
  void solve(const Problem<N>& problem, VectorType& q, Summary& summary);

  /// Lagrange multiplier estimate ŷ = y + ρc at the returned point, one per constraint row, with
  /// the sign convention L = f + ŷᵀc (so ∇f + Aᵀŷ ≈ 0 on the free variables). Empty without
  /// constraints.
  [[nodiscard]] const Eigen::VectorXd& multipliers() const noexcept { return multipliers_; }

 private:
  /// A point with everything evaluated at it.
  struct Point {
    VectorType q;
    Eigen::VectorXd r, c;               // weighted stacked residual, stacked constraint
    JacobianType J, A;                  // their Jacobians
    void swap(Point& other) noexcept {  // pointer swaps for dynamic storage: no allocation
      q.swap(other.q);
      r.swap(other.r);
      c.swap(other.c);
      J.swap(other.J);
      A.swap(other.A);
    }
    void resize(int n, int mr, int mc) {
      q.resize(n);
      r.resize(mr);
      c.resize(mc);
      J.resize(mr, n);
      A.resize(mc, n);
    }
  };

  [[nodiscard]] bool constrained() const noexcept { return current_.c.size() > 0; }

  bool evaluate(const Problem<N>& problem, Point& p, Summary& summary) const {
    ++summary.evaluations;
    if (!problem.evaluate_residuals(p.q, p.r, &p.J)) return false;
    if (p.c.size() > 0 && !problem.evaluate_constraints(p.q, p.c, &p.A)) return false;
    return p.r.allFinite() && p.J.allFinite() && p.c.allFinite() && p.A.allFinite();
  }

  /// ‖q − Π(q − v)‖∞, Π the projection onto the box.
  double projected_norm(const VectorType& q, const VectorType& v) const {
    double worst = 0.0;
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      const double moved = std::clamp(q[i] - v[i], (*lower_)[i], (*upper_)[i]);
      worst = std::max(worst, std::abs(q[i] - moved));
    }
    return worst;
  }

  /// Held variables at the current point: at a bound with −∇φ pointing out of the box.
  bool is_held(Eigen::Index i, double gradient) const {
    const double qi = current_.q[i];
    return (qi <= (*lower_)[i] && gradient > 0.0) || (qi >= (*upper_)[i] && gradient < 0.0);
  }

  /// ‖Aᵀc‖∞ over the non-held variables relative to ‖A‖_F‖c‖₂ (Cauchy–Schwarz bound), in
  /// [0, 1]: 0 means no first-order direction reduces ‖c‖.
  double violation_stationarity() {
    const double scale = current_.A.norm() * current_.c.norm();
    if (!(scale > 0.0)) return 0.0;
    work_.noalias() = current_.A.transpose() * current_.c;
    double worst = 0.0;
    for (Eigen::Index i = 0; i < work_.size(); ++i)
      if (!is_held(i, work_[i])) worst = std::max(worst, std::abs(work_[i]));
    return worst / scale;
  }

  /// G = MᵀM for a tall M with few columns: column dot products on one triangle, mirrored.
  /// (Eigen's general product packs its operands, which costs more than it saves at n = 14.)
  /// The two stores are separate statements on purpose: written as G(i, j) = G(j, i) = dot,
  /// g++ 12 -O2 left entries of a fixed-size 8×8 G unwritten once the solve was inlined into
  /// its caller (valgrind: uninitialised reads; clang, -O1 and -fno-strict-aliasing were fine).
  static void gram(const JacobianType& M, MatrixType& G) {
    const Eigen::Index n = M.cols();
    for (Eigen::Index j = 0; j < n; ++j) {
      for (Eigen::Index i = j; i < n; ++i) {
        const double dot = M.col(i).dot(M.col(j));
        G(i, j) = dot;
        G(j, i) = dot;
      }
    }
  }

  /// JᵀJ, Jᵀr̃ and AᵀA at the current point (no JᵀJ in the dual form). After an accepted step
  /// trial_ holds the previous point, whose JᵀJ is still in JtJ_: when J did not change bit for
  /// bit (linear residuals, such as the joint-change term of every experiment) neither did JᵀJ,
  /// and the n² column dot products are skipped — a comparison of J costs a fraction of them
  /// (docs/math/solvers.md §8).
  void linearise(bool previous_point_in_trial) {
    if (!dual_form_ && (!previous_point_in_trial || !(current_.J == trial_.J)))
      gram(current_.J, JtJ_);
    grad_f_.noalias() = current_.J.transpose() * current_.r;
    if (constrained()) gram(current_.A, AtA_);
    normal_factored_ = false;  // AᵀA changed
  }

  /// ∇φ = Jᵀr̃ + Aᵀŷ with ŷ = y + ρc; redone whenever y or ρ change.
  void combine() {
    grad_ = grad_f_;
    if (!constrained()) return;
    force_ = y_ + rho_ * current_.c;
    grad_.noalias() += current_.A.transpose() * force_;
  }

  double merit(const Point& p) const {
    double value = 0.5 * p.r.squaredNorm();
    if (p.c.size() > 0) value += y_.dot(p.c) + 0.5 * rho_ * p.c.squaredNorm();
    return value;
  }

  /// φ(a) − φ(b), written with differences so that it keeps its digits near convergence.
  double merit_decrease(const Point& a, const Point& b) const {
    double value = 0.5 * (a.r - b.r).dot(a.r + b.r);
    if (a.c.size() > 0) value += y_.dot(a.c - b.c) + 0.5 * rho_ * (a.c - b.c).dot(a.c + b.c);
    return value;
  }

  /// The Gauss–Newton model Hessian K of φ: JᵀJ without constraints, else model_.
  [[nodiscard]] const MatrixType& model() const noexcept { return constrained() ? model_ : JtJ_; }

  /// Writes the damped system K + λD′ into system_ (held variables decoupled) and factors it.
  bool factor_system() {
    const Eigen::Index n = current_.q.size();
    system_ = model();
    if (constrained()) system_.noalias() += (lambda_ * rho_) * AtA_;
    for (Eigen::Index i = 0; i < n; ++i) system_(i, i) += lambda_ * damping_[i];
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!held_[i]) continue;
      system_.row(i).setZero();
      system_.col(i).setZero();
      system_(i, i) = 1.0;
    }
    return conga::detail::cholesky_in_place(system_);
  }

  /// Solves the damped system for the step into trial_.q / step_, with the active-set and
  /// projection treatment of the bounds. With constraints, a system that does not factor is the
  /// structured curvature S's doing (JᵀJ + ρAᵀA + λD′ is positive definite for λ > 0): BFGS
  /// keeps JᵀJ + S positive definite only for the JᵀJ of the point where S was updated, and a
  /// new JᵀJ or a scaled-down S can leave it indefinite. S is then dropped and the step solved
  /// again; rejecting the step and raising λ until it factored instead cost reach_circle six
  /// iterations, and five more while λ came down again (docs/math/solvers.md §4).
  bool compute_step() {
    if (dual_form_) return compute_dual_step();
    if (compute_damped_step()) return true;
    if (!constrained() || S_.isZero(0.0)) return false;
    S_.setZero();
    return compute_damped_step();
  }

  /// compute_step with the current K and λ; false if K + λD′ does not factor.
  bool compute_damped_step() {
    const int n = static_cast<int>(current_.q.size());
    // K = JᵀJ + S + ρAᵀA. Damping scaling D′ = diag(JᵀJ + S) (clamped, and at least
    // min_relative_diagonal of its largest entry) + ρAᵀA: the feasibility part of the step is
    // damped through ρAᵀA itself, not through its diagonal, which would also damp the directions
    // along the constraint surface.
    if (constrained()) {
      model_ = JtJ_ + S_;
      for (int i = 0; i < n; ++i) damping_[i] = std::abs(model_(i, i));
      model_.noalias() += rho_ * AtA_;
    } else {
      for (int i = 0; i < n; ++i) damping_[i] = std::abs(JtJ_(i, i));
    }
    start_passes();
    // Each pass solves for the free variables with the held ones at fixed_step_; a free
    // variable the projection clamps is held at its bound and the system solved again.
    for (int pass = 0; pass <= n; ++pass) {
      if (!factor_system()) return false;
      rhs_ = -grad_;
      if (pass > 0) {
        // Move the clamped variables' columns of K + λD′ to the right-hand side (system_ now
        // holds the factor, so the product is rebuilt from K).
        bs_.noalias() = model() * fixed_step_;
        if (constrained()) {
          secant_.noalias() = AtA_ * fixed_step_;
          bs_ += (lambda_ * rho_) * secant_;
        }
        bs_ += lambda_ * damping_.cwiseProduct(fixed_step_);
        rhs_ -= bs_;
      }
      for (int i = 0; i < n; ++i)
        if (held_[i]) rhs_[i] = fixed_step_[i];
      conga::detail::cholesky_solve_in_place(system_, rhs_);
      if (!project_trial_point()) break;
    }
    step_ = trial_.q - current_.q;
    return step_.allFinite();
  }

  /// Before the passes of either step form: damping_ (holding diag(JᵀJ + S) or the columns'
  /// squared norms) clamped into D′, the held variables from the gradient, no fixed steps yet.
  void start_passes() {
    const Options& o = options_;
    const double floor = o.min_relative_diagonal * damping_.maxCoeff();
    for (Eigen::Index i = 0; i < damping_.size(); ++i) {
      damping_[i] = std::clamp(std::max(damping_[i], floor), o.min_diagonal, o.max_diagonal);
      held_[i] = is_held(i, grad_[i]);
      fixed_step_[i] = 0.0;
    }
    step_clamped_ = false;
  }

  /// trial_.q = Π(q + rhs_) for the step rhs_ of one pass; a free variable the projection clamps
  /// is held at its bound from now (fixed_step_). Returns whether any was: then the pass is
  /// solved again with it on the right-hand side.
  bool project_trial_point() {
    bool clamped = false;
    for (Eigen::Index i = 0; i < current_.q.size(); ++i) {
      const double target = current_.q[i] + rhs_[i];
      const double bounded = std::clamp(target, (*lower_)[i], (*upper_)[i]);
      trial_.q[i] = bounded;
      if (!held_[i] && bounded != target) {
        held_[i] = true;
        fixed_step_[i] = bounded - current_.q[i];
        clamped = true;
        step_clamped_ = true;
      }
    }
    return clamped;
  }

  /// compute_damped_step for a problem without constraints whose residual has fewer rows m than
  /// it has variables n (dual_form_: an underdetermined task, e.g. reach_plane's 5 rows on 14
  /// joints). The same step, from the m × m system instead of the n × n one (push-through
  /// identity, docs/math/solvers.md §3): with E = (λD′_F)⁻¹ on the free variables and 0 on the
  /// held ones, (I + J E Jᵀ) u = r̃ + J s_H and s_F = −E J_Fᵀ u solve (J_FᵀJ_F + λD′_F) s_F =
  /// −J_Fᵀ(r̃ + J_H s_H). JᵀJ is never formed: D′ is the columns' squared norms.
  bool compute_dual_step() {
    const int n = static_cast<int>(current_.q.size());
    const JacobianType& J = current_.J;
    for (int i = 0; i < n; ++i) damping_[i] = J.col(i).squaredNorm();
    start_passes();
    const Eigen::Index m = J.rows();
    for (int pass = 0; pass <= n; ++pass) {
      dual_system_.setIdentity();
      for (int i = 0; i < n; ++i) {
        work_[i] = held_[i] ? 0.0 : 1.0 / (lambda_ * damping_[i]);
        if (held_[i]) continue;
        for (Eigen::Index c = 0; c < m; ++c) {
          const double scaled = work_[i] * J(c, i);
          for (Eigen::Index r = c; r < m; ++r) dual_system_(r, c) += scaled * J(r, i);
        }
      }
      dual_rhs_ = current_.r;
      if (pass > 0) dual_rhs_.noalias() += J * fixed_step_;
      if (!conga::detail::cholesky_in_place(dual_system_, dual_inverse_diagonal_.data()))
        return false;
      conga::detail::cholesky_solve_in_place(dual_system_, dual_rhs_,
                                             dual_inverse_diagonal_.data());
      rhs_.noalias() = J.transpose() * dual_rhs_;
      for (int i = 0; i < n; ++i) rhs_[i] = held_[i] ? fixed_step_[i] : -work_[i] * rhs_[i];
      if (!project_trial_point()) break;
    }
    step_ = trial_.q - current_.q;
    return step_.allFinite();
  }

  /// The decrease of φ the undamped model predicts for step_: −∇φᵀs − ½ sᵀKs (K = JᵀJ in the
  /// dual form, as ‖J s‖²).
  double predicted_decrease() {
    if (dual_form_) {
      dual_rhs_.noalias() = current_.J * step_;
      return -grad_.dot(step_) - 0.5 * dual_rhs_.squaredNorm();
    }
    // With a negative-curvature step, by the probed Hessian of φ: K has no negative curvature.
    work_.noalias() = (probe_active_ ? probe_hessian_ : model()) * step_;
    return -grad_.dot(step_) - 0.5 * step_.dot(work_);
  }

  /// Cholesky factor of A_FᵀA_F + εI in normal_ (held variables decoupled), ε tiny: the
  /// minimum-norm solves below treat singular values under √ε·‖A‖ as zero.
  /// Without held variables the factor depends on AᵀA only, so it is kept until the next
  /// linearise(): the multiplier projection, the least-squares multipliers and the second-order
  /// correction at the same point share one factorisation (same bits as three).
  bool factor_normal_matrix(bool respect_held) {
    const int n = static_cast<int>(current_.q.size());
    bool decoupled = false;
    if (respect_held)
      for (int i = 0; i < n; ++i) decoupled = decoupled || held_[i];
    if (!decoupled && normal_factored_) return true;
    normal_factored_ = false;
    normal_ = AtA_;
    const double eps = 1e-12 * std::max(AtA_.diagonal().maxCoeff(), 1e-300);
    for (int i = 0; i < n; ++i) {
      if (respect_held && held_[i]) {
        normal_.row(i).setZero();
        normal_.col(i).setZero();
        normal_(i, i) = 1.0;
      } else {
        normal_(i, i) += eps;
      }
    }
    const bool factored = conga::detail::cholesky_in_place(normal_);
    normal_factored_ = factored && !decoupled;
    return factored;
  }

  /// y ← A(AᵀA + εI)⁻¹Aᵀy: the minimum-norm multiplier with the same Aᵀy. Without it the
  /// components of y along null(Aᵀ) — redundant rows of a rank-deficient constraint — would
  /// accumulate ρc there at every update and pollute the merit function.
  void project_multipliers() {
    if (!factor_normal_matrix(false)) return;
    work_.noalias() = current_.A.transpose() * y_;
    conga::detail::cholesky_solve_in_place(normal_, work_);
    y_.noalias() = current_.A * work_;
  }

  /// Second-order correction of a rejected trial point: removes the part of c(trial) that the
  /// linear model did not predict, along the minimum-norm direction (A d = −(c_t − c − A s)).
  /// This is what lets steps along a curved constraint surface through when ρ is large.
  void second_order_correction() {
    const int n = static_cast<int>(current_.q.size());
    force_ = trial_.c - current_.c;
    force_.noalias() -= current_.A * step_;
    work_.noalias() = current_.A.transpose() * force_;
    for (int i = 0; i < n; ++i)
      if (held_[i]) work_[i] = 0.0;
    if (factor_normal_matrix(true)) conga::detail::cholesky_solve_in_place(normal_, work_);
    for (int i = 0; i < n; ++i)
      trial_.q[i] = std::clamp(trial_.q[i] - work_[i], (*lower_)[i], (*upper_)[i]);
    step_ = trial_.q - current_.q;
  }

  /// The one negative-curvature probe of a solve (docs/math/solvers.md §4): the Hessian of φ at
  /// the current point by forward differences of ∇φ = Jᵀr̃ + Aᵀ(y + ρc) at fixed (y, ρ), n
  /// evaluations (counted, into trial_, which is free here), over the free variables. If it has
  /// a clearly negative eigenvalue whose eigenvector d the gradient does not move along, d is
  /// kept (unit length, held variables zero) and added to the steps from this point
  /// (add_negative_curvature_step) with the probed Hessian as the model. Returns whether it was.
  bool probe_curvature(const Problem<N>& problem, Summary& summary) {
    probe_allowed_ = false;  // once per solve
    const Eigen::Index n = current_.q.size();
    for (Eigen::Index j = 0; j < n; ++j) {
      if (is_held(j, grad_[j])) {
        probe_hessian_.col(j).setZero();
        continue;
      }
      double h = kProbeStep * std::max(1.0, std::abs(current_.q[j]));
      if (current_.q[j] + h > (*upper_)[j]) h = -h;
      trial_.q = current_.q;
      trial_.q[j] += h;
      if (!evaluate(problem, trial_, summary)) return false;
      work_.noalias() = trial_.J.transpose() * trial_.r;
      force_ = y_ + rho_ * trial_.c;
      work_.noalias() += trial_.A.transpose() * force_;
      probe_hessian_.col(j) = (work_ - grad_) / h;
    }
    force_ = y_ + rho_ * current_.c;  // as combine() left it
    probe_hessian_ = (0.5 * (probe_hessian_ + probe_hessian_.transpose())).eval();
    const double largest = probe_hessian_.cwiseAbs().maxCoeff();
    if (!(largest > 0.0) || !std::isfinite(largest)) return false;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!is_held(i, grad_[i])) continue;
      probe_hessian_.row(i).setZero();
      probe_hessian_.col(i).setZero();
      probe_hessian_(i, i) = largest;  // positive: never the lowest eigenvalue
    }
    probe_spectrum_ = probe_hessian_;
    if (!conga::detail::symmetric_eigen_in_place(probe_spectrum_, probe_vectors_)) return false;
    Eigen::Index lowest = 0;
    const double lowest_value = probe_spectrum_.diagonal().minCoeff(&lowest);
    if (!(lowest_value < -kNegativeCurvature * probe_spectrum_.diagonal().cwiseAbs().maxCoeff()))
      return false;
    probe_direction_ = probe_vectors_.col(lowest);
    for (Eigen::Index i = 0; i < n; ++i)
      if (is_held(i, grad_[i])) probe_direction_[i] = 0.0;
    const double length = probe_direction_.norm();
    if (!(length > 0.0)) return false;
    probe_direction_ /= length;
    const double slope = grad_.dot(probe_direction_);
    const double gradient_norm = grad_.norm();
    if (std::abs(slope) > kUnexplored * gradient_norm) return false;
    // Downhill if the slope is more than the differences' noise; else ±d are equally good (a
    // symmetric saddle) and the sign is fixed by the largest component, so that the choice does
    // not depend on the last bits of the slope.
    Eigen::Index largest_component = 0;
    probe_direction_.cwiseAbs().maxCoeff(&largest_component);
    const bool flip = std::abs(slope) > 1e-6 * gradient_norm
                          ? slope > 0.0
                          : probe_direction_[largest_component] < 0.0;
    if (flip) probe_direction_ = -probe_direction_;
    return true;
  }

  /// s ← Π(q + s + τd) − q with τ = ‖s‖: along d the model is unbounded below, and the length of
  /// the damped step is the trust region λ currently grants (a rejection shrinks both).
  void add_negative_curvature_step() {
    const double tau = step_.norm();
    for (Eigen::Index i = 0; i < step_.size(); ++i)
      trial_.q[i] = std::clamp(current_.q[i] + step_[i] + tau * probe_direction_[i], (*lower_)[i],
                               (*upper_)[i]);
    step_ = trial_.q - current_.q;
  }

  /// Structured BFGS update of S after an accepted step (trial_ holds the previous point):
  /// B = JᵀJ_new + S must map s = q_new − q_old to JᵀJ_new s + (A_new − A_old)ᵀŷ, the change of
  /// the constraint forces ŷ = y + ρc_new. Powell's damping keeps B positive definite.
  /// Σ ŷᵢ∇²cᵢ is linear in ŷ, so when ‖ŷ‖ shrinks S is first scaled down with it: BFGS alone
  /// would keep the curvature of early, large forces, and on a problem whose multipliers end
  /// at zero (reach_circle) that stale curvature stalls the steps along the constraint surface.
  void update_curvature(const Eigen::VectorXd& force) {
    const double force_norm = force.norm();
    if (force_norm < previous_force_norm_) S_ *= force_norm / previous_force_norm_;
    previous_force_norm_ = force_norm;
    secant_.noalias() = current_.A.transpose() * force;
    secant_.noalias() -= trial_.A.transpose() * force;
    step_ = current_.q - trial_.q;
    secant_.noalias() += JtJ_ * step_;
    model_ = JtJ_ + S_;
    bs_.noalias() = model_ * step_;
    const double sbs = step_.dot(bs_);
    double sy = step_.dot(secant_);
    // The Lagrangian curves downwards along the step: B (kept positive definite) cannot model
    // that, and what it cannot model along this step it cannot see elsewhere either — time for
    // the one curvature probe of the solve (docs/math/solvers.md §4).
    if (sy < 0.0 && probe_allowed_) probe_due_ = true;
    if (!(sbs > 0.0)) return;
    if (sy < 0.2 * sbs) {
      const double theta = 0.8 * sbs / (sbs - sy);
      secant_ *= theta;
      secant_ += (1.0 - theta) * bs_;
      sy = step_.dot(secant_);
    }
    if (!(sy > 0.0)) return;
    const double inv_sbs = 1.0 / sbs;
    const double inv_sy = 1.0 / sy;
    S_.noalias() -= inv_sbs * (bs_ * bs_.transpose());
    S_.noalias() += inv_sy * (secant_ * secant_.transpose());
  }

  static void finish(Summary& summary, Status status, std::string_view message) {
    summary.status = status;
    summary.message = message;
  }

  /// SQP mode: least-squares multipliers ŷ into multipliers_ and ∇L = ∇f + Aᵀŷ into
  /// lagrangian_gradient_ at the current point; returns ‖q − Π(q − ∇L)‖∞.
  double least_squares_multipliers();
  /// Summary::dominant_term / dominant_value at the current point (a solve that did not converge).
  void name_dominant_term(const Problem<N>& problem, double violation, Summary& summary) const;

  Options options_;
  const VectorType* lower_ = nullptr;
  const VectorType* upper_ = nullptr;
  Point current_, trial_;
  MatrixType JtJ_, AtA_, S_, model_, system_, normal_, probe_hessian_;
  MatrixType probe_spectrum_, probe_vectors_;  // the probed Hessian diagonalised, its eigenvectors
  VectorType grad_f_, grad_, rhs_, step_, fixed_step_, work_, secant_, bs_, damping_,
      lagrangian_gradient_, probe_direction_;
  bool probe_allowed_ = false;  // constrained, and no probe yet in this solve
  bool probe_due_ = false;      // the secant showed negative curvature: probe before the step
  bool probe_active_ = false;   // probe_direction_ joins the steps from the current point
  Eigen::Matrix<bool, N, 1> held_;
  Eigen::VectorXd y_, force_, multipliers_;
  double rho_ = 0.0;
  double previous_force_norm_ = 0.0;  // ‖ŷ‖ at the last curvature update
  double lambda_ = 0.0;
  bool step_clamped_ = false;  // the last step's projection held a variable the gradient left free
  bool normal_factored_ = false;  // normal_ holds the factor of AᵀA + εI at the current point
  Eigen::VectorXd small_rhs_, small_work_, small_b_;
  Eigen::MatrixXd small_gram_;
  bool dual_form_ = false;       // no constraints and fewer residual rows than variables
  Eigen::MatrixXd dual_system_;  // I + J E Jᵀ of compute_dual_step, then its factor
  Eigen::VectorXd dual_rhs_, dual_inverse_diagonal_;
};

template <int N>
void Solver<N>::solve(const Problem<N>& problem, VectorType& q, Summary& summary) {
  const Options& o = options_;
  summary.reset();

  // ---- validate --------------------------------------------------------------------------------
  if (!o.is_valid()) return finish(summary, Status::bad_input, "invalid options");
  const int n = problem.num_variables();
  const int mr = problem.num_residual_rows();
  const int mc = problem.num_constraint_rows();
  lower_ = &problem.lower_bounds();
  upper_ = &problem.upper_bounds();
  if (const std::string_view problem_error = problem.check_start(q); !problem_error.empty())
    return finish(summary, Status::bad_input, problem_error);

  // ---- workspace: allocates only when the shape changes ---------------------------------------
  current_.resize(n, mr, mc);
  trial_.resize(n, mr, mc);
  for (MatrixType* m : {&JtJ_, &AtA_, &S_, &model_, &system_, &normal_, &probe_hessian_,
                        &probe_spectrum_, &probe_vectors_})
    m->resize(n, n);
  for (VectorType* v : {&grad_f_, &grad_, &rhs_, &step_, &fixed_step_, &work_, &secant_, &bs_,
                        &damping_, &lagrangian_gradient_, &probe_direction_})
    v->resize(n);
  held_.resize(n);
  y_.resize(mc);
  force_.resize(mc);
  multipliers_.resize(mc);
  small_rhs_.resize(mc);
  small_b_.resize(mc);
  small_work_.resize(mc);
  small_gram_.resize(mc, mc);
  dual_form_ = mc == 0 && mr < n;
  dual_system_.resize(dual_form_ ? mr : 0, dual_form_ ? mr : 0);
  dual_rhs_.resize(dual_form_ ? mr : 0);
  dual_inverse_diagonal_.resize(dual_form_ ? mr : 0);
  summary.reserve_history(o.max_iterations, mc > 0);

  // ---- start -----------------------------------------------------------------------------------
  current_.q = q.cwiseMax(*lower_).cwiseMin(*upper_);
  if (!evaluate(problem, current_, summary))
    return finish(summary, Status::numerical_failure,
                  "terms not finite or not evaluable at the start point");
  q = current_.q;
  y_.setZero();
  S_.setZero();
  probe_due_ = probe_active_ = false;
  previous_force_norm_ = 0.0;
  lambda_ = o.initial_damping;
  double damping_growth = o.damping_increase_factor;
  int invalid_steps = 0;              // consecutive trial points that failed to evaluate
  bool failed_since_success = false;  // a trial point failed since the last good step
  double violation = mc > 0 ? current_.c.template lpNorm<Eigen::Infinity>() : 0.0;
  double violation_at_update = violation;  // ‖c‖∞ at the last multiplier update or raise
  double violation_at_raise = violation;   // ‖c‖∞ at the last penalty raise
  bool penalty_raised = false;             // no multiplier update since the last raise
  summary.initial_cost = 0.5 * current_.r.squaredNorm();
  summary.record(summary.initial_cost, mc > 0, violation);
  linearise(false);
  rho_ = 0.0;
  const bool stabilised = o.constraint_method == ConstraintMethod::sqp;
  probe_allowed_ = mc > 0;
  if (mc > 0) {
    // ρ₀ balances ρAᵀA against JᵀJ (10:1), so that the first steps trade cost against violation
    // instead of jumping to the nearest feasible point of the linearisation.
    const double constraint_scale = AtA_.diagonal().maxCoeff();
    double cost_scale = JtJ_.diagonal().maxCoeff();
    if (!(cost_scale > 0.0)) cost_scale = constraint_scale;
    rho_ = o.initial_penalty > 0.0  ? o.initial_penalty
           : constraint_scale > 0.0 ? 10.0 * cost_scale / constraint_scale
                                    : 1.0;
    rho_ = std::min(rho_, o.max_penalty);
  }
  combine();
  double phi = merit(current_);

  Status status = Status::max_iterations;
  std::string_view message = "iteration limit reached";
  // Outer step at the current point. SQP mode first (docs/math/solvers.md §4b): when the KKT
  // residual η of the new point with the step's multiplier y⁺ has halved since the last such
  // update, y ← y⁺ and ρ ← max(ρ, ρ₀/√η), so that the regularisation 1/ρ of the stabilised KKT
  // system shrinks with the residual (superlinear convergence, also with degenerate constraints).
  // Otherwise the augmented-Lagrangian rule: multiplier update when ‖c‖∞ shrank by
  // feasibility_decrease since the last update; otherwise, once φ is minimised for this (y, ρ)
  // (`inner_done`), a tenfold penalty — or `infeasible` if the last raise already failed to
  // reduce ‖c‖∞ and ‖c‖ is stationary (a violation that some direction still reduces means slow
  // progress, not infeasibility). Returns false when the solve must stop as infeasible.
  const double rho_start = rho_;
  const double violation_start = std::max(violation, std::numeric_limits<double>::min());
  const double gradient_start =
      std::max(projected_norm(current_.q, grad_), std::numeric_limits<double>::min());
  double residual_at_update = 1.0;  // η at the last SQP multiplier update (η = 1 at the start)
  // η = max(‖c‖∞ / ‖c₀‖∞, ‖Π(∇f + Aᵀy⁺)‖ / ‖Π∇φ₀‖): dimensionless, 1 at the start.
  const auto kkt_residual = [&] {
    work_ = grad_f_;
    work_.noalias() += current_.A.transpose() * multipliers_;  // multipliers_ holds y⁺ here
    return std::max(violation / violation_start,
                    projected_norm(current_.q, work_) / gradient_start);
  };
  const auto outer_step = [&](bool inner_done) {
    const double residual = stabilised ? kkt_residual() : 0.0;
    if (stabilised && residual <= 0.5 * residual_at_update) {
      y_ = multipliers_;
      project_multipliers();
      residual_at_update = residual;
      rho_ = std::max(rho_, std::min(o.max_penalty, rho_start / std::sqrt(residual)));
      violation_at_update = violation;
      penalty_raised = false;
    } else if (violation <= o.feasibility_decrease * violation_at_update ||
               violation <= o.constraint_tolerance) {
      y_ += rho_ * current_.c;
      project_multipliers();
      violation_at_update = violation;
      penalty_raised = false;
    } else {
      if (!inner_done) return true;
      if ((rho_ >= o.max_penalty ||
           (penalty_raised &&
            violation > (1.0 - o.infeasibility_tolerance) * violation_at_raise)) &&
          violation_stationarity() <= kStationaryViolation) {
        status = Status::infeasible;
        message = "raising the penalty no longer reduces the violation";
        return false;
      }
      rho_ = std::min(rho_ * o.penalty_increase_factor, o.max_penalty);
      penalty_raised = true;
      violation_at_raise = violation_at_update = violation;
    }
    combine();
    phi = merit(current_);
    return true;
  };
  const auto record = [&] { summary.record(0.5 * current_.r.squaredNorm(), mc > 0, violation); };
  const auto small_step = [&](double norm) {
    return norm <= o.parameter_tolerance * (current_.q.norm() + o.parameter_tolerance);
  };
  // The step-size and cost-change tests end the solve; they count as `converged` only when the
  // damping is small or the point (nearly) stationary, else the damping, not optimality, ended
  // the progress (kStationarity). With
  // constraints, ∇φ carries ρAᵀc from the multiplier estimate y + ρc; a c within the
  // constraint tolerance leaves that much of the gradient unresolved (kStationarity).
  const double start_stationarity = std::max(
      o.gradient_tolerance, kStationarity * std::max(1.0, projected_norm(current_.q, grad_)));
  // SQP mode judges those stops by the Lagrangian gradient with the least-squares multipliers
  // instead (docs/math/solvers.md §6): ∇φ there carries ρc with ρ up to 10⁶–10⁸, so "λ small"
  // or "∇φ below ρ‖Aᵀc‖" let reach_point stop on the cost change one step early, with
  // ‖∇L‖ = 2·10⁻¹⁰ and the other arm moved by 1.3·10⁻¹⁰ rad (one more step: 2·10⁻¹³ rad).
  // A cost change that vanishes away from such a point does not stop the solve: the step that
  // removed that last 2·10⁻¹⁰ of ∇L changed φ ≈ 0.4 by 10⁻¹⁵, below function_tolerance — near
  // the end the gradient resolves the progress, the cost no longer does.
  // `optimality()` is that gradient once the constraints are met (∞ before: no stop test
  // applies). It costs two small factorisations and is only needed when a stop test asks, so it
  // is computed then, once per point (the report reuses it).
  const bool least_squares_optimality = mc > 0 && stabilised;
  double optimality_value = 0.0;
  bool optimality_known = false;  // optimality_value belongs to the current point
  const auto optimality = [&] {
    if (!optimality_known) {
      optimality_value = !least_squares_optimality ? 0.0
                         : violation > o.constraint_tolerance
                             ? std::numeric_limits<double>::infinity()
                             : least_squares_multipliers();
      optimality_known = true;
    }
    return optimality_value;
  };
  // The projected gradient below which a vanishing step or cost change counts as stationary
  // (outside SQP mode): start_stationarity, and with constraints at least ρ‖Aᵀc‖∞.
  const auto stationarity_allowance = [&] {
    double allowed = start_stationarity;
    if (mc > 0) {
      work_.noalias() = current_.A.transpose() * current_.c;
      allowed = std::max(allowed, rho_ * work_.template lpNorm<Eigen::Infinity>());
    }
    return allowed;
  };
  // Returns whether the solve ends (status and message set); in SQP mode a cost change far from
  // a KKT point (`keep_going_if_not_stationary`) does not end it, nor outside it one whose step
  // the projection clamped (see vanished_at_the_bounds below): a small λ then says nothing.
  const auto stop_on_small_change = [&](std::string_view which, std::string_view not_stationary,
                                        bool keep_going_if_not_stationary = false) {
    if (least_squares_optimality) {
      const double allowed = std::max(
          o.gradient_tolerance, kGradientResolution * grad_f_.template lpNorm<Eigen::Infinity>());
      if (optimality() <= allowed) {
        status = Status::converged;
        message = which;
        return true;
      }
      if (keep_going_if_not_stationary) return false;
      status = Status::stalled;
      message = not_stationary;
      return true;
    }
    const bool stationary = projected_norm(current_.q, grad_) <= stationarity_allowance();
    if (!stationary && step_clamped_ && keep_going_if_not_stationary) return false;
    if (stationary || (lambda_ <= kUndampedDamping && !step_clamped_)) {
      status = Status::converged;
      message = which;
    } else {
      status = Status::stalled;
      message = not_stationary;
    }
    return true;
  };
  const auto stop_on_small_step = [&] {
    stop_on_small_change("step size", "step size vanished with a large projected gradient");
  };

  for (int iteration = 0;; ++iteration) {
    const bool feasible = violation <= o.constraint_tolerance;
    // First-order optimality: ∇φ = ∇f + Aᵀ(y + ρc) is the Lagrangian gradient with the
    // multiplier estimate y + ρc; projected onto the box it vanishes at a KKT point.
    if (feasible && projected_norm(current_.q, grad_) <= o.gradient_tolerance) {
      status = Status::converged;
      message = "gradient";
      break;
    }
    if (iteration >= o.max_iterations) break;
    ++summary.iterations;

    bool accepted = false;
    double decrease = 0.0;
    double predicted = 0.0;
    if (probe_due_) {
      probe_due_ = false;
      probe_active_ = probe_curvature(problem, summary);
    }
    if (compute_step()) {
      if (probe_active_) add_negative_curvature_step();
      // Decrease of φ predicted by the undamped model ½sᵀKs + ∇φᵀs for the projected step.
      predicted = predicted_decrease();
      // A vanishing step ends the solve, unless it only vanishes because trial points kept
      // failing to evaluate (then the damping, not convergence, made it small).
      // Nor does it end the solve when the projection made it vanish away from a KKT point:
      // variables that the gradient test left free (−∇ points into the box) were clamped because
      // the damped Newton step pushes them out, and the reduced step of the others is then ~0.
      // (A bounded planar reach stopped so, "converged" with a projected gradient of 0.2.) That
      // step is rejected instead: a larger λ turns it towards the scaled gradient, which moves
      // those variables inwards. SQP mode's stop tests measure optimality themselves.
      bool vanished_at_the_bounds = false;
      if (feasible && !failed_since_success && small_step(step_.norm())) {
        if (step_clamped_ && !least_squares_optimality &&
            projected_norm(current_.q, grad_) > stationarity_allowance()) {
          vanished_at_the_bounds = true;
        } else {
          stop_on_small_step();
          break;
        }
      }
      if (vanished_at_the_bounds) {
        // rejected below
      } else if (evaluate(problem, trial_, summary)) {
        invalid_steps = 0;
        decrease = merit_decrease(current_, trial_);
        double ratio = predicted > 0.0 ? decrease / predicted : -1.0;
        // Below the rounding level of φ the gain ratio is noise, while the model (built from
        // gradients, which keep their digits) is not: such a step is taken as it is.
        const double rounding = kRoundingLevel * std::max(std::abs(phi), 1e-300);
        const auto at_rounding_level = [&] {
          return !failed_since_success && predicted >= 0.0 && predicted <= rounding &&
                 std::abs(decrease) <= rounding;
        };
        // A ratio that is noise is no sign of the Maratos effect either: the second-order
        // correction (and its evaluation) is for steps the rounding rule would not take.
        if (!(ratio > o.min_relative_decrease) && mc > 0 && predicted > 0.0 &&
            !at_rounding_level()) {
          second_order_correction();
          if (evaluate(problem, trial_, summary)) {
            decrease = merit_decrease(current_, trial_);
            ratio = decrease / predicted;
          } else {
            ratio = -1.0;
          }
        }
        if (ratio > o.min_relative_decrease) {
          accepted = true;
          failed_since_success = false;
          lambda_ *= std::max(o.damping_decrease_factor, 1.0 - std::pow(2.0 * ratio - 1.0, 3));
          lambda_ = std::max(lambda_, o.min_damping);
          damping_growth = o.damping_increase_factor;
        } else if (at_rounding_level()) {
          accepted = true;
        }
      } else {
        failed_since_success = true;
        if (++invalid_steps >= o.max_invalid_steps) {
          status = Status::numerical_failure;
          message = "terms not finite or not evaluable at the trial points";
          break;
        }
      }
    }

    if (!accepted) {
      record();
      lambda_ *= damping_growth;
      damping_growth *= 2.0;
      if (lambda_ > o.max_damping) {
        // If trial points kept failing, the failures, not the model, stopped the progress.
        status = failed_since_success ? Status::numerical_failure : Status::stalled;
        message = failed_since_success ? "terms not finite or not evaluable near the iterate"
                                       : "damping exceeded max_damping";
        break;
      }
      continue;
    }

    // ---- accepted ---------------------------------------------------------------------------
    ++summary.accepted_steps;
    current_.swap(trial_);  // trial_ now holds the previous point
    optimality_known = false;
    probe_active_ = false;  // the probe belonged to the previous point
    const double phi_before = phi;
    const double step_norm = (current_.q - trial_.q).norm();
    linearise(true);
    if (mc > 0) {
      if (stabilised) {
        // y⁺ = y + ρ(c_old + A_old s), the multiplier of the stabilised KKT system.
        work_ = current_.q - trial_.q;
        force_ = trial_.c;
        force_.noalias() += trial_.A * work_;
        multipliers_ = y_ + rho_ * force_;
        update_curvature(multipliers_);
      } else {
        force_ = y_ + rho_ * current_.c;
        update_curvature(force_);
      }
    }
    combine();
    phi = merit(current_);
    if (mc > 0) {
      violation = current_.c.template lpNorm<Eigen::Infinity>();
      // φ counts as minimised for this (y, ρ) once its projected gradient is a tenth of the
      // change a multiplier update would make to it (ρAᵀc).
      work_.noalias() = current_.A.transpose() * current_.c;
      const double correction = rho_ * work_.template lpNorm<Eigen::Infinity>();
      const bool inner_done =
          projected_norm(current_.q, grad_) <= std::max(o.gradient_tolerance, 0.1 * correction);
      if (!outer_step(inner_done)) {
        record();
        break;
      }
    }
    record();
    if (violation <= o.constraint_tolerance) {
      if (std::max(predicted, std::abs(decrease)) <= o.function_tolerance * std::abs(phi_before)) {
        if (stop_on_small_change("cost change",
                                 "cost change vanished with a large projected gradient", true))
          break;
      }
      if (small_step(step_norm)) {
        stop_on_small_step();
        break;
      }
    }
  }

  // ---- report ----------------------------------------------------------------------------------
  q = current_.q;
  summary.final_cost = 0.5 * current_.r.squaredNorm();
  summary.constraint_violation = violation;
  summary.gradient_norm = projected_norm(current_.q, grad_);
  summary.penalty = rho_;
  summary.damping = lambda_;
  for (int i = 0; i < n; ++i) summary.active_bounds += is_held(i, grad_[i]) ? 1 : 0;
  if (mc > 0 && stabilised) {
    // The least-squares multipliers and their Lagrangian gradient (see
    // least_squares_multipliers), the measure the cost-change and step-size stops judged.
    // Computed in the loop already if a stop test asked at this point (multipliers_ unchanged).
    summary.gradient_norm = optimality_known && violation <= o.constraint_tolerance
                                ? optimality_value
                                : least_squares_multipliers();
  }
  if (mc > 0) {
    if (!stabilised) multipliers_ = y_ + rho_ * current_.c;
    // However the loop ended, a violated constraint at a stationary point of ‖c‖ is infeasible.
    if (violation > o.constraint_tolerance && status != Status::numerical_failure &&
        status != Status::infeasible && violation_stationarity() <= kStationaryViolation) {
      status = Status::infeasible;
      message = "constraint violation is stationary";
    }
  }
  if (status != Status::converged) name_dominant_term(problem, violation, summary);
  finish(summary, status, message);
}

template <int N>
void Solver<N>::name_dominant_term(const Problem<N>& problem,
                                   double violation,
                                   Summary& summary) const {
  const bool violated = current_.c.size() > 0 && violation > options_.constraint_tolerance;
  const auto& terms = violated ? problem.constraint_terms() : problem.residual_terms();
  const Eigen::VectorXd& values = violated ? current_.c : current_.r;
  Eigen::Index row = 0;
  int worst = -1;
  double worst_value = -1.0;
  for (int k = 0; k < static_cast<int>(terms.size()); ++k) {
    const auto segment = values.segment(row, terms[k].rows);
    // r is stored weighted (√w r), so ½‖segment‖² is the term's share of f.
    const double value =
        violated ? segment.template lpNorm<Eigen::Infinity>() : 0.5 * segment.squaredNorm();
    if (value > worst_value) {
      worst_value = value;
      worst = k;
    }
    row += terms[k].rows;
  }
  if (worst < 0) return;
  const std::string& name = terms[static_cast<std::size_t>(worst)].name;
  if (!name.empty()) {
    summary.dominant_term.assign(name);
  } else {
    summary.dominant_term.assign(violated ? "constraint " : "residual ");
    summary.dominant_term.append(std::to_string(worst));
  }
  summary.dominant_value = worst_value;
}

/// Least-squares multipliers at the current point, ŷ = argmin ‖(∇f + Aᵀŷ)_F‖₂ over the free
/// variables F, into multipliers_, and ∇L = ∇f + Aᵀŷ into lagrangian_gradient_ (F judged with
/// ∇φ, grad_); returns ‖q − Π(q − ∇L)‖∞. The SQP mode stops on and reports these: its
/// iterate's ∇φ carries ρc, which at ρ ≈ 10⁸ and ‖c‖ ≈ 10⁻¹⁵ is rounding, not a gradient. (A_F A_Fᵀ
/// + εI)ŷ = −A_F ∇f_F is solved with two steps of iterative refinement, so that ε (which keeps a
/// rank-deficient A_F factorable) leaves ∇L accurate to rounding along every direction A_F
/// resolves.
template <int N>
double Solver<N>::least_squares_multipliers() {
  const Eigen::Index n = current_.q.size();
  const Eigen::Index m = current_.c.size();
  for (Eigen::Index i = 0; i < n; ++i) held_[i] = is_held(i, grad_[i]);
  small_gram_.setZero();
  small_b_.setZero();
  for (Eigen::Index k = 0; k < n; ++k) {
    if (held_[k]) continue;
    const auto a = current_.A.col(k);
    for (Eigen::Index j = 0; j < m; ++j) {
      small_b_[j] -= a[j] * grad_f_[k];
      for (Eigen::Index i = j; i < m; ++i) small_gram_(i, j) += a[i] * a[j];
    }
  }
  multipliers_.setZero();
  lagrangian_gradient_ = grad_f_;
  const double scale = small_gram_.diagonal().maxCoeff();
  if (!(scale > 0.0)) return projected_norm(current_.q, lagrangian_gradient_);
  // Keep G = A_F A_Fᵀ in the strict upper triangle and small_work_ (diagonal) for the residuals.
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index i = j + 1; i < m; ++i) small_gram_(j, i) = small_gram_(i, j);
  small_work_ = small_gram_.diagonal();
  for (Eigen::Index i = 0; i < m; ++i) small_gram_(i, i) += 1e-12 * scale;
  if (!conga::detail::cholesky_in_place(small_gram_))
    return projected_norm(current_.q, lagrangian_gradient_);
  small_rhs_ = small_b_;
  conga::detail::cholesky_solve_in_place(small_gram_, small_rhs_);
  multipliers_ = small_rhs_;
  for (int refinement = 0; refinement < 2; ++refinement) {  // ŷ ← ŷ + (G + εI)⁻¹(b − Gŷ)
    for (Eigen::Index i = 0; i < m; ++i) {
      double product = small_work_[i] * multipliers_[i];
      for (Eigen::Index j = 0; j < m; ++j)
        if (j != i) product += small_gram_(std::min(i, j), std::max(i, j)) * multipliers_[j];
      small_rhs_[i] = small_b_[i] - product;
    }
    conga::detail::cholesky_solve_in_place(small_gram_, small_rhs_);
    multipliers_ += small_rhs_;
  }
  // The refinement resolves ŷ along range(A_F) but lets rounding grow along null(A_Fᵀ) (by up to
  // 1/ε); the minimum-norm ŷ with the same Aᵀŷ removes that: ŷ ← A(AᵀA + εI)⁻¹Aᵀŷ.
  if (factor_normal_matrix(false)) {
    work_.noalias() = current_.A.transpose() * multipliers_;
    conga::detail::cholesky_solve_in_place(normal_, work_);
    multipliers_.noalias() = current_.A * work_;
  }
  lagrangian_gradient_.noalias() += current_.A.transpose() * multipliers_;
  return projected_norm(current_.q, lagrangian_gradient_);
}

/// One-call convenience: `Solver<N>(options).solve(problem, q)`.
template <int N>
Summary solve(const Problem<N>& problem, Vector<N>& q, const Options& options = Options{}) {
  Solver<N> solver(options);
  return solver.solve(problem, q);
}

// One size's explicit instantiation of the solver, written once for every place that names it:
// PREFIX `template` defines it (src/precompiled/solver.cpp, tests/optim/small_solvers.cpp),
// `extern template` declares it. Used inside namespace conga::optim.
#define CONGA_OPTIM_SOLVER_INSTANTIATION(PREFIX, N) \
  PREFIX class Solver<N>;                           \
  PREFIX Summary solve<N>(const Problem<N>&, Vector<N>&, const Options&);
#define CONGA_OPTIM_SOLVER_DEFINITION(N) CONGA_OPTIM_SOLVER_INSTANTIATION(template, N)
#define CONGA_OPTIM_SOLVER_DECLARATION(N) CONGA_OPTIM_SOLVER_INSTANTIATION(extern template, N)

// The sizes conga::precompiled compiles the solver for (one arm of 6 or 7 joints, two arms of 12,
// 13 or 14, run-time sized): one list for the declarations below and the explicit
// instantiations in src/precompiled/solver.cpp.
#define CONGA_OPTIM_PRECOMPILED_SIZES(X) X(6) X(7) X(12) X(13) X(14) X(Eigen::Dynamic)

#if defined(CONGA_PRECOMPILED)
// A program linking conga::precompiled does not instantiate Solver<N>::solve for those sizes,
// about a fifth of a dual-arm program's compile time.
CONGA_OPTIM_PRECOMPILED_SIZES(CONGA_OPTIM_SOLVER_DECLARATION)
#endif

}  // namespace conga::optim
