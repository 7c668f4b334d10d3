"""Grasps, grasp synthesizers and robots (gaze_grasp_plan, gaze_robot_*).

    with gaze.Context() as ctx:
        robot = ctx.create("gaze.robot.sim", {"scene": {"object": {"id": "coke"}}})
        grasp = gaze.Grasp(trajectory=[gaze.Waypoint(pre_grasp, open_joints),
                                       gaze.Waypoint(grasp_pose, closed_joints)])
        outcome = robot.execute(grasp)
        print(outcome.result, outcome.lifted_height, outcome.reason)

        planner = ctx.create("gaze.grasp.oneshot")
        grasps = planner.plan(world, max_grasps=50, seed=3)   # best first

A Grasp is plain data (frozen dataclass): build one in Python, take one from a synthesizer, pass it
to a utility (Utility.evaluate(grasp=...)), a world's swept_volume (grasp.trajectory) or a robot.
"""

import ctypes
import math
from ctypes import POINTER, byref, c_double
from dataclasses import dataclass, field

from . import _types as T
from ._convert import doubles
from .context import _CLASS_BY_KIND, Component, _uint
from .errors import InvalidArgumentError
from .geometry import Pose
from .hand import Contact, Waypoint, contacts_array, trajectory_struct

__all__ = ["Grasp", "GraspOutcome", "GraspSynthesizer", "Robot", "GRASP_RESULTS"]

#: gaze_grasp_result_t -> its name
GRASP_RESULTS = {0: "lifted", 1: "dropped", 2: "slipped", 3: "unreachable", 4: "error"}


def _pose_tuple(p):
    return Pose((p.position.x, p.position.y, p.position.z),
                (p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w))


def _vec(v):
    return (v.x, v.y, v.z)


@dataclass(frozen=True)
class Grasp:
    """One planned grasp: the reach-to-grasp trajectory τ (Waypoint or (wrist pose, joints) pairs,
    from an open pre-grasp to the grasp), the squeeze target (() for the robot's default), the
    synthesizer's ranking score, Ferrari–Canny ε and clearance (NaN: not computed), the contacts
    (Contact) and the involved links' normals F_τ at the last waypoint."""

    trajectory: tuple
    grasp_type: str = ""
    squeeze_joints: tuple = ()
    log_likelihood: float = 0.0
    quality: float = math.nan
    clearance: float = math.nan
    contacts: tuple = ()
    link_normals: tuple = field(default=(), repr=False)

    def to_struct(self):
        """(gaze_grasp_t, objects to keep alive while C reads it)."""
        from .world import _pose
        trajectory, keep = trajectory_struct(self.trajectory, _pose)
        if not isinstance(self.grasp_type, str):
            raise InvalidArgumentError("grasp_type must be a str, got %r" % (self.grasp_type,))
        g = T.gaze_grasp_t()
        type_bytes = self.grasp_type.encode("utf-8")
        keep.append(type_bytes)
        g.grasp_type = type_bytes
        squeeze, squeeze_count = doubles(self.squeeze_joints, "squeeze_joints")
        keep.append(squeeze)
        if squeeze_count:
            trajectory.squeeze_joints = ctypes.cast(squeeze, POINTER(c_double))
            trajectory.squeeze_joint_count = squeeze_count
        g.trajectory = trajectory
        for name in ("log_likelihood", "quality", "clearance"):
            value = getattr(self, name)
            try:
                setattr(g, name, float(value))
            except (TypeError, ValueError):
                raise InvalidArgumentError("%s must be a number, got %r" % (name, value)) from None
        contacts, contact_count = contacts_array(self.contacts)
        keep.append(contacts)
        if contact_count:
            g.contacts = ctypes.cast(contacts, POINTER(T.gaze_contact_t))
            g.contact_count = contact_count
        normals = (T.gaze_vec3_t * max(1, len(self.link_normals)))()
        keep.append(normals)
        from ._convert import vec3
        for i, n in enumerate(self.link_normals):
            normals[i] = vec3(n, "link_normals[%d]" % i)
        if self.link_normals:
            g.link_normals = ctypes.cast(normals, POINTER(T.gaze_vec3_t))
            g.link_normal_count = len(self.link_normals)
        return g, keep

    @classmethod
    def from_struct(cls, g):
        """A Grasp copied out of a gaze_grasp_t."""
        t = g.trajectory
        waypoints = []
        for i in range(t.waypoint_count):
            w = t.waypoints[i]
            waypoints.append(Waypoint(_pose_tuple(w.wrist),
                                      tuple(w.joints[j] for j in range(w.joint_count))))
        contacts = tuple(Contact(_vec(c.position), _vec(c.normal), int(c.link), float(c.weight))
                         for c in (g.contacts[i] for i in range(g.contact_count)))
        return cls(trajectory=tuple(waypoints),
                   grasp_type=(g.grasp_type or b"").decode("utf-8", "replace"),
                   squeeze_joints=tuple(t.squeeze_joints[j] for j in range(t.squeeze_joint_count)),
                   log_likelihood=float(g.log_likelihood), quality=float(g.quality),
                   clearance=float(g.clearance), contacts=contacts,
                   link_normals=tuple(_vec(g.link_normals[i]) for i in range(g.link_normal_count)))

    @property
    def grasp_pose(self):
        """The wrist pose of the last waypoint (the grasp)."""
        last = self.trajectory[-1]
        return last.wrist if isinstance(last, Waypoint) else last[0]

    def to_dict(self):
        """Plain JSON-ready data (for trial records)."""
        def waypoint(w):
            wrist, joints = (w.wrist, w.joints) if isinstance(w, Waypoint) else w
            if not isinstance(wrist, Pose):
                wrist = Pose(*wrist)
            return {"wrist": {"position": list(wrist.position),
                              "orientation": list(wrist.orientation)},
                    "joints": list(joints)}

        def number(x):
            return None if math.isnan(x) else x

        return {"grasp_type": self.grasp_type,
                "trajectory": [waypoint(w) for w in self.trajectory],
                "squeeze_joints": list(self.squeeze_joints),
                "log_likelihood": self.log_likelihood, "quality": number(self.quality),
                "clearance": number(self.clearance),
                "contacts": [{"position": list(c.position), "normal": list(c.normal),
                              "link": c.link, "weight": c.weight} for c in self.contacts],
                "link_normals": [list(n) for n in self.link_normals]}


@dataclass(frozen=True)
class GraspOutcome:
    """What executing a grasp did (gaze_grasp_outcome_t); `result` is one of GRASP_RESULTS."""

    result: str
    clean: bool
    lifted_height: float
    slip_translation: float
    slip_rotation: float
    displacement_before_closure: float
    contacts_before_closure: int
    reason: str

    @property
    def lifted(self):
        return self.result == "lifted"

    @classmethod
    def from_struct(cls, o):
        return cls(result=GRASP_RESULTS.get(int(o.result), "result-%d" % o.result),
                   clean=bool(o.clean), lifted_height=float(o.lifted_height),
                   slip_translation=float(o.slip_translation),
                   slip_rotation=float(o.slip_rotation),
                   displacement_before_closure=float(o.displacement_before_closure),
                   contacts_before_closure=int(o.contacts_before_closure),
                   reason=o.reason.decode("utf-8", "replace"))


def _grasp_struct(grasp):
    if isinstance(grasp, Grasp):
        return grasp.to_struct()
    if isinstance(grasp, T.gaze_grasp_t):
        return grasp, [grasp]
    raise InvalidArgumentError("grasp must be a gaze.Grasp, got %r" % (grasp,))


class Robot(Component):
    """A robot component (an arm with a hand and a wrist camera)."""

    def is_reachable(self, camera_pose):
        """Whether the arm can put the camera's optical frame at `camera_pose` (a gaze.Pose,
        gaze.View or (position, quaternion xyzw) pair)."""
        from .world import _pose
        pose = _pose(camera_pose, "camera_pose")
        reachable = ctypes.c_int32()
        self._lib.gaze_robot_is_reachable(self._handle(), byref(pose), byref(reachable))
        return reachable.value == 1

    def execute(self, grasp, seed=0):
        """Executes `grasp` (a gaze.Grasp): approach along its trajectory, close, squeeze, lift.
        Returns a GraspOutcome; a grasp that fails is an outcome, not an exception."""
        handle = self._handle()
        struct, keep = _grasp_struct(grasp)
        outcome = T.gaze_grasp_outcome_t()
        self._lib.gaze_robot_execute_grasp(handle, byref(struct), _uint(seed, 64, "seed"),
                                           byref(outcome))
        del keep
        return GraspOutcome.from_struct(outcome)


def _cloud_struct(cloud):
    """(gaze_cloud_t, keep) of an object with `points` (flat x y z floats or (x, y, z) triples),
    optional `normals` (likewise) and `sensor_origin`."""
    from array import array
    from ._convert import vec3

    def flat(values, what):
        out = array("f")
        for i, v in enumerate(values):
            if isinstance(v, (int, float)):
                out.append(float(v))
            else:
                p = vec3(v, "%s[%d]" % (what, i))
                out.extend((p.x, p.y, p.z))
        if len(out) % 3:
            raise InvalidArgumentError("%s must hold x y z triples, got %d numbers"
                                       % (what, len(out)))
        return out

    points = flat(getattr(cloud, "points"), "cloud.points")
    normals_in = getattr(cloud, "normals", None)
    normals = flat(normals_in, "cloud.normals") if normals_in is not None else None
    if normals is not None and len(normals) != len(points):
        raise InvalidArgumentError("cloud.normals has %d values for %d point values"
                                   % (len(normals), len(points)))
    c = T.gaze_cloud_t()
    c.count = len(points) // 3
    c.stride = 12
    keep = [points, normals]
    if c.count:
        c.positions = ctypes.cast(points.buffer_info()[0], POINTER(ctypes.c_float))
        if normals is not None:
            c.normals = ctypes.cast(normals.buffer_info()[0], POINTER(ctypes.c_float))
    c.sensor_origin = vec3(getattr(cloud, "sensor_origin", (0.0, 0.0, 0.0)), "cloud.sensor_origin")
    return c, keep


class GraspSynthesizer(Component):
    """A grasp synthesizer: plans ranked grasps on the object cloud Γ."""

    def plan(self, world=None, *, cloud=None, max_grasps=0, seed=0, time_limit=0.0):
        """Grasps best first (a list of Grasp; empty when none is found). `world`: a gaze.World
        whose Γ, map and hand the synthesizer reads; `cloud`: plan on this cloud instead of the
        world's Γ (an object with `points`, optional `normals` and `sensor_origin`, such as a
        gaze.CloudFrame). `max_grasps` 0 and `time_limit` <= 0 take the synthesizer's defaults."""
        handle = self._handle()
        request = T.gaze_grasp_request_t()
        keep = []
        if world is not None:
            from .world import _world_handle
            request.world = _world_handle(world)
            keep.append(world)
        if cloud is not None:
            struct, held = _cloud_struct(cloud)
            keep.extend(held)
            keep.append(struct)
            request.cloud = ctypes.pointer(struct)
        request.max_grasps = _uint(max_grasps, 32, "max_grasps")
        request.seed = _uint(seed, 64, "seed")
        try:
            request.time_limit = float(time_limit)
        except (TypeError, ValueError):
            raise InvalidArgumentError("time_limit must be a number, got %r"
                                       % (time_limit,)) from None
        plans = T.gaze_grasp_list_p()
        self._lib.gaze_grasp_plan(handle, byref(request), byref(plans))
        try:
            count = self._lib.gaze_grasp_list_count(plans)
            return [Grasp.from_struct(self._lib.gaze_grasp_list_get(plans, i).contents)
                    for i in range(count)]
        finally:
            self._lib.gaze_grasp_list_destroy(plans)
            del keep


_CLASS_BY_KIND[T.GAZE_KIND_ROBOT] = Robot
_CLASS_BY_KIND[T.GAZE_KIND_GRASP_SYNTHESIZER] = GraspSynthesizer
