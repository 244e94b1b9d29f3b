"""Fig. 2 of the paper from Python (examples/experiments/reach_plane_experiment.cpp): two Pandas
put both end effectors on a plane, once individually (plane ^ X1 and plane ^ X2 stacked) and once
cooperatively (plane x P with the cooperative pointpair), from the same start.

Checks the C++ example's claims (reach_plane.hpp, ReachPlaneClaim) and exits non-zero otherwise:
both solves converge with each end effector within 1e-6 m of the plane, and the two solutions
differ by more than 0.1 rad in joint space.
"""
import sys

import numpy as np

import conga

PLANE_TOLERANCE = 1e-6  # m
MIN_DIFFERENCE = 0.1  # rad, 2-norm
NORMAL = np.array([0.25, 0.1, 1.0]) / np.linalg.norm([0.25, 0.1, 1.0])
DISTANCE = NORMAL @ np.array([0.45, 0.0, 1.25])


def solve(cooperative):
    rig = conga.dual_panda_rig()
    ws = conga.DualArmWorkspace(rig.arm1, rig.arm2)
    plane = conga.plane_from_normal(NORMAL, DISTANCE)
    problem = conga.Problem(ws.dof)
    if cooperative:
        problem.add_residual(conga.containment_residual(ws, plane), 1.0, "plane x P")
    else:
        problem.add_residual(conga.primitive_reaching_residual(ws, conga.Motion.arm1, plane))
        problem.add_residual(conga.primitive_reaching_residual(ws, conga.Motion.arm2, plane))
    problem.set_bounds(ws.lower_limits(), ws.upper_limits())
    options = conga.Options()
    options.min_diagonal = 0.1
    q0 = np.concatenate([conga.franka_panda_home()] * 2)
    q, summary = conga.Solver(options).solve(problem, q0)
    ws.set_configuration(q)
    distances = [NORMAL @ ws.motor1().translation() - DISTANCE,
                 NORMAL @ ws.motor2().translation() - DISTANCE]
    print("%-11s: %s; end effectors %.1e m and %.1e m from the plane (joints moved up to %.2f "
          "rad)" % ("cooperative" if cooperative else "individual", summary.status.name,
                    abs(distances[0]), abs(distances[1]), np.abs(q - q0).max()))
    ok = summary.status == conga.Status.converged and max(map(abs, distances)) < PLANE_TOLERANCE
    return q, ok


def main():
    q_individual, ok_individual = solve(cooperative=False)
    q_cooperative, ok_cooperative = solve(cooperative=True)
    difference = np.linalg.norm(q_individual - q_cooperative)
    holds = ok_individual and ok_cooperative and difference > MIN_DIFFERENCE
    print("the two solutions differ by %.3f rad in joint space (2-norm). %s"
          % (difference, "Claim holds." if holds else "CLAIM NOT MET."))
    return 0 if holds else 1


if __name__ == "__main__":
    sys.exit(main())
