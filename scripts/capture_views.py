#!/usr/bin/env python3
"""Captures the paper's 34 candidate views of one object with the simulated camera, integrates them
into a world model, and saves what a person needs to check them: a picture of one depth frame and the
object cloud.

    python3 scripts/capture_views.py --object mug1              # out/views/mug1/
    python3 scripts/capture_views.py --object glass2 --profile ideal --views 8

Writes depth_<view>.png (8-bit grey, near = bright, invalid = black) of the first view, cloud.png (Γ
seen from above and aside, shaded by its normals), object.ply
(the merged cloud Γ with normals: MeshLab, CloudCompare), map.bt (octovis) and views.json (per view:
pose, valid pixels, what integration did), each file whole or not at all.
"""

import argparse
import json
import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import pictures  # noqa: E402  (beside this script)
from cli import gaze, run  # noqa: E402  (beside this script)
from sim_views import add_capture_arguments, atomic_write, candidate_views, object_scene  # noqa: E402


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_capture_arguments(p)
    p.add_argument("--resolution", type=float, default=0.0025, help="voxel edge of the map, metres")
    p.add_argument("--output", metavar="DIR", help="default: out/views/<object>")
    p.add_argument("--plugins", metavar="PATH", action="append", help="plugin file or directory")
    args = p.parse_args(argv)
    if not 1 <= args.views <= 34:
        p.error("--views must lie in 1..34")
    return args


def depth_picture(frame):
    return pictures.png_grey(frame.width, frame.height,
                             pictures.depth_rows(frame.depth, frame.width, frame.height))


def main(argv=None):
    args = parse_args(argv)
    out = Path(args.output or os.path.join("out", "views", args.object))
    out.mkdir(parents=True, exist_ok=True)
    scene = object_scene(args.object, args.object_seed, args.profile)
    views = candidate_views(gaze, args.views)
    record = {"object": args.object, "object_seed": args.object_seed, "profile": args.profile,
              "seed": args.seed, "views": []}
    with gaze.Context(load_default=not args.plugins, plugins=args.plugins) as ctx, \
            gaze.World({"resolution": args.resolution}) as world:
        camera = ctx.create("gaze.camera.sim", {"scene": scene})
        record["camera_config"] = camera.config
        for i, view in enumerate(views):
            frame = camera.capture(view.pose, seed=args.seed + i)
            if i == 0:
                atomic_write(out / ("depth_%02d.png" % view.index), depth_picture(frame))
            report = world.integrate_frame(frame)
            valid = frame.valid_pixels()
            print("view %2d: %6d valid pixels; %s" % (view.index, valid, report["segmentation"]["summary"]))
            record["views"].append({"view": view.index, "seed": args.seed + i,
                                    "position": list(view.position),
                                    "orientation": list(view.pose.orientation),
                                    "valid_pixels": valid, "integration": report})
        cloud = world.object_cloud()
        atomic_write(out / "cloud.png", pictures.png_grey(480, 480, pictures.cloud_rows(cloud.points, cloud.normals)))
        world.save(str(out / "object.ply"))
        world.save(str(out / "map.bt"))
        record["object_points"] = world.info().object_point_count
    atomic_write(out / "views.json", (json.dumps(record, indent=2, sort_keys=True) + "\n").encode())
    print("wrote %s: depth_%02d.png, cloud.png, object.ply (%d points), map.bt, views.json"
          % (out, views[0].index, record["object_points"]))
    return 0


if __name__ == "__main__":
    run(main, "capture_views.py")
