// conga/sim/rigid_plate_plant.hpp: the ten-second gravity-compensated hold (label `long`: it takes
// a fraction of a second in a release build but over a minute under the sanitizers at -O0).
#include <gtest/gtest.h>

#include "sim/plant_fixtures.hpp"

namespace conga::sim {
namespace {

TEST(RigidPlatePlantLong, GravityCompensatedHoldKeepsArmsAndPlateStillForTenSeconds) {
  test::expect_still_hold(10000);
}

}  // namespace
}  // namespace conga::sim
