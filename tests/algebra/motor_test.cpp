// Motors: unit norm, composition order, conversions to matrices, isometries and dual quaternions.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "conga/algebra/eigen.hpp"
#include "test_util.hpp"

namespace conga {
namespace {

TEST(Motor, UnitNorm) {
  std::mt19937 rng(1);
  for (int t = 0; t < 200; ++t) {
    const auto M = test::random_motor(rng);
    const Motor<double> one = M * ~M;
    EXPECT_NEAR(one[0], 1.0, 1e-14);
    for (int i = 1; i < 8; ++i) EXPECT_NEAR(one[i], 0.0, 1e-14);
  }
}

TEST(Motor, RotorConventionIsRightHanded) {
  // A quarter turn about +z takes +x to +y.
  const Motor<double> M = rotor(0.0, 0.0, 1.0, std::acos(-1.0) / 2);
  const auto p = position(apply(M, point(1.0, 0.0, 0.0)));
  EXPECT_NEAR(p[0], 0.0, 1e-15);
  EXPECT_NEAR(p[1], 1.0, 1e-15);
  const auto R = rotor(0.0, 0.0, 1.0, 0.3);
  EXPECT_NEAR(R.get<blade::e12>(), -std::sin(0.15), 1e-15);
}

TEST(Motor, TranslatorConvention) {
  const Translator<double> T = translator(1.0, 2.0, 3.0);
  EXPECT_EQ(T.get<blade::e1inf>(), -0.5);
  const auto p = position(apply(T, point(0.0, 0.0, 0.0)));
  EXPECT_DOUBLE_EQ(p[2], 3.0);
}

TEST(Motor, CompositionAppliesTheRightFactorFirst) {
  std::mt19937 rng(2);
  for (int t = 0; t < 50; ++t) {
    const auto A = test::random_motor(rng), B = test::random_motor(rng);
    const Eigen::Isometry3d HA = to_isometry(A), HB = to_isometry(B);
    const Eigen::Matrix4d composed = to_matrix(Motor<double>(A * B));
    EXPECT_LT((composed - (HA * HB).matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(Motor, MatrixRoundTrip) {
  std::mt19937 rng(3);
  for (int t = 0; t < 100; ++t) {
    const auto M = test::random_motor(rng);
    const Motor<double> back = motor_from_matrix(to_matrix(M));
    const double sign = back[0] * M[0] >= 0 ? 1.0 : -1.0;  // M and −M are one motion
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(back[i], sign * M[i], 1e-12);
    const Motor<double> iso = motor_from_isometry(to_isometry(M));
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(std::abs(iso[i]), std::abs(M[i]), 1e-12);
  }
}

TEST(Motor, DualQuaternionIsomorphism) {
  // x = r + ε ½ t r with Eigen quaternions; products must correspond.
  std::mt19937 rng(4);
  for (int t = 0; t < 100; ++t) {
    const auto A = test::random_motor(rng), B = test::random_motor(rng);
    auto dq = [](const Motor<double>& M) {
      const Eigen::Quaterniond r = to_quaternion(M);
      const Eigen::Vector3d tr = translation_vector(M);
      const Eigen::Quaterniond tq(0, tr.x(), tr.y(), tr.z());
      Eigen::Quaterniond d = tq * r;
      d.coeffs() *= 0.5;
      return std::pair{r, d};
    };
    const auto [ra, da] = dq(A);
    const auto x = to_dual_quaternion(A);
    EXPECT_NEAR(x[0], ra.w(), 1e-14);
    EXPECT_NEAR(x[1], ra.x(), 1e-14);
    EXPECT_NEAR(x[4], da.w(), 1e-14);
    EXPECT_NEAR(x[7], da.z(), 1e-14);
    const auto [rb, db] = dq(B);
    const Eigen::Quaterniond r = ra * rb;
    Eigen::Quaterniond d = ra * db;
    d.coeffs() += (da * rb).coeffs();
    const auto ab = to_dual_quaternion(Motor<double>(A * B));
    EXPECT_NEAR(ab[0], r.w(), 1e-13);
    EXPECT_NEAR(ab[3], r.z(), 1e-13);
    EXPECT_NEAR(ab[4], d.w(), 1e-13);
    EXPECT_NEAR(ab[6], d.y(), 1e-13);
    const Motor<double> back = motor_from_dual_quaternion(x);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(back[i], A[i]);
  }
}

TEST(Motor, TranslationAndRotorPart) {
  const Motor<double> M = motor(rotor(1.0, 2.0, 3.0, 0.4), 0.5, -1.0, 2.0);
  const auto t = translation(M);
  EXPECT_NEAR(t[0], 0.5, 1e-15);
  EXPECT_NEAR(t[1], -1.0, 1e-15);
  EXPECT_NEAR(t[2], 2.0, 1e-15);
}

TEST(Motor, NormalizedRestoresTheUnitConstraint) {
  std::mt19937 rng(5);
  for (int t = 0; t < 100; ++t) {
    Motor<double> M = test::random_motor(rng);
    for (auto& c : M.c) c *= 1.3;
    M[7] += 0.01;
    const Motor<double> N = normalized(M);
    const Motor<double> one = N * ~N;
    EXPECT_NEAR(one[0], 1.0, 1e-14);
    for (int i = 1; i < 8; ++i) EXPECT_NEAR(one[i], 0.0, 1e-14);
  }
  const Motor<double> zero{};
  EXPECT_EQ(normalized(zero)[0], 1.0);
}

TEST(Motor, NormalizedIsScaleInvariantAtExtremeScales) {
  // Regression (issue 17): normalized(s·M) was the identity at s = 1e-300 (float: 1e-30) and NaN
  // from s = 1e160 (float: 1e20): the squares of the coefficients under- or overflowed.
  std::mt19937 rng(17);
  for (int t = 0; t < 20; ++t) {
    const Motor<double> M = test::random_motor(rng);
    const Motor<double> reference = normalized(M);
    for (const double s : {1e-300, 1e-200, 1e-100, 1e100, 1e160, 1e200, 1e300}) {
      Motor<double> scaled = M;
      for (auto& c : scaled.c) c *= s;
      const Motor<double> N = normalized(scaled);
      for (int i = 0; i < 8; ++i) EXPECT_NEAR(N[i], reference[i], 1e-15) << "s = " << s;
    }
    Motor<float> Mf;
    for (int i = 0; i < 8; ++i) Mf[i] = static_cast<float>(M[i]);
    const Motor<float> reference_f = normalized(Mf);
    for (const float s : {1e-30f, 1e-20f, 1e20f, 1e30f}) {
      Motor<float> scaled = Mf;
      for (auto& c : scaled.c) c *= s;
      const Motor<float> N = normalized(scaled);
      for (int i = 0; i < 8; ++i) EXPECT_NEAR(N[i], reference_f[i], 1e-6f) << "s = " << s;
    }
  }
}

TEST(Motor, RotorAxisOfAnyFiniteLength) {
  // Regression (issue 17): an axis of length 1e200 gave a non-unit rotor (its length overflowed)
  // and one of length 1e-200 the identity (it underflowed to zero).
  const Rotor<double> reference = rotor(0.48, -0.6, 0.64, 1.1);
  for (const double s : {1e-300, 1e-200, 1e-100, 1e100, 1e200, 1e300}) {
    const Rotor<double> R = rotor(0.48 * s, -0.6 * s, 0.64 * s, 1.1);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(R[i], reference[i], 1e-15) << "s = " << s;
  }
  const Rotor<double> none = rotor(0.0, 0.0, 0.0, 1.1);  // documented: a zero axis is no rotation
  EXPECT_EQ(none[0], 1.0);
  EXPECT_TRUE(std::isnan(rotor(std::numeric_limits<double>::infinity(), 0.0, 0.0, 1.1)[1]));
}

}  // namespace
}  // namespace conga
