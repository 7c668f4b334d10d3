"""gaze.World's hand and swept volumes over libgaze.so, end to end: finding the shipped hand file,
the "hand" config key and its errors, forward kinematics (hand_primitives), and the swept volume
Λ_c of a reach-to-grasp trajectory into a synthetic cylinder-on-a-table scene with its collision
estimate under both models of SPEC.md gap 8 (Eqs. 15-16: κ = Σ ln(1 - p_s), p = 1 - e^κ), each κ
recomputed here from the voxels the library reports, plus contact exclusion, argument checks and
use after close."""

import math
import unittest

import gaze
from scene_support import SENSOR, synthetic_scene

RESOLUTION = 0.005  # coarser than the default 2.5 mm: 8x fewer swept voxels, same behaviour
JOINTS = 15
LINKS = 21
OPEN = [0.0] * JOINTS  # every joint at 0 is within the limits of dlr_hit2_like
# the wrist's +z (along the fingers) turned to world -x: the hand reaches from the sensor's side
TOWARD_MINUS_X = (0.0, -math.sqrt(0.5), 0.0, math.sqrt(0.5))




def reach(x_start=0.28, x_end=0.22, z=0.06):
    """Two waypoints along -x toward the cylinder; at x_end the fingertips are inside it."""
    return [gaze.Waypoint(gaze.Pose((x_start, 0.0, z), TOWARD_MINUS_X), list(OPEN)),
            gaze.Waypoint(gaze.Pose((x_end, 0.0, z), TOWARD_MINUS_X), list(OPEN))]


def log_free(log_odds):
    """ln(1 - p) for p = 1 - 1 / (1 + e^L) (Eq. 10): -ln(1 + e^L)."""
    return -math.log1p(math.exp(log_odds))


def hand_world(**config):
    return gaze.World(dict({"hand": gaze.data_path(gaze.DEFAULT_HAND),
                            "resolution": RESOLUTION}, **config))


class HandDataTest(unittest.TestCase):
    def test_default_hand_is_found(self):
        path = gaze.data_path(gaze.DEFAULT_HAND)
        self.assertTrue(path.replace("\\", "/").endswith("data/hands/dlr_hit2_like.json"), path)
        with open(path, encoding="utf-8") as f:
            self.assertIn("gaze.hand/1", f.read(200))

    def test_missing_data_file_names_it(self):
        with self.assertRaises(gaze.NotFoundError) as caught:
            gaze.data_path("hands/no_such_hand.json")
        self.assertIn("hands/no_such_hand.json", str(caught.exception))


class HandConfigTest(unittest.TestCase):
    def test_hand_info(self):
        with hand_world() as world:
            self.assertEqual(world.hand_info(),
                             gaze.HandInfo(name="dlr_hit2_like", joint_count=JOINTS,
                                           link_count=LINKS))
            self.assertEqual(world.config["hand"], gaze.data_path(gaze.DEFAULT_HAND))

    def test_world_without_hand(self):
        with gaze.World({"resolution": RESOLUTION}) as world:
            for name, call in (("hand_info", world.hand_info),
                               ("hand_primitives", lambda: world.hand_primitives(
                                   reach()[0].wrist, OPEN)),
                               ("swept_volume", lambda: world.swept_volume(reach()))):
                with self.subTest(call=name):
                    with self.assertRaises(gaze.NotAvailableError) as caught:
                        call()
                    self.assertIn("hand", str(caught.exception))

    def test_missing_hand_file_names_it(self):
        path = "/nonexistent/gaze-test/hand.json"
        with self.assertRaises(gaze.NotFoundError) as caught:
            gaze.World({"hand": path})
        self.assertIn(path, str(caught.exception))

    def test_non_string_hand_is_a_config_error(self):
        for value in (3, None, ["hand.json"]):
            with self.subTest(hand=value):
                with self.assertRaises(gaze.ConfigError) as caught:
                    gaze.World({"hand": value})
                self.assertIn("world.hand", str(caught.exception))


class HandPrimitivesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.world = hand_world()
        cls.wrist = gaze.Pose((0.3, 0.0, 0.06), TOWARD_MINUS_X)

    @classmethod
    def tearDownClass(cls):
        cls.world.close()

    def test_primitives(self):
        primitives = self.world.hand_primitives(self.wrist, OPEN)
        self.assertGreater(len(primitives), 0)
        for p in primitives:
            self.assertIsInstance(p, gaze.Primitive)
            self.assertIn(p.shape, ("sphere", "capsule", "box"))
            self.assertTrue(0 <= p.link < LINKS)
            self.assertGreater(p.size[0], 0.0)
            self.assertAlmostEqual(math.fsum(q * q for q in p.pose.orientation), 1.0, delta=1e-12)
        # dlr_hit2_like: capsules for the palm and phalanges, a sphere per fingertip
        self.assertEqual({p.shape for p in primitives}, {"sphere", "capsule"})
        self.assertEqual(sum(p.shape == "sphere" for p in primitives), 5)
        self.assertIn(0, {p.link for p in primitives})  # the palm
        # the fingers point along world -x: every primitive lies on the far side of the wrist
        for p in primitives:
            self.assertLess(p.pose.position[0], self.wrist.position[0])

    def test_wrist_translation_moves_every_primitive(self):
        moved = gaze.Pose((self.wrist.position[0] + 0.1,) + tuple(self.wrist.position[1:]),
                          self.wrist.orientation)
        before = self.world.hand_primitives(self.wrist, OPEN)
        after = self.world.hand_primitives(moved, OPEN)
        self.assertEqual(len(before), len(after))
        for a, b in zip(before, after):
            self.assertEqual((a.shape, a.link, a.size), (b.shape, b.link, b.size))
            for axis, shift in enumerate((0.1, 0.0, 0.0)):
                self.assertAlmostEqual(b.pose.position[axis] - a.pose.position[axis], shift,
                                       delta=1e-12)
            for qa, qb in zip(a.pose.orientation, b.pose.orientation):
                self.assertAlmostEqual(qa, qb, delta=1e-12)

    def test_joints_move_the_fingers_only(self):
        bent = list(OPEN)
        bent[4] = 1.0  # index proximal flexion
        open_ = self.world.hand_primitives(self.wrist, OPEN)
        closed = self.world.hand_primitives(self.wrist, bent)
        changed = {a.link for a, b in zip(open_, closed) if a.pose != b.pose}
        self.assertTrue(changed)
        self.assertNotIn(0, changed)  # the palm stays where the wrist puts it

    def test_bad_arguments_name_themselves(self):
        nan_wrist = gaze.Pose((float("nan"), 0.0, 0.06), TOWARD_MINUS_X)
        beyond = list(OPEN)
        beyond[4] = 2.0  # index proximal: limits [0, 85 deg]
        cases = (("joints", self.wrist, OPEN[:-1]),
                 ("joints", self.wrist, beyond),
                 ("joints", self.wrist, [float("nan")] + OPEN[1:]),
                 ("joints", self.wrist, ["open"] * JOINTS),
                 ("joints", self.wrist, None),
                 ("wrist", nan_wrist, OPEN),
                 ("wrist", ((0.3, 0.0, 0.06), (0.0, 0.0, 0.0, 2.0)), OPEN),
                 ("wrist", "here", OPEN))
        for name, wrist, joints in cases:
            with self.subTest(argument=name, wrist=wrist, joints=joints):
                with self.assertRaises(gaze.InvalidArgumentError) as caught:
                    self.world.hand_primitives(wrist, joints)
                self.assertIn(name, str(caught.exception))

    def test_joints_may_be_any_iterable(self):
        self.assertEqual(self.world.hand_primitives(self.wrist, OPEN),
                         self.world.hand_primitives(self.wrist, (v for v in OPEN)))


class SweptVolumeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.world = hand_world()
        cls.world.integrate_cloud(synthetic_scene(), SENSOR)
        cls.trajectory = reach()
        cls.full = cls.world.swept_volume(cls.trajectory, voxels=True)

    @classmethod
    def tearDownClass(cls):
        cls.world.close()

    def assertConsistent(self, estimate):
        self.assertEqual(estimate.swept_count, estimate.unknown_count + estimate.free_count
                         + estimate.occupied_count)
        for kappa, p in ((estimate.kappa_literal, estimate.p_collision_literal),
                         (estimate.kappa_classified, estimate.p_collision_classified)):
            self.assertLessEqual(kappa, 0.0)
            self.assertTrue(0.0 <= p <= 1.0, p)
            self.assertAlmostEqual(p, -math.expm1(kappa), delta=1e-15)

    def test_estimate(self):
        for voxels in (False, True):
            with self.subTest(voxels=voxels):
                e = self.world.swept_volume(self.trajectory, voxels=voxels)
                self.assertIsInstance(e, gaze.CollisionEstimate)
                self.assertGreater(e.swept_count, 0)
                self.assertConsistent(e)
                self.assertEqual(len(e.voxels), e.swept_count if voxels else 0)
        # the reach starts in observed free space and ends with the fingers in the cylinder
        self.assertGreater(self.full.free_count, 0)
        self.assertGreater(self.full.occupied_count, 0)
        self.assertGreater(self.full.unknown_count, 0)

    def test_voxels_match_the_counts(self):
        voxels = self.full.voxels
        self.assertEqual(len({v.centre for v in voxels}), len(voxels))  # each voxel once
        by_class = {"unknown": 0, "free": 0, "occupied": 0}
        for v in voxels:
            self.assertIsInstance(v, gaze.SweptVoxel)
            by_class[v.voxel_class] += 1
            if v.voxel_class == "unknown":
                self.assertEqual(v.log_odds, 0.0)
            elif v.voxel_class == "free":
                self.assertLess(v.log_odds, 0.0)
            else:
                self.assertGreaterEqual(v.log_odds, 0.0)
        self.assertEqual(by_class, {"unknown": self.full.unknown_count,
                                    "free": self.full.free_count,
                                    "occupied": self.full.occupied_count})
        # the map agrees with what the sweep reports
        sample = voxels[::97]
        self.assertEqual(self.world.occupancy([v.centre for v in sample]),
                         [(v.log_odds, v.voxel_class) for v in sample])

    def test_kappa_literal_from_the_voxels(self):
        expected = math.fsum(log_free(v.log_odds) for v in self.full.voxels)
        self.assertAlmostEqual(self.full.kappa_literal, expected,
                               delta=1e-12 * self.full.swept_count)

    def test_kappa_classified_from_the_classes(self):
        p_free, p_unknown = 1e-3, 0.02
        e = self.world.swept_volume(self.trajectory, p_free=p_free, p_unknown=p_unknown,
                                    voxels=True)
        self.assertConsistent(e)
        self.assertEqual(e.kappa_literal, self.full.kappa_literal)  # p_* leave literal alone
        occupied = math.fsum(log_free(v.log_odds) for v in e.voxels
                             if v.voxel_class == "occupied")
        expected = (e.free_count * math.log1p(-p_free) + e.unknown_count * math.log1p(-p_unknown)
                    + occupied)
        self.assertAlmostEqual(e.kappa_classified, expected, delta=1e-12 * e.swept_count)

    def test_p_free_zero_ignores_free_voxels(self):
        # classified: free voxels cost ln(1 - 0) = 0, unknown ones ln(1 - 0.5) as in literal, and
        # occupied ones their own p: κ_classified - κ_literal = -Σ_free ln(1 - p_s) > 0
        e = self.world.swept_volume(self.trajectory, p_free=0.0, p_unknown=0.5, voxels=True)
        free_terms = math.fsum(log_free(v.log_odds) for v in e.voxels if v.voxel_class == "free")
        self.assertLess(free_terms, 0.0)
        self.assertGreater(e.kappa_classified, e.kappa_literal)
        self.assertAlmostEqual(e.kappa_classified - e.kappa_literal, -free_terms,
                               delta=1e-12 * e.swept_count)
        # nothing left to collide with: no occupied voxel, free and unknown cost nothing
        clear = reach(x_start=0.32, x_end=0.30, z=0.2)
        e = self.world.swept_volume(clear, p_free=0.0, p_unknown=0.0)
        self.assertGreater(e.swept_count, 0)
        self.assertEqual(e.occupied_count, 0)
        self.assertEqual((e.kappa_classified, e.p_collision_classified), (0.0, 0.0))
        self.assertLess(e.kappa_literal, 0.0)

    def test_none_takes_the_world_config(self):
        collision = self.world.config["collision"]
        explicit = self.world.swept_volume(self.trajectory, contact_radius=collision["contact_radius"],
                                           p_free=collision["p_free"],
                                           p_unknown=collision["p_unknown"])
        self.assertEqual(self.world.swept_volume(self.trajectory), explicit)

    def test_contacts_reduce_the_swept_volume(self):
        last = self.trajectory[-1]
        tip = next(p for p in self.world.hand_primitives(last.wrist, last.joints)
                   if p.shape == "sphere")
        contact = gaze.Contact(tip.pose.position, (1.0, 0.0, 0.0), tip.link)
        everything = {v.centre for v in self.full.voxels}
        counts = []
        for radius in (0.01, 0.03):
            with self.subTest(contact_radius=radius):
                e = self.world.swept_volume(self.trajectory, contacts=[contact],
                                            contact_radius=radius, voxels=True)
                self.assertConsistent(e)
                kept = {v.centre for v in e.voxels}
                self.assertLess(kept, everything)
                # exactly the voxels whose centres lie within the radius are left out
                for centre in everything - kept:
                    self.assertLessEqual(math.dist(centre, tip.pose.position), radius)
                for centre in kept:
                    self.assertGreater(math.dist(centre, tip.pose.position), radius)
                counts.append(e.swept_count)
        self.assertGreater(self.full.swept_count, counts[0])
        self.assertGreater(counts[0], counts[1])

    def test_contact_forms_agree(self):
        position, normal, link = (0.01, 0.0, 0.06), (1.0, 0.0, 0.0), 12
        forms = {
            "Contact": [gaze.Contact(position, normal, link, 0.5)],
            "dict": [{"position": position, "normal": normal, "link": link, "weight": 0.5}],
            "tuple": [(position, normal, link, 0.5)],
        }
        results = {name: self.world.swept_volume(self.trajectory, contacts=c,
                                                 contact_radius=0.02)
                   for name, c in forms.items()}
        self.assertLess(results["Contact"].swept_count, self.full.swept_count)
        self.assertEqual(results["dict"], results["Contact"])
        self.assertEqual(results["tuple"], results["Contact"])
        # (wrist, joints) pairs are waypoints too
        pairs = [(w.wrist, w.joints) for w in self.trajectory]
        self.assertEqual(self.world.swept_volume(pairs, contacts=forms["tuple"],
                                                 contact_radius=0.02), results["Contact"])

    def test_bad_inputs_name_the_argument(self):
        wrist = self.trajectory[0].wrist
        good = ((0.0, 0.0, 0.06), (1.0, 0.0, 0.0), 12)
        cases = (
            ("trajectory", dict(trajectory=[])),
            ("trajectory[0]", dict(trajectory=[wrist])),
            ("trajectory[1]", dict(trajectory=[self.trajectory[0], (wrist,)])),
            ("joint", dict(trajectory=[(wrist, OPEN[:-1])])),
            ("contacts[0].link", dict(contacts=[((0.0, 0.0, 0.06), (1.0, 0.0, 0.0), "12")])),
            ("contacts[1].link", dict(contacts=[good, ((0.0, 0.0, 0.06), (1.0, 0.0, 0.0), 1.5)])),
            ("contacts[0]", dict(contacts=[{"position": (0.0, 0.0, 0.06), "link": 12}])),
            ("link", dict(contacts=[((0.0, 0.0, 0.06), (1.0, 0.0, 0.0), LINKS)])),
            ("contact_radius", dict(contact_radius=-1.0)),
            ("contact_radius", dict(contact_radius=float("nan"))),
            ("p_free", dict(p_free=1.5)),
            ("p_unknown", dict(p_unknown=-0.1)),
        )
        for name, kwargs in cases:
            with self.subTest(argument=name, **{k: repr(v) for k, v in kwargs.items()}):
                kwargs.setdefault("trajectory", self.trajectory)
                with self.assertRaises(gaze.InvalidArgumentError) as caught:
                    self.world.swept_volume(**kwargs)
                self.assertIn(name, str(caught.exception))


class ClosedWorldTest(unittest.TestCase):
    def test_hand_methods_after_close(self):
        world = hand_world()
        trajectory = reach()
        world.close()
        for name, call in (("hand_info", world.hand_info),
                           ("hand_primitives",
                            lambda: world.hand_primitives(trajectory[0].wrist, OPEN)),
                           ("swept_volume", lambda: world.swept_volume(trajectory))):
            with self.subTest(call=name):
                with self.assertRaises(gaze.StateError):
                    call()


if __name__ == "__main__":
    unittest.main()
