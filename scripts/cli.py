"""What the scripts share: `gaze` imported from the package, or from this source checkout without
PYTHONPATH, and `run(main, name)`, which turns gaze's errors into one line on stderr and exit 1."""

import sys
from pathlib import Path

try:
    import gaze
except ModuleNotFoundError:  # a source checkout without PYTHONPATH
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bindings" / "python"))
    import gaze

__all__ = ["gaze", "run"]


def run(main, name):
    """Exits with main()'s status; a gaze error is one line "<name>: error: ..." and status 1."""
    try:
        sys.exit(main())
    except gaze.GazeError as e:
        print("%s: error: %s: %s" % (name, e.code_name, " ".join(str(e.message).split())),
              file=sys.stderr)
    except gaze.LibraryError as e:
        print("%s: error: %s" % (name, " ".join(str(e).split())), file=sys.stderr)
    sys.exit(1)
