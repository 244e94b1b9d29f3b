// Product matrices (conga/algebra/product_matrix.hpp): L·x and R·x against the typed products
// they stand for, over operand types the CDTS layer uses, and the reversion signs.
#include "conga/algebra/product_matrix.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <string>

#include "test_util.hpp"

namespace conga {
namespace {

template <class MV>
Eigen::Matrix<double, MV::size, 1> coefficients(const MV& x) {
  Eigen::Matrix<double, MV::size, 1> v;
  for (int i = 0; i < MV::size; ++i) v[i] = x.c[static_cast<std::size_t>(i)];
  return v;
}

template <ProductKind Kind, class A, class X>
void check_product_matrices(const A& a, const X& x, const std::string& what) {
  constexpr Mask left_out = product_mask_v<Kind, A::mask, X::mask>;
  constexpr Mask right_out = product_mask_v<Kind, X::mask, A::mask>;
  const auto L = left_product_matrix<Kind, X::mask>(a);
  const Multivector<double, left_out> ax = ProductExpr<Kind, A, X>{{}, a, x};
  EXPECT_LT((L * coefficients(x) - coefficients(ax)).cwiseAbs().maxCoeff(), 1e-14) << what;
  if constexpr (mask_size(right_out) > 0) {  // e.g. circle ⌋ point is identically zero
    const auto R = right_product_matrix<Kind, X::mask>(a);
    const Multivector<double, right_out> xa = ProductExpr<Kind, X, A>{{}, x, a};
    EXPECT_LT((R * coefficients(x) - coefficients(xa)).cwiseAbs().maxCoeff(), 1e-14) << what;
  }
}

TEST(ProductMatrices, EqualTheTypedProducts) {
  std::mt19937 rng(144);
  for (int trial = 0; trial < 50; ++trial) {
    const auto M = test::random_multivector<Motor<double>>(rng);
    const auto X = test::random_multivector<Point<double>>(rng);
    const auto P = test::random_multivector<PointPair<double>>(rng);
    const auto C = test::random_multivector<Circle<double>>(rng);
    const auto L = test::random_multivector<Line<double>>(rng);
    const auto S = test::random_multivector<Sphere<double>>(rng);
    check_product_matrices<ProductKind::geometric>(M, test::random_multivector<Motor<double>>(rng),
                                                   "motor motor");
    check_product_matrices<ProductKind::geometric>(M, X, "motor point");
    check_product_matrices<ProductKind::outer>(X, test::random_multivector<Point<double>>(rng),
                                               "point ^ point");
    check_product_matrices<ProductKind::outer>(C, P, "circle ^ pair");
    check_product_matrices<ProductKind::commutator>(C, P, "circle x pair");
    check_product_matrices<ProductKind::commutator>(S, P, "sphere x pair");
    check_product_matrices<ProductKind::commutator>(L, test::random_multivector<Line<double>>(rng),
                                                    "line x line");
    check_product_matrices<ProductKind::left_contraction>(X, C, "point | circle");
    check_product_matrices<ProductKind::scalar>(X, test::random_multivector<Point<double>>(rng),
                                                "point . point");
  }
}

TEST(ProductMatrices, ExplicitOutputBladesSelectRows) {
  // Asking for the grade-0 and grade-4 parts only of motor · motor gives those rows of the full
  // matrix, in the same order.
  std::mt19937 rng(7);
  const auto A = test::random_multivector<Motor<double>>(rng);
  const auto full = left_product_matrix<ProductKind::geometric, masks::motor>(A);
  constexpr Mask even_scalar_and_quadvector = grade_mask(0) | (grade_mask(4) & masks::motor);
  const auto part =
      left_product_matrix<ProductKind::geometric, masks::motor, even_scalar_and_quadvector>(A);
  ASSERT_EQ(part.rows(), 2);
  EXPECT_EQ(part.row(0), full.row(0));
  EXPECT_EQ(part.row(1), full.row(7));
}

TEST(ReverseSigns, AreThoseOfTheReverse) {
  std::mt19937 rng(3);
  const auto M = test::random_multivector<Motor<double>>(rng);
  const Motor<double> reversed = reverse(M);
  const Eigen::Matrix<double, 8, 1> signs = reverse_signs<double, masks::motor>();
  EXPECT_EQ(signs.cwiseProduct(coefficients(M)), coefficients(reversed));
}

}  // namespace
}  // namespace conga
