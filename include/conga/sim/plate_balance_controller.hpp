#pragma once
/// The controller of experiment D (paper section IV-D): model predictive control at 100 Hz
/// (iLQR on eq. 26, horizon 10, Δt = 0.01 s, state [q; q̇], control q̈) feeding an
/// inverse-dynamics torque controller at 1 kHz.
///
/// MPC costs per node (docs/sim.md gives the weights and why):
///   - eq. 24: the hands' grasp lines stay one line (L₁, L₂: the line through both TCPs at the
///     start, in each hand's frame);
///   - eq. 25 with L the z axis: the absolute frame's z axis stays vertical (the plate level);
///   - the relative motor stays at its start value (eq. 15 on M_r): eq. 24 leaves the distance
///     along the grasp line and the rotation about it free, and a real grasp has no such freedom;
///   - the absolute position follows the lift reference (a minimum-jerk rise of lift_height in
///     lift_duration), horizontally the position measured at the tick: only the height is held,
///     so a horizontal push moves the pair, one arm yielding and the other adapting;
///   - staying close to the configuration measured at the tick, a velocity penalty (heavier at the
///     terminal node) and ½uᵀRu.
/// Between MPC ticks the 1 kHz loop tracks node 0 of the plan (q, q̇ integrated exactly with the
/// planned q̈) with τ = RNEA(q, q̇, q̈_plan + K_p(q_ref − q) + K_d(q̇_ref − q̇)) per arm, the plate's
/// weight shared equally by the two hands as an external load.
///
/// Not thread-safe (it owns one CDTS workspace and one solver); no allocation per call after
/// construction. Compiled once in the conga::sim library (src/sim/plate_balance_controller.cpp):
/// the header holds no template work, so a program that uses it compiles in seconds.
#include <Eigen/Core>
#include <memory>

#include "conga/optim/ilqr_summary.hpp"
#include "conga/sim/plant.hpp"

namespace conga::robots {
template <typename T, int N1, int N2>
struct DualArmRig;
}  // namespace conga::robots

namespace conga::sim {

struct PlateBalanceParameters {
  // ---- MPC (eq. 26) -------------------------------------------------------------------------
  int horizon = 10;                  ///< running nodes
  double dt = 0.01;                  ///< MPC node spacing and tick period [s]
  int iterations_per_tick = 2;       ///< iLQR iterations per tick, warm-started
  double weight_grasp_line = 100.0;  ///< eq. 24
  double weight_level = 2000.0;      ///< eq. 25 (L = z axis)
  /// Relative motor at its start value. It must dominate the tracking terms: the MPC's model has
  /// no grasp, and a relative motion it trades for level or height is an internal strain of the
  /// stiff grasp that feeds back into both arms. At 1e3 the loop went unstable during the lift
  /// with the plant's default grasp (tilt ×3 every 0.25 s); at 1e4 the hold is level to 0.001°.
  double weight_relative = 1e4;
  double weight_position = 500.0;  ///< absolute position vs the lift reference
  double weight_stay_close = 1.0;  ///< q − q(tick): move as little as possible
  double weight_posture = 0.1;     ///< q − q_start: keeps the redundant arms' posture
  double weight_velocity = 0.05;   ///< running nodes
  double weight_terminal_velocity = 1.0;
  double control_weight = 1e-4;  ///< R = control_weight · I
  // ---- lift ---------------------------------------------------------------------------------
  double lift_height = 0.20;   ///< [m]
  double lift_start = 0.0;     ///< [s]
  double lift_duration = 2.0;  ///< [s], minimum-jerk profile
  // ---- inverse dynamics at 1 kHz ------------------------------------------------------------
  double position_gain = 400.0;  ///< K_p [1/s²]
  double velocity_gain = 40.0;   ///< K_d [1/s]
  double plate_mass = 1.0;       ///< the load the controller compensates [kg]
  double gravity = 9.81;         ///< [m/s²], world −z
};

class PlateBalanceController {
 public:
  using Rig = robots::DualArmRig<double, 7, 7>;

  /// Builds the MPC problem for the grasp at `q_start` (both hands holding the plate). Throws
  /// std::invalid_argument for a non-finite q_start or non-positive horizon, dt or iterations.
  PlateBalanceController(const Rig& rig,
                         const DualVector& q_start,
                         PlateBalanceParameters parameters = {});
  ~PlateBalanceController();
  PlateBalanceController(const PlateBalanceController&) = delete;
  PlateBalanceController& operator=(const PlateBalanceController&) = delete;

  /// Height of the absolute position above its start at time t: minimum-jerk 0 → lift_height.
  [[nodiscard]] double lift_height(double t) const noexcept;

  /// The 1 kHz call: torques for the measured state at time t (the MPC runs when t reaches its
  /// next tick). Never throws; a failed MPC solve keeps the previous plan (see last_summary()).
  const DualVector& torque(double t, const DualVector& q, const DualVector& qd);

  /// The absolute position (midpoint of the TCPs) at the CDTS workspace's current configuration
  /// (the last one the MPC evaluated).
  [[nodiscard]] Eigen::Vector3d absolute_position() const;

  [[nodiscard]] const optim::IlqrSummary& last_summary() const noexcept;
  /// Wall time of the last MPC solve [ms], and how many ticks have run.
  [[nodiscard]] double last_solve_ms() const noexcept;
  [[nodiscard]] long ticks() const noexcept;
  /// Ticks whose solve ended in bad_input or numerical_failure (the previous plan was kept).
  [[nodiscard]] long failed_ticks() const noexcept;
  [[nodiscard]] bool last_input_ok() const noexcept;
  [[nodiscard]] const PlateBalanceParameters& parameters() const noexcept;
  [[nodiscard]] const Eigen::Vector3d& start_position() const noexcept;
  /// The planned acceleration of node 0 (what the 1 kHz loop feeds forward).
  [[nodiscard]] const DualVector& planned_acceleration() const noexcept;

 private:
  struct State;  // the rig's CDTS workspace, the OCP model of eq. 26, the iLQR solver, the plan
  std::unique_ptr<State> state_;
};

}  // namespace conga::sim
