// Relative motor M_r = M̃2 M1 (eq. 6) and its Jacobian (eq. 7): finite differences on random
// chains of different joint counts, and the dual-quaternion cross-check x_r = x2* x1.
#include "conga/cdts/relative_motor.hpp"

#include <gtest/gtest.h>

#include "dual_quaternion_reference.hpp"
#include "test_util.hpp"

namespace conga {
namespace {

using test::RandomChain;

TEST(RelativeMotor, JacobianMatchesFiniteDifferencesOnChainsOf7And6Joints) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const RandomChain c1 = RandomChain::make(rng, 7), c2 = RandomChain::make(rng, 6);
    const Eigen::Matrix<double, 7, 1> q1 = test::random_configuration<7>(rng, 7);
    const Eigen::Matrix<double, 6, 1> q2 = test::random_configuration<6>(rng, 6);
    const auto a1 = c1.evaluate<7>(q1);
    const auto a2 = c2.evaluate<6>(q2);
    cdts::MotorJacobian<double, 13> J;
    const Motor<double> M_r = cdts::relative_motor(a1, a2, &J);
    const Motor<double> value_only = cdts::relative_motor(a1.motor, a2.motor);
    for (int k = 0; k < 8; ++k) EXPECT_EQ(M_r[k], value_only[k]);
    Eigen::VectorXd q(13);
    q << q1, q2;
    const auto f = [&](const Eigen::VectorXd& x) {
      const auto b1 = c1.evaluate<7>(x.head<7>());
      const auto b2 = c2.evaluate<6>(x.tail<6>());
      return test::coefficients(cdts::relative_motor(b1.motor, b2.motor));
    };
    EXPECT_TRUE(test::jacobian_near(J, test::central_difference(f, q), 1e-7, "J_mr_q"));
  }
}

TEST(RelativeMotor, DynamicSizesGiveTheSameResult) {
  std::mt19937 rng(12);
  const RandomChain c1 = RandomChain::make(rng, 5), c2 = RandomChain::make(rng, 3);
  const Eigen::VectorXd q1 = test::random_configuration<Eigen::Dynamic>(rng, 5);
  const Eigen::VectorXd q2 = test::random_configuration<Eigen::Dynamic>(rng, 3);
  const auto d1 = c1.evaluate<Eigen::Dynamic>(q1);
  const auto d2 = c2.evaluate<Eigen::Dynamic>(q2);
  const auto s1 = c1.evaluate<5>(q1);
  const auto s2 = c2.evaluate<3>(q2);
  cdts::MotorJacobian<double, Eigen::Dynamic> Jd;
  cdts::MotorJacobian<double, 8> Js;
  (void)cdts::relative_motor(d1, d2, &Jd);
  (void)cdts::relative_motor(s1, s2, &Js);
  ASSERT_EQ(Jd.cols(), 8);
  EXPECT_EQ((Jd - Js).cwiseAbs().maxCoeff(), 0.0);
}

// Issue 15 (conventions §3): J_mr_q written into any Eigen matrix or block, bit for bit the
// pointer form, fixed and dynamic joint counts.
TEST(RelativeMotor, JacobianWrittenIntoBlocksEqualsThePointerForm) {
  std::mt19937 rng(15);
  for (int trial = 0; trial < 20; ++trial) {
    const RandomChain c1 = RandomChain::make(rng, 7), c2 = RandomChain::make(rng, 6);
    const Eigen::Matrix<double, 7, 1> q1 = test::random_configuration<7>(rng, 7);
    const Eigen::Matrix<double, 6, 1> q2 = test::random_configuration<6>(rng, 6);
    const auto a1 = c1.evaluate<7>(q1);
    const auto a2 = c2.evaluate<6>(q2);
    cdts::MotorJacobian<double, 13> J;
    const Motor<double> M_r = cdts::relative_motor(a1, a2, &J);
    test::expect_block_form_matches(M_r, J,
                                    [&](auto&& out) { return cdts::relative_motor(a1, a2, out); });
    const auto d1 = c1.evaluate<Eigen::Dynamic>(Eigen::VectorXd(q1));
    const auto d2 = c2.evaluate<Eigen::Dynamic>(Eigen::VectorXd(q2));
    cdts::MotorJacobian<double, Eigen::Dynamic> Jd;
    const Motor<double> M_rd = cdts::relative_motor(d1, d2, &Jd);
    test::expect_block_form_matches(M_rd, Jd,
                                    [&](auto&& out) { return cdts::relative_motor(d1, d2, out); });
  }
}

TEST(RelativeMotor, EqualsTheDualQuaternionRelativePose) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 200; ++trial) {
    const Motor<double> M1 = test::random_unit_motor(rng, 2.0),
                        M2 = test::random_unit_motor(rng, 2.0);
    const Motor<double> M_r = cdts::relative_motor(M1, M2);
    const auto x1 = test::dq::from_motor_coefficients(M1.c);
    const auto x2 = test::dq::from_motor_coefficients(M2.c);
    const auto x_r = test::dq::multiply(test::dq::conjugate(x2), x1);
    const auto expected = test::dq::to_motor_coefficients(x_r);
    for (int k = 0; k < 8; ++k) EXPECT_NEAR(M_r[k], expected[static_cast<std::size_t>(k)], 1e-12);
  }
}

}  // namespace
}  // namespace conga
