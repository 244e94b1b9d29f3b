"""conga from Python beside the same calls in C++ and beside the Python peers: one table.

    build/python-venv/bin/python benchmarks/python/bench_python.py [--peers-python PYTHON]

(after `scripts/test_python.sh`, which builds the extension and the C++ timing program; about
a minute). Columns: the C++ call (`conga_python_reference --time`: the same calls in a C++
loop, same build), the call from Python, the difference (the binding's overhead), and the peers
pinocchio (`pin`), dqrobotics and pygafro, each on its own Panda model. A peer is timed in this
interpreter when it imports here, else in `--peers-python` (an interpreter with them installed,
e.g. `python3 -m venv /tmp/peers && /tmp/peers/bin/pip install numpy pin dqrobotics pygafro`)
by benchmarks/python/bench_peers.py, else shown as "-". Below the table: batch FK + Jacobian
throughput per core for each batch kernel this CPU runs (into new arrays, and into reused
`out=` arrays, which saves the page faults of fresh memory), and the load average (the figures
mean little on a busy machine).
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import timeit

import numpy as np

import conga

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
CALLS = [("fk", "FK"), ("fk_jacobian", "FK + Jacobian"),
         ("relative_absolute_jacobians", "relative + absolute Jacobians"),
         ("rnea", "inverse dynamics (RNEA)")]
PEERS = ["pinocchio", "dqrobotics", "pygafro"]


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


def conga_times():
    panda = conga.franka_panda()
    # Two configurations used in turn, as the C++ loop changes q between calls: the CDTS
    # workspace caches its kinematics for an unchanged q.
    qa = conga.franka_panda_home()
    qb = qa.copy()
    qb[0] += 1e-9
    rig = conga.dual_panda_rig()
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    q2 = [np.concatenate([qa, qa]), np.concatenate([qb, qa])]
    model = conga.DynamicsModel(rig.arm1)
    zero = np.zeros(7)
    state = [0]

    def cdts_call():
        state[0] ^= 1
        ws.set_configuration(q2[state[0]])
        ws.relative_motor_jacobian()
        ws.absolute_motor_jacobian()

    return {
        "fk": per_call_us(lambda: panda.fk(qa)),
        "fk_jacobian": per_call_us(lambda: panda.fk_jacobian(qa)),
        "relative_absolute_jacobians": per_call_us(cdts_call),
        "rnea": per_call_us(lambda: model.rnea(qa, zero, zero)),
    }


def batch_rates(n=200000):
    """{(kernel, threads, reuse): M configurations/s per core} for every batch kernel this CPU
    runs (conga.batch_kernels())."""
    panda = conga.franka_panda()
    rng = np.random.default_rng(0)
    Q = rng.uniform(panda.lower_limits(), panda.upper_limits(), size=(n, 7))
    out = (np.empty((n, 8)), np.empty((n, 8, 7)))
    rates = {}
    try:
        for kernel in conga.batch_kernels():
            conga.set_batch_kernel(kernel)
            for threads in (1, 2):
                for reuse in (False, True):
                    best = min(timeit.repeat(
                        lambda: conga.fk_jacobian_batch(panda, Q, threads=threads,
                                                        out=out if reuse else None),
                        number=1, repeat=5))
                    rates[kernel, threads, reuse] = n / best / 1e6 / threads  # per core
    finally:
        conga.set_batch_kernel("auto")
    return rates


def peer_times(peers_python):
    """{peer: {call: us}}: in this interpreter where a peer imports, else in peers_python."""
    sys.path.insert(0, HERE)
    import bench_peers

    times, missing = {}, []
    for name in PEERS:
        try:
            times[name] = bench_peers.run(name)
        except ImportError:
            missing.append(name)
    if missing and peers_python:
        out = subprocess.run([peers_python, os.path.join(HERE, "bench_peers.py"), "--json"] +
                             missing, capture_output=True, text=True, timeout=90)
        if out.returncode == 0:
            times.update(json.loads(out.stdout))
        else:
            print("bench_python.py: %s failed: %s" % (peers_python, out.stderr.strip()[-300:]),
                  file=sys.stderr)
    return times


def fmt(x, digits=2):
    return "-" if x is None else "%.*f" % (digits, x)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--peers-python", help="an interpreter with pin, dqrobotics, pygafro")
    args = parser.parse_args()
    load_before = os.getloadavg()
    cpp = cpp_times()
    python = conga_times()
    rates = batch_rates()
    peers = peer_times(args.peers_python)

    print("| call [us per call] | conga C++ | conga Python | overhead | %s |"
          % " | ".join(PEERS))
    print("|---|---|---|---|%s" % ("---|" * len(PEERS)))
    for key, label in CALLS:
        c, p = cpp.get(key), python[key]
        row = [label, fmt(c, 3), fmt(p), fmt(p - c) if c is not None else "-"]
        row += [fmt(peers.get(name, {}).get(key)) for name in PEERS]
        print("| %s |" % " | ".join(row))
    print()
    calls = cpp.get("fk_jacobian_single_call_loop")
    print("fk_jacobian_batch, M configurations/s per core (the default kernel: %s). C++: one "
          "single call per row in a loop (200000 configurations, preallocated outputs) %s"
          % (conga.batch_kernel(), fmt(1.0 / calls if calls else None)))
    for kernel in conga.batch_kernels():
        loop = cpp.get("fk_jacobian_loop_" + kernel)
        print("  %-8s: %.2f on 1 thread, %.2f on 2 threads; into reused out= arrays %.2f and "
              "%.2f; the same loop in C++: %s"
              % (kernel, rates[kernel, 1, False], rates[kernel, 2, False],
                 rates[kernel, 1, True], rates[kernel, 2, True],
                 fmt(1.0 / loop if loop else None)))
    print("cpus: %d, load average before %s, after %s"
          % (os.cpu_count(), tuple(round(x, 2) for x in load_before),
             tuple(round(x, 2) for x in os.getloadavg())))


if __name__ == "__main__":
    sys.exit(main())
