"""Pure-Python poses and views: look_at, quaternions, the hemisphere view set."""

import itertools
import math
import unittest

import gaze
from gaze.geometry import matrix_from_quaternion, normalize_quaternion, quaternion_from_matrix


def close(a, b, tol=1e-9):
    return all(abs(x - y) <= tol for x, y in zip(a, b)) and len(a) == len(b)


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def same_rotation(q1, q2, tol=1e-9):
    return abs(abs(dot(q1, q2)) - 1.0) <= tol  # q and -q are the same rotation


class QuaternionTest(unittest.TestCase):
    QUATERNIONS = [
        (0.0, 0.0, 0.0, 1.0),
        (1.0, 0.0, 0.0, 0.0),
        (0.0, 1.0, 0.0, 0.0),
        (0.0, 0.0, 1.0, 0.0),
        normalize_quaternion((0.1, -0.7, 0.3, 0.2)),
        normalize_quaternion((-0.5, 0.5, -0.5, 0.5)),
        normalize_quaternion((0.9, 0.05, -0.02, -0.4)),
    ]

    def test_round_trip_through_the_matrix(self):
        for q in self.QUATERNIONS:
            with self.subTest(q=q):
                back = quaternion_from_matrix(matrix_from_quaternion(q))
                self.assertTrue(same_rotation(q, back), (q, back))
                self.assertGreaterEqual(back[3], 0.0)
                self.assertAlmostEqual(math.sqrt(dot(back, back)), 1.0, places=12)

    def test_matrix_is_a_rotation(self):
        for q in self.QUATERNIONS:
            m = matrix_from_quaternion(q)
            cols = [tuple(m[r][c] for r in range(3)) for c in range(3)]
            for i, j in itertools.product(range(3), repeat=2):
                self.assertAlmostEqual(dot(cols[i], cols[j]), 1.0 if i == j else 0.0, places=12)
            self.assertTrue(close(cross(cols[0], cols[1]), cols[2]))

    def test_order_is_x_y_z_w(self):
        # 90 degrees about world z: x -> y.
        q = (0.0, 0.0, math.sin(math.pi / 4), math.cos(math.pi / 4))
        pose = gaze.Pose((0, 0, 0), q)
        self.assertTrue(close(pose.transform_point((1, 0, 0)), (0, 1, 0)))

    def test_from_position_quaternion_normalises(self):
        pose = gaze.Pose.from_position_quaternion([1, 2, 3], [0, 0, 0, 2])
        self.assertEqual(pose.position, (1.0, 2.0, 3.0))
        self.assertEqual(pose.orientation, (0.0, 0.0, 0.0, 1.0))

    def test_inverse_and_composition(self):
        pose = gaze.Pose((0.3, -0.2, 0.5), self.QUATERNIONS[4])
        identity = pose @ pose.inverse()
        self.assertTrue(close(identity.position, (0, 0, 0)))
        self.assertTrue(same_rotation(identity.orientation, (0, 0, 0, 1)))
        p = (0.1, 0.2, 0.3)
        other = gaze.Pose((1, 0, 0), self.QUATERNIONS[5])
        self.assertTrue(close((pose @ other).transform_point(p),
                              pose.transform_point(other.transform_point(p))))

    def test_bad_input(self):
        with self.assertRaises(ValueError):
            gaze.Pose((0, 0), (0, 0, 0, 1))
        with self.assertRaises(ValueError):
            gaze.Pose.from_position_quaternion((0, 0, 0), (0, 0, 0, 0))


class LookAtTest(unittest.TestCase):
    def check_optical_frame(self, eye, target):
        pose = gaze.look_at(eye, target)
        x, y, z = pose.axes()
        self.assertTrue(close(z, unit([t - e for t, e in zip(target, eye)])), z)
        self.assertTrue(close(cross(x, y), z))
        self.assertAlmostEqual(math.sqrt(dot(pose.orientation, pose.orientation)), 1.0, 12)
        self.assertEqual(pose.position, tuple(float(e) for e in eye))
        return x, y, z

    def test_z_toward_target_x_right_y_down(self):
        x, y, z = self.check_optical_frame((0, 0, 0), (1, 0, 0))
        self.assertTrue(close(x, (0, -1, 0)))  # looking along +x with z up: right is -y
        self.assertTrue(close(y, (0, 0, -1)))  # image down is world down

    def test_y_points_down_in_the_world(self):
        for eye in [(0.4, 0.1, 0.3), (-0.2, 0.5, 0.05), (0.01, -0.3, 0.6)]:
            x, y, z = self.check_optical_frame(eye, (0, 0, 0))
            self.assertAlmostEqual(x[2], 0.0, places=12)  # x stays horizontal
            self.assertLessEqual(y[2], 0.0)

    def test_straight_down_is_still_a_frame(self):
        self.check_optical_frame((0, 0, 1), (0, 0, 0))
        self.check_optical_frame((0.2, 0.1, -1), (0.2, 0.1, 0))

    def test_target_transforms_onto_the_optical_axis(self):
        eye, target = (0.3, -0.4, 0.5), (0.05, 0.02, 0.01)
        pose = gaze.look_at(eye, target)
        in_camera = pose.inverse().transform_point(target)
        distance = math.dist(eye, target)
        self.assertTrue(close(in_camera, (0, 0, distance)), in_camera)

    def test_eye_at_target_is_refused(self):
        with self.assertRaises(ValueError):
            gaze.look_at((1, 1, 1), (1, 1, 1))


class HemisphereViewsTest(unittest.TestCase):
    def test_34_distinct_views_looking_at_the_centre(self):
        centre = (0.1, -0.05, 0.02)
        views = gaze.hemisphere_views(centre=centre)
        self.assertEqual(len(views), 34)
        self.assertEqual([v.index for v in views], list(range(34)))
        positions = [v.position for v in views]
        for a, b in itertools.combinations(positions, 2):
            self.assertGreater(math.dist(a, b), 0.05)
        for v in views:
            to_centre = unit([c - p for c, p in zip(centre, v.position)])
            self.assertTrue(close(v.direction, to_centre), v)
            self.assertAlmostEqual(math.sqrt(dot(v.orientation, v.orientation)), 1.0, places=12)

    def test_two_radii_seventeen_each_above_the_table(self):
        views = gaze.hemisphere_views()
        radii = [math.dist(v.position, (0, 0, 0)) for v in views]
        self.assertTrue(all(abs(r - 0.45) < 1e-12 for r in radii[:17]))
        self.assertTrue(all(abs(r - 0.65) < 1e-12 for r in radii[17:]))
        for v in views:
            elevation = math.degrees(math.asin(v.position[2] / math.dist(v.position, (0, 0, 0))))
            self.assertGreaterEqual(elevation, 20.0)
            self.assertLessEqual(elevation, 80.0)

    def test_roughly_even_spacing(self):
        views = gaze.hemisphere_views()
        for sphere in (views[:17], views[17:]):
            nearest = [min(math.dist(a.position, b.position) for b in sphere if b is not a)
                       for a in sphere]
            self.assertLess(max(nearest) / min(nearest), 2.0)

    def test_options(self):
        views = gaze.hemisphere_views(radii=(0.5,), views_per_sphere=5, elevation_deg=(30, 60))
        self.assertEqual(len(views), 5)
        with self.assertRaises(ValueError):
            gaze.hemisphere_views(elevation_deg=(60, 30))
        with self.assertRaises(ValueError):
            gaze.hemisphere_views(radii=(0.0,))

    def test_deterministic(self):
        self.assertEqual(gaze.hemisphere_views(), gaze.hemisphere_views())


if __name__ == "__main__":
    unittest.main()
