"""gaze.grasp.external through the C API: the example planner of docs/examples/external-planner plans
on a gaze.World holding the synthetic can seen from two sides, and a failing planner is an error."""

import math
import os
import sys
import tempfile
import unittest

import gaze
from scene_support import REPO, SENSOR, plugin_dir, synthetic_scene

EXAMPLE = str(REPO / "docs" / "examples" / "external-planner" / "antipodal_planner.py")


class ExternalPlannerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.ctx = gaze.Context(load_default=False, plugins=plugin_dir())
        cls.hand = gaze.data_path(gaze.DEFAULT_HAND)
        cls.world = gaze.World({"hand": cls.hand})
        cls.world.integrate_cloud(synthetic_scene(), sensor_origin=SENSOR)
        back = (-SENSOR[0], -SENSOR[1], SENSOR[2])
        cls.world.integrate_cloud(synthetic_scene(back), sensor_origin=back)

    @classmethod
    def tearDownClass(cls):
        cls.world.close()
        cls.ctx.close()

    def test_the_example_plans_checked_grasps_on_the_world(self):
        planner = self.ctx.create("gaze.grasp.external", {"command": [sys.executable, EXAMPLE]})
        self.assertIsInstance(planner, gaze.GraspSynthesizer)
        grasps = planner.plan(self.world, max_grasps=3, seed=5)
        self.assertGreater(len(grasps), 0)
        self.assertLessEqual(len(grasps), 3)
        scores = [g.log_likelihood for g in grasps]
        self.assertEqual(scores, sorted(scores, reverse=True))
        joints = self.world.hand_info().joint_count
        for g in grasps:
            self.assertEqual(len(g.trajectory), 2)
            self.assertTrue(all(len(w.joints) == joints for w in g.trajectory))
            self.assertAlmostEqual(sum(c.weight for c in g.contacts), 1.0, places=9)
            self.assertTrue(all(abs(math.hypot(*c.normal) - 1.0) < 1e-9 for c in g.contacts))
            # the hand's collision primitives at the grasp, through the world: the joints fit the hand
            self.assertGreater(len(self.world.hand_primitives(g.trajectory[-1].wrist, g.trajectory[-1].joints)), 0)
        again = planner.plan(self.world, max_grasps=3, seed=5)
        self.assertEqual([g.to_dict() for g in again], [g.to_dict() for g in grasps])

    def test_a_failing_planner_is_an_error_with_its_stderr(self):
        with tempfile.TemporaryDirectory() as tmp:
            script = os.path.join(tmp, "fails.py")
            with open(script, "w") as f:
                f.write("import sys\nsys.stdin.read()\nsys.stderr.write('no grasp for you\\n')\nsys.exit(2)\n")
            planner = self.ctx.create("gaze.grasp.external", {"command": [sys.executable, script]})
            with self.assertRaisesRegex(gaze.GazeError, "exited with status 2(.|\n)*no grasp for you"):
                planner.plan(self.world)

    def test_a_missing_program_is_refused_at_creation(self):
        with self.assertRaisesRegex(gaze.GazeError, "gaze-no-such-planner"):
            self.ctx.create("gaze.grasp.external", {"command": ["gaze-no-such-planner"]})


if __name__ == "__main__":
    unittest.main()
