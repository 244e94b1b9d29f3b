// Compile-time program 3 of 3 (scripts/measure_compile_time.sh): two Pandas and one cooperative
// task: keep the relative motor (eq. 15 on M_r) while the absolute position rises 5 cm,
// Levenberg–Marquardt within the joint limits.
#include <conga/cdts.hpp>
#include <conga/optim.hpp>
#include <conga/robots.hpp>
#include <cstdio>

int main() {
  using namespace conga;
  const auto rig = robots::dual_panda_rig<double>();
  const cdts::DualArm<double, 7, 7> system(rig.arm1, rig.arm2);
  Eigen::Matrix<double, 14, 1> q;
  q << robots::franka_panda_home<double>(), robots::franka_panda_home<double>();
  auto workspace = cdts::make_workspace(system);
  workspace->set_configuration(q);
  const Motor<double> relative = workspace->relative_motor();
  const Translator<double> start = workspace->absolute_translator();
  const Eigen::Vector3d target(-2.0 * start[1], -2.0 * start[2], -2.0 * start[3] + 0.05);
  const cdts::MotorTargetResidual keep(workspace, cdts::Motion::relative, relative);
  optim::Problem<14> problem;
  problem.add_residual(keep.rows(), keep, 1.0, "keep M_r");
  problem.add_residual(
      3,
      [&](const Eigen::Matrix<double, 14, 1>& x, optim::ValueRef r, optim::JacobianRef<14>* J) {
        workspace->set_configuration(x);
        // T_a = 1 − ½ t e∞: the absolute position is t = −2 (coefficients 1…3).
        const Translator<double>& T = workspace->absolute_translator();
        for (int i = 0; i < 3; ++i) r[i] = -2.0 * T[i + 1] - target[i];
        if (J != nullptr) *J = -2.0 * workspace->absolute_translator_jacobian().bottomRows<3>();
        return true;
      },
      1.0, "lift");
  problem.set_bounds(system.lower_limits(), system.upper_limits());
  Eigen::Matrix<double, 14, 1> solution = q;
  const optim::Summary summary = optim::solve(problem, solution);
  std::printf("dual_arm_solve: %s\n", summary.brief_report().c_str());
  return summary.status == optim::Status::converged ? 0 : 1;
}
