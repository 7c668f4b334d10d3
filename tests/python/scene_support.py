"""What several Python tests share: a synthetic cylinder-on-a-table cloud and the plugin directory."""

import math
import os
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SENSOR = (0.4, 0.0, 0.35)
RADIUS = 0.033
HEIGHT = 0.12


def plugin_dir():
    """The first directory of GAZE_PLUGIN_PATH, else the build tree's plugin directory."""
    for entry in os.environ.get("GAZE_PLUGIN_PATH", "").split(os.pathsep):
        if entry and os.path.isdir(entry):
            return entry
    return str(REPO / "build" / "lib" / "gaze" / "plugins")


def synthetic_scene(sensor=SENSOR):
    """The front-facing half of a vertical cylinder (radius 3.3 cm, height 12 cm, on the origin)
    and a z = 0 table grid around it, as (x, y, z) triples seen from `sensor`."""
    points = []
    facing = math.atan2(sensor[1], sensor[0])
    for k in range(41):
        theta = facing - math.pi / 2 + math.pi * k / 40
        x, y = RADIUS * math.cos(theta), RADIUS * math.sin(theta)
        points.extend((x, y, HEIGHT * j / 60) for j in range(1, 61))
    for i in range(-40, 41):
        for j in range(-40, 41):
            x, y = i * 0.005, j * 0.005
            if math.hypot(x, y) > RADIUS:
                points.append((x, y, 0.0))
    return points
