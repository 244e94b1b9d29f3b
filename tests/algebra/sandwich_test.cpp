// The fused sandwich (detail::SandwichTable behind apply, apply_fused and SandwichMap) against
// the two geometric products (V X) Ṽ and against the reference algebra, at many random inputs:
// unit motors, scaled and non-unit motors, rotors, translators, and every primitive type.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <type_traits>

#include "test_util.hpp"

namespace conga {
namespace {

constexpr int kSamples = 500;

/// ⟨V X Ṽ⟩ on the blades apply() returns, by the two products.
template <class V, class X>
auto two_products(const V& v, const X& x) {
  constexpr Mask out = detail::sandwich_mask(V::mask, X::mask);
  return geometric(geometric(v, x), reverse(v)).template eval<out>();
}

/// Largest |coefficient| of the inputs' scale: the rounding bound is relative to |V|² |X|.
template <class V, class X>
double error_scale(const V& v, const X& x) {
  double sv = 0.0, sx = 0.0;
  for (double c : v.c) sv = std::max(sv, std::abs(c));
  for (double c : x.c) sx = std::max(sx, std::abs(c));
  return sv * sv * sx;
}

template <class V, class X>
void expect_same_as_two_products(const V& v, const X& x) {
  const auto fused = apply_fused(v, x);
  const auto reference = two_products(v, x);
  static_assert(std::is_same_v<decltype(fused), decltype(reference)>);
  const double tol = 64 * std::numeric_limits<double>::epsilon() * error_scale(v, x);
  for (int i = 0; i < decltype(fused)::size; ++i) ASSERT_NEAR(fused[i], reference[i], tol) << i;
  // And against the 32 × 32 reference algebra (independent of conga's tables).
  const test::Dense32 d = test::reference_product(
      test::reference_product(test::to_dense(v), test::to_dense(x)), test::to_dense(eval(~v)));
  for (int b = 0; b < 32; ++b)
    if (contains(decltype(fused)::mask, b)) {
      ASSERT_NEAR(fused.coefficient(b), d[b], tol) << b;
    }
}

template <class X>
void check_all_versors(std::mt19937& rng) {
  std::uniform_real_distribution<double> s(0.2, 3.0);
  for (int t = 0; t < kSamples; ++t) {
    const X x = test::random_multivector<X>(rng);
    const Motor<double> M = test::random_motor(rng);
    expect_same_as_two_products(M, x);
    const Motor<double> scaled = eval(s(rng) * M);  // a versor, not unit
    expect_same_as_two_products(scaled, x);
    expect_same_as_two_products(test::random_multivector<Motor<double>>(rng), x);  // no versor
    expect_same_as_two_products(rotor_part(M), x);
    const auto t3 = test::random_vector3(rng, 2.0);
    expect_same_as_two_products(translator(t3[0], t3[1], t3[2]), x);
  }
}

TEST(Sandwich, FusedEqualsTwoProductsOnEveryPrimitive) {
  std::mt19937 rng(16);
  check_all_versors<Point<double>>(rng);
  check_all_versors<DualPlane<double>>(rng);
  check_all_versors<PointPair<double>>(rng);
  check_all_versors<FlatPoint<double>>(rng);
  check_all_versors<Line<double>>(rng);
  check_all_versors<Circle<double>>(rng);
  check_all_versors<Plane<double>>(rng);
  check_all_versors<Sphere<double>>(rng);
  check_all_versors<Motor<double>>(rng);
  check_all_versors<Vector<double>>(rng);
  check_all_versors<Multivector<double, masks::pseudoscalar>>(rng);
}

TEST(Sandwich, MapEqualsApplyFusedBitForBit) {
  std::mt19937 rng(17);
  for (int t = 0; t < kSamples; ++t) {
    const Motor<double> M = test::random_motor(rng);
    const SandwichMap<double, masks::motor, masks::circle> map(M);
    const SandwichMap<double, masks::motor, masks::point> point_map(M);
    for (int r = 0; r < 4; ++r) {
      const auto C = test::random_multivector<Circle<double>>(rng);
      const Circle<double> a = map(C), b = apply_fused(M, C);
      for (int i = 0; i < Circle<double>::size; ++i) ASSERT_EQ(a[i], b[i]);
      const auto X = test::random_multivector<Point<double>>(rng);
      const Point<double> p = point_map(X), q = apply_fused(M, X);
      for (int i = 0; i < Point<double>::size; ++i) ASSERT_EQ(p[i], q[i]);
    }
  }
}

// apply() is the fused product for operands of at most 10 blades and the two products beyond
// them (here all 32 blades), so both forms stay exercised.
TEST(Sandwich, ApplyIsTheFusedProductUpToTenBladesAndTheTwoProductsBeyond) {
  std::mt19937 rng(23);
  using Full = Multivector<double, masks::all>;
  for (int t = 0; t < kSamples; ++t) {
    const Motor<double> M = test::random_motor(rng);
    const auto C = test::random_multivector<Circle<double>>(rng);
    const Circle<double> a = apply(M, C);
    const Circle<double> b = SandwichMap<double, masks::motor, masks::circle>(M)(C);
    for (int i = 0; i < Circle<double>::size; ++i) ASSERT_EQ(a[i], b[i]);
    const auto E = test::random_multivector<Full>(rng);
    const auto y = apply(M, E), reference = two_products(M, E);
    static_assert(std::is_same_v<decltype(y), decltype(reference)>);
    for (int i = 0; i < decltype(y)::size; ++i) ASSERT_EQ(y[i], reference[i]);
  }
}

TEST(Sandwich, ConstantEvaluated) {
  constexpr Motor<double> M{{0.0, 0.0, 0.0, 1.0, 0.5, 0.0, 0.0, 0.0}};  // π about z, then shift
  constexpr Point<double> X{{1.0, 0.0, 0.0, 1.0, 0.5}};
  constexpr Point<double> Y = apply_fused(M, X);
  static_assert(Y[3] == 1.0);  // e0 stays 1 for a unit motor
}

}  // namespace
}  // namespace conga
