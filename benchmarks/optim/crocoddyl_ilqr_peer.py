#!/usr/bin/env python3
"""Crocoddyl's FDDP on the Reach problem of benchmarks/optim/ilqr_bench.cpp, timed beside ours.

The problem (both solvers, row for row): two Pandas of conga's dual-arm rig (arm 1 mounted at
(0, -0.5, 1), arm 2 at (0, +0.5, 1)), x = [q; v] in R^28, u = joint accelerations in R^14,
semi-implicit Euler with dt = 0.01 s over N running nodes and a terminal node. Costs, in
Crocoddyl's convention (a running node costs dt times w * 1/2 |r|^2, the terminal node w * 1/2
|r|^2): both TCP positions minus their targets (ResidualModelFrameTranslation), x - x0
(ResidualModelState), u (ResidualModelControl). Start: both arms at q_home, at rest; cold solves
start from u = 0 (whose roll-out stays at x0, so the start is feasible for both).

Acceleration control in Crocoddyl: DifferentialActionModelFreeInvDynamics with full actuation
sets the differential output to u itself (xout = u), so IntegratedActionModelEuler gives
v' = v + dt u, q' = q + dt v', our Discretization::semi_implicit_euler. It has no cost or
constraint of its own here, but its calc runs pinocchio::rnea and its calcDiff
computeRNEADerivatives for the torques it reports: work our solver does not do, part of
Crocoddyl's price for acceleration control (the phase timings below show how much).

Before timing anything the script checks that the two problems are the same problem:
  1. the TCP positions of its Pinocchio model (built from conga's robots/franka_panda/panda.urdf)
     equal conga's forward kinematics at two configurations to 1e-9 m;
  2. the cost of one fixed control sequence (rolled out from x0) agrees to 1e-10 relative;
  3. cold solves to convergence reach the same optimal cost to 1e-6 relative for every N.
It exits non-zero if any check fails.

Timings (medians over --reps repetitions of >= --min-time s each; with --conga-bench each
repetition runs ilqr_bench once and then Crocoddyl once, so both see the same machine load):
  cold      solve from u = 0 to convergence; per iteration = cold time / backward passes
            (Crocoddyl's count taken with a callback in an untimed run);
  mpc       closed loop at 100 Hz: the plant is the model; per tick, shift the last solution,
            set x0, solve with maxiter = 1. 50-tick episodes from x0 (the opening cold solve is
            not timed), as ilqr_bench's Reach_MpcStep does. The Python-side list shift is outside
            the timer; the list-to-std::vector conversion in the call is inside (a few us).
Both CPU time (process_time, what the table reports, as Google Benchmark's cpu_time) and wall
time are measured. With --conga-bench the table gives ratios Crocoddyl / conga, each the median
of the ratios within the repetition pairs.

Usage:
  python3 -m venv /tmp/crocovenv
  /tmp/crocovenv/bin/pip install crocoddyl==3.2.1 pin==4.0.0   (pin 4.1.0 crashes that wheel)
  /tmp/crocovenv/bin/python benchmarks/optim/crocoddyl_ilqr_peer.py \
      --conga-bench build/bench/benchmarks/optim/ilqr_bench [--horizons 10 20 50 100] [--reps 5]
"""
import argparse
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import time

import numpy as np
import pinocchio as pin
import crocoddyl

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_URDF = os.path.join(HERE, "..", "..", "robots", "franka_panda", "panda.urdf")
MOUNTS = (("arm1_", -0.5), ("arm2_", 0.5))  # conga::robots::dual_panda_rig: (0, y, 1), rpy 0
TCP = "panda_hand_tcp"
EPISODE_TICKS = 50


# ---- the model -------------------------------------------------------------------------------
def dual_panda(urdf_path):
    """Two copies of the Panda URDF under one world link, names prefixed, fingers locked at 0."""
    with open(urdf_path) as f:
        text = f.read()
    start = text.index(">", text.index("<robot")) + 1
    body = re.sub(r"<!--.*?-->", "", text[start:text.rindex("</robot>")], flags=re.S)
    parts = ['<?xml version="1.0"?>', '<robot name="conga_dual_panda">', '<link name="world"/>']
    for prefix, y in MOUNTS:
        parts.append('<joint name="%smount" type="fixed"><parent link="world"/>'
                     '<child link="%spanda_link0"/><origin xyz="0 %r 1" rpy="0 0 0"/></joint>'
                     % (prefix, prefix, y))
        parts.append(re.sub(r'((?:name|link|joint)=")', r"\1" + prefix, body))
    parts.append("</robot>")
    full = pin.buildModelFromXML("\n".join(parts))
    fingers = [full.getJointId(p + "panda_finger_joint%d" % i) for p, _ in MOUNTS for i in (1, 2)]
    model = pin.buildReducedModel(full, fingers, pin.neutral(full))
    # conga's q = [q1; q2], joints 1..7 of each arm: check Pinocchio orders them the same.
    names = [model.names[j] for j in range(1, model.njoints)]
    expected = ["%spanda_joint%d" % (p, i) for p, _ in MOUNTS for i in range(1, 8)]
    if names != expected or model.nq != 14 or model.nv != 14:
        sys.exit("unexpected joint order in the Pinocchio model: %s" % names)
    return model


def tcp_positions(model, data, q):
    pin.framesForwardKinematics(model, data, q)
    return [data.oMf[model.getFrameId(p + TCP)].translation.copy() for p, _ in MOUNTS]


def make_problem(model, spec, horizon):
    dt, w = spec["dt"], spec["weights"]
    x0 = np.array(spec["x0"])
    targets = [np.array(spec["target1"]), np.array(spec["target2"])]
    state = crocoddyl.StateMultibody(model)
    actuation = crocoddyl.ActuationModelFull(state)
    nu = actuation.nu

    def costs(terminal):
        total = crocoddyl.CostModelSum(state, nu)
        for i, (prefix, _) in enumerate(MOUNTS):
            r = crocoddyl.ResidualModelFrameTranslation(state, model.getFrameId(prefix + TCP),
                                                        targets[i], nu)
            total.addCost("tcp%d" % (i + 1), crocoddyl.CostModelResidual(state, r),
                          w["position_terminal"] if terminal else w["position_running"])
        total.addCost("x - x0", crocoddyl.CostModelResidual(
            state, crocoddyl.ResidualModelState(state, x0, nu)),
            w["state_terminal"] if terminal else w["state_running"])
        if not terminal:
            total.addCost("u", crocoddyl.CostModelResidual(
                state, crocoddyl.ResidualModelControl(state, nu)), w["control"])
        return total

    def integrated(terminal):
        dam = crocoddyl.DifferentialActionModelFreeInvDynamics(state, actuation, costs(terminal))
        return crocoddyl.IntegratedActionModelEuler(dam, 0.0 if terminal else dt)

    problem = crocoddyl.ShootingProblem(x0, [integrated(False)] * horizon, integrated(True))
    problem.nthreads = 1
    return problem, x0


# ---- solving ---------------------------------------------------------------------------------
class CountIterations(crocoddyl.CallbackAbstract):
    """Called once per FDDP iteration (after its backward pass and line search)."""

    def __init__(self):
        crocoddyl.CallbackAbstract.__init__(self)
        self.count = 0

    def __call__(self, solver):
        self.count += 1


def cold_solve(problem, x0, maxiter=200, callbacks=None):
    solver = crocoddyl.SolverFDDP(problem)
    if callbacks:
        solver.setCallbacks(callbacks)
    problem.x0 = x0
    xs = [x0] * (problem.T + 1)
    us = [np.zeros(problem.runningModels[0].nu)] * problem.T
    converged = solver.solve(xs, us, maxiter, False)
    return solver, converged


def plant(x, u, dt):
    v = x[14:] + dt * u
    return np.concatenate([x[:14] + dt * v, v])


def timed(run, min_time, reps):
    """run() -> (cpu_s, wall_s, units) for one batch; returns per-unit medians over reps."""
    cpu, wall = [], []
    for _ in range(reps):
        c = w = 0.0
        n = 0
        while w < min_time:
            dc, dw, k = run()
            c, w, n = c + dc, w + dw, n + k
        cpu.append(c / n)
        wall.append(w / n)
    return statistics.median(cpu), statistics.median(wall)


def time_cold(problem, x0, min_time, reps):
    solver = crocoddyl.SolverFDDP(problem)
    xs = [x0] * (problem.T + 1)
    us = [np.zeros(problem.runningModels[0].nu)] * problem.T

    def run():
        problem.x0 = x0
        c0, w0 = time.process_time(), time.perf_counter()
        solver.solve(xs, us, 200, False)
        return time.process_time() - c0, time.perf_counter() - w0, 1

    return timed(run, min_time, reps)


def time_mpc(problem, x0, dt, min_time, reps):
    nu = problem.runningModels[0].nu

    def episode():
        solver, _ = cold_solve(problem, x0)
        x = x0.copy()
        cpu = wall = 0.0
        for _ in range(EPISODE_TICKS):
            x = plant(x, np.array(solver.us[0]), dt)
            xs = list(solver.xs[1:]) + [solver.xs[-1]]
            us = list(solver.us[1:]) + [solver.us[-1]]
            xs[0] = x
            problem.x0 = x
            c0, w0 = time.process_time(), time.perf_counter()
            solver.solve(xs, us, 1, False)
            cpu += time.process_time() - c0
            wall += time.perf_counter() - w0
        assert len(us) == problem.T and us[0].shape == (nu,)
        return cpu, wall, EPISODE_TICKS

    return timed(episode, min_time, reps)


def phases(problem, solver, reps=200):
    """Median time of each FDDP phase over all nodes at the cold solution [s]."""
    xs, us = solver.xs, solver.us

    def med(f):
        t = []
        for _ in range(reps):
            t0 = time.process_time()
            f()
            t.append(time.process_time() - t0)
        return statistics.median(t)

    return {"calc": med(lambda: problem.calc(xs, us)),
            "calcDiff": med(lambda: problem.calcDiff(xs, us)),
            "backwardPass": med(lambda: solver.backwardPass()),
            "forwardPass": med(lambda: solver.forwardPass(1.0))}


# ---- ours, through ilqr_bench ----------------------------------------------------------------
def conga_report(bench):
    out = subprocess.run([bench, "--report_problem"], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def conga_timings(bench, horizon, min_time):
    """One repetition of Reach_Cold/N and Reach_MpcStep/N (Google Benchmark), in seconds."""
    out = subprocess.run(
        [bench, "--benchmark_filter=^Reach_(Cold|MpcStep)/%d$" % horizon,
         "--benchmark_min_time=%g" % min_time, "--benchmark_format=json"],
        check=True, capture_output=True, text=True)
    result = {}
    for b in json.loads(out.stdout)["benchmarks"]:
        scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
        entry = {"cpu": b["cpu_time"] * scale, "wall": b["real_time"] * scale}
        for key in ("per_iteration", "iterations", "cost"):
            if key in b:
                entry[key] = b[key]
        result["cold" if b["run_name"].startswith("Reach_Cold") else "mpc"] = entry
    return result


# ---- main ------------------------------------------------------------------------------------
def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--conga-bench", help="path of ilqr_bench (gives the problem data and our times)")
    ap.add_argument("--problem", help="JSON from `ilqr_bench --report_problem` (instead of running it)")
    ap.add_argument("--urdf", default=DEFAULT_URDF)
    ap.add_argument("--horizons", type=int, nargs="+", default=[10, 20, 50, 100])
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--min-time", type=float, default=0.5, help="seconds per repetition")
    ap.add_argument("--check-only", action="store_true", help="check the problems agree, time nothing")
    a = ap.parse_args()
    if not a.conga_bench and not a.problem:
        ap.error("give --conga-bench or --problem")
    spec = json.load(open(a.problem)) if a.problem else conga_report(a.conga_bench)

    print("crocoddyl %s, pinocchio %s, python %s, %s, %d cores, load %.2f" % (
        crocoddyl.__version__, pin.__version__, platform.python_version(),
        platform.processor() or platform.machine(), os.cpu_count(), os.getloadavg()[0]))
    model = dual_panda(a.urdf)
    data = model.createData()
    failures = 0

    # 1. kinematics
    worst = 0.0
    for c in spec["fk"]:
        p = tcp_positions(model, data, np.array(c["q"]))
        worst = max(worst, np.max(np.abs(p[0] - c["tcp1"])), np.max(np.abs(p[1] - c["tcp2"])))
    ok = worst <= 1e-9
    failures += not ok
    print("check 1, TCP positions vs conga's FK: max difference %.2e m (%s)"
          % (worst, "ok" if ok else "FAILED, > 1e-9"))

    # 2. the cost of one fixed control sequence
    check = spec["cost_check"]
    problem, x0 = make_problem(model, spec, check["horizon"])
    us = [np.array(u) for u in check["controls"]]
    xs = problem.rollout(us)
    cost = problem.calc(xs, us)
    rel = abs(cost - check["cost"]) / abs(check["cost"])
    ok = rel <= 1e-10
    failures += not ok
    print("check 2, cost of a fixed roll-out (N = %d): crocoddyl %.15g, conga %.15g, relative "
          "difference %.1e (%s)" % (check["horizon"], cost, check["cost"], rel,
                                     "ok" if ok else "FAILED, > 1e-10"))

    # 3. optimal costs
    solutions = {s["horizon"]: s for s in spec["solutions"]}
    problems, iterations = {}, {}
    for N in a.horizons:
        problem, x0 = make_problem(model, spec, N)
        counter = CountIterations()
        solver, converged = cold_solve(problem, x0, callbacks=[counter])
        problems[N] = (problem, x0, solver)
        iterations[N] = counter.count
        ours = solutions.get(N)
        if ours is None:
            print("check 3, N = %d: conga reported no solution for this horizon" % N)
            failures += 1
            continue
        rel = abs(solver.cost - ours["cost"]) / abs(ours["cost"])
        du = np.max(np.abs(np.array(solver.us[0]) - np.array(ours["u0"])))
        ok = converged and ours["status"] == "converged" and rel <= 1e-6
        failures += not ok
        print("check 3, N = %3d: optimal cost crocoddyl %.12g (%s, %d iterations), conga %.12g "
              "(%s, %d iterations); relative difference %.1e, max |u0 difference| %.1e (%s)"
              % (N, solver.cost, "converged" if converged else "NOT converged", counter.count,
                 ours["cost"], ours["status"], ours["iterations"], rel, du,
                 "ok" if ok else "FAILED"))
    if failures:
        sys.exit("%d check(s) failed: the problems differ, no timing" % failures)
    if a.check_only:
        return

    # 4. timings: for each horizon, repetitions alternate between ilqr_bench and Crocoddyl, so
    # that both see the same machine load; ratios are taken within each pair.
    dt = spec["dt"]
    rows = []
    for N in a.horizons:
        problem, x0, solver = problems[N]
        reps = {"ours": [], "croc": []}
        for _ in range(a.reps):
            if a.conga_bench:
                reps["ours"].append(conga_timings(a.conga_bench, N, a.min_time))
            cold_cpu, cold_wall = time_cold(problem, x0, a.min_time, 1)
            mpc_cpu, mpc_wall = time_mpc(problem, x0, dt, a.min_time, 1)
            reps["croc"].append({"cold": cold_cpu, "cold_wall": cold_wall, "mpc": mpc_cpu,
                                 "mpc_wall": mpc_wall,
                                 "per_iteration": cold_cpu / iterations[N]})
        med = statistics.median
        croc = {k: med(r[k] for r in reps["croc"]) for k in reps["croc"][0]}
        croc["iterations"] = iterations[N]
        ph = phases(problem, solver)
        print("N = %3d crocoddyl: cold %.3f ms (wall %.3f) / %d iterations = %.1f us per "
              "iteration; MPC tick %.1f us (wall %.1f); phases over %d nodes: %s"
              % (N, 1e3 * croc["cold"], 1e3 * croc["cold_wall"], iterations[N],
                 1e6 * croc["per_iteration"], 1e6 * croc["mpc"], 1e6 * croc["mpc_wall"], N + 1,
                 ", ".join("%s %.1f us" % (k, 1e6 * v) for k, v in ph.items())), flush=True)
        ours = None
        if a.conga_bench:
            o = reps["ours"]
            ours = {"cold": med(r["cold"]["cpu"] for r in o),
                    "cold_wall": med(r["cold"]["wall"] for r in o),
                    "per_iteration": med(r["cold"]["per_iteration"] for r in o),
                    "iterations": o[-1]["cold"]["iterations"],
                    "mpc": med(r["mpc"]["cpu"] for r in o),
                    "mpc_wall": med(r["mpc"]["wall"] for r in o)}
            ratios = {k: med(c[k] / (r["cold"]["cpu"] if k == "cold" else
                                     r["cold"]["per_iteration"] if k == "per_iteration" else
                                     r["mpc"]["cpu"])
                             for r, c in zip(o, reps["croc"]))
                      for k in ("per_iteration", "cold", "mpc")}
            ours["ratios"] = ratios
            print("N = %3d conga:     cold %.3f ms (wall %.3f) / %d iterations = %.1f us per "
                  "iteration; MPC tick %.1f us (wall %.1f)"
                  % (N, 1e3 * ours["cold"], 1e3 * ours["cold_wall"], ours["iterations"],
                     1e6 * ours["per_iteration"], 1e6 * ours["mpc"], 1e6 * ours["mpc_wall"]),
                  flush=True)
        rows.append((N, ours, croc))

    if not a.conga_bench:
        return
    print("\nCPU times, medians of %d alternating repetitions; ratio = Crocoddyl / conga, the "
          "median of the per-repetition ratios; load average now %.2f\n"
          % (a.reps, os.getloadavg()[0]))
    print("| N | per iteration: conga | Crocoddyl | ratio | cold solve: conga (iter.) | "
          "Crocoddyl (iter.) | ratio | MPC tick: conga | Crocoddyl | ratio |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for N, ours, croc in rows:
        r = ours["ratios"]
        print("| %d | %.0f µs | %.0f µs | %.1f× | %.2f ms (%d) | %.2f ms (%d) | %.1f× | %.0f µs | "
              "%.0f µs | %.1f× |" % (N, 1e6 * ours["per_iteration"], 1e6 * croc["per_iteration"],
                                     r["per_iteration"], 1e3 * ours["cold"], ours["iterations"],
                                     1e3 * croc["cold"], croc["iterations"], r["cold"],
                                     1e6 * ours["mpc"], 1e6 * croc["mpc"], r["mpc"]))


if __name__ == "__main__":
    main()
