// The closed-form half motor against the algebra's exp(½ log M) (screw) and
// exp_decoupled(½ log_decoupled M): values to 1e-12 and Jacobians along the unit motors equal to
// the eq. 10 product J_exp ½ J_log, at random motors and at the hard cases (angles 0, 1e-12, 1e-6,
// up to π − 1e-6, π exactly, pure translations, both signs, scalar part 1 ± 2e-16).
#include "conga/cdts/half_motor.hpp"

#include <gtest/gtest.h>

#include "conga/algebra/exp_log.hpp"
#include "test_util.hpp"

namespace conga {
namespace {

using cdts::Chart;

Motor<double> reference(const Motor<double>& M, Chart chart, Eigen::Matrix<double, 8, 8>* J) {
  Jacobian<double, 8, 8> Jr;
  const Motor<double> H =
      chart == Chart::screw ? motor_power(M, 0.5, &Jr) : motor_power_decoupled(M, 0.5, &Jr);
  *J = to_eigen(Jr);
  return H;
}

std::vector<Motor<double>> hard_motors(std::mt19937& rng) {
  std::vector<Motor<double>> out;
  for (const double angle :
       {0.0, 1e-12, 1e-8, 1e-6, 1e-3, 1.0, 2.3, 3.0, test::pi - 1e-3, test::pi - 1e-6})
    for (int k = 0; k < 10; ++k) out.push_back(test::relative_motor_with_angle(rng, angle));
  for (int k = 0; k < 10; ++k)
    out.push_back(Motor<double>(translator(0.1 * k, -0.2, 0.3) * identity_motor<double>()));
  Motor<double> rounded = identity_motor<double>();
  rounded[0] = 1.0 + 2e-16;
  out.push_back(rounded);
  rounded[0] = 1.0 - 2e-16;
  rounded[4] = 1e-3;
  out.push_back(rounded);
  for (int k = 0; k < 200; ++k) out.push_back(test::random_unit_motor(rng, 2.0));
  const std::size_t n = out.size();
  for (std::size_t k = 0; k < n; ++k) out.push_back(Motor<double>(-out[k]));  // the other sign
  return out;
}

TEST(HalfMotor, EqualsTheAlgebrasExpOfHalfTheLog) {
  std::mt19937 rng(161);
  for (const Motor<double>& M : hard_motors(rng))
    for (const Chart chart : {Chart::screw, Chart::decoupled}) {
      Eigen::Matrix<double, 8, 8> J, J_ref;
      const Motor<double> H = cdts::half_motor(M, chart, &J);
      const Motor<double> H_ref = reference(M, chart, &J_ref);
      const Motor<double> value_only = cdts::half_motor(M, chart);
      for (int k = 0; k < 8; ++k) {
        EXPECT_NEAR(H[k], H_ref[k], 1e-12);
        EXPECT_EQ(H[k], value_only[k]);
      }
      ASSERT_TRUE(J.allFinite());
      // Along the tangent directions M B (B a motor bivector) both Jacobians agree (off the unit
      // motors they may differ: ours differentiates the formula, the algebra's log is scale-free).
      for (int j = 0; j < 6; ++j) {
        MotorBivector<double> B;
        for (auto& b : B.c) b = 0.0;
        B[j] = 1.0;
        const Eigen::Matrix<double, 8, 1> direction = test::coefficients(Motor<double>(M * B));
        EXPECT_TRUE(test::jacobian_near(J * direction, J_ref * direction, 1e-9, "tangent"));
      }
    }
}

TEST(HalfMotor, JacobianMatchesFiniteDifferencesOfTheFormula) {
  std::mt19937 rng(162);
  for (const Motor<double>& M : hard_motors(rng)) {
    if (std::abs(M[0]) < 1e-3) continue;  // FD would straddle the hemisphere switch at m0 = 0
    for (const Chart chart : {Chart::screw, Chart::decoupled}) {
      Eigen::Matrix<double, 8, 8> J;
      (void)cdts::half_motor(M, chart, &J);
      const auto f = [&](const Eigen::VectorXd& m) {
        return test::coefficients(cdts::half_motor(from_eigen<Motor<double>>(m), chart));
      };
      EXPECT_TRUE(test::jacobian_near(J, test::central_difference(f, test::coefficients(M)), 1e-7,
                                      chart == Chart::screw ? "screw" : "decoupled"));
    }
  }
}

// Issue 15 (conventions §3): J_h_mr written into any Eigen matrix or block (e.g. a corner of a
// larger matrix), bit for bit the pointer form, in both charts and both hemispheres.
TEST(HalfMotor, JacobianWrittenIntoBlocksEqualsThePointerForm) {
  std::mt19937 rng(163);
  const std::vector<Motor<double>> motors = hard_motors(rng);
  for (std::size_t k = 0; k < motors.size(); k += 7)
    for (const Chart chart : {Chart::screw, Chart::decoupled}) {
      Eigen::Matrix<double, 8, 8> J;
      const Motor<double> H = cdts::half_motor(motors[k], chart, &J);
      test::expect_block_form_matches(
          H, J, [&](auto&& out) { return cdts::half_motor(motors[k], chart, out); });
    }
}

TEST(HalfMotor, RotationByPiIsFiniteAndAValidHalf) {
  for (const Chart chart : {Chart::screw, Chart::decoupled}) {
    const Motor<double> M =
        motor(rotor(0.0, 0.0, 1.0, test::pi), std::array<double, 3>{0.2, 0.1, 0.4});
    Eigen::Matrix<double, 8, 8> J;
    const Motor<double> H = cdts::half_motor(M, chart, &J);
    EXPECT_TRUE(test::coefficients(H).allFinite() && J.allFinite());
    const Rotor<double> R = rotor_part(H);
    const Rotor<double> square = R * R;
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(std::abs(square[k]), std::abs(M[k]), 1e-12);
  }
}

}  // namespace
}  // namespace conga
