// Forward dynamics (CRBA + Cholesky route), its inversion of inverse dynamics, friction, and
// energy conservation of the passive arm.
#include "conga/dynamics/forward_dynamics.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "common/sanitizer.hpp"
#include "conga/dynamics/energy.hpp"
#include "conga/dynamics/franka_panda_friction.hpp"
#include "conga/dynamics/rnea.hpp"
#include "dynamics/reference_fixture.hpp"
#include "dynamics/test_util.hpp"

#ifdef CONGA_HAVE_CERES
#include <ceres/jet.h>
#endif

namespace {

using conga::dynamics::Data;
using conga::dynamics::ExternalWrench;
using conga::dynamics::FrictionModel;
using conga::dynamics::WrenchFrame;
using conga::test::PandaVariant;
using conga::test::Vec7;

class ForwardDynamicsOracle : public ::testing::TestWithParam<PandaVariant> {};

TEST_P(ForwardDynamicsOracle, MatchesPinocchioAba) {
  const double worst = conga::test::worst_error_against_pinocchio_aba(
      GetParam(), 1e-9,
      [](const auto& model, auto& data, const Vec7& q, const Vec7& v, const Vec7& tau) -> Vec7 {
        return forward_dynamics(model, data, q, v, tau);
      });
  std::cout << "[ forward_dynamics vs pinocchio " << conga::test::variant_key(GetParam())
            << " ] worst |Δ| = " << worst << " rad/s²\n";
}

INSTANTIATE_TEST_SUITE_P(Panda,
                         ForwardDynamicsOracle,
                         ::testing::Values(PandaVariant::arm_hand, PandaVariant::arm_only),
                         [](const auto& info) {
                           return std::string(conga::test::variant_key(info.param));
                         });

TEST(ForwardDynamics, InvertsInverseDynamics) {
  std::mt19937 rng(41);
  auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  double worst = 0;
  for (int trial = 0; trial < 500; ++trial) {
    model.set_base(conga::test::random_rotation(rng), Eigen::Vector3d::Zero());
    const Vec7 q = conga::test::random_panda_q(rng);
    const Vec7 v = conga::test::random_vector(rng, 2.0);
    const Vec7 a = conga::test::random_vector(rng, 10.0);
    Eigen::Matrix<double, 6, 1> w;
    for (int i = 0; i < 6; ++i) w[i] = std::uniform_real_distribution<double>(-20, 20)(rng);
    const ExternalWrench<double> ext{w, WrenchFrame::world_aligned};
    const ExternalWrench<double>* e = trial % 3 == 0 ? &ext : nullptr;
    const Vec7 tau = rnea(model, data, q, v, a, e);
    const Vec7 ddq = forward_dynamics(model, data, q, v, tau, e);
    worst = std::max(worst, (ddq - a).cwiseAbs().maxCoeff());
    // and the other way round: τ → q̈ → τ
    const Vec7 tau2 = rnea(model, data, q, v, ddq, e);
    EXPECT_LT((tau2 - tau).cwiseAbs().maxCoeff(), 1e-10);
  }
  EXPECT_LT(worst, 1e-10);
  std::cout << "[ forward_dynamics ∘ rnea ] worst |q̈ − a| = " << worst << "\n";
}

TEST(ForwardDynamics, FrictionOverloadSubtractsFrictionTorque) {
  std::mt19937 rng(42);
  const auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  for (auto kind : {FrictionModel::none, FrictionModel::sigmoid, FrictionModel::linear}) {
    const auto friction = conga::dynamics::franka_panda_friction<double>(kind);
    const Vec7 q = conga::test::random_panda_q(rng);
    const Vec7 v = conga::test::random_vector(rng, 2.0);
    const Vec7 a = conga::test::random_vector(rng, 10.0);
    // Motor torque that produces q̈ = a against friction: rigid-body torque plus friction.
    const Vec7 tau_motor = Vec7(rnea(model, data, q, v, a)) + friction_torque(friction, v);
    const Vec7 ddq = forward_dynamics(model, data, q, v, tau_motor, friction);
    EXPECT_LT((ddq - a).cwiseAbs().maxCoeff(), 1e-10);
    if (kind == FrictionModel::none) {
      EXPECT_EQ(friction_torque(friction, v), Vec7::Zero());
    }
  }
}

TEST(ForwardDynamics, NonFiniteInputThrowsAClearError) {
  const auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  Vec7 bad = Vec7::Zero();
  bad[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(forward_dynamics(model, data, bad, Vec7::Zero(), Vec7::Zero()),
               std::invalid_argument);
  EXPECT_THROW(forward_dynamics(model, data, Vec7::Zero(), bad, Vec7::Zero()),
               std::invalid_argument);
  EXPECT_THROW(forward_dynamics(model, data, Vec7::Zero(), Vec7::Zero(), bad),
               std::invalid_argument);
  EXPECT_THROW(aba(model, data, Vec7::Zero(), Vec7::Zero(), bad), std::invalid_argument);
}

TEST(ForwardDynamics, JointMovingNoInertiaThrowsInsteadOfReturningGarbage) {
  auto bodies = conga::test::panda_dynamics_model<double>().bodies();
  bodies[6].inertia = conga::dynamics::SpatialInertia<double>{};  // massless wrist
  const conga::dynamics::Model<double, 7> model(bodies);
  Data<double, 7> data(model);
  Vec7 q;
  q << 0.1, -0.4, 0.2, -1.8, 0.3, 1.2, 0.5;
  try {
    forward_dynamics(model, data, q, Vec7::Zero(), Vec7::Zero());
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos) << e.what();
  }
  try {
    aba(model, data, q, Vec7::Zero(), Vec7::Zero());
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("joint 6 moves no inertia"), std::string::npos)
        << e.what();
  }
}

// Passive, frictionless Panda released from rest at a generic configuration and integrated with
// classical RK4 for 10 s (docs/math/dynamics.md §8): the total energy T + U must stay constant up
// to the integrator's truncation error. RK4 is not symplectic, so the error is a slow drift plus
// an oscillation; we bound the largest deviation from the initial energy over the whole run, and
// show that it is truncation error (not a model inconsistency) by its 4th-order scaling in dt.
struct EnergyRun {
  double E0 = 0, max_deviation = 0, final_deviation = 0, max_kinetic = 0, final_speed = 0;
  bool finite = true;
};

EnergyRun run_passive_panda(double dt, double duration) {
  const auto model = conga::test::panda_dynamics_model<double>(PandaVariant::arm_hand);
  Data<double, 7> data(model);
  using State = Eigen::Matrix<double, 14, 1>;
  const auto f = [&](const State& x) {
    State dx;
    dx.head<7>() = x.tail<7>();
    dx.tail<7>() = forward_dynamics(model, data, x.head<7>(), x.tail<7>(), Vec7::Zero());
    return dx;
  };
  const auto energy = [&](const State& x) {
    return kinetic_energy(model, data, x.head<7>(), x.tail<7>()) +
           potential_energy(model, data, x.head<7>());
  };
  State x = State::Zero();
  x.head<7>() << 0.3, -0.5, 0.8, -1.9, 0.6, 1.4, -0.4;  // at rest, away from any symmetry
  EnergyRun run;
  run.E0 = energy(x);
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int step = 0; step < steps; ++step) {
    const State k1 = f(x);
    const State k2 = f(x + 0.5 * dt * k1);
    const State k3 = f(x + 0.5 * dt * k2);
    const State k4 = f(x + dt * k3);
    x += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    const double E = energy(x);
    run.max_deviation = std::max(run.max_deviation, std::abs(E - run.E0));
    run.final_deviation = E - run.E0;
    run.max_kinetic =
        std::max(run.max_kinetic, kinetic_energy(model, data, x.head<7>(), x.tail<7>()));
  }
  run.finite = x.allFinite();
  run.final_speed = x.tail<7>().cwiseAbs().maxCoeff();
  return run;
}

TEST(ForwardDynamics, PassiveArmConservesEnergyUnderRk4At1kHzFor10s) {
  CONGA_SKIP_UNDER_SANITIZERS("ForwardDynamics.EnergyErrorShrinksAtFourthOrderInTheStep");
  const EnergyRun run = run_passive_panda(1e-3, 10.0);
  ASSERT_TRUE(run.finite);
  std::cout << "[ energy, RK4 1 kHz 10 s ] E0 = " << run.E0
            << " J, max |E − E0| = " << run.max_deviation
            << " J, E(10 s) − E0 = " << run.final_deviation << " J, max kinetic " << run.max_kinetic
            << " J, final |q̇|∞ = " << run.final_speed << " rad/s\n";
  // The arm really moves: joint limits are not modelled, it swings and the light wrist spins up
  // to tens of rad/s, which is what makes this a demanding energy test.
  EXPECT_GT(run.max_kinetic, 10.0);
  // The motion is chaotic after a few seconds, so the trajectory — and with it the peak speeds
  // and the exact error — depends on the last bits of every operation. Measured with g++ 12:
  // 1.1e-4 … 1.2e-4 J (≈ 1.4e-6 of E0) at -O1, -O2 and -O3 -march=native, 6.3e-5 J with the C
  // library's sin/cos instead of ours. The bound is 4× the largest of these.
  EXPECT_LT(run.max_deviation, 5e-4);
}

TEST(ForwardDynamics, EnergyErrorShrinksAtFourthOrderInTheStep) {
  // Over 2 s (before the motion becomes chaotic enough to make the trajectories at different
  // steps incomparable) halving dt must divide the energy error by about 2⁴ = 16.
  const EnergyRun coarse = run_passive_panda(4e-3, 2.0);
  const EnergyRun fine = run_passive_panda(2e-3, 2.0);
  const double ratio = coarse.max_deviation / fine.max_deviation;
  std::cout << "[ energy, RK4 over 2 s ] max |E − E0|: dt 4 ms " << coarse.max_deviation
            << " J, dt 2 ms " << fine.max_deviation << " J, ratio " << ratio << "\n";
  EXPECT_GT(ratio, 10.0);
  EXPECT_LT(ratio, 25.0);
}

#ifdef CONGA_HAVE_CERES
TEST(ForwardDynamics, JetCompilesAndAgreesWithDouble) {
  using Jet = ceres::Jet<double, 14>;
  const auto model = conga::test::panda_dynamics_model<double>();
  const auto model_j = model.cast<Jet>();
  Data<double, 7> data(model);
  Data<Jet, 7> data_j(model_j);
  std::mt19937 rng(43);
  const Vec7 q = conga::test::random_panda_q(rng);
  const Vec7 v = conga::test::random_vector(rng, 2.0);
  const Vec7 tau = conga::test::random_vector(rng, 20.0);
  Eigen::Matrix<Jet, 7, 1> qj, vj, tj;
  for (int i = 0; i < 7; ++i) {
    qj[i] = Jet(q[i], i);
    vj[i] = Jet(v[i], 7 + i);
    tj[i] = Jet(tau[i]);
  }
  const Eigen::Matrix<Jet, 7, 1> ddq_j = forward_dynamics(model_j, data_j, qj, vj, tj);
  const Vec7 ddq = forward_dynamics(model, data, q, v, tau);
  for (int k = 0; k < 14; ++k) {
    Vec7 qp = q, qm = q, vp = v, vm = v;
    if (k < 7) {
      qp[k] += 1e-6;
      qm[k] -= 1e-6;
    } else {
      vp[k - 7] += 1e-6;
      vm[k - 7] -= 1e-6;
    }
    const Vec7 fp = forward_dynamics(model, data, qp, vp, tau);
    const Vec7 fm = forward_dynamics(model, data, qm, vm, tau);
    const Vec7 d = (fp - fm) / 2e-6;
    for (int i = 0; i < 7; ++i) {
      EXPECT_NEAR(ddq_j[i].a, ddq[i], 1e-11);
      EXPECT_NEAR(ddq_j[i].v[k], d[i], 1e-5 * (1 + std::abs(d[i])));
    }
  }
}
#endif

}  // namespace

namespace {
// Issue 15: conversion to the fixed-size joint vector happened before the size check.
TEST(ForwardDynamics, FixedSizeModelRejectsAWronglySizedRunTimeVector) {
  const auto model = conga::test::panda_dynamics_model<double>();
  Data<double, 7> data(model);
  const Eigen::VectorXd bad = Eigen::VectorXd::Zero(5);
  const Vec7 ok = Vec7::Zero();
  const auto friction = conga::dynamics::franka_panda_friction<double>();
  EXPECT_THROW(forward_dynamics(model, data, bad, ok, ok), std::invalid_argument);
  EXPECT_THROW(forward_dynamics(model, data, ok, bad, ok), std::invalid_argument);
  EXPECT_THROW(forward_dynamics(model, data, ok, ok, bad), std::invalid_argument);
  EXPECT_THROW(forward_dynamics_crba(model, data, ok, ok, bad), std::invalid_argument);
  EXPECT_THROW(forward_dynamics(model, data, ok, bad, ok, friction), std::invalid_argument);
  EXPECT_THROW(forward_dynamics(model, data, ok, ok, bad, friction), std::invalid_argument);
  EXPECT_THROW(aba(model, data, bad, ok, ok), std::invalid_argument);
  EXPECT_THROW(aba(model, data, ok, ok, bad), std::invalid_argument);
  EXPECT_THROW(update_joint_transforms(model, data, bad), std::invalid_argument);
  EXPECT_THROW(conga::dynamics::friction_torque(friction, bad), std::invalid_argument);
}
}  // namespace
