#pragma once
// Shared set-up of the sim tests: the home pose of both arms and a holding controller.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>

#include "conga/dynamics/data.hpp"
#include "conga/dynamics/external_wrench.hpp"
#include "conga/dynamics/rnea.hpp"
#include "conga/robots/franka_panda.hpp"
#include "conga/sim/rigid_plate_plant.hpp"

namespace conga::sim::test {

/// Both arms at the Panda's home ("ready") pose: both hands point down, 1 m apart.
inline DualVector home() {
  DualVector q;
  q << robots::franka_panda_home(), robots::franka_panda_home();
  return q;
}

/// τ = rnea(q, 0, 0, w_load) + Kp (q_ref − q) − Kd q̇: gravity of the arms and their share of the
/// plate's weight (RigidPlatePlant::load_wrenches) as feed-forward, plus a joint PD. Reads the
/// plant's measured joints. Its own dynamics workspaces, so it does not disturb the plant's.
class HoldController {
 public:
  HoldController(const RigidPlatePlant& plant, double kp, double kd)
      : data_{dynamics::Data<double, 7>(plant.model(0)), dynamics::Data<double, 7>(plant.model(1))},
        kp_(kp),
        kd_(kd) {}

  DualVector torque(const RigidPlatePlant& plant, const DualVector& q_ref) {
    const std::array<Vector6d, 2> load = plant.load_wrenches();
    const DualVector& q = plant.measured_q();
    const DualVector& qd = plant.measured_qd();
    DualVector tau;
    for (int i = 0; i < 2; ++i) {
      const dynamics::ExternalWrench<double> w{load[static_cast<std::size_t>(i)],
                                               dynamics::WrenchFrame::world_aligned};
      const Vector7d qi = q.segment<7>(7 * i);
      tau.segment<7>(7 * i) = dynamics::rnea(plant.model(i), data_[static_cast<std::size_t>(i)], qi,
                                             Vector7d::Zero(), Vector7d::Zero(), &w);
    }
    tau += kp_ * (q_ref - q) - kd_ * qd;
    return tau;
  }

 private:
  std::array<dynamics::Data<double, 7>, 2> data_;
  double kp_, kd_;
};

/// The gravity-compensated hold at home for `steps` steps after 0.2 s of settling: the plate and
/// the joints must not move (≤ 1 mm is the requirement; in fact they stay within 10 µm).
inline void expect_still_hold(int steps) {
  RigidPlatePlant plant;
  ASSERT_EQ(plant.reset(home(), DualVector::Zero()), PlantStatus::ok);
  HoldController ctl(plant, 100.0, 10.0);
  // The grasps settle under the plate's weight first: its static sag is m g / (2 k_t) ≈ 0.1 mm.
  for (int k = 0; k < 200; ++k) ASSERT_EQ(plant.step(ctl.torque(plant, home())), PlantStatus::ok);
  const Pose start = plant.plate_pose();
  const DualVector q_start = plant.q();
  double worst_plate = 0.0, worst_tilt = 0.0;
  for (int k = 0; k < steps; ++k) {
    ASSERT_EQ(plant.step(ctl.torque(plant, home())), PlantStatus::ok) << k;
    worst_plate = std::max(worst_plate, (plant.plate_pose().position - start.position).norm());
    worst_tilt = std::max(worst_tilt, plant.plate_tilt());
  }
  EXPECT_LE(worst_plate, 1e-3);
  EXPECT_LE(worst_plate, 1e-5);
  EXPECT_LE(worst_tilt, 1e-4);
  EXPECT_LE((plant.q() - q_start).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LE(plant.qd().cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(plant.time(), (200 + steps) * 0.001, 1e-12);
  EXPECT_EQ(plant.counters().steps, 200 + steps);
  EXPECT_EQ(plant.counters().saturated_steps, 0);
  EXPECT_EQ(plant.counters().position_limit_steps, 0);
  EXPECT_EQ(plant.counters().velocity_limit_steps, 0);
  // Each grasp carries half the weight: the spring stretches by m g / (2 k_t).
  const double sag = 9.81 / (2.0 * 5.0e4);
  EXPECT_NEAR(plant.grasp_error(0).translation, sag, 0.05 * sag);
  EXPECT_NEAR(plant.grasp_wrench(0).z(), -0.5 * 9.81, 1e-3);
}

}  // namespace conga::sim::test
