"""gaze.ObjectModel and scripts/export_object.py: the paper objects through the C API, mesh files
written and read back, bad input named."""

import json
import os
import subprocess
import sys
import tempfile
import unittest

import gaze
from scene_support import REPO

PAPER14 = ["bowl_small", "bucket", "chopsticks", "coke", "cup1", "dustpan", "glass2", "guttering",
           "jug", "mrmuscle", "mug1", "rennie", "stand2", "toothpaste"]


class ObjectModelTest(unittest.TestCase):
    def test_the_fourteen_ids(self):
        self.assertEqual(sorted(gaze.paper_object_ids()), sorted(PAPER14))

    def test_info_and_mesh(self):
        with gaze.ObjectModel("coke") as can:
            info = can.info
            vertices, triangles = can.mesh()
        self.assertEqual(info["id"], "coke")
        self.assertGreater(info["mass"], 0.1)
        self.assertEqual(len(vertices), 3 * info["vertex_count"])
        self.assertEqual(len(triangles), 3 * info["triangle_count"])
        self.assertAlmostEqual(min(vertices[2::3]), 0.0, places=6)  # resting on the table
        self.assertTrue(info["closed"])
        self.assertFalse(info["transparent"])
        with gaze.ObjectModel("glass2") as glass:
            self.assertTrue(glass.info["transparent"])

    def test_seeds_vary_the_object_deterministically(self):
        def bounds(seed):
            with gaze.ObjectModel("mug1", seed) as mug:
                return mug.info["bounds"]
        self.assertEqual(bounds(4), bounds(4))
        self.assertNotEqual(bounds(0), bounds(4))

    def test_save_and_load_each_format(self):
        with tempfile.TemporaryDirectory() as tmp, gaze.ObjectModel("mug1") as mug:
            for extension in ("obj", "stl", "ply"):
                path = os.path.join(tmp, "mug1." + extension)
                mug.save(path)
                with gaze.ObjectModel.load(path, mass=0.3) as back:
                    self.assertEqual(back.id, "mug1")
                    self.assertAlmostEqual(back.info["mass"], 0.3)
                    self.assertEqual(back.info["triangle_count"], mug.info["triangle_count"])
                    self.assertEqual(back.info["bounds"], mug.info["bounds"])

    def test_bad_input_is_named(self):
        with self.assertRaisesRegex(gaze.NotFoundError, "teapot"):
            gaze.ObjectModel("teapot")
        with tempfile.TemporaryDirectory() as tmp:
            bad = os.path.join(tmp, "broken.obj")
            with open(bad, "w") as f:
                f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n")
            with self.assertRaisesRegex(gaze.GazeError, "broken.obj: line 4"):
                gaze.ObjectModel.load(bad, mass=0.1)
            with self.assertRaisesRegex(gaze.NotFoundError, "nothing.stl"):
                gaze.ObjectModel.load(os.path.join(tmp, "nothing.stl"), mass=0.1)
            with gaze.ObjectModel("coke") as can, \
                    self.assertRaisesRegex(gaze.InvalidArgumentError, r"\.xyz"):
                can.save(os.path.join(tmp, "can.xyz"))
        with self.assertRaises(gaze.InvalidArgumentError):
            gaze.ObjectModel.load("x.obj", mass="heavy")
        model = gaze.ObjectModel("coke")
        model.close()
        with self.assertRaises(gaze.StateError):
            model.mesh()


class ExportScriptTest(unittest.TestCase):
    def test_exports_ply_and_json(self):
        with tempfile.TemporaryDirectory() as tmp:
            result = subprocess.run(
                [sys.executable, str(REPO / "scripts" / "export_object.py"), "rennie", "cup1",
                 "--format", "ply", "--seed", "2", "--output", tmp],
                capture_output=True, text=True, timeout=120)
            self.assertEqual(result.returncode, 0, result.stderr)
            for stem in ("rennie_s2", "cup1_s2"):
                with open(os.path.join(tmp, stem + ".json")) as f:
                    info = json.load(f)
                self.assertEqual(info["seed"], 2)
                with gaze.ObjectModel.load(os.path.join(tmp, stem + ".ply"), mass=info["mass"]) as m:
                    self.assertEqual(m.info["triangle_count"], info["triangle_count"])
            self.assertEqual(sorted(f for f in os.listdir(tmp) if f.startswith(".")), [])

    def test_unknown_id_is_one_line_and_status_1(self):
        result = subprocess.run([sys.executable, str(REPO / "scripts" / "export_object.py"),
                                 "teapot", "--output", tempfile.gettempdir()],
                                capture_output=True, text=True, timeout=60)
        self.assertEqual(result.returncode, 1)
        self.assertIn("teapot", result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)


if __name__ == "__main__":
    unittest.main()
