"""iLQR (eq. 26) and experiment D's loop against the C++ reference (`conga_python_reference
--ilqr`): the same OCP, the same controller and plant, the same bits; and bad input."""
import numpy as np
import pytest

import conga
from conftest import same_bits


def build_ocp(ref_sim, rig):
    """The OCP of reference.cpp's ilqr_reference(), term by term."""
    q_start = ref_sim["ilqr_q_start"]
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    ws.set_configuration(q_start)
    model = conga.OcpModel(10, 0.01)
    line1 = conga.Multivector(ref_sim["ilqr_line1"])
    line2 = conga.Multivector(ref_sim["ilqr_line2"])
    model.add_residual(conga.line_alignment_residual(ws, line1, line2), 100.0, 100.0)
    z_axis = conga.line_through([0.0, 0.0, 0.0], [0.0, 0.0, 1.0])
    model.add_residual(conga.absolute_line_residual(ws, z_axis), 2000.0, 2000.0)
    model.add_residual(conga.motor_target_residual(
        ws, conga.Motion.relative, conga.Motor(ref_sim["ilqr_relative_target"])), 1e4, 1e4)
    model.add_residual(conga.motor_target_residual(
        ws, conga.Motion.absolute, conga.Motor(ref_sim["ilqr_absolute_target"])), 500.0, 1000.0)

    def stay_close(node, q, want_jacobian):
        r = q - q_start
        return (r, np.eye(14)) if want_jacobian else r

    model.add_python_residual(14, stay_close, 1.0, 1.0, "stay close")
    velocity = np.zeros(28)
    velocity[14:] = 1.0
    model.set_state_regularization(np.zeros(28), velocity, 0.05, 1.0)
    model.set_control_weight(1e-4)
    model.set_control_limits(np.full(14, -5.0), np.full(14, 5.0))
    return model, q_start


def test_ilqr_solve_and_mpc_tick_match_cpp(ref_sim, rig):
    model, q_start = build_ocp(ref_sim, rig)
    options = conga.IlqrOptions()
    options.max_iterations = 4
    solver = conga.IlqrSolver(options)
    x0 = np.concatenate([q_start, np.zeros(14)])
    summary = solver.solve(model, x0)
    assert same_bits([summary.final_cost, summary.initial_cost, summary.gradient_norm,
                      summary.iterations, int(summary.status.value)], ref_sim["ilqr_summary"])
    assert same_bits(summary.cost_history, ref_sim["ilqr_cost_history"])
    states, controls, gains = solver.states, solver.controls, solver.gains
    assert states.shape == (11, 28) and controls.shape == (10, 14) and gains.shape == (10, 14, 28)
    for k in range(11):
        assert same_bits(states[k], ref_sim["ilqr_state%d" % k]), k
    for k in range(10):
        assert same_bits(controls[k], ref_sim["ilqr_control%d" % k]), k
        assert same_bits(gains[k], ref_sim["ilqr_gain%d" % k]), k
    x = states[1].copy()
    x[3] += 1e-3
    assert same_bits(solver.control_law(model, 1, x), ref_sim["ilqr_control_law1"])
    solver.shift()
    solver.solve(model, solver.states[0])
    for k in range(10):
        assert same_bits(solver.controls[k], ref_sim["ilqr_tick_control%d" % k]), k
    assert summary.final_cost < summary.initial_cost


def test_ilqr_with_only_cpp_terms_releases_the_gil_and_converges(rig):
    q = conga.plate_grasp_configuration(rig)
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    ws.set_configuration(q)
    target = conga.Motor.from_translation([0.0, 0.0, 0.01]) * ws.absolute_motor()
    model = conga.OcpModel(5, 0.01)
    model.add_residual(conga.motor_target_residual(ws, conga.Motion.absolute, target))
    model.add_residual(conga.joint_change_residual(q), 1e-3, 1e-3)
    model.set_control_weight(np.full(14, 1e-4))
    assert not model.has_python_terms and model.num_configuration_terms == 2
    solver = conga.IlqrSolver()
    summary = solver.solve(model, np.concatenate([q, np.zeros(14)]))
    assert summary.status in (conga.IlqrStatus.converged, conga.IlqrStatus.max_iterations)
    assert summary.final_cost < summary.initial_cost
    assert "conga.IlqrSummary(" in repr(summary)
    # A warm start of the right shape, and the step function of the double integrator.
    summary2 = solver.solve(model, np.concatenate([q, np.zeros(14)]), solver.controls)
    assert summary2.final_cost <= summary.final_cost * (1 + 1e-12)
    x1 = model.step(np.concatenate([q, np.zeros(14)]), np.ones(14))
    assert np.allclose(x1[:14], q + 0.5 * 0.01 ** 2) and np.allclose(x1[14:], 0.01)


def test_ilqr_bad_input(rig):
    q = conga.plate_grasp_configuration(rig)
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    model = conga.OcpModel(4, 0.01)
    with pytest.raises(ValueError, match="dt"):
        conga.OcpModel(4, 0.0)
    with pytest.raises(ValueError, match="dt"):
        conga.OcpModel(4, float("nan"))
    with pytest.raises(ValueError, match="over 7 joints"):
        model.add_residual(conga.joint_change_residual(q[:7]))
    with pytest.raises(ValueError, match="weights"):
        model.add_residual(conga.distance_residual(ws, 0.3), -1.0)
    with pytest.raises(ValueError, match="rows"):
        model.add_python_residual(0, lambda n, q, j: None)
    with pytest.raises(ValueError, match="28 values"):
        model.set_state_regularization(np.zeros(27), np.ones(28))
    with pytest.raises(ValueError, match="exceeds"):
        model.set_control_limits(np.ones(14), np.zeros(14))
    with pytest.raises(ValueError, match="non-negative"):
        model.set_control_weight(-1.0)
    with pytest.raises(IndexError):
        model.set_configuration_weight(3, 0, 1.0)
    model.add_residual(conga.joint_change_residual(q))
    solver = conga.IlqrSolver()
    x0 = np.concatenate([q, np.zeros(14)])
    with pytest.raises(ValueError, match="28 values"):
        solver.solve(model, x0[:20])
    bad = x0.copy()
    bad[0] = np.nan
    with pytest.raises(ValueError, match="finite"):
        solver.solve(model, bad)
    with pytest.raises(ValueError, match="shape"):
        solver.solve(model, x0, np.zeros((3, 14)))
    with pytest.raises(TypeError):
        solver.solve(model, "x0")
    with pytest.raises(TypeError):
        solver.solve(None, x0)
    solver.solve(model, x0)
    with pytest.raises(IndexError):
        solver.control_law(model, 4, x0)
    assert model.check(x0) == ""
    # Invalid options are the C++ solver's bad_input, reported in the summary.
    options = conga.IlqrOptions()
    options.min_step = 2.0
    assert not options.is_valid()
    assert conga.IlqrSolver(options).solve(model, x0).status == conga.IlqrStatus.bad_input


def test_ilqr_python_term_errors_are_reraised(rig):
    q = conga.plate_grasp_configuration(rig)
    x0 = np.concatenate([q, np.zeros(14)])

    def boom(node, q, want_jacobian):
        raise RuntimeError("term failed at node %d" % node)

    model = conga.OcpModel(3, 0.01)
    model.add_python_residual(2, boom)
    with pytest.raises(RuntimeError, match="term failed"):
        conga.IlqrSolver().solve(model, x0)
    wrong = conga.OcpModel(3, 0.01)
    wrong.add_python_residual(3, lambda n, q, j: (np.zeros(2), np.zeros((2, 14))) if j
                              else np.zeros(2), name="short")
    with pytest.raises(ValueError, match="'short'.*2 entries, expected 3"):
        conga.IlqrSolver().solve(wrong, x0)
    refusing = conga.OcpModel(3, 0.01)
    refusing.add_python_residual(1, lambda n, q, j: None)
    summary = conga.IlqrSolver().solve(refusing, x0)
    assert summary.status == conga.IlqrStatus.numerical_failure


def test_controller_and_plant_match_cpp(ref_sim, rig):
    q_start = conga.plate_grasp_configuration(rig)
    assert same_bits(q_start, ref_sim["ilqr_q_start"])
    assert same_bits(conga.dual_panda_ready(), ref_sim["sim_ready"])
    controller = conga.PlateBalanceController(rig, q_start)
    assert same_bits(controller.torque(0.0, q_start, np.zeros(14)), ref_sim["sim_torque0"])
    assert same_bits(controller.planned_acceleration, ref_sim["sim_planned0"])
    assert same_bits([controller.lift_height(0.5), controller.lift_height(1.0)],
                     ref_sim["sim_lift_height"])
    assert controller.ticks == 1 and controller.last_input_ok


def run_reference_loop(rig, record):
    q_start = conga.plate_grasp_configuration(rig)
    options = conga.RigidPlatePlantOptions()
    options.position_noise_std = 1e-4
    options.velocity_noise_std = 1e-3
    options.noise_seed = 7
    plant = conga.RigidPlatePlant(options, rig)
    controller = conga.PlateBalanceController(rig, q_start)
    settings = conga.PlateBalanceSettings()
    settings.duration = 0.3
    settings.settle = 0.0
    settings.push = conga.Disturbance(conga.DisturbanceTarget.hand1, 0.1, 0.05, [20.0, 0.0, 0.0])
    run = conga.run_plate_balance(plant, controller, q_start, settings, record=record)
    return plant, run


def test_run_plate_balance_matches_cpp(ref_sim, rig):
    plant, run = run_reference_loop(rig, record=True)
    m = run.metrics
    assert not run.aborted and run.message == "completed"
    assert run.status == conga.PlantStatus.ok
    assert run.t.shape == (300,) and run.q.shape == (300, 14) and run.grasp_error.shape == (300, 2, 2)
    figures = [m.hold_max_tilt_deg, m.push_max_tilt_deg, m.tilt_1s_after_push_deg,
               m.hold_max_grasp_error_m, m.hold_max_grasp_error_rad, m.lift_height_m,
               m.final_height_m, m.hold_drift_m, m.other_arm_motion_rad,
               m.torque_limit_violations, m.mpc_ticks, m.mpc_failed_ticks,
               run.simulated_seconds]
    # The C++ side sums the tilt samples in order: so does this.
    tilt_sum = 0.0
    for x in run.tilt_deg:
        tilt_sum += float(x)
    assert same_bits(figures + [tilt_sum], ref_sim["sim_metrics"])
    assert same_bits(plant.q, ref_sim["sim_final_q"])
    assert same_bits(plant.qd, ref_sim["sim_final_qd"])
    assert same_bits(plant.applied_torque, ref_sim["sim_final_tau"])
    assert same_bits(run.q[-1], plant.q) and same_bits(run.tau[-1], plant.applied_torque)
    pose = plant.plate_pose()
    assert same_bits(np.concatenate([pose.position, pose.orientation]), ref_sim["sim_final_plate"])
    assert len(run.tick_time) == m.mpc_ticks and len(run.tick_solve_ms) == m.mpc_ticks
    assert run.timing.wall_seconds > 0.0
    # Without recording: the same run, no arrays.
    plant2, run2 = run_reference_loop(rig, record=False)
    assert run2.t is None and same_bits(plant2.q, plant.q)


def test_plant_step_by_step_from_python(rig):
    q = conga.plate_grasp_configuration(rig)
    plant = conga.RigidPlatePlant()
    assert plant.status == conga.PlantStatus.not_reset
    assert plant.reset(q, np.zeros(14)) == conga.PlantStatus.ok
    controller = conga.PlateBalanceController(rig, q)
    for _ in range(20):
        tau = controller.torque(plant.time, plant.measured_q, plant.measured_qd)
        assert plant.step(tau) == conga.PlantStatus.ok
    assert abs(plant.time - 0.02) < 1e-12 and plant.counters.steps == 20
    assert plant.grasp_error(0).translation < 1e-3 and plant.grasp_active(1)
    assert conga.tilt_degrees(plant.plate_pose()) < 0.1
    assert plant.hand_pose(1).position.shape == (3,)
    assert np.isfinite(plant.energy())


def test_sim_bad_input(rig):
    q = conga.plate_grasp_configuration(rig)
    plant = conga.RigidPlatePlant()
    with pytest.raises(ValueError, match="14 values"):
        plant.reset(q[:7], np.zeros(14))
    bad = q.copy()
    bad[3] = np.nan
    assert plant.reset(bad, np.zeros(14)) == conga.PlantStatus.non_finite_state
    assert plant.reset(np.full(14, 10.0), np.zeros(14)) == conga.PlantStatus.out_of_limits
    assert plant.step(np.zeros(14)) == conga.PlantStatus.not_reset
    plant.reset(q, np.zeros(14))
    assert plant.step(np.full(14, np.nan)) == conga.PlantStatus.non_finite_input
    with pytest.raises(IndexError):
        plant.grasp_error(2)
    with pytest.raises(ValueError):
        conga.Disturbance(conga.DisturbanceTarget.plate, 0.0, -1.0, [1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="3 values"):
        conga.Disturbance(conga.DisturbanceTarget.plate, 0.0, 1.0, [1.0, 0.0])
    options = conga.RigidPlatePlantOptions()
    options.time_step = -1.0
    assert "time_step" in options.problem()
    with pytest.raises(ValueError, match="time_step"):
        conga.RigidPlatePlant(options)
    with pytest.raises(ValueError, match="not finite"):
        conga.PlateBalanceController(rig, bad)
    params = conga.PlateBalanceParameters()
    params.horizon = 0
    with pytest.raises(ValueError, match="horizon"):
        conga.PlateBalanceController(rig, q, params)
    controller = conga.PlateBalanceController(rig, q)
    assert np.all(controller.torque(0.0, bad, np.zeros(14)) == 0.0)
    assert not controller.last_input_ok
    settings = conga.PlateBalanceSettings()
    settings.duration = float("nan")
    with pytest.raises(ValueError, match="duration"):
        conga.run_plate_balance(plant, controller, q, settings)
    with pytest.raises(TypeError):
        conga.run_plate_balance(None, controller, q)
    # The plant refusing the start state ends the run with a message, not an exception.
    settings.duration = 0.1
    far = np.full(14, 10.0)
    run = conga.run_plate_balance(plant, controller, far, settings)
    assert run.aborted and "refused" in run.message


@pytest.mark.skipif(not conga.has_mujoco, reason="built without the MuJoCo component")
def test_mujoco_plant_runs_the_controller(rig):
    q = conga.plate_grasp_configuration(rig)
    plant = conga.MujocoPlant()
    assert plant.reset(q, np.zeros(14)) == conga.PlantStatus.ok
    controller = conga.PlateBalanceController(rig, q)
    settings = conga.PlateBalanceSettings()
    settings.duration = 0.2
    settings.push = None
    run = conga.run_plate_balance(plant, controller, q, settings)
    assert not run.aborted, run.message
    assert run.metrics.mpc_ticks == 20
    assert plant.finger_plate_contacts > 0 and "<mujoco" in plant.mjcf
