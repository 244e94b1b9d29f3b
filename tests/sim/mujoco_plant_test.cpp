// conga/mujoco/mujoco_plant.hpp: MuJoCo behind the sim::Plant interface — a gravity-compensated
// hold stays put, the plate settles and stays in the closed fingers, bad input gives a status.
#include "conga/mujoco/mujoco_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "common/sanitizer.hpp"
#include "conga/dynamics/data.hpp"
#include "conga/dynamics/external_wrench.hpp"
#include "conga/dynamics/from_chain.hpp"
#include "conga/dynamics/rnea.hpp"
#include "conga/sim/plate_grasp_configuration.hpp"

namespace conga::mujoco {
namespace {

using Vector7d = Eigen::Matrix<double, 7, 1>;

static_assert(std::is_base_of_v<sim::Plant, MujocoPlant>);

/// τ = g(q) per arm from conga's dynamics, plus (load_per_hand ≠ 0) the torques that carry a
/// vertical load [N] at each TCP.
class GravityCompensation {
 public:
  explicit GravityCompensation(const MujocoPlant::Rig& rig, double load_per_hand = 0.0)
      : models_{dynamics::model_from_chain(rig.arm1), dynamics::model_from_chain(rig.arm2)},
        data_{dynamics::Data<double, 7>(models_[0]), dynamics::Data<double, 7>(models_[1])} {
    load_.wrench.setZero();
    load_.wrench[2] = -load_per_hand;
    load_.frame = dynamics::WrenchFrame::world_aligned;
  }
  const sim::DualVector& operator()(const sim::DualVector& q) {
    for (std::size_t i = 0; i < 2; ++i) {
      const auto o = static_cast<Eigen::Index>(7 * i);
      const Vector7d qi = q.segment<7>(o);
      tau_.segment<7>(o) =
          dynamics::rnea(models_[i], data_[i], qi, Vector7d::Zero(), Vector7d::Zero(), &load_);
    }
    return tau_;
  }

 private:
  std::array<dynamics::Model<double, 7>, 2> models_;
  std::array<dynamics::Data<double, 7>, 2> data_;
  dynamics::ExternalWrench<double> load_;
  sim::DualVector tau_ = sim::DualVector::Zero();
};

TEST(MujocoPlant, AGravityCompensatedHoldStaysWithinAMillimetreOverTenSeconds) {
  CONGA_SKIP_UNDER_SANITIZERS("MujocoPlant.ThePlateSettlesInTheClosedFingersAndStaysThere");
  const auto rig = robots::dual_panda_rig<double>();
  MujocoPlantOptions options;
  options.scene.with_plate = false;
  MujocoPlant plant(options, rig);
  const sim::DualVector q0 = sim::plate_grasp_configuration(rig);
  ASSERT_EQ(plant.reset(q0, sim::DualVector::Zero()), sim::PlantStatus::ok);
  const Eigen::Vector3d start[2] = {plant.hand_pose(0).position, plant.hand_pose(1).position};
  GravityCompensation compensation(rig);
  double drift = 0.0;
  for (int k = 0; k < 10000; ++k) {
    ASSERT_EQ(plant.step(compensation(plant.q())), sim::PlantStatus::ok) << "step " << k;
    for (int i = 0; i < 2; ++i)
      drift = std::max(drift, (plant.hand_pose(i).position - start[i]).norm());
  }
  std::printf("gravity-compensated hold on MuJoCo: largest TCP drift over 10 s %.3g m\n", drift);
  EXPECT_LE(drift, 1e-3);
  EXPECT_NEAR(plant.time(), 10.0, 1e-12);
  EXPECT_EQ(plant.counters().steps, 10000);
  EXPECT_EQ(plant.counters().saturated_steps, 0);
}

TEST(MujocoPlant, ThePlateSettlesInTheClosedFingersAndStaysThere) {
  const auto rig = robots::dual_panda_rig<double>();
  MujocoPlant plant({}, rig);
  const sim::DualVector q0 = sim::plate_grasp_configuration(rig);
  ASSERT_EQ(plant.reset(q0, sim::DualVector::Zero()), sim::PlantStatus::ok);
  EXPECT_GE(plant.finger_plate_contacts(), 4);                // at least one contact per finger
  EXPECT_NEAR(plant.grasp_error(0).translation, 0.0, 1e-12);  // the grasp frames are taken here
  const sim::Pose start = plant.plate_pose();
  GravityCompensation compensation(rig, 0.5 * 9.81);
  double slip = 0.0, tilt = 0.0;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_EQ(plant.step(compensation(plant.q())), sim::PlantStatus::ok) << "step " << k;
    slip = std::max({slip, plant.grasp_error(0).translation, plant.grasp_error(1).translation});
    const Eigen::Vector3d n = plant.plate_pose().orientation * Eigen::Vector3d::UnitZ();
    tilt = std::max(tilt, std::acos(std::min(1.0, n.z())));
  }
  std::printf(
      "plate held 2 s by friction: slip %.3g m, tilt %.3g deg, plate moved %.3g m, "
      "%d finger contacts\n",
      slip, tilt * 180.0 / 3.141592653589793, (plant.plate_pose().position - start.position).norm(),
      plant.finger_plate_contacts());
  EXPECT_LE(slip, 1e-3);
  EXPECT_GE(plant.finger_plate_contacts(), 4);
}

TEST(MujocoPlant, BadInputGivesAStatusNotACrash) {
  const auto rig = robots::dual_panda_rig<double>();
  MujocoPlant plant({}, rig);
  const sim::DualVector q0 = sim::plate_grasp_configuration(rig);
  EXPECT_EQ(plant.step(sim::DualVector::Zero()), sim::PlantStatus::not_reset);
  sim::DualVector bad = q0;
  bad[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(plant.reset(bad, sim::DualVector::Zero()), sim::PlantStatus::non_finite_state);
  bad = q0;
  bad[3] = 0.5;  // joint 4's upper limit is −0.0698
  EXPECT_EQ(plant.reset(bad, sim::DualVector::Zero()), sim::PlantStatus::out_of_limits);
  ASSERT_EQ(plant.reset(q0, sim::DualVector::Zero()), sim::PlantStatus::ok);
  sim::DualVector tau = sim::DualVector::Zero();
  tau[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(plant.step(tau), sim::PlantStatus::non_finite_input);
  EXPECT_EQ(plant.time(), 0.0);
  tau[0] = 1e6;  // saturated to 87 N·m, counted
  EXPECT_EQ(plant.step(tau), sim::PlantStatus::ok);
  EXPECT_EQ(plant.applied_torque()[0], 87.0);
  EXPECT_EQ(plant.counters().saturated_steps, 1);
  EXPECT_THROW(plant.add_disturbance({sim::DisturbanceTarget::plate, 0.0, -1.0,
                                      Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}),
               std::invalid_argument);
  EXPECT_THROW((void)plant.hand_pose(2), std::out_of_range);
  MujocoPlantOptions options;
  options.scene.plate.mass = -1.0;
  EXPECT_THROW(MujocoPlant(options, rig), std::invalid_argument);
  options = {};
  options.settle_time = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(MujocoPlant(options, rig), std::invalid_argument);
}

TEST(MujocoPlant, ADroppedPlateIsReportedAsGraspLost) {
  // No grip: the plate falls out of the open hands onto the table.
  const auto rig = robots::dual_panda_rig<double>();
  MujocoPlantOptions options;
  options.scene.grasp.grip_force = 0.0;
  options.settle_time = 0.0;
  MujocoPlant plant(options, rig);
  ASSERT_EQ(plant.reset(sim::plate_grasp_configuration(rig), sim::DualVector::Zero()),
            sim::PlantStatus::ok);
  GravityCompensation compensation(rig);
  sim::PlantStatus status = sim::PlantStatus::ok;
  int k = 0;
  for (; k < 1000 && status == sim::PlantStatus::ok; ++k)
    status = plant.step(compensation(plant.q()));
  EXPECT_EQ(status, sim::PlantStatus::grasp_lost);
  EXPECT_LT(k, 1000);
  EXPECT_EQ(plant.step(compensation(plant.q())), sim::PlantStatus::grasp_lost);  // latched
}

}  // namespace
}  // namespace conga::mujoco
