// Joint friction models (off by default) and the Panda's coefficients.
#include "conga/dynamics/friction.hpp"

#include <gtest/gtest.h>

#include "conga/dynamics/franka_panda_friction.hpp"

namespace {

using conga::dynamics::FrictionModel;
using conga::dynamics::JointFriction;
using Vec7 = Eigen::Matrix<double, 7, 1>;

TEST(Friction, OffByDefault) {
  const JointFriction<double, 7> f;
  EXPECT_EQ(f.model, FrictionModel::none);
  EXPECT_EQ(friction_torque(f, Vec7::Constant(1.5)), Vec7::Zero());
}

TEST(Friction, SigmoidIsZeroAtRestOpposesMotionAndSaturatesAtPhi1) {
  const auto f = conga::dynamics::franka_panda_friction<double>(FrictionModel::sigmoid);
  EXPECT_LT(friction_torque(f, Vec7::Zero()).cwiseAbs().maxCoeff(), 1e-16);
  for (double speed : {0.05, 0.5, 2.0}) {
    const Vec7 up = friction_torque(f, Vec7::Constant(speed));
    const Vec7 down = friction_torque(f, Vec7::Constant(-speed));
    EXPECT_TRUE((up.array() > 0).all()) << speed;
    EXPECT_TRUE((down.array() < 0).all()) << speed;
  }
  // Far from rest: τ_f → φ1 − φ1/(1 + e^(−φ2 φ3)).
  const Vec7 fast = friction_torque(f, Vec7::Constant(50.0));
  for (int j = 0; j < 7; ++j) {
    const double limit = f.phi1[j] - f.phi1[j] / (1 + std::exp(-f.phi2[j] * f.phi3[j]));
    EXPECT_NEAR(fast[j], limit, 1e-12) << j;
  }
  // A hand-computed value: joint 4 at q̇ = 0.3 rad/s.
  const double phi1 = 1.2794, phi2 = 5.5903, phi3 = 0.036194;
  Vec7 v = Vec7::Zero();
  v[3] = 0.3;
  EXPECT_NEAR(friction_torque(f, v)[3],
              phi1 / (1 + std::exp(-phi2 * (0.3 + phi3))) - phi1 / (1 + std::exp(-phi2 * phi3)),
              1e-15);
}

TEST(Friction, LinearModelUsesSignWithSignOfZeroZero) {
  const auto f = conga::dynamics::franka_panda_friction<double>(FrictionModel::linear);
  const Vec7 at_rest = friction_torque(f, Vec7::Zero());
  EXPECT_EQ(at_rest, f.offset);  // sign(0) = 0: only the fitted offset remains
  Vec7 v;
  v << 0.5, -0.5, 1.0, -1.0, 0.2, -0.2, 2.0;
  const Vec7 tau = friction_torque(f, v);
  for (int j = 0; j < 7; ++j) {
    const double s = v[j] > 0 ? 1 : -1;
    EXPECT_NEAR(tau[j], f.viscous[j] * v[j] + f.coulomb[j] * s + f.offset[j], 1e-15);
  }
}

TEST(Friction, TableValuesOfGaz2019) {
  const auto f = conga::dynamics::franka_panda_friction<double>();
  EXPECT_EQ(f.model, FrictionModel::sigmoid);
  EXPECT_DOUBLE_EQ(f.phi1[0], 0.54615);
  EXPECT_DOUBLE_EQ(f.phi2[5], 17.133);
  EXPECT_DOUBLE_EQ(f.phi3[6], 0.0035526);
  EXPECT_DOUBLE_EQ(f.viscous[5], -0.0132);
  EXPECT_DOUBLE_EQ(f.coulomb[3], 0.3591);
  EXPECT_DOUBLE_EQ(f.offset[1], -0.1566);
}

TEST(Friction, RunTimeSizedCoefficientsAreChecked) {
  JointFriction<double> f;
  f.model = FrictionModel::linear;
  f.viscous = Eigen::VectorXd::Ones(3);
  f.coulomb = Eigen::VectorXd::Ones(3);
  f.offset = Eigen::VectorXd::Ones(2);
  try {
    friction_torque(f, Eigen::VectorXd::Ones(3));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("offset"), std::string::npos) << e.what();
  }
  f.offset = Eigen::VectorXd::Ones(3);
  EXPECT_NEAR(friction_torque(f, Eigen::VectorXd::Ones(3))[2], 3.0, 1e-15);
}

TEST(Friction, FloatCompiles) {
  const auto f = conga::dynamics::franka_panda_friction<float>();
  const Eigen::Matrix<float, 7, 1> t =
      friction_torque(f, Eigen::Matrix<float, 7, 1>::Constant(0.3f));
  const Vec7 td =
      friction_torque(conga::dynamics::franka_panda_friction<double>(), Vec7::Constant(0.3));
  EXPECT_LT((t.cast<double>() - td).cwiseAbs().maxCoeff(), 1e-6);
}

}  // namespace
