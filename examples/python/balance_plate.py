"""Experiment D of the paper (section IV-D, eq. 26) from Python, as examples/balance_plate runs it
in C++: two simulated Pandas lift a 1 kg plate 20 cm and hold it level, MPC at 100 Hz (iLQR,
horizon 10) feeding inverse dynamics at 1 kHz; a 20 N push on hand 1 at t = 3 s for 0.5 s, one
arm yields and the other adapts while the plate stays level.

    python examples/python/balance_plate.py [--duration 6] [--push 1 20 0 0 3 0.5 | --no-push]
                                            [--plant own|mujoco] [--noise STD] [--seed N]
                                            [--plate-mass KG] [--png last_frame.png]

Checks the C++ example's claims (the lift 200 +- 5 mm; during the hold a tilt <= 1 deg and grasp
errors <= 2 mm / 0.01 rad; during the push a peak tilt <= 5 deg and <= 1 deg one second after
it; no torque saturation; the run not aborted), each judged only when the run covered its phase,
and exits 1 when one fails (2 for bad arguments).
"""
import argparse
import math
import sys

import numpy as np

import conga


def parse():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--duration", type=float, default=6.0, help="simulated seconds")
    p.add_argument("--push", nargs=6, metavar=("HAND", "FX", "FY", "FZ", "START", "LENGTH"),
                   help="HAND 1, 2 or plate; force [N] in world axes; window [s] (default: hand "
                   "1, (20, 0, 0) N at 3 s for 0.5 s)")
    p.add_argument("--no-push", action="store_true", help="an undisturbed run")
    p.add_argument("--plant", choices=["own", "mujoco"], default="own")
    p.add_argument("--noise", type=float, default=0.0, help="sigma of the measured q [rad]")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--plate-mass", type=float, default=1.0)
    p.add_argument("--png", help="render the last sample to this PNG (needs conga.has_render)")
    a = p.parse_args()
    if not (0.0 < a.duration <= 3600.0) or not (a.plate_mass > 0.0) or not (a.noise >= 0.0):
        p.error("--duration must be in (0, 3600], --plate-mass > 0, --noise >= 0")
    a.disturbance = None
    if not a.no_push:
        hand, *numbers = a.push or ["1", "20", "0", "0", "3", "0.5"]
        targets = {"1": conga.DisturbanceTarget.hand1, "2": conga.DisturbanceTarget.hand2,
                   "plate": conga.DisturbanceTarget.plate}
        try:
            fx, fy, fz, start, length = (float(x) for x in numbers)
        except ValueError:
            p.error("--push: FX FY FZ START LENGTH must be numbers")
        if hand not in targets or not all(math.isfinite(x) for x in (fx, fy, fz, start, length)) \
                or length < 0.0:
            p.error("--push: HAND is 1, 2 or plate; finite numbers; LENGTH >= 0")
        a.disturbance = conga.Disturbance(targets[hand], start, length, [fx, fy, fz])
    elif a.push:
        p.error("--push and --no-push exclude each other")
    return a


def make_plant(a, rig, q0):
    plate = conga.PlateParameters()
    plate.mass = a.plate_mass
    if a.plant == "mujoco":
        if not conga.has_mujoco:
            sys.exit("balance_plate.py: this build has no MuJoCo plant (component conga::mujoco)")
        o = conga.MujocoPlantOptions()
        o.grasp_configuration = q0
        cls = conga.MujocoPlant
    else:
        o = conga.RigidPlatePlantOptions()
        cls = conga.RigidPlatePlant
    o.plate = plate
    o.noise_seed = a.seed
    o.position_noise_std = a.noise
    o.velocity_noise_std = 10.0 * a.noise
    return cls(o, rig)


def main():
    a = parse()
    rig = conga.dual_panda_rig()
    q0 = conga.plate_grasp_configuration(rig)
    plant = make_plant(a, rig, q0)
    parameters = conga.PlateBalanceParameters()
    parameters.plate_mass = a.plate_mass
    controller = conga.PlateBalanceController(rig, q0, parameters)
    settings = conga.PlateBalanceSettings()
    settings.duration = a.duration
    push = a.disturbance
    settings.push = push
    print("balance_plate.py: lift %.0f cm, hold, %s; %.1f s simulated at 1 kHz, MPC at 100 Hz, "
          "on %s" % (100 * parameters.lift_height, "push on one hand" if push else "no push",
                     a.duration, "MuJoCo" if a.plant == "mujoco" else "conga's own plant"))
    run = conga.run_plate_balance(plant, controller, q0, settings, record=a.png is not None)
    m, timing = run.metrics, run.timing

    p = controller.parameters
    hold_start = p.lift_start + p.lift_duration + settings.settle
    judged_hold = run.simulated_seconds >= hold_start
    judged_push = push is not None and \
        run.simulated_seconds >= push.start + push.duration + settings.recovery
    print("  run: %s (plant %s), %.2f s simulated, real-time factor %.1f"
          % (run.message, run.status.name, run.simulated_seconds, timing.realtime_factor))
    print("  lift: %.1f mm (claim 200 +- 5)" % (1e3 * m.lift_height_m))
    print("  hold: tilt <= %.4f deg (claim <= 1), grasp error <= %.3f mm / %.4f rad (claim <= 2 mm"
          " / 0.01 rad)" % (m.hold_max_tilt_deg, 1e3 * m.hold_max_grasp_error_m,
                            m.hold_max_grasp_error_rad))
    if push is not None:
        after = m.tilt_1s_after_push_deg
        print("  push: peak tilt %.3f deg (claim <= 5), 1 s later %s deg (claim <= 1), other arm "
              "moved %.3f rad" % (m.push_max_tilt_deg,
                                  "n/a" if math.isnan(after) else "%.4f" % after,
                                  m.other_arm_motion_rad))
    print("  torque saturations: %d steps; MPC: %d ticks, %d failed, solve mean %.3f ms, max "
          "%.3f ms" % (m.torque_limit_violations, m.mpc_ticks, m.mpc_failed_ticks,
                       timing.mpc_mean_solve_ms, timing.mpc_max_solve_ms))
    claims = not run.aborted and m.torque_limit_violations == 0
    if judged_hold:
        claims = claims and abs(m.lift_height_m - 0.2) <= 0.005 and m.hold_max_tilt_deg <= 1.0 \
            and m.hold_max_grasp_error_m <= 2e-3 and m.hold_max_grasp_error_rad <= 0.01
    if judged_push:
        claims = claims and m.push_max_tilt_deg <= 5.0 and m.tilt_1s_after_push_deg <= 1.0
    note = ""
    if not judged_hold:
        note = " (the run ended before the hold: lift and hold not judged)"
    elif push is not None and not judged_push:
        note = " (the run ended before the push was over: push not judged)"
    print("  claims: %s%s" % ("hold" if claims else "FAIL", note))

    if a.png:
        if not conga.has_render:
            sys.exit("balance_plate.py: this build has no renderer (conga::render), so no --png")
        scene = conga.Scene()
        scene.add_rig(rig, run.q[-1])
        w, x, y, z = run.plate_orientation[-1]
        pose = conga.Motor.from_translation(run.plate_position[-1]) * \
            conga.Motor(np.array([w, -x, -y, -z, 0, 0, 0, 0]))
        plate = conga.PlateParameters()
        scene.add_box(pose, [plate.length, plate.width, plate.thickness], (0.3, 0.3, 0.35))
        image = conga.Renderer().render(scene, conga.Camera(), 640, 480)
        conga.write_png(image, a.png)
        print("  wrote %s" % a.png)
    return 0 if claims else 1


if __name__ == "__main__":
    sys.exit(main())
