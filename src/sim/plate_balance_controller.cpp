// The experiment-D controller (include/conga/sim/plate_balance_controller.hpp gives the costs and
// docs/sim.md their weights). Compiled once here: its members instantiate the CDTS residuals,
// the OCP model of eq. 26 and the iLQR solver, about 30 s of compiler time that a program using
// the controller no longer pays.
#include "conga/sim/plate_balance_controller.hpp"

#include <algorithm>
#include <array>
#include <chrono>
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

namespace conga::sim {

struct PlateBalanceController::State {
  using Model = optim::OcpModel<14, 28, 14>;
  using Solver = optim::IlqrSolver<14, 28, 14>;
  using StateVector = optim::Vector<28>;
  using Configuration = optim::Vector<14>;

  State(const Rig& rig, const DualVector& q_start, const PlateBalanceParameters& p);

  [[nodiscard]] double lift_height(double t) const noexcept {
    const double s = std::clamp((t - parameters.lift_start) / parameters.lift_duration, 0.0, 1.0);
    return parameters.lift_height * s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
  }
  [[nodiscard]] Eigen::Vector3d absolute_position() const {
    const Translator<double>& T = workspace->absolute_translator();
    return Eigen::Vector3d(-2.0 * T[1], -2.0 * T[2], -2.0 * T[3]);
  }
  void plan(double t, const DualVector& q, const DualVector& qd);

  static optim::IlqrOptions mpc_options(const PlateBalanceParameters& p) {
    optim::IlqrOptions o;
    o.max_iterations = p.iterations_per_tick;
    return o;
  }

  PlateBalanceParameters parameters;
  cdts::DualArm<double, 7, 7> system;
  cdts::SharedWorkspace<double, 7, 7> workspace;
  std::array<dynamics::Model<double, 7>, 2> arm_models;
  std::array<dynamics::Data<double, 7>, 2> arm_data;
  dynamics::ExternalWrench<double> plate_load;
  Model model;
  Solver solver;
  optim::IlqrSummary summary;
  StateVector x;
  Configuration q_reference;
  Eigen::Vector3d start_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_reference = Eigen::Vector3d::Zero();
  double plan_time = 0.0;
  bool planned = false;
  bool input_ok = true;
  DualVector plan_q, plan_qd, plan_qdd;
  DualVector tau = DualVector::Zero();
  double last_solve_ms = 0.0;
  long ticks = 0, failed_ticks = 0;
};

PlateBalanceController::State::State(const Rig& rig,
                                     const DualVector& q_start,
                                     const PlateBalanceParameters& p)
    : parameters(p),
      system(rig.arm1, rig.arm2),
      workspace(cdts::make_workspace(system)),
      arm_models{dynamics::model_from_chain(rig.arm1), dynamics::model_from_chain(rig.arm2)},
      arm_data{dynamics::Data<double, 7>(arm_models[0]), dynamics::Data<double, 7>(arm_models[1])},
      model(p.horizon, optim::DoubleIntegrator{p.dt}),
      solver(mpc_options(p)) {
  workspace->set_configuration(q_start);
  const Motor<double> M1 = workspace->motor1(), M2 = workspace->motor2();
  const auto p1 = position(apply(M1, point(0.0, 0.0, 0.0)));
  const auto p2 = position(apply(M2, point(0.0, 0.0, 0.0)));
  const Line<double> grasp_world = line(point(p1[0], p1[1], p1[2]), point(p2[0], p2[1], p2[2]));
  start_position = absolute_position();
  q_reference = q_start;
  position_reference = start_position;

  model.add_configuration_residual(
      cdts::LineAlignmentResidual(workspace, apply(reverse(M1), grasp_world),
                                  apply(reverse(M2), grasp_world)),
      optim::NodeWeights{p.weight_grasp_line, p.weight_grasp_line}, "eq. 24 grasp line");
  model.add_configuration_residual(
      cdts::AbsoluteLineResidual(workspace,
                                 line(std::array{0.0, 0.0, 0.0}, std::array{0.0, 0.0, 1.0})),
      optim::NodeWeights{p.weight_level, p.weight_level}, "eq. 25 level");
  model.add_configuration_residual(
      cdts::MotorTargetResidual(workspace, cdts::Motion::relative, workspace->relative_motor()),
      optim::NodeWeights{p.weight_relative, p.weight_relative}, "relative motor");
  // The State lives behind a unique_ptr and is never moved, so `this` stays valid.
  model.add_configuration_residual(
      3,
      [this](int node, const Configuration& q, optim::ValueRef r, optim::JacobianRef<14>* J) {
        // The calling thread's workspace, as the CDTS residuals of this model use it.
        cdts::DualArmWorkspace<double, 7, 7>& ws = workspace->for_this_thread();
        ws.set_configuration(q);
        // T_a = 1 − ½ t e∞: t = −2 (coefficients 1…3), the exact midpoint of the TCPs.
        const Translator<double>& T = ws.absolute_translator();
        const double time = plan_time + node * parameters.dt;
        for (int i = 0; i < 3; ++i) r[i] = -2.0 * T[i + 1] - position_reference[i];
        r[2] -= lift_height(time);
        if (J != nullptr) *J = -2.0 * ws.absolute_translator_jacobian().bottomRows<3>();
        return true;
      },
      optim::NodeWeights{p.weight_position, p.weight_position}, "absolute position");
  model.add_configuration_residual(
      14,
      [this](const Configuration& q, optim::ValueRef r, optim::JacobianRef<14>* J) {
        r = q - q_reference;
        if (J != nullptr) J->setIdentity();
      },
      optim::NodeWeights{p.weight_stay_close, p.weight_stay_close}, "stay close");
  model.add_configuration_residual(
      14,
      [q_start](const Configuration& q, optim::ValueRef r, optim::JacobianRef<14>* J) {
        r = q - q_start;
        if (J != nullptr) J->setIdentity();
      },
      optim::NodeWeights{p.weight_posture, p.weight_posture}, "posture");
  // Velocity ½w‖q̇‖² as the diagonal state regularisation (reference 0, weight 1 on q̇ only):
  // the same cost as a state residual q̇ with an identity Jacobian, derivatives in O(n_x).
  StateVector velocity_weights = StateVector::Zero();
  velocity_weights.tail<14>().setOnes();
  model.set_state_regularization(StateVector::Zero(), velocity_weights,
                                 optim::NodeWeights{p.weight_velocity, p.weight_terminal_velocity});
  model.set_control_weight(p.control_weight);
  plate_load.wrench.setZero();
  plate_load.wrench[2] = -0.5 * p.plate_mass * p.gravity;
  plate_load.frame = dynamics::WrenchFrame::world_aligned;
  x.setZero();
  x.head<14>() = q_start;
  plan_q = q_start;
  plan_qd.setZero();
  plan_qdd.setZero();
}

void PlateBalanceController::State::plan(double t, const DualVector& q, const DualVector& qd) {
  const auto begin = std::chrono::steady_clock::now();
  x.head<14>() = q;
  x.tail<14>() = qd;
  q_reference = q;
  // Horizontally, hold the absolute position where it is now; vertically, the lift profile.
  workspace->set_configuration(q);
  position_reference = absolute_position();
  position_reference[2] = start_position[2];
  plan_time = t;
  if (planned) solver.shift();
  solver.solve(model, x, summary);
  ++ticks;
  const bool usable = summary.status != optim::IlqrStatus::bad_input &&
                      summary.status != optim::IlqrStatus::numerical_failure;
  plan_q = q;
  plan_qd = qd;
  if (usable) {
    plan_qdd = solver.controls().front();
  } else {
    ++failed_ticks;
    plan_qdd.setZero();  // hold: track the measured state with zero planned acceleration
  }
  planned = true;
  last_solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
}

PlateBalanceController::PlateBalanceController(const Rig& rig,
                                               const DualVector& q_start,
                                               PlateBalanceParameters parameters) {
  if (!q_start.allFinite())
    throw std::invalid_argument("conga::sim::PlateBalanceController: q_start is not finite");
  if (parameters.horizon < 1 || !(parameters.dt > 0.0) || parameters.iterations_per_tick < 1)
    throw std::invalid_argument(
        "conga::sim::PlateBalanceController: horizon, dt and iterations_per_tick must be "
        "positive");
  state_ = std::make_unique<State>(rig, q_start, parameters);
}

PlateBalanceController::~PlateBalanceController() = default;

double PlateBalanceController::lift_height(double t) const noexcept {
  return state_->lift_height(t);
}

const DualVector& PlateBalanceController::torque(double t,
                                                 const DualVector& q,
                                                 const DualVector& qd) {
  State& s = *state_;
  if (!q.allFinite() || !qd.allFinite()) {
    s.tau.setZero();
    s.input_ok = false;
    return s.tau;
  }
  s.input_ok = true;
  if (!s.planned || t >= s.plan_time + s.parameters.dt - 1e-9) s.plan(t, q, qd);
  // Node 0 of the plan, integrated exactly with its constant q̈ over τ = t − t_plan.
  const double tau_time = std::max(0.0, t - s.plan_time);
  const DualVector q_ref =
      s.plan_q + tau_time * s.plan_qd + (0.5 * tau_time * tau_time) * s.plan_qdd;
  const DualVector qd_ref = s.plan_qd + tau_time * s.plan_qdd;
  const DualVector qdd = s.plan_qdd + s.parameters.position_gain * (q_ref - q) +
                         s.parameters.velocity_gain * (qd_ref - qd);
  for (int arm = 0; arm < 2; ++arm) {
    const auto i = static_cast<std::size_t>(arm);
    const Eigen::Matrix<double, 7, 1> qa = q.segment<7>(7 * arm);
    const Eigen::Matrix<double, 7, 1> qda = qd.segment<7>(7 * arm);
    const Eigen::Matrix<double, 7, 1> qdda = qdd.segment<7>(7 * arm);
    s.tau.segment<7>(7 * arm) =
        dynamics::rnea(s.arm_models[i], s.arm_data[i], qa, qda, qdda, &s.plate_load);
  }
  return s.tau;
}

Eigen::Vector3d PlateBalanceController::absolute_position() const {
  return state_->absolute_position();
}
const optim::IlqrSummary& PlateBalanceController::last_summary() const noexcept {
  return state_->summary;
}
double PlateBalanceController::last_solve_ms() const noexcept {
  return state_->last_solve_ms;
}
long PlateBalanceController::ticks() const noexcept {
  return state_->ticks;
}
long PlateBalanceController::failed_ticks() const noexcept {
  return state_->failed_ticks;
}
bool PlateBalanceController::last_input_ok() const noexcept {
  return state_->input_ok;
}
const PlateBalanceParameters& PlateBalanceController::parameters() const noexcept {
  return state_->parameters;
}
const Eigen::Vector3d& PlateBalanceController::start_position() const noexcept {
  return state_->start_position;
}
const DualVector& PlateBalanceController::planned_acceleration() const noexcept {
  return state_->plan_qdd;
}

}  // namespace conga::sim
