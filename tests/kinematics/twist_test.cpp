// Tests of conga/kinematics/twist.hpp (motor derivative ↔ twist) and jacobian_frame.hpp.
#include "conga/kinematics/twist.hpp"

#include <gtest/gtest.h>

#include <random>

#include "conga/algebra/eigen.hpp"
#include "conga/kinematics/chain.hpp"
#include "kinematics/test_chains.hpp"

namespace conga {
namespace {

TEST(Twist, FrameNames) {
  EXPECT_EQ(to_string(JacobianFrame::world_aligned), "world_aligned");
  EXPECT_EQ(to_string(JacobianFrame::body), "body");
}

TEST(Twist, DerivativeOfAKnownMotionGivesItsTwist) {
  // M(t) = T(p + t·v) R(ω t) R0: origin velocity v, angular velocity ω (world axes).
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Motor<double> M0 = test::random_motor(rng, 1.0);
    const Eigen::Vector3d v = test::random_unit(rng) * 0.7, w = test::random_unit(rng) * 1.3;
    const Eigen::Vector3d p = conga::detail::translation_of(M0);
    const auto path = [&](double t) {
      const Motor<double> R = motor(rotor(w[0], w[1], w[2], w.norm() * t), 0.0, 0.0, 0.0);
      const Motor<double> rotated = R * rotor_part(M0);  // rotation about the frame origin
      const Eigen::Vector3d x = p + t * v;
      return Motor<double>(translator(x[0], x[1], x[2]) * rotated);
    };
    const double h = 1e-6;
    Motor<double> dM;
    for (int k = 0; k < 8; ++k) dM[k] = (path(h)[k] - path(-h)[k]) / (2 * h);
    const Eigen::Matrix<double, 6, 1> world =
        twist_from_motor_derivative(M0, dM, JacobianFrame::world_aligned);
    EXPECT_LT((world.head<3>() - v).norm(), 1e-8);
    EXPECT_LT((world.tail<3>() - w).norm(), 1e-8);
    const Eigen::Matrix3d R0 = conga::detail::rotation_of(M0);
    const Eigen::Matrix<double, 6, 1> body =
        twist_from_motor_derivative(M0, dM, JacobianFrame::body);
    EXPECT_LT((body.head<3>() - R0.transpose() * v).norm(), 1e-8);
    EXPECT_LT((body.tail<3>() - R0.transpose() * w).norm(), 1e-8);
    for (JacobianFrame frame : {JacobianFrame::world_aligned, JacobianFrame::body}) {
      const Motor<double> back =
          motor_derivative_from_twist(M0, twist_from_motor_derivative(M0, dM, frame), frame);
      EXPECT_LT((as_eigen(back) - as_eigen(dM)).norm(), 1e-8);
    }
  }
}

TEST(Twist, JacobianConversionsMatchTheChain) {
  const Chain<double> chain(test::random_six_joint_definition(17));
  std::mt19937 rng(18);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = test::random_configuration(chain, rng);
    Chain<double>::MotorJacobian J_m_q;
    const Motor<double> M = chain.end_effector(q, &J_m_q);
    for (JacobianFrame frame : {JacobianFrame::world_aligned, JacobianFrame::body}) {
      const Eigen::Matrix<double, 6, Eigen::Dynamic> J_twist_q = chain.geometric_jacobian(q, frame);
      EXPECT_LT((geometric_from_motor_jacobian(M, J_m_q, frame) - J_twist_q).norm(), 1e-14);
      EXPECT_LT((motor_from_geometric_jacobian(M, J_twist_q, frame) - J_m_q).norm(), 1e-14);
    }
  }
}

}  // namespace
}  // namespace conga
