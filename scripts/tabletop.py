"""A mug on a table, rendered as depth images in pure Python (standard library only).

Stands in for a depth camera until the simulator's Embree camera lands: an open mug (outer radius
4 cm, 4 mm wall, 10 cm tall, standing on the origin) on a 1 m x 0.8 m table top at z = 0. Depths
are the optical-axis z of the first hit, 0 where a ray misses or falls outside the camera's range,
as a Carmine reports invalid pixels. Noise-free: the scene is for exercising the pipeline.
"""

import math
from array import array

MUG_RADIUS = 0.04
MUG_WALL = 0.004
MUG_HEIGHT = 0.10
TABLE_HALF = (0.5, 0.4)


def _cylinder_hits(o, d, radius):
    """Ray parameters (t0, t1) where o + t d is inside the infinite vertical cylinder, or None."""
    a = d[0] * d[0] + d[1] * d[1]
    b = 2.0 * (o[0] * d[0] + o[1] * d[1])
    c = o[0] * o[0] + o[1] * o[1] - radius * radius
    if a < 1e-18:
        return (-math.inf, math.inf) if c <= 0.0 else None
    disc = b * b - 4.0 * a * c
    if disc < 0.0:
        return None
    s = math.sqrt(disc)
    return (-b - s) / (2.0 * a), (-b + s) / (2.0 * a)


def first_hit(o, d):
    """Ray parameter of the first surface the ray o + t d meets (t > 1e-9), or math.inf."""
    best = math.inf
    # The table top.
    if d[2] < 0.0:
        t = -o[2] / d[2]
        x, y = o[0] + t * d[0], o[1] + t * d[1]
        if t > 1e-9 and abs(x) <= TABLE_HALF[0] and abs(y) <= TABLE_HALF[1] and \
                math.hypot(x, y) > MUG_RADIUS:
            best = t
    inner = MUG_RADIUS - MUG_WALL
    outer_span = _cylinder_hits(o, d, MUG_RADIUS)
    if outer_span is None:
        return best
    # The outer wall, entered from outside.
    t = outer_span[0]
    if 1e-9 < t < best and 0.0 <= o[2] + t * d[2] <= MUG_HEIGHT:
        best = t
    # The rim (an annulus at the top).
    if d[2] < 0.0:
        t = (MUG_HEIGHT - o[2]) / d[2]
        if 1e-9 < t < best:
            r = math.hypot(o[0] + t * d[0], o[1] + t * d[1])
            if inner <= r <= MUG_RADIUS:
                best = t
        # Through the opening: the inner wall from inside, or the inner bottom.
        if 1e-9 < t < best and math.hypot(o[0] + t * d[0], o[1] + t * d[1]) < inner:
            inner_span = _cylinder_hits(o, d, inner)
            if inner_span is not None:
                exit_t = inner_span[1]
                z = o[2] + exit_t * d[2]
                if exit_t > t and MUG_WALL <= z <= MUG_HEIGHT:
                    best = min(best, exit_t)
                else:
                    tb = (MUG_WALL - o[2]) / d[2]
                    if tb > t:
                        best = min(best, tb)
    return best


def render_depth(pose, intrinsics):
    """A row-major float32 depth image (array('f')) of the scene from camera `pose` (gaze.Pose,
    optical frame: z forward, x right, y down) through `intrinsics` (a dict with width, height, fx,
    fy, cx, cy, min_range, max_range)."""
    k = intrinsics
    r = pose.rotation_matrix()
    o = pose.position
    depth = array("f", bytes(4 * k["width"] * k["height"]))
    i = 0
    for v in range(k["height"]):
        cy = (v - k["cy"]) / k["fy"]
        for u in range(k["width"]):
            cx = (u - k["cx"]) / k["fx"]
            d = (r[0][0] * cx + r[0][1] * cy + r[0][2],
                 r[1][0] * cx + r[1][1] * cy + r[1][2],
                 r[2][0] * cx + r[2][1] * cy + r[2][2])
            t = first_hit(o, d)  # the optical z of d is 1, so t is the depth
            if k["min_range"] <= t <= k["max_range"]:
                depth[i] = t
            i += 1
    return depth


def scaled_carmine(scale):
    """The Carmine 1.09's intrinsics scaled to scale x 640 by scale x 480 pixels."""
    width, height = int(round(640 * scale)), int(round(480 * scale))
    return {"width": width, "height": height, "fx": 583.0 * scale, "fy": 579.0 * scale,
            "cx": (width - 1) / 2.0, "cy": (height - 1) / 2.0, "min_range": 0.35, "max_range": 1.4}
