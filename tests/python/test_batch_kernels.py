"""The batch loops (conga.batch_kernels()) against the single calls at many random
configurations: the portable kernel bit for bit, the AVX2 + FMA kernel within FMA rounding."""
import os

import numpy as np
import pytest

import conga

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EPS = np.finfo(float).eps

# How far the AVX2 + FMA kernel may be from the single call. It evaluates the same operations as
# the single call; what differs is rounding only: it fuses a*b + c into one rounding where the
# single call rounds twice, and where it packs four configurations (conga::ChainBatch) the six
# terms of each dM/dq entry are summed in another order. Each such change moves an intermediate
# by at most about an ulp. Every coefficient passes through at most about 64 roundings (7 joint
# products of up to 8 terms each, the joint screw, the 6-term Jacobian product), all on
# quantities of size <= ~1 (unit motors, a reach of about 1 m), so 64 ulps relative to
# max(1, |value|) bounds the difference. Observed over 200 000 random Panda configurations
# (packed and row by row alike): at most 4 ulps on the motors, 8 on dM/dq, 29 on the body-frame
# geometric Jacobian.
FMA_ULPS = 64
FRAMES = (conga.JacobianFrame.world_aligned, conga.JacobianFrame.body)


@pytest.fixture
def restore_kernel():
    yield
    conga.set_batch_kernel("auto")


def configurations(chain, n, seed):
    """Random rows inside the limits, then some far outside them (the sin/cos kernel's range
    reduction) and a few beyond its 1e5 cut-off (the library's fallback)."""
    rng = np.random.default_rng(seed)
    Q = rng.uniform(chain.lower_limits(), chain.upper_limits(), size=(n, chain.dof))
    Q[: n // 10] = rng.uniform(-50.0, 50.0, size=(n // 10, chain.dof))
    Q[n // 10: n // 10 + 5] = rng.uniform(1e5, 3e5, size=(5, chain.dof))
    return np.ascontiguousarray(Q)


def single_calls(chain, Q):
    """What the batch calls must reproduce, one single call per row."""
    motors = np.array([chain.fk(q).coefficients for q in Q])
    pairs = [chain.fk_jacobian(q) for q in Q]
    jacobian_motors = np.array([M.coefficients for M, _ in pairs])
    jacobians = np.array([J for _, J in pairs])
    geometric = {}
    for frame in FRAMES:
        pairs = [chain.fk_geometric(q, frame) for q in Q]
        geometric[frame] = (np.array([M.coefficients for M, _ in pairs]),
                            np.array([G for _, G in pairs]))
    return motors, (jacobian_motors, jacobians), geometric


def batches(chain, Q, threads):
    motors = conga.fk_batch(chain, Q, threads=threads)
    jacobians = conga.fk_jacobian_batch(chain, Q, threads=threads)
    geometric = {frame: conga.fk_geometric_batch(chain, Q, frame, threads=threads)
                 for frame in FRAMES}
    return motors, jacobians, geometric


def flatten(results):
    motors, (jm, J), geometric = results
    parts = [motors, jm, J]
    for frame in FRAMES:
        parts += list(geometric[frame])
    return [np.asarray(p) for p in parts]


def chains():
    """The Panda (Chain<double, 7>) and, with the URDF loader, 6 and 5 joints of its URDF
    (Chain<double, 6> and the run-time sized chain: every kernel instantiation)."""
    out = [("panda", conga.franka_panda)]
    if conga.has_urdf:
        urdf = os.path.join(REPO, "robots", "franka_panda", "panda.urdf")
        out.append(("urdf6", lambda: conga.load_urdf(urdf, tip_link="panda_hand_tcp",
                                                     lock_joints={"panda_joint7": 0.3})))
        out.append(("urdf5", lambda: conga.load_urdf(
            urdf, tip_link="panda_hand_tcp",
            lock_joints={"panda_joint6": 1.9, "panda_joint7": 0.3})))
    return out


@pytest.mark.parametrize("name,make", chains(), ids=[name for name, _ in chains()])
@pytest.mark.parametrize("kernel", conga.batch_kernels())
def test_kernel_matches_the_single_calls(restore_kernel, name, make, kernel):
    chain = make()
    Q = configurations(chain, 4000, seed=len(name))
    expected = flatten(single_calls(chain, Q))
    conga.set_batch_kernel(kernel)
    assert conga.batch_kernel() == kernel
    # 4000 rows on 1 and 3 threads: the avx2_fma kernel packs four configurations at a time
    # (blocks of >= 1024 rows; 1333 = 4 * 333 + 1 leaves a row to the single call), 301 rows:
    # it loops over rows.
    small = slice(0, 301)
    for threads, rows in ((1, slice(None)), (3, slice(None)), (1, small)):
        got = flatten(batches(chain, np.ascontiguousarray(Q[rows]), threads))
        for g, e in zip(got, (e[rows] for e in expected)):
            assert g.shape == e.shape
            if kernel == "portable":
                # The build's own flags: the single call's bits.
                assert np.array_equal(g, e)
            else:
                bound = FMA_ULPS * EPS * np.maximum(1.0, np.abs(e))
                worst = np.max(np.abs(g - e) / bound)
                assert worst <= 1.0, "%s: %.2f of the FMA bound" % (kernel, worst)


def test_kernel_selection(restore_kernel):
    available = conga.batch_kernels()
    assert available[0] == "portable"
    assert set(available) <= {"portable", "avx2_fma"}
    # The default is the fastest kernel this CPU runs.
    assert conga.batch_kernel() == available[-1]
    conga.set_batch_kernel("portable")
    assert conga.batch_kernel() == "portable"
    conga.set_batch_kernel("auto")
    assert conga.batch_kernel() == available[-1]
    with pytest.raises(ValueError, match="unknown kernel"):
        conga.set_batch_kernel("avx512")
    if "avx2_fma" not in available:
        with pytest.raises(ValueError, match="not available"):
            conga.set_batch_kernel("avx2_fma")


def test_kernels_give_the_same_result_on_any_thread_count(restore_kernel, panda):
    Q = configurations(panda, 1001, seed=7)
    for kernel in conga.batch_kernels():
        conga.set_batch_kernel(kernel)
        m1, J1 = conga.fk_jacobian_batch(panda, Q, threads=1)
        m4, J4 = conga.fk_jacobian_batch(panda, Q, threads=4)
        assert np.array_equal(m1, m4) and np.array_equal(J1, J4)
