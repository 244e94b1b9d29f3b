#include "conga/render/rig.hpp"

#include <gtest/gtest.h>

#include "panda_dh.hpp"

namespace conga::render {
namespace {

TEST(Rig, TableAndBothArmsWhereTheReferenceSheetPutsThem) {
  const auto rig = robots::dual_panda_rig();
  Scene scene;
  add_rig(scene, rig, robots::franka_panda_home(), robots::franka_panda_home());
  EXPECT_TRUE(scene.warnings().empty());
  ASSERT_EQ(scene.shapes().size(), 1u + 13u + 13u);
  // franka_panda.md §6: table 1 × 2 × 1 m centred at (0, 0, 0.5).
  EXPECT_TRUE(scene.shapes()[0].model.isApprox(
      (Eigen::Matrix4d() << 1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1, 0.5, 0, 0, 0, 1).finished()));

  // Same shapes as the test's DH model on bases (0, ∓0.5, 1).
  Scene reference;
  reference.add_table();
  reference.add_robot(test::panda_links(test::rig_base1, test::panda_home),
                      {colors::robot_orange, "arm1"});
  reference.add_robot(test::panda_links(test::rig_base2, test::panda_home),
                      {colors::robot_cooperative, "arm2"});
  ASSERT_EQ(reference.shapes().size(), scene.shapes().size());
  for (std::size_t i = 0; i < scene.shapes().size(); ++i) {
    EXPECT_LT((scene.shapes()[i].model - reference.shapes()[i].model).cwiseAbs().maxCoeff(), 1e-12)
        << i;
  }
}

}  // namespace
}  // namespace conga::render
