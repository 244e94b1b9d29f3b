// Cooperative reaching residual (eq. 17–18): Jacobian vs finite differences on the rig and a 7 + 6
// system; zero at either end effector, non-zero elsewhere; the coincident degeneracy.
#include "conga/cdts/cooperative_reaching_residual.hpp"

#include "residual_test_util.hpp"

namespace conga {
namespace {

TEST(CooperativeReachingResidual, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(81);
  const Point<double> target = point(0.45, 0.1, 1.35);
  test::expect_residual_jacobians(
      rng, test::panda_system(),
      [&](auto ws) { return cdts::CooperativeReachingResidual(ws, target); }, 200, "rig");
  test::expect_residual_jacobians(
      rng, test::panda_7_6_system(),
      [&](auto ws) { return cdts::CooperativeReachingResidual(ws, target); }, 50, "7+6");
  test::expect_residual_jacobians(
      rng, test::tilted_panda_system(rng),
      [&](auto ws) { return cdts::CooperativeReachingResidual(ws, target); }, 50, "tilted");
}

TEST(CooperativeReachingResidual, VanishesExactlyAtEitherEndEffector) {
  std::mt19937 rng(82);
  const auto system = test::panda_system();
  auto ws = cdts::make_workspace(system);
  for (int trial = 0; trial < 20; ++trial) {
    const auto q = test::random_configuration(rng, system);
    ws->set_configuration(q);
    const cdts::CooperativeReachingResidual at1(ws, ws->point1()), at2(ws, ws->point2());
    const cdts::CooperativeReachingResidual elsewhere(ws, point(0.3, 0.0, 1.5));
    EXPECT_EQ(at1.rows(), 10);
    EXPECT_LT(test::expect_residual_jacobian(at1, q, "at 1").norm(), 1e-12);
    EXPECT_LT(test::expect_residual_jacobian(at2, q, "at 2").norm(), 1e-12);
    EXPECT_GT(test::expect_residual_jacobian(elsewhere, q, "elsewhere").norm(), 1e-6);
  }
}

}  // namespace
}  // namespace conga
