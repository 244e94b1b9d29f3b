// Experiment D's loop allocates nothing per 1 kHz step and per MPC tick once warmed up: the
// controller (iLQR solve, inverse dynamics), the plant step and the sample log. A program of its
// own: the counters replace the global allocation functions.
#include "common/allocation_counter.hpp"

#include "conga/robots/dual_panda_rig.hpp"
#include "conga/sim/log.hpp"
#include "conga/sim/plate_balance_controller.hpp"
#include "conga/sim/plate_grasp_configuration.hpp"
#include "conga/sim/rigid_plate_plant.hpp"

namespace {

using namespace conga;
using conga::test::no_traffic;
using conga::test::traffic_of;

TEST(PlateBalanceAllocation, StepsAndMpcTicksAllocateNothingAfterWarmUp) {
  const auto rig = robots::dual_panda_rig();
  const sim::DualVector q0 = sim::plate_grasp_configuration(rig);
  sim::RigidPlatePlant plant({}, rig);
  sim::PlateBalanceController controller(rig, q0);
  sim::SampleLog log(2.0, plant.time_step());
  sim::Disturbance push;
  push.target = sim::DisturbanceTarget::hand2;
  push.start = 0.6;
  push.duration = 0.3;
  push.force = Eigen::Vector3d(0.0, 15.0, 0.0);
  plant.add_disturbance(push);
  ASSERT_EQ(plant.reset(q0, sim::DualVector::Zero()), sim::PlantStatus::ok);
  const auto step = [&] {
    const sim::DualVector& tau =
        controller.torque(plant.time(), plant.measured_q(), plant.measured_qd());
    plant.step(tau);
    log.record(plant);
  };
  for (int k = 0; k < 100; ++k) step();  // warm-up: ten MPC ticks
  const long ticks_before = controller.ticks();
  EXPECT_TRUE(no_traffic(traffic_of([&] {
    for (int k = 0; k < 1500; ++k) step();  // lift, the push, 150 MPC ticks
  })));
  EXPECT_EQ(controller.ticks() - ticks_before, 150);
  EXPECT_EQ(plant.status(), sim::PlantStatus::ok);
  EXPECT_EQ(controller.failed_ticks(), 0);
}

}  // namespace
