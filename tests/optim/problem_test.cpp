// conga/optim/problem.hpp: set-up errors, stacking and weighting of terms, Jacobian blocks,
// start-point checks.
#include "conga/optim/problem.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace conga::optim {
namespace problem_test {  // named: compiled with the module's other tests

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// EXPECT that `f` throws std::invalid_argument whose message contains `needle`.
template <class F>
void expect_invalid(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no exception; expected one mentioning '" << needle << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(Problem, ConstructionChecksTheVariableCount) {
  EXPECT_EQ(Problem<14>().num_variables(), 14);
  EXPECT_EQ(Problem<>(5).num_variables(), 5);
  expect_invalid([] { Problem<14> p(7); }, "num_variables is 7");
  expect_invalid([] { Problem<> p(0); }, "must be positive");
  expect_invalid([] { Problem<> p; }, "must be positive");  // Dynamic needs a size
}

TEST(Problem, DefaultBoundsAreInfinite) {
  const Problem<3> p;
  EXPECT_TRUE((p.lower_bounds().array() == -std::numeric_limits<double>::infinity()).all());
  EXPECT_TRUE((p.upper_bounds().array() == std::numeric_limits<double>::infinity()).all());
}

TEST(Problem, SetUpErrorsNameTheTerm) {
  Problem<2> p;
  const auto term = [](const Vector<2>& q, ValueRef r, JacobianRef<2>*) { r = q; };
  expect_invalid([&] { p.add_residual(0, term, 1.0, "pose"); }, "'pose'");
  expect_invalid([&] { p.add_residual(-2, term); }, "rows must be positive");
  expect_invalid([&] { p.add_residual(2, term, 0.0); }, "weight must be positive");
  expect_invalid([&] { p.add_residual(2, term, -1.0); }, "weight");
  expect_invalid([&] { p.add_residual(2, term, kNaN); }, "weight");
  expect_invalid([&] { p.add_residual(2, term, std::numeric_limits<double>::infinity()); },
                 "weight");
  expect_invalid([&] { p.add_constraint(0, term, "reach"); }, "'reach'");
  const std::function<bool(const Vector<2>&, ValueRef, JacobianRef<2>*)> empty;
  expect_invalid([&] { p.add_residual(2, empty, 1.0, "nothing"); }, "empty callable");
  EXPECT_EQ(p.num_residual_rows(), 0);
  EXPECT_EQ(p.num_constraint_rows(), 0);
}

TEST(Problem, StacksWeightedResidualsAndJacobians) {
  Problem<3> p;
  // Term 0 (weight 4): r = (q0, q1), depends on two joints only.
  EXPECT_EQ(p.add_residual(
                2,
                [](const Vector<3>& q, ValueRef r, JacobianRef<3>* J) {
                  r = q.head<2>();
                  if (J != nullptr) J->leftCols<2>().setIdentity();  // column 2 left to the zeroing
                },
                4.0),
            0);
  // Term 1 (weight 1): r = q2², returns bool.
  EXPECT_EQ(p.add_residual(1,
                           [](const Vector<3>& q, ValueRef r, JacobianRef<3>* J) {
                             r[0] = q[2] * q[2];
                             if (J != nullptr) (*J)(0, 2) = 2.0 * q[2];
                             return true;
                           }),
            1);
  EXPECT_EQ(p.num_residual_rows(), 3);
  ASSERT_EQ(p.residual_terms().size(), 2u);
  EXPECT_EQ(p.residual_terms()[0].sqrt_weight, 2.0);

  const Vector<3> q(1.0, -2.0, 3.0);
  Eigen::VectorXd r(3);
  StackedJacobian<3> J = StackedJacobian<3>::Constant(3, 3, 99.0);  // stale values are cleared
  ASSERT_TRUE(p.evaluate_residuals(q, r, &J));
  EXPECT_EQ(r, Eigen::Vector3d(2.0, -4.0, 9.0));
  Eigen::Matrix3d expected;
  expected << 2, 0, 0, 0, 2, 0, 0, 0, 6;
  EXPECT_EQ(Eigen::Matrix3d(J), expected);
  EXPECT_DOUBLE_EQ(p.cost(q), 0.5 * (4.0 * 5.0 + 81.0));

  Eigen::VectorXd r_only(3);
  ASSERT_TRUE(p.evaluate_residuals(q, r_only, nullptr));
  EXPECT_EQ(r_only, r);
}

TEST(Problem, ConstraintsAreUnweightedAndSeparate) {
  Problem<2> p;
  p.add_residual(2, [](const Vector<2>& q, ValueRef r, JacobianRef<2>* J) {
    r = q;
    if (J != nullptr) J->setIdentity();
  });
  p.add_constraint(1, [](const Vector<2>& q, ValueRef c, JacobianRef<2>* J) {
    c[0] = q[0] + q[1] - 1.0;
    if (J != nullptr) J->setOnes();
  });
  EXPECT_EQ(p.num_constraint_rows(), 1);
  Eigen::VectorXd c(1);
  StackedJacobian<2> A(1, 2);
  ASSERT_TRUE(p.evaluate_constraints(Vector<2>(2.0, 3.0), c, &A));
  EXPECT_EQ(c[0], 4.0);
  EXPECT_EQ(A, Eigen::RowVector2d(1, 1));
}

TEST(Problem, RefusingTermStopsTheEvaluation) {
  Problem<> p(2);
  int later_calls = 0;
  p.add_residual(1, [](const Eigen::VectorXd&, ValueRef r, JacobianRef<Eigen::Dynamic>*) {
    r[0] = 1.0;
    return false;
  });
  p.add_residual(1,
                 [&later_calls](const Eigen::VectorXd&, ValueRef r, JacobianRef<Eigen::Dynamic>*) {
                   ++later_calls;
                   r[0] = 0.0;
                 });
  Eigen::VectorXd r(2);
  EXPECT_FALSE(p.evaluate_residuals(Eigen::Vector2d(0, 0), r, nullptr));
  EXPECT_EQ(later_calls, 0);
  EXPECT_TRUE(std::isnan(p.cost(Eigen::Vector2d(0, 0))));
}

TEST(Problem, BoundIndicesAreChecked) {
  // Regression (issue 17): set_lower_bound(100, …) on a 14-variable problem wrote past the
  // bounds' storage.
  Problem<14> fixed;
  EXPECT_THROW(fixed.set_lower_bound(100, 0.0), std::out_of_range);
  EXPECT_THROW(fixed.set_upper_bound(14, 0.0), std::out_of_range);
  EXPECT_THROW(fixed.set_upper_bound(-1, 0.0), std::out_of_range);
  fixed.set_lower_bound(13, -1.0);
  EXPECT_EQ(fixed.lower_bounds()[13], -1.0);
  Problem<> dynamic(3);
  try {
    dynamic.set_upper_bound(3, 1.0);
    ADD_FAILURE() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("variable 3 of a problem with 3 variables"),
              std::string::npos)
        << e.what();
  }
  // After bounds of the wrong size (reported by the solver) the stored vectors are what is
  // indexed, so an index valid for the problem but not for them is refused too.
  dynamic.set_bounds(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2));
  EXPECT_THROW(dynamic.set_lower_bound(2, 0.0), std::out_of_range);
}

TEST(Problem, CheckStartNamesWhatIsWrong) {
  Problem<> p(3);
  EXPECT_EQ(p.check_start(Eigen::VectorXd::Zero(3)), "problem has no terms");
  p.add_residual(3,
                 [](const Eigen::VectorXd& q, ValueRef r, JacobianRef<Eigen::Dynamic>*) { r = q; });
  EXPECT_TRUE(p.check_start(Eigen::VectorXd::Zero(3)).empty());
  EXPECT_EQ(p.check_start(Eigen::VectorXd::Zero(4)), "start point has the wrong size");
  EXPECT_EQ(p.check_start(Eigen::Vector3d(0, kNaN, 0)), "start point is not finite");
  p.set_upper_bound(1, -1.0);
  p.set_lower_bound(1, 1.0);
  EXPECT_EQ(p.check_start(Eigen::VectorXd::Zero(3)), "a lower bound exceeds its upper bound");
  p.set_lower_bound(1, kNaN);
  EXPECT_EQ(p.check_start(Eigen::VectorXd::Zero(3)), "bounds contain NaN");
  p.set_bounds(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(3));
  EXPECT_EQ(p.check_start(Eigen::VectorXd::Zero(3)), "bounds have the wrong size");
  // A start outside the box is fine: the solvers project it.
  p.set_bounds(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Ones(3));
  EXPECT_TRUE(p.check_start(Eigen::VectorXd::Constant(3, 5.0)).empty());
}

}  // namespace problem_test
}  // namespace conga::optim

namespace conga::optim {
namespace problem_test {  // named: compiled with the module's other tests
// A term that knows its row count (cdts residuals, JointChangeResidual) is added without
// repeating it.
TEST(Problem, AddResidualTakesTheRowCountFromTheTerm) {
  struct Pair {
    static constexpr int rows() { return 2; }
    void operator()(const Vector<3>& q, ValueRef r, JacobianRef<3>*) const { r = q.head<2>(); }
  };
  Problem<3> p;
  EXPECT_EQ(p.add_residual(Pair{}, 2.0, "pair"), 0);
  EXPECT_EQ(p.add_constraint(Pair{}, "pair"), 0);
  EXPECT_EQ(p.num_residual_rows(), 2);
  EXPECT_EQ(p.num_constraint_rows(), 2);
  EXPECT_EQ(p.residual_terms()[0].weight, 2.0);
  EXPECT_EQ(p.residual_terms()[0].name, "pair");
}
}  // namespace problem_test
}  // namespace conga::optim
