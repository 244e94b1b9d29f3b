// Motor exp and log, value only and with their Jacobians, screw and decoupled charts, in double.
// Inputs cycle through 256 precomputed random bivectors / unit motors (rotation angles up to π,
// a quarter of them below the series thresholds), so neither constant folding nor a single
// branch is measured. Run with --benchmark_repetitions=N --benchmark_report_aggregates_only=true
// for medians.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "conga/algebra.hpp"

namespace {

constexpr std::size_t kInputs = 256;

std::vector<conga::MotorBivector<double>> make_bivectors() {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0), half_angle(0.0, 1.5);
  std::vector<conga::MotorBivector<double>> out;
  for (std::size_t i = 0; i < kInputs; ++i) {
    std::array<double, 3> n{u(rng), u(rng), u(rng)};
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    // a quarter tiny (series branches), the rest spread up to rotation angle 3
    const double theta = i % 4 == 0 ? 1e-3 * half_angle(rng) : half_angle(rng);
    out.push_back(conga::MotorBivector<double>({theta * n[0] / length, theta * n[1] / length,
                                                theta * n[2] / length, u(rng), u(rng), u(rng)}));
  }
  return out;
}

std::vector<conga::Motor<double>> make_motors() {
  std::vector<conga::Motor<double>> out;
  for (const auto& B : make_bivectors()) out.push_back(conga::exp(B));
  return out;
}

void BM_exp(benchmark::State& state) {
  const auto inputs = make_bivectors();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(conga::exp(inputs[i++ % kInputs]));
  }
}
void BM_log(benchmark::State& state) {
  const auto inputs = make_motors();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(conga::log(inputs[i++ % kInputs]));
  }
}
void BM_exp_with_jacobian(benchmark::State& state) {
  const auto inputs = make_bivectors();
  std::size_t i = 0;
  conga::Jacobian<double, 8, 6> J;
  for (auto _ : state) {
    benchmark::DoNotOptimize(conga::exp(inputs[i++ % kInputs], &J));
    benchmark::DoNotOptimize(J);
  }
}
void BM_log_with_jacobian(benchmark::State& state) {
  const auto inputs = make_motors();
  std::size_t i = 0;
  conga::Jacobian<double, 6, 8> J;
  for (auto _ : state) {
    benchmark::DoNotOptimize(conga::log(inputs[i++ % kInputs], &J));
    benchmark::DoNotOptimize(J);
  }
}
void BM_exp_decoupled(benchmark::State& state) {
  const auto inputs = make_bivectors();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(conga::exp_decoupled(inputs[i++ % kInputs]));
  }
}
void BM_log_decoupled(benchmark::State& state) {
  const auto inputs = make_motors();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(conga::log_decoupled(inputs[i++ % kInputs]));
  }
}
void BM_exp_decoupled_with_jacobian(benchmark::State& state) {
  const auto inputs = make_bivectors();
  std::size_t i = 0;
  conga::Jacobian<double, 8, 6> J;
  for (auto _ : state) {
    benchmark::DoNotOptimize(conga::exp_decoupled(inputs[i++ % kInputs], &J));
    benchmark::DoNotOptimize(J);
  }
}
void BM_log_decoupled_with_jacobian(benchmark::State& state) {
  const auto inputs = make_motors();
  std::size_t i = 0;
  conga::Jacobian<double, 6, 8> J;
  for (auto _ : state) {
    benchmark::DoNotOptimize(conga::log_decoupled(inputs[i++ % kInputs], &J));
    benchmark::DoNotOptimize(J);
  }
}
/// The CDTS half motor M_{r/2} = exp(½ log M_r) and its 8×8 Jacobian (paper eq. 8, 10).
void BM_half_motor_with_jacobian(benchmark::State& state) {
  const auto inputs = make_motors();
  std::size_t i = 0;
  conga::Jacobian<double, 8, 8> J;
  for (auto _ : state) {
    benchmark::DoNotOptimize(conga::motor_power(inputs[i++ % kInputs], 0.5, &J));
    benchmark::DoNotOptimize(J);
  }
}
void BM_half_motor_decoupled_with_jacobian(benchmark::State& state) {
  const auto inputs = make_motors();
  std::size_t i = 0;
  conga::Jacobian<double, 8, 8> J;
  for (auto _ : state) {
    benchmark::DoNotOptimize(conga::motor_power_decoupled(inputs[i++ % kInputs], 0.5, &J));
    benchmark::DoNotOptimize(J);
  }
}

}  // namespace

BENCHMARK(BM_exp);
BENCHMARK(BM_log);
BENCHMARK(BM_exp_with_jacobian);
BENCHMARK(BM_log_with_jacobian);
BENCHMARK(BM_exp_decoupled);
BENCHMARK(BM_log_decoupled);
BENCHMARK(BM_exp_decoupled_with_jacobian);
BENCHMARK(BM_log_decoupled_with_jacobian);
BENCHMARK(BM_half_motor_with_jacobian);
BENCHMARK(BM_half_motor_decoupled_with_jacobian);

BENCHMARK_MAIN();
