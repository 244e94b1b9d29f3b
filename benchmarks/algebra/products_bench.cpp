// Motor products and sandwiches in double: apply() (the fused product), the two geometric
// products it replaces, and one motor on many operands. Inputs pass through DoNotOptimize so that
// nothing is folded at compile time; each iteration does one operation.
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>
#include <random>

#include <conga/algebra.hpp>

namespace {
using namespace conga;

Motor<double> sample_motor(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return motor(std::array{u(rng), u(rng), u(rng)}, 2.0 * u(rng),
               std::array{u(rng), u(rng), u(rng)});
}

void motor_times_motor(benchmark::State& state) {
  Motor<double> a = sample_motor(1), b = sample_motor(2);
  for (auto _ : state) {
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(b);
    Motor<double> c = a * b;
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(motor_times_motor);

template <class Primitive>
void sandwich(benchmark::State& state, Primitive x) {
  Motor<double> m = sample_motor(3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(m);
    benchmark::DoNotOptimize(x);
    auto y = apply(m, x);
    benchmark::DoNotOptimize(y);
  }
}
BENCHMARK_CAPTURE(sandwich, point, point(0.1, 0.2, 0.3));
BENCHMARK_CAPTURE(sandwich, line, line(std::array{0.1, 0.2, 0.3}, std::array{0.0, 0.6, 0.8}));
BENCHMARK_CAPTURE(sandwich, sphere, sphere(std::array{0.1, 0.2, 0.3}, 0.5));
BENCHMARK_CAPTURE(sandwich,
                  circle,
                  circle(std::array{0.1, 0.2, 0.3}, std::array{0.0, 0.6, 0.8}, 0.5));

// The same sandwiches as the two geometric products (V X) Ṽ, which apply() took until
// 2026-12-24, for the ratio in the same run.
template <class Primitive>
void sandwich_two_products(benchmark::State& state, Primitive x) {
  constexpr Mask out = detail::sandwich_mask(masks::motor, Primitive::mask);
  Motor<double> m = sample_motor(3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(m);
    benchmark::DoNotOptimize(x);
    auto y = geometric(geometric(m, x), reverse(m)).template eval<out>();
    benchmark::DoNotOptimize(y);
  }
}
BENCHMARK_CAPTURE(sandwich_two_products, point, point(0.1, 0.2, 0.3));
BENCHMARK_CAPTURE(sandwich_two_products,
                  line,
                  line(std::array{0.1, 0.2, 0.3}, std::array{0.0, 0.6, 0.8}));
BENCHMARK_CAPTURE(sandwich_two_products, sphere, sphere(std::array{0.1, 0.2, 0.3}, 0.5));
BENCHMARK_CAPTURE(sandwich_two_products,
                  circle,
                  circle(std::array{0.1, 0.2, 0.3}, std::array{0.0, 0.6, 0.8}, 0.5));

// One motor applied to 64 operands through SandwichMap (matrix built once); time per operand.
template <class Primitive>
void sandwich_map(benchmark::State& state, Primitive x) {
  Motor<double> m = sample_motor(3);
  std::array<Primitive, 64> xs;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    xs[i] = x;
    xs[i][0] += 0.01 * static_cast<double>(i);
  }
  using Map = SandwichMap<double, masks::motor, Primitive::mask>;
  std::array<Multivector<double, Map::result_mask>, 64> ys;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m);
    benchmark::DoNotOptimize(xs.data());
    const Map map(m);
    for (std::size_t i = 0; i < xs.size(); ++i) ys[i] = map(xs[i]);
    benchmark::DoNotOptimize(ys.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(xs.size()));
}
BENCHMARK_CAPTURE(sandwich_map, point, point(0.1, 0.2, 0.3));
BENCHMARK_CAPTURE(sandwich_map,
                  circle,
                  circle(std::array{0.1, 0.2, 0.3}, std::array{0.0, 0.6, 0.8}, 0.5));

void outer_point_point(benchmark::State& state) {
  Point<double> a = point(0.1, 0.2, 0.3), b = point(-0.3, 0.5, 1.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(b);
    PointPair<double> p = a ^ b;
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(outer_point_point);

}  // namespace

BENCHMARK_MAIN();
