"""Poses and candidate views in pure Python (no numpy, no C).

Conventions are those of capi/include/gaze/types.h: a pose maps child -> world,
p_world = R(q) p_child + t; quaternions are stored (x, y, z, w); a camera's child frame is the
optical frame, z forward, x right, y down; the world z axis points up from the table.

`hemisphere_views` is a stand-in for the C++ view set to come: the paper's Ξ of 34 views,
"roughly evenly spaced" on two concentric hemispheres, all looking at the workspace centre.
"""

import math
from dataclasses import dataclass

__all__ = [
    "Pose", "View", "look_at", "hemisphere_views",
    "quaternion_from_matrix", "matrix_from_quaternion", "normalize_quaternion",
]


def _vec3(v, what):
    try:
        x, y, z = v
        return (float(x), float(y), float(z))
    except (TypeError, ValueError):
        raise ValueError("%s must be 3 numbers, got %r" % (what, v)) from None


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _norm(a):
    return math.sqrt(_dot(a, a))


def _unit(a, what):
    n = _norm(a)
    if not n > 1e-12 or not math.isfinite(n):
        raise ValueError("%s has no direction: %r" % (what, a))
    return (a[0] / n, a[1] / n, a[2] / n)


def normalize_quaternion(q):
    """(x, y, z, w) scaled to unit length."""
    try:
        x, y, z, w = (float(c) for c in q)
    except (TypeError, ValueError):
        raise ValueError("a quaternion must be 4 numbers x, y, z, w; got %r" % (q,)) from None
    n = math.sqrt(x * x + y * y + z * z + w * w)
    if not n > 1e-12 or not math.isfinite(n):
        raise ValueError("quaternion %r cannot be normalised" % (q,))
    return (x / n, y / n, z / n, w / n)


def matrix_from_quaternion(q):
    """Rotation matrix, rows of a 3x3 tuple, of the unit quaternion (x, y, z, w)."""
    x, y, z, w = q
    return (
        (1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)),
        (2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)),
        (2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)),
    )


def quaternion_from_matrix(m):
    """Unit quaternion (x, y, z, w), w >= 0, of the rotation matrix `m` (rows)."""
    (m00, m01, m02), (m10, m11, m12), (m20, m21, m22) = m
    trace = m00 + m11 + m22
    # Shepperd: divide by the largest of the four candidates for accuracy.
    if trace > max(m00, m11, m22):
        s = 2.0 * math.sqrt(1.0 + trace)
        q = ((m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s, 0.25 * s)
    elif m00 >= m11 and m00 >= m22:
        s = 2.0 * math.sqrt(1.0 + m00 - m11 - m22)
        q = (0.25 * s, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s)
    elif m11 >= m22:
        s = 2.0 * math.sqrt(1.0 + m11 - m00 - m22)
        q = ((m01 + m10) / s, 0.25 * s, (m12 + m21) / s, (m02 - m20) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + m22 - m00 - m11)
        q = ((m02 + m20) / s, (m12 + m21) / s, 0.25 * s, (m10 - m01) / s)
    q = normalize_quaternion(q)
    return q if q[3] >= 0 else (-q[0], -q[1], -q[2], -q[3])


@dataclass(frozen=True)
class Pose:
    """A rigid transform child -> world: `position` (x, y, z) and unit `orientation` (x, y, z, w).

    The orientation is stored as given (normalise with `Pose.from_position_quaternion`).
    """

    position: tuple = (0.0, 0.0, 0.0)
    orientation: tuple = (0.0, 0.0, 0.0, 1.0)

    def __post_init__(self):
        object.__setattr__(self, "position", _vec3(self.position, "position"))
        try:
            q = tuple(float(c) for c in self.orientation)
        except (TypeError, ValueError):
            q = ()
        if len(q) != 4:
            raise ValueError("orientation must be 4 numbers x, y, z, w; got %r"
                             % (self.orientation,))
        object.__setattr__(self, "orientation", q)

    @classmethod
    def from_position_quaternion(cls, position, quaternion):
        """The pose at `position` with orientation `quaternion` (x, y, z, w), normalised."""
        return cls(position, normalize_quaternion(quaternion))

    @classmethod
    def from_matrix(cls, position, rotation):
        """The pose at `position` whose rotation matrix (rows) is `rotation`."""
        return cls(position, quaternion_from_matrix(rotation))

    def rotation_matrix(self):
        return matrix_from_quaternion(self.orientation)

    def axes(self):
        """The child frame's x, y and z axes in world coordinates (the matrix columns)."""
        m = self.rotation_matrix()
        return tuple((m[0][i], m[1][i], m[2][i]) for i in range(3))

    @property
    def forward(self):
        """The child z axis in the world; a camera's viewing direction."""
        return self.axes()[2]

    def transform_point(self, p):
        """R p + t: a point of the child frame in the world."""
        p = _vec3(p, "point")
        m = self.rotation_matrix()
        return tuple(_dot(m[i], p) + self.position[i] for i in range(3))

    def inverse(self):
        x, y, z, w = self.orientation
        qi = (-x, -y, -z, w)
        m = matrix_from_quaternion(qi)
        t = tuple(-_dot(m[i], self.position) for i in range(3))
        return Pose(t, qi)

    def __matmul__(self, other):
        """self ∘ other: other's child -> self's child -> world."""
        if not isinstance(other, Pose):
            return NotImplemented
        ax, ay, az, aw = self.orientation
        bx, by, bz, bw = other.orientation
        q = (aw * bx + ax * bw + ay * bz - az * by,
             aw * by - ax * bz + ay * bw + az * bx,
             aw * bz + ax * by - ay * bx + az * bw,
             aw * bw - ax * bx - ay * by - az * bz)
        return Pose(self.transform_point(other.position), q)


@dataclass(frozen=True)
class View:
    """One candidate camera pose of a view set Ξ; `index` is its position in the set."""

    index: int
    pose: Pose

    def __post_init__(self):
        object.__setattr__(self, "index", int(self.index))
        if not isinstance(self.pose, Pose):
            raise TypeError("View.pose must be a gaze.Pose, got %r" % (self.pose,))

    @property
    def position(self):
        return self.pose.position

    @property
    def orientation(self):
        return self.pose.orientation

    @property
    def direction(self):
        """The viewing direction (optical z axis) in the world."""
        return self.pose.forward


def look_at(eye, target, up=(0.0, 0.0, 1.0)):
    """The camera pose at `eye` whose optical frame looks at `target`.

    z points from eye to target, x to the image's right and y down, with `up` (the world z by
    default) pointing up in the image. When the view direction is parallel to `up` (looking
    straight down or up) the world x axis, then y, is used as image "up" instead.
    """
    eye = _vec3(eye, "eye")
    target = _vec3(target, "target")
    z = _unit(_sub(target, eye), "target - eye")
    up = _unit(_vec3(up, "up"), "up")
    x = _cross(z, up)
    for fallback in ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0)):
        if _norm(x) > 1e-9:
            break
        x = _cross(z, fallback)
    x = _unit(x, "image x axis")
    y = _cross(z, x)
    rotation = tuple((x[i], y[i], z[i]) for i in range(3))  # columns x, y, z
    return Pose.from_matrix(eye, rotation)


_GOLDEN_ANGLE = math.pi * (3.0 - math.sqrt(5.0))


def hemisphere_views(centre=(0.0, 0.0, 0.0), radii=(0.45, 0.65), views_per_sphere=17,
                     elevation_deg=(20.0, 80.0)):
    """The paper's candidate set Ξ: views on concentric hemispheres around `centre`, all looking
    at it; 2 × 17 = 34 by default.

    On each sphere the views follow a Fibonacci spiral over the band of elevations
    `elevation_deg` = (lowest, highest) above the horizontal plane through `centre`: equal areas of
    the band get equal numbers of views, which is "roughly evenly spaced". Successive spheres are
    turned about the vertical by half the golden angle so their views interleave. Indices run
    0..n-1, inner sphere first.
    """
    centre = _vec3(centre, "centre")
    lo, hi = (float(e) for e in elevation_deg)
    if not (-90.0 <= lo < hi <= 90.0):
        raise ValueError("elevation_deg must be (low, high) with -90 <= low < high <= 90, got %r"
                         % (elevation_deg,))
    count = int(views_per_sphere)
    if count < 1:
        raise ValueError("views_per_sphere must be >= 1, got %r" % (views_per_sphere,))
    radii = [float(r) for r in radii]
    if not radii or any(not (r > 0 and math.isfinite(r)) for r in radii):
        raise ValueError("radii must be positive, finite numbers, got %r" % (radii,))
    s_lo, s_hi = math.sin(math.radians(lo)), math.sin(math.radians(hi))
    views = []
    for sphere, radius in enumerate(radii):
        for i in range(count):
            # Area of a spherical band is proportional to its range of sin(elevation).
            s = s_lo + (i + 0.5) / count * (s_hi - s_lo)
            c = math.sqrt(max(0.0, 1.0 - s * s))
            azimuth = i * _GOLDEN_ANGLE + sphere * 0.5 * _GOLDEN_ANGLE
            eye = (centre[0] + radius * c * math.cos(azimuth),
                   centre[1] + radius * c * math.sin(azimuth),
                   centre[2] + radius * s)
            views.append(View(len(views), look_at(eye, centre)))
    return views
