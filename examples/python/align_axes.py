"""Experiment C of the paper from Python (examples/experiments/align_axes_experiment.cpp):

- eq. 24: align the end effectors' x axes (LineAlignmentResidual) with minimal joint change;
- eq. 25: level the absolute frame's z axis (AbsoluteLineResidual) from a tilted start.

Checks the C++ example's claims (align_axes.hpp, AlignAxesClaim) and exits non-zero otherwise.
"""
import sys

import numpy as np

import conga

ANGLE_TOLERANCE = 1e-6  # rad, between the two x axes
DISTANCE_TOLERANCE = 1e-6  # m, between the two x axes
TILT_TOLERANCE = 1e-6  # rad, absolute z axis from vertical


def options():
    """As align_axes_experiment.cpp: the default initial damping, at most 300 iterations."""
    o = conga.Options()
    o.max_iterations = 300
    return o


def minimal_change(ws, q0, constraint):
    problem = conga.Problem(ws.dof)
    problem.add_residual(conga.joint_change_residual(q0), 1.0, "joint change")
    problem.add_constraint(constraint)
    problem.set_bounds(ws.lower_limits(), ws.upper_limits())
    return problem


def line_of(M, axis):
    """(point, unit direction) of the end-effector axis moved by M."""
    L = conga.apply(M, conga.line_through([0, 0, 0], axis))
    return conga.closest_point_to_origin(L), conga.direction(L)


def angle(a, b):
    return np.arctan2(np.linalg.norm(np.cross(a, b)), abs(np.dot(a, b)))


def main():
    rig = conga.dual_panda_rig()
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    home = np.concatenate([conga.franka_panda_home()] * 2)

    x_axis = conga.line_through([0, 0, 0], [1, 0, 0])
    problem = minimal_change(ws, home, conga.line_alignment_residual(ws, x_axis, x_axis))
    q, summary = conga.Solver(options()).solve(problem, home)
    ws.set_configuration(q)
    p1, d1 = line_of(ws.motor1(), [1, 0, 0])
    p2, d2 = line_of(ws.motor2(), [1, 0, 0])
    misalignment = angle(d1, d2)
    offset = np.linalg.norm(np.cross(p2 - p1, d1))
    print("eq. 24: %s; angle %.2e rad, distance %.2e m, |dq| %.3f rad"
          % (summary.status.name, misalignment, offset, np.abs(q - home).max()))
    ok24 = (summary.status == conga.Status.converged and misalignment < ANGLE_TOLERANCE
            and offset < DISTANCE_TOLERANCE)

    tilted = home.copy()
    tilted[5] += 0.45
    tilted[12] += 0.45
    tilted[4] += 0.30
    z_axis = conga.line_through([0, 0, 0], [0, 0, 1])
    ws.set_configuration(tilted)
    _, z0 = line_of(ws.absolute_motor(), [0, 0, 1])
    problem = minimal_change(ws, tilted, conga.absolute_line_residual(ws, z_axis))
    q, summary = conga.Solver(options()).solve(problem, tilted)
    ws.set_configuration(q)
    _, z = line_of(ws.absolute_motor(), [0, 0, 1])
    tilt = angle(z, [0, 0, 1])
    print("eq. 25: %s; tilt %.3f -> %.2e rad, |dq| %.3f rad"
          % (summary.status.name, angle(z0, [0, 0, 1]), tilt, np.abs(q - tilted).max()))
    ok25 = summary.status == conga.Status.converged and tilt < TILT_TOLERANCE

    holds = ok24 and ok25
    print("Claim holds." if holds else "CLAIM NOT MET.")
    return 0 if holds else 1


if __name__ == "__main__":
    sys.exit(main())
