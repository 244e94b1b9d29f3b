// Tests of conga/common/detail/sincos.hpp as the kinematics use it: the sin/cos kernel against
// std::sin/std::cos.
#include "conga/common/detail/sincos.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <Eigen/Core>

namespace conga {
namespace {

/// Error in units of the last place of the reference (at least the ulp of 1e-300 near zero).
double ulps(double value, double reference) {
  const double ulp = std::max(std::abs(std::nextafter(reference, INFINITY) - reference), 1e-300);
  return std::abs(value - reference) / ulp;
}

TEST(Sincos, WithinTwoUlpOfTheLibraryOnJointRanges) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  double worst_s = 0, worst_c = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = u(rng);
    double s, c;
    conga::detail::sincos(x, s, c);
    worst_s = std::max(worst_s, std::abs(s - std::sin(x)));
    worst_c = std::max(worst_c, std::abs(c - std::cos(x)));
    EXPECT_LE(ulps(s, std::sin(x)), 2.0) << x;
    EXPECT_LE(ulps(c, std::cos(x)), 2.0) << x;
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_LT(worst_s, 2.3e-16);
  EXPECT_LT(worst_c, 2.3e-16);
}

TEST(Sincos, QuadrantBoundariesAndSmallAngles) {
  constexpr double pi = std::numbers::pi;
  for (int k = -16; k <= 16; ++k)
    for (double d : {0.0, 1e-300, 1e-17, 1e-12, -1e-9, 1e-6}) {
      const double x = k * pi / 4 + d;
      double s, c;
      conga::detail::sincos(x, s, c);
      EXPECT_NEAR(s, std::sin(x), 2.3e-16) << x;
      EXPECT_NEAR(c, std::cos(x), 2.3e-16) << x;
    }
  double s, c;
  conga::detail::sincos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  conga::detail::sincos(1e-200, s, c);
  EXPECT_EQ(s, 1e-200);
  EXPECT_EQ(c, 1.0);
}

TEST(Sincos, LargeAndNonFiniteArgumentsFallBack) {
  for (double x : {524287.9, 524288.1, -1e6, 1e12, 1e300}) {
    double s, c;
    conga::detail::sincos(x, s, c);
    EXPECT_NEAR(s, std::sin(x), 1e-9) << x;
    EXPECT_NEAR(c, std::cos(x), 1e-9) << x;
  }
  for (double x :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    double s = 0, c = 0;
    conga::detail::sincos(x, s, c);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c)) << x;
  }
}

TEST(Sincos, BatchEqualsSingleCallsAndFixesUpLargeAngles) {
  Eigen::VectorXd q(6);
  q << 0.3, -2.9, 1e7, std::numeric_limits<double>::quiet_NaN(), 5.0, -1e-300;
  double s[6], c[6];
  conga::detail::sincos_all(q, 6, 0.5, s, c);
  for (int i = 0; i < 6; ++i) {
    double si, ci;
    conga::detail::sincos(0.5 * q[i], si, ci);
    if (std::isnan(q[i])) {
      EXPECT_TRUE(std::isnan(s[i]) && std::isnan(c[i]));
    } else {
      EXPECT_EQ(s[i], si) << i;
      EXPECT_EQ(c[i], ci) << i;
    }
  }
  EXPECT_NEAR(s[2], std::sin(5e6), 1e-12);
}

TEST(Sincos, Float) {
  float s, c;
  conga::detail::sincos(0.7f, s, c);
  EXPECT_FLOAT_EQ(s, std::sin(0.7f));
  EXPECT_FLOAT_EQ(c, std::cos(0.7f));
}

}  // namespace
}  // namespace conga
