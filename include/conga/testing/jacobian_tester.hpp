#pragma once
/// Finite-difference checks of analytic Jacobians, for conga's tests and for users' own residuals.
///
/// Independent of any test framework (it returns a `JacobianCheck`, which says whether the check
/// passed and, if not, where the worst entry is); conga's GoogleTest helpers wrap it
/// (tests/common/jacobian_tester.hpp). Typical use on a residual term of an optim::Problem:
///
///   const auto check = conga::verification::check_residual_jacobian(my_term, rows, q);
///   if (!check.passed(1e-6)) std::puts(check.report().c_str());
///
/// Central differences have an O(h²) truncation error and an O(ε/h) rounding error; with the
/// default step h = 1e-6 · max(1, |q_i|) a correct double-precision Jacobian agrees to about 1e-8
/// in the mixed measure below, so a tolerance of 1e-6 separates right from wrong by two orders.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>

#include "conga/optim/problem.hpp"

namespace conga::verification {

/// Central differences of any f: Rⁿ → Rᵐ (callable as `Eigen::VectorXd f(const Eigen::VectorXd&)`)
/// at x, with step h = step · max(1, |x_i|) per column.
template <class F>
[[nodiscard]] Eigen::MatrixXd central_difference(const F& f,
                                                 const Eigen::VectorXd& x,
                                                 double step = 1e-6) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd J(f0.size(), x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double h = step * std::max(1.0, std::abs(x[i]));
    Eigen::VectorXd xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    J.col(i) = (f(xp) - f(xm)) / (2.0 * h);
  }
  return J;
}

/// Largest |A_ij − B_ij| / (1 + |B_ij|): absolute near zero, relative for large entries; +∞ for a
/// NaN entry. `row`/`col` receive where it is.
[[nodiscard]] inline double max_mixed_error(const Eigen::MatrixXd& A,
                                            const Eigen::MatrixXd& B,
                                            Eigen::Index* row = nullptr,
                                            Eigen::Index* col = nullptr) {
  double worst = 0.0;
  for (Eigen::Index r = 0; r < A.rows(); ++r)
    for (Eigen::Index c = 0; c < A.cols(); ++c) {
      const double e = std::abs(A(r, c) - B(r, c)) / (1.0 + std::abs(B(r, c)));
      if (!(e <= worst)) {  // also catches NaN
        worst = std::isnan(e) ? std::numeric_limits<double>::infinity() : e;
        if (row) *row = r;
        if (col) *col = c;
      }
    }
  return worst;
}

/// The outcome of comparing an analytic Jacobian with central differences.
struct JacobianCheck {
  bool evaluated = false;    ///< the term evaluated at q (and at every stepped point)
  bool sizes_match = false;  ///< analytic and numeric have the same shape
  bool value_consistent =
      true;  ///< the value-only call gave the value of the full call, bit for bit
  double worst_error = std::numeric_limits<double>::infinity();  ///< max_mixed_error
  Eigen::Index row = 0, col = 0;                                 ///< where worst_error is
  Eigen::MatrixXd analytic, numeric;

  [[nodiscard]] bool passed(double tolerance) const noexcept {
    return evaluated && sizes_match && value_consistent && worst_error <= tolerance;
  }
  /// One line: what failed, or the worst entry and its two values.
  [[nodiscard]] std::string report() const {
    std::ostringstream out;
    if (!evaluated) return "the term could not be evaluated (returned false) at q or near it";
    if (!sizes_match) {
      out << "size mismatch: analytic " << analytic.rows() << "x" << analytic.cols() << ", numeric "
          << numeric.rows() << "x" << numeric.cols();
      return out.str();
    }
    if (!value_consistent) out << "the value-only call differs from the full call; ";
    out << "worst mixed error " << worst_error << " at (" << row << ", " << col << "): analytic "
        << analytic(row, col) << ", numeric " << numeric(row, col);
    return out.str();
  }
};

/// Compares two Jacobians that are already computed.
[[nodiscard]] inline JacobianCheck compare_jacobians(const Eigen::MatrixXd& analytic,
                                                     const Eigen::MatrixXd& numeric) {
  JacobianCheck check;
  check.evaluated = true;
  check.analytic = analytic;
  check.numeric = numeric;
  check.sizes_match = analytic.rows() == numeric.rows() && analytic.cols() == numeric.cols();
  if (check.sizes_match)
    check.worst_error = max_mixed_error(analytic, numeric, &check.row, &check.col);
  return check;
}

namespace detail {
template <int N, class Term>
bool call_term(Term& term,
               const optim::Vector<N>& q,
               Eigen::VectorXd& r,
               optim::JacobianRef<N>* J) {
  using Result = decltype(term(q, optim::ValueRef(r), J));
  if constexpr (std::is_void_v<Result>) {
    term(q, optim::ValueRef(r), J);
    return true;
  } else {
    return static_cast<bool>(term(q, optim::ValueRef(r), J));
  }
}
}  // namespace detail

/// Checks a residual or constraint term of an optim::Problem<N> (callable as
/// `term(const Vector<N>& q, ValueRef r, JacobianRef<N>* J)`, returning bool or void) at q: its
/// Jacobian against central differences of its value, and its value-only call against the full
/// call. `rows` is the term's row count.
template <int N, class Term>
[[nodiscard]] JacobianCheck check_residual_jacobian(Term& term,
                                                    int rows,
                                                    const optim::Vector<N>& q,
                                                    double step = 1e-6) {
  JacobianCheck check;
  Eigen::VectorXd r(rows), r_value_only(rows);
  optim::StackedJacobian<N> J = optim::StackedJacobian<N>::Zero(rows, q.size());
  optim::JacobianRef<N> block = J;
  if (!detail::call_term<N>(term, q, r, &block) ||
      !detail::call_term<N>(term, q, r_value_only, nullptr))
    return check;
  check.value_consistent =
      std::equal(r.data(), r.data() + rows, r_value_only.data(),
                 [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); });
  bool evaluable = true;
  const auto value = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd out = Eigen::VectorXd::Zero(rows);
    const optim::Vector<N> xq = x;
    if (!detail::call_term<N>(term, xq, out, nullptr)) evaluable = false;
    return out;
  };
  const Eigen::MatrixXd numeric = central_difference(value, Eigen::VectorXd(q), step);
  const bool consistent = check.value_consistent;
  check = compare_jacobians(Eigen::MatrixXd(J), numeric);
  check.value_consistent = consistent;
  check.evaluated = evaluable;
  return check;
}

/// The same for a term that knows its row count (`term.rows()`: cdts residuals,
/// optim::JointChangeResidual).
template <int N, class Term>
requires requires(const Term& t) {
  t.rows();
}
[[nodiscard]] JacobianCheck check_residual_jacobian(Term& term,
                                                    const optim::Vector<N>& q,
                                                    double step = 1e-6) {
  return check_residual_jacobian<N>(term, static_cast<int>(term.rows()), q, step);
}

}  // namespace conga::verification
