// Mass matrix by the composite rigid body algorithm.
#include "conga/dynamics/crba.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "conga/dynamics/energy.hpp"
#include "conga/dynamics/rnea.hpp"
#include "dynamics/reference_fixture.hpp"
#include "dynamics/test_util.hpp"

#ifdef CONGA_HAVE_CERES
#include <ceres/jet.h>
#endif

namespace {

using conga::dynamics::Data;
using conga::test::Mat7;
using conga::test::PandaVariant;
using conga::test::Vec7;

class CrbaOracle : public ::testing::TestWithParam<PandaVariant> {};

TEST_P(CrbaOracle, MassMatrixMatchesPinocchio) {
  const auto& ref = conga::test::pinocchio_reference();
  const auto model = conga::test::panda_dynamics_model<double>(GetParam());
  Data<double, 7> data(model);
  double worst = 0;
  for (const auto& name : conga::test::reference_configs()) {
    SCOPED_TRACE(name);
    const auto& c = ref["variants"][conga::test::variant_key(GetParam())]["configs"][name];
    const Mat7 M = mass_matrix(model, data, conga::test::ref_vector(c["q"]));
    const Mat7 M_ref = conga::test::ref_matrix(c["mass_matrix"]);
    const double err = (M - M_ref).cwiseAbs().maxCoeff();
    EXPECT_LT(err, 1e-9);
    worst = std::max(worst, err);
  }
  std::cout << "[ crba vs pinocchio " << conga::test::variant_key(GetParam())
            << " ] worst |Δ| = " << worst << " kg·m²\n";
}

INSTANTIATE_TEST_SUITE_P(Panda,
                         CrbaOracle,
                         ::testing::Values(PandaVariant::arm_hand, PandaVariant::arm_only),
                         [](const auto& info) {
                           return std::string(conga::test::variant_key(info.param));
                         });

TEST(Crba, SymmetricPositiveDefiniteAtRandomConfigurations) {
  std::mt19937 rng(21);
  const auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  double min_eig = 1e300;
  for (int trial = 0; trial < 500; ++trial) {
    const Mat7 M = mass_matrix(model, data, conga::test::random_panda_q(rng));
    EXPECT_EQ((M - M.transpose()).cwiseAbs().maxCoeff(), 0.0);  // filled symmetrically
    const Eigen::SelfAdjointEigenSolver<Mat7> eig(M);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
    min_eig = std::min(min_eig, eig.eigenvalues().minCoeff());
  }
  std::cout << "[ crba ] smallest eigenvalue over 500 configurations: " << min_eig << "\n";
}

// rnea is affine in q̈ with slope M: rnea(q, q̇, q̈) − rnea(q, q̇, 0) = M q̈.
TEST(Crba, RneaDifferenceIsMassMatrixTimesAcceleration) {
  std::mt19937 rng(22);
  auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  for (int trial = 0; trial < 300; ++trial) {
    model.set_base(conga::test::random_rotation(rng), Eigen::Vector3d::Zero());
    const Vec7 q = conga::test::random_panda_q(rng);
    const Vec7 v = conga::test::random_vector(rng, 2.0);
    const Vec7 a = conga::test::random_vector(rng, 10.0);
    const Vec7 full = rnea(model, data, q, v, a);
    const Vec7 bias = rnea(model, data, q, v, Vec7::Zero());
    const Mat7 M = mass_matrix(model, data, q);
    EXPECT_LT((full - bias - M * a).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// ½ q̇ᵀ M q̇ equals the bodies' kinetic energy summed one by one.
TEST(Crba, QuadraticFormIsKineticEnergy) {
  std::mt19937 rng(23);
  const auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec7 q = conga::test::random_panda_q(rng);
    const Vec7 v = conga::test::random_vector(rng, 2.0);
    const Mat7 M = mass_matrix(model, data, q);
    EXPECT_NEAR(0.5 * v.dot(M * v), kinetic_energy(model, data, q, v), 1e-12);
  }
}

TEST(Crba, IndependentOfBasePoseAndGravity) {
  std::mt19937 rng(24);
  auto model = conga::test::panda_dynamics_model<double>();
  const auto upright = model;
  Data<double, 7> data(model), data_up(upright);
  model.set_base(conga::test::random_rotation(rng), Eigen::Vector3d(1, 2, 3));
  model.set_gravity(Eigen::Vector3d(1, -2, 3));
  const Vec7 q = conga::test::random_panda_q(rng);
  EXPECT_EQ((mass_matrix(model, data, q) - mass_matrix(upright, data_up, q)).cwiseAbs().maxCoeff(),
            0.0);
}

TEST(Crba, RunTimeSizedModelAgrees) {
  const auto fixed = conga::test::panda_dynamics_model<double>();
  std::vector<conga::dynamics::Body<double>> bodies(fixed.bodies().begin(), fixed.bodies().end());
  const conga::dynamics::Model<double> dynamic(bodies);
  Data<double, 7> df(fixed);
  Data<double> dd(dynamic);
  std::mt19937 rng(25);
  const Vec7 q = conga::test::random_panda_q(rng);
  const Eigen::VectorXd qx = q;
  EXPECT_LT((mass_matrix(fixed, df, q) - mass_matrix(dynamic, dd, qx)).cwiseAbs().maxCoeff(),
            1e-15);
}

TEST(Crba, FloatAgreesWithDouble) {
  const auto model = conga::test::panda_dynamics_model<double>();
  const auto model_f = model.cast<float>();
  Data<double, 7> data(model);
  Data<float, 7> data_f(model_f);
  std::mt19937 rng(26);
  double worst = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const Vec7 q = conga::test::random_panda_q(rng);
    const Mat7 M = mass_matrix(model, data, q);
    const Eigen::Matrix<float, 7, 7> M_f = mass_matrix(model_f, data_f, q.cast<float>());
    worst = std::max(worst, conga::test::mixed_error(M_f.cast<double>(), M));
  }
  EXPECT_LT(worst, 2e-6);
  std::cout << "[ float vs double crba ] worst mixed error " << worst << "\n";
}

#ifdef CONGA_HAVE_CERES
TEST(Crba, JetDerivativesMatchFiniteDifferences) {
  using Jet = ceres::Jet<double, 7>;
  const auto model = conga::test::panda_dynamics_model<double>();
  const auto model_j = model.cast<Jet>();
  Data<double, 7> data(model);
  Data<Jet, 7> data_j(model_j);
  std::mt19937 rng(27);
  for (int trial = 0; trial < 5; ++trial) {
    const Vec7 q = conga::test::random_panda_q(rng);
    Eigen::Matrix<Jet, 7, 1> qj;
    for (int i = 0; i < 7; ++i) qj[i] = Jet(q[i], i);
    const Eigen::Matrix<Jet, 7, 7> Mj = mass_matrix(model_j, data_j, qj);
    const Mat7 M = mass_matrix(model, data, q);
    for (int k = 0; k < 7; ++k) {
      Vec7 qp = q, qm = q;
      qp[k] += 1e-6;
      qm[k] -= 1e-6;
      const Mat7 Mp = mass_matrix(model, data, qp);
      const Mat7 Mm = mass_matrix(model, data, qm);
      const Mat7 dM = (Mp - Mm) / 2e-6;
      for (int r = 0; r < 7; ++r)
        for (int c = 0; c < 7; ++c) {
          EXPECT_NEAR(Mj(r, c).a, M(r, c), 1e-13);
          EXPECT_NEAR(Mj(r, c).v[k], dM(r, c), 1e-7);
        }
    }
  }
}
#endif

}  // namespace

namespace {
// Issue 15: conversion to the fixed-size joint vector happened before the size check.
TEST(Crba, FixedSizeModelRejectsAWronglySizedRunTimeVector) {
  const auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  EXPECT_THROW(mass_matrix(model, data, Eigen::VectorXd::Zero(5)), std::invalid_argument);
}
}  // namespace
