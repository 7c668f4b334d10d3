#!/usr/bin/env python3
"""Exports objects to grasp as mesh files (OBJ, STL or PLY) with their properties beside them.

    python3 scripts/export_object.py mug1                      # out/objects/mug1.obj + mug1.json
    python3 scripts/export_object.py mug1 --seed 3 --format ply
    python3 scripts/export_object.py --all --output /tmp/paper14 --format ply
    python3 scripts/export_object.py --list

The JSON holds gaze_object_info: mass, density, centre of mass, inertia, material, generator
parameters, bounds, whether the mesh is closed, and the convex pieces MuJoCo collides.
"""

import argparse
import json
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cli import gaze, run  # noqa: E402  (gaze from the checkout when not installed)


def export(object_id, seed, directory, extension):
    """Writes <directory>/<id>[_s<seed>].<extension> and its .json; returns the mesh path."""
    stem = object_id if seed == 0 else "%s_s%d" % (object_id, seed)
    mesh_path = os.path.join(directory, stem + "." + extension)
    with gaze.ObjectModel(object_id, seed) as model:
        model.save(mesh_path)
        info = model.info
    info["seed"] = seed
    temporary = os.path.join(directory, "." + stem + ".json.tmp")
    with open(temporary, "w", encoding="utf-8") as f:
        json.dump(info, f, indent=2)
        f.write("\n")
    os.replace(temporary, os.path.join(directory, stem + ".json"))
    return mesh_path, info


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("objects", nargs="*", metavar="ID", help="object ids (see --list)")
    parser.add_argument("--all", action="store_true", help="every built-in object")
    parser.add_argument("--list", action="store_true", help="print the built-in ids and exit")
    parser.add_argument("--seed", type=int, default=0, help="0: the paper14 parameters (default)")
    parser.add_argument("--format", choices=("obj", "stl", "ply"), default="obj")
    parser.add_argument("--output", default=os.path.join("out", "objects"), metavar="DIR")
    args = parser.parse_args(argv)
    ids = gaze.paper_object_ids()
    if args.list:
        print("\n".join(ids))
        return 0
    chosen = ids if args.all else args.objects
    if not chosen:
        parser.error("name at least one object id, or --all (ids: %s)" % ", ".join(ids))
    if args.seed < 0:
        parser.error("--seed must be >= 0")
    os.makedirs(args.output, exist_ok=True)
    for object_id in chosen:
        path, info = export(object_id, args.seed, args.output, args.format)
        print("%s: %d triangles, %.3f kg, %d pieces%s" % (
            path, info["triangle_count"], info["mass"], len(info["pieces"]),
            ", transparent" if info["transparent"] else ""))
    return 0


if __name__ == "__main__":
    run(main, "export_object.py")
