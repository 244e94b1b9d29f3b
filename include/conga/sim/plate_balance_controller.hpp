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
/// construction.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "conga/algebra.hpp"
#include "conga/cdts/absolute_line_residual.hpp"
#include "conga/cdts/dual_arm.hpp"
#include "conga/cdts/line_alignment_residual.hpp"
#include "conga/cdts/motor_target_residual.hpp"
#include "conga/cdts/residual.hpp"
#include "conga/dynamics/data.hpp"
#include "conga/dynamics/external_wrench.hpp"
#include "conga/dynamics/from_chain.hpp"
#include "conga/dynamics/rnea.hpp"
#include "conga/optim/ilqr.hpp"
#include "conga/robots/dual_panda_rig.hpp"
#include "conga/sim/plant.hpp"

namespace conga::sim {

struct PlateBalanceParameters {
  // ---- MPC (eq. 26) -------------------------------------------------------------------------
  int horizon = 10;              ///< running nodes
  double dt = 0.01;              ///< MPC node spacing and tick period [s]
  int iterations_per_tick = 2;   ///< iLQR iterations per tick, warm-started
  double weight_grasp_line = 100.0;     ///< eq. 24
  double weight_level = 2000.0;         ///< eq. 25 (L = z axis)
  /// Relative motor at its start value. It must dominate the tracking terms: the MPC's model has
  /// no grasp, and a relative motion it trades for level or height is an internal strain of the
  /// stiff grasp that feeds back into both arms. At 1e3 the loop went unstable during the lift
  /// with the plant's default grasp (tilt ×3 every 0.25 s); at 1e4 the hold is level to 0.001°.
  double weight_relative = 1e4;
  double weight_position = 500.0;       ///< absolute position vs the lift reference
  double weight_stay_close = 1.0;       ///< q − q(tick): move as little as possible
  double weight_posture = 0.1;          ///< q − q_start: keeps the redundant arms' posture
  double weight_velocity = 0.05;        ///< running nodes
  double weight_terminal_velocity = 1.0;
  double control_weight = 1e-4;         ///< R = control_weight · I
  // ---- lift ---------------------------------------------------------------------------------
  double lift_height = 0.20;    ///< [m]
  double lift_start = 0.0;      ///< [s]
  double lift_duration = 2.0;   ///< [s], minimum-jerk profile
  // ---- inverse dynamics at 1 kHz ------------------------------------------------------------
  double position_gain = 400.0;  ///< K_p [1/s²]
  double velocity_gain = 40.0;   ///< K_d [1/s]
  double plate_mass = 1.0;       ///< the load the controller compensates [kg]
  double gravity = 9.81;         ///< [m/s²], world −z
};

class PlateBalanceController {
 public:
  using Rig = robots::DualArmRig<double, 7, 7>;
  using Model = optim::OcpModel<14, 28, 14>;
  using Solver = optim::IlqrSolver<14, 28, 14>;
  using State = optim::Vector<28>;
  using Configuration = optim::Vector<14>;

  /// Builds the MPC problem for the grasp at `q_start` (both hands holding the plate).
  PlateBalanceController(const Rig& rig,
                         const DualVector& q_start,
                         PlateBalanceParameters parameters = {})
      : parameters_(parameters),
        system_(rig.arm1, rig.arm2),
        workspace_(cdts::make_workspace(system_)),
        arm_models_{dynamics::model_from_chain(rig.arm1), dynamics::model_from_chain(rig.arm2)},
        arm_data_{dynamics::Data<double, 7>(arm_models_[0]), dynamics::Data<double, 7>(arm_models_[1])},
        model_(parameters.horizon, optim::DoubleIntegrator{parameters.dt}),
        solver_(mpc_options(parameters)) {
    if (!q_start.allFinite())
      throw std::invalid_argument("conga::sim::PlateBalanceController: q_start is not finite");
    if (parameters.horizon < 1 || !(parameters.dt > 0.0) || parameters.iterations_per_tick < 1)
      throw std::invalid_argument(
          "conga::sim::PlateBalanceController: horizon, dt and iterations_per_tick must be "
          "positive");
    workspace_->set_configuration(q_start);
    const Motor<double> M1 = workspace_->motor1(), M2 = workspace_->motor2();
    const auto p1 = position(apply(M1, point(0.0, 0.0, 0.0)));
    const auto p2 = position(apply(M2, point(0.0, 0.0, 0.0)));
    const Line<double> grasp_world = line(point(p1[0], p1[1], p1[2]), point(p2[0], p2[1], p2[2]));
    start_position_ = absolute_position();
    q_reference_ = q_start;
    position_reference_ = start_position_;

    const PlateBalanceParameters& p = parameters_;
    model_.add_configuration_residual(
        cdts::LineAlignmentResidual(workspace_, apply(reverse(M1), grasp_world),
                                    apply(reverse(M2), grasp_world)),
        optim::NodeWeights{p.weight_grasp_line, p.weight_grasp_line}, "eq. 24 grasp line");
    model_.add_configuration_residual(
        cdts::AbsoluteLineResidual(workspace_,
                                   line(std::array{0.0, 0.0, 0.0}, std::array{0.0, 0.0, 1.0})),
        optim::NodeWeights{p.weight_level, p.weight_level}, "eq. 25 level");
    model_.add_configuration_residual(
        cdts::MotorTargetResidual(workspace_, cdts::Motion::relative,
                                  workspace_->relative_motor()),
        optim::NodeWeights{p.weight_relative, p.weight_relative}, "relative motor");
    model_.add_configuration_residual(
        3,
        [this](int node, const Configuration& q, optim::ValueRef r, optim::JacobianRef<14>* J) {
          workspace_->set_configuration(q);
          // T_a = 1 − ½ t e∞: t = −2 (coefficients 1…3), the exact midpoint of the TCPs.
          const Translator<double>& T = workspace_->absolute_translator();
          const double time = plan_time_ + node * parameters_.dt;
          for (int i = 0; i < 3; ++i) r[i] = -2.0 * T[i + 1] - position_reference_[i];
          r[2] -= lift_height(time);
          if (J != nullptr) *J = -2.0 * workspace_->absolute_translator_jacobian().bottomRows<3>();
          return true;
        },
        optim::NodeWeights{p.weight_position, p.weight_position}, "absolute position");
    model_.add_configuration_residual(
        14,
        [this](const Configuration& q, optim::ValueRef r, optim::JacobianRef<14>* J) {
          r = q - q_reference_;
          if (J != nullptr) J->setIdentity();
        },
        optim::NodeWeights{p.weight_stay_close, p.weight_stay_close}, "stay close");
    model_.add_configuration_residual(
        14,
        [q_start](const Configuration& q, optim::ValueRef r, optim::JacobianRef<14>* J) {
          r = q - q_start;
          if (J != nullptr) J->setIdentity();
        },
        optim::NodeWeights{p.weight_posture, p.weight_posture}, "posture");
    // Velocity ½w‖q̇‖² as the diagonal state regularisation (reference 0, weight 1 on q̇ only):
    // the same cost as a state residual q̇ with an identity Jacobian, derivatives in O(n_x).
    State velocity_weights = State::Zero();
    velocity_weights.tail<14>().setOnes();
    model_.set_state_regularization(
        State::Zero(), velocity_weights,
        optim::NodeWeights{p.weight_velocity, p.weight_terminal_velocity});
    model_.set_control_weight(p.control_weight);
    plate_load_.wrench.setZero();
    plate_load_.wrench[2] = -0.5 * p.plate_mass * p.gravity;
    plate_load_.frame = dynamics::WrenchFrame::world_aligned;
    x_.setZero();
    x_.head<14>() = q_start;
    plan_q_ = q_start;
    plan_qd_.setZero();
    plan_qdd_.setZero();
  }

  PlateBalanceController(const PlateBalanceController&) = delete;
  PlateBalanceController& operator=(const PlateBalanceController&) = delete;

  /// Height of the absolute position above its start at time t: minimum-jerk 0 → lift_height.
  [[nodiscard]] double lift_height(double t) const noexcept {
    const double s = std::clamp((t - parameters_.lift_start) / parameters_.lift_duration, 0.0, 1.0);
    return parameters_.lift_height * s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
  }

  /// The 1 kHz call: torques for the measured state at time t (the MPC runs when t reaches its
  /// next tick). Never throws; a failed MPC solve keeps the previous plan (see last_summary()).
  const DualVector& torque(double t, const DualVector& q, const DualVector& qd) {
    if (!q.allFinite() || !qd.allFinite()) {
      tau_.setZero();
      input_ok_ = false;
      return tau_;
    }
    input_ok_ = true;
    if (!planned_ || t >= plan_time_ + parameters_.dt - 1e-9) plan(t, q, qd);
    // Node 0 of the plan, integrated exactly with its constant q̈ over τ = t − t_plan.
    const double s = std::max(0.0, t - plan_time_);
    const DualVector q_ref = plan_q_ + s * plan_qd_ + (0.5 * s * s) * plan_qdd_;
    const DualVector qd_ref = plan_qd_ + s * plan_qdd_;
    const DualVector qdd = plan_qdd_ + parameters_.position_gain * (q_ref - q) +
                           parameters_.velocity_gain * (qd_ref - qd);
    for (int arm = 0; arm < 2; ++arm) {
      const auto i = static_cast<std::size_t>(arm);
      const Eigen::Matrix<double, 7, 1> qa = q.segment<7>(7 * arm);
      const Eigen::Matrix<double, 7, 1> qda = qd.segment<7>(7 * arm);
      const Eigen::Matrix<double, 7, 1> qdda = qdd.segment<7>(7 * arm);
      tau_.segment<7>(7 * arm) = dynamics::rnea(arm_models_[i], arm_data_[i], qa, qda, qdda, &plate_load_);
    }
    return tau_;
  }

  /// The absolute position (midpoint of the TCPs) at the workspace's configuration.
  [[nodiscard]] Eigen::Vector3d absolute_position() const {
    const Translator<double>& T = workspace_->absolute_translator();
    return Eigen::Vector3d(-2.0 * T[1], -2.0 * T[2], -2.0 * T[3]);
  }

  [[nodiscard]] const optim::IlqrSummary& last_summary() const noexcept { return summary_; }
  /// Wall time of the last MPC solve [ms], and how many ticks have run.
  [[nodiscard]] double last_solve_ms() const noexcept { return last_solve_ms_; }
  [[nodiscard]] long ticks() const noexcept { return ticks_; }
  /// Ticks whose solve ended in bad_input or numerical_failure (the previous plan was kept).
  [[nodiscard]] long failed_ticks() const noexcept { return failed_ticks_; }
  [[nodiscard]] bool last_input_ok() const noexcept { return input_ok_; }
  [[nodiscard]] const PlateBalanceParameters& parameters() const noexcept { return parameters_; }
  [[nodiscard]] const Eigen::Vector3d& start_position() const noexcept { return start_position_; }
  [[nodiscard]] const Model& model() const noexcept { return model_; }
  /// The planned acceleration of node 0 (what the 1 kHz loop feeds forward).
  [[nodiscard]] const DualVector& planned_acceleration() const noexcept { return plan_qdd_; }

 private:
  static optim::IlqrOptions mpc_options(const PlateBalanceParameters& p) {
    optim::IlqrOptions o;
    o.max_iterations = p.iterations_per_tick;
    return o;
  }

  void plan(double t, const DualVector& q, const DualVector& qd) {
    const auto begin = std::chrono::steady_clock::now();
    x_.head<14>() = q;
    x_.tail<14>() = qd;
    q_reference_ = q;
    // Horizontally, hold the absolute position where it is now; vertically, the lift profile.
    workspace_->set_configuration(q);
    position_reference_ = absolute_position();
    position_reference_[2] = start_position_[2];
    plan_time_ = t;
    if (planned_) solver_.shift();
    solver_.solve(model_, x_, summary_);
    ++ticks_;
    const bool usable = summary_.status != optim::IlqrStatus::bad_input &&
                        summary_.status != optim::IlqrStatus::numerical_failure;
    if (usable) {
      plan_q_ = q;
      plan_qd_ = qd;
      plan_qdd_ = solver_.controls().front();
    } else {
      ++failed_ticks_;
      plan_q_ = q;
      plan_qd_ = qd;
      plan_qdd_.setZero();  // hold: track the measured state with zero planned acceleration
    }
    planned_ = true;
    last_solve_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  }

  PlateBalanceParameters parameters_;
  cdts::DualArm<double, 7, 7> system_;
  cdts::SharedWorkspace<double, 7, 7> workspace_;
  std::array<dynamics::Model<double, 7>, 2> arm_models_;
  std::array<dynamics::Data<double, 7>, 2> arm_data_;
  dynamics::ExternalWrench<double> plate_load_;
  Model model_;
  Solver solver_;
  optim::IlqrSummary summary_;
  State x_;
  Configuration q_reference_;
  Eigen::Vector3d start_position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_reference_ = Eigen::Vector3d::Zero();
  double plan_time_ = 0.0;
  bool planned_ = false;
  bool input_ok_ = true;
  DualVector plan_q_, plan_qd_, plan_qdd_;
  DualVector tau_ = DualVector::Zero();
  double last_solve_ms_ = 0.0;
  long ticks_ = 0, failed_ticks_ = 0;
};

}  // namespace conga::sim
