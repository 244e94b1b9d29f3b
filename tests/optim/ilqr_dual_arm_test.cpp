// The paper's MPC problem (eq. 26) on two Pandas: costs eq. 24 (the hands' grasp lines stay one
// line) and eq. 25 (the absolute z axis vertical, L the z axis), plus staying close to the start,
// a velocity penalty and a control regulariser, from a start tilted by 5.7°.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "conga/algebra.hpp"
#include "conga/cdts.hpp"
#include "conga/optim/ilqr.hpp"
#include "conga/robots.hpp"

namespace ilqr_dual_arm_test {  // named: compiled with the module's other tests

using namespace conga;
using Model = optim::OcpModel<14, 28, 14>;
using Solver = optim::IlqrSolver<14, 28, 14>;
using State = optim::Vector<28>;
using Q = optim::Vector<14>;

Q level_configuration() {
  const double pi = std::numbers::pi;
  Eigen::Matrix<double, 7, 1> ready;
  ready << 0.0, -pi / 4, 0.0, -3 * pi / 4, 0.0, pi / 2, pi / 4;
  Q q;
  q << ready, ready;
  return q;
}

double tilt_of(cdts::DualArmWorkspace<double, 7, 7>& ws, const Q& q) {
  ws.set_configuration(q);
  const auto d = direction(
      apply(ws.absolute_motor(), line(std::array{0.0, 0.0, 0.0}, std::array{0.0, 0.0, 1.0})));
  return std::acos(std::min(1.0, std::abs(d[2]) / std::hypot(d[0], d[1], d[2])));
}

TEST(IlqrDualArm, Eq26FromATiltedStartLevelsTheAbsoluteFrameAndKeepsTheGrasp) {
  const auto rig = robots::dual_panda_rig();
  const cdts::DualArm<double, 7, 7> system(rig.arm1, rig.arm2);
  auto ws = cdts::make_workspace(system);
  const Q q_level = level_configuration();
  Q q_start = q_level;
  q_start[1] += 0.1;  // joint 2 of both arms: both hands pitch about world y
  q_start[8] += 0.1;

  // The grasp line: through both TCPs at the level configuration, in each hand's frame.
  ws->set_configuration(q_level);
  const auto p1 = position(apply(ws->motor1(), point(0.0, 0.0, 0.0)));
  const auto p2 = position(apply(ws->motor2(), point(0.0, 0.0, 0.0)));
  const Line<double> grasp_world = line(point(p1[0], p1[1], p1[2]), point(p2[0], p2[1], p2[2]));
  const Line<double> L1 = apply(reverse(ws->motor1()), grasp_world);
  const Line<double> L2 = apply(reverse(ws->motor2()), grasp_world);
  const Line<double> z_axis = line(std::array{0.0, 0.0, 0.0}, std::array{0.0, 0.0, 1.0});

  const int N = 30;
  Model model(N, optim::DoubleIntegrator{0.01});
  const cdts::LineAlignmentResidual grasp(ws, L1, L2);
  const cdts::AbsoluteLineResidual level(ws, z_axis);
  model.add_configuration_residual(grasp, optim::NodeWeights{100.0, 100.0}, "eq. 24");
  model.add_configuration_residual(level, optim::NodeWeights{100.0, 100.0}, "eq. 25");
  model.add_configuration_residual(
      14,
      [q_start](const Q& q, optim::ValueRef r, optim::JacobianRef<14>* J) {
        r = q - q_start;
        if (J) J->setIdentity();
      },
      optim::NodeWeights{1e-2, 1e-2}, "stay close");
  model.add_state_residual(
      14,
      [](const State& x, optim::ValueRef r, optim::JacobianRef<28>* J) {
        r = x.tail<14>();
        if (J) J->rightCols<14>().setIdentity();
      },
      optim::NodeWeights{1e-2, 10.0}, "velocity");
  model.set_control_weight(1e-5);

  cdts::DualArmWorkspace<double, 7, 7> check(system);
  const double tilt0 = tilt_of(check, q_start);
  ASSERT_GT(tilt0, 0.09);

  State x0 = State::Zero();
  x0.head<14>() = q_start;
  Solver solver;
  const optim::IlqrSummary s = solver.solve(model, x0);
  EXPECT_EQ(s.status, optim::IlqrStatus::converged) << s.brief_report();
  const Q q_end = solver.states().back().head<14>();
  EXPECT_LT(tilt_of(check, q_end), 2e-4) << "tilt at the end [rad]";  // ≈ 0.01°
  EXPECT_LT(solver.states().back().tail<14>().cwiseAbs().maxCoeff(), 0.02) << "at rest";

  // The grasp: the relative motor at the end against the start's.
  check.set_configuration(q_start);
  const Motor<double> Mr0 = check.relative_motor();
  check.set_configuration(q_end);
  const MotorBivector<double> change = log(Motor<double>(reverse(Mr0) * check.relative_motor()));
  const double rotation = 2.0 * std::hypot(change[0], change[1], change[2]);
  const double translation = 2.0 * std::hypot(change[3], change[4], change[5]);
  EXPECT_LT(rotation, 0.005) << "relative rotation change [rad]";
  EXPECT_LT(translation, 1e-3) << "relative translation change [m]";
  RecordProperty("iterations", s.iterations);
  std::printf("eq. 26: %s; tilt %.2e -> %.2e rad; relative change %.2e rad, %.2e m\n",
              s.brief_report().c_str(), tilt0, tilt_of(check, q_end), rotation, translation);
}

}  // namespace ilqr_dual_arm_test
