"""Every binding against the C++ library: same calls, same inputs, the same bits."""
import numpy as np
import pytest

import conga
from conftest import same_bits


def q_of(ref, k):
    return ref["q%d" % k]


@pytest.mark.parametrize("k", range(4))
def test_fk_and_jacobians(ref, panda, k):
    q = q_of(ref, k)
    assert same_bits(panda.fk(q).coefficients, ref["fk%d" % k])
    M, J = panda.fk_jacobian(q)
    assert same_bits(M.coefficients, ref["fk%d" % k])
    assert same_bits(J, ref["fk_jacobian%d" % k])
    assert same_bits(panda.motor_jacobian(q), ref["fk_jacobian%d" % k])
    M, G = panda.fk_geometric(q)
    assert same_bits(M.coefficients, ref["fk_geometric_motor%d" % k])
    assert same_bits(G, ref["fk_geometric%d" % k])
    assert same_bits(panda.geometric_jacobian(q, conga.JacobianFrame.body),
                     ref["fk_geometric_body%d" % k])


def test_batch_rows_equal_the_single_calls(ref, panda):
    # The portable batch loop (test_batch_kernels.py checks the AVX2 + FMA one, which differs
    # from the single calls by FMA rounding).
    Q = np.stack([q_of(ref, k) for k in range(4)])
    conga.set_batch_kernel("portable")
    try:
        motors = conga.fk_batch(panda, Q)
        m2, J = conga.fk_jacobian_batch(panda, Q, threads=2)
        m3, G = conga.fk_geometric_batch(panda, Q, conga.JacobianFrame.world_aligned,
                                         threads=0)
    finally:
        conga.set_batch_kernel("auto")
    assert motors.shape == (4, 8) and J.shape == (4, 8, 7) and G.shape == (4, 6, 7)
    for k in range(4):
        assert same_bits(motors[k], ref["fk%d" % k])
        assert same_bits(m2[k], ref["fk%d" % k])
        assert same_bits(J[k], ref["fk_jacobian%d" % k])
        assert same_bits(m3[k], ref["fk_geometric_motor%d" % k])
        assert same_bits(G[k], ref["fk_geometric%d" % k])


def test_link_motors(ref, panda):
    links = panda.link_motors(q_of(ref, 0))
    assert len(links) == 7
    for i, M in enumerate(links):
        assert same_bits(M.coefficients, ref["link_motor%d" % i])


def test_motor_algebra(ref, panda):
    A, B = panda.fk(q_of(ref, 0)), panda.fk(q_of(ref, 1))
    assert same_bits((A * B).coefficients, ref["motor_product"])
    assert same_bits((~A).coefficients, ref["motor_reverse"])
    assert same_bits(A.log(), ref["motor_log"])
    assert same_bits(conga.log(A), ref["motor_log"])
    assert same_bits(conga.exp(A.log()).coefficients, ref["motor_exp_log"])
    assert same_bits(A.log_decoupled(), ref["motor_log_decoupled"])
    assert same_bits(conga.interpolate(A, B, 0.3).coefficients, ref["motor_interpolate"])
    x = [0.1, -0.2, 0.3]
    assert same_bits(A.apply(x), ref["moved_position"])
    assert same_bits(conga.apply(A, conga.point(x)).coefficients, ref["moved_point"])


def test_primitives(ref):
    # The general 32-blade products add exact zeros to the typed ones: equal values (== treats
    # -0 and +0 alike), and the typed constructors give the same bits.
    X, Y, Z = conga.point([0.1, -0.2, 0.3]), conga.point([0.4, 0.5, -0.6]), conga.point([1, 0.2, 0])
    assert same_bits(X.coefficients, ref["point_x"])
    assert same_bits(conga.point_pair(X, Y).coefficients, ref["point_pair_xy"])
    assert np.array_equal((X ^ Y).coefficients, ref["point_pair_xy"])
    assert np.array_equal((X ^ Y ^ Z).coefficients, ref["circle_xyz"])
    assert same_bits(conga.line(X, Y).coefficients, ref["line_xy"])
    assert same_bits(conga.plane(X, Y, Z).coefficients, ref["plane_xyz"])


def stacked(ref):
    return np.concatenate([q_of(ref, 0), q_of(ref, 1)])


def test_workspace(ref, rig):
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    ws.set_configuration(stacked(ref))
    assert same_bits(ws.relative_motor().coefficients, ref["ws_relative"])
    assert same_bits(ws.relative_motor_jacobian(), ref["ws_relative_jacobian"])
    for chart, name in [(conga.Chart.decoupled, "decoupled"), (conga.Chart.screw, "screw")]:
        assert same_bits(ws.absolute_motor(chart).coefficients, ref["ws_absolute_" + name])
        assert same_bits(ws.absolute_motor_jacobian(chart),
                         ref["ws_absolute_%s_jacobian" % name])
    assert same_bits(ws.cooperative_pointpair().coefficients, ref["ws_pointpair"])
    assert same_bits(ws.cooperative_pointpair_jacobian(), ref["ws_pointpair_jacobian"])
    assert same_bits(ws.relative_twist_jacobian(conga.JacobianFrame.body),
                     ref["ws_relative_twist_body"])
    assert same_bits(ws.absolute_twist_jacobian(), ref["ws_absolute_twist_world"])


def test_workspace_batch(ref, rig):
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    Q = np.stack([stacked(ref)] * 3)
    motors, J = ws.motor_batch(Q, conga.Motion.relative, threads=2)
    for k in range(3):
        assert same_bits(motors[k], ref["ws_relative"])
        assert same_bits(J[k], ref["ws_relative_jacobian"])
    motors, J = ws.motor_batch(Q, conga.Motion.absolute, conga.Chart.screw)
    assert same_bits(motors[2], ref["ws_absolute_screw"])
    assert same_bits(J[2], ref["ws_absolute_screw_jacobian"])


def residuals(ws):
    rail = conga.line_through([0.5, 0.0, 1.2], [0.0, 1.0, 0.0])
    x_axis = conga.line_through([0, 0, 0], [1.0, 0, 0])
    target = conga.Motor.from_translation([0.0, 0.3, 0.0])
    return {
        "res_distance": conga.distance_residual(ws, 0.3),
        "res_cooperative_reaching": conga.cooperative_reaching_residual(
            ws, conga.point([0.5, 0.1, 1.3])),
        "res_containment_sphere": conga.containment_residual(
            ws, conga.sphere([0.4, 0.0, 1.4], 0.3)),
        "res_primitive_reaching_point": conga.primitive_reaching_residual(
            ws, conga.Motion.absolute, conga.point([0.5, 0.0, 1.5])),
        "res_primitive_reaching_line": conga.primitive_reaching_residual(
            ws, conga.Motion.arm1, rail),
        "res_absolute_line": conga.absolute_line_residual(ws, rail),
        "res_line_alignment": conga.line_alignment_residual(ws, x_axis, x_axis),
        "res_motor_target": conga.motor_target_residual(ws, conga.Motion.relative, target),
    }


def test_every_residual(ref, rig):
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    for name, residual in residuals(ws).items():
        r, J = residual.evaluate(stacked(ref))
        assert residual.rows == r.size and J.shape == (r.size, 14), name
        assert same_bits(r, ref[name]), name
        assert same_bits(J, ref[name + "_jacobian"]), name


def test_solve(ref, rig):
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    q = stacked(ref)
    problem = conga.Problem(14)
    problem.add_constraint(conga.distance_residual(ws, 0.3))
    problem.add_residual(conga.joint_change_residual(q), 1.0)
    problem.set_bounds(ws.lower_limits(), ws.upper_limits())
    qs, summary = conga.Solver().solve(problem, q)
    assert summary.status == conga.Status.converged, summary
    assert same_bits(qs, ref["solve_q"])
    assert same_bits(summary.final_cost, ref["solve_cost"])


@pytest.mark.skipif(not conga.has_ceres, reason="built without the Ceres back-end")
def test_ceres_solve(ref, rig):
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    q = stacked(ref)
    problem = conga.Problem(14)
    problem.add_constraint(conga.distance_residual(ws, 0.3))
    problem.add_residual(conga.joint_change_residual(q), 1.0)
    problem.set_bounds(ws.lower_limits(), ws.upper_limits())
    solver = conga.CeresSolver()
    assert solver.ceres_options.linear_solver_type == conga.CeresLinearSolver.dense_qr
    qs, summary = solver.solve(problem, q)
    assert summary.status == conga.Status.converged, summary
    assert same_bits(qs, ref["ceres_q"])
    assert same_bits([summary.final_cost, int(summary.status.value)], ref["ceres_summary"])
    assert "Ceres" in solver.last_ceres_report or "Iterations" in solver.last_ceres_report
    # The same problem as conga's own solver, to the constraint tolerance.
    q_lm, _ = conga.Solver().solve(problem, q)
    assert np.allclose(qs, q_lm, atol=1e-5)
    with pytest.raises(ValueError, match="14 values"):
        solver.solve(problem, q[:7])
    bad = q.copy()
    bad[0] = np.nan
    with pytest.raises(ValueError, match="not finite"):
        solver.solve(problem, bad)
    solver.ceres_options.max_outer_iterations = 0
    with pytest.raises(ValueError, match="max_outer_iterations"):
        solver.solve(problem, q)


def test_ceres_with_python_terms_reraises():
    if not conga.has_ceres:
        pytest.skip("built without the Ceres back-end")
    problem = conga.Problem(2)
    problem.add_python_residual(2, lambda q, j: (q - 1.0, np.eye(2)) if j else q - 1.0)
    qs, summary = conga.CeresSolver().solve(problem, [0.0, 0.0])
    assert np.allclose(qs, 1.0) and summary.success()

    def boom(q, j):
        raise KeyError("from the term")

    problem.add_python_residual(1, boom)
    with pytest.raises(KeyError, match="from the term"):
        conga.CeresSolver().solve(problem, [0.0, 0.0])


def test_dynamics(ref, rig):
    model = conga.DynamicsModel(rig.arm1)
    q, qd, qdd = q_of(ref, 0), ref["dyn_qd"], ref["dyn_qdd"]
    assert same_bits(model.rnea(q, qd, qdd), ref["dyn_rnea"])
    assert same_bits(model.gravity_torque(q), ref["dyn_gravity"])
    assert same_bits(model.nonlinear_effects(q, qd), ref["dyn_nle"])
    assert same_bits(model.mass_matrix(q), ref["dyn_mass_matrix"])
    assert same_bits(model.aba(q, qd, qdd), ref["dyn_aba"])
    assert same_bits(model.forward_dynamics(q, qd, qdd), ref["dyn_forward"])
    assert same_bits(model.kinetic_energy(q, qd), ref["dyn_kinetic"])
    assert same_bits(model.potential_energy(q), ref["dyn_potential"])
    Q, QD, QDD = (np.stack([x] * 3) for x in (q, qd, qdd))
    assert same_bits(model.rnea_batch(Q, QD, QDD, threads=2)[1], ref["dyn_rnea"])
    assert same_bits(model.forward_dynamics_batch(Q, QD, QDD)[2], ref["dyn_forward"])
    assert same_bits(model.mass_matrix_batch(Q)[0], ref["dyn_mass_matrix"])
