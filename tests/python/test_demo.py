"""scripts/demo.py end to end, as a user runs it."""

import os
import subprocess
import sys
import unittest
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
DEMO = REPO / "scripts" / "demo.py"


def plugin_dir():
    for entry in os.environ.get("GAZE_PLUGIN_PATH", "").split(":"):
        if entry and os.path.isdir(entry):
            return entry
    return str(REPO / "build" / "lib" / "gaze" / "plugins")


def run_demo(*args):
    return subprocess.run([sys.executable, str(DEMO)] + list(args), capture_output=True,
                          text=True, timeout=300, env=dict(os.environ))


class DemoTest(unittest.TestCase):
    def test_runs_with_default_plugins(self):
        result = run_demo()
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("gaze.utility.random", result.stdout)
        self.assertIn("best view:", result.stdout)
        rows = [line for line in result.stdout.splitlines() if line[:5].strip().isdigit()]
        self.assertEqual(len(rows), 34)

    def test_plugins_and_seed(self):
        a = run_demo("--plugins", plugin_dir(), "--seed", "3")
        b = run_demo("--plugins", plugin_dir(), "--seed", "3")
        c = run_demo("--plugins", plugin_dir(), "--seed", "4")
        self.assertEqual(a.returncode, 0, a.stderr)
        self.assertEqual(a.stdout, b.stdout)
        self.assertNotEqual(a.stdout, c.stdout)

    def test_error_is_one_line_without_traceback(self):
        result = run_demo("--plugins", "/nonexistent/gaze-plugins")
        self.assertNotEqual(result.returncode, 0)
        self.assertNotIn("Traceback", result.stderr)
        # The library's own log lines may come first; the script's error is the last line, alone.
        lines = result.stderr.strip().splitlines()
        errors = [line for line in lines if line.startswith("demo.py: error:")]
        self.assertEqual(errors, lines[-1:], result.stderr)
        self.assertIn("/nonexistent/gaze-plugins", lines[-1])

    def test_unknown_utility(self):
        result = run_demo("--plugins", plugin_dir(), "--utility", "gaze.utility.nope")
        self.assertNotEqual(result.returncode, 0)
        self.assertNotIn("Traceback", result.stderr)
        self.assertIn("gaze.utility.nope", result.stderr.strip().splitlines()[-1])


if __name__ == "__main__":
    unittest.main()
