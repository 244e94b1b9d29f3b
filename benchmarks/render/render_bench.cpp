// Frame time of the dual-arm scene (table + two Pandas, 13 capsules each) on Mesa llvmpipe with
// LP_NUM_THREADS=2 (set here unless the caller set it). A frame is everything a video writer
// pays: draw, MSAA resolve, glReadPixels and the row flip into an Image.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>
#include <memory>

#include "conga/render.hpp"
#include "conga/robots.hpp"

namespace {

using namespace conga::render;

std::unique_ptr<Renderer> renderer_with_samples[5];

Renderer& renderer(int samples) {
  auto& slot = renderer_with_samples[samples];
  if (!slot) {
    RendererOptions options;
    options.backend = Backend::osmesa;
    options.samples = samples;
    slot = std::make_unique<Renderer>(options);
  }
  return *slot;
}

const conga::robots::DualArmRig<double, 7, 7>& rig() {
  static const auto instance = conga::robots::dual_panda_rig();
  return instance;
}

// The second configuration of the golden images (tests/render/panda_dh.hpp).
Eigen::Matrix<double, 7, 1> q1() {
  return (Eigen::Matrix<double, 7, 1>() << 0.45, 0.15, -0.2, -1.9, 0.3, 2.0, 0.4).finished();
}
Eigen::Matrix<double, 7, 1> q2() {
  return (Eigen::Matrix<double, 7, 1>() << -0.5, -0.35, 0.25, -2.4, -0.2, 2.3, 1.2).finished();
}

Scene dual_arm_scene() {
  Scene scene;
  add_rig(scene, rig(), q1(), q2());
  return scene;
}

void BM_DualArmFrame(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const int height = static_cast<int>(state.range(1));
  Renderer& r = renderer(static_cast<int>(state.range(2)));
  const Scene scene = dual_arm_scene();
  const Camera camera = Camera::preset(CameraPreset::three_quarter);
  benchmark::DoNotOptimize(r.render(scene, camera, width, height));  // framebuffer set-up
  for (auto _ : state) {
    Image image = r.render(scene, camera, width, height);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DualArmFrame)
    ->ArgNames({"w", "h", "msaa"})
    ->Args({320, 240, 4})
    ->Args({1280, 720, 4})
    ->Args({320, 240, 1})
    ->Args({1280, 720, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same frame with the overlay of the paper's figures: two opaque and two translucent arms.
void BM_OverlayFrame(benchmark::State& state) {
  Renderer& r = renderer(4);
  Scene scene = dual_arm_scene();
  add_robot(scene, rig().arm1, conga::robots::franka_panda_home(),
            {colors::robot_initial, "arm1 initial"});
  add_robot(scene, rig().arm2, conga::robots::franka_panda_home(),
            {colors::robot_initial, "arm2 initial"});
  const Camera camera = Camera::preset(CameraPreset::three_quarter);
  for (auto _ : state) {
    Image image = r.render(scene, camera, 320, 240);
    benchmark::DoNotOptimize(image.rgba.data());
  }
}
BENCHMARK(BM_OverlayFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

// Scene assembly alone (CPU: forward kinematics of both arms and the shape list): what changes
// per frame of an animation.
void BM_DualArmSceneBuild(benchmark::State& state) {
  for (auto _ : state) {
    Scene scene = dual_arm_scene();
    benchmark::DoNotOptimize(scene.shapes().data());
  }
}
BENCHMARK(BM_DualArmSceneBuild)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  setenv("LP_NUM_THREADS", "2", 0);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  for (auto& slot : renderer_with_samples) slot.reset();
  return 0;
}
