"""Per-call overhead and batch throughput of the Python bindings, beside the C++ calls.

    build/python-venv/bin/python benchmarks/python/bench_python.py

Prints a Markdown table. The C++ column comes from `conga_python_reference --time` (the same
calls in a C++ loop, same machine, same build). Peers (pinocchio `pin`, `dqrobotics`,
`pygafro`) are timed when importable in the running interpreter, and shown as "-" otherwise.
"""
import glob
import os
import subprocess
import sys
import time
import timeit

import numpy as np

import conga

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def per_call_us(f, number=20000):
    """Best of 5 rounds, microseconds per call."""
    return min(timeit.repeat(f, number=number, repeat=5)) / number * 1e6


def cpp_times():
    paths = sorted(glob.glob(os.path.join(REPO, "build", "python", "*", "reference_path.txt")))
    if not paths:
        return {}
    with open(paths[-1]) as f:
        program = f.read().strip()
    out = subprocess.run([program, "--time"], check=True, capture_output=True, text=True).stdout
    return {name: float(ns) / 1000.0 for name, ns in (line.split() for line in out.splitlines())}


def main():
    panda = conga.franka_panda()
    q = conga.franka_panda_home()
    rig = conga.dual_panda_rig()
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    q2 = np.concatenate([q, q])
    model = conga.DynamicsModel(rig.arm1)
    zero = np.zeros(7)

    def cdts_call():
        ws.set_configuration(q2)
        ws.relative_motor_jacobian()
        ws.absolute_motor_jacobian()

    python = {
        "fk": per_call_us(lambda: panda.fk(q)),
        "fk_jacobian": per_call_us(lambda: panda.fk_jacobian(q)),
        "relative_absolute_jacobians": per_call_us(cdts_call),
        "rnea": per_call_us(lambda: model.rnea(q, zero, zero)),
    }
    baseline = per_call_us(lambda: conga.franka_panda_home(), number=50000)
    cpp = cpp_times()

    rng = np.random.default_rng(0)
    n = 200000
    Q = rng.uniform(panda.lower_limits(), panda.upper_limits(), size=(n, 7))
    batch = {}
    for threads in (1, 2):
        best = min(timeit.repeat(lambda: conga.fk_jacobian_batch(panda, Q, threads=threads),
                                 number=1, repeat=5))
        batch[threads] = n / best / 1e6

    print("| call | C++ [us] | Python [us] | overhead [us] |")
    print("|---|---|---|---|")
    for name, t in python.items():
        c = cpp.get(name)
        print("| %s | %s | %.2f | %s |" % (name, "%.3f" % c if c is not None else "-", t,
                                           "%.2f" % (t - c) if c is not None else "-"))
    print()
    print("Python call returning a new 7-vector (franka_panda_home): %.2f us" % baseline)
    for threads, rate in batch.items():
        print("fk_jacobian_batch, %d thread(s): %.2f M configurations/s" % (threads, rate))
    print("cpus: %d, load average: %s" % (os.cpu_count(), os.getloadavg()))


if __name__ == "__main__":
    sys.exit(main())
