"""Behaviour of the Python API itself: conventions, readers, zero-copy views, URDF, threads."""
import math
import os

import numpy as np
import pytest

import conga
from conftest import REPO


def test_motor_conventions():
    M = conga.Motor.from_axis_angle([0, 0, 1], math.pi / 2, [1.0, 2.0, 3.0])
    assert np.allclose(M.apply([1.0, 0.0, 0.0]), [1.0, 3.0, 3.0])
    assert np.allclose(M.translation(), [1, 2, 3])
    H = M.matrix()
    assert np.allclose(H[:3, :3], [[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    back = conga.Motor.from_matrix(H)
    assert np.allclose(back.coefficients, M.coefficients) or np.allclose(back.coefficients,
                                                                          -M.coefficients)
    assert np.allclose((M * ~M).coefficients, conga.Motor().coefficients)
    dq = M.to_dual_quaternion()
    assert np.array_equal(conga.Motor.from_dual_quaternion(dq).coefficients, M.coefficients)
    B = M.log()
    assert np.allclose(conga.exp(B).coefficients, M.coefficients)
    assert conga.jacobian_exp(B).shape == (8, 6) and conga.jacobian_log(M).shape == (6, 8)


def test_coefficients_are_views():
    M = conga.Motor()
    view = M.coefficients
    view[4] = -0.5  # e1inf: a translation by +1 along x
    assert np.allclose(M.translation(), [1.0, 0.0, 0.0])
    X = conga.point([1, 2, 3])
    assert np.shares_memory(X.coefficients, X.coefficients)


def test_readers():
    X, Y = conga.point([0.1, 0.2, 0.3]), conga.point([1.0, -1.0, 0.5])
    assert np.allclose(conga.position(X), [0.1, 0.2, 0.3])
    a, b = conga.points(X ^ Y)
    found = sorted([tuple(np.round(conga.position(a), 12)), tuple(np.round(conga.position(b), 12))])
    assert found == sorted([(0.1, 0.2, 0.3), (1.0, -1.0, 0.5)])
    L = conga.line_through([0, 0, 1], [0, 2, 0])
    assert np.allclose(conga.direction(L), [0, 1, 0])
    assert np.allclose(conga.closest_point_to_origin(L), [0, 0, 1])
    n, d = conga.plane_equation(conga.plane_from_normal([0, 0, 1], 0.5))
    assert np.allclose(n, [0, 0, 1]) and math.isclose(d, 0.5)
    c, r = conga.sphere_parameters(conga.sphere([1, 2, 3], 0.25))
    assert np.allclose(c, [1, 2, 3]) and math.isclose(r, 0.25)
    C = conga.circle([0, 0, 1], [0, 0, 1], 0.3)
    assert np.allclose(conga.circle_center(C), [0, 0, 1])
    assert math.isclose(conga.circle_radius(C), 0.3)
    assert np.allclose(conga.circle_normal(C), [0, 0, 1])
    # X . X = 0 for a null point; X . Y = -1/2 |x - y|^2.
    assert abs((X | X).coefficients[0]) < 1e-15
    assert math.isclose((X | Y).coefficients[0],
                        -0.5 * np.sum((np.array([0.1, 0.2, 0.3]) - [1, -1, 0.5]) ** 2))
    names = conga.Multivector.blade_names()
    assert len(names) == 32 and names[0] == "1" and names[6] == "e23"
    assert conga.point([1, 2, 3]).grade(1) == conga.point([1, 2, 3])


def test_jacobian_matches_finite_differences(panda):
    q = conga.franka_panda_home()
    _, J = panda.fk_jacobian(q)
    h = 1e-6
    for i in range(7):
        dq = np.zeros(7)
        dq[i] = h
        fd = (panda.fk(q + dq).coefficients - panda.fk(q - dq).coefficients) / (2 * h)
        assert np.allclose(J[:, i], fd, atol=1e-8)


def test_frames_and_limits(panda):
    assert panda.dof == 7 and panda.tool_name == "panda_hand_tcp"
    assert len(panda.joint_names) == 7
    q = conga.franka_panda_home()
    M, J = panda.frame_jacobian(q, panda.link_names[2])
    assert np.all(J[:, 3:] == 0)
    assert panda.within(q) and not panda.within(q + 10)
    assert np.all(panda.clamp(q + 10) == panda.upper_limits())
    with pytest.raises(ValueError):
        panda.frame_motor(q, "no_such_frame")
    mounted = conga.franka_panda()
    mounted.set_base(conga.Motor.from_translation([0, 0, 1]))
    assert np.allclose(mounted.fk(q).translation() - panda.fk(q).translation(), [0, 0, 1])


@pytest.mark.skipif(not conga.has_urdf, reason="built without urdfdom (conga::urdf)")
def test_urdf_panda_matches_builtin(panda):
    chain = conga.load_urdf(os.path.join(REPO, "robots", "franka_panda", "panda.urdf"),
                            tip_link="panda_hand_tcp")
    assert chain.dof == 7
    rng = np.random.default_rng(1)
    for _ in range(5):
        q = rng.uniform(panda.lower_limits(), panda.upper_limits())
        a, b = chain.fk(q).coefficients, panda.fk(q).coefficients
        assert np.allclose(a, b, atol=1e-12) or np.allclose(a, -b, atol=1e-12)


def test_threads_give_the_same_result(panda):
    rng = np.random.default_rng(2)
    Q = rng.uniform(panda.lower_limits(), panda.upper_limits(), size=(1001, 7))
    m1, J1 = conga.fk_jacobian_batch(panda, Q, threads=1)
    m4, J4 = conga.fk_jacobian_batch(panda, Q, threads=4)
    assert np.array_equal(m1, m4) and np.array_equal(J1, J4)
    assert m1.flags.c_contiguous and J1.flags.c_contiguous


def test_dynamics_consistency(panda):
    model = conga.DynamicsModel(panda)
    q = conga.franka_panda_home()
    qd = np.linspace(-0.5, 0.5, 7)
    tau = model.rnea(q, qd, np.zeros(7)) + 0.1
    qdd = model.forward_dynamics(q, qd, tau)
    assert np.allclose(model.rnea(q, qd, qdd), tau, atol=1e-9)
    assert np.allclose(model.aba(q, qd, tau), qdd, atol=1e-9)
    M = model.mass_matrix(q)
    assert np.allclose(M, M.T) and math.isclose(model.kinetic_energy(q, qd), 0.5 * qd @ M @ qd)
    model.gravity = [0.0, 0.0, 0.0]
    assert np.allclose(model.gravity_torque(q), 0.0)


def test_python_callable_terms_solve():
    # Rosenbrock as a least-squares problem: r = (1 - x, 10 (y - x^2)).
    def rosen(q, want_jacobian):
        r = np.array([1 - q[0], 10 * (q[1] - q[0] ** 2)])
        if not want_jacobian:
            return r
        return r, np.array([[-1.0, 0.0], [-20 * q[0], 10.0]])

    problem = conga.Problem(2)
    problem.add_python_residual(2, rosen, name="rosenbrock")
    q, summary = conga.Solver().solve(problem, np.array([-1.2, 1.0]))
    assert summary.success(), summary
    assert np.allclose(q, [1.0, 1.0], atol=1e-8)
    assert math.isclose(problem.cost(q), summary.final_cost, abs_tol=1e-20)


@pytest.mark.parametrize("n", [1, 7, 14, 20])
def test_problem_of_every_size(n):
    """7 and 14 variables run conga's fixed-size Problem/Solver (as the C++ experiments do),
    other sizes the run-time sized one: the same API and results either way."""
    target = np.linspace(-0.5, 0.5, n)
    problem = conga.Problem(n)
    problem.add_residual(conga.joint_change_residual(target), 2.0)
    problem.add_python_constraint(
        1, lambda q, j: (np.array([q.sum() - 1.0]), np.ones((1, n))) if j
        else np.array([q.sum() - 1.0]))
    problem.set_bounds(np.full(n, -1.0), np.full(n, 1.0))
    assert problem.num_variables == n and problem.num_residual_rows == n
    assert problem.num_constraint_rows == 1
    solver = conga.Solver()
    solver.options.max_iterations = 100
    q, summary = solver.solve(problem, np.zeros(n))
    assert summary.success(), summary
    assert np.allclose(q, target + (1.0 - target.sum()) / n, atol=1e-8)
    assert solver.multipliers.shape == (1,)
    with pytest.raises(ValueError, match="%d values" % n):
        solver.solve(problem, np.zeros(n + 1))


def test_mixed_cdts_and_python_terms(rig):
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    q0 = np.concatenate([conga.franka_panda_home()] * 2)
    problem = conga.Problem(14)
    problem.add_constraint(conga.distance_residual(ws, 0.3))
    problem.add_residual(conga.joint_change_residual(q0))
    problem.add_python_residual(1, lambda q, j: (np.array([q[0] - 0.2]),
                                                 np.eye(1, 14)) if j else np.array([q[0] - 0.2]))
    problem.set_bounds(ws.lower_limits(), ws.upper_limits())
    q, summary = conga.Solver().solve(problem, q0)
    assert summary.success(), summary
    ws.set_configuration(q)
    d = np.linalg.norm(ws.motor1().translation() - ws.motor2().translation())
    assert math.isclose(d, 0.3, abs_tol=1e-9)
