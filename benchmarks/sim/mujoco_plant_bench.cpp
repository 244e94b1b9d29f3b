// The MuJoCo plant's 1 ms step (conga::mujoco): the dual-Panda scene with the plate held by the
// fingers, under the torques that hold it still, beside conga's own plant under the same torques.
#include <benchmark/benchmark.h>

#include <conga/mujoco/mujoco_plant.hpp>
#include <conga/sim/plate_balance_controller.hpp>
#include <conga/sim/plate_grasp_configuration.hpp>
#include <conga/sim/rigid_plate_plant.hpp>

namespace {

using namespace conga;

template <class PlantType, class Options>
void step_benchmark(benchmark::State& state, const Options& options) {
  const auto rig = robots::dual_panda_rig();
  const sim::DualVector q0 = sim::plate_grasp_configuration(rig);
  PlantType plant(options, rig);
  sim::PlateBalanceController controller(rig, q0);
  plant.reset(q0, sim::DualVector::Zero());
  const sim::DualVector tau = controller.torque(0.0, q0, sim::DualVector::Zero());
  for (auto _ : state) {
    plant.step(tau);
    benchmark::DoNotOptimize(plant.q().data());
    // Start again before the constant torques carry the arms far (the contacts stay engaged).
    if (plant.time() > 0.5) {
      state.PauseTiming();
      plant.reset(q0, sim::DualVector::Zero());
      state.ResumeTiming();
    }
  }
}

void BM_MujocoPlantStep(benchmark::State& state) {
  step_benchmark<mujoco::MujocoPlant>(state, mujoco::MujocoPlantOptions{});
}
BENCHMARK(BM_MujocoPlantStep)->Unit(benchmark::kMicrosecond);

void BM_RigidPlatePlantStep(benchmark::State& state) {
  step_benchmark<sim::RigidPlatePlant>(state, sim::RigidPlatePlantOptions{});
}
BENCHMARK(BM_RigidPlatePlantStep)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
