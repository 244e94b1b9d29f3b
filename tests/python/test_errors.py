"""Bad input gives a Python exception with a clear message, never a crash or a silent NaN."""
import numpy as np
import pytest

import conga


def test_wrong_size_q(panda):
    with pytest.raises(ValueError, match="expected 7 joint values"):
        panda.fk(np.zeros(6))
    with pytest.raises(ValueError, match="expected 7 joint values"):
        panda.fk_jacobian(np.zeros(8))


def test_non_finite_q(panda):
    q = conga.franka_panda_home()
    q[2] = np.nan
    with pytest.raises(ValueError, match="non-finite"):
        panda.fk(q)
    with pytest.raises(ValueError, match="not finite"):
        conga.fk_batch(panda, np.stack([q, q]))


def test_single_calls_convert_lists_and_other_dtypes(panda):
    q = conga.franka_panda_home()
    expected = panda.fk(q).coefficients
    assert np.array_equal(panda.fk(list(q)).coefficients, expected)
    assert np.array_equal(panda.fk(tuple(q)).coefficients, expected)
    strided = np.zeros(14)
    strided[::2] = q
    assert np.array_equal(panda.fk(strided[::2]).coefficients, expected)
    assert np.array_equal(panda.fk(np.zeros(7, dtype=np.int32)).coefficients,
                          panda.fk(np.zeros(7)).coefficients)
    with pytest.raises(TypeError):
        panda.fk("seven")
    with pytest.raises(TypeError):
        panda.fk(np.zeros((7, 1)))


def test_batch_dtype_shape_contiguity(panda):
    Q = np.zeros((5, 7))
    with pytest.raises(TypeError, match="float64"):
        conga.fk_batch(panda, Q.astype(np.float32))
    with pytest.raises(TypeError, match="float64"):
        conga.fk_batch(panda, Q.astype(np.int64))
    with pytest.raises(ValueError, match=r"shape \(n, 7\)"):
        conga.fk_batch(panda, np.zeros((5, 6)))
    with pytest.raises(ValueError, match="2-D"):
        conga.fk_batch(panda, np.zeros(7))
    with pytest.raises(ValueError, match="C-contiguous"):
        conga.fk_jacobian_batch(panda, np.zeros((7, 5)).T)
    with pytest.raises(ValueError, match="C-contiguous"):
        conga.fk_batch(panda, np.zeros((10, 7))[::2])
    with pytest.raises(ValueError, match="threads"):
        conga.fk_batch(panda, Q, threads=-1)
    # Empty batches are fine.
    assert conga.fk_batch(panda, np.zeros((0, 7))).shape == (0, 8)


def test_dynamics_errors(panda):
    model = conga.DynamicsModel(panda)
    with pytest.raises(ValueError):
        model.rnea(np.zeros(7), np.zeros(6), np.zeros(7))
    with pytest.raises(ValueError):
        model.mass_matrix(np.full(7, np.inf))
    with pytest.raises(ValueError, match="qd"):
        model.rnea_batch(np.zeros((3, 7)), np.zeros((2, 7)), np.zeros((3, 7)))


def test_workspace_errors(rig):
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    with pytest.raises(RuntimeError, match="no configuration"):
        ws.relative_motor()
    with pytest.raises(ValueError, match="expected 14"):
        ws.set_configuration(np.zeros(7))
    with pytest.raises(ValueError, match="non-finite"):
        ws.set_configuration(np.full(14, np.nan))
    dof3 = conga.load_urdf_string(THREE_JOINTS) if conga.has_urdf else None
    if dof3 is not None:
        with pytest.raises(ValueError, match="7 \\+ 7, 6 \\+ 6 and 7 \\+ 6"):
            conga.DualArmWorkspace(dof3, dof3)


def test_residual_errors(rig):
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    with pytest.raises(ValueError, match="a point"):
        conga.cooperative_reaching_residual(ws, conga.sphere([0, 0, 1], 0.2))
    with pytest.raises(ValueError, match="zero"):
        conga.containment_residual(ws, conga.Multivector())
    with pytest.raises(ValueError, match="min_separation"):
        conga.containment_residual(ws, conga.sphere([0, 0, 1], 0.2), -1.0)
    with pytest.raises(ValueError, match="two lines"):
        conga.line_alignment_residual(ws, conga.point([0, 0, 0]), conga.point([1, 0, 0]))
    with pytest.raises(ValueError, match="not finite"):
        conga.distance_residual(ws, float("nan"))
    # Coincident end effectors: the pointpair residuals refuse instead of returning 0.
    reach = conga.cooperative_reaching_residual(ws, conga.point([0.5, 0.0, 1.3]))
    problem = conga.Problem(7)
    with pytest.raises(ValueError, match="over 14 joints"):
        problem.add_residual(reach)
    with pytest.raises(ValueError, match="expected 14"):
        reach.evaluate(np.zeros(13))


def test_problem_errors():
    problem = conga.Problem(2)
    with pytest.raises(ValueError, match="num_variables"):
        conga.Problem(0)
    with pytest.raises(ValueError, match="rows must be positive"):
        problem.add_python_residual(0, lambda q, j: q)
    with pytest.raises(ValueError, match="weight"):
        problem.add_python_residual(1, lambda q, j: q[:1], weight=-1.0)
    with pytest.raises(ValueError, match="lower bound exceeds"):
        problem.set_bounds([1.0, 1.0], [0.0, 2.0])
    with pytest.raises(ValueError, match="expected 2"):
        conga.Solver().solve(problem, np.zeros(3))


@pytest.mark.parametrize("bad, error, message", [
    (lambda q, j: np.zeros(3) if not j else (np.zeros(3), np.zeros((3, 2))), ValueError,
     "r has 3 entries"),
    (lambda q, j: (np.zeros(1), np.zeros((2, 2))) if j else np.zeros(1), ValueError,
     r"J has shape \(2, 2\)"),
    (lambda q, j: np.zeros(1), TypeError, r"must return \(r, J\)"),
    (lambda q, j: ("text", np.zeros((1, 2))) if j else "text", TypeError, "1-D array"),
    (lambda q, j: 1 / 0, ZeroDivisionError, "division"),
])
def test_python_term_errors_are_raised_by_solve(bad, error, message):
    problem = conga.Problem(2)
    problem.add_python_residual(1, bad)
    with pytest.raises(error, match=message):
        conga.Solver().solve(problem, np.zeros(2))
    # The error is consumed: the problem can be solved again (and raises again).
    with pytest.raises(error):
        conga.Solver().solve(problem, np.zeros(2))


def test_python_term_may_refuse():
    problem = conga.Problem(1)
    problem.add_python_residual(1, lambda q, j: None)
    q, summary = conga.Solver().solve(problem, np.zeros(1))
    assert summary.status == conga.Status.numerical_failure
    assert np.array_equal(q, np.zeros(1))


def test_multivector_type_checks():
    with pytest.raises(ValueError, match="outside the expected type"):
        conga.position(conga.sphere([0, 0, 0], 1.0))
    with pytest.raises(ValueError, match="outside the expected type"):
        conga.point([1, 2, 3]).as_motor()
    with pytest.raises(ValueError, match="expected 32"):
        conga.Multivector(np.zeros(8))
    with pytest.raises(ValueError, match="expected 8"):
        conga.Motor(np.zeros(5))
    with pytest.raises(ValueError, match="k must be"):
        conga.point([1, 2, 3]).grade(6)
    with pytest.raises(ValueError, match="rotation matrix"):
        conga.Motor.from_matrix(np.diag([1.0, 1.0, -1.0, 1.0]))


THREE_JOINTS = """<robot name="three">
  <link name="base"/><link name="a"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="c"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j3" type="prismatic"><parent link="b"/><child link="c"/><origin xyz="0 0 0.5"/><axis xyz="1 0 0"/><limit lower="0" upper="0.2" effort="1" velocity="1"/></joint>
</robot>"""


@pytest.mark.skipif(not conga.has_urdf, reason="built without urdfdom (conga::urdf)")
def test_urdf_errors(tmp_path):
    with pytest.raises(conga.UrdfError, match="missing.urdf"):
        conga.load_urdf(str(tmp_path / "missing.urdf"))
    with pytest.raises(conga.UrdfError):
        conga.load_urdf_string("<robot name='x'><link name='a'/>")
    with pytest.raises(ValueError, match="tip"):
        conga.load_urdf_string(THREE_JOINTS, tip_link="nowhere")


def test_batch_out_arrays(panda):
    Q = np.stack([conga.franka_panda_home()] * 5)
    motors, jacobians = conga.fk_jacobian_batch(panda, Q)
    M, J = np.empty((5, 8)), np.empty((5, 8, 7))
    M2, J2 = conga.fk_jacobian_batch(panda, Q, out=(M, J), threads=2)
    assert M2 is M and J2 is J
    assert np.array_equal(M, motors) and np.array_equal(J, jacobians)
    out = np.empty((5, 8))
    assert conga.fk_batch(panda, Q, out=out) is out and np.array_equal(out, motors)
    G = np.empty((5, 6, 7))
    _, G2 = conga.fk_geometric_batch(panda, Q, out=(np.empty((5, 8)), G))
    assert G2 is G
    with pytest.raises(ValueError, match="expected shape \\(5, 8\\)"):
        conga.fk_batch(panda, Q, out=np.empty((4, 8)))
    with pytest.raises(TypeError, match="float64"):
        conga.fk_batch(panda, Q, out=np.empty((5, 8), dtype=np.float32))
    with pytest.raises(ValueError, match="C-contiguous"):
        conga.fk_batch(panda, Q, out=np.empty((8, 5)).T)
    frozen = np.empty((5, 8))
    frozen.flags.writeable = False
    with pytest.raises(ValueError, match="writable"):
        conga.fk_batch(panda, Q, out=frozen)
    with pytest.raises(TypeError, match="tuple"):
        conga.fk_jacobian_batch(panda, Q, out=M)
    with pytest.raises(TypeError, match="NumPy array"):
        conga.fk_jacobian_batch(panda, Q, out=(M, [1.0]))
    shared = np.empty(40 + 280)
    with pytest.raises(ValueError, match="overlap"):
        conga.fk_jacobian_batch(panda, Q, out=(shared[:40].reshape(5, 8),
                                               shared[20:300].reshape(5, 8, 7)))
    big = np.empty(5 * 7 + 5 * 8)
    Qv = big[:35].reshape(5, 7)
    Qv[:] = Q
    with pytest.raises(ValueError, match="overlaps the input"):
        conga.fk_batch(panda, Qv, out=big[:40].reshape(5, 8))
