// The installed finite-difference checker <conga/testing/jacobian_tester.hpp>: it accepts a right
// Jacobian, and finds a wrong column, an inconsistent value-only call and a term that refuses.
#include "conga/testing/jacobian_tester.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "conga/optim/joint_change_residual.hpp"

namespace conga::verification {
namespace {

using optim::JacobianRef;
using optim::ValueRef;
using optim::Vector;

// r = (sin q0 · q1, q1²), J = [[cos q0 · q1, sin q0], [0, 2 q1]].
struct Wave {
  double column_error = 0.0;  // added to J(0, 1): a deliberately wrong analytic Jacobian
  bool value_only_differs = false;
  static constexpr int rows() { return 2; }
  bool operator()(const Vector<2>& q, ValueRef r, JacobianRef<2>* J) const {
    r[0] = std::sin(q[0]) * q[1];
    r[1] = q[1] * q[1] + (value_only_differs && J == nullptr ? 1e-12 : 0.0);
    if (J != nullptr) {
      (*J)(0, 0) = std::cos(q[0]) * q[1];
      (*J)(0, 1) = std::sin(q[0]) + column_error;
      (*J)(1, 1) = 2.0 * q[1];
    }
    return q[0] < 10.0;
  }
};

TEST(JacobianTester, AcceptsARightJacobian) {
  Wave wave;
  const JacobianCheck check = check_residual_jacobian(wave, Vector<2>(0.4, -1.3));
  EXPECT_TRUE(check.passed(1e-8)) << check.report();
  EXPECT_LT(check.worst_error, 1e-8);
  optim::JointChangeResidual<2> change(Vector<2>(1.0, 2.0));
  EXPECT_TRUE(check_residual_jacobian(change, Vector<2>(0.0, 0.5)).passed(1e-9));
}

TEST(JacobianTester, FindsTheWrongEntry) {
  Wave wave;
  wave.column_error = 1e-3;
  const JacobianCheck check = check_residual_jacobian(wave, 2, Vector<2>(0.4, -1.3));
  EXPECT_FALSE(check.passed(1e-6));
  EXPECT_EQ(check.row, 0);
  EXPECT_EQ(check.col, 1);
  EXPECT_NE(check.report().find("at (0, 1)"), std::string::npos) << check.report();
}

TEST(JacobianTester, FindsAnInconsistentValueOnlyCallAndATermThatRefuses) {
  Wave wave;
  wave.value_only_differs = true;
  const JacobianCheck inconsistent = check_residual_jacobian(wave, Vector<2>(0.4, -1.3));
  EXPECT_FALSE(inconsistent.value_consistent);
  EXPECT_FALSE(inconsistent.passed(1.0));
  Wave plain;
  const JacobianCheck refused = check_residual_jacobian(plain, Vector<2>(11.0, 1.0));
  EXPECT_FALSE(refused.evaluated);
  EXPECT_NE(refused.report().find("could not be evaluated"), std::string::npos);
}

TEST(JacobianTester, ComparesShapes) {
  const JacobianCheck check =
      compare_jacobians(Eigen::MatrixXd::Zero(2, 3), Eigen::MatrixXd::Zero(3, 2));
  EXPECT_FALSE(check.sizes_match);
  EXPECT_NE(check.report().find("size mismatch"), std::string::npos);
}

}  // namespace
}  // namespace conga::verification
