// Absolute line residual (eq. 25): Jacobian vs finite differences in both charts, zero when the
// absolute frame's line is parallel to the world's.
#include "conga/cdts/absolute_line_residual.hpp"

#include "residual_test_util.hpp"

namespace conga {
namespace {

TEST(AbsoluteLineResidual, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(121);
  const Line<double> z_axis = line(point(0.0, 0.0, 0.0), point(0.0, 0.0, 1.0));
  for (const cdts::Chart chart : {cdts::Chart::decoupled, cdts::Chart::screw}) {
    test::expect_residual_jacobians(
        rng, test::panda_system(),
        [&](auto ws) { return cdts::AbsoluteLineResidual(ws, z_axis, chart); }, 100, "rig z axis");
    test::expect_residual_jacobians(
        rng, test::tilted_panda_system(rng),
        [&](auto ws) { return cdts::AbsoluteLineResidual(ws, z_axis, chart); }, 50, "tilted");
  }
}

TEST(AbsoluteLineResidual, VanishesWhenTheAbsoluteAxisIsParallelToTheWorldAxis) {
  std::mt19937 rng(122);
  const auto system = test::panda_system();
  auto ws = cdts::make_workspace(system);
  for (int trial = 0; trial < 20; ++trial) {
    const auto q = test::random_configuration(rng, system);
    ws->set_configuration(q);
    // The rotation axis n of M_a is left fixed by its rotation: the line through 0 along n works.
    const Rotor<double> R = rotor_part(ws->absolute_motor());
    const Eigen::Vector3d n = -Eigen::Vector3d(R[1], R[2], R[3]).normalized();
    const Line<double> axis =
        line(std::array<double, 3>{0, 0, 0}, std::array<double, 3>{n[0], n[1], n[2]});
    EXPECT_LT(
        test::expect_residual_jacobian(cdts::AbsoluteLineResidual(ws, axis), q, "axis").norm(),
        1e-12);
    const Line<double> z_axis = line(point(0.0, 0.0, 0.0), point(0.0, 0.0, 1.0));
    EXPECT_GT(test::expect_residual_jacobian(cdts::AbsoluteLineResidual(ws, z_axis), q, "z").norm(),
              1e-6);
  }
}

}  // namespace
}  // namespace conga
