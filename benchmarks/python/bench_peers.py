"""Per-call times of the Python peers on the same Panda calls as bench_python.py.

    python3 -m venv /tmp/peers && /tmp/peers/bin/pip install numpy pin dqrobotics pygafro
    /tmp/peers/bin/python benchmarks/python/bench_peers.py            # a Markdown table
    /tmp/peers/bin/python benchmarks/python/bench_peers.py --json pinocchio pygafro

bench_python.py imports run() or calls this script with --json (what it prints in its table).
Each peer with its own Panda model (Pinocchio from robots/franka_panda/panda.urdf, DQ Robotics'
FrankaEmikaPandaRobot, pygafro's FrankaEmikaRobot); a peer that does not import is listed as
missing. Calls: FK, FK + Jacobian, relative + absolute Jacobians (DQ Robotics' cooperative dual
task-space), inverse dynamics.
"""
import json
import sys
import os
import timeit

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
Q = np.array([0.0, -np.pi / 4, 0.0, -3 * np.pi / 4, 0.0, np.pi / 2, np.pi / 4])


def us(f, number=5000):
    return min(timeit.repeat(f, number=number, repeat=5)) / number * 1e6


def fmt(x):
    return "-" if x is None else "%.2f" % x


def pinocchio():
    import pinocchio as pin

    model = pin.buildModelFromUrdf(os.path.join(REPO, "robots", "franka_panda", "panda.urdf"))
    data = model.createData()
    frame = model.getFrameId("panda_hand_tcp")
    q = np.concatenate([Q, np.zeros(model.nq - 7)])
    zero = np.zeros(model.nv)

    def fk():
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacement(model, data, frame)

    return (us(fk), us(lambda: pin.computeFrameJacobian(model, data, q, frame)), None,
            us(lambda: pin.rnea(model, data, q, zero, zero)))


def dqrobotics():
    from dqrobotics.robot_modeling import DQ_CooperativeDualTaskSpace
    from dqrobotics.robots import FrankaEmikaPandaRobot

    robot = FrankaEmikaPandaRobot.kinematics()
    other = FrankaEmikaPandaRobot.kinematics()
    cdts = DQ_CooperativeDualTaskSpace(robot, other)
    q2 = np.concatenate([Q, Q])

    def fk_jacobian():
        robot.fkm(Q)
        robot.pose_jacobian(Q)

    def cooperative():
        cdts.relative_pose_jacobian(q2)
        cdts.absolute_pose_jacobian(q2)

    return us(lambda: robot.fkm(Q)), us(fk_jacobian), us(cooperative), None


def pygafro():
    import pygafro as gafro

    robot = gafro.FrankaEmikaRobot()

    def fk_jacobian():
        robot.getEEMotor(Q)
        robot.getEEAnalyticJacobian(Q)

    return (us(lambda: robot.getEEMotor(Q)), us(fk_jacobian), None,
            us(lambda: robot.getJointTorques(Q, np.zeros(7), np.zeros(7))))


KEYS = ["fk", "fk_jacobian", "relative_absolute_jacobians", "rnea"]
RUNNERS = {"pinocchio": pinocchio, "dqrobotics": dqrobotics, "pygafro": pygafro}


def run(name):
    """{call: us} of one peer (calls it lacks left out). ImportError when it is missing."""
    try:
        times = RUNNERS[name]()
    except ImportError:
        raise
    except Exception as error:  # an incompatible peer counts as missing
        raise ImportError("%s: %s" % (name, error)) from error
    return {k: t for k, t in zip(KEYS, times) if t is not None}


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "--json":
        out = {}
        for name in sys.argv[2:] or list(RUNNERS):
            try:
                out[name] = run(name)
            except ImportError:
                pass
        print(json.dumps(out))
        return
    print("| peer | FK [us] | FK + Jacobian [us] | relative + absolute Jacobians [us] | "
          "inverse dynamics [us] |")
    print("|---|---|---|---|---|")
    for name in RUNNERS:
        try:
            times = run(name)
        except ImportError as error:
            print("| %s | missing: %s | | | |" % (name, error))
            continue
        print("| %s | %s |" % (name, " | ".join(fmt(times.get(k)) for k in KEYS)))
    print("load average: %s" % (os.getloadavg(),))


if __name__ == "__main__":
    main()
