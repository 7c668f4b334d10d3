"""scripts/record_session.py records gaze.camera.sim views as gaze.session/1 folders (PNG-16, raw
float32, PCD); gaze.camera.replay serves them back through gaze.Camera, compared with the simulated
camera's own frames at the same poses and seeds; poses off the recording and broken sessions are
refused naming the nearest frame or the file."""

import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import gaze
from scene_support import REPO, plugin_dir

sys.path.insert(0, str(REPO / "scripts"))
import record_session  # noqa: E402  (scripts/)
from sim_views import candidate_views, object_scene  # noqa: E402  (scripts/)

VIEWS, SEED, OBJECT = 3, 11, "mug1"


def record(out, fmt, *extra):
    return subprocess.run([sys.executable, str(REPO / "scripts" / "record_session.py"), "--object", OBJECT,
                           "--views", str(VIEWS), "--seed", str(SEED), "--format", fmt, "--output", str(out),
                           "--plugins", plugin_dir(), *extra],
                          capture_output=True, text=True, timeout=300)


class ReplayTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="gaze_replay_")
        cls.root = Path(cls.tmp.name)
        cls.sessions = {}
        for fmt in ("png", "raw", "pcd"):
            out = cls.root / fmt
            result = record(out, fmt)
            if result.returncode != 0:
                raise AssertionError("record_session.py --format %s failed:\n%s%s" % (fmt, result.stdout, result.stderr))
            cls.sessions[fmt] = out
        cls.ctx = gaze.Context(load_default=False, plugins=plugin_dir())
        cls.sim = cls.ctx.create("gaze.camera.sim", {"scene": object_scene(OBJECT)})
        cls.views = candidate_views(gaze, VIEWS)
        cls.sim_frames = [cls.sim.capture(v.pose, seed=SEED + i) for i, v in enumerate(cls.views)]

    @classmethod
    def tearDownClass(cls):
        cls.ctx.close()
        cls.tmp.cleanup()

    def replay(self, fmt, **config):
        config["session"] = str(self.sessions[fmt])
        return self.ctx.create("gaze.camera.replay", config)

    def test_the_session_folder_is_complete_and_nothing_else_is_left(self):
        # No temporary folder (.<name>.tmp.<pid>) is left beside the sessions.
        self.assertEqual([p.name for p in self.root.iterdir() if p.name.startswith(".")], [])
        index = json.loads((self.sessions["png"] / "session.json").read_text())
        self.assertEqual(index["format"], "gaze.session/1")
        self.assertEqual([f["view"] for f in index["frames"]], [0, 1, 2])
        self.assertEqual([f["seed"] for f in index["frames"]], [SEED, SEED + 1, SEED + 2])
        self.assertEqual(index["intrinsics"], self.sim.intrinsics())
        self.assertTrue(all((self.sessions["png"] / f["depth_png"]).is_file() for f in index["frames"]))
        # An existing folder is kept unless --overwrite says otherwise.
        again = record(self.sessions["raw"], "raw")
        self.assertEqual(again.returncode, 1)
        self.assertIn("--overwrite", again.stderr)

    def test_raw_frames_are_the_simulated_frames_bit_for_bit(self):
        camera = self.replay("raw")
        self.assertIsInstance(camera, gaze.Camera)
        self.assertEqual(camera.intrinsics(), self.sim.intrinsics())
        for view, expected in zip(self.views, self.sim_frames):
            frame = camera.capture(view.pose, seed=999)  # a recording has one noise draw: the seed is ignored
            self.assertEqual(frame.depth.tobytes(), expected.depth.tobytes())
            self.assertEqual(frame.camera_pose.position, expected.camera_pose.position)
            self.assertGreater(frame.valid_pixels(), 100000)

    def test_png_frames_match_to_the_millimetre_quantum(self):
        camera = self.replay("png")
        for view, expected in zip(self.views, self.sim_frames):
            frame = camera.capture(view.pose)
            worst = 0.0
            for a, b in zip(frame.depth, expected.depth):
                if b > 0.0:
                    worst = max(worst, abs(a - b))
                else:
                    self.assertEqual(a, 0.0)
            self.assertLessEqual(worst, 0.0005 + 1e-6)
            self.assertGreater(worst, 0.0001)  # the quantum is really there
            self.assertEqual(frame.valid_pixels(), expected.valid_pixels())

    def test_pcd_frames_are_the_back_projected_simulated_frames(self):
        camera = self.replay("pcd")
        for view, expected in zip(self.views, self.sim_frames):
            frame = camera.capture(view.pose)
            self.assertIsInstance(frame, gaze.CloudFrame)
            points = record_session.world_points(expected)
            self.assertEqual(len(frame.points), len(points))
            self.assertEqual(frame.points.tobytes(), struct.pack("<%df" % len(points), *points))
            self.assertEqual(frame.sensor_origin, tuple(view.pose.position))
            # The points lie where the camera looked: around the object on the table.
            mid = len(points) // 6 * 3
            self.assertLess(math.dist(frame.points[mid:mid + 3], (0.0, 0.0, 0.05)), 0.6)

    def test_replayed_frames_integrate_like_the_simulated_ones(self):
        camera = self.replay("raw")
        with gaze.World({"resolution": 0.005}) as ours, gaze.World({"resolution": 0.005}) as theirs:
            for view, expected in zip(self.views, self.sim_frames):
                ours.integrate_frame(camera.capture(view.pose))
                theirs.integrate_frame(expected)
            self.assertEqual(ours.info().object_point_count, theirs.info().object_point_count)
            self.assertGreater(ours.info().object_point_count, 0)

    def test_a_pose_off_the_recording_names_the_nearest_frame(self):
        camera = self.replay("png")
        other = candidate_views(gaze, 34)[20]
        with self.assertRaises(gaze.GazeError) as caught:
            camera.capture(other.pose)
        self.assertEqual(caught.exception.code_name, "GAZE_ERROR_NOT_FOUND")
        self.assertIn("no recorded frame within 0.001 m", caught.exception.message)
        self.assertIn("the nearest is frames[", caught.exception.message)
        near = self.views[1].pose
        moved = ((near.position[0] + 0.0005, near.position[1], near.position[2]), near.orientation)
        self.assertEqual(camera.capture(moved).depth.tobytes(), camera.capture(near).depth.tobytes())

    def test_a_broken_session_is_refused_naming_the_file(self):
        broken = self.root / "broken"
        broken.mkdir()
        index = json.loads((self.sessions["raw"] / "session.json").read_text())
        for f in index["frames"]:
            data = (self.sessions["raw"] / f["depth_raw"]).read_bytes()
            (broken / f["depth_raw"]).write_bytes(data[:-4] if f["view"] == 2 else data)
        (broken / "session.json").write_text(json.dumps(index))
        with self.assertRaises(gaze.GazeError) as caught:
            self.ctx.create("gaze.camera.replay", {"session": str(broken)})
        self.assertEqual(caught.exception.code_name, "GAZE_ERROR_IO")
        self.assertIn("frames[2].depth_raw", caught.exception.message)
        self.assertIn("depth_02.f32", caught.exception.message)
        self.assertIn("truncated", caught.exception.message)


if __name__ == "__main__":
    unittest.main()
