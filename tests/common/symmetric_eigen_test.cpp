// Cyclic Jacobi for small symmetric matrices (conga/common/detail/symmetric_eigen.hpp), the
// solver's negative-curvature probe: eigenvalues against Eigen's SelfAdjointEigenSolver, the
// eigenvectors orthonormal and A V = V Λ to rounding, on random, indefinite, repeated-eigenvalue,
// diagonal and badly scaled matrices of sizes 1 to 16; fixed and run-time sizes; non-finite input.
#include "conga/common/detail/symmetric_eigen.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace conga {
namespace {

using Eigen::MatrixXd;

/// Checks one decomposition of A against Eigen's: sorted eigenvalues, orthonormal V, A V = V Λ.
void expect_decomposes(const MatrixXd& A, const char* what) {
  MatrixXd D = A, V;
  ASSERT_TRUE(detail::symmetric_eigen_in_place(D, V)) << what;
  const Eigen::Index n = A.rows();
  const double scale = std::max(A.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
  const double tolerance = 64.0 * std::numeric_limits<double>::epsilon() * n * scale;
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      if (i != j) {
        EXPECT_LE(std::abs(D(i, j)), tolerance) << what;
      }
    }
  }
  Eigen::VectorXd values = D.diagonal();
  std::sort(values.data(), values.data() + n);
  const Eigen::SelfAdjointEigenSolver<MatrixXd> reference(A);
  EXPECT_LE((values - reference.eigenvalues()).cwiseAbs().maxCoeff(), tolerance) << what;
  EXPECT_LE((V.transpose() * V - MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff(),
            64.0 * std::numeric_limits<double>::epsilon() * n)
      << what;
  EXPECT_LE((A * V - V * D.diagonal().asDiagonal()).cwiseAbs().maxCoeff(), tolerance) << what;
}

TEST(SymmetricEigen, RandomIndefiniteMatricesMatchEigen) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  for (int n = 1; n <= 16; ++n) {
    for (int trial = 0; trial < 10; ++trial) {
      const MatrixXd B = MatrixXd::NullaryExpr(n, n, [&] { return g(rng); });
      expect_decomposes(B + B.transpose(), "random");
    }
  }
}

TEST(SymmetricEigen, RepeatedDiagonalAndBadlyScaledMatrices) {
  std::mt19937 rng(6);
  std::normal_distribution<double> g;
  const int n = 14;
  // Q diag(−3, −3, 1, ..., 1, 5) Qᵀ: repeated eigenvalues, with a random orthogonal Q.
  const MatrixXd B = MatrixXd::NullaryExpr(n, n, [&] { return g(rng); });
  const Eigen::HouseholderQR<MatrixXd> qr(B);
  const MatrixXd Q = qr.householderQ();
  Eigen::VectorXd lambda = Eigen::VectorXd::Ones(n);
  lambda[0] = lambda[1] = -3.0;
  lambda[n - 1] = 5.0;
  expect_decomposes(Q * lambda.asDiagonal() * Q.transpose(), "repeated");
  expect_decomposes(lambda.asDiagonal().toDenseMatrix(), "diagonal");
  expect_decomposes(MatrixXd::Zero(n, n), "zero");
  const MatrixXd C = MatrixXd::NullaryExpr(n, n, [&] { return g(rng); });
  expect_decomposes(1e-200 * (C + C.transpose()), "tiny");
  expect_decomposes(1e200 * (C + C.transpose()), "huge");
}

TEST(SymmetricEigen, FixedSizeGivesTheSameBitsAsRunTimeSize) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  const Eigen::Matrix<double, 14, 14> B =
      Eigen::Matrix<double, 14, 14>::NullaryExpr([&] { return g(rng); });
  Eigen::Matrix<double, 14, 14> D = B + B.transpose(), V;
  MatrixXd D_dynamic = D, V_dynamic;
  ASSERT_TRUE(detail::symmetric_eigen_in_place(D, V));
  ASSERT_TRUE(detail::symmetric_eigen_in_place(D_dynamic, V_dynamic));
  EXPECT_EQ((D - D_dynamic).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((V - V_dynamic).cwiseAbs().maxCoeff(), 0.0);
}

TEST(SymmetricEigen, NonFiniteInputIsRefused) {
  MatrixXd A = MatrixXd::Identity(3, 3), V;
  A(0, 1) = A(1, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(detail::symmetric_eigen_in_place(A, V));
  A = MatrixXd::Identity(3, 3);
  A(2, 2) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(detail::symmetric_eigen_in_place(A, V));
}

}  // namespace
}  // namespace conga
