// conga/mujoco/mujoco_plant.hpp: after construction, reset(), step() (pushes on a hand and on the
// plate, saturated torques) and recording samples allocate nothing — neither conga's code nor
// MuJoCo's (its mj_step works in mjData's preallocated arena).
//
// The counters of tests/common/allocation_counter.hpp watch the heap (operator new, malloc
// outside sanitizer builds — which also sees libmujoco's own malloc calls —, Eigen's run-time
// check). A program of its own: they are global.
#include "common/allocation_counter.hpp"

#include <utility>
#include <vector>

#include "conga/mujoco/mujoco_plant.hpp"
#include "conga/sim/log.hpp"
#include "conga/sim/plate_grasp_configuration.hpp"

namespace conga::mujoco {
namespace {

template <class F>
long allocations_in(F&& f) {
  return ::conga::test::traffic_of(std::forward<F>(f)).total();
}

#if defined(CONGA_TEST_COUNTS_MALLOC)
TEST(MujocoPlantAllocation, TheCountersSeeMujocosOwnAllocations) {
  const auto rig = robots::dual_panda_rig<double>();
  const MujocoPlant plant({}, rig);
  const mjModel* m = plant.mujoco().model();
  EXPECT_GE(allocations_in([&] { mj_deleteData(mj_makeData(m)); }), 1);
}
#endif

TEST(MujocoPlantAllocation, ResetSteppingAndRecordingAllocateNothing) {
  const auto rig = robots::dual_panda_rig<double>();
  const sim::DualVector q0 = sim::plate_grasp_configuration(rig);
  MujocoPlantOptions options;
  options.position_noise_std = 1e-4;
  options.velocity_noise_std = 1e-3;
  MujocoPlant plant(options, rig);
  plant.add_disturbance({sim::DisturbanceTarget::plate, 0.01, 0.02, Eigen::Vector3d(5.0, 0.0, 0.0),
                         Eigen::Vector3d::Zero()});
  plant.add_disturbance({sim::DisturbanceTarget::hand1, 0.02, 0.02, Eigen::Vector3d(0.0, 0.0, 5.0),
                         Eigen::Vector3d(0.0, 0.5, 0.0)});
  sim::SampleLog log(200);
  sim::PlantStatus status = sim::PlantStatus::not_reset;
  EXPECT_EQ(allocations_in([&] { status = plant.reset(q0, sim::DualVector::Zero()); }), 0);
  ASSERT_EQ(status, sim::PlantStatus::ok);
  sim::DualVector tau = sim::DualVector::Zero();
  tau[1] = 500.0;  // saturated
  for (int k = 0; k < 100; ++k) {
    const long n = allocations_in([&] {
      (void)plant.step(tau);
      (void)log.record(plant, 1.0);
    });
    ASSERT_EQ(n, 0) << "step " << k;
  }
  EXPECT_EQ(plant.counters().saturated_steps, 100);
}

}  // namespace
}  // namespace conga::mujoco
