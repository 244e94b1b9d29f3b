#pragma once
/// conga's own dual-arm plant: two Pandas (conga's rigid-body dynamics) and a rigid plate held by
/// the two hands through stiff, damped 6-D grasp couplings, integrated at 1 kHz.
///
/// The model, the integrator and the limits are derived in docs/math/plant.md; in short:
///  - generalised velocity v = [q̇1; q̇2; v_P; ω_P] (20 entries: the arms' joint rates, then the
///    plate's centre-of-mass velocity and angular velocity, both in world axes);
///  - grasp i is a spring-damper between hand i's frame (the arm's end effector) and the grasp
///    frame fixed on the plate: with e_i = p_hand − p_grasp and θ_i the rotation vector of
///    R_hand R_graspᵀ, the plate exerts on the hand the world-aligned wrench (at the hand's
///    origin) w_i = −K s_i − D ξ_i, s_i = [e_i; θ_i], ξ_i = G_i v the relative twist; the plate
///    receives −w_i at the same point (so momentum is exchanged exactly);
///  - the default integrator is a linearly implicit Euler step: the grasp springs, dampers and the
///    joint-friction slope are taken at the end of the step (one 20×20 Cholesky solve), the
///    rigid-body Coriolis, gravity and gyroscopic terms at its start; positions then move with the
///    new velocities (semi-implicit). Without the plate this is exactly semi-implicit
///    (symplectic) Euler. The alternative `semi_implicit_euler` takes the grasp wrenches
///    explicitly, passes them to dynamics::forward_dynamics as the arms' external wrenches and
///    needs sub-steps (it is the cross-check of the implicit step).
///  - torques saturate at the effort limits; a joint reaching a position limit stops there
///    inelastically; joint speeds are clamped to the velocity limits.
/// The plant is compiled once in the conga::sim library (src/sim/rigid_plate_plant.cpp).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include "conga/dynamics/friction.hpp"
#include "conga/sim/plant.hpp"

namespace conga {
template <class T, int N>
class Chain;
namespace dynamics {
template <class T, int N>
class Model;
}  // namespace dynamics
namespace robots {
template <class T, int N1, int N2>
struct DualArmRig;
}  // namespace robots
}  // namespace conga

namespace conga::sim {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Vector7d = Eigen::Matrix<double, 7, 1>;

/// The plate: a homogeneous box [m, kg]. Its frame sits at the centre of mass with x along
/// `length` (the side between the hands), y along `width` and z along `thickness`.
struct PlateParameters {
  double length = 0.6;
  double width = 0.4;
  double thickness = 0.01;
  double mass = 1.0;

  /// Inertia about the centre of mass in plate axes [kg·m²]:
  /// m/12 · diag(w² + t², l² + t², l² + w²).
  [[nodiscard]] Eigen::Matrix3d inertia() const {
    const double k = mass / 12.0;
    return Eigen::Vector3d(k * (width * width + thickness * thickness),
                           k * (length * length + thickness * thickness),
                           k * (length * length + width * width))
        .asDiagonal();
  }
};

/// One grasp coupling (both hands use the same): isotropic spring-damper in translation and in
/// rotation, and the error at which the grasp slips off and releases the plate.
struct GraspParameters {
  double translational_stiffness = 5.0e4;  ///< k_t [N/m]
  double translational_damping = 300.0;    ///< d_t [N·s/m]
  double rotational_stiffness = 1.0e3;     ///< k_r [N·m/rad]
  double rotational_damping = 5.0;         ///< d_r [N·m·s/rad]
  double break_translation = 0.05;         ///< grasp released when |e| exceeds this [m]
  double break_rotation = 0.5;             ///< … or when |θ| exceeds this [rad]
};

/// The sane range of the state: outside it a step reports PlantStatus::diverged.
struct DivergenceLimits {
  double max_plate_speed = 20.0;           ///< [m/s]
  double max_plate_angular_speed = 100.0;  ///< [rad/s]
  double max_plate_distance = 10.0;        ///< of the plate's centre from the world origin [m]
  double max_joint_speed = 100.0;          ///< [rad/s] (only reachable with limits off)
};

enum class Integrator : std::uint8_t {
  linearly_implicit_euler,  ///< grasp and friction terms implicit, one solve per sub-step
  semi_implicit_euler,      ///< everything explicit (symplectic Euler); needs sub-steps
};

struct RigidPlatePlantOptions {
  double time_step = 0.001;  ///< Δt of one step() [s]
  int substeps = 1;          ///< integrator steps per step() (Δt / substeps each)
  Integrator integrator = Integrator::linearly_implicit_euler;
  bool with_plate = true;  ///< false: two free arms (plate_pose() then stays at its reset value)
  PlateParameters plate;
  GraspParameters grasp;
  /// Torque saturation, inelastic position stops and velocity clamping. Off only for analysis
  /// (e.g. measuring the integrator's energy drift on a free swing).
  bool enforce_joint_limits = true;
  /// Joint friction (dynamics/friction.hpp); the Panda's identified coefficients are used.
  dynamics::FrictionModel friction = dynamics::FrictionModel::none;
  double position_noise_std = 0.0;  ///< σ of the measured q [rad]
  double velocity_noise_std = 0.0;  ///< σ of the measured q̇ [rad/s]
  std::uint64_t noise_seed = 1;     ///< the noise generator restarts from this at every reset
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  ///< world axes [m/s²]
  DivergenceLimits divergence;

  /// Empty when the options are usable, else what is wrong.
  [[nodiscard]] std::string problem() const {
    const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
    const auto non_negative = [](double x) { return std::isfinite(x) && x >= 0.0; };
    if (!positive(time_step)) return "time_step must be finite and > 0";
    if (substeps < 1) return "substeps must be >= 1";
    if (!positive(plate.length) || !positive(plate.width) || !positive(plate.thickness) ||
        !positive(plate.mass))
      return "plate dimensions and mass must be finite and > 0";
    if (!non_negative(grasp.translational_stiffness) || !non_negative(grasp.rotational_stiffness) ||
        !non_negative(grasp.translational_damping) || !non_negative(grasp.rotational_damping))
      return "grasp stiffness and damping must be finite and >= 0";
    if (!(grasp.break_translation > 0.0) || !(grasp.break_rotation > 0.0))
      return "grasp break thresholds must be > 0 (+inf: never break)";
    if (!non_negative(position_noise_std) || !non_negative(velocity_noise_std))
      return "noise standard deviations must be finite and >= 0";
    if (!gravity.allFinite()) return "gravity must be finite";
    if (!(divergence.max_plate_speed > 0.0) || !(divergence.max_plate_angular_speed > 0.0) ||
        !(divergence.max_plate_distance > 0.0) || !(divergence.max_joint_speed > 0.0))
      return "divergence limits must be > 0";
    return {};
  }
  [[nodiscard]] bool is_valid() const { return problem().empty(); }
};

/// Energy of the whole system [J] (kinetic + gravitational + grasp springs).
struct PlantEnergy {
  double arms_kinetic = 0.0;
  double arms_potential = 0.0;
  double plate_kinetic = 0.0;
  double plate_potential = 0.0;
  double grasp_potential = 0.0;
  [[nodiscard]] double total() const {
    return arms_kinetic + arms_potential + plate_kinetic + plate_potential + grasp_potential;
  }
};

/// The wrenches the plate exerts on the two hands when it hangs at rest in rigid hands: the plate's
/// weight shared as the grasp springs share it (the static split is fixed by the stiffness ratio
/// k_r/k_t and the grasp points). World-aligned [force; moment] at each hand's origin; add them as
/// the arms' external wrenches (dynamics/external_wrench.hpp sign) to get the holding torques
/// τ = rnea(q, 0, 0, w). `active[i]` false drops grasp i (the other then carries everything; if
/// neither is active both wrenches are zero).
[[nodiscard]] std::array<Vector6d, 2> plate_load_wrenches(
    const Eigen::Vector3d& plate_center,
    double plate_mass,
    const Eigen::Vector3d& gravity,
    const std::array<Eigen::Vector3d, 2>& hand_positions,
    const GraspParameters& grasp,
    std::array<bool, 2> active = {true, true});

/// conga's own dual-Panda + plate plant (see the top of this header and docs/math/plant.md).
/// Construction builds the two arms' dynamics models from the rig and throws
/// std::invalid_argument for invalid options; afterwards reset() and step() never throw and
/// never allocate.
class RigidPlatePlant final : public Plant {
 public:
  using Rig = robots::DualArmRig<double, 7, 7>;

  /// The two Pandas of robots::dual_panda_rig().
  explicit RigidPlatePlant(const RigidPlatePlantOptions& options = {});
  RigidPlatePlant(const RigidPlatePlantOptions& options, const Rig& rig);
  ~RigidPlatePlant() override;
  RigidPlatePlant(const RigidPlatePlant&) = delete;
  RigidPlatePlant& operator=(const RigidPlatePlant&) = delete;

  // ---- Plant ---------------------------------------------------------------------------------
  PlantStatus reset(const DualVector& q, const DualVector& qd) override;
  PlantStatus step(const DualVector& tau_commanded) override;
  [[nodiscard]] PlantStatus status() const override;
  [[nodiscard]] double time_step() const override;
  [[nodiscard]] double time() const override;
  [[nodiscard]] const DualVector& q() const override;
  [[nodiscard]] const DualVector& qd() const override;
  [[nodiscard]] const DualVector& measured_q() const override;
  [[nodiscard]] const DualVector& measured_qd() const override;
  [[nodiscard]] const DualVector& applied_torque() const override;
  [[nodiscard]] Pose plate_pose() const override;
  [[nodiscard]] Pose hand_pose(int i) const override;
  [[nodiscard]] GraspError grasp_error(int i) const override;
  /// Throws std::invalid_argument for a non-finite wrench or window or a negative duration.
  void add_disturbance(const Disturbance& d) override;
  void clear_disturbances() override;
  [[nodiscard]] const PlantCounters& counters() const override;

  // ---- beyond the interface --------------------------------------------------------------------
  [[nodiscard]] const RigidPlatePlantOptions& options() const noexcept;
  /// Arm i (0 or 1; std::out_of_range otherwise) and its dynamics model.
  [[nodiscard]] const Chain<double, 7>& arm(int i) const;
  [[nodiscard]] const dynamics::Model<double, 7>& model(int i) const;
  /// Is grasp i still holding the plate?
  [[nodiscard]] bool grasp_active(int i) const;
  /// Plate velocity of the centre of mass and angular velocity, world axes.
  [[nodiscard]] const Eigen::Vector3d& plate_velocity() const noexcept;
  [[nodiscard]] const Eigen::Vector3d& plate_angular_velocity() const noexcept;
  /// Grasp i's spring deflection s_i = [e_i; θ_i] (world axes) [m, rad].
  [[nodiscard]] Vector6d grasp_deflection(int i) const;
  /// Hand i's frame in the plate frame (its grasp frame), fixed at reset.
  [[nodiscard]] Pose grasp_offset(int i) const;
  /// The wrench the plate exerts on hand i now through the grasp, −K s_i − D ξ_i (world-aligned,
  /// at the hand's origin; zero once the grasp is lost).
  [[nodiscard]] Vector6d grasp_wrench(int i) const;
  /// plate_load_wrenches() for the current plate and hand positions.
  [[nodiscard]] std::array<Vector6d, 2> load_wrenches() const;
  /// The angle between the plate's normal (its z axis) and world z [rad].
  [[nodiscard]] double plate_tilt() const;
  /// Total energy of the current state (uses the dynamics workspaces as scratch).
  [[nodiscard]] PlantEnergy energy();

 private:
  struct State;  // the arms, their dynamics workspaces, the plate and the step's scratch
  std::unique_ptr<State> state_;
};

}  // namespace conga::sim
