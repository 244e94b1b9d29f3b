"""Objects outliving the Python objects they were built from stay valid (no dangling C++)."""
import gc
import weakref

import numpy as np

import conga


def solve_distance(problem, q0):
    return conga.Solver().solve(problem, q0)


def test_workspace_outlives_its_chains():
    rig = conga.dual_panda_rig()
    arm1, arm2 = rig.arm1, rig.arm2
    ws = conga.DualArmWorkspace(arm1, arm2)
    q = np.concatenate([conga.franka_panda_home()] * 2)
    ws.set_configuration(q)
    before = ws.relative_motor().coefficients.copy()
    refs = [weakref.ref(x) for x in (rig, arm1, arm2)]
    del rig, arm1, arm2
    gc.collect()
    assert all(r() is None for r in refs)
    ws.set_configuration(q + 0.01)
    ws.set_configuration(q)
    assert np.array_equal(ws.relative_motor().coefficients, before)


def test_solver_outlives_chains_workspace_and_residuals():
    rig = conga.dual_panda_rig()
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    q0 = np.concatenate([conga.franka_panda_home()] * 2)
    problem = conga.Problem(14)
    problem.add_constraint(conga.distance_residual(ws, 0.3))
    reach = conga.joint_change_residual(q0)
    problem.add_residual(reach)
    problem.set_bounds(ws.lower_limits(), ws.upper_limits())
    expected, _ = solve_distance(problem, q0)
    refs = [weakref.ref(x) for x in (rig, ws, reach)]
    del rig, ws, reach
    gc.collect()
    assert all(r() is None for r in refs)
    q, summary = solve_distance(problem, q0)
    assert summary.success() and np.array_equal(q, expected)


def test_residual_outlives_workspace():
    rig = conga.dual_panda_rig()
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    residual = conga.cooperative_reaching_residual(ws, conga.point([0.5, 0.0, 1.3]))
    del ws, rig
    gc.collect()
    r, J = residual.evaluate(np.concatenate([conga.franka_panda_home()] * 2))
    assert r.shape == (10,) and J.shape == (10, 14) and np.all(np.isfinite(J))


def test_views_keep_their_owner_alive():
    view = conga.franka_panda().fk(conga.franka_panda_home()).coefficients
    gc.collect()
    assert view.shape == (8,) and abs(np.linalg.norm(view[:4]) - 1.0) < 1e-12
    motors = conga.fk_batch(conga.franka_panda(), np.zeros((3, 7)))
    gc.collect()
    assert np.all(motors[:, 0] == motors[0, 0])


def test_python_term_cycles_are_collected():
    class Owner:
        pass

    owner = Owner()
    owner.problem = conga.Problem(1)
    # The callable refers back to its owner: a cycle through the C++ problem that the garbage
    # collector must see (Problem implements tp_traverse / tp_clear).
    owner.problem.add_python_residual(1, lambda q, j: owner and (np.array([q[0]]), np.eye(1))
                                      if j else np.array([q[0]]))
    q, summary = conga.Solver().solve(owner.problem, np.ones(1))
    assert summary.success() and abs(q[0]) < 1e-8
    ref = weakref.ref(owner)
    del owner
    gc.collect()
    assert ref() is None


def test_chain_copies_are_independent():
    a = conga.franka_panda()
    rig = conga.dual_panda_rig()
    arm = rig.arm1
    arm.set_base(conga.Motor())
    # The rig hands out copies: mounting one does not move the rig's arm.
    assert np.allclose(rig.arm1.base.translation(), [0, -0.5, 1])
    assert np.allclose(a.base.translation(), [0, 0, 0])


def test_ocp_model_outlives_its_workspace_and_residuals():
    rig = conga.dual_panda_rig()
    q = conga.plate_grasp_configuration(rig)
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    ws.set_configuration(q)
    target = conga.Motor.from_translation([0.0, 0.0, 0.01]) * ws.absolute_motor()
    model = conga.OcpModel(4, 0.01)
    residual = conga.motor_target_residual(ws, conga.Motion.absolute, target)
    model.add_residual(residual)
    refs = [weakref.ref(x) for x in (rig, ws, residual)]
    del rig, ws, residual
    gc.collect()
    assert all(r() is None for r in refs)
    x0 = np.concatenate([q, np.zeros(14)])
    first = conga.IlqrSolver().solve(model, x0)
    assert first.final_cost < first.initial_cost


def test_ocp_python_term_cycles_are_collected():
    model = conga.OcpModel(2, 0.01)
    model.add_python_residual(1, lambda node, q, j: model.horizon and None)  # refers to model
    ref = weakref.ref(model)
    del model
    gc.collect()
    assert ref() is None


def test_sim_objects_outlive_the_rig():
    rig = conga.dual_panda_rig()
    q = conga.plate_grasp_configuration(rig)
    plant = conga.RigidPlatePlant(conga.RigidPlatePlantOptions(), rig)
    controller = conga.PlateBalanceController(rig, q)
    ref = weakref.ref(rig)
    del rig
    gc.collect()
    assert ref() is None
    settings = conga.PlateBalanceSettings()
    settings.duration = 0.05
    settings.push = None
    run = conga.run_plate_balance(plant, controller, q, settings)
    assert not run.aborted and run.metrics.mpc_ticks == 5
