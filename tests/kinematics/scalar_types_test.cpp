// float and ceres::Jet instantiations of the kinematics module: every Chain member compiles for
// each scalar (explicit instantiation), the results agree with double, and Jet derivatives
// equal the analytic Jacobian.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <random>

#include "conga/algebra/eigen.hpp"
#include "conga/kinematics.hpp"
#include "kinematics/test_chains.hpp"

namespace conga {

using Jet7 = ceres::Jet<double, 7>;
using Jet6 = ceres::Jet<double, 6>;
template class Chain<float, 7>;
template class Chain<float, Eigen::Dynamic>;
template class Chain<Jet7, 7>;
template class Chain<Jet6, Eigen::Dynamic>;
template class Chain<double, 7>;
template class Chain<double, Eigen::Dynamic>;
template struct Joint<float>;
template struct Joint<Jet7>;
template struct JointLimits<Jet7>;
template struct LinkInertial<Jet7>;

namespace {

ChainDefinition<double> seven_joint_definition() {
  auto def = test::random_six_joint_definition(31);
  std::mt19937 rng(32);
  JointLimits<double> lim;
  lim.lower = -2;
  lim.upper = 2;
  def.joints.push_back(
      Joint<double>::revolute("extra", test::random_motor(rng), test::random_unit(rng), lim));
  return def;
}

TEST(ScalarTypes, ValueOfJet) {
  Jet7 x(1.5, 2);
  EXPECT_EQ(conga::detail::value_of(x), 1.5);
  ceres::Jet<Jet7, 2> nested(x);
  EXPECT_EQ(conga::detail::value_of(nested), 1.5);
}

TEST(ScalarTypes, FloatAgreesWithDouble) {
  const Chain<double, 7> chain(seven_joint_definition());
  const Chain<float, 7> chain_f = chain.cast<float>();
  std::mt19937 rng(1);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix<double, 7, 1> q = test::random_configuration(chain, rng);
    Chain<double, 7>::MotorJacobian J;
    Chain<float, 7>::MotorJacobian Jf;
    const Motor<double> M = chain.end_effector(q, &J);
    const Motor<float> Mf = chain_f.end_effector(Eigen::Matrix<float, 7, 1>(q.cast<float>()), &Jf);
    for (int k = 0; k < 8; ++k) EXPECT_NEAR(Mf[k], M[k], 2e-5);
    EXPECT_LT((Jf.cast<double>() - J).cwiseAbs().maxCoeff(), 2e-5);
    EXPECT_LT(
        (chain_f
             .geometric_jacobian(Eigen::Matrix<float, 7, 1>(q.cast<float>()), JacobianFrame::body)
             .cast<double>() -
         chain.geometric_jacobian(q, JacobianFrame::body))
            .cwiseAbs()
            .maxCoeff(),
        2e-5);
  }
}

TEST(ScalarTypes, JetDerivativesEqualTheAnalyticJacobian) {
  const Chain<double, 7> chain(seven_joint_definition());
  const Chain<Jet7, 7> chain_j = chain.cast<Jet7>();
  std::mt19937 rng(2);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix<double, 7, 1> q = test::random_configuration(chain, rng);
    Eigen::Matrix<Jet7, 7, 1> qj;
    for (int i = 0; i < 7; ++i) qj[i] = Jet7(q[i], i);
    Chain<double, 7>::MotorJacobian J;
    const Motor<double> M = chain.end_effector(q, &J);
    Chain<Jet7, 7>::MotorJacobian Jj;
    const Motor<Jet7> Mj = chain_j.end_effector(qj, &Jj);
    // The Jet path takes sin/cos from the library (through Jet's own sin/cos), the double path
    // from common/detail/sincos.hpp; they differ by up to 2 ulp, which the 7 products carry
    // to a few 1e-16: hence 1e-14 on values, not bit equality.
    for (int k = 0; k < 8; ++k) {
      EXPECT_NEAR(Mj[k].a, M[k], 1e-14);
      for (int i = 0; i < 7; ++i) {
        EXPECT_NEAR(Mj[k].v[i], J(k, i), 1e-14) << k << "," << i;
        EXPECT_NEAR(Jj(k, i).a, J(k, i), 1e-14);
      }
    }
  }
}

TEST(ScalarTypes, DynamicJetChainAgrees) {
  const Chain<double> chain(test::random_six_joint_definition(33));
  const Chain<Jet6> chain_j = chain.cast<Jet6>();
  std::mt19937 rng(3);
  const Eigen::VectorXd q = test::random_configuration(chain, rng);
  Eigen::Matrix<Jet6, Eigen::Dynamic, 1> qj(6);
  for (int i = 0; i < 6; ++i) qj[i] = Jet6(q[i], i);
  Chain<double>::MotorJacobian J;
  (void)chain.end_effector(q, &J);
  const Motor<Jet6> Mj = chain_j.end_effector(qj);
  for (int k = 0; k < 8; ++k)
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(Mj[k].v[i], J(k, i), 1e-14);
  Kinematics<Jet6> kin;
  chain_j.evaluate(qj, kin, {true, true, true, JacobianFrame::world_aligned});
  EXPECT_EQ(kin.J_twist_q.cols(), 6);
}

}  // namespace
}  // namespace conga
