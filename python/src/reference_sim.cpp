// The iLQR, experiment-D and render parts of the C++ reference program (`--ilqr`, `--render`),
// compiled apart from reference.cpp so that the two halves build in parallel.
#include <array>
#include <string>

#include <Eigen/Core>

#include "conga/algebra.hpp"
#include "conga/cdts.hpp"
#include "conga/optim/ilqr.hpp"
#include "conga/robots/dual_panda_rig.hpp"
#include "conga/sim/plate_balance_run.hpp"
#include "conga/sim/plate_grasp_configuration.hpp"
#include "conga/sim/rigid_plate_plant.hpp"
#include "reference.hpp"
#if defined(CONGA_PYTHON_RENDER)
#include "conga/render.hpp"
#include "conga/render/rig.hpp"
#endif

namespace conga::reference {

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
  model.add_configuration_residual(cdts::MotorTargetResidual(ws, cdts::Motion::relative, relative),
                                   optim::NodeWeights{1e4, 1e4});
  model.add_configuration_residual(cdts::MotorTargetResidual(ws, cdts::Motion::absolute, lifted),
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
  const sim::PlateBalanceRun run =
      sim::run_plate_balance(plant, controller, q_start, settings,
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

}  // namespace conga::reference
