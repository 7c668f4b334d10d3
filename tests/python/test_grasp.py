"""gaze.Grasp, GraspSynthesizer.plan and Robot through the C API, against the SDK test plugin
(fixed grasps, malformed answers on request) and the real gaze.robot.sim lift test."""

import math
import os
import re
import sys
import unittest
from pathlib import Path

import gaze
from scene_support import REPO, plugin_dir

sys.path.insert(0, str(REPO / "scripts"))
from scripted_grasp import actuated_joints, side_power_grasp  # noqa: E402

SDK_PLUGINS = os.environ.get("GAZE_TEST_SDK_PLUGIN_DIR", str(REPO / "build" / "tests" / "sdk-plugin"))
IDENTITY = gaze.Pose((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))


class GraspDataTest(unittest.TestCase):
    def test_struct_round_trip(self):
        grasp = gaze.Grasp(
            trajectory=[gaze.Waypoint(IDENTITY, (0.0, 0.1)),
                        gaze.Waypoint(gaze.Pose((0.1, 0.2, 0.3), (0.0, 0.0, 0.0, 1.0)), (0.5, 0.6))],
            grasp_type="power", squeeze_joints=(0.7, 0.8), log_likelihood=-2.5, quality=0.1,
            contacts=[gaze.Contact((0.0, 0.0, 0.1), (1.0, 0.0, 0.0), 3, 1.0)],
            link_normals=[(1.0, 0.0, 0.0)])
        struct, keep = grasp.to_struct()
        back = gaze.Grasp.from_struct(struct)
        del keep
        self.assertEqual(back.grasp_type, "power")
        self.assertEqual(back.squeeze_joints, (0.7, 0.8))
        self.assertEqual(back.trajectory[1].joints, (0.5, 0.6))
        self.assertEqual(back.trajectory[1].wrist.position, (0.1, 0.2, 0.3))
        self.assertEqual(back.contacts[0].link, 3)
        self.assertEqual(back.link_normals, ((1.0, 0.0, 0.0),))
        self.assertTrue(math.isnan(back.clearance))
        record = back.to_dict()
        self.assertIsNone(record["clearance"])
        self.assertEqual(record["trajectory"][1]["joints"], [0.5, 0.6])

    def test_bad_fields_name_themselves(self):
        with self.assertRaisesRegex(gaze.InvalidArgumentError, r"trajectory\[0\]"):
            gaze.Grasp(trajectory=["not a waypoint"]).to_struct()
        with self.assertRaisesRegex(gaze.InvalidArgumentError, "squeeze_joints"):
            gaze.Grasp(trajectory=[gaze.Waypoint(IDENTITY)], squeeze_joints=("x",)).to_struct()
        with self.assertRaisesRegex(gaze.InvalidArgumentError, r"link_normals\[0\]"):
            gaze.Grasp(trajectory=[gaze.Waypoint(IDENTITY)], link_normals=[(1, 2)]).to_struct()


class SynthesizerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.ctx = gaze.Context(load_default=False, plugins=SDK_PLUGINS)

    @classmethod
    def tearDownClass(cls):
        cls.ctx.close()

    def test_plan_returns_ranked_grasps(self):
        planner = self.ctx.create("gaze.test.sdk-grasp")
        self.assertIsInstance(planner, gaze.GraspSynthesizer)
        grasps = planner.plan(seed=1)
        self.assertEqual([g.log_likelihood for g in grasps], [-1.0, -2.0, -3.0])
        self.assertEqual(grasps[0].grasp_type, "pinch")
        self.assertEqual(len(grasps[2].contacts), 2)
        self.assertEqual(grasps[2].trajectory[0].joints, (0.2, 0.2))
        self.assertEqual(len(planner.plan(max_grasps=1)), 1)
        self.assertEqual(self.ctx.create("gaze.test.sdk-grasp", {"mode": "none"}).plan(), [])

    def test_plan_on_a_cloud(self):
        cloud = gaze.CloudFrame(points=[0.0, 0.0, 0.0, 0.1, 0.0, 0.0], sensor_origin=(0, 0, 1))
        self.assertEqual(len(self.ctx.create("gaze.test.sdk-grasp").plan(cloud=cloud)), 3)
        bad = gaze.CloudFrame(points=[0.0, 0.0, float("inf")], sensor_origin=(0, 0, 1))
        with self.assertRaisesRegex(gaze.InvalidArgumentError, "cloud point 0"):
            self.ctx.create("gaze.test.sdk-grasp").plan(cloud=bad)

    def test_a_malformed_grasp_is_a_plugin_fault(self):
        for mode, fragment in (("unranked", "best first"), ("nan-normal", "normal"),
                               ("weights", "weights sum"), ("ignore-max", "max_grasps")):
            planner = self.ctx.create("gaze.test.sdk-grasp", {"mode": mode})
            with self.subTest(mode=mode), self.assertRaisesRegex(gaze.PluginFaultError, fragment):
                planner.plan(max_grasps=3)

    def test_scripted_robot(self):
        robot = self.ctx.create("gaze.test.sdk-robot")
        self.assertIsInstance(robot, gaze.Robot)
        self.assertTrue(robot.is_reachable(gaze.Pose((0, 0, 0.5), (0, 0, 0, 1))))
        self.assertFalse(robot.is_reachable(gaze.Pose((0, 0, -0.5), (0, 0, 0, 1))))
        grasp = gaze.Grasp(trajectory=[gaze.Waypoint(gaze.Pose((0, 0, 0.3), (0, 0, 0, 1)))])
        outcome = robot.execute(grasp, seed=7)
        self.assertEqual((outcome.result, outcome.reason), ("lifted", "lifted with seed 7"))
        self.assertAlmostEqual(outcome.lifted_height, 0.3)
        with self.assertRaisesRegex(gaze.PluginFaultError, "result 9"):
            self.ctx.create("gaze.test.sdk-robot", {"mode": "bad-result"}).execute(grasp)
        with self.assertRaisesRegex(gaze.InvalidArgumentError, "camera_pose"):
            robot.is_reachable(gaze.Pose((float("nan"), 0, 0), (0, 0, 0, 1)))
        with self.assertRaisesRegex(gaze.InvalidArgumentError, "trajectory is empty"):
            robot.execute(gaze.Grasp(trajectory=[]))


class SimulatedRobotTest(unittest.TestCase):
    """The issue's "execute a scripted grasp and read the outcome", through the MuJoCo lift test."""

    @classmethod
    def setUpClass(cls):
        cls.ctx = gaze.Context(load_default=False, plugins=plugin_dir())
        cls.hand = gaze.data_path(gaze.DEFAULT_HAND)
        cls.robot = cls.ctx.create("gaze.robot.sim",
                                   {"scene": {"object": {"id": "coke"}, "hand": cls.hand}})

    @classmethod
    def tearDownClass(cls):
        cls.ctx.close()

    def test_joint_vector_order_matches_the_core(self):
        with gaze.World({"hand": self.hand}) as world:
            self.assertEqual(len(actuated_joints(self.hand)), world.hand_info().joint_count)

    def test_power_grasp_lifts_the_can_and_the_same_aside_drops_it(self):
        outcome = self.robot.execute(side_power_grasp(self.hand))
        self.assertEqual(outcome.result, "lifted", outcome.reason)
        self.assertTrue(outcome.clean)
        self.assertGreater(outcome.lifted_height, 0.12)
        aside = self.robot.execute(side_power_grasp(self.hand, axis_xy=(0.0, 0.10)))
        self.assertEqual(aside.result, "dropped", aside.reason)
        self.assertLess(aside.lifted_height, 0.01)

    def test_the_phases_of_a_lift_are_logged_at_debug_level(self):
        messages = []
        self.ctx.set_log(lambda severity, source, message: messages.append((severity, source, message)),
                         gaze.LogSeverity.DEBUG)
        try:
            outcome = self.robot.execute(side_power_grasp(self.hand, axis_xy=(0.0, 0.10)))
        finally:
            self.ctx.set_log(None)
        self.assertEqual(outcome.result, "dropped", outcome.reason)
        lines = [m for s, _, m in messages if s == gaze.LogSeverity.DEBUG and m.startswith("execute_grasp: ")]
        self.assertEqual(len(lines), 1, messages)
        # The verdict, then every phase in order: the hand closed on air, so nothing was gripped.
        self.assertIn(outcome.reason, lines[0])
        names = re.findall(r"(\w+): moved", lines[0])
        self.assertEqual(names, ["approach", "close", "squeeze", "hold", "lift", "hold_lifted"])
        self.assertRegex(lines[0], r"; squeeze: moved [0-9.]+ mm \(z [-+][0-9.]+\), turned [0-9.]+ deg, grip 0\.0 N; hold:")

    def test_joints_of_the_wrong_count_are_refused_naming_the_waypoint(self):
        grasp = gaze.Grasp(trajectory=[gaze.Waypoint(IDENTITY, (0.0,) * 3)])
        with self.assertRaisesRegex(gaze.GazeError, "waypoint 0"):
            self.robot.execute(grasp)

    def test_joints_beyond_their_limits_are_refused_naming_the_joint(self):
        grasp = side_power_grasp(self.hand)
        closed = list(grasp.trajectory[1].joints)
        closed[1] = 3.0  # thumb_proximal's limits are [0, 1.48]
        bent = gaze.Grasp(trajectory=(grasp.trajectory[0], gaze.Waypoint(grasp.trajectory[1].wrist, closed)))
        with self.assertRaisesRegex(gaze.GazeError, r'waypoint 1: joint 1 "thumb_proximal" = 3 is outside'):
            self.robot.execute(bent)
        with self.assertRaisesRegex(gaze.GazeError, "squeeze_joints"):
            self.robot.execute(gaze.Grasp(trajectory=grasp.trajectory, squeeze_joints=(9.0,) * 15))

    def test_reachability_is_a_workspace_shell(self):
        self.assertTrue(self.robot.is_reachable(gaze.look_at((0.4, 0.0, 0.4), (0.0, 0.0, 0.05))))
        self.assertFalse(self.robot.is_reachable(gaze.look_at((3.0, 0.0, 0.4), (0.0, 0.0, 0.05))))


if __name__ == "__main__":
    unittest.main()
