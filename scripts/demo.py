#!/usr/bin/env python3
"""Scores the paper's 34 candidate views with a view utility and prints the best one.

    python3 scripts/demo.py                      # default plugin search path
    python3 scripts/demo.py --plugins build/lib/gaze/plugins --seed 3

Until the world model lands this runs the random utility (gaze.utility.random) over the Python
hemisphere view set; it shows the whole path script -> libgaze.so -> plugin -> scores.
"""

import argparse
import os
import sys
from pathlib import Path

try:
    import gaze
except ModuleNotFoundError:  # a source checkout without PYTHONPATH
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bindings" / "python"))
    import gaze


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugins", metavar="PATH", action="append",
                        help="plugin file or directory to load (repeatable); default: the plugin "
                             "search path (GAZE_PLUGIN_PATH, then beside libgaze.so)")
    parser.add_argument("--utility", default="gaze.utility.random", metavar="ID",
                        help="the utility component to run (default: %(default)s)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the utility (default: 0)")
    parser.add_argument("--centre", type=float, nargs=3, default=(0.0, 0.0, 0.0),
                        metavar=("X", "Y", "Z"), help="point the views look at (metres)")
    parser.add_argument("--radii", type=float, nargs="+", default=(0.45, 0.65), metavar="R",
                        help="hemisphere radii in metres (default: 0.45 0.65)")
    return parser.parse_args(argv)


def one_line(text):
    return "; ".join(line.strip() for line in str(text).splitlines() if line.strip())


def main(argv=None):
    args = parse_args(argv)
    with gaze.Context(load_default=not args.plugins, plugins=args.plugins) as ctx:
        components = ctx.components()
        print("libgaze %s (ABI %d.%d.%d) from %s"
              % ((gaze.library_version(),) + gaze.abi_version() + (gaze.library_path(),)))
        print("%d component(s) loaded:" % len(components))
        for c in components:
            print("  %-28s %-18s %-8s %s" % (c.id, c.kind, c.version, c.plugin_path))

        descriptor = ctx.component(args.utility)
        config = {"seed": args.seed} if "seed" in descriptor.defaults else {}
        views = gaze.hemisphere_views(centre=args.centre, radii=args.radii)
        with ctx.create(args.utility, config) as utility:
            scores = utility.evaluate(views, seed=args.seed)
            print("%s config %s" % (utility.id, utility.config))

    print("%5s  %8s %8s %8s  %s" % ("view", "x", "y", "z", "score"))
    for view, score in zip(views, scores):
        print("%5d  %8.4f %8.4f %8.4f  %.6f" % ((view.index,) + view.position + (score,)))
    best = max(range(len(views)), key=lambda i: (scores[i], -i))  # ties: lower index (Eq. 6)
    print("best view: %d at (%.4f, %.4f, %.4f), score %.6f"
          % ((views[best].index,) + views[best].position + (scores[best],)))
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except gaze.GazeError as e:
        print("demo.py: error: %s: %s" % (e.code_name, one_line(e.message)), file=sys.stderr)
        sys.exit(1)
    except gaze.LibraryError as e:
        print("demo.py: error: %s" % one_line(str(e)), file=sys.stderr)
        sys.exit(1)
    except BrokenPipeError:  # `demo.py | head`
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        sys.exit(1)
