// conga/sim/rigid_plate_plant.hpp and log.hpp: after construction (and reserve), stepping the
// plant and recording samples allocate nothing — on the normal path and on every failure path.
//
// The counters of tests/common/allocation_counter.hpp watch the heap (operator new, malloc
// outside sanitizer builds, Eigen's run-time check). A program of its own: they are global.
#include "common/allocation_counter.hpp"

#include <limits>
#include <utility>
#include <vector>

#include "conga/sim/log.hpp"
#include "conga/sim/rigid_plate_plant.hpp"
#include "sim/plant_fixtures.hpp"

namespace conga::sim {
namespace {

/// Allocations (operator new, malloc, Eigen refusals) made while f runs.
template <class F>
long allocations_in(F&& f) {
  return ::conga::test::traffic_of(std::forward<F>(f)).total();
}

TEST(PlantAllocation, TheCountersSeeAllocations) {
  EXPECT_GE(allocations_in([] { std::vector<double> v(100, 1.0); }), 1);
  EXPECT_GE(allocations_in([] {
              Eigen::VectorXd v(50);
              v.setZero();
            }),
            1);
}

TEST(PlantAllocation, SteppingAndRecordingAllocateNothing) {
  for (const Integrator integrator :
       {Integrator::linearly_implicit_euler, Integrator::semi_implicit_euler}) {
    RigidPlatePlantOptions o;
    o.integrator = integrator;
    o.substeps = integrator == Integrator::semi_implicit_euler ? 4 : 1;
    o.position_noise_std = 1e-4;
    o.velocity_noise_std = 1e-3;
    o.friction = dynamics::FrictionModel::sigmoid;
    RigidPlatePlant plant(o);
    plant.add_disturbance({DisturbanceTarget::plate, 0.01, 0.02, Eigen::Vector3d(5.0, 0.0, 0.0),
                           Eigen::Vector3d::Zero()});
    plant.add_disturbance({DisturbanceTarget::hand1, 0.02, 0.02, Eigen::Vector3d(0.0, 0.0, 5.0),
                           Eigen::Vector3d(0.0, 0.5, 0.0)});
    ASSERT_EQ(plant.reset(test::home(), DualVector::Zero()), PlantStatus::ok);
    SampleLog log(200);
    test::HoldController ctl(plant, 100.0, 10.0);
    std::vector<DualVector> torques;
    for (int k = 0; k < 100; ++k) {
      // The controller's torques are computed outside the window (its load_wrenches uses an
      // Eigen LDLT on the stack, but keep the measurement to the plant).
      torques.push_back(ctl.torque(plant, test::home()));
      DualVector tau = torques.back();
      tau[1] = 500.0;  // saturated
      long n = allocations_in([&] {
        (void)plant.step(tau);
        (void)log.record(plant, 1.0);
      });
      ASSERT_EQ(n, 0) << "step " << k;
    }
    EXPECT_EQ(plant.status(), PlantStatus::ok);
    EXPECT_EQ(log.size(), 100u);
    EXPECT_EQ(plant.counters().saturated_steps, 100);
  }
}

TEST(PlantAllocation, FailurePathsAllocateNothing) {
  RigidPlatePlant plant;
  DualVector bad = DualVector::Zero();
  bad[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(allocations_in([&] { EXPECT_EQ(plant.step(bad), PlantStatus::not_reset); }), 0);
  EXPECT_EQ(allocations_in([&] {
              EXPECT_EQ(plant.reset(bad, DualVector::Zero()), PlantStatus::non_finite_state);
            }),
            0);
  plant.add_disturbance({DisturbanceTarget::plate, 0.0, 0.01, Eigen::Vector3d(1e6, 0.0, 0.0),
                         Eigen::Vector3d::Zero()});
  EXPECT_EQ(allocations_in(
                [&] { EXPECT_EQ(plant.reset(test::home(), DualVector::Zero()), PlantStatus::ok); }),
            0);
  EXPECT_EQ(allocations_in([&] { EXPECT_EQ(plant.step(bad), PlantStatus::non_finite_input); }), 0);
  SampleLog log(1);
  const long n = allocations_in([&] {
    PlantStatus s = PlantStatus::ok;
    for (int k = 0; k < 20 && s != PlantStatus::diverged; ++k) s = plant.step(DualVector::Zero());
    EXPECT_EQ(s, PlantStatus::diverged);
    EXPECT_EQ(plant.step(DualVector::Zero()), PlantStatus::diverged);
    (void)log.record(plant);
    EXPECT_FALSE(log.record(plant));  // full: dropped, not grown
  });
  EXPECT_EQ(n, 0);
}

}  // namespace
}  // namespace conga::sim
