// conga/mujoco/mjcf.hpp: the generated scene compiles, holds what it should, and its Panda's
// rigid-body dynamics equal conga's (MuJoCo as an oracle: gravity torques, mass matrix and
// inverse dynamics at 50 random states agree to 1e-7).
#include "conga/mujoco/mjcf.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "conga/dynamics/crba.hpp"
#include "conga/dynamics/data.hpp"
#include "conga/dynamics/from_chain.hpp"
#include "conga/dynamics/rnea.hpp"
#include "conga/mujoco/model.hpp"
#include "conga/sim/plate_grasp_configuration.hpp"

namespace conga::mujoco {
namespace {

using Vector7d = Eigen::Matrix<double, 7, 1>;
using Matrix7d = Eigen::Matrix<double, 7, 7>;

/// The oracle's model: arm 1 alone, fingers welded shut (conga's arm_hand), no contacts.
SceneOptions single_arm() {
  SceneOptions o;
  o.arms = 1;
  o.with_plate = false;
  o.with_table = false;
  o.finger_joints = false;
  o.contacts = false;
  return o;
}

TEST(MujocoMjcf, OracleAgreesWithCongasDynamicsAtFiftyRandomStates) {
  const auto rig = robots::dual_panda_rig<double>();
  Model mj = Model::from_xml(dual_panda_mjcf(rig, single_arm()));
  const mjModel* m = mj.model();
  mjData* d = mj.data();
  ASSERT_EQ(m->nv, 7);
  ASSERT_EQ(m->nu, 7);
  dynamics::Model<double, 7> model = dynamics::model_from_chain(rig.arm1);
  model.set_gravity(Eigen::Vector3d(0.0, 0.0, -9.81));
  dynamics::Data<double, 7> data(model);

  std::mt19937_64 random(12);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Vector7d lower = rig.arm1.lower_limits(), upper = rig.arm1.upper_limits();
  const Vector7d velocity = rig.arm1.velocity_limits(),
                 acceleration = rig.arm1.acceleration_limits();
  double worst_gravity = 0.0, worst_mass = 0.0, worst_inverse = 0.0;
  for (int sample = 0; sample < 50; ++sample) {
    Vector7d q, qd, qdd;
    for (int j = 0; j < 7; ++j) {
      q[j] = lower[j] + 0.5 * (unit(random) + 1.0) * (upper[j] - lower[j]);
      qd[j] = velocity[j] * unit(random);
      qdd[j] = acceleration[j] * unit(random);
    }
    // Gravity torques: MuJoCo's bias force at rest.
    for (int j = 0; j < 7; ++j) {
      d->qpos[j] = q[j];
      d->qvel[j] = 0.0;
    }
    mj_forward(m, d);
    const Vector7d g_mujoco = Eigen::Map<const Vector7d>(d->qfrc_bias);
    const Vector7d g_conga = dynamics::gravity_torque(model, data, q);
    worst_gravity = std::max(worst_gravity, (g_mujoco - g_conga).cwiseAbs().maxCoeff());

    Eigen::Matrix<double, 7, 7, Eigen::RowMajor> M_mujoco;
    mj_fullM(m, M_mujoco.data(), d->qM);
    const Matrix7d M_conga = dynamics::mass_matrix(model, data, q);
    worst_mass = std::max(worst_mass, (Matrix7d(M_mujoco) - M_conga).cwiseAbs().maxCoeff());

    // Inverse dynamics: mj_rne with the acceleration term, τ = M q̈ + C q̇ + g.
    for (int j = 0; j < 7; ++j) d->qvel[j] = qd[j];
    mj_forward(m, d);
    for (int j = 0; j < 7; ++j) d->qacc[j] = qdd[j];
    Vector7d tau_mujoco;
    mj_rne(m, d, 1, tau_mujoco.data());
    const Vector7d tau_conga = dynamics::rnea(model, data, q, qd, qdd);
    worst_inverse = std::max(worst_inverse, (tau_mujoco - tau_conga).cwiseAbs().maxCoeff());
  }
  std::printf(
      "MuJoCo vs conga, 50 states: gravity %.3g N·m, mass matrix %.3g kg·m², inverse "
      "dynamics %.3g N·m (largest entry differences)\n",
      worst_gravity, worst_mass, worst_inverse);
  RecordProperty("worst_gravity", std::to_string(worst_gravity));
  RecordProperty("worst_mass_matrix", std::to_string(worst_mass));
  RecordProperty("worst_inverse_dynamics", std::to_string(worst_inverse));
  EXPECT_LE(worst_gravity, 1e-7);
  EXPECT_LE(worst_mass, 1e-7);
  EXPECT_LE(worst_inverse, 1e-7);
}

TEST(MujocoMjcf, TheSceneHoldsTwoArmsFingersThePlateAndTheActuators) {
  const auto rig = robots::dual_panda_rig<double>();
  SceneOptions o;
  o.grasp_configuration = sim::plate_grasp_configuration(rig);
  Model mj = Model::from_xml(dual_panda_mjcf(rig, o));
  const mjModel* m = mj.model();
  EXPECT_EQ(m->nq, 14 + 4 + 7);  // arm joints, finger slides, the plate's free joint
  EXPECT_EQ(m->nv, 14 + 4 + 6);
  EXPECT_EQ(m->nu, 14 + 4);
  EXPECT_EQ(m->neq, 2);  // the symmetric fingers of each hand
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.001);
  const int plate = mj.id(mjOBJ_BODY, "plate");
  EXPECT_DOUBLE_EQ(m->body_mass[plate], 1.0);
  const int motor = mj.id(mjOBJ_ACTUATOR, "arm2_motor5");
  EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * motor], -12.0);
  EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * motor + 1], 12.0);
  EXPECT_EQ(m->actuator_gear[6 * motor], 1.0);
  // The moving mass of one arm is conga's arm_hand mass (fingers as bodies of their own).
  double arm_mass = 0.0;
  for (int b = mj.id(mjOBJ_BODY, "arm1_link1"); b <= mj.id(mjOBJ_BODY, "arm1_finger_right"); ++b)
    arm_mass += m->body_mass[b];
  EXPECT_NEAR(arm_mass, 16.822132, 1e-9);
  // Capsules on every link: 13 per arm; the plate's box and two tabs; the table.
  int capsules = 0;
  for (int g = 0; g < m->ngeom; ++g) capsules += m->geom_type[g] == mjGEOM_CAPSULE ? 1 : 0;
  EXPECT_EQ(capsules, 26);
  EXPECT_GE(mj.id(mjOBJ_GEOM, "plate_tab1"), 0);
  EXPECT_GE(mj.id(mjOBJ_GEOM, "table"), 0);
}

TEST(MujocoMjcf, OptionsItCannotExpressAreRefused) {
  const auto rig = robots::dual_panda_rig<double>();
  SceneOptions o = single_arm();
  o.with_plate = true;
  EXPECT_THROW((void)dual_panda_mjcf(rig, o), std::invalid_argument);
  o = single_arm();
  o.arms = 3;
  EXPECT_THROW((void)dual_panda_mjcf(rig, o), std::invalid_argument);
  o = single_arm();
  o.time_step = 0.0;
  EXPECT_THROW((void)dual_panda_mjcf(rig, o), std::invalid_argument);
}

}  // namespace
}  // namespace conga::mujoco
