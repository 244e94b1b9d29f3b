// SpatialInertia: the 10-number rigid-body inertia and its operations, checked against a cloud of
// point masses (an independent definition: momentum = Σ m_k ṙ_k, angular momentum = Σ r_k × m_k
// ṙ_k).
#include "conga/dynamics/spatial_inertia.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "dynamics/test_util.hpp"

#ifdef CONGA_HAVE_CERES
#include <ceres/jet.h>
#endif

namespace {

using conga::dynamics::SpatialInertia;

struct PointMass {
  double m;
  Eigen::Vector3d r;
};

std::vector<PointMass> random_cloud(std::mt19937& rng, int n = 12) {
  std::uniform_real_distribution<double> u(-0.5, 0.5), um(0.1, 2.0);
  std::vector<PointMass> cloud;
  for (int i = 0; i < n; ++i)
    cloud.push_back(
        {um(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)) + Eigen::Vector3d(0.3, -0.1, 0.2)});
  return cloud;
}

SpatialInertia<double> inertia_of(const std::vector<PointMass>& cloud) {
  SpatialInertia<double> I;
  for (const auto& p : cloud) {
    I.mass += p.m;
    I.first_moment += p.m * p.r;
    I.rotational += p.m * (p.r.squaredNorm() * Eigen::Matrix3d::Identity() - p.r * p.r.transpose());
  }
  return I;
}

TEST(SpatialInertia, MomentumEqualsPointMassSum) {
  std::mt19937 rng(1);
  const auto cloud = random_cloud(rng);
  const auto I = inertia_of(cloud);
  const Eigen::Vector3d v(0.3, -1.2, 0.5), w(1.1, 0.4, -0.7);
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), L = Eigen::Vector3d::Zero();
  for (const auto& pm : cloud) {
    const Eigen::Vector3d rdot = v + w.cross(pm.r);
    p += pm.m * rdot;
    L += pm.r.cross(pm.m * rdot);
  }
  Eigen::Matrix<double, 6, 1> twist;
  twist << v, w;
  const auto momentum = I.momentum(twist);
  EXPECT_LT((momentum.head<3>() - p).norm(), 1e-13);
  EXPECT_LT((momentum.tail<3>() - L).norm(), 1e-13);
  EXPECT_LT((I.matrix() * twist - momentum).norm(), 1e-13);
  EXPECT_LT((I.matrix() - I.matrix().transpose()).norm(), 0.0 + 1e-16);
  // Kinetic energy ½ Vᵀ I V is positive.
  EXPECT_GT(twist.dot(momentum), 0.0);
}

TEST(SpatialInertia, FromComRoundTripsAndMatchesParallelAxisTheorem) {
  std::mt19937 rng(2);
  const auto cloud = random_cloud(rng);
  const auto I = inertia_of(cloud);
  const Eigen::Vector3d c = I.com();
  const Eigen::Matrix3d Ic = I.inertia_about_com();
  // I_c from the cloud directly about its centre of mass.
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  for (const auto& p : cloud) {
    const Eigen::Vector3d d = p.r - c;
    expected += p.m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  EXPECT_LT((Ic - expected).cwiseAbs().maxCoeff(), 1e-13);
  const auto J = SpatialInertia<double>::from_com(I.mass, c, Ic);
  EXPECT_NEAR(J.mass, I.mass, 1e-15);
  EXPECT_LT((J.first_moment - I.first_moment).norm(), 1e-14);
  EXPECT_LT((J.rotational - I.rotational).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_TRUE(J.is_physically_consistent());
}

TEST(SpatialInertia, TransformedEqualsTheMovedCloud) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const auto cloud = random_cloud(rng);
    const Eigen::Matrix3d R = conga::test::random_rotation(rng);
    const Eigen::Vector3d p(0.4, -0.9, 1.3);
    std::vector<PointMass> moved;
    for (const auto& pm : cloud) moved.push_back({pm.m, R * pm.r + p});
    const auto expected = inertia_of(moved);
    const auto got = inertia_of(cloud).transformed(R, p);
    EXPECT_NEAR(got.mass, expected.mass, 1e-14);
    EXPECT_LT((got.first_moment - expected.first_moment).norm(), 1e-13);
    EXPECT_LT((got.rotational - expected.rotational).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(SpatialInertia, SumIsTheUnionOfBodies) {
  std::mt19937 rng(4);
  auto a = random_cloud(rng, 5), b = random_cloud(rng, 7);
  const auto sum = inertia_of(a) + inertia_of(b);
  a.insert(a.end(), b.begin(), b.end());
  const auto both = inertia_of(a);
  EXPECT_NEAR(sum.mass, both.mass, 1e-14);
  EXPECT_LT((sum.first_moment - both.first_moment).norm(), 1e-14);
  EXPECT_LT((sum.rotational - both.rotational).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(SpatialInertia, InvalidDataThrowsNamingTheProblem) {
  const auto message = [](auto&& call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  const Eigen::Vector3d c(0, 0, 0.1);
  const Eigen::Matrix3d I = Eigen::Vector3d(0.1, 0.2, 0.25).asDiagonal();
  EXPECT_NE(message([&] { SpatialInertia<double>::from_com(-1.0, c, I); }).find("mass"),
            std::string::npos);
  EXPECT_NE(message([&] { SpatialInertia<double>::from_com(NAN, c, I); }).find("mass"),
            std::string::npos);
  Eigen::Matrix3d asym = I;
  asym(0, 1) = 0.05;
  EXPECT_NE(message([&] { SpatialInertia<double>::from_com(1.0, c, asym); }).find("not symmetric"),
            std::string::npos);
  EXPECT_NE(message([&] {
              SpatialInertia<double>::from_com(1.0, Eigen::Vector3d(INFINITY, 0, 0), I);
            }).find("not finite"),
            std::string::npos);
  SpatialInertia<double> ghost;
  ghost.first_moment = Eigen::Vector3d(1, 0, 0);
  EXPECT_NE(message([&] { ghost.validate("ghost"); }).find("ghost: a massless body"),
            std::string::npos);
  // A massless body has no centre of mass: a documented zero, not a NaN.
  EXPECT_EQ(SpatialInertia<double>{}.com(), Eigen::Vector3d::Zero());
}

TEST(SpatialInertia, PhysicalConsistencyDetectsTriangleInequalityViolations) {
  // Principal moments (1, 1, 3) violate I1 + I2 ≥ I3 although the tensor is positive definite.
  const auto bad = SpatialInertia<double>::from_com(1.0, Eigen::Vector3d::Zero(),
                                                    Eigen::Vector3d(1, 1, 3).asDiagonal());
  EXPECT_FALSE(bad.is_physically_consistent());
  // The same violation hidden behind a rotation.
  std::mt19937 rng(5);
  const Eigen::Matrix3d R = conga::test::random_rotation(rng);
  const Eigen::Matrix3d rotated = R * Eigen::Vector3d(1, 1, 3).asDiagonal() * R.transpose();
  EXPECT_FALSE(SpatialInertia<double>::from_com(1.0, Eigen::Vector3d::Zero(), rotated)
                   .is_physically_consistent());
  // On the boundary (a thin rod: 1 + 1 = 2) is still physical.
  EXPECT_TRUE(SpatialInertia<double>::from_com(1.0, Eigen::Vector3d::Zero(),
                                               Eigen::Vector3d(1, 1, 2).asDiagonal())
                  .is_physically_consistent());
}

}  // namespace

// Sophus-style explicit instantiation: every member compiles for each scalar.
template struct conga::dynamics::SpatialInertia<double>;
template struct conga::dynamics::SpatialInertia<float>;
#ifdef CONGA_HAVE_CERES
template struct conga::dynamics::SpatialInertia<ceres::Jet<double, 3>>;
#endif
