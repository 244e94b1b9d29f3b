// conga/optim/box_qp.hpp: projected Newton against an exhaustive active-set solve.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <random>

#include "conga/optim/box_qp.hpp"
#include "optim/exhaustive_box_qp.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

TEST(BoxQp, MatchesExhaustiveActiveSetOnRandomProblems) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  int with_active = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 6;
    MatrixXd M(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) M(i, j) = normal(rng);
    const MatrixXd H = M * M.transpose() + 0.1 * MatrixXd::Identity(n, n);
    VectorXd g(n), lo(n), hi(n);
    for (int i = 0; i < n; ++i) {
      g[i] = 3.0 * normal(rng);
      lo[i] = -std::abs(normal(rng));
      hi[i] = std::abs(normal(rng));
    }
    if (trial % 5 == 0) hi[0] = std::numeric_limits<double>::infinity();
    conga::optim::BoxQp<> qp(n);
    VectorXd x = VectorXd::Zero(n);
    ASSERT_TRUE(qp.solve(H, g, lo, hi, x, 100, 1e-13));
    const VectorXd reference = conga::test::exhaustive_box_qp(H, g, lo, hi);
    ASSERT_TRUE(reference.allFinite()) << "trial " << trial;
    EXPECT_LT((x - reference).cwiseAbs().maxCoeff(), 1e-10) << "trial " << trial;
    if (qp.clamped_count() > 0) ++with_active;
  }
  EXPECT_GT(with_active, 100);  // the set really exercises the limits
}

TEST(BoxQp, GainsAreZeroOnClampedRowsAndNewtonOnFreeRows) {
  Eigen::Matrix3d H;
  H << 4, 1, 0, 1, 3, 1, 0, 1, 2;
  const Eigen::Vector3d g(-10.0, 1.0, 0.5), lo(-1, -1, -1), hi(1, 1, 1);
  conga::optim::BoxQp<3> qp;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  ASSERT_TRUE(qp.solve(H, g, lo, hi, x, 100, 1e-14));
  EXPECT_DOUBLE_EQ(x[0], 1.0);  // pushed against its upper limit
  ASSERT_EQ(qp.clamped_count(), 1);
  Eigen::Matrix<double, 3, 2> B;
  B << 1, 2, 3, 4, 5, 6;
  Eigen::Matrix<double, 3, 2> K;
  qp.gains(B, K);
  EXPECT_EQ(K.row(0).norm(), 0.0);
  const Eigen::Matrix2d Hff = H.bottomRightCorner<2, 2>();
  const Eigen::Matrix<double, 2, 2> expected = -Hff.llt().solve(B.bottomRows<2>());
  EXPECT_LT((K.bottomRows<2>() - expected).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(BoxQp, RefusesAnIndefiniteMatrix) {
  Eigen::Matrix2d H;
  H << 1, 2, 2, 1;  // eigenvalues 3 and −1
  const Eigen::Vector2d g(1, 1);
  conga::optim::BoxQp<2> qp;
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  EXPECT_FALSE(qp.solve_unconstrained(H, g, x));
}

}  // namespace
