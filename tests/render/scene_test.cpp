#include "conga/render/scene.hpp"

#include <limits>

#include <gtest/gtest.h>

#include "panda_dh.hpp"

namespace conga::render {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

Eigen::Vector3d translation_of(const Shape& shape) {
  return shape.model.topRightCorner<3, 1>();
}

TEST(Scene, TableIsOneBoxOfTheRigSize) {
  Scene scene;
  scene.add_table();
  ASSERT_EQ(scene.shapes().size(), 1u);
  const Shape& box = scene.shapes()[0];
  EXPECT_EQ(box.kind, ShapeKind::box);
  // Unit cube [−½, ½]³ scaled to 1 × 2 × 1 and centred at (0, 0, 0.5): top face at z = 1.
  EXPECT_TRUE(box.model.isApprox(
      (Eigen::Matrix4d() << 1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1, 0.5, 0, 0, 0, 1).finished()));
  EXPECT_TRUE(scene.warnings().empty());
}

TEST(Scene, CapsuleIsOneShapeAlongTheSegment) {
  Scene scene;
  scene.add_capsule({0.1, 0, 0}, {0.1, 0.3, 0.4}, 0.05, colors::robot_final);
  ASSERT_EQ(scene.shapes().size(), 1u);
  const Shape& capsule = scene.shapes()[0];
  EXPECT_EQ(capsule.kind, ShapeKind::capsule);
  // Radius 1 about (0, 0, 0)–(0, 0, length_ratio), scaled uniformly by the radius.
  EXPECT_NEAR(capsule.length_ratio, 0.5 / 0.05, 1e-12);
  const Eigen::Vector3d end =
      (capsule.model * Eigen::Vector4d(0, 0, capsule.length_ratio, 1)).head<3>();
  EXPECT_TRUE(end.isApprox(Eigen::Vector3d(0.1, 0.3, 0.4)));
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR((capsule.model.block<3, 1>(0, axis).norm()), 0.05, 1e-12);
  }
  scene.add_capsule({1, 1, 1}, {1, 1, 1}, 0.1);  // a sphere
  EXPECT_EQ(scene.shapes()[1].length_ratio, 0.0);
}

TEST(Scene, EachPrimitiveProducesItsShapes) {
  Scene scene;
  scene.add_point({0, 0, 1});
  scene.add_point_pair({0, 0, 1}, {0, 1, 1});
  scene.add_line({0, 0, 1}, {1, 0, 0});
  scene.add_circle({0, 0, 1}, {0, 0, 2}, 0.2);
  scene.add_plane({0, 0, 1}, 1.2);
  scene.add_sphere({0, 0, 1}, 0.1);
  scene.add_frame(Eigen::Isometry3d::Identity());
  EXPECT_TRUE(scene.warnings().empty());
  std::size_t counts[6] = {};
  for (const Shape& shape : scene.shapes()) ++counts[static_cast<int>(shape.kind)];
  // spheres: point 1 + pair 2 + sphere 1 + frame origin 1
  EXPECT_EQ(counts[static_cast<int>(ShapeKind::sphere)], 5u);
  // cylinders: pair segment 1 + line 1
  EXPECT_EQ(counts[static_cast<int>(ShapeKind::cylinder)], 2u);
  // capsules: plane edges 4 + frame axes 3
  EXPECT_EQ(counts[static_cast<int>(ShapeKind::capsule)], 7u);
  EXPECT_EQ(counts[static_cast<int>(ShapeKind::torus)], 1u);
  EXPECT_EQ(counts[static_cast<int>(ShapeKind::square)], 1u);
  // Plane and its opaque edges are two objects, so the fill is blended alone.
  EXPECT_EQ(scene.object_count(), 8u);
}

TEST(Scene, CircleTorusHasTheRadiusAndNormal) {
  Scene scene;
  scene.add_circle({0.1, 0.2, 1.3}, {0, 2, 0}, 0.25);
  const Shape& torus = scene.shapes().at(0);
  EXPECT_EQ(torus.kind, ShapeKind::torus);
  EXPECT_TRUE(translation_of(torus).isApprox(Eigen::Vector3d(0.1, 0.2, 1.3)));
  EXPECT_TRUE((torus.model.block<3, 1>(0, 2).isApprox(Eigen::Vector3d(0, 0.25, 0))));
  EXPECT_NEAR(torus.tube_ratio, scene.sizes().circle_tube_radius / 0.25, 1e-15);
}

TEST(Scene, PlaneSquareSitsAtTheFootOfTheAnchor) {
  Scene scene;
  // 2z = 2.4 is the plane z = 1.2 with an unnormalised normal.
  scene.add_plane({0, 0, 2}, 2.4, {0.3, -0.2, 5.0});
  const Shape& square = scene.shapes().at(0);
  EXPECT_EQ(square.kind, ShapeKind::square);
  EXPECT_TRUE(translation_of(square).isApprox(Eigen::Vector3d(0.3, -0.2, 1.2)));
  EXPECT_TRUE(square.color.is_translucent());
  EXPECT_FALSE(scene.shapes().at(1).color.is_translucent());  // edges
}

TEST(Scene, NonFiniteOrDegenerateInputIsSkippedWithAWarning) {
  Scene scene;
  scene.add_point({nan, 0, 0});
  scene.add_point_pair({0, 0, 0}, {0, nan, 0});
  scene.add_line({0, 0, 0}, {0, 0, 0});
  scene.add_circle({0, 0, 0}, {0, 0, 1}, -1.0);
  scene.add_circle({0, 0, 0}, {0, 0, 1}, nan);
  scene.add_plane({0, 0, 0}, 1.0);
  scene.add_sphere({0, 0, 0}, 0.0);
  scene.add_capsule({0, 0, 0}, {1, 0, 0}, nan);
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad(0, 3) = nan;
  scene.add_frame(bad);
  scene.add_box(bad, {1, 1, 1}, colors::table);
  EXPECT_TRUE(scene.shapes().empty());
  ASSERT_EQ(scene.warnings().size(), 10u);
  EXPECT_NE(scene.warnings()[0].find("add_point"), std::string::npos) << scene.warnings()[0];
  EXPECT_NE(scene.warnings()[3].find("circle skipped"), std::string::npos);
  scene.clear();
  EXPECT_TRUE(scene.warnings().empty());
}

TEST(Scene, RobotWithANaNLinkPoseIsSkippedAndNamed) {
  std::vector<RobotLink> links = test::panda_links(test::rig_base1, test::panda_home);
  Scene scene;
  scene.add_robot(links, {colors::robot_final, "left arm"});
  const std::size_t shapes_of_one_panda = scene.shapes().size();
  // 13 capsules, one shape each.
  EXPECT_EQ(shapes_of_one_panda, 13u);
  links[4].pose(1, 3) = nan;
  scene.add_robot(links, {colors::robot_final, "right arm"});
  EXPECT_EQ(scene.shapes().size(), shapes_of_one_panda);
  ASSERT_EQ(scene.warnings().size(), 1u);
  EXPECT_NE(scene.warnings()[0].find("right arm"), std::string::npos) << scene.warnings()[0];
  EXPECT_NE(scene.warnings()[0].find("link 4"), std::string::npos) << scene.warnings()[0];
}

TEST(Scene, RobotWithANaNJointIsSkipped) {
  test::JointVector q = test::panda_home;
  q[2] = nan;
  Scene scene;
  scene.add_robot(test::panda_links(test::rig_base1, q), {});
  EXPECT_TRUE(scene.shapes().empty());
  EXPECT_EQ(scene.warnings().size(), 1u);
}

}  // namespace
}  // namespace conga::render
