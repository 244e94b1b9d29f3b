// Pinocchio's side of dynamics_bench (own translation unit: its headers are heavy to compile).
#if defined(CONGA_HAVE_PINOCCHIO)
#include <benchmark/benchmark.h>

#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>

#include "panda_bench_common.hpp"

namespace conga_bench {
namespace {

pinocchio::Model build_pinocchio_panda() {
  const auto& ours = panda_model();
  pinocchio::Model model;
  pinocchio::JointIndex parent = 0;
  for (int i = 0; i < 7; ++i) {
    const auto& b = ours.body(i);
    const pinocchio::SE3 placement(b.origin_rotation, b.origin_translation);
    parent = model.addJoint(parent, pinocchio::JointModelRZ(), placement,
                            "joint" + std::to_string(i + 1));
    model.appendBodyToJoint(
        parent, pinocchio::Inertia(b.inertia.mass, b.inertia.com(), b.inertia.inertia_about_com()),
        pinocchio::SE3::Identity());
  }
  model.gravity.linear(ours.gravity());
  return model;
}

const pinocchio::Model& pin_model() {
  static const pinocchio::Model m = build_pinocchio_panda();
  return m;
}

void BM_pinocchio_rnea(benchmark::State& state) {
  pinocchio::Data data(pin_model());
  const auto& in = inputs();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pinocchio::rnea(pin_model(), data, in.q[k], in.v[k], in.a[k]).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}
void BM_pinocchio_gravity(benchmark::State& state) {
  pinocchio::Data data(pin_model());
  const auto& in = inputs();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        pinocchio::computeGeneralizedGravity(pin_model(), data, in.q[k]).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}
void BM_pinocchio_nonlinear_effects(benchmark::State& state) {
  pinocchio::Data data(pin_model());
  const auto& in = inputs();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        pinocchio::nonLinearEffects(pin_model(), data, in.q[k], in.v[k]).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}
template <pinocchio::Convention C>
void BM_pinocchio_crba(benchmark::State& state) {
  pinocchio::Data data(pin_model());
  const auto& in = inputs();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pinocchio::crba(pin_model(), data, in.q[k], C).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}
template <pinocchio::Convention C>
void BM_pinocchio_aba(benchmark::State& state) {
  pinocchio::Data data(pin_model());
  const auto& in = inputs();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        pinocchio::aba(pin_model(), data, in.q[k], in.v[k], in.tau[k], C).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kInputs;
  }
}

BENCHMARK(BM_pinocchio_rnea)->Name("pinocchio/rnea");
BENCHMARK(BM_pinocchio_gravity)->Name("pinocchio/gravity");
BENCHMARK(BM_pinocchio_nonlinear_effects)->Name("pinocchio/nonlinear_effects");
BENCHMARK(BM_pinocchio_crba<pinocchio::Convention::LOCAL>)->Name("pinocchio/mass_matrix_local");
BENCHMARK(BM_pinocchio_crba<pinocchio::Convention::WORLD>)->Name("pinocchio/mass_matrix_world");
BENCHMARK(BM_pinocchio_aba<pinocchio::Convention::LOCAL>)->Name("pinocchio/aba_local");
BENCHMARK(BM_pinocchio_aba<pinocchio::Convention::WORLD>)->Name("pinocchio/aba_world");

}  // namespace

Results pinocchio_results(const Vec7& q, const Vec7& v, const Vec7& a, const Vec7& tau) {
  pinocchio::Data data(pin_model());
  Results r;
  r.gravity = pinocchio::computeGeneralizedGravity(pin_model(), data, q);
  r.nonlinear = pinocchio::nonLinearEffects(pin_model(), data, q, v);
  r.rnea = pinocchio::rnea(pin_model(), data, q, v, a);
  pinocchio::crba(pin_model(), data, q, pinocchio::Convention::WORLD);
  r.mass = data.M;
  r.mass.triangularView<Eigen::StrictlyLower>() =
      r.mass.transpose().triangularView<Eigen::StrictlyLower>();
  r.ddq = pinocchio::aba(pin_model(), data, q, v, tau, pinocchio::Convention::LOCAL);
  return r;
}

}  // namespace conga_bench
#endif
