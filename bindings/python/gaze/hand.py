"""The hand side of the world model: hand descriptions, collision primitives, reach-to-grasp
trajectories and their swept volumes (SPEC.md Alg. 4, Eqs. 15-16).

    hand = gaze.data_path("hands/dlr_hit2_like.json")
    with gaze.World({"hand": hand}) as world:
        info = world.hand_info()                      # HandInfo(name, joint_count=15, ...)
        closed = [0.3] * info.joint_count
        trajectory = [gaze.Waypoint(approach_pose, [0.0] * info.joint_count),
                      gaze.Waypoint(grasp_pose, closed)]
        estimate = world.swept_volume(trajectory, contacts=[((0, 0, 0.1), (1, 0, 0), 5)])
        print(estimate.swept_count, estimate.p_collision_literal)

A trajectory is a sequence of Waypoint (or (wrist pose, joints) pairs); a contact is a Contact,
a dict with position/normal/link[/weight], or a (position, normal, link[, weight]) tuple.
"""

import ctypes
import os
from ctypes import c_double
from dataclasses import dataclass, field
from pathlib import Path

from . import _types as T
from ._convert import doubles, vec3
from .errors import InvalidArgumentError, NotFoundError
from .geometry import Pose

__all__ = ["HandInfo", "Primitive", "Waypoint", "Contact", "CollisionEstimate", "SweptVoxel",
           "data_path", "DEFAULT_HAND"]

#: the DLR-HIT II-like hand shipped with gaze, relative to the data directory
DEFAULT_HAND = "hands/dlr_hit2_like.json"

PRIMITIVE_SHAPE_NAMES = {0: "sphere", 1: "capsule", 2: "box"}


def _data_directories():
    here = Path(__file__).resolve().parent
    for entry in os.environ.get("GAZE_DATA_PATH", "").split(os.pathsep):
        if entry:
            yield Path(entry)
    yield here.parent.parent.parent / "data"   # a source checkout: <repo>/bindings/python/gaze
    yield here.parent.parent                   # installed: <prefix>/share/gaze/python/gaze


def data_path(relative):
    """The absolute path of a file shipped with gaze (e.g. DEFAULT_HAND), looked up in
    GAZE_DATA_PATH, then the source checkout's data/, then the installed share/gaze/.
    Raises gaze.NotFoundError listing where it looked."""
    looked = []
    for directory in _data_directories():
        candidate = directory / relative
        if candidate.is_file():
            return str(candidate)
        looked.append(str(directory))
    raise NotFoundError("%s is not in any gaze data directory (looked in %s; set GAZE_DATA_PATH)"
                        % (relative, ", ".join(looked)))


@dataclass(frozen=True)
class HandInfo:
    name: str
    joint_count: int
    link_count: int


@dataclass(frozen=True)
class Primitive:
    """One collision primitive in the world: shape "sphere" (size[0] = radius), "capsule"
    (radius, half length along z) or "box" (half extents)."""

    shape: str
    link: int
    pose: Pose
    size: tuple


@dataclass(frozen=True)
class Waypoint:
    """The wrist (root link) pose in the world and the actuated joint values, radians."""

    wrist: Pose
    joints: tuple = ()


@dataclass(frozen=True)
class Contact:
    position: tuple
    normal: tuple
    link: int
    weight: float = 1.0


@dataclass(frozen=True)
class SweptVoxel:
    centre: tuple
    log_odds: float
    voxel_class: str


@dataclass(frozen=True)
class CollisionEstimate:
    """Λ_c's size and classes, κ and p_collision under both collision models (SPEC.md gap 8);
    `voxels` holds Λ_c when asked for (SweptVoxel each), else it is empty."""

    swept_count: int
    unknown_count: int
    free_count: int
    occupied_count: int
    kappa_literal: float
    kappa_classified: float
    p_collision_literal: float
    p_collision_classified: float
    voxels: tuple = field(default=(), repr=False)


def trajectory_struct(waypoints, pose_of):
    """(gaze_trajectory_t, objects to keep alive during the call) of a waypoint sequence;
    `pose_of(value, what)` turns a pose-like value into a gaze_pose_t."""
    try:
        items = list(waypoints)
    except TypeError:
        raise InvalidArgumentError("trajectory must be a sequence of waypoints, got %r"
                                   % (waypoints,)) from None
    array = (T.gaze_waypoint_t * max(1, len(items)))()
    keep = [array]
    for i, item in enumerate(items):
        what = "trajectory[%d]" % i
        if isinstance(item, Waypoint):
            wrist, joints = item.wrist, item.joints
        else:
            try:
                wrist, joints = item
            except (TypeError, ValueError):
                raise InvalidArgumentError("%s must be a gaze.Waypoint or a (wrist pose, joints) "
                                           "pair, got %r" % (what, item)) from None
        array[i].wrist = pose_of(wrist, what + ".wrist")
        values, count = doubles(joints, what + ".joints")
        keep.append(values)
        array[i].joints = ctypes.cast(values, ctypes.POINTER(c_double))
        array[i].joint_count = count
    trajectory = T.gaze_trajectory_t()
    trajectory.waypoints = ctypes.cast(array, ctypes.POINTER(T.gaze_waypoint_t))
    trajectory.waypoint_count = len(items)
    return trajectory, keep


def contacts_array(contacts):
    """(gaze_contact_t array, count) of contacts given as Contact, dict or tuple."""
    try:
        items = list(contacts)
    except TypeError:
        raise InvalidArgumentError("contacts must be a sequence, got %r" % (contacts,)) from None
    array = (T.gaze_contact_t * max(1, len(items)))()
    for i, item in enumerate(items):
        what = "contacts[%d]" % i
        if isinstance(item, Contact):
            position, normal, link, weight = item.position, item.normal, item.link, item.weight
        elif isinstance(item, dict):
            unknown = set(item) - {"position", "normal", "link", "weight"}
            if unknown or not {"position", "normal", "link"} <= set(item):
                raise InvalidArgumentError("%s needs keys position, normal, link (and optionally "
                                           "weight), got %r" % (what, sorted(item)))
            position, normal, link = item["position"], item["normal"], item["link"]
            weight = item.get("weight", 1.0)
        else:
            try:
                position, normal, link, *rest = item
            except (TypeError, ValueError):
                raise InvalidArgumentError("%s must be a gaze.Contact, a dict or a (position, "
                                           "normal, link[, weight]) tuple, got %r"
                                           % (what, item)) from None
            if len(rest) > 1:
                raise InvalidArgumentError("%s has %d entries, at most 4" % (what, 3 + len(rest)))
            weight = rest[0] if rest else 1.0
        if isinstance(link, bool) or not isinstance(link, int) or not 0 <= link < 2 ** 32:
            raise InvalidArgumentError("%s.link must be a link index (an int >= 0), got %r"
                                       % (what, link))
        try:
            array[i].weight = float(weight)
        except (TypeError, ValueError):
            raise InvalidArgumentError("%s.weight must be a number, got %r"
                                       % (what, weight)) from None
        array[i].position = vec3(position, what + ".position")
        array[i].normal = vec3(normal, what + ".normal")
        array[i].link = link
    return array, len(items)


def primitive_from_struct(p):
    return Primitive(shape=PRIMITIVE_SHAPE_NAMES.get(int(p.shape), "shape-%d" % p.shape),
                     link=int(p.link),
                     pose=Pose((p.pose.position.x, p.pose.position.y, p.pose.position.z),
                               (p.pose.orientation.x, p.pose.orientation.y,
                                p.pose.orientation.z, p.pose.orientation.w)),
                     size=tuple(p.size))
