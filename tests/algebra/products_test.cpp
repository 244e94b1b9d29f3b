// Every templated product against the independent dense reference (reference_algebra.hpp).
#include <gtest/gtest.h>

#include "test_util.hpp"

namespace conga {
namespace {
using test::Dense32;
using test::RefKind;
using test::to_dense;

Dense32 one_hot(int i) {
  Dense32 d = Dense32::Zero();
  d[i] = 1.0;
  return d;
}
Dense<double> dense_from(const Dense32& d) {
  Dense<double> x;
  for (int i = 0; i < 32; ++i) x.c[static_cast<std::size_t>(i)] = d[i];
  return x;
}

template <class F>
void check_all_blade_pairs(RefKind kind, F product) {
  for (int i = 0; i < 32; ++i)
    for (int j = 0; j < 32; ++j) {
      const Dense<double> a = dense_from(one_hot(i)), b = dense_from(one_hot(j));
      const Dense<double> r = product(a, b);
      const Dense32 expected = test::reference(kind, one_hot(i), one_hot(j));
      ASSERT_LT(test::max_abs_diff(to_dense(r), expected), 1e-15)
          << detail::blade_strings[i] << " " << detail::blade_strings[j];
    }
}

TEST(Products, GeometricOnEveryBladePair) {
  check_all_blade_pairs(RefKind::geometric, [](auto& a, auto& b) { return Dense<double>(a * b); });
}
TEST(Products, OuterOnEveryBladePair) {
  check_all_blade_pairs(RefKind::outer, [](auto& a, auto& b) { return Dense<double>(a ^ b); });
}
TEST(Products, LeftContractionOnEveryBladePair) {
  check_all_blade_pairs(RefKind::left_contraction,
                        [](auto& a, auto& b) { return Dense<double>(a | b); });
}
TEST(Products, RightContractionOnEveryBladePair) {
  check_all_blade_pairs(RefKind::right_contraction,
                        [](auto& a, auto& b) { return Dense<double>(right_contraction(a, b)); });
}
TEST(Products, CommutatorOnEveryBladePair) {
  check_all_blade_pairs(RefKind::commutator,
                        [](auto& a, auto& b) { return Dense<double>(commutator(a, b)); });
}
TEST(Products, ScalarProductOnEveryBladePair) {
  check_all_blade_pairs(RefKind::scalar, [](auto& a, auto& b) {
    Dense<double> r;
    r.c[0] = scalar_product(a, b);
    return r;
  });
}

TEST(Products, RandomDenseMultivectors) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const auto a = test::random_multivector<Dense<double>>(rng);
    const auto b = test::random_multivector<Dense<double>>(rng);
    const Dense32 da = to_dense(a), db = to_dense(b);
    EXPECT_LT(test::max_abs_diff(to_dense(Dense<double>(a * b)),
                                 test::reference(RefKind::geometric, da, db)),
              1e-12);
    EXPECT_LT(
        test::max_abs_diff(to_dense(Dense<double>(a ^ b)), test::reference(RefKind::outer, da, db)),
        1e-12);
    EXPECT_LT(test::max_abs_diff(to_dense(Dense<double>(a | b)),
                                 test::reference(RefKind::left_contraction, da, db)),
              1e-12);
    EXPECT_LT(test::max_abs_diff(to_dense(Dense<double>(commutator(a, b))),
                                 test::reference(RefKind::commutator, da, db)),
              1e-12);
  }
}

// Sparse typed operands: the deduced result type must hold every non-zero blade of the reference.
template <class A, class B>
void check_typed(std::mt19937& rng) {
  for (int trial = 0; trial < 20; ++trial) {
    const auto a = test::random_multivector<A>(rng);
    const auto b = test::random_multivector<B>(rng);
    const Dense32 da = to_dense(a), db = to_dense(b);
    EXPECT_LT(
        test::max_abs_diff(to_dense(eval(a * b)), test::reference(RefKind::geometric, da, db)),
        1e-12);
    EXPECT_LT(test::max_abs_diff(to_dense(eval(a ^ b)), test::reference(RefKind::outer, da, db)),
              1e-12);
    EXPECT_LT(test::max_abs_diff(to_dense(eval(a | b)),
                                 test::reference(RefKind::left_contraction, da, db)),
              1e-12);
    EXPECT_LT(test::max_abs_diff(to_dense(eval(commutator(a, b))),
                                 test::reference(RefKind::commutator, da, db)),
              1e-12);
  }
}

TEST(Products, TypedSparseOperands) {
  std::mt19937 rng(11);
  check_typed<Motor<double>, Motor<double>>(rng);
  check_typed<Motor<double>, Point<double>>(rng);
  check_typed<Rotor<double>, Translator<double>>(rng);
  check_typed<Point<double>, Point<double>>(rng);
  check_typed<PointPair<double>, Point<double>>(rng);
  check_typed<Circle<double>, PointPair<double>>(rng);
  check_typed<Sphere<double>, PointPair<double>>(rng);
  check_typed<Plane<double>, PointPair<double>>(rng);
  check_typed<Line<double>, PointPair<double>>(rng);
  check_typed<Line<double>, Line<double>>(rng);
  check_typed<Motor<double>, Line<double>>(rng);
  check_typed<MotorBivector<double>, Motor<double>>(rng);
}

TEST(Products, MotorProductStaysAMotor) {
  static_assert(decltype(std::declval<Motor<double>>() * std::declval<Motor<double>>())::mask ==
                masks::motor);
  static_assert(decltype(std::declval<Rotor<double>>() *
                         std::declval<Translator<double>>())::mask == masks::motor);
  static_assert(decltype(std::declval<Point<double>>() ^ std::declval<Point<double>>())::mask ==
                masks::point_pair);
}

}  // namespace
}  // namespace conga
