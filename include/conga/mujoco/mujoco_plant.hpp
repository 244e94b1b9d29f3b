#pragma once
/// MuJoCo as a second plant of experiment D: sim::Plant on the generated dual-Panda scene
/// (mjcf.hpp), the plate held by the closed fingers through contact and friction only.
///
/// What differs from conga's RigidPlatePlant (docs/mujoco.md):
///  - the grasp is physical: the plate can slide in the fingers or fall; grasp_error() is that
///    slip (hand frame against the grasp frame fixed on the plate when reset() ended), and the
///    plate counts as dropped (grasp_lost, latched) when it exceeds the break thresholds;
///  - reset() first lets the plate settle in the closed fingers for `settle_time` with the arms
///    locked at q (the fingers are pressed shut with the grip force from the start), then sets
///    time 0; the grasp frames are taken after that settling;
///  - joint limits are MuJoCo's soft limit constraints; velocity limits are counted
///    (velocity_limit_steps), not enforced (MuJoCo has no velocity clamp);
///  - a MuJoCo warning that the accelerations went bad (mjWARN_BADQACC: MuJoCo then resets its
///    data on its own) is reported as non_finite_state and latched.
/// Construction compiles the model (throws CompileError with MuJoCo's text, or
/// std::invalid_argument for bad options); reset() and step() never throw and allocate nothing
/// (mj_step works in mjData's preallocated arena; tests/sim/mujoco_plant_allocation_test.cpp).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "conga/mujoco/mjcf.hpp"
#include "conga/mujoco/model.hpp"
#include "conga/robots/dual_panda_rig.hpp"
#include "conga/sim/plant.hpp"
#include "conga/sim/rigid_plate_plant.hpp"

namespace conga::mujoco {

struct MujocoPlantOptions {
  /// The scene (time step, plate, grasp geometry, gravity). With the plate, an all-zero
  /// scene.grasp_configuration is replaced by sim::plate_grasp_configuration(rig).
  SceneOptions scene;
  double settle_time = 0.2;         ///< plate settling in the fingers at reset, arms locked [s]
  double break_translation = 0.05;  ///< slip [m] beyond which the plate counts as dropped
  double break_rotation = 0.5;      ///< … or rotation in the hand [rad]
  double position_noise_std = 0.0;  ///< σ of the measured q [rad]
  double velocity_noise_std = 0.0;  ///< σ of the measured q̇ [rad/s]
  std::uint64_t noise_seed = 1;     ///< the noise generator restarts from this at every reset
  sim::DivergenceLimits divergence;
};

class MujocoPlant final : public sim::Plant {
 public:
  using Rig = robots::DualArmRig<double, 7, 7>;

  explicit MujocoPlant(const MujocoPlantOptions& options = {},
                       const Rig& rig = robots::dual_panda_rig<double>());

  // ---- Plant ---------------------------------------------------------------------------------
  sim::PlantStatus reset(const sim::DualVector& q, const sim::DualVector& qd) override;
  sim::PlantStatus step(const sim::DualVector& tau_commanded) override;
  [[nodiscard]] sim::PlantStatus status() const override { return status_; }
  [[nodiscard]] double time_step() const override { return options_.scene.time_step; }
  [[nodiscard]] double time() const override {
    return static_cast<double>(step_count_) * options_.scene.time_step;
  }
  [[nodiscard]] const sim::DualVector& q() const override { return q_; }
  [[nodiscard]] const sim::DualVector& qd() const override { return qd_; }
  [[nodiscard]] const sim::DualVector& measured_q() const override { return measured_q_; }
  [[nodiscard]] const sim::DualVector& measured_qd() const override { return measured_qd_; }
  [[nodiscard]] const sim::DualVector& applied_torque() const override { return tau_; }
  [[nodiscard]] sim::Pose plate_pose() const override;
  [[nodiscard]] sim::Pose hand_pose(int i) const override;
  [[nodiscard]] sim::GraspError grasp_error(int i) const override;
  void add_disturbance(const sim::Disturbance& disturbance) override;
  void clear_disturbances() override { disturbances_.clear(); }
  [[nodiscard]] const sim::PlantCounters& counters() const override { return counters_; }

  // ---- beyond the interface --------------------------------------------------------------------
  [[nodiscard]] const MujocoPlantOptions& options() const noexcept { return options_; }
  /// The compiled model and its data (read them; writing them bypasses the plant's bookkeeping).
  [[nodiscard]] const Model& mujoco() const noexcept { return model_; }
  /// Number of active contacts after the last step, and those between a finger and the plate.
  [[nodiscard]] int contacts() const noexcept { return model_.data()->ncon; }
  [[nodiscard]] int finger_plate_contacts() const;
  /// The MJCF text the model was compiled from.
  [[nodiscard]] const std::string& mjcf() const noexcept { return mjcf_; }

 private:
  struct Scheduled {
    int body = 0;
    bool at_tcp = false;  // hands: the force acts at the TCP, else at the body's centre of mass
    int arm = 0;
    long long first_step = 0;
    long long end_step = 0;
    Eigen::Matrix<double, 6, 1> wrench = Eigen::Matrix<double, 6, 1>::Zero();
  };
  void read_state();
  void measure();
  void apply_disturbances();
  [[nodiscard]] sim::PlantStatus classify_state();
  [[nodiscard]] bool bad_acceleration_warned() const;

  MujocoPlantOptions options_;
  Rig rig_;
  std::string mjcf_;
  Model model_;
  std::array<int, 14> qpos_address_{}, dof_address_{}, motor_{};
  std::array<int, 4> finger_qpos_{}, grip_{};
  std::array<int, 2> link7_{};
  int plate_body_ = -1, plate_qpos_ = -1, plate_dof_ = -1;
  bool with_plate_ = true;
  sim::DualVector lower_, upper_, velocity_limit_, effort_limit_;
  std::array<Motor<double>, 2> tool_;

  sim::DualVector q_, qd_, measured_q_, measured_qd_, tau_;
  std::array<sim::Pose, 2> hand_;
  std::array<sim::Pose, 2> grasp_offset_;  // hand TCP frame in the plate frame, set by reset()
  std::array<bool, 2> grasp_active_{false, false};
  int bad_acceleration_count_ = 0;
  unsigned long long step_count_ = 0;
  bool was_reset_ = false;
  sim::PlantStatus status_ = sim::PlantStatus::not_reset;
  sim::PlantCounters counters_;
  std::mt19937_64 noise_engine_{1};
  std::normal_distribution<double> noise_;
  std::vector<Scheduled> disturbances_;
};

}  // namespace conga::mujoco
