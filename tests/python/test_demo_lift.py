"""scripts/demo_lift.py: every shipped grasp demonstration, executed by the real gaze.robot.sim on its
own training shape (written as an OBJ mesh), lifts it; unreadable demonstrations are named."""

import contextlib
import io
import json
import os
import sys
import tempfile
import unittest

from scene_support import REPO, plugin_dir

sys.path.insert(0, str(REPO / "scripts"))
import demo_lift  # noqa: E402


class DemoLiftTest(unittest.TestCase):
    def test_every_shipped_demonstration_lifts_its_training_shape(self):
        demos = sorted(demo_lift.DEMOS.glob("*.json"))
        self.assertGreaterEqual(len(demos), 2)
        for path in demos:
            with self.subTest(demo=path.name):
                outcome, account = demo_lift.demo_lift(path, plugins=plugin_dir())
                self.assertEqual(outcome.result, "lifted", outcome.reason)
                self.assertGreater(outcome.lifted_height, 0.12)
                # The account covers every phase and the hand grips the shape once it has closed.
                self.assertIn("; hold: ", account)
                hold = account.split("; hold: ")[1].split(";")[0]
                self.assertNotIn("grip 0.0 N", hold)

    def test_the_shapes_mesh_has_the_shapes_extent(self):
        vertices, triangles = demo_lift.shape_mesh({"type": "cylinder", "radius": 0.02, "height": 0.12})
        self.assertAlmostEqual(max(v[0] for v in vertices), 0.02)
        self.assertEqual((min(v[2] for v in vertices), max(v[2] for v in vertices)), (0.0, 0.12))
        self.assertEqual(len(triangles), 4 * demo_lift.CYLINDER_SEGMENTS)
        vertices, triangles = demo_lift.shape_mesh({"type": "box", "size": [0.05, 0.03, 0.12]})
        self.assertEqual(sorted({round(v[1], 6) for v in vertices}), [-0.015, 0.015])
        self.assertEqual(len(triangles), 12)

    def test_unreadable_demonstrations_are_named(self):
        with tempfile.TemporaryDirectory() as tmp:
            cases = {"cone.json": {"grasp_type": "x", "shape": {"type": "cone"}, "waypoints": []},
                     "no_radius.json": {"grasp_type": "x", "shape": {"type": "cylinder"}, "waypoints": []},
                     "no_wrist.json": {"grasp_type": "x", "shape": {"type": "box", "size": [0.1, 0.1, 0.1]},
                                       "waypoints": [{"joints": []}]},
                     "not_a_demo.json": [1, 2]}
            expected = {"cone.json": "neither cylinder nor box", "no_radius.json": "radius",
                        "no_wrist.json": "waypoints[0]", "not_a_demo.json": "not a gaze.grasp-demo/1"}
            for name, content in cases.items():
                path = os.path.join(tmp, name)
                with open(path, "w", encoding="utf-8") as f:
                    json.dump(content, f)
                err = io.StringIO()
                with contextlib.redirect_stderr(err):
                    status = demo_lift.main([path, "--plugins", plugin_dir()])
                self.assertEqual(status, 2, name)
                self.assertIn(path, err.getvalue())
                self.assertIn(expected[name], err.getvalue())


if __name__ == "__main__":
    unittest.main()
