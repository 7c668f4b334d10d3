#!/usr/bin/env python3
"""Scripted grasps whose outcome is obvious, executed by the simulated robot (gaze.robot.sim).

    python3 scripts/scripted_grasp.py                  # the side power grasp around the coke can
    python3 scripts/scripted_grasp.py --offset 0.10    # the same 10 cm aside: closes on air
    python3 scripts/scripted_grasp.py --object mug1 --json

The side power grasp: the wrist's +z (along the fingers) horizontal along world +x, its +y pointing
down (the thumb lowest), the object's vertical axis at (cx, cz) = (47, 160) mm in the wrist frame
(between the finger plane and the thumb), the wrist 7.5 cm above the table, the pre-grasp 10 cm back
with the hand open, 0.6 rad on every flexion joint at the grasp (the grasp of
tests/plugins/robot-sim/side_grasp.h and docs/robot-sim.md).
"""

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cli import gaze, run  # noqa: E402  (gaze from the checkout when not installed)


def actuated_joints(hand_file):
    """[(name, axis)] of the hand file's actuated joints in joint-vector order: every joint of the
    gaze.hand/1 file's links, in file order, that is not coupled to another."""
    with open(hand_file, encoding="utf-8") as f:
        hand = json.load(f)
    joints = []
    for link in hand["links"]:
        joint = link.get("joint")
        if joint and "coupling" not in joint:
            joints.append((joint["name"], tuple(joint.get("axis", (0.0, 0.0, 1.0)))))
    return joints


def side_power_grasp(hand_file, axis_xy=(0.0, 0.0), cx=0.047, cz=0.16, height=0.075,
                     backoff=0.10, flex=0.6):
    """The side power grasp (module docstring) around a vertical axis at world `axis_xy`."""
    joints = actuated_joints(hand_file)
    closed = tuple(flex if abs(axis[2]) < 0.5 else 0.0 for _, axis in joints)
    opened = (0.0,) * len(joints)
    # Columns of the wrist rotation: x = world -y (palm normal), y = world -z, z = world +x.
    # As a quaternion (x y z w): the rotation taking (e_x, e_y, e_z) to (-e_y, -e_z, e_x).
    orientation = (-0.5, 0.5, -0.5, 0.5)
    ax, ay = axis_xy
    # wrist = axis point - R e_x cx - R e_z cz, with R e_x = (0, -1, 0) and R e_z = (1, 0, 0)
    grasp_position = (ax - cz, ay + cx, height)
    pre_position = (grasp_position[0] - backoff, grasp_position[1], grasp_position[2])
    return gaze.Grasp(trajectory=(gaze.Waypoint(gaze.Pose(pre_position, orientation), opened),
                                  gaze.Waypoint(gaze.Pose(grasp_position, orientation), closed)),
                      grasp_type="power")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--object", default="coke", help="paper object id (default coke)")
    parser.add_argument("--offset", type=float, default=0.0,
                        help="move the grasp this far along world y, metres (default 0)")
    parser.add_argument("--hand", default=None, help="gaze.hand/1 file (default: the shipped hand)")
    parser.add_argument("--plugins", default=None,
                        help="plugin folder (default: the standard search path)")
    parser.add_argument("--json", action="store_true", help="print the outcome as JSON")
    args = parser.parse_args(argv)
    hand = args.hand or gaze.data_path(gaze.DEFAULT_HAND)
    grasp = side_power_grasp(hand, axis_xy=(0.0, args.offset))
    with gaze.Context(load_default=not args.plugins, plugins=args.plugins) as ctx:
        robot = ctx.create("gaze.robot.sim", {"scene": {"object": {"id": args.object}, "hand": hand}})
        outcome = robot.execute(grasp)
    if args.json:
        print(json.dumps(outcome.__dict__, indent=2))
    else:
        print("%s: %s (lifted %.1f mm, slip %.1f mm / %.1f deg, %d contact(s) before closure)%s"
              % (args.object, outcome.result, 1000 * outcome.lifted_height,
                 1000 * outcome.slip_translation, outcome.slip_rotation * 57.29577951308232,
                 outcome.contacts_before_closure, "" if outcome.lifted else ": " + outcome.reason))
    return 0


if __name__ == "__main__":
    run(main, "scripted_grasp.py")
