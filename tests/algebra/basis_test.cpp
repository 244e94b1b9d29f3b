// The metric of the null basis and the pseudoscalar.
#include <gtest/gtest.h>

#include "test_util.hpp"

namespace conga {
namespace {

TEST(Basis, NullVectorsAndTheirInnerProduct) {
  const auto e0 = origin<double>();
  const auto ei = infinity<double>();
  EXPECT_EQ(scalar_product(e0, ei), -1.0);
  EXPECT_EQ(scalar_product(ei, e0), -1.0);
  EXPECT_EQ(scalar_product(e0, e0), 0.0);
  EXPECT_EQ(scalar_product(ei, ei), 0.0);
  const Dense<double> e0ei = e0 * ei;  // e0 e∞ = e0·e∞ + e0∧e∞ = −1 + e0∞
  EXPECT_EQ(e0ei.get<blade::scalar>(), -1.0);
  EXPECT_EQ(e0ei.get<blade::e0inf>(), 1.0);
}

TEST(Basis, EuclideanVectorsSquareToOne) {
  const Vector<double> e1{{1, 0, 0}}, e2{{0, 1, 0}};
  EXPECT_EQ(scalar_product(e1, e1), 1.0);
  EXPECT_EQ(scalar_product(e1, e2), 0.0);
}

TEST(Basis, PseudoscalarSquaresToMinusOne) {
  const auto I = pseudoscalar<double>();
  const Scalar<double> s = I * I;
  EXPECT_EQ(s[0], -1.0);
}

TEST(Basis, VectorProductIsInnerPlusOuter) {
  std::mt19937 rng(3);
  for (int t = 0; t < 100; ++t) {
    const auto a = test::random_multivector<Point<double>>(rng);
    const auto b = test::random_multivector<Point<double>>(rng);
    const Dense<double> ab = a * b;
    const Dense<double> sum = (a | b) + (a ^ b);
    for (int i = 0; i < 32; ++i) EXPECT_NEAR(ab.coefficient(i), sum.coefficient(i), 1e-15);
  }
}

TEST(Basis, BladeNamesMatchTheirSigns) {
  // e31 = −e13: e3 e1 as a product of vectors must equal the basis blade e31.
  const Vector<double> e1{{1, 0, 0}}, e3{{0, 0, 1}};
  const PointPair<double> e31 = e3 ^ e1;
  EXPECT_EQ(e31.get<blade::e31>(), 1.0);
  const auto e0 = origin<double>();
  const PointPair<double> e01 = e0 ^ e1;
  EXPECT_EQ(e01.get<blade::e01>(), 1.0);
}

TEST(Basis, AssociativityOfTheGeometricProduct) {
  std::mt19937 rng(5);
  for (int t = 0; t < 30; ++t) {
    const auto a = test::random_multivector<Dense<double>>(rng);
    const auto b = test::random_multivector<Dense<double>>(rng);
    const auto c = test::random_multivector<Dense<double>>(rng);
    const Dense<double> left = eval(a * b) * c, right = a * eval(b * c);
    for (int i = 0; i < 32; ++i) EXPECT_NEAR(left.coefficient(i), right.coefficient(i), 1e-12);
  }
}

}  // namespace
}  // namespace conga
