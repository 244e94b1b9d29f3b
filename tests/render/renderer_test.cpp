#include "conga/render/renderer.hpp"

#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "conga/render/error.hpp"
#include "render_test_support.hpp"

namespace conga::render {
namespace {

using test::osmesa_renderer;

std::array<std::uint8_t, 4> to_rgba8(Color c) {
  auto byte = [](float v) { return static_cast<std::uint8_t>(std::lround(v * 255.0f)); };
  return {byte(c.r), byte(c.g), byte(c.b), 255};
}

TEST(Renderer, LogsAndReportsLlvmpipe) {
  Renderer& renderer = osmesa_renderer();
  EXPECT_EQ(renderer.backend(), Backend::osmesa);
  EXPECT_NE(renderer.renderer_string().find("llvmpipe"), std::string::npos)
      << renderer.renderer_string();
  EXPECT_FALSE(renderer.version_string().empty());
  EXPECT_EQ(renderer.samples(), 4);
}

TEST(Renderer, RejectsZeroNegativeAndHugeSizes) {
  Renderer& renderer = osmesa_renderer();
  const Scene scene;
  const Camera camera = Camera::preset(CameraPreset::front);
  for (auto [w, h] : {std::pair{0, 240}, {320, 0}, {-5, 10}, {8193, 100}, {100, 100000}}) {
    try {
      (void)renderer.render(scene, camera, w, h);
      ADD_FAILURE() << w << "x" << h << " accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(std::to_string(w) + "x" + std::to_string(h)),
                std::string::npos)
          << error.what();
    }
  }
  EXPECT_NO_THROW((void)renderer.render(scene, camera, 1, 1));
}

TEST(Renderer, AMovedFromRendererGivesAClearError) {
  // Regression (issue 17): render() on a moved-from Renderer dereferenced null.
  test::pin_llvmpipe();
  RendererOptions options;
  options.backend = Backend::osmesa;
  options.log_renderer = false;
  Renderer original(options);
  Renderer moved(std::move(original));
  const Camera camera = Camera::preset(CameraPreset::front);
  try {
    (void)original.render(Scene(), camera, 8, 8);  // NOLINT(bugprone-use-after-move): the point
    ADD_FAILURE() << "no exception";
  } catch (const std::logic_error& error) {
    EXPECT_NE(std::string(error.what()).find("moved from"), std::string::npos) << error.what();
  }
  EXPECT_EQ(original.renderer_string(), "");
  EXPECT_EQ(original.samples(), 0);
  EXPECT_EQ(moved.render(Scene(), camera, 8, 8).width, 8);
}

TEST(Renderer, RejectsAnInvalidCamera) {
  Camera camera = Camera::preset(CameraPreset::front);
  camera.target = camera.eye;
  EXPECT_THROW((void)osmesa_renderer().render(Scene(), camera, 32, 32), std::invalid_argument);
}

TEST(Renderer, EmptySceneIsTheBackground) {
  const Image image =
      osmesa_renderer().render(Scene(), Camera::preset(CameraPreset::front), 64, 48);
  ASSERT_EQ(image.width, 64);
  ASSERT_EQ(image.height, 48);
  const auto expected = to_rgba8(colors::background);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) ASSERT_EQ(image.pixel(x, y), expected) << x << "," << y;
  }
}

TEST(Renderer, ImageIsTopRowFirst) {
  // A box filling the lower half of the view must land in the image's bottom rows.
  Scene scene;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0, 0, -1);
  scene.add_box(pose, {0.5, 10, 2}, colors::table);
  const Camera camera = Camera::look_at({5, 0, 0}, {0, 0, 0});
  const Image image = osmesa_renderer().render(scene, camera, 40, 40);
  const auto background = to_rgba8(colors::background);
  EXPECT_EQ(image.pixel(20, 2), background);
  EXPECT_NE(image.pixel(20, 37), background);
}

TEST(Renderer, RenderingIsDeterministic) {
  const Scene scene = test::dual_arm_scene(test::arm1_config_b, test::arm2_config_b);
  const Camera camera = test::rig_camera();
  const Image first = osmesa_renderer().render(scene, camera, 320, 240);
  const Image second = osmesa_renderer().render(scene, camera, 320, 240);
  EXPECT_EQ(first.rgba, second.rgba) << "same renderer, same scene, two renders";
  RendererOptions options;
  options.backend = Backend::osmesa;
  options.log_renderer = false;
  Renderer fresh(options);
  EXPECT_EQ(fresh.render(scene, camera, 320, 240).rgba, first.rgba) << "a second renderer";
}

TEST(Renderer, SizeChangesBetweenFrames) {
  const Scene scene = test::dual_arm_scene(test::panda_home, test::panda_home);
  const Camera camera = test::rig_camera();
  const Image small = osmesa_renderer().render(scene, camera, 100, 50);
  const Image large = osmesa_renderer().render(scene, camera, 1280, 720);
  const Image again = osmesa_renderer().render(scene, camera, 100, 50);
  EXPECT_EQ(large.width, 1280);
  EXPECT_EQ(small.rgba, again.rgba);
}

TEST(Renderer, WithoutMultisamplingToo) {
  RendererOptions options;
  options.backend = Backend::osmesa;
  options.samples = 1;
  options.log_renderer = false;
  Renderer renderer(options);
  EXPECT_EQ(renderer.samples(), 1);
  const Scene scene = test::dual_arm_scene(test::panda_home, test::panda_home);
  const Image aliased = renderer.render(scene, test::rig_camera(), 320, 240);
  const Image smooth = osmesa_renderer().render(scene, test::rig_camera(), 320, 240);
  // Same picture, different edges: far from identical pixel-wise, but close on the whole.
  const ImageComparison comparison = compare_images(aliased, smooth);
  EXPECT_LT(static_cast<double>(comparison.pixels_over) / comparison.pixel_count, 0.05)
      << comparison.message;
}

TEST(Renderer, ANaNPoseSkipsThatRobotAndSaysSo) {
  test::JointVector broken = test::arm2_config_b;
  broken[3] = std::numeric_limits<double>::quiet_NaN();
  Scene with_nan;
  with_nan.add_table();
  with_nan.add_robot(test::panda_links(test::rig_base1, test::arm1_config_b),
                     {test::arm1_color, "arm1"});
  with_nan.add_robot(test::panda_links(test::rig_base2, broken), {test::arm2_color, "arm2"});
  ASSERT_EQ(with_nan.warnings().size(), 1u);
  EXPECT_NE(with_nan.warnings()[0].find("arm2"), std::string::npos) << with_nan.warnings()[0];

  Scene without;
  without.add_table();
  without.add_robot(test::panda_links(test::rig_base1, test::arm1_config_b),
                    {test::arm1_color, "arm1"});
  const Camera camera = test::rig_camera();
  EXPECT_EQ(osmesa_renderer().render(with_nan, camera, 160, 120).rgba,
            osmesa_renderer().render(without, camera, 160, 120).rgba);
}

TEST(Renderer, TranslucentRobotShowsWhatIsBehindIt) {
  // Arm 2 seen from the side (−y) stands behind arm 1; making arm 1 translucent reveals it.
  const Camera side = Camera::preset(CameraPreset::side);
  auto scene_with = [](Color arm1) {
    Scene scene;
    scene.add_robot(test::panda_links(test::rig_base2, test::panda_home), {test::arm2_color, "2"});
    scene.add_robot(test::panda_links(test::rig_base1, test::panda_home), {arm1, "1"});
    return scene;
  };
  const Image opaque = osmesa_renderer().render(scene_with(colors::robot_final), side, 160, 120);
  const Image glass =
      osmesa_renderer().render(scene_with(colors::robot_final.with_alpha(0.4f)), side, 160, 120);
  const auto pixel = *side.project(test::rig_base1 * Eigen::Vector3d(0, 0, 0.2), 160, 120);
  const auto o = opaque.pixel(static_cast<int>(pixel.x()), static_cast<int>(pixel.y()));
  const auto g = glass.pixel(static_cast<int>(pixel.x()), static_cast<int>(pixel.y()));
  EXPECT_LT(int{o[2]} - int{o[0]}, 10) << "opaque grey arm in front";
  EXPECT_GT(int{g[2]} - int{g[0]}, 30) << "blue arm seen through the translucent grey one";
}

TEST(Renderer, EglRendersTheSamePictureOrSkips) {
  if (!backend_compiled_in(Backend::egl)) GTEST_SKIP() << "EGL back-end not compiled in";
  test::pin_llvmpipe();
  RendererOptions options;
  options.backend = Backend::egl;
  std::unique_ptr<Renderer> egl;
  try {
    egl = std::make_unique<Renderer>(options);
  } catch (const ContextError& error) {
    GTEST_SKIP() << "no EGL device here: " << error.what();
  }
  EXPECT_EQ(egl->backend(), Backend::egl);
  const Scene scene = test::dual_arm_scene(test::arm1_config_b, test::arm2_config_b);
  const Image from_egl = egl->render(scene, test::rig_camera(), 320, 240);
  const Image from_osmesa = osmesa_renderer().render(scene, test::rig_camera(), 320, 240);
  const ImageComparison comparison = compare_images(from_egl, from_osmesa);
  EXPECT_TRUE(comparison.passed) << comparison.message;
  // Read-only comparison: the EGL picture never re-baselines the golden.
  const ImageComparison golden = test::compare_with_golden("dual_arm_config_b", from_egl);
  EXPECT_TRUE(golden.passed) << golden.message;
}

}  // namespace
}  // namespace conga::render
