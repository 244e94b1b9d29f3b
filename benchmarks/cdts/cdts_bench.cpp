// CDTS on the two-Panda rig (paper section III). Two families of cases:
//  - "from q": everything from the joint configuration, both arms' FK and 8×7 Jacobians
//    included — what gafro's and DQ Robotics' figures measure (they take q);
//  - "layer": only the CDTS computation on top of already computed arm kinematics.
// Every iteration uses the next of 64 random configurations, so no cache survives between
// iterations (the workspace recomputes because q changes).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "conga/cdts.hpp"
#include "conga/robots/dual_panda_rig.hpp"

namespace {

using namespace conga;

using System = cdts::DualArm<double, 7, 7>;
using Workspace = cdts::DualArmWorkspace<double, 7, 7>;

System rig_system() {
  const auto rig = robots::dual_panda_rig<double>();
  return {rig.arm1, rig.arm2};
}

std::vector<System::Configuration> configurations(const System& s, int count = 64) {
  std::mt19937 rng(7);
  std::vector<System::Configuration> out;
  const auto lo = s.lower_limits(), hi = s.upper_limits();
  for (int k = 0; k < count; ++k) {
    System::Configuration q;
    for (int i = 0; i < 14; ++i) q[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
    out.push_back(q);
  }
  return out;
}

struct ArmPairs {
  std::vector<cdts::ArmKinematics<double, 7>> arm1, arm2;
};
ArmPairs arm_kinematics(const System& s, const std::vector<System::Configuration>& qs) {
  ArmPairs out;
  for (const auto& q : qs) {
    cdts::ArmKinematics<double, 7> a1, a2;
    a1.motor = s.arm1().end_effector(q.head<7>(), &a1.jacobian);
    a2.motor = s.arm2().end_effector(q.tail<7>(), &a2.jacobian);
    out.arm1.push_back(a1);
    out.arm2.push_back(a2);
  }
  return out;
}

// ---- baseline: both arms' FK + analytic Jacobian ----------------------------------------------
void BM_TwoArmsForwardKinematicsAndJacobian(benchmark::State& state) {
  const System s = rig_system();
  const auto qs = configurations(s);
  cdts::ArmKinematics<double, 7> a1, a2;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& q = qs[k++ & 63];
    a1.motor = s.arm1().end_effector(q.head<7>(), &a1.jacobian);
    a2.motor = s.arm2().end_effector(q.tail<7>(), &a2.jacobian);
    benchmark::DoNotOptimize(a1);
    benchmark::DoNotOptimize(a2);
  }
}
BENCHMARK(BM_TwoArmsForwardKinematicsAndJacobian);

// ---- from q, through the workspace ------------------------------------------------------------
void BM_RelativeMotorJacobian_FromQ(benchmark::State& state) {
  Workspace ws(rig_system());
  const auto qs = configurations(ws.system());
  std::size_t k = 0;
  for (auto _ : state) {
    ws.set_configuration(qs[k++ & 63]);
    benchmark::DoNotOptimize(ws.relative_motor_jacobian().data());
  }
}
BENCHMARK(BM_RelativeMotorJacobian_FromQ);

void BM_AbsoluteMotorJacobian_FromQ(benchmark::State& state) {
  const auto chart = state.range(0) == 0 ? cdts::Chart::decoupled : cdts::Chart::screw;
  Workspace ws(rig_system());
  const auto qs = configurations(ws.system());
  std::size_t k = 0;
  for (auto _ : state) {
    ws.set_configuration(qs[k++ & 63]);
    benchmark::DoNotOptimize(ws.absolute_motor_jacobian(chart).data());
  }
  state.SetLabel(state.range(0) == 0 ? "decoupled" : "screw");
}
BENCHMARK(BM_AbsoluteMotorJacobian_FromQ)->Arg(0)->Arg(1);

void BM_PointpairJacobian_FromQ(benchmark::State& state) {
  Workspace ws(rig_system());
  const auto qs = configurations(ws.system());
  std::size_t k = 0;
  for (auto _ : state) {
    ws.set_configuration(qs[k++ & 63]);
    benchmark::DoNotOptimize(ws.cooperative_pointpair_jacobian().data());
  }
}
BENCHMARK(BM_PointpairJacobian_FromQ);

/// Everything with its Jacobian: both arms' FK + J, M_r, M_a and T_a (decoupled), X1, X2, P.
void BM_FullEvaluation_FromQ(benchmark::State& state) {
  Workspace ws(rig_system());
  const auto qs = configurations(ws.system());
  std::size_t k = 0;
  for (auto _ : state) {
    ws.set_configuration(qs[k++ & 63]);
    ws.evaluate_all(state.range(0) == 1);
    benchmark::DoNotOptimize(ws.cooperative_pointpair_jacobian().data());
    benchmark::DoNotOptimize(ws.absolute_translator_jacobian().data());
  }
  state.SetLabel(state.range(0) == 1 ? "both charts" : "decoupled chart");
}
BENCHMARK(BM_FullEvaluation_FromQ)->Arg(0)->Arg(1);

// ---- the CDTS layer alone, on precomputed arm kinematics --------------------------------------
void BM_RelativeMotorJacobian_Layer(benchmark::State& state) {
  const System s = rig_system();
  const auto arms = arm_kinematics(s, configurations(s));
  cdts::MotorJacobian<double, 14> J;
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 63;
    benchmark::DoNotOptimize(cdts::relative_motor(arms.arm1[i], arms.arm2[i], &J));
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_RelativeMotorJacobian_Layer);

void BM_AbsoluteMotorJacobian_Layer(benchmark::State& state) {
  const auto chart = state.range(0) == 0 ? cdts::Chart::decoupled : cdts::Chart::screw;
  const System s = rig_system();
  const auto arms = arm_kinematics(s, configurations(s));
  cdts::MotorJacobian<double, 14> J;
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 63;
    benchmark::DoNotOptimize(cdts::absolute_motor(arms.arm1[i], arms.arm2[i], chart, &J));
    benchmark::DoNotOptimize(J.data());
  }
  state.SetLabel(state.range(0) == 0 ? "decoupled (includes M_r + J_r)"
                                     : "screw (includes M_r + J_r)");
}
BENCHMARK(BM_AbsoluteMotorJacobian_Layer)->Arg(0)->Arg(1);

void BM_HalfMotorJacobian(benchmark::State& state) {
  const auto chart = state.range(0) == 0 ? cdts::Chart::decoupled : cdts::Chart::screw;
  const System s = rig_system();
  const auto arms = arm_kinematics(s, configurations(s));
  std::vector<Motor<double>> relative;
  for (int i = 0; i < 64; ++i)
    relative.push_back(cdts::relative_motor(arms.arm1[i].motor, arms.arm2[i].motor));
  Eigen::Matrix<double, 8, 8> J;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cdts::half_motor(relative[k++ & 63], chart, &J));
    benchmark::DoNotOptimize(J.data());
  }
  state.SetLabel(state.range(0) == 0 ? "decoupled" : "screw");
}
BENCHMARK(BM_HalfMotorJacobian)->Arg(0)->Arg(1);

void BM_PointpairJacobian_Layer(benchmark::State& state) {
  const System s = rig_system();
  const auto arms = arm_kinematics(s, configurations(s));
  cdts::MultivectorJacobian<double, masks::point_pair, 14> J;
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 63;
    benchmark::DoNotOptimize(cdts::cooperative_pointpair(arms.arm1[i], arms.arm2[i], &J));
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_PointpairJacobian_Layer);

// ---- residuals through the solver-facing call (workspace shared, q changes every iteration) ----
void BM_ContainmentResidual_FromQ(benchmark::State& state) {
  auto ws = cdts::make_workspace(rig_system());
  const auto qs = configurations(ws->system());
  const cdts::ContainmentResidual residual(
      ws, circle(std::array<double, 3>{0.4, 0.0, 1.3}, std::array<double, 3>{0, 0, 1}, 0.3));
  Eigen::VectorXd r(residual.rows());
  Eigen::Matrix<double, Eigen::Dynamic, 14> J(residual.rows(), 14);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(residual(qs[k++ & 63], r, &J));
    benchmark::DoNotOptimize(J.data());
  }
}
BENCHMARK(BM_ContainmentResidual_FromQ);

}  // namespace

BENCHMARK_MAIN();
