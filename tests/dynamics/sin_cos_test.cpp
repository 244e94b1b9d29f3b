// The library's sin/cos kernel (common/detail/sincos.hpp), as the dynamics use it, against
// the C library, in units in the last place.
#include "conga/common/detail/sincos.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

// Distance in ulps of a from the reference ref (computed in long double and rounded).
double ulps(double a, long double ref) {
  const double r = static_cast<double>(ref);
  if (a == r) return 0;
  const double ulp = std::nextafter(std::abs(r), INFINITY) - std::abs(r);
  return static_cast<double>(std::abs(static_cast<long double>(a) - ref) / ulp);
}

void expect_accurate(double x, double max_ulps) {
  double s = 0, c = 0;
  conga::detail::sincos(x, s, c);
  const long double xs = x;
  EXPECT_LE(ulps(s, std::sin(xs)), max_ulps) << "sin(" << x << ")";
  EXPECT_LE(ulps(c, std::cos(xs)), max_ulps) << "cos(" << x << ")";
}

TEST(SinCos, WithinTwoUlpsOverTheJointRange) {
  std::mt19937 rng(101);
  std::uniform_real_distribution<double> u(-4 * M_PI, 4 * M_PI);
  double worst_s = 0, worst_c = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = u(rng);
    double s, c;
    conga::detail::sincos(x, s, c);
    worst_s = std::max(worst_s, ulps(s, std::sin(static_cast<long double>(x))));
    worst_c = std::max(worst_c, ulps(c, std::cos(static_cast<long double>(x))));
  }
  std::cout << "[ sin_cos ] worst error over 2e5 points in [−4π, 4π]: sin " << worst_s
            << " ulp, cos " << worst_c << " ulp\n";
  EXPECT_LE(worst_s, 2.0);
  EXPECT_LE(worst_c, 2.0);
}

TEST(SinCos, LargeArgumentsAndQuadrantBoundaries) {
  std::mt19937 rng(102);
  std::uniform_real_distribution<double> u(-1e5, 1e5);
  for (int i = 0; i < 20000; ++i) expect_accurate(u(rng), 2.0);
  for (int k = -40; k <= 40; ++k)
    for (double d : {-1e-9, 0.0, 1e-9}) expect_accurate(k * M_PI / 4 + d, 2.0);
}

TEST(SinCos, SmallArgumentsAndSpecialValues) {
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

// float goes through the double kernel and is rounded once (the kinematics always did so; the
// dynamics called std::sin(float) before the two kernels became one).
TEST(SinCos, FloatIsTheDoubleKernelRounded) {
  float s, c;
  conga::detail::sincos(0.5f, s, c);
  EXPECT_EQ(s, static_cast<float>(std::sin(0.5)));
  EXPECT_EQ(c, static_cast<float>(std::cos(0.5)));
}

}  // namespace
