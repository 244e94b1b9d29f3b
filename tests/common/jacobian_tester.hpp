#pragma once
/// GoogleTest face of the installed finite-difference checker <conga/testing/jacobian_tester.hpp>
/// (which users get too): the same `central_difference` and `max_mixed_error`, plus
/// `jacobian_near`, a gtest assertion that prints the worst entry when it fails.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <functional>
#include <string>

#include "conga/testing/jacobian_tester.hpp"

namespace conga::test {

using VectorFunction = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

/// Central differences, O(h^2) truncation error; h = step * max(1, |x_i|).
inline Eigen::MatrixXd central_difference(const VectorFunction& f,
                                          const Eigen::VectorXd& x,
                                          double step = 1e-6) {
  return conga::verification::central_difference(f, x, step);
}

using conga::verification::max_mixed_error;

/// gtest assertion: analytic vs numeric Jacobian; `what` names the case in the failure message.
inline ::testing::AssertionResult jacobian_near(const Eigen::MatrixXd& analytic,
                                                const Eigen::MatrixXd& numeric,
                                                double tol,
                                                const std::string& what = "") {
  const conga::verification::JacobianCheck check =
      conga::verification::compare_jacobians(analytic, numeric);
  if (check.sizes_match && !analytic.allFinite())
    return ::testing::AssertionFailure() << what << ": non-finite entry";
  if (check.passed(tol)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << what << ": " << check.report() << " > " << tol;
}

}  // namespace conga::test
