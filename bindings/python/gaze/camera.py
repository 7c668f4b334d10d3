"""Cameras (gaze_camera_*): a component of kind camera, placed at a pose, answering with a depth frame
or a point cloud.

    with gaze.Context() as ctx:
        camera = ctx.create("gaze.camera.sim", {"scene": {"object": {"id": "mug1"}}})
        frame = camera.capture(gaze.look_at((0.5, 0, 0.4), (0, 0, 0.05)), seed=1)
        print(frame.width, frame.height, frame.valid_pixels())
        world.integrate_frame(frame)

Frames are copies: they stay valid after the next capture and after the context closes.
"""

import ctypes
from array import array
from ctypes import byref
from dataclasses import dataclass

from . import _types as T
from .context import _CLASS_BY_KIND, Component, _uint
from .geometry import Pose

__all__ = ["Camera", "DepthFrame", "CloudFrame"]

_INTRINSIC_FIELDS = ("width", "height", "fx", "fy", "cx", "cy", "min_range", "max_range")


def _intrinsics_dict(k):
    return {name: getattr(k, name) for name in _INTRINSIC_FIELDS}


def _pose_of(p):
    return Pose((p.position.x, p.position.y, p.position.z),
                (p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w))


@dataclass(frozen=True)
class DepthFrame:
    """A depth image: `depth` holds width x height float32 metres, row-major (0 or NaN: invalid);
    `camera_pose` is the optical frame (z forward, x right, y down) in the world."""

    width: int
    height: int
    intrinsics: dict
    camera_pose: Pose
    depth: array

    def valid_pixels(self):
        return sum(1 for z in self.depth if z > 0.0)


@dataclass(frozen=True)
class CloudFrame:
    """A point cloud in the world frame (x y z float32 triples) with the origin of its rays."""

    points: array
    sensor_origin: tuple


class Camera(Component):
    """A camera component; create it with Context.create(id, config)."""

    def intrinsics(self):
        """The camera's intrinsics as a dict (width, height, fx, fy, cx, cy, min_range, max_range)."""
        k = T.gaze_intrinsics_t()
        self._lib.gaze_camera_intrinsics(self._handle(), byref(k))
        return _intrinsics_dict(k)

    def capture(self, camera_pose, seed=0):
        """One frame with the optical frame at `camera_pose` (a gaze.Pose, gaze.View or (position,
        quaternion xyzw) pair); `seed` drives the noise (the same pose and seed, the same frame).
        Returns a DepthFrame or a CloudFrame."""
        from .world import _pose  # world imports the context module; import here, not at load
        handle = self._handle()
        pose = _pose(camera_pose, "camera_pose")
        frame = T.gaze_depth_frame_t()
        cloud = T.gaze_cloud_t()
        self._lib.gaze_camera_capture(handle, byref(pose), _uint(seed, 64, "seed"), byref(frame),
                                      byref(cloud))
        if frame.depth:
            k = frame.intrinsics
            count = k.width * k.height
            values = array("f", bytes(4 * count))
            ctypes.memmove(values.buffer_info()[0], frame.depth, 4 * count)
            return DepthFrame(width=k.width, height=k.height, intrinsics=_intrinsics_dict(k),
                              camera_pose=_pose_of(frame.camera_pose), depth=values)
        values = array("f", bytes(4 * 3 * cloud.count))
        if cloud.count:
            ctypes.memmove(values.buffer_info()[0], cloud.positions, 4 * 3 * cloud.count)
        o = cloud.sensor_origin
        return CloudFrame(points=values, sensor_origin=(o.x, o.y, o.z))


_CLASS_BY_KIND[T.GAZE_KIND_CAMERA] = Camera
