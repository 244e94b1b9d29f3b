// Line alignment residual (eq. 24): Jacobian vs finite differences, zero for the same line (either
// direction), non-zero for parallel distinct lines.
#include "conga/cdts/line_alignment_residual.hpp"

#include "residual_test_util.hpp"

namespace conga {
namespace {

TEST(LineAlignmentResidual, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(111);
  // The paper's x-axis line e0 ∧ (e0 + e1 + ½e∞) ∧ e∞.
  const Line<double> x_axis = origin<double>() ^ point(1.0, 0.0, 0.0) ^ infinity<double>();
  test::expect_residual_jacobians(
      rng, test::panda_system(),
      [&](auto ws) { return cdts::LineAlignmentResidual(ws, x_axis, x_axis); }, 200, "rig x axes");
  test::expect_residual_jacobians(
      rng, test::panda_7_6_system(),
      [&](auto ws) {
        return cdts::LineAlignmentResidual(
            ws, x_axis, line(std::array<double, 3>{0, 0.1, 0}, std::array<double, 3>{0, 0, 1}));
      },
      50, "7+6");
}

TEST(LineAlignmentResidual, VanishesForTheSameLine) {
  std::mt19937 rng(112);
  const auto system = test::panda_system();
  auto ws = cdts::make_workspace(system);
  const Line<double> x_axis = line(point(0.0, 0.0, 0.0), point(1.0, 0.0, 0.0));
  for (int trial = 0; trial < 20; ++trial) {
    const auto q = test::random_configuration(rng, system);
    ws->set_configuration(q);
    // Arm 2's line chosen as arm 1's x axis seen from frame 2, reversed in direction.
    const Line<double> world = apply(ws->motor1(), x_axis);
    const Line<double> in_frame2 = apply(Motor<double>(reverse(ws->motor2())), world);
    const Line<double> reversed = -1.0 * in_frame2;
    EXPECT_LT(
        test::expect_residual_jacobian(cdts::LineAlignmentResidual(ws, x_axis, reversed), q, "same")
            .norm(),
        1e-12);
    // A parallel line 5 cm away does not vanish.
    const Line<double> shifted = apply(translator(0.0, 0.05, 0.0), x_axis);
    const Line<double> parallel =
        apply(Motor<double>(reverse(ws->motor2())), apply(ws->motor1(), shifted));
    EXPECT_GT(test::expect_residual_jacobian(cdts::LineAlignmentResidual(ws, x_axis, parallel), q,
                                             "parallel")
                  .norm(),
              1e-3);
  }
}

}  // namespace
}  // namespace conga
