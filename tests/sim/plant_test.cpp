// conga/sim/plant.hpp: the plant interface and its vocabulary types.
#include "conga/sim/plant.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <type_traits>

#include "conga/sim/rigid_plate_plant.hpp"
#include "sim/plant_fixtures.hpp"

namespace conga::sim {
namespace {

static_assert(std::is_abstract_v<Plant>);
static_assert(std::has_virtual_destructor_v<Plant>);
static_assert(std::is_base_of_v<Plant, RigidPlatePlant>);
static_assert(DualVector::RowsAtCompileTime == 14 && DualVector::ColsAtCompileTime == 1);

TEST(Plant, EveryStatusHasItsOwnName) {
  std::set<std::string> names;
  for (PlantStatus s : {PlantStatus::ok, PlantStatus::not_reset, PlantStatus::non_finite_input,
                        PlantStatus::non_finite_state, PlantStatus::out_of_limits,
                        PlantStatus::grasp_lost, PlantStatus::diverged})
    names.insert(to_string(s));
  EXPECT_EQ(names.size(), 7u);
  EXPECT_STREQ(to_string(PlantStatus::ok), "ok");
  EXPECT_STREQ(to_string(PlantStatus::diverged), "diverged");
  EXPECT_STREQ(to_string(static_cast<PlantStatus>(200)), "unknown");
}

TEST(Plant, DefaultsAreNeutral) {
  const Pose p;
  EXPECT_EQ(p.position, Eigen::Vector3d::Zero());
  EXPECT_EQ(p.orientation.w(), 1.0);
  const Disturbance d;
  EXPECT_EQ(d.force, Eigen::Vector3d::Zero());
  EXPECT_EQ(d.duration, 0.0);
  const PlantCounters c;
  EXPECT_EQ(c.steps + c.saturated_steps + c.position_limit_steps + c.velocity_limit_steps, 0);
}

/// What a controller sees: only the interface.
double run_through_interface(Plant& plant, int steps) {
  EXPECT_EQ(plant.reset(test::home(), DualVector::Zero()), PlantStatus::ok);
  for (int k = 0; k < steps; ++k) EXPECT_EQ(plant.step(DualVector::Zero()), PlantStatus::ok);
  return plant.time();
}

TEST(Plant, ARigidPlatePlantIsDrivenThroughTheInterface) {
  RigidPlatePlant concrete;
  Plant& plant = concrete;
  EXPECT_EQ(plant.status(), PlantStatus::not_reset);
  EXPECT_DOUBLE_EQ(run_through_interface(plant, 25), 0.025);
  EXPECT_EQ(plant.counters().steps, 25);
  EXPECT_EQ(plant.q(), concrete.q());
  EXPECT_EQ(plant.measured_q(), plant.q());  // no noise by default
  EXPECT_EQ(plant.applied_torque(), DualVector::Zero());
  EXPECT_GT(plant.grasp_error(0).translation, 0.0);  // the plate's weight strains the grasps
  plant.add_disturbance(
      {DisturbanceTarget::hand1, 0.0, 1.0, Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero()});
  plant.clear_disturbances();
  // Time is a step count (a reset restarts it): 100 steps are 0.1 s.
  EXPECT_DOUBLE_EQ(run_through_interface(plant, 100), 0.1);
}

}  // namespace
}  // namespace conga::sim
