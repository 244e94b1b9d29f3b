// Guide: a dual-arm rig with the cooperative dual-task space (docs/guide/dual_arm.md).
#include <Eigen/Core>
#include <cmath>
#include <conga/algebra/eigen.hpp>
#include <conga/cdts.hpp>
#include <conga/optim.hpp>
#include <conga/robots.hpp>
#include <cstdio>

int main() {
  using namespace conga;
  // The paper's rig: two Pandas with their bases at (0, ∓0.5, 1), end effectors at the TCPs.
  const auto rig = robots::dual_panda_rig<double>();
  const cdts::DualArm<double, 7, 7> system(rig.arm1, rig.arm2);
  // One workspace caches FK, M_r, M_a and their Jacobians per configuration; the residuals that
  // share it compute the kinematics once per solver evaluation.
  const auto ws = cdts::make_workspace(system);

  Eigen::Matrix<double, 7, 1> ready;
  ready << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
  const Eigen::Matrix<double, 14, 1> q0 = system.stack(ready, ready);  // [q1; q2]
  ws->set_configuration(q0);
  const Motor<double> keep = ws->relative_motor();  // M_r = M̃2 M1: hand 1 seen from hand 2
  std::printf("start: absolute position z = %.4f m\n",
              translation_vector(ws->absolute_motor()).z());

  // Task (eq. 16 and 15): move the absolute frame (the hands' midpoint) onto the plane z = 1.3
  // while the relative motor stays what it is, changing the joints as little as possible
  // (eq. 23), within the joint limits.
  const Plane<double> height = plane(std::array<double, 3>{0.0, 0.0, 1.0}, 1.3);
  optim::Problem<14> problem;
  problem.add_residual(optim::JointChangeResidual(q0), 1.0, "joint change");
  problem.add_constraint(cdts::PrimitiveReachingResidual(ws, cdts::Motion::absolute, height),
                         "absolute on plane");
  problem.add_constraint(cdts::MotorTargetResidual(ws, cdts::Motion::relative, keep),
                         "keep relative");
  problem.set_bounds(system.lower_limits(), system.upper_limits());

  Eigen::Matrix<double, 14, 1> q = q0;
  const optim::Summary summary = optim::Solver<14>().solve(problem, q);
  std::printf("%s\n", summary.brief_report().c_str());

  ws->set_configuration(q);
  const double z = translation_vector(ws->absolute_motor()).z();
  // Products are expression nodes: assign them to a typed multivector to evaluate.
  const Motor<double> change = reverse(keep) * ws->relative_motor();
  const Eigen::Matrix4d relative_change = to_matrix(change);
  const double drift = (relative_change - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff();
  std::printf("end: absolute z = %.6f m, relative motor changed by %.1e\n", z, drift);
  return summary.success() && std::abs(z - 1.3) < 1e-6 && drift < 1e-6 ? 0 : 1;
}
