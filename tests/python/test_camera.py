"""gaze.Camera over libgaze.so with the real gaze.camera.sim plugin: frames of a paper object, seeds,
integration into a World, argument checks; and scripts/capture_views.py and objects_picture.py end to
end."""

import json
import math
import os
import subprocess
import sys
import tempfile
import unittest
import zlib
from pathlib import Path

import gaze
from scene_support import REPO, plugin_dir

EYE, TARGET = (0.45, 0.0, 0.35), (0.0, 0.0, 0.05)


class CameraTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.ctx = gaze.Context(load_default=False, plugins=plugin_dir())
        scene = {"object": {"id": "mug1"}}
        cls.camera = cls.ctx.create("gaze.camera.sim", {"scene": scene})
        cls.ideal = cls.ctx.create("gaze.camera.sim", {"scene": dict(scene, camera={"profile": "ideal"})})
        cls.pose = gaze.look_at(EYE, TARGET)

    @classmethod
    def tearDownClass(cls):
        cls.ctx.close()

    def test_is_a_camera_with_the_carmine_intrinsics(self):
        self.assertIsInstance(self.camera, gaze.Camera)
        k = self.camera.intrinsics()
        self.assertEqual((k["width"], k["height"]), (640, 480))
        self.assertAlmostEqual(k["fx"], 583.0)

    def test_frame_sees_the_mug_at_the_right_depth(self):
        frame = self.ideal.capture(self.pose, seed=0)
        self.assertIsInstance(frame, gaze.DepthFrame)
        self.assertEqual(len(frame.depth), 640 * 480)
        self.assertEqual(frame.camera_pose.position, EYE)
        centre = frame.depth[240 * 640 + 320]
        # The optical axis meets the mug's wall facing the camera, a few cm before its axis
        # (mug1 is about 8 cm across; the axis runs down at 35 degrees onto its side).
        distance = math.dist(EYE, TARGET)
        self.assertLess(centre, distance - 0.03)
        self.assertGreater(centre, distance - 0.10)
        self.assertGreater(frame.valid_pixels(), 200000)

    def test_same_seed_same_frame_other_seed_other_noise(self):
        a = self.camera.capture(self.pose, seed=3)
        b = self.camera.capture(self.pose, seed=3)
        c = self.camera.capture(self.pose, seed=4)
        self.assertEqual(a.depth, b.depth)
        self.assertNotEqual(a.depth, c.depth)

    def test_frames_integrate_into_a_world(self):
        with gaze.World({"resolution": 0.005}) as world:
            report = world.integrate_frame(self.camera.capture(self.pose, seed=1))
            self.assertEqual(report["segmentation"]["outcome"], "merged")
            self.assertGreater(world.info().object_point_count, 100)

    def test_bad_pose_names_the_argument(self):
        with self.assertRaises(gaze.InvalidArgumentError) as e:
            self.camera.capture(((0.0, float("nan"), 0.3), (0, 0, 0, 1)))
        self.assertIn("camera_pose", str(e.exception))
        with self.assertRaises(gaze.InvalidArgumentError):
            self.camera.capture(((0.0, 0.0, 0.3), (0, 0, 0, 2)))

    def test_unknown_object_is_a_config_error(self):
        with self.assertRaises(gaze.ConfigError) as e:
            self.ctx.create("gaze.camera.sim", {"scene": {"object": {"id": "teapot"}}})
        self.assertIn("scene.object.id", str(e.exception))

    def test_a_scene_file_is_a_scene(self):
        scene_file = os.path.join(REPO, "data", "scenes", "mug1_on_table.json")
        with self.ctx.create("gaze.camera.sim", {"scene": scene_file}) as camera:
            frame = camera.capture(self.pose, seed=0)
            self.assertGreater(frame.valid_pixels(), 200000)
        with self.assertRaises(gaze.ConfigError) as e:
            self.ctx.create("gaze.camera.sim", {"scene": os.path.join(REPO, "no_such_scene.json")})
        self.assertIn("no_such_scene.json", str(e.exception))


class CaptureViewsScriptTest(unittest.TestCase):
    def test_writes_a_picture_a_cloud_and_a_record(self):
        with tempfile.TemporaryDirectory() as tmp:
            result = subprocess.run(
                [sys.executable, str(REPO / "scripts" / "capture_views.py"), "--object", "coke",
                 "--views", "3", "--resolution", "0.005", "--output", tmp],
                capture_output=True, text=True, timeout=600, env=dict(os.environ))
            self.assertEqual(result.returncode, 0, result.stderr)
            png = Path(tmp, "depth_00.png").read_bytes()
            self.assertEqual(png[:8], b"\x89PNG\r\n\x1a\n")
            cloud_png = Path(tmp, "cloud.png").read_bytes()
            self.assertEqual(cloud_png[:8], b"\x89PNG\r\n\x1a\n")
            self.assertEqual(int.from_bytes(cloud_png[16:20], "big"), 480)
            # Γ is drawn: the picture holds lit pixels, not only background.
            rows = zlib.decompress(cloud_png[cloud_png.index(b"IDAT") + 4:])
            self.assertGreater(sum(1 for b in rows if b > 1), 2000)
            record = json.loads(Path(tmp, "views.json").read_text())
            self.assertEqual(len(record["views"]), 3)
            self.assertGreater(record["object_points"], 100)
            with gaze.World({"resolution": 0.005}) as world:
                self.assertEqual(world.load(str(Path(tmp, "object.ply")))["file_points"],
                                 record["object_points"])

    def test_picture_of_all_fourteen_objects(self):
        with tempfile.TemporaryDirectory() as tmp:
            result = subprocess.run(
                [sys.executable, str(REPO / "scripts" / "objects_picture.py"), "--output", tmp],
                capture_output=True, text=True, timeout=600, env=dict(os.environ))
            self.assertEqual(result.returncode, 0, result.stderr)
            png = Path(tmp, "paper14.png").read_bytes()
            self.assertEqual(png[:8], b"\x89PNG\r\n\x1a\n")
            width, height = int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")
            self.assertEqual((width, height), (5 * 214, 3 * 161))
            order = json.loads(Path(tmp, "paper14.json").read_text())["order"]
            self.assertEqual(len(order), 14)
            self.assertIn("mug1", order)


if __name__ == "__main__":
    unittest.main()
