// Pixel-free checks: assertions about where things are in the picture, computed from the geometry
// and the camera, that hold for any correct renderer (no golden image involved).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "render_test_support.hpp"

namespace conga::render {
namespace {

constexpr int width = 320;
constexpr int height = 240;

// Nearest reference colour by chromaticity (r, g, b)/(r + g + b): shading scales a surface's
// colour, it hardly changes its hue.
int classify(const std::array<std::uint8_t, 4>& pixel, const std::vector<Color>& references) {
  const double sum = 1.0 + pixel[0] + pixel[1] + pixel[2];
  const Eigen::Vector3d chroma(pixel[0] / sum, pixel[1] / sum, pixel[2] / sum);
  int best = -1;
  double best_distance = 1e9;
  for (std::size_t i = 0; i < references.size(); ++i) {
    const Color& c = references[i];
    const double s = c.r + c.g + c.b;
    const double d = (chroma - Eigen::Vector3d(c.r / s, c.g / s, c.b / s)).norm();
    if (d < best_distance) best_distance = d, best = static_cast<int>(i);
  }
  return best;
}

const std::vector<Color> references = {test::arm1_color, test::arm2_color, colors::background,
                                       colors::table};

struct PixelBox {
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  void add(const Eigen::Vector2d& p) {
    x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
  }
  [[nodiscard]] bool contains(int x, int y, double margin) const {
    return x + 1 >= x0 - margin && x <= x1 + margin && y + 1 >= y0 - margin && y <= y1 + margin;
  }
};

// A conservative image-space box around a robot: the projected corners of every capsule's
// world-aligned bounding box (perspective maps the box's hull onto the corners' hull).
PixelBox projected_bounds(const std::vector<RobotLink>& links, const Camera& camera) {
  PixelBox box;
  for (const RobotLink& link : links) {
    for (const Capsule& c : link.capsules) {
      const Eigen::Vector3d p1 = link.pose * c.p1;
      const Eigen::Vector3d p2 = link.pose * c.p2;
      const Eigen::Vector3d lo = p1.cwiseMin(p2).array() - c.radius;
      const Eigen::Vector3d hi = p1.cwiseMax(p2).array() + c.radius;
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d v((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(),
                                (corner & 4) ? hi.z() : lo.z());
        const auto pixel = camera.project(v, width, height);
        EXPECT_TRUE(pixel.has_value()) << "robot crosses the near plane";
        if (pixel) box.add(*pixel);
      }
    }
  }
  return box;
}

struct Configurations {
  const char* name;
  test::JointVector q1;
  test::JointVector q2;
};

class TcpCoverage : public ::testing::TestWithParam<Configurations> {};

TEST_P(TcpCoverage, EachTcpPixelShowsItsRobotsColour) {
  const Configurations& c = GetParam();
  const Camera camera = test::rig_camera();
  const Image image =
      test::osmesa_renderer().render(test::dual_arm_scene(c.q1, c.q2), camera, width, height);
  const Eigen::Isometry3d tcp[2] = {test::panda_poses(test::rig_base1, c.q1).tcp,
                                    test::panda_poses(test::rig_base2, c.q2).tcp};
  for (int arm = 0; arm < 2; ++arm) {
    const auto pixel = camera.project(tcp[arm].translation(), width, height);
    ASSERT_TRUE(pixel.has_value());
    const int x = static_cast<int>(std::floor(pixel->x()));
    const int y = static_cast<int>(std::floor(pixel->y()));
    ASSERT_TRUE(x >= 0 && y >= 0 && x < width && y < height)
        << "TCP of arm " << arm + 1 << " outside the picture";
    const auto rgba = image.pixel(x, y);
    EXPECT_EQ(classify(rgba, references), arm)
        << c.name << ": TCP of arm " << arm + 1 << " at pixel (" << x << ", " << y
        << ") has colour " << int{rgba[0]} << "," << int{rgba[1]} << "," << int{rgba[2]};
  }
}

INSTANTIATE_TEST_SUITE_P(
    RendererGeometry,
    TcpCoverage,
    ::testing::Values(Configurations{"home", test::panda_home, test::panda_home},
                      Configurations{"config_b", test::arm1_config_b, test::arm2_config_b},
                      Configurations{"mixed", test::arm1_config_b, test::panda_home}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(RendererGeometry, MovingOneArmChangesPixelsOnlyWhereItWasOrIs) {
  const Camera camera = test::rig_camera();
  Renderer& renderer = test::osmesa_renderer();
  const Image before = renderer.render(test::dual_arm_scene(test::arm1_config_b, test::panda_home),
                                       camera, width, height);
  const Image after = renderer.render(
      test::dual_arm_scene(test::arm1_config_b, test::arm2_config_b), camera, width, height);
  const PixelBox was =
      projected_bounds(test::panda_links(test::rig_base2, test::panda_home), camera);
  const PixelBox is =
      projected_bounds(test::panda_links(test::rig_base2, test::arm2_config_b), camera);
  std::size_t changed = 0;
  std::size_t outside = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const auto a = before.pixel(x, y);
      const auto b = after.pixel(x, y);
      if (a == b) continue;
      ++changed;
      // One pixel of margin: a multisampled edge pixel is touched by a box edge inside it.
      if (!was.contains(x, y, 1.0) && !is.contains(x, y, 1.0)) {
        if (++outside <= 5) ADD_FAILURE() << "pixel (" << x << ", " << y << ") changed outside";
      }
    }
  }
  EXPECT_EQ(outside, 0u) << "of " << changed << " changed pixels";
  EXPECT_GT(changed, 500u) << "moving the arm should change a visible area";

  // The other arm's region, away from arm 2's boxes, is untouched, including arm 1's TCP.
  const auto tcp1 = *camera.project(
      test::panda_poses(test::rig_base1, test::arm1_config_b).tcp.translation(), width, height);
  ASSERT_FALSE(was.contains(static_cast<int>(tcp1.x()), static_cast<int>(tcp1.y()), 1.0) ||
               is.contains(static_cast<int>(tcp1.x()), static_cast<int>(tcp1.y()), 1.0))
      << "pick configurations whose regions do not overlap arm 1's TCP";
  EXPECT_EQ(before.pixel(static_cast<int>(tcp1.x()), static_cast<int>(tcp1.y())),
            after.pixel(static_cast<int>(tcp1.x()), static_cast<int>(tcp1.y())));
}

}  // namespace
}  // namespace conga::render
