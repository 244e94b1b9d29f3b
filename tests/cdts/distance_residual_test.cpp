// End-effector distance residual (eq. 21): value |x1 − x2|² − d², Jacobian vs finite differences.
#include "conga/cdts/distance_residual.hpp"

#include "residual_test_util.hpp"

namespace conga {
namespace {

TEST(EndEffectorDistanceResidual, ValueAndJacobian) {
  std::mt19937 rng(101);
  const auto system = test::panda_system();
  auto ws = cdts::make_workspace(system);
  const cdts::EndEffectorDistanceResidual keep_apart(ws, 0.3);
  for (int trial = 0; trial < 200; ++trial) {
    const auto q = test::random_configuration(rng, system);
    const Eigen::VectorXd r =
        test::expect_residual_jacobian(keep_apart, q, "#" + std::to_string(trial));
    ws->set_configuration(q);
    const double d = (translation_vector(ws->motor1()) - translation_vector(ws->motor2())).norm();
    EXPECT_NEAR(r[0], d * d - 0.09, 1e-12);
  }
  test::expect_residual_jacobians(
      rng, test::panda_7_6_system(),
      [](auto w) { return cdts::EndEffectorDistanceResidual(w, 0.2); }, 50, "7+6");
}

}  // namespace
}  // namespace conga

namespace conga {
namespace {
// Issue 15: a value or Jacobian of the wrong size was written past its end (no size check on the
// residual's call operator).
TEST(EndEffectorDistanceResidual, WrongOutputSizesThrowBeforeWriting) {
  const auto system = test::panda_system();
  auto ws = cdts::make_workspace(system);
  const cdts::EndEffectorDistanceResidual keep_apart(ws, 0.3);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(14);
  Eigen::VectorXd empty(0);
  Eigen::VectorXd r(1);
  Eigen::MatrixXd narrow(1, 13);
  EXPECT_THROW(keep_apart(q, empty, static_cast<Eigen::MatrixXd*>(nullptr)), std::invalid_argument);
  EXPECT_THROW(keep_apart(q, r, &narrow), std::invalid_argument);
  Eigen::MatrixXd J(1, 14);
  EXPECT_TRUE(keep_apart(q, r, &J));
}
}  // namespace
}  // namespace conga
