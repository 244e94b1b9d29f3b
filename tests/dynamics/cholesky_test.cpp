// The unblocked Cholesky factorisation used by forward dynamics.
#include "conga/dynamics/cholesky.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

namespace {

using conga::dynamics::cholesky_factor;
using conga::dynamics::cholesky_solve_in_place;

template <int N>
Eigen::Matrix<double, N, N> random_spd(std::mt19937& rng, int n, double conditioning) {
  std::normal_distribution<double> g(0, 1);
  Eigen::Matrix<double, N, N> A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = g(rng);
  Eigen::Matrix<double, N, N> M = A * A.transpose();
  M.diagonal().array() += conditioning;
  return M;
}

TEST(Cholesky, FactorAndSolveMatchEigenLlt) {
  std::mt19937 rng(91);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Matrix<double, 7, 7> M = random_spd<7>(rng, 7, 1e-3);
    Eigen::Matrix<double, 7, 7> L = Eigen::Matrix<double, 7, 7>::Zero();
    Eigen::Matrix<double, 7, 1> inv_diag;
    ASSERT_TRUE(cholesky_factor(M, L, inv_diag));
    const Eigen::Matrix<double, 7, 7> Lower = L.triangularView<Eigen::Lower>();
    EXPECT_LT((Lower * Lower.transpose() - M).cwiseAbs().maxCoeff(),
              1e-12 * (1 + M.cwiseAbs().maxCoeff()));
    Eigen::Matrix<double, 7, 1> b;
    for (int i = 0; i < 7; ++i) b[i] = std::normal_distribution<double>(0, 1)(rng);
    Eigen::Matrix<double, 7, 1> x = b;
    cholesky_solve_in_place(L, inv_diag, x);
    const Eigen::Matrix<double, 7, 1> reference = M.llt().solve(b);
    EXPECT_LT((x - reference).cwiseAbs().maxCoeff(), 1e-9 * (1 + reference.cwiseAbs().maxCoeff()));
    EXPECT_LT((M * x - b).cwiseAbs().maxCoeff(), 1e-10);
  }
}

TEST(Cholesky, RunTimeSized) {
  std::mt19937 rng(92);
  const Eigen::MatrixXd M = random_spd<Eigen::Dynamic>(rng, 11, 0.1);
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(11, 11);
  Eigen::VectorXd inv_diag(11), x = Eigen::VectorXd::LinSpaced(11, -1, 1);
  const Eigen::VectorXd b = x;
  ASSERT_TRUE(cholesky_factor(M, L, inv_diag));
  cholesky_solve_in_place(L, inv_diag, x);
  EXPECT_LT((M * x - b).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Cholesky, RejectsIndefiniteSingularAndNonFinite) {
  Eigen::Matrix3d L, M;
  Eigen::Vector3d d;
  M << 1, 2, 0, 2, 1, 0, 0, 0, 1;  // eigenvalues −1, 1, 3
  EXPECT_FALSE(cholesky_factor(M, L, d));
  M = Eigen::Vector3d(1, 0, 1).asDiagonal();
  EXPECT_FALSE(cholesky_factor(M, L, d));
  M = Eigen::Matrix3d::Identity();
  M(2, 2) = NAN;
  EXPECT_FALSE(cholesky_factor(M, L, d));
  M(2, 2) = INFINITY;
  EXPECT_FALSE(cholesky_factor(M, L, d));
}

// Issue 15: the dynamics now use the library's one (right-looking) Cholesky. It performs the
// operations of the left-looking form the dynamics had, in the same order, so the mass-matrix
// factor and the solves keep their bits: checked here against that form, written out.
TEST(Cholesky, SameBitsAsTheLeftLookingForm) {
  std::mt19937 rng(93);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix<double, 7, 7> M = random_spd<7>(rng, 7, 1e-3);
    Eigen::Matrix<double, 7, 7> L_ref = Eigen::Matrix<double, 7, 7>::Zero();
    Eigen::Matrix<double, 7, 1> inv_ref;
    for (int j = 0; j < 7; ++j) {
      double d = M(j, j);
      for (int k = 0; k < j; ++k) d -= L_ref(j, k) * L_ref(j, k);
      const double ljj = std::sqrt(d);
      inv_ref[j] = 1.0 / ljj;
      L_ref(j, j) = ljj;
      for (int i = j + 1; i < 7; ++i) {
        double s = M(i, j);
        for (int k = 0; k < j; ++k) s -= L_ref(i, k) * L_ref(j, k);
        L_ref(i, j) = s * inv_ref[j];
      }
    }
    Eigen::Matrix<double, 7, 1> b;
    for (int i = 0; i < 7; ++i) b[i] = std::normal_distribution<double>(0, 1)(rng);
    Eigen::Matrix<double, 7, 1> x_ref = b;
    for (int i = 0; i < 7; ++i) {
      double s = x_ref[i];
      for (int k = 0; k < i; ++k) s -= L_ref(i, k) * x_ref[k];
      x_ref[i] = s * inv_ref[i];
    }
    for (int i = 6; i >= 0; --i) {
      double s = x_ref[i];
      for (int k = i + 1; k < 7; ++k) s -= L_ref(k, i) * x_ref[k];
      x_ref[i] = s * inv_ref[i];
    }
    Eigen::Matrix<double, 7, 7> L = Eigen::Matrix<double, 7, 7>::Zero();
    Eigen::Matrix<double, 7, 1> inv_diag, x = b;
    ASSERT_TRUE(cholesky_factor(M, L, inv_diag));
    cholesky_solve_in_place(L, inv_diag, x);
    const Eigen::Matrix<double, 7, 7> L_lower = L.triangularView<Eigen::Lower>();
    EXPECT_EQ(L_lower, L_ref);
    EXPECT_EQ(inv_diag, inv_ref);
    EXPECT_EQ(x, x_ref);
  }
}

}  // namespace
