"""Objects to grasp (gaze_object_*): the paper's 14 generated objects and meshes from files, with
their mass properties and convex pieces for physics (docs/objects.md).

    print(gaze.paper_object_ids())                   # ['bowl_small', ..., 'toothpaste']
    with gaze.ObjectModel("mug1") as mug:
        print(mug.info["mass"], mug.info["bounds"])
        vertices, triangles = mug.mesh()             # array('f') x y z..., array('I') i j k...
        mug.save("mug1.ply")                         # .obj, .stl or .ply
    with gaze.ObjectModel.load("bracket.stl", mass=0.2) as bracket:
        ...
"""

import ctypes
import json
from array import array
from ctypes import byref

from . import _lib
from . import _types as T
from ._owned import OwnedHandle
from .context import _c_path, _c_string, _uint
from .errors import InvalidArgumentError

__all__ = ["ObjectModel", "paper_object_ids"]


def paper_object_ids():
    """The ids of the built-in objects (the paper's 14), in their fixed order."""
    lib = _lib.lib()
    return [lib.gaze_object_id(i).decode("utf-8") for i in range(lib.gaze_object_id_count())]


class ObjectModel(OwnedHandle):
    """A generated object (`ObjectModel(id, seed)`: seed 0 is the paper14 parameter set) or one loaded
    from a mesh file (`ObjectModel.load(path, mass)`). Close it (or use ``with``) to free it."""

    def __init__(self, object_id, seed=0):
        self._lib = _lib.lib()
        handle = T.gaze_object_p()
        self._lib.gaze_object_create(_c_string(object_id, "object_id"), _uint(seed, 64, "seed"),
                                     byref(handle))
        self._take(handle)

    @classmethod
    def load(cls, path, mass):
        """The object of an OBJ, STL or PLY file (metres) weighing `mass` kg."""
        self = cls.__new__(cls)
        self._lib = _lib.lib()
        try:
            mass = float(mass)
        except (TypeError, ValueError):
            raise InvalidArgumentError("mass must be a number of kg, got %r" % (mass,)) from None
        handle = T.gaze_object_p()
        self._lib.gaze_object_load(_c_path(path, "path"), mass, byref(handle))
        self._take(handle)
        return self

    _closed_message = "the gaze ObjectModel is closed"

    def _take(self, handle):
        self._adopt(handle, self._lib.gaze_object_destroy)
        self._info = json.loads(self._lib.gaze_object_info(handle).decode("utf-8"))

    def __repr__(self):
        return "<gaze.ObjectModel %s, %d triangles, %.3f kg>" % (
            self._info["id"], self._info["triangle_count"], self._info["mass"])

    @property
    def id(self):
        return self._info["id"]

    @property
    def info(self):
        """id, mass (kg), density, centre_of_mass, inertia (3 x 3, kg m^2), transparent, parameters
        (the generator's, metres), vertex_count, triangle_count, closed, bounds, pieces."""
        return json.loads(json.dumps(self._info))  # a copy: callers may change theirs

    def mesh(self):
        """(vertices, triangles): array('f') of x y z per vertex (the object frame, resting on z = 0)
        and array('I') of three 0-based indices per triangle."""
        m = T.gaze_mesh_t()
        self._lib.gaze_object_mesh(self._handle(), byref(m))
        vertices = array("f", bytes(4 * 3 * m.vertex_count))
        ctypes.memmove(vertices.buffer_info()[0], m.vertices, 4 * 3 * m.vertex_count)
        triangles = array("I", bytes(4 * 3 * m.triangle_count))
        ctypes.memmove(triangles.buffer_info()[0], m.triangles, 4 * 3 * m.triangle_count)
        return vertices, triangles

    def save(self, path):
        """Writes the mesh as OBJ, STL or PLY by the extension of `path`, atomically."""
        self._lib.gaze_object_save(self._handle(), _c_path(path, "path"))
