#!/usr/bin/env python3
"""Times DQ Robotics' cooperative dual-task space (C++ core through its Python binding) on two
Pandas mounted as on conga's rig (bases at (0, -0.5, 1) and (0, 0.5, 1)), for docs/benchmarks.md.

Not part of the build: run it by hand with `python3 benchmarks/cdts/cdts_dqrobotics_bench.py`
(needs `pip install dqrobotics`). Reports, per call, the median over repetitions of:
  raw       the Python-level call (process CPU time) (argument conversion + C++ work + result conversion),
  overhead  a binding call of the same shape that does almost no work (numpy vector in, numpy
            8×8 matrix out: haminus8 of a dual quaternion built from an 8-vector),
  raw − overhead, our estimate of the C++ work.
It also checks the absolute-pose Jacobian against central differences of absolute_pose at a
relative rotation of about 2.3 rad (DQ Robotics' absolute Jacobian is documented as approximate).

DQ Robotics' Panda model is its own DH model (end effector at the flange unless set otherwise),
so the work is comparable to ours in kind (two 7-joint FK + Jacobians + CDTS), not bit for bit.
"""
import statistics
import sys
import time
import timeit
from importlib import metadata

import numpy as np

try:
    from dqrobotics import DQ, E_, haminus8, j_, k_, vec8
    from dqrobotics.robot_modeling import DQ_CooperativeDualTaskSpace
    from dqrobotics.robots import FrankaEmikaPandaRobot
except ImportError as error:  # pragma: no cover
    sys.exit(f"dqrobotics is not installed ({error}); pip install dqrobotics")


def median_time(stmt, number, repeat=15):
    # CPU time of this process (like Google Benchmark's "CPU" column): robust to a busy machine.
    times = timeit.repeat(stmt, number=number, repeat=repeat, timer=time.process_time)
    return statistics.median(times) / number


def main():
    arm1 = FrankaEmikaPandaRobot.kinematics()
    arm2 = FrankaEmikaPandaRobot.kinematics()
    arm1.set_reference_frame(1 + 0.5 * E_ * (-0.5 * j_ + 1.0 * k_))
    arm2.set_reference_frame(1 + 0.5 * E_ * (0.5 * j_ + 1.0 * k_))
    cdts = DQ_CooperativeDualTaskSpace(arm1, arm2)

    rng = np.random.default_rng(7)
    lower = np.array([-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973] * 2)
    upper = np.array([2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973] * 2)
    qs = [rng.uniform(lower, upper) for _ in range(64)]
    state = {"k": 0}

    def next_q():
        state["k"] = (state["k"] + 1) & 63
        return qs[state["k"]]

    x8 = vec8(cdts.relative_pose(qs[0]))
    cases = {
        "relative pose": lambda: cdts.relative_pose(next_q()),
        "relative pose Jacobian": lambda: cdts.relative_pose_jacobian(next_q()),
        "absolute pose": lambda: cdts.absolute_pose(next_q()),
        "absolute pose Jacobian": lambda: cdts.absolute_pose_jacobian(next_q()),
        "pose Jacobians of both arms": lambda: (cdts.pose_jacobian1(next_q()), cdts.pose_jacobian2(next_q())),
    }
    overhead = median_time(lambda: haminus8(DQ(x8)), number=20000)
    print(f"dqrobotics {metadata.version('dqrobotics')}, Python {sys.version.split()[0]}, CPU time per call")
    print(f"{'case':32s} {'raw [us]':>10s} {'overhead':>10s} {'raw-overhead':>13s}")
    for name, call in cases.items():
        t = median_time(call, number=2000)
        print(f"{name:32s} {t * 1e6:10.2f} {overhead * 1e6:10.2f} {(t - overhead) * 1e6:13.2f}")

    # Accuracy of the absolute-pose Jacobian: find a configuration with relative angle near 2.3.
    best = None
    for _ in range(4000):
        q = rng.uniform(lower, upper)
        r = vec8(cdts.relative_pose(q))
        angle = 2 * np.arccos(min(1.0, abs(r[0])))
        if best is None or abs(angle - 2.3) < abs(best[1] - 2.3):
            best = (q, angle)
    q, angle = best
    J = np.asarray(cdts.absolute_pose_jacobian(q))
    h = 1e-6
    numeric = np.zeros_like(J)
    for i in range(14):
        dq = np.zeros(14)
        dq[i] = h
        numeric[:, i] = (vec8(cdts.absolute_pose(q + dq)) - vec8(cdts.absolute_pose(q - dq))) / (2 * h)
    error = np.linalg.norm(J - numeric) / np.linalg.norm(numeric)
    print(f"absolute pose Jacobian vs central differences at relative angle {angle:.3f} rad: "
          f"relative Frobenius error {error * 100:.1f} %")


if __name__ == "__main__":
    main()
