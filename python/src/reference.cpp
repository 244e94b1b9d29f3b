// The C++ side of tests/python/test_reference.py: the same calls the Python tests make, on the
// same inputs, printed with every bit (one quantity per line: name, then its values as C99 hex
// floats; matrices row by row). The tests read this output and compare with ==.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>

#include <Eigen/Core>

#include "conga/algebra.hpp"
#include "conga/cdts.hpp"
#include "conga/dynamics.hpp"
#include "conga/optim/ilqr.hpp"
#include "conga/optim/joint_change_residual.hpp"
#include "conga/optim/problem.hpp"
#include "conga/optim/solver.hpp"
#include "conga/robots/dual_panda_rig.hpp"
#include "conga/robots/franka_panda.hpp"
#include "conga/sim/plate_balance_run.hpp"
#include "conga/sim/plate_grasp_configuration.hpp"
#include "conga/sim/rigid_plate_plant.hpp"
#if defined(CONGA_PYTHON_CERES)
#include "conga/optim/ceres.hpp"
#endif
#if defined(CONGA_PYTHON_RENDER)
#include "conga/render.hpp"
#include "conga/render/rig.hpp"
#endif

namespace {

using namespace conga;

void put(const std::string& name, const double* v, int n) {
  std::printf("%s", name.c_str());
  for (int i = 0; i < n; ++i) std::printf(" %a", v[i]);
  std::printf("\n");
}
template <Mask M>
void put(const std::string& name, const Multivector<double, M>& x) {
  const Dense<double> d = x.template eval<masks::all>();
  put(name, d.c.data(), 32);
}
void put_motor(const std::string& name, const Motor<double>& M) {
  put(name, M.c.data(), 8);
}
template <class Derived>
void put(const std::string& name, const Eigen::MatrixBase<Derived>& m) {
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r = m;
  put(name, r.data(), static_cast<int>(r.size()));
}

/// Deterministic configurations inside the Panda's limits (the tests read them from here).
Eigen::Matrix<double, 7, 1> config(int k) {
  Eigen::Matrix<double, 7, 1> q = robots::franka_panda_home<double>();
  for (int j = 0; j < 7; ++j) q[j] += 0.3 * std::sin(1.7 * (k + 1) + 0.9 * j);
  return q;
}

/// Nanoseconds per call of f (best of 5 rounds of `calls` calls); `sink` keeps the work alive.
template <class F>
double time_ns(F&& f, int calls = 200000) {
  double best = 1e300;
  for (int round = 0; round < 5; ++round) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i) f(i);
    const std::chrono::duration<double, std::nano> elapsed =
        std::chrono::steady_clock::now() - start;
    best = std::min(best, elapsed.count() / calls);
  }
  return best;
}

volatile double sink = 0.0;

/// `--time`: the C++ cost of the calls benchmarks/python/bench_python.py times from Python.
int time_calls() {
  const Chain<double, 7> panda = robots::franka_panda<double>();
  const auto rig = robots::dual_panda_rig<double>();
  Eigen::Matrix<double, 7, 1> q = config(0);
  Eigen::Matrix<double, 8, 7> J;
  std::printf("fk %.1f\n", time_ns([&](int i) {
                q[0] = 1e-9 * (i & 1);
                sink = sink + panda.end_effector(q)[0];
              }));
  std::printf("fk_jacobian %.1f\n", time_ns([&](int i) {
                q[0] = 1e-9 * (i & 1);
                sink = sink + panda.end_effector(q, &J)[0] + J(3, 3);
              }));
  cdts::DualArmWorkspace<double, 7, 7> ws(cdts::DualArm<double, 7, 7>(rig.arm1, rig.arm2));
  Eigen::Matrix<double, 14, 1> q2;
  q2 << config(0), config(1);
  std::printf("relative_absolute_jacobians %.1f\n", time_ns([&](int i) {
                q2[0] = 1e-9 * (i & 1);
                ws.set_configuration(q2);
                sink =
                    sink + ws.relative_motor_jacobian()(0, 0) + ws.absolute_motor_jacobian()(0, 0);
              }));
  auto model = dynamics::model_from_chain(rig.arm1);
  dynamics::Data<double, 7> data(model);
  const Eigen::Matrix<double, 7, 1> zero = Eigen::Matrix<double, 7, 1>::Zero();
  std::printf("rnea %.1f\n", time_ns([&](int i) {
                q[0] = 1e-9 * (i & 1);
                sink = sink + dynamics::rnea(model, data, q, zero, zero)[0];
              }));
  return 0;
}


/// The iLQR part of test_reference.py: an OCP of the kind of eq. 26 (the experiment-D
/// controller's terms, with a lifted absolute-motor target so that the solve has work to do),
/// solved for a few iterations, then one MPC tick (shift + solve).
void ilqr_reference() {
  const auto rig = robots::dual_panda_rig<double>();
  const sim::DualVector q_start = sim::plate_grasp_configuration(rig);
  put("ilqr_q_start", q_start);
  auto ws = cdts::make_workspace(cdts::DualArm<double, 7, 7>(rig.arm1, rig.arm2));
  ws->set_configuration(q_start);
  const Motor<double> M1 = ws->motor1(), M2 = ws->motor2();
  const auto p1 = position(apply(M1, point(0.0, 0.0, 0.0)));
  const auto p2 = position(apply(M2, point(0.0, 0.0, 0.0)));
  const Line<double> grasp = line(point(p1[0], p1[1], p1[2]), point(p2[0], p2[1], p2[2]));
  const Line<double> L1 = apply(reverse(M1), grasp), L2 = apply(reverse(M2), grasp);
  put("ilqr_line1", L1);
  put("ilqr_line2", L2);
  const Motor<double> relative = ws->relative_motor();
  const Motor<double> lifted = translator(0.0, 0.0, 0.02) * ws->absolute_motor();
  put_motor("ilqr_relative_target", relative);
  put_motor("ilqr_absolute_target", lifted);

  optim::OcpModel<14, 28, 14> model(10, optim::DoubleIntegrator{0.01});
  model.add_configuration_residual(cdts::LineAlignmentResidual(ws, L1, L2),
                                   optim::NodeWeights{100.0, 100.0});
  model.add_configuration_residual(
      cdts::AbsoluteLineResidual(ws, line(std::array{0.0, 0.0, 0.0}, std::array{0.0, 0.0, 1.0})),
      optim::NodeWeights{2000.0, 2000.0});
  model.add_configuration_residual(
      cdts::MotorTargetResidual(ws, cdts::Motion::relative, relative),
      optim::NodeWeights{1e4, 1e4});
  model.add_configuration_residual(
      cdts::MotorTargetResidual(ws, cdts::Motion::absolute, lifted),
      optim::NodeWeights{500.0, 1000.0});
  // The "stay close" term as a plain callable (the Python test writes it as a Python function).
  model.add_configuration_residual(
      14,
      [&](const optim::Vector<14>& q, optim::ValueRef r, optim::JacobianRef<14>* J) {
        r = q - q_start;
        if (J != nullptr) J->setIdentity();
      },
      optim::NodeWeights{1.0, 1.0});
  optim::Vector<28> velocity = optim::Vector<28>::Zero();
  velocity.tail<14>().setOnes();
  model.set_state_regularization(optim::Vector<28>::Zero(), velocity,
                                 optim::NodeWeights{0.05, 1.0});
  model.set_control_weight(1e-4);
  model.set_control_limits(optim::Vector<14>::Constant(-5.0), optim::Vector<14>::Constant(5.0));
  optim::IlqrOptions options;
  options.max_iterations = 4;
  optim::IlqrSolver<14, 28, 14> solver(options);
  optim::Vector<28> x0 = optim::Vector<28>::Zero();
  x0.head<14>() = q_start;
  optim::IlqrSummary summary = solver.solve(model, x0);
  const double figures[] = {summary.final_cost, summary.initial_cost, summary.gradient_norm,
                            static_cast<double>(summary.iterations),
                            static_cast<double>(summary.status)};
  put("ilqr_summary", figures, 5);
  put("ilqr_cost_history", summary.cost_history.data(),
      static_cast<int>(summary.cost_history.size()));
  for (std::size_t k = 0; k < solver.states().size(); ++k)
    put("ilqr_state" + std::to_string(k), solver.states()[k]);
  for (std::size_t k = 0; k < solver.controls().size(); ++k) {
    put("ilqr_control" + std::to_string(k), solver.controls()[k]);
    put("ilqr_gain" + std::to_string(k), solver.gains()[k]);
  }
  optim::Vector<14> u;
  optim::Vector<28> x = solver.states()[1];
  x[3] += 1e-3;
  solver.control_law(model, 1, x, u);
  put("ilqr_control_law1", u);
  // One MPC tick from the state the plan reaches at node 1.
  solver.shift();
  solver.solve(model, solver.states()[0], summary);
  for (std::size_t k = 0; k < solver.controls().size(); ++k)
    put("ilqr_tick_control" + std::to_string(k), solver.controls()[k]);
}

/// Experiment D's loop, short: conga's plant, the controller, a push on hand 1.
void sim_reference() {
  const auto rig = robots::dual_panda_rig<double>();
  const sim::DualVector q_start = sim::plate_grasp_configuration(rig);
  put("sim_ready", sim::dual_panda_ready());
  {
    sim::PlateBalanceController controller(rig, q_start);
    put("sim_torque0", controller.torque(0.0, q_start, sim::DualVector::Zero()));
    put("sim_planned0", controller.planned_acceleration());
    const double lift[] = {controller.lift_height(0.5), controller.lift_height(1.0)};
    put("sim_lift_height", lift, 2);
  }
  sim::RigidPlatePlantOptions options;
  options.position_noise_std = 1e-4;
  options.velocity_noise_std = 1e-3;
  options.noise_seed = 7;
  sim::RigidPlatePlant plant(options, rig);
  sim::PlateBalanceController controller(rig, q_start);
  sim::PlateBalanceSettings settings;
  settings.duration = 0.3;
  settings.settle = 0.0;
  sim::Disturbance push;
  push.target = sim::DisturbanceTarget::hand1;
  push.start = 0.1;
  push.duration = 0.05;
  push.force = Eigen::Vector3d(20.0, 0.0, 0.0);
  settings.push = push;
  double tilt_sum = 0.0;
  const sim::PlateBalanceRun run = sim::run_plate_balance(
      plant, controller, q_start, settings,
      [&](const sim::PlateBalanceSample& s) { tilt_sum += s.tilt_deg; });
  const sim::PlateBalanceMetrics& m = run.metrics;
  const double metrics[] = {m.hold_max_tilt_deg,
                            m.push_max_tilt_deg,
                            m.tilt_1s_after_push_deg,
                            m.hold_max_grasp_error_m,
                            m.hold_max_grasp_error_rad,
                            m.lift_height_m,
                            m.final_height_m,
                            m.hold_drift_m,
                            m.other_arm_motion_rad,
                            static_cast<double>(m.torque_limit_violations),
                            static_cast<double>(m.mpc_ticks),
                            static_cast<double>(m.mpc_failed_ticks),
                            run.simulated_seconds,
                            tilt_sum};
  put("sim_metrics", metrics, 14);
  put("sim_final_q", plant.q());
  put("sim_final_qd", plant.qd());
  put("sim_final_tau", plant.applied_torque());
  const sim::Pose plate = plant.plate_pose();
  const double pose[] = {plate.position.x(),    plate.position.y(),    plate.position.z(),
                         plate.orientation.w(), plate.orientation.x(), plate.orientation.y(),
                         plate.orientation.z()};
  put("sim_final_plate", pose, 7);
}

#if defined(CONGA_PYTHON_RENDER)
/// `--render PATH`: the scene test_render.py draws, as a PNG.
int render_reference(const char* path) {
  const auto rig = robots::dual_panda_rig<double>();
  const sim::DualVector q = sim::plate_grasp_configuration(rig);
  render::Scene scene;
  render::add_rig(scene, rig, q.head<7>(), q.tail<7>());
  scene.add_point(Eigen::Vector3d(0.45, 0.0, 1.4));
  scene.add_circle(Eigen::Vector3d(0.45, 0.0, 1.15), Eigen::Vector3d(0.0, 0.0, 1.0), 0.3);
  scene.add_sphere(Eigen::Vector3d(0.3, 0.3, 1.5), 0.1);
  render::RendererOptions options;
  options.log_renderer = false;
  render::Renderer renderer(options);
  const render::Image image =
      renderer.render(scene, render::Camera::preset(render::CameraPreset::three_quarter), 160, 120);
  render::write_png(image, path);
  return 0;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--time") == 0) return time_calls();
#if defined(CONGA_PYTHON_RENDER)
  if (argc > 2 && std::strcmp(argv[1], "--render") == 0) return render_reference(argv[2]);
#endif
  if (argc > 1 && std::strcmp(argv[1], "--ilqr") == 0) {
    ilqr_reference();
    sim_reference();
    return 0;
  }
  const Chain<double, 7> panda = robots::franka_panda<double>();
  for (int k = 0; k < 4; ++k) {
    const auto q = config(k);
    const std::string s = std::to_string(k);
    put("q" + s, q);
    Eigen::Matrix<double, 8, 7> J;
    put_motor("fk" + s, panda.end_effector(q, &J));
    put("fk_jacobian" + s, J);
    Eigen::Matrix<double, 6, 7> G;
    put_motor("fk_geometric_motor" + s, panda.end_effector(q, &G, JacobianFrame::world_aligned));
    put("fk_geometric" + s, G);
    (void)panda.end_effector(q, &G, JacobianFrame::body);
    put("fk_geometric_body" + s, G);
  }
  const auto q0 = config(0), q1 = config(1);
  const auto links = panda.link_motors(q0);
  for (int i = 0; i < 7; ++i) put_motor("link_motor" + std::to_string(i), links[i]);

  // ---- algebra ---------------------------------------------------------------------------
  const Motor<double> A = panda.end_effector(q0), B = panda.end_effector(q1);
  put_motor("motor_product", A * B);
  put_motor("motor_reverse", reverse(A));
  const MotorBivector<double> L = log(A);
  put("motor_log", L.c.data(), 6);
  put_motor("motor_exp_log", exp(L));
  put("motor_log_decoupled", log_decoupled(A).c.data(), 6);
  put_motor("motor_interpolate", interpolate(A, B, 0.3));
  const Point<double> X = point(0.1, -0.2, 0.3), Y = point(0.4, 0.5, -0.6),
                      Z = point(1.0, 0.2, 0.0);
  put("point_x", X);
  put("point_pair_xy", point_pair(X, Y));
  put("circle_xyz", circle(X, Y, Z));
  put("line_xy", line(X, Y));
  put("plane_xyz", plane(X, Y, Z));
  put("moved_point", Point<double>(apply(A, X)));
  const auto pos = position(Point<double>(apply(A, X)));
  put("moved_position", pos.data(), 3);

  // ---- the dual-arm workspace -------------------------------------------------------------
  const auto rig = robots::dual_panda_rig<double>();
  auto ws = cdts::make_workspace(cdts::DualArm<double, 7, 7>(rig.arm1, rig.arm2));
  Eigen::Matrix<double, 14, 1> q;
  q << q0, q1;
  ws->set_configuration(q);
  put_motor("ws_relative", ws->relative_motor());
  put("ws_relative_jacobian", ws->relative_motor_jacobian());
  put_motor("ws_absolute_decoupled", ws->absolute_motor(cdts::Chart::decoupled));
  put("ws_absolute_decoupled_jacobian", ws->absolute_motor_jacobian(cdts::Chart::decoupled));
  put_motor("ws_absolute_screw", ws->absolute_motor(cdts::Chart::screw));
  put("ws_absolute_screw_jacobian", ws->absolute_motor_jacobian(cdts::Chart::screw));
  put("ws_pointpair", ws->cooperative_pointpair());
  put("ws_pointpair_jacobian", ws->cooperative_pointpair_jacobian());
  put("ws_relative_twist_body", ws->relative_twist_jacobian(JacobianFrame::body));
  put("ws_absolute_twist_world",
      ws->absolute_twist_jacobian(cdts::Chart::decoupled, JacobianFrame::world_aligned));

  // ---- residuals ----------------------------------------------------------------------------
  const auto residual = [&](const std::string& name, const auto& r) {
    Eigen::VectorXd v(r.rows());
    Eigen::MatrixXd Jr = Eigen::MatrixXd::Zero(r.rows(), 14);
    Eigen::Ref<Eigen::MatrixXd> ref(Jr);
    r(Eigen::VectorXd(q), v, &ref);
    put(name, v);
    put(name + "_jacobian", Jr);
  };
  residual("res_distance", cdts::EndEffectorDistanceResidual<double, 7, 7>(ws, 0.3));
  residual("res_cooperative_reaching",
           cdts::CooperativeReachingResidual<double, 7, 7>(ws, point(0.5, 0.1, 1.3)));
  const Sphere<double> ball = sphere(std::array<double, 3>{0.4, 0.0, 1.4}, 0.3);
  residual("res_containment_sphere",
           cdts::ContainmentResidual<double, 7, 7, masks::sphere>(ws, ball));
  residual("res_primitive_reaching_point",
           cdts::PrimitiveReachingResidual(ws, cdts::Motion::absolute, point(0.5, 0.0, 1.5)));
  const Line<double> rail = line(std::array<double, 3>{0.5, 0.0, 1.2}, {0.0, 1.0, 0.0});
  residual("res_primitive_reaching_line",
           cdts::PrimitiveReachingResidual(ws, cdts::Motion::arm1, rail));
  residual("res_absolute_line", cdts::AbsoluteLineResidual<double, 7, 7>(ws, rail));
  const Line<double> x_axis = line(std::array<double, 3>{0, 0, 0}, {1.0, 0.0, 0.0});
  residual("res_line_alignment", cdts::LineAlignmentResidual<double, 7, 7>(ws, x_axis, x_axis));
  residual("res_motor_target",
           cdts::MotorTargetResidual<double, 7, 7>(
               ws, cdts::Motion::relative, translator(0.0, 0.3, 0.0) * identity_motor<double>()));

  // ---- a solve ------------------------------------------------------------------------------
  // 14 variables: the fixed-size problem and solver, as the C++ experiments (and the Python
  // Problem(14)) use them.
  optim::Problem<14> problem;
  problem.add_constraint(cdts::EndEffectorDistanceResidual<double, 7, 7>(ws, 0.3));
  problem.add_residual(optim::JointChangeResidual<14>(q), 1.0);
  problem.set_bounds(ws->system().lower_limits(), ws->system().upper_limits());
  optim::Solver<14> solver;
  Eigen::Matrix<double, 14, 1> qs = q;
  const optim::Summary summary = solver.solve(problem, qs);
  put("solve_q", qs);
  const double cost = summary.final_cost;
  put("solve_cost", &cost, 1);
#if defined(CONGA_PYTHON_CERES)
  {
    Eigen::Matrix<double, 14, 1> qc = q;
    const optim::Summary s = optim::solve_with_ceres(problem, qc);
    put("ceres_q", qc);
    const double figures[] = {s.final_cost, static_cast<double>(s.status)};
    put("ceres_summary", figures, 2);
  }
#endif

  // ---- dynamics -----------------------------------------------------------------------------
  auto model = dynamics::model_from_chain(rig.arm1);
  dynamics::Data<double, 7> data(model);
  Eigen::Matrix<double, 7, 1> qd, qdd;
  for (int j = 0; j < 7; ++j) {
    qd[j] = 0.1 * (j + 1);
    qdd[j] = -0.2 * j + 0.05;
  }
  put("dyn_qd", qd);
  put("dyn_qdd", qdd);
  put("dyn_rnea", dynamics::rnea(model, data, q0, qd, qdd));
  put("dyn_gravity", dynamics::gravity_torque(model, data, q0));
  put("dyn_nle", dynamics::nonlinear_effects(model, data, q0, qd));
  put("dyn_mass_matrix", dynamics::mass_matrix(model, data, q0));
  put("dyn_aba", dynamics::aba(model, data, q0, qd, qdd));
  put("dyn_forward", dynamics::forward_dynamics(model, data, q0, qd, qdd));
  const double ke = dynamics::kinetic_energy(model, data, q0, qd);
  const double pe = dynamics::potential_energy(model, data, q0);
  put("dyn_kinetic", &ke, 1);
  put("dyn_potential", &pe, 1);
  return 0;
}
