#!/usr/bin/env python3
"""Regenerates data/grasp-models/*.json from data/grasp-models/demos/*.json with the learning tool
(build/bin/gaze-oneshot-learn, built with the gaze-oneshot-learn target).

    python3 scripts/learn_grasp_models.py [--tool build/bin/gaze-oneshot-learn]
"""

import argparse
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tool", default=str(REPO / "build" / "bin" / "gaze-oneshot-learn"))
    args = parser.parse_args(argv)
    demos = sorted((REPO / "data" / "grasp-models" / "demos").glob("*.json"))
    if not demos:
        print("no demonstration in data/grasp-models/demos", file=sys.stderr)
        return 1
    for demo in demos:
        out = REPO / "data" / "grasp-models" / demo.name
        result = subprocess.run([args.tool, str(demo), str(out)], check=False)
        if result.returncode != 0:
            print("learn_grasp_models.py: %s failed" % demo.name, file=sys.stderr)
            return result.returncode
    return 0


if __name__ == "__main__":
    sys.exit(main())
