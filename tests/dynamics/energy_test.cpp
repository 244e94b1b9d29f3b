// Kinetic and potential energy.
#include "conga/dynamics/energy.hpp"

#include <gtest/gtest.h>

#include "conga/dynamics/crba.hpp"
#include "dynamics/panda_dynamics_model.hpp"
#include "dynamics/test_util.hpp"

namespace {

using conga::dynamics::Data;
using conga::test::Vec7;

TEST(Energy, PotentialEnergyFollowsTheWorldCentreOfMass) {
  auto model = conga::test::panda_dynamics_model<double>(conga::test::PandaVariant::arm_only);
  Data<double, 7> data(model);
  const Vec7 q = conga::robots::franka_panda_home<double>();
  const double U0 = potential_energy(model, data, q);
  // Lifting the base by 1 m raises U by m_total · 9.81.
  model.set_base(Eigen::Matrix3d::Identity(), Eigen::Vector3d(5, -3, 1));
  EXPECT_NEAR(potential_energy(model, data, q) - U0, 16.062132 * 9.81, 1e-10);
  // Turning the base about the vertical does not change U.
  model.set_base(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                 Eigen::Vector3d::Zero());
  EXPECT_NEAR(potential_energy(model, data, q), U0, 1e-12);
  // Joint 1 is vertical: it cannot change U either.
  Vec7 q1 = q;
  q1[0] += 0.8;
  EXPECT_NEAR(potential_energy(model, data, q1), U0, 1e-12);
}

TEST(Energy, KineticEnergyIsHalfTheMassMatrixQuadraticForm) {
  std::mt19937 rng(71);
  const auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec7 q = conga::test::random_panda_q(rng);
    const Vec7 v = conga::test::random_vector(rng, 2.0);
    const double T = kinetic_energy(model, data, q, v);
    const Eigen::Matrix<double, 7, 7> M = mass_matrix(model, data, q);
    EXPECT_NEAR(T, 0.5 * v.dot(M * v), 1e-12);
    EXPECT_GT(T, 0.0);
  }
  EXPECT_EQ(kinetic_energy(model, data, Vec7::Zero(), Vec7::Zero()), 0.0);
}

}  // namespace

namespace {
// Issue 15: conversion to the fixed-size joint vector happened before the size check.
TEST(Energy, FixedSizeModelRejectsAWronglySizedRunTimeVector) {
  const auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  const Eigen::VectorXd short_q = Eigen::VectorXd::Zero(5);
  EXPECT_THROW(kinetic_energy(model, data, short_q, Vec7::Zero()), std::invalid_argument);
  EXPECT_THROW(kinetic_energy(model, data, Vec7::Zero(), short_q), std::invalid_argument);
  EXPECT_THROW(potential_energy(model, data, short_q), std::invalid_argument);
}
}  // namespace
