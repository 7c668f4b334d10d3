"""gaze.grasp.oneshot end to end: a World built from two gaze.camera.sim views of the paper's mug,
grasps planned with the `fast` profile, checked, and the top one executed by gaze.robot.sim (its
outcome is reported, not asserted: whether it lifts is a measurement)."""

import json
import math
import os
import time
import unittest

import gaze
from scene_support import plugin_dir

OBJECT = "mug1"
CENTRE = (0.0, 0.0, 0.05)
VIEWS = (0, 9)  # two views of gaze.hemisphere_views about the mug, on different sides


def scene_configs(object_id):
    """(camera config, robot config) putting `object_id` on the table at the origin: one gaze.scene/1
    scene for both (docs/scene.md)."""
    scene = {"object": {"id": object_id}}
    return ({"scene": scene}, {"scene": scene})


def mug_world(ctx):
    """A World whose Γ is integrated from two sim-camera frames of the mug."""
    camera_config, _ = scene_configs(OBJECT)
    camera = ctx.create("gaze.camera.sim", camera_config)
    world = gaze.World({"hand": gaze.data_path(gaze.DEFAULT_HAND)})
    views = gaze.hemisphere_views(centre=CENTRE)
    for step, index in enumerate(VIEWS):
        world.integrate_frame(camera.capture(views[index].pose, seed=step))
    return world


class OneShotPlanTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.ctx = gaze.Context(load_default=False, plugins=plugin_dir())
        cls.world = mug_world(cls.ctx)
        cls.synthesizer = cls.ctx.create("gaze.grasp.oneshot", {"profile": "fast"})
        started = time.monotonic()
        cls.grasps = cls.synthesizer.plan(cls.world, seed=7)
        cls.seconds = time.monotonic() - started

    @classmethod
    def tearDownClass(cls):
        cls.world.close()
        cls.ctx.close()

    def test_ranked_grasps(self):
        print("\ngaze.grasp.oneshot fast: %d grasps in %.2f s" % (len(self.grasps), self.seconds))
        self.assertGreater(len(self.grasps), 0)
        scores = [g.log_likelihood for g in self.grasps]
        self.assertEqual(scores, sorted(scores, reverse=True))
        for g in self.grasps:
            self.assertIn(g.grasp_type, ("power", "pinch", "top_pinch"))
            self.assertGreaterEqual(len(g.trajectory), 10)
            self.assertGreater(len(g.contacts), 0)
            self.assertAlmostEqual(sum(c.weight for c in g.contacts), 1.0, places=6)
            links = sorted({c.link for c in g.contacts})
            self.assertEqual(len(g.link_normals), len(links))
            for n in g.link_normals:
                self.assertAlmostEqual(math.sqrt(sum(v * v for v in n)), 1.0, places=6)

    def test_same_seed_same_grasps(self):
        again = self.synthesizer.plan(self.world, seed=7)
        self.assertEqual([g.to_dict() for g in again], [g.to_dict() for g in self.grasps])

    def test_execute_top_grasp(self):
        _, robot_config = scene_configs(OBJECT)
        robot = self.ctx.create("gaze.robot.sim", robot_config)
        top = self.grasps[0]
        outcome = robot.execute(top)
        print("\ntop grasp (%s, log-likelihood %.2f): %s" % (top.grasp_type, top.log_likelihood,
                                                             json.dumps(outcome.__dict__)))
        self.assertIn(outcome.result, ("lifted", "dropped", "slipped", "unreachable"))


if __name__ == "__main__":
    unittest.main()
