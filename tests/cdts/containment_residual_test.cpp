// Containment residual X_d × P (eq. 19–20) for circles, spheres, planes and lines: Jacobians vs
// finite differences, zero exactly when X_d passes through both end effectors.
#include "conga/cdts/containment_residual.hpp"

#include <stdexcept>

#include "conga/robots/franka_panda.hpp"
#include "residual_test_util.hpp"

namespace conga {
namespace {

TEST(ContainmentResidual, JacobiansMatchFiniteDifferences) {
  std::mt19937 rng(91);
  const auto system = test::panda_system();
  const Circle<double> ring =
      circle(std::array<double, 3>{0.4, 0.0, 1.3}, std::array<double, 3>{0.0, 0.3, 1.0}, 0.3);
  const Sphere<double> ball = sphere(std::array<double, 3>{0.3, 0.1, 1.4}, 0.35);
  const Plane<double> level = plane(std::array<double, 3>{0.1, 0.0, 1.0}, 1.3);
  const Line<double> rail =
      line(std::array<double, 3>{0.5, 0.0, 1.2}, std::array<double, 3>{0, 1, 0});
  test::expect_residual_jacobians(
      rng, system, [&](auto ws) { return cdts::ContainmentResidual(ws, ring); }, 200, "circle");
  test::expect_residual_jacobians(
      rng, system, [&](auto ws) { return cdts::ContainmentResidual(ws, ball); }, 50, "sphere");
  test::expect_residual_jacobians(
      rng, system, [&](auto ws) { return cdts::ContainmentResidual(ws, level); }, 50, "plane");
  test::expect_residual_jacobians(
      rng, system, [&](auto ws) { return cdts::ContainmentResidual(ws, rail); }, 50, "line");
  test::expect_residual_jacobians(
      rng, test::panda_7_6_system(), [&](auto ws) { return cdts::ContainmentResidual(ws, ring); },
      50, "7+6 circle");
}

TEST(ContainmentResidual, VanishesExactlyWhenThePrimitivePassesThroughBothEndEffectors) {
  std::mt19937 rng(92);
  const auto system = test::panda_system();
  auto ws = cdts::make_workspace(system);
  for (int trial = 0; trial < 30; ++trial) {
    const auto q = test::random_configuration(rng, system);
    ws->set_configuration(q);
    const Point<double> X1 = ws->point1(), X2 = ws->point2();
    const Point<double> A = point(0.3, 0.2, 1.7), B = point(-0.2, 0.4, 1.1);
    const Circle<double> through = circle(X1, X2, A);
    const Circle<double> one_only = circle(X1, A, B);
    const Sphere<double> ball = sphere(X1, X2, A, B);
    const Plane<double> flat = plane(X1, X2, A);
    const Line<double> joining = line(X1, X2);
    EXPECT_LT(
        test::expect_residual_jacobian(cdts::ContainmentResidual(ws, through), q, "circle").norm(),
        1e-10);
    EXPECT_LT(
        test::expect_residual_jacobian(cdts::ContainmentResidual(ws, ball), q, "sphere").norm(),
        1e-10);
    EXPECT_LT(
        test::expect_residual_jacobian(cdts::ContainmentResidual(ws, flat), q, "plane").norm(),
        1e-10);
    EXPECT_LT(
        test::expect_residual_jacobian(cdts::ContainmentResidual(ws, joining), q, "line").norm(),
        1e-10);
    EXPECT_GT(
        test::expect_residual_jacobian(cdts::ContainmentResidual(ws, one_only), q, "1 of 2").norm(),
        1e-6);
  }
}

TEST(ContainmentResidual, BadArgumentsGiveClearErrors) {
  auto ws = cdts::make_workspace(test::panda_system());
  Circle<double> zero;
  for (auto& c : zero.c) c = 0.0;
  EXPECT_THROW(cdts::ContainmentResidual(ws, zero), std::invalid_argument);
  Circle<double> nan = circle(std::array<double, 3>{0, 0, 1}, std::array<double, 3>{0, 0, 1}, 0.3);
  nan[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(cdts::ContainmentResidual(ws, nan), std::invalid_argument);
  EXPECT_THROW(cdts::ContainmentResidual(cdts::SharedWorkspace<double, 7, 7>{}, nan),
               std::invalid_argument);
  try {
    cdts::ContainmentResidual bad(ws, zero);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ContainmentResidual"), std::string::npos) << e.what();
  }
}

TEST(ContainmentResidual, RefusesCoincidentEndEffectors) {
  // One arm twice at the same q: P = 0, so X_d × P = 0 for any X_d (section III-B).
  const auto rig = robots::dual_panda_rig<double>();
  const cdts::DualArm<double, 7, 7> system(rig.arm1, rig.arm1);
  auto ws = cdts::make_workspace(system);
  Eigen::Matrix<double, 14, 1> q;
  q << robots::franka_panda_home<double>(), robots::franka_panda_home<double>();
  const Circle<double> far = circle(std::array{5.0, 0.0, 1.0}, std::array{0.0, 0.0, 1.0}, 0.2);
  const cdts::ContainmentResidual guarded(ws, far);
  Eigen::VectorXd r(guarded.rows());
  Eigen::MatrixXd J(guarded.rows(), 14);
  EXPECT_FALSE(guarded(q, r, &J));
  const cdts::ContainmentResidual unguarded(ws, far, 0.0);
  ASSERT_TRUE(unguarded(q, r, &J));
  EXPECT_EQ(r.norm(), 0.0);
  EXPECT_THROW(cdts::ContainmentResidual(ws, far, -1e-3), std::invalid_argument);
}

}  // namespace
}  // namespace conga
