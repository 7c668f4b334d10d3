#!/usr/bin/env python3
"""One picture of all 14 paper objects, so a person can check they look like the named things: each
rendered by the simulated camera (ideal profile) from the same pose 0.5 m away, tiled 5 x 3 in the
order of PAPER14 (left to right, top to bottom; the order is also printed and written beside it).

    python3 scripts/objects_picture.py                  # out/objects/paper14.png
    python3 scripts/objects_picture.py --seed 3 --output /tmp/objects
"""

import argparse
import json
import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import pictures  # noqa: E402  (beside this script)
from sim_views import PAPER14, atomic_write  # noqa: E402
from cli import gaze, run  # noqa: E402  (beside this script)

TILE_W, TILE_H, COLUMNS = 213, 160, 5


def tile(frame):
    """The middle two thirds of the frame, scaled down to a tile (nearest pixel)."""
    x0, y0 = frame.width // 6, frame.height // 6
    w, h = frame.width * 2 // 3, frame.height * 2 // 3
    crop = [frame.depth[(y0 + (v * h) // TILE_H) * frame.width + x0 + (u * w) // TILE_W]
            for v in range(TILE_H) for u in range(TILE_W)]
    return pictures.depth_rows(crop, TILE_W, TILE_H)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seed", type=int, default=0, help="object variation (0: the paper14 set)")
    p.add_argument("--output", default=os.path.join("out", "objects"), metavar="DIR")
    p.add_argument("--plugins", metavar="PATH", action="append", help="plugin file or directory")
    args = p.parse_args(argv)
    out = Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    pose = gaze.look_at((0.42, -0.12, 0.3), (0.0, 0.0, 0.06))
    tiles = []
    with gaze.Context(load_default=not args.plugins, plugins=args.plugins) as ctx:
        for name in PAPER14:
            camera = ctx.create("gaze.camera.sim", {"scene": {
                "object": {"id": name, "seed": args.seed}, "camera": {"profile": "ideal"}}})
            tiles.append(tile(camera.capture(pose)))
            camera.close()
    rows_of_tiles = (len(tiles) + COLUMNS - 1) // COLUMNS
    picture = []
    for r in range(rows_of_tiles):
        for v in range(TILE_H):
            row = []
            for c in range(COLUMNS):
                i = r * COLUMNS + c
                row.extend(tiles[i][v] if i < len(tiles) else [0] * TILE_W)
                row.append(255)  # a white line between tiles
            picture.append(row)
        picture.append([255] * len(picture[-1]))
    width = len(picture[0])
    atomic_write(out / "paper14.png", pictures.png_grey(width, len(picture), picture))
    atomic_write(out / "paper14.json", (json.dumps({"seed": args.seed, "columns": COLUMNS,
                                                    "order": list(PAPER14)}, indent=2) + "\n").encode())
    print("wrote %s/paper14.png: %s" % (out, ", ".join(PAPER14)))
    return 0


if __name__ == "__main__":
    run(main, "objects_picture.py")
