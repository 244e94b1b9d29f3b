// conga/common/detail/cholesky.hpp (the solver's systems): the in-place factor equals Eigen's LLT
// factor, solves to rounding, and refuses matrices that are not positive definite.
#include "conga/common/detail/cholesky.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <limits>
#include <random>

namespace conga::detail {
namespace {

template <class Matrix>
Matrix random_spd(Eigen::Index n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  const Matrix B = Matrix::NullaryExpr(n, n, [&] { return g(rng); });
  return B * B.transpose() + 1e-3 * Matrix::Identity(n, n);
}

TEST(Cholesky, MatchesEigenAndSolvesDynamicSizes) {
  std::mt19937 rng(9);
  std::normal_distribution<double> g;
  for (int n = 1; n <= 20; ++n) {
    const Eigen::MatrixXd S = random_spd<Eigen::MatrixXd>(n, rng);
    Eigen::MatrixXd F = S;
    ASSERT_TRUE(cholesky_in_place(F)) << n;
    const Eigen::MatrixXd L = F.triangularView<Eigen::Lower>();
    const Eigen::MatrixXd reference = S.llt().matrixL();
    EXPECT_LE((L - reference).norm(), 1e-12 * reference.norm()) << n;
    EXPECT_EQ(F.triangularView<Eigen::StrictlyUpper>().toDenseMatrix(),
              S.triangularView<Eigen::StrictlyUpper>().toDenseMatrix());  // upper untouched
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n, [&] { return g(rng); });
    Eigen::VectorXd x = b;
    cholesky_solve_in_place(F, x);
    EXPECT_LE((S * x - b).norm(), 1e-10 * (1.0 + S.norm() * x.norm())) << n;
  }
}

TEST(Cholesky, FixedSize14) {
  std::mt19937 rng(10);
  using M = Eigen::Matrix<double, 14, 14>;
  using V = Eigen::Matrix<double, 14, 1>;
  for (int trial = 0; trial < 50; ++trial) {
    const M S = random_spd<M>(14, rng);
    M F = S;
    ASSERT_TRUE(cholesky_in_place(F));
    const V b = V::Ones();
    V x = b;
    cholesky_solve_in_place(F, x);
    EXPECT_LE((x - S.llt().solve(b)).norm(), 1e-9 * (1.0 + x.norm()));
  }
}

TEST(Cholesky, RefusesIndefiniteAndNonFinite) {
  Eigen::Matrix2d indefinite;
  indefinite << 1, 2, 2, 1;
  EXPECT_FALSE(cholesky_in_place(indefinite));
  Eigen::Matrix2d singular = Eigen::Matrix2d::Ones();
  EXPECT_FALSE(cholesky_in_place(singular));
  Eigen::Matrix2d with_nan = Eigen::Matrix2d::Identity();
  with_nan(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(cholesky_in_place(with_nan));
  Eigen::Matrix2d with_inf = Eigen::Matrix2d::Identity();
  with_inf(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(cholesky_in_place(with_inf));
}

}  // namespace
}  // namespace conga::detail
