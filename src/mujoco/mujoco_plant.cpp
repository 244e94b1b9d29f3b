#include "conga/mujoco/mujoco_plant.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "conga/algebra/eigen.hpp"
#include "conga/sim/plate_grasp_configuration.hpp"

namespace conga::mujoco {
namespace {

using sim::PlantStatus;

std::string check_options(const MujocoPlantOptions& o) {
  const auto non_negative = [](double x) { return std::isfinite(x) && x >= 0.0; };
  if (!non_negative(o.settle_time)) return "settle_time must be finite and >= 0";
  if (!(o.break_translation > 0.0) || !(o.break_rotation > 0.0))
    return "break thresholds must be > 0 (+inf: never)";
  if (!non_negative(o.position_noise_std) || !non_negative(o.velocity_noise_std))
    return "noise standard deviations must be finite and >= 0";
  const sim::DivergenceLimits& d = o.divergence;
  if (!(d.max_plate_speed > 0.0) || !(d.max_plate_angular_speed > 0.0) ||
      !(d.max_plate_distance > 0.0) || !(d.max_joint_speed > 0.0))
    return "divergence limits must be > 0";
  return {};
}

MujocoPlantOptions completed(MujocoPlantOptions o, const MujocoPlant::Rig& rig) {
  if (const std::string p = check_options(o); !p.empty())
    throw std::invalid_argument("conga::mujoco::MujocoPlant: " + p);
  if (o.scene.arms != 2)
    throw std::invalid_argument("conga::mujoco::MujocoPlant: the plant needs both arms");
  if (o.scene.with_plate && o.scene.grasp_configuration.isZero(0.0))
    o.scene.grasp_configuration = sim::plate_grasp_configuration(rig);
  return o;
}

/// Rotation angle of a unit quaternion [rad], in [0, π].
double angle_of(const Eigen::Quaterniond& q) {
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

}  // namespace

MujocoPlant::MujocoPlant(const MujocoPlantOptions& options, const Rig& rig)
    : options_(completed(options, rig)),
      rig_(rig),
      mjcf_(dual_panda_mjcf(rig_, options_.scene)),
      model_(Model::from_xml(mjcf_)) {
  const mjModel* m = model_.model();
  with_plate_ = options_.scene.with_plate;
  for (int a = 0; a < 2; ++a) {
    const std::string arm = "arm" + std::to_string(a + 1);
    const Chain<double, 7>& chain = a == 0 ? rig_.arm1 : rig_.arm2;
    for (int i = 0; i < 7; ++i) {
      const std::size_t k = static_cast<std::size_t>(7 * a + i);
      const int joint = model_.id(mjOBJ_JOINT, arm + "_joint" + std::to_string(i + 1));
      qpos_address_[k] = m->jnt_qposadr[joint];
      dof_address_[k] = m->jnt_dofadr[joint];
      motor_[k] = model_.id(mjOBJ_ACTUATOR, arm + "_motor" + std::to_string(i + 1));
    }
    lower_.segment<7>(7 * a) = chain.lower_limits();
    upper_.segment<7>(7 * a) = chain.upper_limits();
    velocity_limit_.segment<7>(7 * a) = chain.velocity_limits();
    effort_limit_.segment<7>(7 * a) = chain.effort_limits();
    link7_[static_cast<std::size_t>(a)] = model_.id(mjOBJ_BODY, arm + "_link7");
    tool_[static_cast<std::size_t>(a)] = chain.tool();
    if (options_.scene.finger_joints) {
      for (int s = 0; s < 2; ++s) {
        const std::string side = s == 0 ? "left" : "right";
        const std::size_t k = static_cast<std::size_t>(2 * a + s);
        finger_qpos_[k] = m->jnt_qposadr[model_.id(mjOBJ_JOINT, arm + "_finger_" + side)];
        grip_[k] = model_.id(mjOBJ_ACTUATOR, arm + "_grip_" + side);
      }
    }
  }
  if (with_plate_) {
    plate_body_ = model_.id(mjOBJ_BODY, "plate");
    const int free = model_.id(mjOBJ_JOINT, "plate_free");
    plate_qpos_ = m->jnt_qposadr[free];
    plate_dof_ = m->jnt_dofadr[free];
  }
  disturbances_.reserve(16);
  q_.setZero();
  qd_.setZero();
  measured_q_.setZero();
  measured_qd_.setZero();
  tau_.setZero();
}

PlantStatus MujocoPlant::reset(const sim::DualVector& q, const sim::DualVector& qd) {
  if (!q.allFinite() || !qd.allFinite()) return status_ = PlantStatus::non_finite_state;
  if ((q.array() < lower_.array()).any() || (q.array() > upper_.array()).any() ||
      (qd.array().abs() > velocity_limit_.array()).any())
    return status_ = PlantStatus::out_of_limits;
  const mjModel* m = model_.model();
  mjData* d = model_.data();
  mj_resetData(m, d);
  for (std::size_t k = 0; k < 14; ++k) d->qpos[qpos_address_[k]] = q[static_cast<Eigen::Index>(k)];
  const double opening = 0.5 * options_.scene.grasp.tab_thickness;
  if (options_.scene.finger_joints) {
    for (std::size_t k = 0; k < 4; ++k) {
      // Plate: the fingers start touching the tab; without it they start shut.
      d->qpos[finger_qpos_[k]] = with_plate_ ? opening : 0.0;
      d->ctrl[grip_[k]] = -options_.scene.grasp.grip_force;
    }
  }
  if (with_plate_) {
    const sim::Pose plate = plate_pose_at(rig_, q, options_.scene);
    for (int i = 0; i < 3; ++i) d->qpos[plate_qpos_ + i] = plate.position[i];
    d->qpos[plate_qpos_ + 3] = plate.orientation.w();
    d->qpos[plate_qpos_ + 4] = plate.orientation.x();
    d->qpos[plate_qpos_ + 5] = plate.orientation.y();
    d->qpos[plate_qpos_ + 6] = plate.orientation.z();
  }
  // The plate settles into the fingers with the arms held at q (their state is put back after
  // every step), so the run starts from a grasp in equilibrium, as RigidPlatePlant's does.
  const long settle_steps = with_plate_ ? std::lround(options_.settle_time / time_step()) : 0;
  for (long s = 0; s < settle_steps; ++s) {
    mj_step(m, d);
    for (std::size_t k = 0; k < 14; ++k) {
      d->qpos[qpos_address_[k]] = q[static_cast<Eigen::Index>(k)];
      d->qvel[dof_address_[k]] = 0.0;
    }
  }
  for (std::size_t k = 0; k < 14; ++k) d->qvel[dof_address_[k]] = qd[static_cast<Eigen::Index>(k)];
  for (std::size_t k = 0; k < 14; ++k) d->ctrl[motor_[k]] = 0.0;
  mj_forward(m, d);
  bad_acceleration_count_ = d->warning[mjWARN_BADQACC].number;
  tau_.setZero();
  step_count_ = 0;
  counters_ = {};
  read_state();
  if (!q_.allFinite() || bad_acceleration_warned()) return status_ = PlantStatus::non_finite_state;
  grasp_active_ = {with_plate_, with_plate_};
  if (with_plate_) {
    const sim::Pose plate = plate_pose();
    for (std::size_t i = 0; i < 2; ++i) {
      grasp_offset_[i].position =
          plate.orientation.conjugate() * (hand_[i].position - plate.position);
      grasp_offset_[i].orientation =
          (plate.orientation.conjugate() * hand_[i].orientation).normalized();
    }
  }
  noise_engine_.seed(options_.noise_seed);
  noise_.reset();
  measure();
  was_reset_ = true;
  return status_ = PlantStatus::ok;
}

PlantStatus MujocoPlant::step(const sim::DualVector& tau_commanded) {
  if (!was_reset_) return status_ = PlantStatus::not_reset;
  if (status_ == PlantStatus::diverged || status_ == PlantStatus::non_finite_state) return status_;
  if (!tau_commanded.allFinite()) return status_ = PlantStatus::non_finite_input;
  tau_ = tau_commanded.cwiseMin(effort_limit_).cwiseMax(-effort_limit_);
  if (tau_ != tau_commanded) ++counters_.saturated_steps;
  const mjModel* m = model_.model();
  mjData* d = model_.data();
  for (std::size_t k = 0; k < 14; ++k) d->ctrl[motor_[k]] = tau_[static_cast<Eigen::Index>(k)];
  apply_disturbances();
  mj_step(m, d);
  ++step_count_;
  ++counters_.steps;
  read_state();
  bool at_position_limit = false, over_velocity = false;
  for (int j = 0; j < sim::dual_arm_dof; ++j) {
    at_position_limit = at_position_limit || q_[j] <= lower_[j] || q_[j] >= upper_[j];
    over_velocity = over_velocity || std::abs(qd_[j]) > velocity_limit_[j];
  }
  if (at_position_limit) ++counters_.position_limit_steps;
  if (over_velocity) ++counters_.velocity_limit_steps;
  measure();
  return status_ = classify_state();
}

void MujocoPlant::read_state() {
  const mjData* d = model_.data();
  for (std::size_t k = 0; k < 14; ++k) {
    q_[static_cast<Eigen::Index>(k)] = d->qpos[qpos_address_[k]];
    qd_[static_cast<Eigen::Index>(k)] = d->qvel[dof_address_[k]];
  }
  // Hand frames from MuJoCo's link 7 pose and conga's tool offset. After mj_step, xpos/xquat
  // belong to the state before the step; mj_kinematics brings them to the new qpos.
  mj_kinematics(model_.model(), model_.data());
  for (std::size_t i = 0; i < 2; ++i) {
    const mjtNum* p = d->xpos + 3 * link7_[i];
    const mjtNum* r = d->xquat + 4 * link7_[i];
    const Eigen::Quaterniond link(r[0], r[1], r[2], r[3]);
    hand_[i].orientation = (link * to_quaternion(tool_[i])).normalized();
    hand_[i].position = Eigen::Vector3d(p[0], p[1], p[2]) + link * translation_vector(tool_[i]);
  }
}

bool MujocoPlant::bad_acceleration_warned() const {
  return model_.data()->warning[mjWARN_BADQACC].number != bad_acceleration_count_;
}

void MujocoPlant::measure() {
  measured_q_ = q_;
  measured_qd_ = qd_;
  if (options_.position_noise_std > 0.0)
    for (int j = 0; j < sim::dual_arm_dof; ++j)
      measured_q_[j] += options_.position_noise_std * noise_(noise_engine_);
  if (options_.velocity_noise_std > 0.0)
    for (int j = 0; j < sim::dual_arm_dof; ++j)
      measured_qd_[j] += options_.velocity_noise_std * noise_(noise_engine_);
}

sim::Pose MujocoPlant::plate_pose() const {
  if (!with_plate_) return {};
  const mjtNum* x = model_.data()->qpos + plate_qpos_;
  sim::Pose pose;
  pose.position = Eigen::Vector3d(x[0], x[1], x[2]);
  pose.orientation = Eigen::Quaterniond(x[3], x[4], x[5], x[6]).normalized();
  return pose;
}

sim::Pose MujocoPlant::hand_pose(int i) const {
  if (i != 0 && i != 1)
    throw std::out_of_range("conga::mujoco::MujocoPlant: hand index must be 0 or 1");
  return hand_[static_cast<std::size_t>(i)];
}

sim::GraspError MujocoPlant::grasp_error(int i) const {
  if (i != 0 && i != 1)
    throw std::out_of_range("conga::mujoco::MujocoPlant: hand index must be 0 or 1");
  if (!with_plate_) return {};
  const auto k = static_cast<std::size_t>(i);
  const sim::Pose plate = plate_pose();
  const Eigen::Vector3d grasp_position =
      plate.position + plate.orientation * grasp_offset_[k].position;
  const Eigen::Quaterniond grasp_orientation = plate.orientation * grasp_offset_[k].orientation;
  return {(hand_[k].position - grasp_position).norm(),
          angle_of(grasp_orientation.conjugate() * hand_[k].orientation)};
}

int MujocoPlant::finger_plate_contacts() const {
  const mjModel* m = model_.model();
  const mjData* d = model_.data();
  int n = 0;
  for (int c = 0; c < d->ncon; ++c) {
    const int b1 = m->geom_bodyid[d->contact[c].geom1], b2 = m->geom_bodyid[d->contact[c].geom2];
    const bool plate = b1 == plate_body_ || b2 == plate_body_;
    const int other = b1 == plate_body_ ? b2 : b1;
    // Finger bodies are the children of link 7.
    const bool finger =
        m->body_parentid[other] == link7_[0] || m->body_parentid[other] == link7_[1];
    if (plate && finger) ++n;
  }
  return n;
}

void MujocoPlant::add_disturbance(const sim::Disturbance& dist) {
  if (!dist.force.allFinite() || !dist.moment.allFinite() || !std::isfinite(dist.start) ||
      !std::isfinite(dist.duration) || dist.duration < 0.0)
    throw std::invalid_argument(
        "conga::mujoco::MujocoPlant::add_disturbance: non-finite wrench or window, or negative "
        "duration");
  Scheduled s;
  switch (dist.target) {
    case sim::DisturbanceTarget::hand1:
    case sim::DisturbanceTarget::hand2:
      s.arm = dist.target == sim::DisturbanceTarget::hand1 ? 0 : 1;
      s.body = link7_[static_cast<std::size_t>(s.arm)];
      s.at_tcp = true;
      break;
    case sim::DisturbanceTarget::plate:
      if (!with_plate_)
        throw std::invalid_argument(
            "conga::mujoco::MujocoPlant::add_disturbance: this scene has no plate");
      s.body = plate_body_;
      break;
  }
  s.first_step = std::llround(dist.start / time_step());
  s.end_step = std::llround((dist.start + dist.duration) / time_step());
  s.wrench << dist.force, dist.moment;
  disturbances_.push_back(s);
}

void MujocoPlant::apply_disturbances() {
  const mjModel* m = model_.model();
  mjData* d = model_.data();
  mju_zero(d->xfrc_applied, 6 * m->nbody);
  const auto k = static_cast<long long>(step_count_);
  for (const Scheduled& s : disturbances_) {
    if (k < s.first_step || k >= s.end_step) continue;
    // xfrc_applied is a force at the body's centre of mass and a moment (world axes): a force at
    // the TCP adds the moment (p_tcp − c) × f.
    mjtNum* w = d->xfrc_applied + 6 * s.body;
    Eigen::Vector3d moment = s.wrench.tail<3>();
    if (s.at_tcp) {
      const mjtNum* c = d->xipos + 3 * s.body;
      const Eigen::Vector3d lever =
          hand_[static_cast<std::size_t>(s.arm)].position - Eigen::Vector3d(c[0], c[1], c[2]);
      moment += lever.cross(s.wrench.head<3>());
    }
    for (int i = 0; i < 3; ++i) {
      w[i] += s.wrench[i];
      w[3 + i] += moment[i];
    }
  }
}

PlantStatus MujocoPlant::classify_state() {
  const mjData* d = model_.data();
  if (bad_acceleration_warned()) return PlantStatus::non_finite_state;
  bool finite = q_.allFinite() && qd_.allFinite();
  if (with_plate_)
    for (int i = 0; i < 13; ++i)
      finite =
          finite && std::isfinite(i < 7 ? d->qpos[plate_qpos_ + i] : d->qvel[plate_dof_ + i - 7]);
  if (!finite) return PlantStatus::non_finite_state;
  const sim::DivergenceLimits& lim = options_.divergence;
  if (qd_.cwiseAbs().maxCoeff() > lim.max_joint_speed) return PlantStatus::diverged;
  if (!with_plate_) return PlantStatus::ok;
  const Eigen::Vector3d v(d->qvel[plate_dof_], d->qvel[plate_dof_ + 1], d->qvel[plate_dof_ + 2]);
  const Eigen::Vector3d w(d->qvel[plate_dof_ + 3], d->qvel[plate_dof_ + 4],
                          d->qvel[plate_dof_ + 5]);
  if (v.norm() > lim.max_plate_speed || w.norm() > lim.max_plate_angular_speed ||
      plate_pose().position.norm() > lim.max_plate_distance)
    return PlantStatus::diverged;
  bool lost = false;
  for (std::size_t i = 0; i < 2; ++i) {
    const sim::GraspError e = grasp_error(static_cast<int>(i));
    if (e.translation > options_.break_translation || e.rotation > options_.break_rotation)
      grasp_active_[i] = false;
    lost = lost || !grasp_active_[i];
  }
  return lost ? PlantStatus::grasp_lost : PlantStatus::ok;
}

}  // namespace conga::mujoco
