// Absolute motor M_a = M2 exp(½ log M_r) (eq. 8–10) in both charts, the absolute translator
// (eq. 25): finite differences at random and at hard relative rotations (0, 1e-6, up to π − 1e-3),
// the dual-quaternion cross-check x_a = x2 x_r^{1/2}, the midpoint property, and M_{r/2}² = M_r.
#include "conga/cdts/absolute_motor.hpp"

#include <gtest/gtest.h>

#include "dual_quaternion_reference.hpp"
#include "test_util.hpp"

namespace conga {
namespace {

using cdts::Chart;
using test::RandomChain;

struct Pair {
  RandomChain c1, c2;
  Eigen::Matrix<double, 7, 1> q1;
  Eigen::Matrix<double, 6, 1> q2;
};

Pair random_pair(std::mt19937& rng) {
  Pair p{RandomChain::make(rng, 7), RandomChain::make(rng, 6),
         test::random_configuration<7>(rng, 7), test::random_configuration<6>(rng, 6)};
  return p;
}

Eigen::VectorXd stacked(const Pair& p) {
  Eigen::VectorXd q(13);
  q << p.q1, p.q2;
  return q;
}

void expect_absolute_jacobians_match(const Pair& p,
                                     Chart chart,
                                     const std::string& what,
                                     double tol = 1e-7) {
  const auto a1 = p.c1.evaluate<7>(p.q1);
  const auto a2 = p.c2.evaluate<6>(p.q2);
  cdts::MotorJacobian<double, 13> J_ma;
  const Motor<double> M_a = cdts::absolute_motor(a1, a2, chart, &J_ma);
  const Motor<double> value_only = cdts::absolute_motor(a1, a2, chart);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(M_a[k], value_only[k]) << what;
  const auto f = [&](const Eigen::VectorXd& x) {
    return test::coefficients(
        cdts::absolute_motor(p.c1.evaluate<7>(x.head<7>()), p.c2.evaluate<6>(x.tail<6>()), chart));
  };
  EXPECT_TRUE(
      test::jacobian_near(J_ma, test::central_difference(f, stacked(p)), tol, what + " J_ma_q"));

  cdts::MultivectorJacobian<double, masks::translator, 13> J_ta;
  const Translator<double> T_a = cdts::absolute_translator(a1, a2, chart, &J_ta);
  const auto g = [&](const Eigen::VectorXd& x) {
    return test::coefficients(cdts::absolute_translator(p.c1.evaluate<7>(x.head<7>()),
                                                        p.c2.evaluate<6>(x.tail<6>()), chart));
  };
  EXPECT_TRUE(
      test::jacobian_near(J_ta, test::central_difference(g, stacked(p)), tol, what + " J_ta_q"));
  EXPECT_EQ(T_a[0], 1.0);
}

TEST(AbsoluteMotor, JacobianMatchesFiniteDifferencesAtRandomConfigurations) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 200; ++trial) {
    const Pair p = random_pair(rng);
    expect_absolute_jacobians_match(p, Chart::decoupled, "decoupled #" + std::to_string(trial));
    expect_absolute_jacobians_match(p, Chart::screw, "screw #" + std::to_string(trial));
  }
}

// Issue 15 (conventions §3): J_ma_q (both forms), J_ta_q and translator_part's J_t_q written
// into any Eigen matrix or block, bit for bit the pointer forms, in both charts.
TEST(AbsoluteMotor, JacobiansWrittenIntoBlocksEqualThePointerForms) {
  std::mt19937 rng(52);
  for (int trial = 0; trial < 10; ++trial) {
    const Pair p = random_pair(rng);
    const auto a1 = p.c1.evaluate<7>(p.q1);
    const auto a2 = p.c2.evaluate<6>(p.q2);
    cdts::MotorJacobian<double, 13> J_mr;
    const Motor<double> M_r = cdts::relative_motor(a1, a2, &J_mr);
    for (const Chart chart : {Chart::decoupled, Chart::screw}) {
      cdts::MotorJacobian<double, 13> J_ma;
      const Motor<double> M_a = cdts::absolute_motor(a1, a2, chart, &J_ma);
      test::expect_block_form_matches(
          M_a, J_ma, [&](auto&& out) { return cdts::absolute_motor(a1, a2, chart, out); });
      cdts::MotorJacobian<double, 13> J_ma_from_r;
      const Motor<double> M_a_from_r = cdts::absolute_motor(M_r, J_mr, a2, chart, &J_ma_from_r);
      test::expect_block_form_matches(M_a_from_r, J_ma_from_r, [&](auto&& out) {
        return cdts::absolute_motor(M_r, J_mr, a2, chart, out);
      });
      cdts::MultivectorJacobian<double, masks::translator, 13> J_ta;
      const Translator<double> T_a = cdts::absolute_translator(a1, a2, chart, &J_ta);
      test::expect_block_form_matches(
          T_a, J_ta, [&](auto&& out) { return cdts::absolute_translator(a1, a2, chart, out); });
      cdts::MultivectorJacobian<double, masks::translator, 13> J_t;
      const Translator<double> T = cdts::translator_part(M_a, J_ma, &J_t);
      test::expect_block_form_matches(
          T, J_t, [&](auto&& out) { return cdts::translator_part(M_a, J_ma, out); });
    }
    // Run-time joint counts: the views are 8 × Dynamic.
    const auto d1 = p.c1.evaluate<Eigen::Dynamic>(Eigen::VectorXd(p.q1));
    const auto d2 = p.c2.evaluate<Eigen::Dynamic>(Eigen::VectorXd(p.q2));
    cdts::MotorJacobian<double, Eigen::Dynamic> J_d;
    const Motor<double> M_d = cdts::absolute_motor(d1, d2, Chart::decoupled, &J_d);
    test::expect_block_form_matches(
        M_d, J_d, [&](auto&& out) { return cdts::absolute_motor(d1, d2, Chart::decoupled, out); });
  }
}

TEST(AbsoluteMotor, JacobianMatchesFiniteDifferencesAtHardRelativeRotations) {
  std::mt19937 rng(22);
  const double angles[] = {0.0, 1e-12,           1e-8,           1e-6, 1e-3, 1.0, 2.3,
                           3.0, test::pi - 1e-2, test::pi - 1e-3};
  for (const double angle : angles) {
    for (int trial = 0; trial < 10; ++trial) {
      Pair p = random_pair(rng);
      Motor<double> M_r = test::relative_motor_with_angle(rng, angle);
      if (trial % 2 == 1) M_r = Motor<double>(-M_r);  // the other sign of the same motion
      test::prescribe_relative_motor(p.c1, p.q1, p.c2, p.q2, M_r);
      const std::string what = "angle " + std::to_string(angle) + " #" + std::to_string(trial);
      expect_absolute_jacobians_match(p, Chart::decoupled, "decoupled " + what);
      expect_absolute_jacobians_match(p, Chart::screw, "screw " + what);
    }
  }
}

TEST(AbsoluteMotor, PureRelativeTranslationIsExact) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 20; ++trial) {
    Pair p = random_pair(rng);
    test::prescribe_relative_motor(
        p.c1, p.q1, p.c2, p.q2,
        Motor<double>(translator(0.3, -0.2, 0.1) * identity_motor<double>()));
    expect_absolute_jacobians_match(p, Chart::decoupled, "pure translation, decoupled");
    expect_absolute_jacobians_match(p, Chart::screw, "pure translation, screw");
  }
}

TEST(AbsoluteMotor, DecoupledChartEqualsTheDualQuaternionAbsolutePose) {
  std::mt19937 rng(24);
  const double angles[] = {0.0, 1e-6, 0.5, 2.3, test::pi - 1e-3};
  for (int trial = 0; trial < 250; ++trial) {
    const Motor<double> M1 = test::random_unit_motor(rng, 2.0);
    Motor<double> M2;
    if (trial < 200) {
      M2 = test::random_unit_motor(rng, 2.0);
    } else {  // prescribed relative rotation angle: M2 = M1 M̃_r
      M2 = Motor<double>(M1 * reverse(test::relative_motor_with_angle(rng, angles[trial % 5])));
    }
    const auto x1 = test::dq::from_motor_coefficients(M1.c);
    const auto x2 = test::dq::from_motor_coefficients(M2.c);
    const auto x_r = test::dq::multiply(test::dq::conjugate(x2), x1);
    const auto x_a = test::dq::multiply(x2, test::dq::sqrt(x_r));
    const auto expected = test::dq::to_motor_coefficients(x_a);
    const Motor<double> M_a = M2 * cdts::half_motor(cdts::relative_motor(M1, M2), Chart::decoupled);
    for (int k = 0; k < 8; ++k)
      EXPECT_NEAR(M_a[k], expected[static_cast<std::size_t>(k)], 1e-12) << "trial " << trial;
    // The absolute position is the midpoint of the two end effectors.
    const Eigen::Vector3d midpoint = 0.5 * (translation_vector(M1) + translation_vector(M2));
    EXPECT_LT((translation_vector(M_a) - midpoint).norm(), 1e-12);
    EXPECT_LT((test::dq::translation(x_a) - midpoint).norm(), 1e-12);
  }
}

TEST(AbsoluteMotor, ScrewHalfMotorSquaresToTheRelativeMotor) {
  std::mt19937 rng(25);
  const double angles[] = {0.0, 1e-12, 1e-6, 0.7, 2.3, test::pi - 1e-3};
  for (int trial = 0; trial < 300; ++trial) {
    const Motor<double> M_r = trial < 240 ? test::random_unit_motor(rng, 2.0)
                                          : test::relative_motor_with_angle(rng, angles[trial % 6]);
    const Motor<double> H = cdts::half_motor(M_r, Chart::screw);
    const Motor<double> square = H * H;
    // log takes the hemisphere with scalar part ≥ 0: H² = M_r there, −M_r otherwise.
    const double sign = M_r[0] >= 0 ? 1.0 : -1.0;
    for (int k = 0; k < 8; ++k) EXPECT_NEAR(square[k], sign * M_r[k], 1e-12) << "trial " << trial;
    // The decoupled half motor is not a square root in general, but halves angle and translation.
    const Motor<double> D = cdts::half_motor(M_r, Chart::decoupled);
    const Eigen::Vector3d t_half = translation_vector(D), t = translation_vector(M_r);
    EXPECT_LT((2.0 * t_half - t).norm(), 1e-12);
    const Rotor<double> R_half = rotor_part(D);
    const Rotor<double> R_square = R_half * R_half;
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(R_square[k], sign * M_r[k], 1e-12);
  }
}

TEST(AbsoluteMotor, HalfMotorJacobianIsEquation10) {
  // J_h_mr = ½ J_exp(½ log M_r) J_log(M_r), checked against finite differences of half_motor
  // along tangent directions of the unit motors (the only directions a chain produces).
  std::mt19937 rng(26);
  for (int trial = 0; trial < 100; ++trial) {
    const Motor<double> M_r = test::random_unit_motor(rng, 1.0);
    for (const Chart chart : {Chart::decoupled, Chart::screw}) {
      Eigen::Matrix<double, 8, 8> J_h;
      (void)cdts::half_motor(M_r, chart, &J_h);
      const Motor<double> step = test::random_unit_motor(rng, 1.0);
      // A curve through M_r: M_r exp(s B) with a random bivector, derivative M_r B.
      MotorBivector<double> B;
      for (int k = 0; k < 6; ++k) B[k] = step[k + 1];
      const Motor<double> direction = M_r * B;
      const auto f = [&](const Eigen::VectorXd& s) {
        MotorBivector<double> sB = B;
        for (auto& c : sB.c) c *= s[0];
        return test::coefficients(cdts::half_motor(Motor<double>(M_r * exp(sB)), chart));
      };
      const Eigen::MatrixXd numeric = test::central_difference(f, Eigen::VectorXd::Zero(1));
      const Eigen::Matrix<double, 8, 1> analytic = J_h * test::coefficients(direction);
      EXPECT_TRUE(test::jacobian_near(analytic, numeric, 1e-7, "J_h_mr"));
    }
  }
}

TEST(AbsoluteMotor, AbsoluteTranslatorMovesTheOriginToTheAbsolutePosition) {
  std::mt19937 rng(27);
  for (int trial = 0; trial < 50; ++trial) {
    const Pair p = random_pair(rng);
    const auto a1 = p.c1.evaluate<7>(p.q1);
    const auto a2 = p.c2.evaluate<6>(p.q2);
    const Translator<double> T_a = cdts::absolute_translator(a1, a2);
    const auto x = position(apply(T_a, point(0.0, 0.0, 0.0)));
    const Eigen::Vector3d midpoint =
        0.5 * (translation_vector(a1.motor) + translation_vector(a2.motor));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(x[static_cast<std::size_t>(k)], midpoint[k], 1e-12);
  }
}

}  // namespace
}  // namespace conga
