"""Utility.evaluate against the real gaze.utility.random plugin."""

import array
import math
import os
import unittest
from pathlib import Path

import gaze

REPO = Path(__file__).resolve().parents[2]
RANDOM = "gaze.utility.random"

try:
    import numpy
except ImportError:  # numpy is optional
    numpy = None


def plugin_dir():
    for entry in os.environ.get("GAZE_PLUGIN_PATH", "").split(":"):
        if entry and os.path.isdir(entry):
            return entry
    return str(REPO / "build" / "lib" / "gaze" / "plugins")


class EvaluateTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.ctx = gaze.Context(load_default=False, plugins=plugin_dir())
        cls.views = gaze.hemisphere_views()

    @classmethod
    def tearDownClass(cls):
        cls.ctx.close()

    def setUp(self):
        self.utility = self.ctx.create(RANDOM)
        self.addCleanup(self.utility.close)

    def test_one_finite_score_in_unit_interval_per_view(self):
        scores = self.utility.evaluate(self.views)
        self.assertEqual(len(scores), len(self.views))
        for score in scores:
            self.assertIsInstance(score, float)
            self.assertTrue(math.isfinite(score))
            self.assertGreaterEqual(score, 0.0)
            self.assertLess(score, 1.0)
        self.assertGreater(len(set(scores)), 1)

    def test_same_seed_same_scores(self):
        a = self.utility.evaluate(self.views, seed=7)
        b = self.utility.evaluate(self.views, seed=7)
        with self.ctx.create(RANDOM) as other:
            c = other.evaluate(self.views, seed=7)
        self.assertEqual(a, b)
        self.assertEqual(a, c)

    def test_other_seed_other_scores(self):
        self.assertNotEqual(self.utility.evaluate(self.views, seed=1),
                            self.utility.evaluate(self.views, seed=2))

    def test_visited_views(self):
        scores = self.utility.evaluate(self.views, visited=[0, 5, 33])
        self.assertEqual(len(scores), 34)

    def test_visited_out_of_range(self):
        with self.assertRaises(gaze.InvalidArgumentError) as caught:
            self.utility.evaluate(self.views, visited=[34])
        self.assertIn("34", caught.exception.message)
        with self.assertRaises(gaze.InvalidArgumentError):
            self.utility.evaluate(self.views, visited=[-1])

    def test_nan_pose(self):
        views = list(self.views)
        views[3] = gaze.View(3, gaze.Pose((float("nan"), 0.0, 0.3), views[3].orientation))
        with self.assertRaises(gaze.InvalidArgumentError) as caught:
            self.utility.evaluate(views)
        self.assertEqual(caught.exception.code_name, "GAZE_ERROR_INVALID_ARGUMENT")

    def test_non_unit_quaternion(self):
        views = list(self.views)
        views[0] = gaze.View(0, gaze.Pose(views[0].position, (0.0, 0.0, 0.0, 2.0)))
        with self.assertRaises(gaze.InvalidArgumentError):
            self.utility.evaluate(views)

    def test_view_index_must_equal_its_position(self):
        with self.assertRaises(gaze.InvalidArgumentError):
            self.utility.evaluate(self.views[1:])

    def test_views_as_pairs_poses_and_buffers_agree(self):
        expected = self.utility.evaluate(self.views, seed=3)
        pairs = [(v.position, v.orientation) for v in self.views]
        self.assertEqual(self.utility.evaluate(pairs, seed=3), expected)
        self.assertEqual(self.utility.evaluate([v.pose for v in self.views], seed=3), expected)
        flat = array.array("d", [c for p, q in pairs for c in p + q])
        self.assertEqual(self.utility.evaluate(flat, seed=3), expected)
        self.assertEqual(self.utility.evaluate(iter(pairs), seed=3), expected)

    def test_malformed_views(self):
        with self.assertRaises(gaze.InvalidArgumentError):
            self.utility.evaluate([((0, 0), (0, 0, 0, 1))])
        with self.assertRaises(gaze.InvalidArgumentError):
            self.utility.evaluate(array.array("d", [0.0] * 6))
        with self.assertRaises(gaze.InvalidArgumentError):
            self.utility.evaluate(array.array("f", [0.0] * 7))

    def test_intrinsics(self):
        carmine_like = {"width": 640, "height": 480, "fx": 570.3, "fy": 570.3, "cx": 319.5,
                        "cy": 239.5, "min_range": 0.35, "max_range": 1.4}
        scores = self.utility.evaluate(self.views, intrinsics=carmine_like)
        self.assertEqual(len(scores), 34)
        with self.assertRaises(gaze.InvalidArgumentError):
            self.utility.evaluate(self.views, intrinsics={"focal": 1.0})

    def test_grasp_and_contact_quality(self):
        identity = gaze.Pose((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))
        grasp = gaze.Grasp(trajectory=[gaze.Waypoint(identity)], grasp_type="pinch",
                           log_likelihood=-1.0,
                           contacts=[gaze.Contact((0.01 * i, 0.0, 0.0), (0.0, 0.0, 1.0), 0, 0.5)
                                     for i in range(2)])
        scores = self.utility.evaluate(self.views, grasp=grasp, contact_quality=[2.0, 2.5])
        self.assertEqual(len(scores), 34)
        with self.assertRaises(gaze.InvalidArgumentError):
            self.utility.evaluate(self.views, grasp=grasp, contact_quality=[2.0])
        with self.assertRaises(gaze.InvalidArgumentError):
            self.utility.evaluate(self.views, contact_quality=[2.0])
        with self.assertRaises(gaze.InvalidArgumentError):
            self.utility.evaluate(self.views, grasp="power")
        raw, keep = grasp.to_struct()  # the ctypes struct is accepted as it is
        self.assertEqual(len(self.utility.evaluate(self.views, grasp=raw)), 34)
        del keep

    def test_bad_seed(self):
        with self.assertRaises(gaze.InvalidArgumentError):
            self.utility.evaluate(self.views, seed=-1)
        with self.assertRaises(gaze.InvalidArgumentError):
            self.utility.evaluate(self.views, seed=1.5)

    @unittest.skipIf(numpy is None, "numpy is not installed")
    def test_numpy_views(self):
        expected = self.utility.evaluate(self.views, seed=5)
        rows = numpy.array([v.position + v.orientation for v in self.views], dtype=numpy.float64)
        self.assertEqual(self.utility.evaluate(rows, seed=5), expected)
        self.assertEqual(self.utility.evaluate(numpy.asfortranarray(rows), seed=5), expected)
        scores = numpy.asarray(self.utility.evaluate(rows, seed=5))
        self.assertEqual(int(numpy.argmax(scores)), max(range(34), key=lambda i: expected[i]))


if __name__ == "__main__":
    unittest.main()
