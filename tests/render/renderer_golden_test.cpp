// Golden images at 320×240 (tests/data/golden/, see its README). A test here fails when the
// picture changes beyond the tolerance of compare.hpp; CONGA_UPDATE_GOLDEN=1 re-baselines.
#include <gtest/gtest.h>

#include "conga/algebra.hpp"
#include "render_test_support.hpp"

namespace conga::render {
namespace {

using test::golden_height;
using test::golden_width;

Image render_golden_size(const Scene& scene, const Camera& camera) {
  EXPECT_TRUE(scene.warnings().empty());
  return test::osmesa_renderer().render(scene, camera, golden_width, golden_height);
}

// Primitives alone, near (0, 0, 1), seen from the front-right and above.
Camera primitive_camera() {
  return Camera::look_at({1.3, -0.9, 1.7}, {0.0, 0.0, 1.0});
}

TEST(RendererGolden, Point) {
  Scene scene;
  scene.add_point({0.0, 0.0, 1.0});
  EXPECT_TRUE(
      test::matches_golden("primitive_point", render_golden_size(scene, primitive_camera())));
}

TEST(RendererGolden, PointPair) {
  Scene scene;
  scene.add_point_pair({-0.2, -0.25, 0.9}, {0.2, 0.25, 1.1});
  EXPECT_TRUE(
      test::matches_golden("primitive_point_pair", render_golden_size(scene, primitive_camera())));
}

TEST(RendererGolden, Line) {
  Scene scene;
  scene.add_line({0.0, 0.0, 1.0}, {1.0, 1.0, 0.5});
  EXPECT_TRUE(
      test::matches_golden("primitive_line", render_golden_size(scene, primitive_camera())));
}

TEST(RendererGolden, Circle) {
  Scene scene;
  scene.add_circle({0.0, 0.0, 1.0}, {0.3, 0.2, 1.0}, 0.3);
  EXPECT_TRUE(
      test::matches_golden("primitive_circle", render_golden_size(scene, primitive_camera())));
}

TEST(RendererGolden, Plane) {
  Scene scene;
  scene.add_plane({0.2, 0.0, 1.0}, 1.0, {0.0, 0.0, 1.0});
  EXPECT_TRUE(
      test::matches_golden("primitive_plane", render_golden_size(scene, primitive_camera())));
}

TEST(RendererGolden, Sphere) {
  Scene scene;
  scene.add_sphere({0.0, 0.0, 1.0}, 0.25);
  EXPECT_TRUE(
      test::matches_golden("primitive_sphere", render_golden_size(scene, primitive_camera())));
}

TEST(RendererGolden, Frame) {
  Scene scene;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  pose.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1.0, 0.5, 0.2).normalized()));
  scene.add_frame(pose, 0.35);
  EXPECT_TRUE(
      test::matches_golden("primitive_frame", render_golden_size(scene, primitive_camera())));
}

TEST(RendererGolden, OnePandaAtHome) {
  Scene scene;
  add_robot(scene, robots::franka_panda(), robots::franka_panda_home(),
            {colors::robot_final, "panda"});
  const Camera camera = Camera::look_at({1.6, -1.1, 0.9}, {0.15, 0.0, 0.42});
  EXPECT_TRUE(test::matches_golden("panda_home", render_golden_size(scene, camera)));
}

TEST(RendererGolden, DualArmAtHome) {
  EXPECT_TRUE(test::matches_golden(
      "dual_arm_home", render_golden_size(test::dual_arm_scene(test::panda_home, test::panda_home),
                                          test::rig_camera())));
}

TEST(RendererGolden, DualArmConfigurationB) {
  EXPECT_TRUE(test::matches_golden(
      "dual_arm_config_b",
      render_golden_size(test::dual_arm_scene(test::arm1_config_b, test::arm2_config_b),
                         test::rig_camera())));
}

// The paper's overlay (Fig. 3): initial configurations white and translucent, final grey, and
// the target point in red.
TEST(RendererGolden, OverlayInitialAndFinal) {
  const auto& rig = test::rig();
  const Eigen::Matrix<double, 7, 1> q1_final = test::to_eigen(test::arm1_config_b);
  Scene scene;
  add_rig(scene, rig, q1_final, test::to_eigen(test::arm2_config_b),
          {colors::robot_final, "arm1 final"}, {colors::robot_final, "arm2 final"});
  add_robot(scene, rig.arm1, robots::franka_panda_home(), {colors::robot_initial, "arm1 initial"});
  add_robot(scene, rig.arm2, robots::franka_panda_home(), {colors::robot_initial, "arm2 initial"});
  scene.add(Point<double>(apply(rig.arm1.end_effector(q1_final), point(0.0, 0.0, 0.0))));
  EXPECT_TRUE(test::matches_golden("overlay", render_golden_size(scene, test::rig_camera())));
}

// Proof that the tolerance bites: the dual-arm rig with one joint of one arm off by 0.05 rad
// must fail the comparison against the correct golden.
class WrongPose : public ::testing::TestWithParam<int> {};

TEST_P(WrongPose, FailsTheGoldenComparison) {
  const int joint = GetParam();
  test::JointVector q1 = test::arm1_config_b;
  q1[static_cast<std::size_t>(joint)] += 0.05;
  const Image wrong =
      render_golden_size(test::dual_arm_scene(q1, test::arm2_config_b), test::rig_camera());
  const ImageComparison comparison = test::compare_with_golden("dual_arm_config_b", wrong);
  std::cout << "[ wrong    ] joint " << joint + 1 << " +0.05 rad: " << comparison.message << "\n";
  EXPECT_FALSE(comparison.passed) << "joint " << joint + 1
                                  << " off by 0.05 rad passed: " << comparison.message;
}

INSTANTIATE_TEST_SUITE_P(RendererGolden,
                         WrongPose,
                         ::testing::Values(0, 1, 2, 3, 4, 5, 6),
                         [](const auto& info) { return "joint" + std::to_string(info.param + 1); });

}  // namespace
}  // namespace conga::render
