// The library's one sin/cos kernel (conga/common/detail/sincos.hpp), used by the forward
// kinematics' joint loop and by every dynamics algorithm: errors in units in the last place
// against a long-double reference and against the C library, quadrant boundaries, small, large
// and non-finite arguments, the batch form, and float.
#include "conga/common/detail/sincos.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>

namespace conga {
namespace {

constexpr double pi = std::numbers::pi;

/// Distance in ulps of a from ref, a reference computed in long double (rounded to double for
/// the size of an ulp).
double ulps_from_long_double(double a, long double ref) {
  const double r = static_cast<double>(ref);
  if (a == r) return 0;
  const double ulp = std::nextafter(std::abs(r), INFINITY) - std::abs(r);
  return static_cast<double>(std::abs(static_cast<long double>(a) - ref) / ulp);
}

/// Error in units of the last place of a double reference (at least the ulp of 1e-300 near 0).
double ulps_from_double(double value, double reference) {
  const double ulp = std::max(std::abs(std::nextafter(reference, INFINITY) - reference), 1e-300);
  return std::abs(value - reference) / ulp;
}

void expect_accurate(double x, double max_ulps) {
  double s = 0, c = 0;
  conga::detail::sincos(x, s, c);
  const long double xs = x;
  EXPECT_LE(ulps_from_long_double(s, std::sin(xs)), max_ulps) << "sin(" << x << ")";
  EXPECT_LE(ulps_from_long_double(c, std::cos(xs)), max_ulps) << "cos(" << x << ")";
}

TEST(Sincos, WithinTwoUlpsOfLongDoubleOverTheJointRange) {
  std::mt19937 rng(101);
  std::uniform_real_distribution<double> u(-4 * pi, 4 * pi);
  double worst_s = 0, worst_c = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = u(rng);
    double s, c;
    conga::detail::sincos(x, s, c);
    worst_s = std::max(worst_s, ulps_from_long_double(s, std::sin(static_cast<long double>(x))));
    worst_c = std::max(worst_c, ulps_from_long_double(c, std::cos(static_cast<long double>(x))));
  }
  std::cout << "[ sincos ] worst error over 2e5 points in [−4π, 4π]: sin " << worst_s
            << " ulp, cos " << worst_c << " ulp\n";
  EXPECT_LE(worst_s, 2.0);
  EXPECT_LE(worst_c, 2.0);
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
    EXPECT_LE(ulps_from_double(s, std::sin(x)), 2.0) << x;
    EXPECT_LE(ulps_from_double(c, std::cos(x)), 2.0) << x;
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_LT(worst_s, 2.3e-16);
  EXPECT_LT(worst_c, 2.3e-16);
}

TEST(Sincos, LargeArgumentsAndQuadrantBoundaries) {
  std::mt19937 rng(102);
  std::uniform_real_distribution<double> u(-1e5, 1e5);
  for (int i = 0; i < 20000; ++i) expect_accurate(u(rng), 2.0);
  for (int k = -40; k <= 40; ++k)
    for (double d : {-1e-9, 0.0, 1e-9}) expect_accurate(k * pi / 4 + d, 2.0);
}

TEST(Sincos, QuadrantBoundariesAndSmallAngles) {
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

TEST(Sincos, SmallArgumentsAndSpecialValues) {
  for (double x : {0.0, -0.0, 1e-300, -1e-300, 1e-16, 1e-8, -1e-8, 1e-3}) expect_accurate(x, 1.0);
  double s, c;
  conga::detail::sincos(-0.0, s, c);
  EXPECT_EQ(c, 1.0);
  // Beyond 1e5 and for non-finite input the C library decides.
  conga::detail::sincos(1e10, s, c);
  EXPECT_EQ(s, std::sin(1e10));
  EXPECT_EQ(c, std::cos(1e10));
  conga::detail::sincos(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  conga::detail::sincos(INFINITY, s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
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

// float goes through the double kernel and is rounded once (the kinematics always did so; the
// dynamics called std::sin(float) before the two kernels became one).
TEST(Sincos, FloatIsTheDoubleKernelRounded) {
  float s, c;
  conga::detail::sincos(0.5f, s, c);
  EXPECT_EQ(s, static_cast<float>(std::sin(0.5)));
  EXPECT_EQ(c, static_cast<float>(std::cos(0.5)));
  conga::detail::sincos(0.7f, s, c);
  EXPECT_FLOAT_EQ(s, std::sin(0.7f));
  EXPECT_FLOAT_EQ(c, std::cos(0.7f));
}

}  // namespace
}  // namespace conga
