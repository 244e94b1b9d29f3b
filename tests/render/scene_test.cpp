#include "conga/render/scene.hpp"

#include <limits>

#include <gtest/gtest.h>

#include "conga/algebra.hpp"
#include "conga/algebra/eigen.hpp"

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

TEST(Scene, ColoursOutsideTheUnitRangeOrNaNAreRejected) {
  Scene scene;
  scene.add_point({0, 0, 1}, Color{1.2f, 0.0f, 0.0f, 1.0f});
  scene.add_sphere({0, 0, 1}, 0.1, Color{0.5f, 0.5f, 0.5f, static_cast<float>(nan)});
  scene.add_robot(test::panda_links(test::rig_base1, test::panda_home),
                  {Color{0.5f, -0.1f, 0.5f, 1.0f}, "odd arm"});
  EXPECT_TRUE(scene.shapes().empty());
  ASSERT_EQ(scene.warnings().size(), 3u);
  EXPECT_NE(scene.warnings()[0].find("colour"), std::string::npos) << scene.warnings()[0];
  EXPECT_NE(scene.warnings()[2].find("odd arm"), std::string::npos) << scene.warnings()[2];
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

// ---- the algebra overloads draw what the Eigen interface draws for the same parameters ----

void expect_same_shapes(const Scene& a, const Scene& b, const char* what) {
  EXPECT_TRUE(a.warnings().empty())
      << what << ": " << (a.warnings().empty() ? "" : a.warnings()[0]);
  ASSERT_EQ(a.shapes().size(), b.shapes().size()) << what;
  for (std::size_t i = 0; i < a.shapes().size(); ++i) {
    EXPECT_EQ(a.shapes()[i].kind, b.shapes()[i].kind) << what << " shape " << i;
    EXPECT_LT((a.shapes()[i].model - b.shapes()[i].model).cwiseAbs().maxCoeff(), 1e-12)
        << what << " shape " << i;
    EXPECT_NEAR(a.shapes()[i].tube_ratio, b.shapes()[i].tube_ratio, 1e-12) << what;
  }
}

TEST(SceneAlgebra, PointAndPointPair) {
  Scene from_algebra, from_eigen;
  from_algebra.add(point(0.1, -0.2, 1.1));
  from_eigen.add_point({0.1, -0.2, 1.1});
  expect_same_shapes(from_algebra, from_eigen, "point");

  Scene pair_algebra, pair_eigen;
  pair_algebra.add(point_pair(point(0.0, 0.0, 1.0), point(0.3, 0.1, 1.2)));
  pair_eigen.add_point_pair({0.0, 0.0, 1.0}, {0.3, 0.1, 1.2});
  expect_same_shapes(pair_algebra, pair_eigen, "point pair");
}

TEST(SceneAlgebra, LineThroughTheFootOfTheAnchor) {
  const Line<double> L = line(std::array<double, 3>{0.0, 0.2, 1.0}, std::array<double, 3>{2, 0, 0});
  Scene from_algebra, from_eigen;
  from_algebra.add(L, colors::line, Eigen::Vector3d(0.4, 0.0, 0.0));
  from_eigen.add_line({0.4, 0.2, 1.0}, {1.0, 0.0, 0.0});
  expect_same_shapes(from_algebra, from_eigen, "line");
}

TEST(SceneAlgebra, CirclePlaneSphere) {
  const Eigen::Vector3d normal = Eigen::Vector3d(0.3, 0.2, 1.0).normalized();
  Scene circle_algebra, circle_eigen;
  circle_algebra.add(circle(std::array<double, 3>{0.1, 0.0, 1.2},
                            std::array<double, 3>{normal.x(), normal.y(), normal.z()}, 0.3));
  circle_eigen.add_circle({0.1, 0.0, 1.2}, normal, 0.3);
  expect_same_shapes(circle_algebra, circle_eigen, "circle");
  // From three points too: the circle through them has the same centre, normal and radius.
  Scene three_points;
  three_points.add(circle(point(0.4, 0.0, 1.2), point(0.1, 0.3, 1.2), point(-0.2, 0.0, 1.2)));
  Scene expected;
  expected.add_circle({0.1, 0.0, 1.2}, {0.0, 0.0, 1.0}, 0.3);
  ASSERT_EQ(three_points.shapes().size(), 1u);
  EXPECT_LT((three_points.shapes()[0].model.col(3) - expected.shapes()[0].model.col(3)).norm(),
            1e-12);
  EXPECT_NEAR(three_points.shapes()[0].model.col(0).norm(), 0.3, 1e-12);
  EXPECT_NEAR(std::abs(three_points.shapes()[0].model.col(2).normalized().z()), 1.0, 1e-12);

  Scene plane_algebra, plane_eigen;
  plane_algebra.add(plane(std::array<double, 3>{0.0, 0.2, 1.0}, 1.3), colors::plane,
                    Eigen::Vector3d(0.2, 0.0, 0.0));
  plane_eigen.add_plane({0.0, 0.2, 1.0}, 1.3, {0.2, 0.0, 0.0});
  expect_same_shapes(plane_algebra, plane_eigen, "plane");

  Scene sphere_algebra, sphere_eigen;
  sphere_algebra.add(sphere(std::array<double, 3>{0.0, 0.1, 1.0}, 0.2));
  sphere_eigen.add_sphere({0.0, 0.1, 1.0}, 0.2);
  expect_same_shapes(sphere_algebra, sphere_eigen, "sphere");
}

TEST(SceneAlgebra, FrameFromAMotor) {
  const Eigen::Quaterniond rotation(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d translation(0.2, -0.1, 1.4);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(rotation);
  pose.pretranslate(translation);
  Scene from_motor, from_isometry;
  from_motor.add_frame(motor_from_isometry(pose), 0.2);
  from_isometry.add_frame(pose, 0.2);
  expect_same_shapes(from_motor, from_isometry, "frame");
}

TEST(SceneAlgebra, ImaginaryAndDegeneratePrimitivesAreSkippedWithAWarning) {
  Scene scene;
  // e1 ∧ e2 squares to −1: a point pair with no real points.
  scene.add(PointPair<double>(vector(1.0, 0.0, 0.0) ^ vector(0.0, 1.0, 0.0)));
  // σ = c + ½(|c|² + r²) e∞ + e0 is the dual of a sphere of imaginary radius r.
  DualSphere<double> imaginary = dual_sphere(std::array<double, 3>{0.0, 0.0, 1.0}, 0.0);
  imaginary[4] += 0.5 * 0.2 * 0.2;
  scene.add(Sphere<double>(undual(imaginary)));
  scene.add(point_pair(point(0.1, 0.1, 0.1), point(0.1, 0.1, 0.1)));  // zero pair
  scene.add(Line<double>{});                                          // zero line
  EXPECT_TRUE(scene.shapes().empty());
  ASSERT_EQ(scene.warnings().size(), 4u);
  EXPECT_NE(scene.warnings()[0].find("imaginary point pair"), std::string::npos)
      << scene.warnings()[0];
  EXPECT_NE(scene.warnings()[1].find("imaginary sphere"), std::string::npos) << scene.warnings()[1];
}

}  // namespace
}  // namespace conga::render
