// Forward dynamics by the articulated-body algorithm.
#include "conga/dynamics/aba.hpp"

#include <gtest/gtest.h>

#include "conga/dynamics/forward_dynamics.hpp"
#include "conga/dynamics/rnea.hpp"
#include "dynamics/reference_fixture.hpp"
#include "dynamics/test_util.hpp"

#ifdef CONGA_HAVE_CERES
#include <ceres/jet.h>
#endif

namespace {

using conga::dynamics::Data;
using conga::dynamics::ExternalWrench;
using conga::dynamics::WrenchFrame;
using conga::test::PandaVariant;
using conga::test::Vec7;

class AbaOracle : public ::testing::TestWithParam<PandaVariant> {};

TEST_P(AbaOracle, MatchesPinocchio) {
  const double worst = conga::test::worst_error_against_pinocchio_aba(
      GetParam(), 1e-9,
      [](const auto& model, auto& data, const Vec7& q, const Vec7& v, const Vec7& tau) -> Vec7 {
        return aba(model, data, q, v, tau);
      });
  std::cout << "[ aba vs pinocchio " << conga::test::variant_key(GetParam())
            << " ] worst |Δ| = " << worst << " rad/s²\n";
}

INSTANTIATE_TEST_SUITE_P(Panda,
                         AbaOracle,
                         ::testing::Values(PandaVariant::arm_hand, PandaVariant::arm_only),
                         [](const auto& info) {
                           return std::string(conga::test::variant_key(info.param));
                         });

TEST(Aba, InvertsRneaIncludingTiltedBaseAndExternalWrench) {
  std::mt19937 rng(31);
  auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  for (int trial = 0; trial < 300; ++trial) {
    model.set_base(conga::test::random_rotation(rng), Eigen::Vector3d::Zero());
    const Vec7 q = conga::test::random_panda_q(rng);
    const Vec7 v = conga::test::random_vector(rng, 2.0);
    const Vec7 a = conga::test::random_vector(rng, 10.0);
    Eigen::Matrix<double, 6, 1> w;
    for (int i = 0; i < 6; ++i) w[i] = std::uniform_real_distribution<double>(-20, 20)(rng);
    const ExternalWrench<double> ext{w, trial % 2 ? WrenchFrame::body : WrenchFrame::world_aligned};
    const Vec7 tau = rnea(model, data, q, v, a, &ext);
    const Vec7 ddq = aba(model, data, q, v, tau, &ext);
    EXPECT_LT((ddq - a).cwiseAbs().maxCoeff(), 1e-10);
  }
}

TEST(Aba, AgreesWithCrbaCholeskyRoute) {
  std::mt19937 rng(32);
  const auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> d1(model), d2(model);
  double worst = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec7 q = conga::test::random_panda_q(rng);
    const Vec7 v = conga::test::random_vector(rng, 2.0);
    const Vec7 tau = conga::test::random_vector(rng, 20.0);
    const Vec7 ddq_aba = aba(model, d1, q, v, tau);
    const Vec7 ddq_crba = forward_dynamics_crba(model, d2, q, v, tau);
    // Random torques of 20 N·m on the light wrist give q̈ of order 10³–10⁴ rad/s², so the two
    // routes' rounding differs by ~1e-10 absolute. Relative to |q̈| the bound is the solve's
    // κ(M)·ε ≈ 700 · 2.2e-16 ≈ 1.5e-13 (κ from the eigenvalue range seen in crba_test).
    const double scale = 1.0 + ddq_crba.cwiseAbs().maxCoeff();
    worst = std::max(worst, (ddq_aba - ddq_crba).cwiseAbs().maxCoeff() / scale);
  }
  EXPECT_LT(worst, 5e-13);
  std::cout << "[ aba vs crba+cholesky ] worst |Δq̈| / (1 + |q̈|∞) = " << worst << "\n";
}

TEST(Aba, RunTimeSizedModelAgreesAndFloatIsClose) {
  const auto fixed = conga::test::panda_dynamics_model<double>();
  std::vector<conga::dynamics::Body<double>> bodies(fixed.bodies().begin(), fixed.bodies().end());
  const conga::dynamics::Model<double> dynamic(bodies);
  const auto fixed_f = fixed.cast<float>();
  Data<double, 7> df(fixed);
  Data<double> dd(dynamic);
  Data<float, 7> dfl(fixed_f);
  std::mt19937 rng(33);
  double worst_float = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Vec7 q = conga::test::random_panda_q(rng);
    const Vec7 v = conga::test::random_vector(rng, 2.0);
    const Vec7 tau = conga::test::random_vector(rng, 20.0);
    const Eigen::VectorXd qx = q, vx = v, tx = tau;
    const Vec7 ddq = aba(fixed, df, q, v, tau);
    EXPECT_LT((ddq - aba(dynamic, dd, qx, vx, tx)).cwiseAbs().maxCoeff(), 1e-13);
    const Eigen::Matrix<float, 7, 1> ddq_f =
        aba(fixed_f, dfl, q.cast<float>(), v.cast<float>(), tau.cast<float>());
    worst_float = std::max(worst_float, conga::test::mixed_error(ddq_f.cast<double>(), ddq));
  }
  // M⁻¹ amplifies rounding by its condition number (≈ 10³ for the Panda).
  EXPECT_LT(worst_float, 1e-3);
  std::cout << "[ float vs double aba ] worst mixed error " << worst_float << "\n";
}

#ifdef CONGA_HAVE_CERES
TEST(Aba, JetCompilesAndAgreesWithDouble) {
  using Jet = ceres::Jet<double, 7>;
  const auto model = conga::test::panda_dynamics_model<double>();
  const auto model_j = model.cast<Jet>();
  Data<double, 7> data(model);
  Data<Jet, 7> data_j(model_j);
  std::mt19937 rng(34);
  const Vec7 q = conga::test::random_panda_q(rng);
  const Vec7 v = conga::test::random_vector(rng, 2.0);
  const Vec7 tau = conga::test::random_vector(rng, 20.0);
  Eigen::Matrix<Jet, 7, 1> qj, vj, tj;
  for (int i = 0; i < 7; ++i) {
    qj[i] = Jet(q[i], i);
    vj[i] = Jet(v[i]);
    tj[i] = Jet(tau[i]);
  }
  const Eigen::Matrix<Jet, 7, 1> ddq_j = aba(model_j, data_j, qj, vj, tj);
  const Vec7 ddq = aba(model, data, q, v, tau);
  for (int k = 0; k < 7; ++k) {
    Vec7 qp = q, qm = q;
    qp[k] += 1e-6;
    qm[k] -= 1e-6;
    const Vec7 fp = aba(model, data, qp, v, tau);
    const Vec7 fm = aba(model, data, qm, v, tau);
    const Vec7 d = (fp - fm) / 2e-6;
    for (int i = 0; i < 7; ++i) {
      EXPECT_NEAR(ddq_j[i].a, ddq[i], 1e-11);
      EXPECT_NEAR(ddq_j[i].v[k], d[i], 1e-5 * (1 + std::abs(d[i])));
    }
  }
}
#endif

}  // namespace
