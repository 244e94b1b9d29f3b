"""Experiment B of the paper from Python (examples/experiments/reach_circle_experiment.cpp):
both end effectors onto a circle (ContainmentResidual as the constraint) while the relative
motor stays as it was (MotorTargetResidual on M_r as the cost).

Checks the C++ example's claims (reach_circle.hpp, ReachCircleClaim) and exits non-zero otherwise.
"""
import sys

import numpy as np

import conga

CIRCLE_TOLERANCE = 1e-6  # m, each end effector from the circle
RELATIVE_ROTATION_TOLERANCE = 1e-6  # rad
RELATIVE_TRANSLATION_TOLERANCE = 1e-6  # m
CENTER, NORMAL, RADIUS = np.array([0.63, 0.0, 1.30]), np.array([0.0, 0.0, 1.0]), 0.55


def distance_to_circle(x):
    d = x - CENTER
    height = d @ NORMAL
    radial = np.linalg.norm(d - height * NORMAL)
    return np.hypot(height, radial - RADIUS)


def main():
    rig = conga.dual_panda_rig()
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    q0 = np.concatenate([conga.franka_panda_home()] * 2)
    ws.set_configuration(q0)
    initial_relative = ws.relative_motor()

    problem = conga.Problem(ws.dof)
    problem.add_residual(conga.motor_target_residual(ws, conga.Motion.relative, initial_relative),
                         1.0, "log(M~r(q0) Mr(q))")
    problem.add_constraint(conga.containment_residual(ws, conga.circle(CENTER, NORMAL, RADIUS)),
                           "C x P")
    problem.set_bounds(ws.lower_limits(), ws.upper_limits())
    options = conga.Options()
    options.max_iterations = 300
    q, summary = conga.Solver(options).solve(problem, q0)

    ws.set_configuration(q)
    distances = [distance_to_circle(ws.motor1().translation()),
                 distance_to_circle(ws.motor2().translation())]
    change = (~initial_relative) * ws.relative_motor()
    c = change.coefficients
    rotation = 2 * np.arctan2(np.linalg.norm(c[1:4]), abs(c[0]))
    translation = np.linalg.norm(change.translation())
    print("%s; end effectors %.2e m and %.2e m from the circle; relative motion changed by "
          "%.2e rad, %.2e m; |dq| %.3f rad" % (summary.status.name, distances[0], distances[1],
                                               rotation, translation, np.abs(q - q0).max()))
    holds = (summary.status == conga.Status.converged and max(distances) < CIRCLE_TOLERANCE
             and rotation < RELATIVE_ROTATION_TOLERANCE
             and translation < RELATIVE_TRANSLATION_TOLERANCE)
    print("Claim holds." if holds else "CLAIM NOT MET.")
    return 0 if holds else 1


if __name__ == "__main__":
    sys.exit(main())
