// Experiment D's loop, piece by piece and whole: one 1 ms plant step, one 1 kHz controller call
// between MPC ticks (inverse dynamics of both arms), one MPC tick (iLQR, 2 warm iterations), and
// a whole second of the closed loop; its counter `realtime_factor` is simulated / CPU time.
#include <benchmark/benchmark.h>

#include <conga/robots/dual_panda_rig.hpp>
#include <conga/sim/plate_balance_run.hpp>
#include <conga/sim/plate_grasp_configuration.hpp>
#include <conga/sim/rigid_plate_plant.hpp>

namespace {

using namespace conga;

struct Loop {
  robots::DualArmRig<double, 7, 7> rig = robots::dual_panda_rig();
  sim::DualVector q0 = sim::plate_grasp_configuration(rig);
  sim::RigidPlatePlant plant{sim::RigidPlatePlantOptions{}, rig};
  sim::PlateBalanceController controller{rig, q0};
  Loop() { plant.reset(q0, sim::DualVector::Zero()); }
  void step() {
    const sim::DualVector& tau =
        controller.torque(plant.time(), plant.measured_q(), plant.measured_qd());
    plant.step(tau);
  }
};

void BM_PlantStep(benchmark::State& state) {
  Loop loop;
  const sim::DualVector tau = loop.controller.torque(0.0, loop.q0, sim::DualVector::Zero());
  for (auto _ : state) {
    loop.plant.step(tau);
    benchmark::DoNotOptimize(loop.plant.q().data());
    if (loop.plant.time() > 0.5) loop.plant.reset(loop.q0, sim::DualVector::Zero());
  }
}
BENCHMARK(BM_PlantStep);

void BM_ControllerBetweenTicks(benchmark::State& state) {
  Loop loop;
  loop.step();  // the first call plans; the next nine (t < 10 ms) only track
  const sim::DualVector q = loop.plant.measured_q(), qd = loop.plant.measured_qd();
  for (auto _ : state) benchmark::DoNotOptimize(loop.controller.torque(0.005, q, qd).data());
}
BENCHMARK(BM_ControllerBetweenTicks);

void BM_MpcTick(benchmark::State& state) {
  Loop loop;
  for (int k = 0; k < 500; ++k) loop.step();  // into the lift, warm
  const sim::DualVector q = loop.plant.measured_q(), qd = loop.plant.measured_qd();
  double t = loop.plant.time();
  for (auto _ : state) {
    t += 0.01;  // each call crosses a tick
    benchmark::DoNotOptimize(loop.controller.torque(t, q, qd).data());
  }
}
BENCHMARK(BM_MpcTick)->Unit(benchmark::kMicrosecond);

void BM_ClosedLoopOneSecond(benchmark::State& state) {
  double simulated = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    Loop loop;
    state.ResumeTiming();
    for (int k = 0; k < 1000; ++k) loop.step();
    simulated += 1.0;
  }
  state.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClosedLoopOneSecond)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
