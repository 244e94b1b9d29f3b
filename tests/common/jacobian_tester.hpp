#pragma once
/// Generic finite-difference Jacobian checker shared by every module's tests.
///
/// `central_difference(f, x)` differentiates any function R^n -> R^m given as
/// `Eigen::VectorXd f(const Eigen::VectorXd&)`, with step h scaled to |x_i|, and
/// `expect_jacobian_near` compares an analytic matrix against it with a mixed
/// absolute/relative tolerance and prints the worst entry when it fails.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <string>

namespace conga::test {

using VectorFunction = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

/// Central differences, O(h^2) truncation error; h = step * max(1, |x_i|).
inline Eigen::MatrixXd central_difference(const VectorFunction& f,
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

/// Largest |A_ij - B_ij| / (1 + |B_ij|): absolute near zero, relative for large entries.
inline double max_mixed_error(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                              Eigen::Index* row = nullptr, Eigen::Index* col = nullptr) {
  double worst = 0.0;
  for (Eigen::Index r = 0; r < A.rows(); ++r)
    for (Eigen::Index c = 0; c < A.cols(); ++c) {
      const double e = std::abs(A(r, c) - B(r, c)) / (1.0 + std::abs(B(r, c)));
      if (!(e <= worst)) {  // also catches NaN
        worst = std::isnan(e) ? INFINITY : e;
        if (row) *row = r;
        if (col) *col = c;
      }
    }
  return worst;
}

/// gtest assertion: analytic vs numeric Jacobian; `what` names the case in the failure message.
inline ::testing::AssertionResult jacobian_near(const Eigen::MatrixXd& analytic,
                                                const Eigen::MatrixXd& numeric, double tol,
                                                const std::string& what = "") {
  if (analytic.rows() != numeric.rows() || analytic.cols() != numeric.cols())
    return ::testing::AssertionFailure() << what << ": size mismatch " << analytic.rows() << "x"
                                         << analytic.cols() << " vs " << numeric.rows() << "x"
                                         << numeric.cols();
  if (!analytic.allFinite()) return ::testing::AssertionFailure() << what << ": non-finite entry";
  Eigen::Index r = 0, c = 0;
  const double e = max_mixed_error(analytic, numeric, &r, &c);
  if (e <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << what << ": worst mixed error " << e << " > " << tol
                                       << " at (" << r << "," << c << "): analytic "
                                       << analytic(r, c) << " vs numeric " << numeric(r, c);
}

}  // namespace conga::test
