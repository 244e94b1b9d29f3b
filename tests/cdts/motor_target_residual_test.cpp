// Motor target residual (eq. 15) for M_r, M_a (both charts) and the arms' motors, both log
// charts: Jacobian vs finite differences, zero at the target, use as an optim::Problem term.
#include "conga/cdts/motor_target_residual.hpp"

#include "conga/optim/problem.hpp"
#include "residual_test_util.hpp"

namespace conga {
namespace {

using cdts::Chart;
using cdts::Motion;

TEST(MotorTargetResidual, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(61);
  const auto system = test::panda_system();
  for (const Motion motion : {Motion::relative, Motion::absolute, Motion::arm1, Motion::arm2})
    for (const Chart absolute_chart : {Chart::decoupled, Chart::screw})
      for (const Chart log_chart : {Chart::screw, Chart::decoupled}) {
        const Motor<double> target = test::random_unit_motor(rng, 0.5);
        test::expect_residual_jacobians(
            rng, system,
            [&](auto ws) {
              return cdts::MotorTargetResidual(ws, motion, target, absolute_chart, log_chart);
            },
            25, "motion " + std::to_string(int(motion)));
      }
  const auto other = test::panda_7_6_system();
  test::expect_residual_jacobians(
      rng, other,
      [&](auto ws) {
        return cdts::MotorTargetResidual(ws, Motion::absolute, test::random_unit_motor(rng, 0.5));
      },
      50, "7+6 absolute");
}

TEST(MotorTargetResidual, VanishesAtTheTargetAndWorksAsAProblemTerm) {
  std::mt19937 rng(62);
  const auto system = test::panda_system();
  auto ws = cdts::make_workspace(system);
  const auto q0 = test::random_configuration(rng, system);
  ws->set_configuration(q0);
  const Motor<double> target = ws->relative_motor();  // reach_circle's objective: keep M_r(q0)
  const cdts::MotorTargetResidual keep_relative(ws, Motion::relative, target);
  const Eigen::VectorXd r = test::expect_residual_jacobian(keep_relative, q0, "at target");
  EXPECT_LT(r.norm(), 1e-12);
  optim::Problem<14> problem;
  problem.add_residual(keep_relative.rows(), keep_relative, 1.0, "keep relative motor");
  EXPECT_LT(problem.cost(q0), 1e-24);
  EXPECT_GT(problem.cost(test::random_configuration(rng, system)), 1e-6);
}

}  // namespace
}  // namespace conga
