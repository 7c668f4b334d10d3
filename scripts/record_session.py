#!/usr/bin/env python3
"""Records a simulated session: gaze.camera.sim captures views of one paper object and the frames
are written as a gaze.session/1 folder (docs/replay.md), which gaze.camera.replay serves back.

    python3 scripts/record_session.py --object mug1                    # out/sessions/mug1/, 34 PNG-16 frames
    python3 scripts/record_session.py --object jug --views 8 --format raw --output /tmp/jug
    python3 scripts/record_session.py --format pcd --profile ideal

Formats: png (16-bit greyscale, --depth-scale metres per unit, default 1 mm; 0 = invalid), raw
(little-endian float32 metres, bit-exact) or pcd (binary PCD of the valid pixels back-projected to
the world, VIEWPOINT = the camera pose). View i is captured with noise seed --seed + i.

The folder is written under a temporary name beside the output and renamed into place when it is
complete, so an interrupted run leaves no session (at most a hidden .<name>.tmp.<pid> folder).
"""

import argparse
import json
import math
import os
import shutil
import struct
import sys
from array import array
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import pictures  # noqa: E402  (beside this script)
from cli import gaze, run  # noqa: E402  (beside this script)
from sim_views import add_capture_arguments, candidate_views, fsync_write, object_scene  # noqa: E402

FORMAT = "gaze.session/1"
MAX_UNIT = 65535


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_capture_arguments(p)
    p.add_argument("--format", default="png", choices=("png", "raw", "pcd"), help="frame files (default: png)")
    p.add_argument("--depth-scale", type=float, default=0.001, help="png: metres per unit (default: 0.001)")
    p.add_argument("--output", metavar="DIR", help="the session folder (default: out/sessions/<object>)")
    p.add_argument("--overwrite", action="store_true", help="replace an existing session folder")
    p.add_argument("--plugins", metavar="PATH", action="append", help="plugin file or directory")
    args = p.parse_args(argv)
    if not 1 <= args.views <= 34:
        p.error("--views must lie in 1..34")
    if args.seed < 0:
        p.error("--seed must not be negative")
    if not (math.isfinite(args.depth_scale) and args.depth_scale > 0):
        p.error("--depth-scale must be a positive number of metres")
    return args


def png_units(depth, scale):
    """PNG-16 units of a depth image: round(z / scale), 0 for invalid pixels; and how many valid
    pixels lay beyond 65535 units and became 0."""
    units, clipped = [], 0
    for z in depth:
        if not z > 0.0 or math.isinf(z):
            units.append(0)
            continue
        u = int(z / scale + 0.5)
        if u > MAX_UNIT:
            clipped += 1
            u = 0
        units.append(u)
    return units, clipped


def raw_bytes(depth):
    """Little-endian float32 bytes of an array('f')."""
    values = array("f", depth)
    if sys.byteorder != "little":
        values.byteswap()
    return values.tobytes()


def rotation(q):
    """Row-major R(q) of a unit quaternion x y z w."""
    x, y, z, w = q
    return ((1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)),
            (2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)),
            (2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)))


def world_points(frame):
    """The valid pixels of a DepthFrame back-projected to world x y z (floats, not yet rounded to
    float32): p = R · ((c - cx) z / fx, (r - cy) z / fy, z) + t."""
    k = frame.intrinsics
    r = rotation(frame.camera_pose.orientation)
    t = frame.camera_pose.position
    points = []
    width = frame.width
    for i, z in enumerate(frame.depth):
        if not z > 0.0 or math.isinf(z):
            continue
        x, y = (i % width - k["cx"]) * z / k["fx"], (i // width - k["cy"]) * z / k["fy"]
        points.extend(r[a][0] * x + r[a][1] * y + r[a][2] * z + t[a] for a in range(3))
    return points


def pcd_bytes(points, pose):
    """A binary PCD (x y z float32) with VIEWPOINT tx ty tz qw qx qy qz = `pose`."""
    n = len(points) // 3
    (tx, ty, tz), (qx, qy, qz, qw) = pose.position, pose.orientation
    header = ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n"
              "TYPE F F F\nCOUNT 1 1 1\nWIDTH %d\nHEIGHT 1\nVIEWPOINT %s\nPOINTS %d\nDATA binary\n"
              % (n, " ".join(repr(float(v)) for v in (tx, ty, tz, qw, qx, qy, qz)), n))
    return header.encode("ascii") + struct.pack("<%df" % len(points), *points)


def pose_json(pose):
    return {"position": [float(v) for v in pose.position],
            "orientation": [float(v) for v in pose.orientation]}


def frame_file(args, frame, index):
    """(file name, bytes, extra keys of the frame entry, a note for the log) of one frame."""
    if args.format == "raw":
        return "depth_%02d.f32" % index, raw_bytes(frame.depth), {"depth_raw": "depth_%02d.f32" % index}, ""
    if args.format == "pcd":
        points = world_points(frame)
        name = "cloud_%02d.pcd" % index
        return name, pcd_bytes(points, frame.camera_pose), {"cloud_pcd": name}, "%d points" % (len(points) // 3)
    units, clipped = png_units(frame.depth, args.depth_scale)
    name = "depth_%02d.png" % index
    note = "%d pixels beyond %d units dropped" % (clipped, MAX_UNIT) if clipped else ""
    return (name, pictures.png_grey16(frame.width, frame.height, units),
            {"depth_png": name, "depth_scale": args.depth_scale}, note)


def replace_folder(tmp, out, overwrite):
    """Renames the complete folder `tmp` to `out`; an existing `out` only with `overwrite`."""
    if out.exists():
        if not overwrite:
            raise FileExistsError("%s exists; pass --overwrite to replace it" % out)
        old = out.with_name(".%s.old.%d" % (out.name, os.getpid()))
        os.replace(out, old)
        os.replace(tmp, out)
        shutil.rmtree(old)
    else:
        os.replace(tmp, out)
    fd = os.open(out.parent, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def record(args, tmp):
    """Captures the views into the folder `tmp`; returns the session index."""
    scene = object_scene(args.object, args.object_seed, args.profile)
    views = candidate_views(gaze, args.views)
    frames = []
    with gaze.Context(load_default=not args.plugins, plugins=args.plugins) as ctx:
        camera = ctx.create("gaze.camera.sim", {"scene": scene})
        intrinsics = camera.intrinsics()
        for i, view in enumerate(views):
            seed = args.seed + i
            frame = camera.capture(view.pose, seed=seed)
            name, data, keys, note = frame_file(args, frame, view.index)
            fsync_write(tmp / name, data)
            entry = {"view": view.index, "seed": seed, "pose": pose_json(frame.camera_pose)}
            entry.update(keys)
            frames.append(entry)
            print("view %2d: %6d valid pixels -> %s%s" % (view.index, frame.valid_pixels(), name,
                                                           "; " + note if note else ""))
        source = {"recorder": "scripts/record_session.py", "camera": "gaze.camera.sim",
                  "camera_config": camera.config, "object": args.object, "object_seed": args.object_seed,
                  "first_seed": args.seed}
    return {"format": FORMAT, "intrinsics": intrinsics, "frames": frames, "source": source}


def main(argv=None):
    args = parse_args(argv)
    out = Path(args.output or os.path.join("out", "sessions", args.object)).absolute()
    if out.exists() and not args.overwrite:
        print("record_session.py: error: %s exists; pass --overwrite to replace it" % out, file=sys.stderr)
        return 1
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(".%s.tmp.%d" % (out.name, os.getpid()))
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir()
    try:
        index = record(args, tmp)
        fsync_write(tmp / "session.json", (json.dumps(index, indent=1) + "\n").encode())
        replace_folder(tmp, out, args.overwrite)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    print("wrote %s: session.json and %d %s frames" % (out, len(index["frames"]), args.format))
    return 0


if __name__ == "__main__":
    run(main, "record_session.py")
