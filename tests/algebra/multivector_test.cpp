// Storage, value semantics and expression evaluation of multivectors.
#include <gtest/gtest.h>

#include <type_traits>

#include "test_util.hpp"

namespace conga {
namespace {

static_assert(sizeof(Motor<double>) == 8 * sizeof(double));
static_assert(sizeof(Point<double>) == 5 * sizeof(double));
static_assert(sizeof(Rotor<float>) == 4 * sizeof(float));
static_assert(std::is_trivially_copyable_v<Motor<double>>);
static_assert(std::is_trivially_copyable_v<Circle<double>>);
static_assert(std::is_standard_layout_v<Motor<double>>);
static_assert(!std::is_polymorphic_v<Motor<double>>);

TEST(Multivector, SizeOfAMotorIsEightScalars) {
  EXPECT_EQ(sizeof(Motor<double>), 8 * sizeof(double));
}

TEST(Multivector, MotorCoefficientOrder) {
  Motor<double> m{{0, 1, 2, 3, 4, 5, 6, 7}};
  EXPECT_EQ(m.get<blade::scalar>(), 0);
  EXPECT_EQ(m.get<blade::e23>(), 1);
  EXPECT_EQ(m.get<blade::e31>(), 2);
  EXPECT_EQ(m.get<blade::e12>(), 3);
  EXPECT_EQ(m.get<blade::e1inf>(), 4);
  EXPECT_EQ(m.get<blade::e2inf>(), 5);
  EXPECT_EQ(m.get<blade::e3inf>(), 6);
  EXPECT_EQ(m.get<blade::e123inf>(), 7);
  EXPECT_EQ(m.get<blade::e1>(), 0);  // not a motor blade
}

TEST(Multivector, WideningConversionKeepsCoefficients) {
  const Rotor<double> r{{1, 2, 3, 4}};
  const Motor<double> m = r;
  EXPECT_EQ(m[0], 1);
  EXPECT_EQ(m[3], 4);
  EXPECT_EQ(m[7], 0);
}

// A leaf that counts how often it is evaluated.
struct CountingLeaf : expression_base {
  using scalar_type = double;
  static constexpr Mask mask = masks::motor;
  Motor<double> value;
  int* counter;
  template <Mask Out>
  Multivector<double, Out> eval() const {
    ++*counter;
    return value.eval<Out>();
  }
};

TEST(Expression, SubExpressionsAreEvaluatedOnce) {
  std::mt19937 rng(1);
  int count = 0;
  const CountingLeaf leaf{{}, test::random_motor(rng), &count};
  const auto X = point(0.1, 0.2, 0.3);
  const Point<double> y = apply(leaf * leaf, X);  // the product node is evaluated once
  (void)y;
  EXPECT_EQ(count, 2);  // one evaluation per occurrence of the leaf, none repeated
  count = 0;
  const Motor<double> m = (leaf + leaf) * leaf - leaf;
  (void)m;
  EXPECT_EQ(count, 4);
}

TEST(Expression, LazyEqualsEager) {
  std::mt19937 rng(2);
  for (int t = 0; t < 50; ++t) {
    const auto a = test::random_motor(rng), b = test::random_motor(rng);
    const auto X = test::random_multivector<Point<double>>(rng);
    const auto lazy = (a * b) * X * ~(a * b) + 2.0 * X;  // an expression node
    const Dense<double> ab = a * b;
    const Dense<double> ab_rev = reverse(ab);
    const Dense<double> step1 = ab * X;
    const Dense<double> step2 = step1 * ab_rev;
    const Dense<double> twice = 2.0 * X;
    const Dense<double> eager = step2 + twice;
    const Dense<double> result = lazy;
    for (int i = 0; i < 32; ++i) EXPECT_NEAR(result.coefficient(i), eager.coefficient(i), 1e-12);
  }
}

TEST(Expression, GradeSelectionComputesOnlyThatGrade) {
  std::mt19937 rng(4);
  const auto a = test::random_motor(rng);
  const auto X = test::random_multivector<Point<double>>(rng);
  using Full = decltype(a * X * ~a);
  static_assert(!empty(Full::mask & grade_mask(3)), "structurally, M X M~ has a grade-3 part");
  const Point<double> p = grade<1>(a * X * ~a);
  const Point<double> q = apply(a, X);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(p[i], q[i], 1e-14);
}

TEST(Operations, InvolutionsSigns) {
  const Dense<double> x = [] {
    Dense<double> d;
    for (int i = 0; i < 32; ++i) d.c[static_cast<std::size_t>(i)] = 1.0;
    return d;
  }();
  const Dense<double> r = reverse(x), g = involute(x), c = conjugate(x);
  for (int i = 0; i < 32; ++i) {
    const int k = detail::grade_of(i);
    EXPECT_EQ(r.coefficient(i), (k == 2 || k == 3) ? -1.0 : 1.0);
    EXPECT_EQ(g.coefficient(i), (k % 2) ? -1.0 : 1.0);
    EXPECT_EQ(c.coefficient(i), (k == 1 || k == 2 || k == 5) ? -1.0 : 1.0);
  }
}

TEST(Operations, DualUndualRoundTrip) {
  std::mt19937 rng(6);
  const auto x = test::random_multivector<Dense<double>>(rng);
  const Dense<double> y = undual(eval(dual(x)));
  for (int i = 0; i < 32; ++i) EXPECT_NEAR(y.coefficient(i), x.coefficient(i), 1e-14);
}

TEST(Operations, InverseOfVersorsAndBlades) {
  std::mt19937 rng(8);
  const auto M = test::random_motor(rng);
  const Motor<double> one = M * inverse(M);
  EXPECT_NEAR(one[0], 1.0, 1e-14);
  for (int i = 1; i < 8; ++i) EXPECT_NEAR(one[i], 0.0, 1e-14);
  const Circle<double> C = circle(point(1.0, 0.0, 0.0), point(0.0, 2.0, 0.0), point(0.0, 0.0, 3.0));
  const Dense<double> c_inv_c = C * inverse(C);
  EXPECT_NEAR(c_inv_c.coefficient(0), 1.0, 1e-12);
  for (int i = 1; i < 32; ++i) EXPECT_NEAR(c_inv_c.coefficient(i), 0.0, 1e-12);
}

TEST(Operations, MeetOfTwoPlanesIsTheirLine) {
  const Plane<double> z0 = plane(std::array{0.0, 0.0, 1.0}, 0.0);
  const Plane<double> x1 = plane(std::array{1.0, 0.0, 0.0}, 1.0);
  const Line<double> L = project<masks::line>(meet(z0, x1));
  const auto d = direction(L);
  EXPECT_NEAR(std::abs(d[1]), 1.0, 1e-14);  // along y
  const auto p = closest_point_to_origin(L);
  EXPECT_NEAR(p[0], 1.0, 1e-14);
  EXPECT_NEAR(p[2], 0.0, 1e-14);
}

}  // namespace
}  // namespace conga
