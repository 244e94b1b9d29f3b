"""Experiment A of the paper from Python (examples/experiments/reach_point_experiment.cpp): one
point target, the constraint E = (X_t ^ X1 ^ X2) / |x1 - x2| with minimal joint change. The arm
nearer the target reaches it; the other one does not move.

The constraint is a Python term built from the workspace's C++ quantities (the cooperative
reaching residual and the end-effector point Jacobians), as reach_point.hpp builds it in C++.
Checks the C++ example's claims (ReachPointClaim) and exits non-zero otherwise.
"""
import sys

import numpy as np

import conga

REACH_TOLERANCE = 1e-6  # m
OTHER_ARM_TOLERANCE = 1e-5  # rad
TARGETS = [np.array([0.45, -0.30, 1.30]), np.array([0.40, 0.65, 1.20])]


def separated_reaching(ws, target):
    """f(q, want_jacobian) for E / d, d = |x1 - x2|, J = (J_E - E dd) / d."""
    reach = conga.cooperative_reaching_residual(ws, conga.point(target), min_separation=0.0)
    n1 = ws.dof1

    def f(q, want_jacobian):
        E, J_E = reach.evaluate(q)  # sets the workspace to q
        x1, x2 = conga.position(ws.point1()), conga.position(ws.point2())
        d = np.linalg.norm(x1 - x2)
        if d < 1e-9:
            return None  # the coincident zero: not evaluable here
        if not want_jacobian:
            return E / d
        dx = np.zeros((3, ws.dof))
        dx[:, :n1] = ws.point1_jacobian()[:3]
        dx[:, n1:] = -ws.point2_jacobian()[:3]
        dd = (x1 - x2) @ dx / d
        return E / d, (J_E - np.outer(E, dd) / d) / d

    return f


def main():
    rig = conga.dual_panda_rig()
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    q0 = np.concatenate([conga.franka_panda_home()] * 2)
    holds = True
    for target in TARGETS:
        problem = conga.Problem(ws.dof)
        problem.add_residual(conga.joint_change_residual(q0), 1.0, "joint change")
        problem.add_python_constraint(10, separated_reaching(ws, target), "X_t ^ P / d")
        problem.set_bounds(ws.lower_limits(), ws.upper_limits())
        q, summary = conga.Solver().solve(problem, q0)
        ws.set_configuration(q)
        errors = [np.linalg.norm(ws.motor1().translation() - target),
                  np.linalg.norm(ws.motor2().translation() - target)]
        arm = 1 if errors[0] <= errors[1] else 2
        motion = [np.abs(q[:7] - q0[:7]).max(), np.abs(q[7:] - q0[7:]).max()]
        ok = (summary.status == conga.Status.converged and min(errors) <= REACH_TOLERANCE
              and motion[2 - arm] <= OTHER_ARM_TOLERANCE)
        print("target (%.2f, %.2f, %.2f): %s; arm %d reaches it to %.1e m (moving up to %.2f "
              "rad); arm %d moves %.1e rad. %s"
              % (*target, summary.status.name, arm, min(errors), motion[arm - 1], 3 - arm,
                 motion[2 - arm], "Claim holds." if ok else "CLAIM NOT MET."))
        holds = holds and ok
    return 0 if holds else 1


if __name__ == "__main__":
    sys.exit(main())
