"""What the scripts share: `gaze` imported from the package, or from this source checkout without
PYTHONPATH, `run(main, name)`, which turns gaze's errors into one line on stderr and exit 1, and
`lift_log(accounts)`, a log callback that keeps gaze.robot.sim's accounts of its lifts."""

import sys
from pathlib import Path

try:
    import gaze
except ModuleNotFoundError:  # a source checkout without PYTHONPATH
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "bindings" / "python"))
    import gaze

__all__ = ["gaze", "run", "lift_log"]

LIFT_ACCOUNT = "execute_grasp: "
FIRST_PHASE = "approach: "
LIFT_CHECK = "lift check: "


def lift_log(accounts, checks=None):
    """A gaze.Context log callback (with log_level DEBUG): appends each of gaze.robot.sim's lift
    accounts to `accounts` without the verdict the outcome already has ("approach: moved …; close:
    …", docs/robot-sim.md), each line of gaze.grasp.oneshot's lift check ("lift check: grasp 0 by
    score …", docs/grasping.md) to `checks` when given, and prints warnings and errors to stderr as
    the default log would."""
    def log(severity, source, message):
        if checks is not None and severity == gaze.LogSeverity.INFO and LIFT_CHECK in message:
            checks.append(message[message.index(LIFT_CHECK):])
        elif severity == gaze.LogSeverity.DEBUG and message.startswith(LIFT_ACCOUNT):
            # The line is "execute_grasp: <verdict>; approach: …": keep the phases.
            _, found, phases = message.partition("; " + FIRST_PHASE)
            accounts.append(FIRST_PHASE + phases if found else message[len(LIFT_ACCOUNT):])
        elif severity >= gaze.LogSeverity.WARNING:
            print("%s: %s" % (source, message), file=sys.stderr)
    return log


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
