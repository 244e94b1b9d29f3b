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
