// Guide: dynamics for a torque controller (docs/guide/dynamics.md).
#include <Eigen/Core>
#include <conga/dynamics.hpp>
#include <conga/robots.hpp>
#include <cstdio>

int main() {
  using namespace conga;
  // The dynamics model of a chain: one rigid body per moving joint, inertias from the chain.
  const auto model = dynamics::model_from_chain(robots::franka_panda<double>());
  // All scratch and outputs live in Data: made once, then no algorithm allocates. One per thread.
  dynamics::Data<double, 7> control(model), plant(model);

  using Vector7 = Eigen::Matrix<double, 7, 1>;
  Vector7 q_ref;
  q_ref << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
  Vector7 q = q_ref + Vector7::Constant(0.05), qd = Vector7::Zero();
  const double kp = 100.0, kd = 20.0, dt = 1e-3;  // critically damped at 10 rad/s

  // A 1 kHz loop: computed torque τ = M(q) (kp e − kd q̇) + C(q, q̇) q̇ + g(q), and the plant
  // integrated by forward dynamics. The try_ forms never throw: a Status says whether the output
  // (zero otherwise) is a result.
  for (int tick = 0; tick < 1000; ++tick) {
    if (dynamics::try_mass_matrix(model, control, q) != dynamics::Status::ok ||
        dynamics::try_nonlinear_effects(model, control, q, qd) != dynamics::Status::ok)
      return 1;
    const Vector7 tau = control.mass_matrix * (kp * (q_ref - q) - kd * qd) + control.tau;

    // An output held in a Data may be passed straight back in: forward_dynamics copies τ first.
    const dynamics::Status s = dynamics::try_forward_dynamics(model, plant, q, qd, tau);
    if (s != dynamics::Status::ok) {
      std::printf("forward dynamics: %s\n", dynamics::to_string(s));
      return 1;
    }
    qd += dt * plant.qdd;  // semi-implicit Euler
    q += dt * qd;
  }
  // The throwing forms, for set-up code and tools (same checks, exceptions instead of a Status).
  const Vector7 tau_id = dynamics::rnea(model, control, q, qd, Vector7::Zero());
  const Eigen::Matrix<double, 7, 7> M = dynamics::mass_matrix(model, control, q);
  const double error = (q - q_ref).cwiseAbs().maxCoeff();
  std::printf("after 1 s: max |q - q_ref| = %.2e rad, M(0,0) = %.3f kg m^2, |tau| = %.2f N m\n",
              error, M(0, 0), tau_id.norm());
  return error < 1e-3 ? 0 : 1;
}
