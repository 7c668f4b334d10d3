#!/usr/bin/env python3
"""Executes a grasp demonstration (gaze.grasp-demo/1, data/grasp-models/demos/) in gaze.robot.sim on
its own training shape: the shape is written as an OBJ mesh, placed as the scene's object, and the
demonstrated waypoints are run as the grasp. A demonstration a planner learns from should at least
lift what it was demonstrated on.

    python3 scripts/demo_lift.py                                  # every shipped demonstration
    python3 scripts/demo_lift.py data/grasp-models/demos/pinch.json --mass 0.3

Prints, per demonstration, the verdict and the robot's account of each phase (docs/robot-sim.md).
Exits 1 when a demonstration does not lift, 2 when one cannot be read (the message names the file and
what is wrong).
"""

import argparse
import json
import math
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cli import gaze, lift_log, run  # noqa: E402  (gaze from the checkout when not installed)

REPO = Path(__file__).resolve().parents[1]
DEMOS = REPO / "data" / "grasp-models" / "demos"
CYLINDER_SEGMENTS = 48


def shape_mesh(shape):
    """(vertices, triangles) of a demonstration's shape: a cylinder (radius, height) or a box (size),
    base on z = 0, centred on the z axis, as demonstration.cpp builds its training cloud."""
    try:
        return _shape_mesh(shape)
    except (KeyError, TypeError, AttributeError) as e:
        raise ValueError("shape: needs type and radius + height (cylinder) or size (box) (%s)" % e) from None


def _shape_mesh(shape):
    kind = shape.get("type")
    if kind == "cylinder":
        r, h, n = float(shape["radius"]), float(shape["height"]), CYLINDER_SEGMENTS
        vertices = [(r * math.cos(2 * math.pi * i / n), r * math.sin(2 * math.pi * i / n), z)
                    for z in (0.0, h) for i in range(n)]
        vertices += [(0.0, 0.0, 0.0), (0.0, 0.0, h)]
        triangles = []
        for i in range(n):
            j = (i + 1) % n
            triangles += [(i, j, n + j), (i, n + j, n + i), (2 * n, j, i), (2 * n + 1, n + i, n + j)]
        return vertices, triangles
    if kind == "box":
        sx, sy, sz = (float(v) for v in shape["size"])
        vertices = [(x * sx / 2, y * sy / 2, (z + 1) * sz / 2) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
        quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
        return vertices, [t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))]
    raise ValueError("shape.type %r is neither cylinder nor box" % (kind,))


def write_obj(path, vertices, triangles):
    with open(path, "w", encoding="utf-8") as f:
        for v in vertices:
            f.write("v %.6f %.6f %.6f\n" % v)
        for t in triangles:
            f.write("f %d %d %d\n" % tuple(i + 1 for i in t))


def demonstrated_grasp(demo):
    """The demonstration's waypoints as a gaze.Grasp (pre-grasp first)."""
    waypoints = []
    for i, w in enumerate(demo["waypoints"]):
        try:
            pose = gaze.Pose(tuple(w["wrist"]["position"]), tuple(w["wrist"]["orientation"]))
            waypoints.append(gaze.Waypoint(pose, tuple(w["joints"])))
        except (KeyError, TypeError) as e:
            raise ValueError("waypoints[%d]: needs wrist.position, wrist.orientation and joints (%s)" % (i, e)) from None
    return gaze.Grasp(trajectory=tuple(waypoints), grasp_type=demo["grasp_type"])


def demo_lift(demo_path, mass=0.2, plugins=None):
    """(gaze.GraspOutcome, the robot's phase account) of the demonstration at `demo_path`."""
    with open(demo_path, encoding="utf-8") as f:
        demo = json.load(f)
    for key in ("grasp_type", "shape", "waypoints"):
        if not isinstance(demo, dict) or key not in demo:
            raise ValueError("no \"%s\": not a gaze.grasp-demo/1 demonstration" % key)
    grasp = demonstrated_grasp(demo)
    accounts = []

    with tempfile.TemporaryDirectory() as tmp:
        mesh = Path(tmp) / "shape.obj"
        write_obj(mesh, *shape_mesh(demo["shape"]))
        with gaze.Context(load_default=not plugins, plugins=plugins, log=lift_log(accounts),
                          log_level=gaze.LogSeverity.DEBUG) as ctx:
            robot = ctx.create("gaze.robot.sim", {"scene": {"object": {"mesh": str(mesh), "mass": mass}}})
            outcome = robot.execute(grasp)
    return outcome, accounts[-1] if accounts else ""


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("demos", nargs="*", help="gaze.grasp-demo/1 files (default: data/grasp-models/demos/*.json)")
    parser.add_argument("--mass", type=float, default=0.2, help="the shape's mass, kg (default 0.2)")
    parser.add_argument("--plugins", default=None, help="plugin folder (default: the standard search path)")
    args = parser.parse_args(argv)
    demos = args.demos or sorted(str(p) for p in DEMOS.glob("*.json"))
    failed = 0
    for path in demos:
        try:
            outcome, account = demo_lift(path, args.mass, args.plugins)
        except (OSError, ValueError) as e:  # json.JSONDecodeError is a ValueError
            print("demo_lift.py: error: %s: %s" % (path, e), file=sys.stderr)
            return 2
        print("%s: %s%s\n  %s" % (path, outcome.result, ", clean" if outcome.clean else "", account))
        failed += not outcome.lifted
    return 1 if failed else 0


if __name__ == "__main__":
    run(main, "demo_lift.py")
