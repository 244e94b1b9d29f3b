// The eq. 23 "minimal change" residual r = q − q0: value, Jacobian against central differences,
// the row count taken by Problem::add_residual, and the minimum-norm solution of a constrained
// problem.
#include "conga/optim/joint_change_residual.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "common/jacobian_tester.hpp"
#include "conga/optim/solver.hpp"
#include "optim/small_solvers.hpp"

namespace conga::optim {
namespace {

TEST(JointChangeResidual, ValueAndJacobianAgainstCentralDifferences) {
  const Vector<4> q0(0.3, -1.2, 2.0, 0.1);
  const JointChangeResidual residual(q0);  // deduces N = 4
  static_assert(std::is_same_v<decltype(residual), const JointChangeResidual<4>>);
  EXPECT_EQ(residual.rows(), 4);
  const Vector<4> q(1.0, 0.5, -0.7, 0.2);
  Eigen::VectorXd r(4);
  StackedJacobian<4> J(4, 4);
  JacobianRef<4> block = J;
  ASSERT_TRUE(residual(q, ValueRef(r), &block));
  EXPECT_EQ(r, Eigen::VectorXd(q - q0));
  const auto value = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd out(4);
    residual(x, ValueRef(out), static_cast<JacobianRef<4>*>(nullptr));
    return out;
  };
  EXPECT_TRUE(test::jacobian_near(J, test::central_difference(value, q), 1e-8));
}

TEST(JointChangeResidual, BadInputIsRefused) {
  EXPECT_THROW(JointChangeResidual<>(Eigen::VectorXd(0)), std::invalid_argument);
  EXPECT_THROW(JointChangeResidual<3>(Eigen::VectorXd::Zero(2)), std::invalid_argument);
  EXPECT_THROW(JointChangeResidual<>(Eigen::Vector2d(0.0, std::numeric_limits<double>::infinity())),
               std::invalid_argument);
  const JointChangeResidual<> residual(Eigen::VectorXd::Zero(3));
  Eigen::VectorXd r(2);
  EXPECT_THROW(residual(Eigen::VectorXd::Zero(3), r, static_cast<Eigen::MatrixXd*>(nullptr)),
               std::invalid_argument);
}

// min ½‖q − q0‖² s.t. Σ q = 1 (eq. 23's pattern): the solution is q0 moved along (1, 1, 1).
TEST(JointChangeResidual, MinimalChangeUnderAConstraint) {
  const Vector<3> q0(0.2, -0.1, 0.4);
  Problem<3> problem;
  const int index = problem.add_residual(JointChangeResidual(q0), 1.0, "joint change");
  EXPECT_EQ(index, 0);
  EXPECT_EQ(problem.num_residual_rows(), 3);
  problem.add_constraint(1, [](const Vector<3>& q, ValueRef c, JacobianRef<3>* A) {
    c[0] = q.sum() - 1.0;
    if (A != nullptr) A->setOnes();
  });
  Vector<3> q = q0;
  const Summary summary = Solver<3>().solve(problem, q);
  ASSERT_TRUE(summary.success()) << summary.brief_report();
  const Vector<3> expected = q0 + Vector<3>::Constant((1.0 - q0.sum()) / 3.0);
  EXPECT_LT((q - expected).cwiseAbs().maxCoeff(), 1e-8);
}

}  // namespace
}  // namespace conga::optim
