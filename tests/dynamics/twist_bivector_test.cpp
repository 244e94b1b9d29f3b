// Twists as bivectors, wrenches as their duals: the dictionary of docs/math/dynamics.md §2,
// checked in the algebra itself.
#include "conga/dynamics/twist_bivector.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "conga/algebra/eigen.hpp"
#include "conga/robots/franka_panda.hpp"
#include "dynamics/test_util.hpp"

namespace {

using conga::dynamics::bivector_to_twist;
using conga::dynamics::bivector_to_wrench;
using conga::dynamics::twist_to_bivector;
using conga::dynamics::wrench_to_bivector;
using V6 = Eigen::Matrix<double, 6, 1>;

V6 random6(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  V6 x;
  for (int i = 0; i < 6; ++i) x[i] = n(rng);
  return x;
}

conga::Motor<double> random_motor(std::mt19937& rng, Eigen::Matrix3d& R, Eigen::Vector3d& t) {
  R = conga::test::random_rotation(rng);
  std::normal_distribution<double> n(0, 1);
  t = Eigen::Vector3d(n(rng), n(rng), n(rng));
  return conga::motor_from_quaternion_translation(Eigen::Quaterniond(R), t);
}

TEST(TwistBivector, RoundTrips) {
  std::mt19937 rng(81);
  const V6 x = random6(rng);
  EXPECT_EQ(bivector_to_twist(twist_to_bivector(x)), x);
  EXPECT_EQ(bivector_to_wrench(wrench_to_bivector(x)), x);
  const auto B = twist_to_bivector(x);
  EXPECT_EQ(B[0], x[3]);  // e23 ← ω_x
  EXPECT_EQ(B[3], x[0]);  // e1∞ ← v_x
}

TEST(TwistBivector, PowerIsMinusTheScalarProduct) {
  std::mt19937 rng(82);
  for (int trial = 0; trial < 50; ++trial) {
    const V6 twist = random6(rng), wrench = random6(rng);
    const double expected =
        twist.head<3>().dot(wrench.head<3>()) + twist.tail<3>().dot(wrench.tail<3>());
    EXPECT_NEAR(conga::dynamics::power(twist_to_bivector(twist), wrench_to_bivector(wrench)),
                expected, 1e-13);
  }
}

TEST(TwistBivector, MotorsActByTheAdjointLaws) {
  std::mt19937 rng(83);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
    const auto M = random_motor(rng, R, t);
    const V6 twist = random6(rng), wrench = random6(rng);
    const V6 moved_twist =
        bivector_to_twist(conga::dynamics::transform_twist(M, twist_to_bivector(twist)));
    const Eigen::Vector3d w = R * twist.tail<3>();
    EXPECT_LT((moved_twist.tail<3>() - w).norm(), 1e-12);
    EXPECT_LT((moved_twist.head<3>() - (R * twist.head<3>() + t.cross(w))).norm(), 1e-12);
    const V6 moved_wrench =
        bivector_to_wrench(conga::dynamics::transform_wrench(M, wrench_to_bivector(wrench)));
    const Eigen::Vector3d f = R * wrench.head<3>();
    EXPECT_LT((moved_wrench.head<3>() - f).norm(), 1e-12);
    EXPECT_LT((moved_wrench.tail<3>() - (R * wrench.tail<3>() + t.cross(f))).norm(), 1e-12);
    // Power is frame independent.
    EXPECT_NEAR(
        conga::dynamics::power(twist_to_bivector(moved_twist), wrench_to_bivector(moved_wrench)),
        conga::dynamics::power(twist_to_bivector(twist), wrench_to_bivector(wrench)), 1e-12);
  }
}

// Ṁ = −½ Ξ M: the twist bivector of the Panda's moving TCP (from a finite difference of its
// motor) equals [v₀; ω] built from the world-aligned geometric Jacobian, v₀ = v_tcp − ω × p_tcp.
TEST(TwistBivector, MotorRateGivesTheSpatialTwist) {
  const auto chain = conga::robots::franka_panda<double>();
  std::mt19937 rng(84);
  for (int trial = 0; trial < 20; ++trial) {
    const conga::test::Vec7 q = conga::test::random_panda_q(rng);
    const conga::test::Vec7 qd = conga::test::random_vector(rng, 1.0);
    const double h = 1e-6;
    const auto Mp = chain.end_effector(conga::test::Vec7(q + h * qd));
    const auto Mm = chain.end_effector(conga::test::Vec7(q - h * qd));
    const auto M = chain.end_effector(q);
    conga::Motor<double> rate;
    for (int k = 0; k < 8; ++k) rate[k] = (Mp[k] - Mm[k]) / (2 * h);
    const V6 twist = bivector_to_twist(conga::dynamics::spatial_twist_bivector(M, rate));
    const Eigen::Matrix<double, 6, 7> J = chain.geometric_jacobian(q);
    const V6 tcp = J * qd;
    const Eigen::Vector3d p = conga::translation_vector(M);
    V6 expected;
    expected << tcp.head<3>() - tcp.tail<3>().cross(p), tcp.tail<3>();
    EXPECT_LT((twist - expected).cwiseAbs().maxCoeff(), 1e-8);
  }
}

}  // namespace
