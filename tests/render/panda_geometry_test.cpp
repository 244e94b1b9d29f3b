#include "conga/render/panda_geometry.hpp"

#include <gtest/gtest.h>

#include "panda_dh.hpp"

namespace conga::render {
namespace {

TEST(PandaGeometry, ElevenBodiesThirteenCapsules) {
  const auto& bodies = panda_capsules();
  ASSERT_EQ(bodies.size(), 11u);
  std::size_t capsules = 0;
  for (const auto& body : bodies) capsules += body.capsules.size();
  EXPECT_EQ(capsules, 13u);
  EXPECT_EQ(bodies.front().link_name, "panda_link0");
  EXPECT_EQ(bodies.back().link_name, "panda_rightfinger");
}

TEST(PandaGeometry, SpotChecksAgainstTheReferenceTable) {
  // franka_panda.md §5
  const std::vector<Capsule> link1 = panda_capsules("panda_link1");
  ASSERT_EQ(link1.size(), 1u);
  EXPECT_EQ(link1[0].p2, Eigen::Vector3d(0, 0, -0.333));
  EXPECT_EQ(link1[0].radius, 0.09);
  const std::vector<Capsule> link5 = panda_capsules("panda_link5");
  ASSERT_EQ(link5.size(), 2u);
  EXPECT_EQ(link5[1].p1, Eigen::Vector3d(0, 0.08, -0.06));
  EXPECT_EQ(link5[1].radius, 0.055);
  const std::vector<Capsule> link7 = panda_capsules("panda_link7");
  ASSERT_EQ(link7.size(), 2u);
  EXPECT_EQ(link7[1].p1, Eigen::Vector3d(0.04354, 0.04354, 0.09));
  EXPECT_EQ(panda_capsules("panda_hand").at(0).radius, 0.05);
  EXPECT_TRUE(panda_capsules("panda_link8").empty());
}

// The test model used by the golden images reproduces the reference sheet's home pose
// (franka_panda.md §2): flange (0.30689, 0, 0.59028), TCP (0.30689, 0, 0.48688), TCP z down.
TEST(PandaGeometry, TestModelHomePoseMatchesTheReference) {
  const test::PandaPoses poses = test::panda_poses(Eigen::Isometry3d::Identity(), test::panda_home);
  EXPECT_NEAR((poses.flange.translation() - Eigen::Vector3d(0.30689, 0, 0.59028)).norm(), 0, 1e-5);
  EXPECT_NEAR((poses.tcp.translation() - Eigen::Vector3d(0.30689, 0, 0.48688)).norm(), 0, 1e-5);
  EXPECT_NEAR(poses.tcp.linear().col(2).dot(Eigen::Vector3d(0, 0, -1)), 1.0, 1e-12);
}

}  // namespace
}  // namespace conga::render
