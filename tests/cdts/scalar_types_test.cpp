// The CDTS with float and with an autodiff scalar (ceres::Jet): the dual-arm workspace and the
// residuals compile for each scalar, float agrees with double, and forward-mode derivatives of
// every CDTS quantity equal the analytic Jacobians (an independent check of eq. 7, 9–10, 12–14).
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "conga/cdts.hpp"
#include "panda_rig.hpp"

namespace conga {
// Explicit instantiations: every member must compile for each scalar.
template class cdts::DualArmWorkspace<float, 7, 7>;
template class cdts::DualArmWorkspace<ceres::Jet<double, 14>, 7, 7>;
template class cdts::DualArmWorkspace<double, Eigen::Dynamic, Eigen::Dynamic>;
namespace {

using Jet = ceres::Jet<double, 14>;

template <class U>
cdts::DualArm<U, 7, 7> cast_system(const cdts::DualArm<double, 7, 7>& s) {
  return {s.arm1().template cast<U>(), s.arm2().template cast<U>()};
}

TEST(CdtsScalarTypes, FloatAgreesWithDouble) {
  std::mt19937 rng(151);
  const auto system = test::tilted_panda_system(rng);
  cdts::DualArmWorkspace<double, 7, 7> wd(system);
  cdts::DualArmWorkspace<float, 7, 7> wf(cast_system<float>(system));
  for (int trial = 0; trial < 20; ++trial) {
    const auto q = test::random_configuration(rng, system);
    wd.set_configuration(q);
    wf.set_configuration(q.cast<float>());
    wd.evaluate_all(true);
    wf.evaluate_all(true);
    EXPECT_LT((wd.absolute_motor_jacobian().cast<float>() - wf.absolute_motor_jacobian())
                  .cwiseAbs()
                  .maxCoeff(),
              2e-4f);
    EXPECT_LT(
        (wd.cooperative_pointpair_jacobian().cast<float>() - wf.cooperative_pointpair_jacobian())
            .cwiseAbs()
            .maxCoeff(),
        2e-4f);
  }
}

template <class MV>
Eigen::MatrixXd jet_derivative(const MV& x) {
  Eigen::MatrixXd J(MV::size, 14);
  for (int k = 0; k < MV::size; ++k) J.row(k) = x[k].v.transpose();
  return J;
}

TEST(CdtsScalarTypes, JetDerivativesEqualTheAnalyticJacobians) {
  std::mt19937 rng(152);
  const auto system = test::tilted_panda_system(rng);
  cdts::DualArmWorkspace<double, 7, 7> wd(system);
  cdts::DualArmWorkspace<Jet, 7, 7> wj(cast_system<Jet>(system));
  for (int trial = 0; trial < 50; ++trial) {
    const auto q = test::random_configuration(rng, system);
    Eigen::Matrix<Jet, 14, 1> qj;
    for (int i = 0; i < 14; ++i) qj[i] = Jet(q[i], i);
    wd.set_configuration(q);
    wj.set_configuration(qj);
    const double tol = 1e-11;
    EXPECT_TRUE(test::jacobian_near(wd.relative_motor_jacobian(),
                                    jet_derivative(wj.relative_motor()), tol, "M_r"));
    for (const cdts::Chart chart : {cdts::Chart::decoupled, cdts::Chart::screw}) {
      EXPECT_TRUE(test::jacobian_near(wd.absolute_motor_jacobian(chart),
                                      jet_derivative(wj.absolute_motor(chart)), tol, "M_a"));
      EXPECT_TRUE(test::jacobian_near(wd.absolute_translator_jacobian(chart),
                                      jet_derivative(wj.absolute_translator(chart)), tol, "T_a"));
    }
    EXPECT_TRUE(test::jacobian_near(wd.cooperative_pointpair_jacobian(),
                                    jet_derivative(wj.cooperative_pointpair()), tol, "P"));
  }
}

TEST(CdtsScalarTypes, ResidualsEvaluateWithJets) {
  std::mt19937 rng(153);
  const auto system = test::panda_system();
  auto ws = cdts::make_workspace(cast_system<Jet>(system));
  const cdts::ContainmentResidual containment(
      ws, circle(std::array<Jet, 3>{Jet(0.4), Jet(0), Jet(1.3)},
                 std::array<Jet, 3>{Jet(0), Jet(0), Jet(1)}, Jet(0.3)));
  const cdts::AbsoluteLineResidual level(
      ws, line(point(Jet(0), Jet(0), Jet(0)), point(Jet(0), Jet(0), Jet(1))));
  auto wd = cdts::make_workspace(system);
  const cdts::AbsoluteLineResidual level_d(wd, line(point(0.0, 0.0, 0.0), point(0.0, 0.0, 1.0)));
  const auto q = test::random_configuration(rng, system);
  Eigen::Matrix<Jet, 14, 1> qj;
  for (int i = 0; i < 14; ++i) qj[i] = Jet(q[i], i);
  Eigen::Matrix<Jet, Eigen::Dynamic, 1> r(level.rows());
  EXPECT_TRUE(level(qj, r, static_cast<Eigen::Matrix<Jet, Eigen::Dynamic, 14>*>(nullptr)));
  Eigen::VectorXd rd(level_d.rows());
  Eigen::Matrix<double, Eigen::Dynamic, 14> Jd(level_d.rows(), 14);
  EXPECT_TRUE(level_d(q, rd, &Jd));
  Eigen::MatrixXd J_autodiff(r.size(), 14);
  for (int k = 0; k < r.size(); ++k) J_autodiff.row(k) = r[k].v.transpose();
  EXPECT_TRUE(test::jacobian_near(Jd, J_autodiff, 1e-11, "eq. 25 residual"));
  Eigen::Matrix<Jet, Eigen::Dynamic, 1> rc(containment.rows());
  EXPECT_TRUE(containment(qj, rc, static_cast<Eigen::Matrix<Jet, Eigen::Dynamic, 14>*>(nullptr)));
}

}  // namespace
}  // namespace conga
