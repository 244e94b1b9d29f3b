// The column-by-column product rules: sandwich Jacobians of every primitive type under motors and
// translators against finite differences along random curves, and the product/outer/commutator
// column helpers against the products they stand for, and the sandwich matrix against the
// sandwich differential. (The product matrices themselves: tests/algebra/product_matrix_test.cpp.)
#include "conga/cdts/jacobian_products.hpp"

#include <gtest/gtest.h>

#include "test_util.hpp"

namespace conga {
namespace {

// A 3-parameter curve of unit motors M(s) = M0 exp(s·B) through M0, with its 8 × 3 Jacobian
// written by the product rule through the algebra's exp Jacobian.
struct MotorCurve {
  Motor<double> M0;
  std::array<MotorBivector<double>, 3> B;
  Motor<double> at(const Eigen::VectorXd& s) const {
    MotorBivector<double> b;
    for (int k = 0; k < 6; ++k) b[k] = s[0] * B[0][k] + s[1] * B[1][k] + s[2] * B[2][k];
    return M0 * exp(b);
  }
  Eigen::Matrix<double, 8, 3> jacobian() const {
    Eigen::Matrix<double, 8, 3> J;
    for (int j = 0; j < 3; ++j)
      J.col(j) = test::coefficients(Motor<double>(M0 * B[static_cast<std::size_t>(j)]));
    return J;
  }
};

MotorCurve random_curve(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  MotorCurve c{test::random_unit_motor(rng, 1.0), {}};
  for (auto& b : c.B)
    for (auto& x : b.c) x = n(rng);
  return c;
}

template <Mask MX>
void check_sandwich(const MotorCurve& curve,
                    const Multivector<double, MX>& X,
                    const std::string& what) {
  constexpr Mask out = sandwich_mask_v<masks::motor, MX>;
  Eigen::Matrix<double, mask_size(out), 3> J;
  const auto Y = cdts::sandwich_jacobian(curve.M0, curve.jacobian(), X, J);
  const auto Y_direct = apply(curve.M0, X);
  for (int k = 0; k < mask_size(out); ++k) EXPECT_EQ(Y[k], Y_direct[k]);
  const auto f = [&](const Eigen::VectorXd& s) {
    return test::coefficients(apply(curve.at(s), X));
  };
  EXPECT_TRUE(
      test::jacobian_near(J, test::central_difference(f, Eigen::VectorXd::Zero(3)), 1e-7, what));
}

TEST(SandwichJacobian, EveryPrimitiveTypeUnderMotors) {
  std::mt19937 rng(141);
  for (int trial = 0; trial < 200; ++trial) {
    const MotorCurve curve = random_curve(rng);
    const Point<double> a = point(0.1, 0.2, 0.3), b = point(-0.4, 0.5, 0.1),
                        c = point(0.3, -0.2, 0.6), d = point(0.0, 0.1, -0.5);
    check_sandwich(curve, origin<double>(), "e0");
    check_sandwich(curve, a, "point");
    check_sandwich(curve, PointPair<double>(a ^ b), "point pair");
    check_sandwich(curve, line(a, b), "line");
    check_sandwich(curve, circle(a, b, c), "circle");
    check_sandwich(curve, plane(a, b, c), "plane");
    check_sandwich(curve, sphere(a, b, c, d), "sphere");
  }
}

TEST(SandwichJacobian, TranslatorsAndTheirFourCoefficientJacobian) {
  std::mt19937 rng(142);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d t0(n(rng), n(rng), n(rng));
    const Eigen::Matrix3d A = Eigen::Matrix3d::Random();  // t(s) = t0 + A s
    const auto translator_at = [&](const Eigen::VectorXd& s) {
      const Eigen::Vector3d t = t0 + A * s;
      return translator(t[0], t[1], t[2]);
    };
    Eigen::Matrix<double, 4, 3> J_t = Eigen::Matrix<double, 4, 3>::Zero();
    J_t.bottomRows<3>() = -0.5 * A;
    const Line<double> L = line(point(0.1, 0.2, 0.3), point(0.4, -0.1, 0.2));
    Eigen::Matrix<double, 6, 3> J;
    (void)cdts::sandwich_jacobian(translator_at(Eigen::VectorXd::Zero(3)), J_t, L, J);
    const auto f = [&](const Eigen::VectorXd& s) {
      return test::coefficients(apply(translator_at(s), L));
    };
    EXPECT_TRUE(test::jacobian_near(J, test::central_difference(f, Eigen::VectorXd::Zero(3)), 1e-7,
                                    "translator line"));
  }
}

TEST(ColumnProducts, EqualTheProductsColumnByColumn) {
  std::mt19937 rng(143);
  const Motor<double> A = test::random_unit_motor(rng);
  Eigen::Matrix<double, 8, 5> J = Eigen::Matrix<double, 8, 5>::Random();
  Eigen::Matrix<double, 8, 5> left, right;
  cdts::left_product_columns<masks::motor>(A, J, left);
  cdts::right_product_columns<masks::motor>(J, A, right);
  const Point<double> X = point(0.3, -0.1, 0.7);
  Eigen::Matrix<double, 5, 5> J_points = Eigen::Matrix<double, 5, 5>::Random();
  Eigen::Matrix<double, 10, 5> wedge_left, wedge_right;
  cdts::outer_left_columns<masks::point>(J_points, X, wedge_left);
  cdts::outer_right_columns<masks::point>(X, J_points, wedge_right);
  const Circle<double> C = circle(point(0.0, 0.0, 1.0), point(1.0, 0.0, 0.0), X);
  Eigen::Matrix<double, 10, 5> J_pairs = Eigen::Matrix<double, 10, 5>::Random();
  Eigen::Matrix<double, 10, 5> comm;
  cdts::commutator_columns<masks::point_pair>(C, J_pairs, comm);
  for (int j = 0; j < 5; ++j) {
    const auto m = from_eigen<Motor<double>>(J.col(j));
    const auto p = from_eigen<Point<double>>(J_points.col(j));
    const auto pp = from_eigen<PointPair<double>>(J_pairs.col(j));
    EXPECT_EQ(left.col(j), test::coefficients(Motor<double>(A * m)));
    EXPECT_EQ(right.col(j), test::coefficients(Motor<double>(m * A)));
    EXPECT_EQ(wedge_left.col(j), test::coefficients(PointPair<double>(p ^ X)));
    EXPECT_EQ(wedge_right.col(j), test::coefficients(PointPair<double>(X ^ p)));
    EXPECT_EQ(comm.col(j), test::coefficients(Circle<double>(commutator(C, pp))));
  }
  // Blocks as outputs: arm 2's columns of a wider matrix.
  Eigen::Matrix<double, 8, 9> wide = Eigen::Matrix<double, 8, 9>::Zero();
  cdts::left_product_columns<masks::motor>(A, J, wide.rightCols<5>());
  EXPECT_EQ(wide.rightCols<5>(), left);
  EXPECT_EQ(wide.leftCols<4>().norm(), 0.0);
}

TEST(SandwichMatrix, IsTheSandwichDifferential) {
  std::mt19937 rng(144);
  std::normal_distribution<double> n(0.0, 1.0);
  const auto random = [&](auto mv) {
    for (auto& c : mv.c) c = n(rng);
    return mv;
  };
  for (int trial = 0; trial < 50; ++trial) {
    const auto C = random(Circle<double>{});
    const Motor<double> V = test::random_unit_motor(rng);
    const auto S = cdts::sandwich_matrix(V, C);
    const cdts::SandwichDifferential<double, masks::motor, masks::circle> d(V, C);
    const auto dV = random(Motor<double>{});
    EXPECT_LT((S * test::coefficients(dV) - test::coefficients(d(dV))).cwiseAbs().maxCoeff(),
              1e-13);
  }
}

}  // namespace
}  // namespace conga
