#pragma once
/// The plant interface of the simulated dual-arm torque loop: two 7-joint arms holding a plate.
///
/// Every plant (conga's own RigidPlatePlant in rigid_plate_plant.hpp, later a MuJoCo plant in a
/// compiled component) implements `Plant`, so a controller never sees which one it drives. One
/// virtual call per 1 ms step is the whole price of that.
///
/// Conventions:
///  - q = [q1; q2]: arm 1's seven joints first, then arm 2's (the column order of
///    docs/conventions.md §3); q̇ and τ likewise. Units rad, rad/s, N·m.
///  - Poses are in the world frame: a position [m] and a unit quaternion (w, x, y, z) whose
///    rotation takes the body's axes to world axes.
///  - Wrenches are world-aligned: a force [N] acting at the named point and a moment [N·m].
///  - Time starts at 0 at reset() and advances by time_step() per step(); it is kept as a step
///    count, so t = k·Δt exactly (no accumulated rounding).
///
/// The step path never throws and never allocates: failures are reported as a PlantStatus.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace conga::sim {

/// Joint count of the dual rig, and the vector of its joint values [q1; q2].
inline constexpr int dual_arm_dof = 14;
using DualVector = Eigen::Matrix<double, dual_arm_dof, 1>;

/// What a step (or a reset) reports. Only `ok` means the state advanced normally.
enum class PlantStatus : std::uint8_t {
  ok,                ///< the step was taken; the state is valid
  not_reset,         ///< step() before a successful reset(): nothing happened
  non_finite_input,  ///< a commanded torque was NaN or ±∞: the step was refused, state unchanged
  non_finite_state,  ///< reset() got a NaN/∞ state (refused), or the state became non-finite
                     ///< (latched: later steps return it without advancing)
  out_of_limits,     ///< reset() got q outside the position limits or |q̇| above the velocity
                     ///< limits: refused
  grasp_lost,        ///< a grasp broke (error beyond its break threshold) and released the plate;
                     ///< the step was taken, and every later step reports this until reset
  diverged,          ///< the state left the plant's sane range (see the plant's options):
                     ///< latched, later steps return it without advancing
};

/// A short lower-case name of a status ("ok", "grasp_lost", …), for logs and messages.
[[nodiscard]] constexpr const char* to_string(PlantStatus s) noexcept {
  switch (s) {
    case PlantStatus::ok:
      return "ok";
    case PlantStatus::not_reset:
      return "not_reset";
    case PlantStatus::non_finite_input:
      return "non_finite_input";
    case PlantStatus::non_finite_state:
      return "non_finite_state";
    case PlantStatus::out_of_limits:
      return "out_of_limits";
    case PlantStatus::grasp_lost:
      return "grasp_lost";
    case PlantStatus::diverged:
      return "diverged";
  }
  return "unknown";
}

/// A rigid pose in the world: position [m] and orientation (unit quaternion, body → world).
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

/// How far a hand's frame is from its grasp frame on the plate.
struct GraspError {
  double translation = 0.0;  ///< |p_hand − p_grasp| [m]
  double rotation = 0.0;     ///< angle of R_graspᵀ R_hand [rad], in [0, π]
};

/// Where an external disturbance acts.
enum class DisturbanceTarget : std::uint8_t {
  hand1,  ///< arm 1's end effector (force at its origin)
  hand2,  ///< arm 2's end effector
  plate,  ///< the plate (force at its centre of mass)
};

/// An external wrench over the time window [start, start + duration) [s]. Force [N] and moment
/// [N·m] in world axes; the force acts at the target's point (see DisturbanceTarget). A plant
/// rounds the window's ends to the nearest step boundary: the wrench acts during the steps
/// k = round(start/Δt) … round((start + duration)/Δt) − 1, each from k·Δt to (k + 1)·Δt.
/// Pitfall: in brace initialisation write Eigen::Vector3d::Zero() for an absent moment, not {}
/// (Eigen's default constructor leaves a vector uninitialised).
struct Disturbance {
  DisturbanceTarget target = DisturbanceTarget::plate;
  double start = 0.0;
  double duration = 0.0;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};

/// Event counters since the last reset (a step counts once however many joints were involved).
struct PlantCounters {
  long steps = 0;                 ///< steps taken
  long saturated_steps = 0;       ///< steps in which at least one torque was saturated
  long position_limit_steps = 0;  ///< steps that ended with a joint stopped at a position limit
  long velocity_limit_steps = 0;  ///< steps in which a joint velocity was held at its limit
};

/// The dual-arm plant. Implementations fix Δt (time_step()) and own all their storage.
class Plant {
 public:
  virtual ~Plant() = default;

  /// Puts the arms at (q, q̇) and the plate at rest between the hands with both grasps
  /// unstrained, time 0, counters zeroed, disturbances kept. Returns ok, or non_finite_state /
  /// out_of_limits (then the plant keeps its previous state and stays un-reset if it was).
  virtual PlantStatus reset(const DualVector& q, const DualVector& qd) = 0;

  /// Applies the commanded torques (saturated to the joint limits) for one time_step().
  virtual PlantStatus step(const DualVector& tau_commanded) = 0;

  /// The status of the last reset() or step().
  [[nodiscard]] virtual PlantStatus status() const = 0;
  /// Δt of one step [s].
  [[nodiscard]] virtual double time_step() const = 0;
  /// Simulated time since reset [s].
  [[nodiscard]] virtual double time() const = 0;

  /// True joint positions and velocities.
  [[nodiscard]] virtual const DualVector& q() const = 0;
  [[nodiscard]] virtual const DualVector& qd() const = 0;
  /// What the joint sensors read: the true values plus the plant's measurement noise (drawn once
  /// per step, so repeated calls agree).
  [[nodiscard]] virtual const DualVector& measured_q() const = 0;
  [[nodiscard]] virtual const DualVector& measured_qd() const = 0;
  /// The torques the motors applied in the last step (commanded, after saturation) [N·m].
  [[nodiscard]] virtual const DualVector& applied_torque() const = 0;

  /// Pose of the plate's frame (centre of mass; x along the hand-to-hand side, z its normal).
  [[nodiscard]] virtual Pose plate_pose() const = 0;
  /// Pose of hand i's frame (i = 0: arm 1, i = 1: arm 2), the arm's end effector.
  [[nodiscard]] virtual Pose hand_pose(int i) const = 0;
  /// Error between hand i's frame and its grasp frame on the plate.
  [[nodiscard]] virtual GraspError grasp_error(int i) const = 0;

  /// Schedules an external wrench (times relative to reset; kept across resets until
  /// clear_disturbances()). Off the control path: may allocate.
  virtual void add_disturbance(const Disturbance& disturbance) = 0;
  virtual void clear_disturbances() = 0;

  [[nodiscard]] virtual const PlantCounters& counters() const = 0;

 protected:
  Plant() = default;
  Plant(const Plant&) = default;
  Plant& operator=(const Plant&) = default;
  Plant(Plant&&) = default;
  Plant& operator=(Plant&&) = default;
};

}  // namespace conga::sim
