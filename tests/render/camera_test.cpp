#include "conga/render/camera.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace conga::render {
namespace {

TEST(Camera, TargetProjectsToTheImageCentre) {
  const Camera camera = Camera::look_at({3, 1, 2}, {0.2, -0.1, 1.0});
  const auto pixel = camera.project(camera.target, 320, 240);
  ASSERT_TRUE(pixel.has_value());
  EXPECT_NEAR(pixel->x(), 160.0, 1e-9);
  EXPECT_NEAR(pixel->y(), 120.0, 1e-9);
}

TEST(Camera, ImageAxesAreRightAndDown) {
  // Looking along −x with z up: right = forward × up = (−1, 0, 0) × (0, 0, 1) = +y.
  const Camera camera = Camera::look_at({5, 0, 0}, {0, 0, 0});
  const auto centre = *camera.project({0, 0, 0}, 200, 100);
  const auto above = *camera.project({0, 0, 0.5}, 200, 100);
  const auto left_of_viewer = *camera.project({0, -0.5, 0}, 200, 100);
  EXPECT_LT(above.y(), centre.y());  // higher in the world → smaller row
  EXPECT_NEAR(above.x(), centre.x(), 1e-9);
  EXPECT_LT(left_of_viewer.x(), centre.x());  // facing −x, world −y is on the viewer's left
}

TEST(Camera, VerticalFieldOfViewSpansTheImageHeight) {
  const double half = 20.0 * std::numbers::pi / 180.0;  // 40° preset fov
  const Camera camera = Camera::look_at({0, 0, 0}, {1, 0, 0});
  const auto top_edge = *camera.project({1.0, 0.0, std::tan(half)}, 320, 240);
  EXPECT_NEAR(top_edge.y(), 0.0, 1e-9);
  const auto right_edge = *camera.project({1.0, -std::tan(half) * 320.0 / 240.0, 0.0}, 320, 240);
  EXPECT_NEAR(right_edge.x(), 320.0, 1e-9);
}

TEST(Camera, PointsBehindTheCameraDoNotProject) {
  const Camera camera = Camera::look_at({0, 0, 0}, {1, 0, 0});
  EXPECT_FALSE(camera.project({-1, 0, 0}, 10, 10).has_value());
  EXPECT_FALSE(camera.project({0.01, 0, 0}, 10, 10).has_value());  // before the near plane
  EXPECT_THROW((void)camera.project({1, 0, 0}, 0, 10), std::invalid_argument);
}

TEST(Camera, ProjectAgreesWithTheMatrices) {
  const Camera camera = Camera::preset(CameraPreset::three_quarter);
  const Eigen::Vector3d world(0.3, 0.4, 1.2);
  const Eigen::Vector4d clip =
      camera.projection_matrix(4.0 / 3.0) * camera.view_matrix() * world.homogeneous();
  const auto pixel = *camera.project(world, 640, 480);
  EXPECT_NEAR(pixel.x(), (clip.x() / clip.w() + 1.0) * 320.0, 1e-9);
  EXPECT_NEAR(pixel.y(), (1.0 - clip.y() / clip.w()) * 240.0, 1e-9);
}

TEST(Camera, EveryPresetIsValidAndSeesBothArmBases) {
  for (CameraPreset preset :
       {CameraPreset::front, CameraPreset::side, CameraPreset::top, CameraPreset::three_quarter}) {
    const Camera camera = Camera::preset(preset);
    EXPECT_NO_THROW(camera.validate());
    for (double y : {-0.5, 0.5}) {
      const auto pixel = camera.project({0.0, y, 1.0}, 320, 240);
      ASSERT_TRUE(pixel.has_value());
      EXPECT_GT(pixel->x(), 0.0);
      EXPECT_LT(pixel->x(), 320.0);
      EXPECT_GT(pixel->y(), 0.0);
      EXPECT_LT(pixel->y(), 240.0);
    }
  }
}

TEST(Camera, TopPresetPutsTheFrontOfTheTableAtTheBottom) {
  const Camera camera = Camera::preset(CameraPreset::top);
  const auto front = *camera.project({0.5, 0.0, 1.0}, 320, 240);
  const auto back = *camera.project({-0.5, 0.0, 1.0}, 320, 240);
  EXPECT_GT(front.y(), back.y());
}

TEST(Camera, DegenerateCamerasAreRejectedByName) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto message_of = [](auto&& make) -> std::string {
    try {
      make();
    } catch (const std::invalid_argument& error) {
      return error.what();
    }
    return "no exception";
  };
  EXPECT_NE(message_of([] {
              (void)Camera::look_at({1, 1, 1}, {1, 1, 1});
            }).find("coincide"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              (void)Camera::look_at({0, 0, 5}, {0, 0, 0});
            }).find("parallel"),
            std::string::npos);
  EXPECT_NE(message_of([&] {
              (void)Camera::look_at({nan, 0, 0}, {0, 0, 0});
            }).find("eye"),
            std::string::npos);
  EXPECT_NE(message_of([] {
              (void)Camera::look_at({1, 0, 0}, {0, 0, 0}, {0, 0, 1}, 180.0);
            }).find("vertical_fov_deg"),
            std::string::npos);
  Camera clip = Camera::preset(CameraPreset::front);
  clip.near_plane = 0.0;
  EXPECT_THROW(clip.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace conga::render
