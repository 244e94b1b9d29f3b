// Frame time of the dual-arm scene (table + two Pandas, 13 capsules each) on Mesa llvmpipe with
// LP_NUM_THREADS=2 (set here unless the caller set it). A frame is everything a video writer
// pays: draw, MSAA resolve, glReadPixels and the row flip into an Image.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <iostream>
#include <memory>

#include "conga/render.hpp"
#include "render/panda_dh.hpp"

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

Scene dual_arm_scene() {
  Scene scene;
  scene.add_table();
  scene.add_robot(test::panda_links(test::rig_base1, test::arm1_config_b),
                  {colors::robot_orange, "arm1"});
  scene.add_robot(test::panda_links(test::rig_base2, test::arm2_config_b),
                  {colors::robot_cooperative, "arm2"});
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
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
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
  scene.add_robot(test::panda_links(test::rig_base1, test::panda_home),
                  {colors::robot_initial, "arm1 initial"});
  scene.add_robot(test::panda_links(test::rig_base2, test::panda_home),
                  {colors::robot_initial, "arm2 initial"});
  const Camera camera = Camera::preset(CameraPreset::three_quarter);
  for (auto _ : state) {
    Image image = r.render(scene, camera, 320, 240);
    benchmark::DoNotOptimize(image.rgba.data());
  }
}
BENCHMARK(BM_OverlayFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

// Scene assembly alone (CPU): what changes per frame of an animation.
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
