// <conga/conga.hpp> on its own is enough for a dual-arm program: the rig, its dynamics, the CDTS
// workspace and a solve, with no other conga include.
#include "conga/conga.hpp"

#include <gtest/gtest.h>

namespace {

using namespace conga;

TEST(Umbrella, OneIncludeServesEveryHeaderOnlyLayer) {
  const auto rig = robots::dual_panda_rig<double>();
  const cdts::DualArm<double, 7, 7> system(rig.arm1, rig.arm2);
  Eigen::Matrix<double, 14, 1> q;
  q << robots::franka_panda_home<double>(), robots::franka_panda_home<double>();

  // dynamics: gravity torques are finite and non-zero at home
  const auto model = dynamics::model_from_chain(rig.arm1);
  dynamics::Data<double, 7> data(model);
  const auto& g = dynamics::gravity_torque(model, data, q.head<7>());
  EXPECT_TRUE(g.allFinite());
  EXPECT_GT(g.norm(), 1.0);

  // cdts + optim: hold the relative motor at its value while moving arm 1's end effector up by
  // 5 cm; the solver converges with both tasks met.
  auto workspace = cdts::make_workspace(system);
  workspace->set_configuration(q);
  const Motor<double> relative = workspace->relative_motor();
  const Eigen::Vector3d target =
      Eigen::Map<const Eigen::Vector3d>(position(workspace->point1()).data()) +
      Eigen::Vector3d(0.0, 0.0, 0.05);
  const cdts::MotorTargetResidual keep(workspace, cdts::Motion::relative, relative);
  optim::Problem<14> problem;
  problem.add_residual(keep.rows(), keep, 1.0, "keep M_r");
  problem.add_constraint(
      3,
      [&](const Eigen::Matrix<double, 14, 1>& x, optim::ValueRef c, optim::JacobianRef<14>* J) {
        workspace->set_configuration(x);
        const auto p = position(workspace->point1());
        for (int i = 0; i < 3; ++i) c[i] = p[i] - target[i];
        if (J != nullptr) {
          J->setZero();
          J->leftCols<7>() = workspace->point1_jacobian().topRows<3>();
        }
        return true;
      },
      "x1 = target");
  problem.set_bounds(system.lower_limits(), system.upper_limits());
  Eigen::Matrix<double, 14, 1> solution = q;
  const optim::Summary summary = optim::solve(problem, solution);
  EXPECT_EQ(summary.status, optim::Status::converged) << summary.brief_report();
  workspace->set_configuration(solution);
  const auto x1 = position(workspace->point1());
  EXPECT_NEAR(x1[2], target[2], 1e-9);
  const Motor<double> change = reverse(relative) * workspace->relative_motor();
  EXPECT_NEAR(change[0], 1.0, 1e-9);  // M_r kept: the change is the identity
}

}  // namespace
