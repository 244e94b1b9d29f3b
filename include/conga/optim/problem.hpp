#pragma once
/// A nonlinear least-squares problem over a joint vector q ∈ Rⁿ:
///
///     minimise   f(q) = ½ Σᵢ wᵢ ‖rᵢ(q)‖²
///     subject to c(q) = 0            (stacked equality constraints, paper eq. 23)
///                lower ≤ q ≤ upper   (box limits, e.g. the Panda's joint limits)
///
/// Every term (residual or constraint) is a callable that returns its value and, on request, its
/// Jacobian with respect to the *whole* joint vector in the same call. Terms are type-erased once
/// at set-up (std::function); evaluating them later allocates nothing.
///
/// The number of variables is a template parameter: `Problem<14>` keeps every n×n matrix of the
/// solver on the stack (the dual-arm case), `Problem<>` (= `Problem<Eigen::Dynamic>`) sizes them
/// at run time. Residual and constraint row counts are always run-time values.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <concepts>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace conga::optim {

/// Joint vector with N entries (N may be Eigen::Dynamic).
template <int N>
using Vector = Eigen::Matrix<double, N, 1>;

/// Rows of stacked Jacobians: any number of rows, one column per variable (column-major).
template <int N>
using StackedJacobian = Eigen::Matrix<double, Eigen::Dynamic, N>;

/// What a term writes its Jacobian into: a block of rows of the stacked Jacobian, rows × n.
template <int N>
using JacobianRef = Eigen::Ref<StackedJacobian<N>>;

/// What a term writes its value into: a segment of the stacked residual, `rows` entries.
using ValueRef = Eigen::Ref<Eigen::VectorXd>;

/// The erased form of a term: `ok = evaluate(q, value, J_value_q)`.
/// - `value` has exactly the term's row count; every entry must be written.
/// - `J_value_q` is nullptr when only the value is wanted; otherwise it points at a rows × n
///   block that the problem has zeroed, so a term that depends on a few joints only writes
///   those columns.
/// - Returning false means "cannot be evaluated here" (outside the term's domain); the solver
///   then treats the point like a non-finite one (see Solver).
template <int N>
using TermFunction =
    std::function<bool(const Vector<N>& q, ValueRef value, JacobianRef<N>* J_value_q)>;

/// One residual or constraint term as stored by the problem.
template <int N>
struct Term {
  TermFunction<N> evaluate;
  int rows = 0;
  double weight = 1.0;       ///< wᵢ in f = ½ Σ wᵢ‖rᵢ‖² (1 for constraints)
  double sqrt_weight = 1.0;  ///< √wᵢ, applied to value and Jacobian rows
  std::string name;          ///< for messages only
};

/// Residual terms, equality-constraint terms and box limits over N variables.
///
/// Set-up functions (`add_residual`, `add_constraint`) throw std::invalid_argument for arguments
/// that are wrong in themselves (rows ≤ 0, weight ≤ 0 or not finite, an empty callable). Data
/// whose validity the solver judges together with the start point — bounds of the wrong size,
/// NaN bounds, lower > upper — are stored as given and reported by `Solver::solve` as
/// `Status::bad_input`, so that nothing throws on the solving path.
template <int N = Eigen::Dynamic>
class Problem {
 public:
  static constexpr int compile_time_variables = N;
  using VectorType = Vector<N>;
  using JacobianType = StackedJacobian<N>;

  /// A problem over `num_variables` unbounded variables. For a fixed N the argument may be
  /// omitted; giving a different value throws std::invalid_argument.
  explicit Problem(int num_variables = N) : num_variables_(num_variables) {
    if constexpr (N != Eigen::Dynamic) {
      if (num_variables != N)
        throw std::invalid_argument("conga::optim::Problem<" + std::to_string(N) +
                                    ">: num_variables is " + std::to_string(num_variables));
    }
    if (num_variables <= 0)
      throw std::invalid_argument("conga::optim::Problem: num_variables must be positive, got " +
                                  std::to_string(num_variables));
    lower_ = VectorType::Constant(num_variables, -std::numeric_limits<double>::infinity());
    upper_ = VectorType::Constant(num_variables, std::numeric_limits<double>::infinity());
  }

  /// Adds the residual term `weight/2 · ‖r(q)‖²` to the cost. `f` is callable as
  /// `f(const VectorType& q, ValueRef value, JacobianRef<N>* J_value_q)` returning bool (false =
  /// cannot evaluate here) or void. Returns the term's index among the residual terms.
  template <class F>
  int add_residual(int rows, F&& f, double weight = 1.0, std::string name = {}) {
    check_term(rows, weight, name, "add_residual");
    residuals_.push_back(make_term(rows, std::forward<F>(f), weight, std::move(name)));
    residual_rows_ += rows;
    return static_cast<int>(residuals_.size()) - 1;
  }

  /// The same for a residual that knows its row count (`f.rows()`: every cdts residual,
  /// JointChangeResidual): `problem.add_residual(reach)` instead of
  /// `problem.add_residual(reach.rows(), reach)`.
  template <class F>
  requires requires(const std::decay_t<F>& f) {
    { f.rows() } -> std::convertible_to<int>;
  }
  int add_residual(F&& f, double weight = 1.0, std::string name = {}) {
    const int rows = static_cast<int>(f.rows());
    return add_residual(rows, std::forward<F>(f), weight, std::move(name));
  }

  /// Adds the equality constraint c(q) = 0 (`rows` scalar equations), same callable shape as
  /// `add_residual`. Returns the term's index among the constraint terms.
  template <class F>
  int add_constraint(int rows, F&& f, std::string name = {}) {
    check_term(rows, 1.0, name, "add_constraint");
    constraints_.push_back(make_term(rows, std::forward<F>(f), 1.0, std::move(name)));
    constraint_rows_ += rows;
    return static_cast<int>(constraints_.size()) - 1;
  }
  /// add_constraint for a term that knows its row count (`f.rows()`).
  template <class F>
  requires requires(const std::decay_t<F>& f) {
    { f.rows() } -> std::convertible_to<int>;
  }
  int add_constraint(F&& f, std::string name = {}) {
    const int rows = static_cast<int>(f.rows());
    return add_constraint(rows, std::forward<F>(f), std::move(name));
  }

  /// Box limits lower ≤ q ≤ upper (±infinity for an unbounded side). Checked by the solver.
  void set_bounds(const VectorType& lower, const VectorType& upper) {
    lower_ = lower;
    upper_ = upper;
  }
  /// One side of one variable's box. Throws std::out_of_range unless 0 ≤ i < num_variables()
  /// (the value itself is judged by the solver, as for set_bounds).
  void set_lower_bound(int i, double value) { lower_(checked_index(i, "set_lower_bound")) = value; }
  void set_upper_bound(int i, double value) { upper_(checked_index(i, "set_upper_bound")) = value; }

  [[nodiscard]] int num_variables() const noexcept { return num_variables_; }
  /// Total rows of all residual terms (the length of the stacked residual r).
  [[nodiscard]] int num_residual_rows() const noexcept { return residual_rows_; }
  /// Total rows of all constraint terms (the length of the stacked constraint c).
  [[nodiscard]] int num_constraint_rows() const noexcept { return constraint_rows_; }
  [[nodiscard]] const std::vector<Term<N>>& residual_terms() const noexcept { return residuals_; }
  [[nodiscard]] const std::vector<Term<N>>& constraint_terms() const noexcept {
    return constraints_;
  }
  [[nodiscard]] const VectorType& lower_bounds() const noexcept { return lower_; }
  [[nodiscard]] const VectorType& upper_bounds() const noexcept { return upper_; }

  /// Empty when `q` and the bounds can start a solve; otherwise what is wrong (a literal). Both
  /// solvers call it and return Status::bad_input with this message.
  [[nodiscard]] std::string_view check_start(const VectorType& q) const noexcept {
    if (q.size() != num_variables_) return "start point has the wrong size";
    if (!q.allFinite()) return "start point is not finite";
    if (lower_.size() != num_variables_ || upper_.size() != num_variables_)
      return "bounds have the wrong size";
    if (lower_.hasNaN() || upper_.hasNaN()) return "bounds contain NaN";
    if ((lower_.array() > upper_.array()).any()) return "a lower bound exceeds its upper bound";
    if (residual_rows_ + constraint_rows_ == 0) return "problem has no terms";
    return {};
  }

  /// Stacked weighted residual r̃ = [√w₀ r₀; √w₁ r₁; …] (so that f = ½‖r̃‖²) and, if `J` is not
  /// null, its Jacobian. `r` and `*J` must already have num_residual_rows() rows (no resizing
  /// here: this runs inside the solver's loop). Returns false if a term refused.
  bool evaluate_residuals(const VectorType& q, Eigen::VectorXd& r, JacobianType* J) const {
    return evaluate_stack(residuals_, q, r, J);
  }

  /// Stacked constraint c = [c₀; c₁; …] and, if `A` is not null, its Jacobian (same contract).
  bool evaluate_constraints(const VectorType& q, Eigen::VectorXd& c, JacobianType* A) const {
    return evaluate_stack(constraints_, q, c, A);
  }

  /// f(q) = ½ Σ wᵢ‖rᵢ(q)‖², NaN if a term refuses. Allocates: for tests and reports, not loops.
  [[nodiscard]] double cost(const VectorType& q) const {
    Eigen::VectorXd r(residual_rows_);
    if (!evaluate_residuals(q, r, nullptr)) return std::numeric_limits<double>::quiet_NaN();
    return 0.5 * r.squaredNorm();
  }

 private:
  /// i as an index into the bounds; also after a set_bounds of the wrong size, whose vectors
  /// are what is indexed.
  [[nodiscard]] Eigen::Index checked_index(int i, const char* where) const {
    const Eigen::Index size = std::min(lower_.size(), upper_.size());
    if (i < 0 || i >= num_variables_ || i >= size)
      throw std::out_of_range("conga::optim::Problem::" + std::string(where) + ": variable " +
                              std::to_string(i) + " of a problem with " +
                              std::to_string(num_variables_) + " variables");
    return i;
  }

  void check_term(int rows, double weight, const std::string& name, const char* where) const {
    const std::string who = "conga::optim::Problem::" + std::string(where) +
                            (name.empty() ? std::string() : " ('" + name + "')");
    if (rows <= 0)
      throw std::invalid_argument(who + ": rows must be positive, got " + std::to_string(rows));
    if (!(weight > 0.0) || !std::isfinite(weight))
      throw std::invalid_argument(who + ": weight must be positive and finite, got " +
                                  std::to_string(weight));
  }

  template <class F>
  static Term<N> make_term(int rows, F&& f, double weight, std::string name) {
    using Fn = std::decay_t<F>;
    static_assert(std::is_invocable_v<Fn&, const VectorType&, ValueRef, JacobianRef<N>*>,
                  "a term is callable as f(const Vector<N>& q, ValueRef value, "
                  "JacobianRef<N>* J_value_q)");
    using Result = std::invoke_result_t<Fn&, const VectorType&, ValueRef, JacobianRef<N>*>;
    static_assert(std::is_void_v<Result> || std::is_convertible_v<Result, bool>,
                  "a term returns bool (false = cannot evaluate here) or void");
    if constexpr (std::is_constructible_v<bool, const Fn&>) {  // std::function, pointers
      if (!static_cast<bool>(f))
        throw std::invalid_argument("conga::optim::Problem: empty callable for term '" + name +
                                    "'");
    }
    Term<N> term;
    term.rows = rows;
    term.weight = weight;
    term.sqrt_weight = std::sqrt(weight);
    term.name = std::move(name);
    if constexpr (std::is_void_v<Result>) {
      term.evaluate = [fn = Fn(std::forward<F>(f))](const VectorType& q, ValueRef value,
                                                    JacobianRef<N>* J) mutable {
        fn(q, value, J);
        return true;
      };
    } else {
      term.evaluate = [fn = Fn(std::forward<F>(f))](const VectorType& q, ValueRef value,
                                                    JacobianRef<N>* J) mutable {
        return static_cast<bool>(fn(q, value, J));
      };
    }
    return term;
  }

  bool evaluate_stack(const std::vector<Term<N>>& terms,
                      const VectorType& q,
                      Eigen::VectorXd& value,
                      JacobianType* J) const {
    if (J != nullptr) J->setZero();
    Eigen::Index row = 0;
    for (const Term<N>& term : terms) {
      ValueRef segment = value.segment(row, term.rows);
      bool ok;
      if (J != nullptr) {
        JacobianRef<N> block = J->middleRows(row, term.rows);
        ok = term.evaluate(q, segment, &block);
        if (term.sqrt_weight != 1.0) block *= term.sqrt_weight;
      } else {
        ok = term.evaluate(q, segment, nullptr);
      }
      if (!ok) return false;
      if (term.sqrt_weight != 1.0) segment *= term.sqrt_weight;
      row += term.rows;
    }
    return true;
  }

  int num_variables_;
  int residual_rows_ = 0;
  int constraint_rows_ = 0;
  std::vector<Term<N>> residuals_;
  std::vector<Term<N>> constraints_;
  VectorType lower_;
  VectorType upper_;
};

}  // namespace conga::optim
