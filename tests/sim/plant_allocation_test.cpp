// conga/sim/rigid_plate_plant.hpp and log.hpp: after construction (and reserve), stepping the
// plant and recording samples allocate nothing — on the normal path and on every failure path.
//
// Two counters watch the heap: a replacement of the global operator new family (counts every
// std:: container and anything else that uses new), and Eigen's run-time check
// (EIGEN_RUNTIME_NO_MALLOC) with eigen_assert redefined to count instead of abort.
// This translation unit is a program of its own because the replacements are global.
#include <atomic>
#include <cstdlib>
#include <new>

namespace sim_allocation {
inline std::atomic<bool> counting{false};
inline std::atomic<long> new_calls{0};
inline std::atomic<long> eigen_refusals{0};
}  // namespace sim_allocation

#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x)                                     \
  do {                                                      \
    if (!(x)) sim_allocation::eigen_refusals.fetch_add(1); \
  } while (false)

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "conga/sim/log.hpp"
#include "conga/sim/rigid_plate_plant.hpp"
#include "sim/plant_fixtures.hpp"

namespace {
void* counted_new(std::size_t n) {
  if (sim_allocation::counting.load()) sim_allocation::new_calls.fetch_add(1);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* counted_aligned_new(std::size_t n, std::align_val_t alignment) {
  if (sim_allocation::counting.load()) sim_allocation::new_calls.fetch_add(1);
  const std::size_t a = static_cast<std::size_t>(alignment);
  if (void* p = std::aligned_alloc(a, ((n == 0 ? 1 : n) + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
}  // namespace
void* operator new(std::size_t n) {
  return counted_new(n);
}
void* operator new[](std::size_t n) {
  return counted_new(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  return counted_aligned_new(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return counted_aligned_new(n, a);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}

namespace conga::sim {
namespace {

/// Allocations (operator new calls + Eigen refusals) made while f runs.
template <class F>
long allocations_in(F&& f) {
  sim_allocation::new_calls = 0;
  sim_allocation::eigen_refusals = 0;
  Eigen::internal::set_is_malloc_allowed(false);
  sim_allocation::counting = true;
  f();
  sim_allocation::counting = false;
  Eigen::internal::set_is_malloc_allowed(true);
  return sim_allocation::new_calls.load() + sim_allocation::eigen_refusals.load();
}

TEST(PlantAllocation, TheCountersSeeAllocations) {
  EXPECT_GE(allocations_in([] { std::vector<double> v(100, 1.0); }), 1);
  EXPECT_GE(allocations_in([] { Eigen::VectorXd v(50); v.setZero(); }), 1);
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
  EXPECT_EQ(allocations_in([&] {
              EXPECT_EQ(plant.reset(test::home(), DualVector::Zero()), PlantStatus::ok);
            }),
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
