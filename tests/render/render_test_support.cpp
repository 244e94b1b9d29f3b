#include "render_test_support.hpp"

#include <cstdlib>
#include <filesystem>
#include <memory>

namespace conga::render::test {

// Mesa/LLVM keep process-lifetime allocations (driver screens, JIT state) that LeakSanitizer would
// report under the asan preset; they are not ours.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libLLVM\nleak:libOSMesa\nleak:libEGL_mesa\nleak:libgallium\nleak:swrast_dri\n"
         "leak:libglapi\nleak:libEGL\nleak:libGLdispatch\n";
}

void pin_llvmpipe() {
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);  // 0: keep the caller's choice
  setenv("LP_NUM_THREADS", "2", 0);
}

Renderer& osmesa_renderer() {
  static std::unique_ptr<Renderer> renderer = [] {
    pin_llvmpipe();
    RendererOptions options;
    options.backend = Backend::osmesa;
    return std::make_unique<Renderer>(options);
  }();
  return *renderer;
}

std::string output_dir() {
  const std::filesystem::path dir = CONGA_RENDER_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(dir);
  return dir.string();
}

namespace {
std::filesystem::path golden_path(const std::string& name) {
  return std::filesystem::path(CONGA_TEST_DATA_DIR) / "golden" / (name + ".png");
}
bool updating_goldens() {
  const char* update = std::getenv("CONGA_UPDATE_GOLDEN");
  return update != nullptr && std::string(update) == "1";
}
}  // namespace

ImageComparison compare_with_golden(const std::string& name, const Image& actual) {
  return compare_images(actual, read_png(golden_path(name)));
}

::testing::AssertionResult matches_golden(const std::string& name, const Image& actual) {
  const std::filesystem::path golden = golden_path(name);
  if (updating_goldens()) {
    write_png(actual, golden);
    std::cout << "[ golden   ] CONGA_UPDATE_GOLDEN=1: wrote " << golden << "\n";
    return ::testing::AssertionSuccess() << "re-baselined " << golden;
  }
  if (!std::filesystem::exists(golden)) {
    const std::filesystem::path written =
        std::filesystem::path(output_dir()) / (name + "_actual.png");
    write_png(actual, written);
    return ::testing::AssertionFailure()
           << "golden image " << golden << " does not exist; the rendering is in " << written
           << " — run with CONGA_UPDATE_GOLDEN=1 to create it after looking at it";
  }
  const ImageComparison comparison = compare_images(actual, read_png(golden));
  if (comparison.passed) return ::testing::AssertionSuccess() << comparison.message;
  const std::filesystem::path dir = output_dir();
  const std::filesystem::path actual_path = dir / (name + "_actual.png");
  const std::filesystem::path diff_path = dir / (name + "_diff.png");
  write_png(actual, actual_path);
  if (!comparison.diff.empty()) write_png(comparison.diff, diff_path);
  return ::testing::AssertionFailure()
         << "golden " << golden << ": " << comparison.message << "\n  actual image: " << actual_path
         << "\n  diff image:   " << diff_path
         << "\n  (re-baseline with CONGA_UPDATE_GOLDEN=1 only if the change is intended)";
}

Eigen::Matrix<double, 7, 1> to_eigen(const JointVector& q) {
  return Eigen::Map<const Eigen::Matrix<double, 7, 1>>(q.data());
}

const robots::DualArmRig<double, 7, 7>& rig() {
  static const robots::DualArmRig<double, 7, 7> instance = robots::dual_panda_rig();
  return instance;
}

Scene dual_arm_scene(const JointVector& q1, const JointVector& q2) {
  Scene scene;
  add_rig(scene, rig(), to_eigen(q1), to_eigen(q2), {arm1_color, "arm1"}, {arm2_color, "arm2"});
  return scene;
}

Camera rig_camera() {
  return Camera::preset(CameraPreset::three_quarter);
}

}  // namespace conga::render::test
