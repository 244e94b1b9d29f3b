// Guide: your own residual, checked with the installed Jacobian tester, solved with a constraint
// and joint limits (docs/guide/custom_residual.md).
#include <Eigen/Core>
#include <cmath>
#include <conga/algebra/eigen.hpp>
#include <conga/optim.hpp>
#include <conga/robots.hpp>
#include <conga/testing/jacobian_tester.hpp>
#include <cstdio>

using namespace conga;
using Vector7 = Eigen::Matrix<double, 7, 1>;

// r(q) = height of the TCP above z0 (1 row). A term is any callable
// bool(const Vector<N>& q, ValueRef r, JacobianRef<N>* J); J, when asked for, is a zeroed
// rows × N block to fill. rows() lets Problem::add_residual take the row count from it.
struct TcpHeight {
  Chain<double, 7> arm;
  double z0 = 0.0;
  static constexpr int rows() { return 1; }
  bool operator()(const Vector7& q, optim::ValueRef r, optim::JacobianRef<7>* J) const {
    if (J == nullptr) {
      r[0] = translation_vector(arm.end_effector(q)).z() - z0;
      return true;
    }
    const Eigen::Matrix<double, 6, 7> J_twist = arm.geometric_jacobian(q);
    r[0] = translation_vector(arm.end_effector(q)).z() - z0;
    J->row(0) = J_twist.row(2);  // v_z of the TCP, world axes
    return std::isfinite(r[0]);
  }
};

int main() {
  const Chain<double, 7> panda = robots::franka_panda<double>();
  Vector7 q0;
  q0 << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
  TcpHeight height{panda, 0.3};

  // 1. Check the analytic Jacobian against central differences before trusting it.
  const verification::JacobianCheck check = verification::check_residual_jacobian(height, q0);
  std::printf("Jacobian check: %s\n", check.report().c_str());
  if (!check.passed(1e-6)) return 1;

  // 2. min ½‖q − q0‖² subject to height = 0, within the joint limits.
  optim::Problem<7> problem;
  problem.add_residual(optim::JointChangeResidual(q0), 1.0, "joint change");
  problem.add_constraint(height, "tcp height");
  problem.set_bounds(panda.lower_limits(), panda.upper_limits());
  optim::Options options;
  options.max_iterations = 200;
  Vector7 q = q0;
  const optim::Summary summary = optim::Solver<7>(options).solve(problem, q);
  std::printf("%s\n", summary.brief_report().c_str());
  const double z = translation_vector(panda.end_effector(q)).z();
  std::printf("TCP z = %.6f m (target 0.3), within limits: %s\n", z,
              panda.within(q) ? "yes" : "no");
  return summary.success() && std::abs(z - 0.3) < 1e-6 && panda.within(q) ? 0 : 1;
}
