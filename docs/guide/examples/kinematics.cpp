// Guide: forward kinematics and Jacobians (docs/guide/kinematics.md).
#include <Eigen/Core>
#include <conga/algebra/eigen.hpp>
#include <conga/kinematics.hpp>
#include <conga/robots.hpp>
#include <cstdio>

int main() {
  using namespace conga;
  // Our Franka Panda, end effector at the hand's TCP. Chain<double, 7>: 7 joints fixed at compile
  // time, nothing on the heap.
  const Chain<double, 7> panda = robots::franka_panda<double>();
  Eigen::Matrix<double, 7, 1> q;
  q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;

  // FK of the end effector, and ∂M/∂q (8×7, rows in motor coefficient order) in the same pass.
  Chain<double, 7>::MotorJacobian J_m_q;
  const Motor<double> M = panda.end_effector(q, &J_m_q);
  const Eigen::Vector3d p = translation_vector(M);
  std::printf("TCP at (%.4f, %.4f, %.4f) m\n", p.x(), p.y(), p.z());

  // The geometric Jacobian, rows [v; ω], in world axes (Pinocchio's LOCAL_WORLD_ALIGNED).
  const Eigen::Matrix<double, 6, 7> J = panda.geometric_jacobian(q, JacobianFrame::world_aligned);

  // Any named frame: the base link, a moving link, a fixed frame (flange, hand) or the tool.
  const Motor<double> M_link4 = panda.frame_motor(q, "panda_link4");
  const Eigen::Vector3d p4 = translation_vector(M_link4);
  std::printf("panda_link4 at (%.4f, %.4f, %.4f) m\n", p4.x(), p4.y(), p4.z());

  // ... and its geometric Jacobian (columns of the joints after its link are zero).
  Eigen::Matrix<double, 6, 7> J_link4;
  (void)panda.frame_motor(q, "panda_link4", &J_link4, JacobianFrame::world_aligned);

  // Check: the linear rows predict how the TCP moves for a small joint step.
  const Eigen::Matrix<double, 7, 1> dq = Eigen::Matrix<double, 7, 1>::Constant(1e-6);
  const Eigen::Vector3d moved = translation_vector(panda.end_effector(q + dq));
  const double error = (moved - p - J.topRows<3>() * dq).norm();
  std::printf("|dp - J_v dq| = %.2e m for |dq| = %.1e rad\n", error, dq.norm());
  return error < 1e-10 && J_link4.rightCols<3>().isZero() ? 0 : 1;
}
