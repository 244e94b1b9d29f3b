// Compile-time program 2 of 3 (scripts/measure_compile_time.sh): the Panda's dynamics for a
// torque controller: gravity compensation, then forward dynamics of a moving arm.
#include <conga/dynamics.hpp>
#include <conga/robots.hpp>
#include <cstdio>

int main() {
  const auto arm = conga::robots::franka_panda<double>();
  const auto model = conga::dynamics::model_from_chain(arm);
  conga::dynamics::Data<double, 7> data(model);
  const Eigen::Matrix<double, 7, 1> q = conga::robots::franka_panda_home<double>();
  const Eigen::Matrix<double, 7, 1> qd = Eigen::Matrix<double, 7, 1>::Constant(0.5);
  const Eigen::Matrix<double, 7, 1> gravity = conga::dynamics::gravity_torque(model, data, q);
  // Holding torques on a moving arm: the acceleration is what the velocity terms cause.
  const Eigen::Matrix<double, 7, 1> qdd =
      conga::dynamics::forward_dynamics(model, data, q, qd, gravity);
  std::printf("panda_dynamics: |g| = %.6f N m, |qdd| = %.6f rad/s^2\n", gravity.norm(), qdd.norm());
  return gravity.allFinite() && qdd.allFinite() && qdd.norm() > 0.0 ? 0 : 1;
}
