"""Context, components and utilities: the handles of gaze.h as Python objects.

Ownership follows the C API. A Context owns its plugins and every instance created from it; a
Component keeps its Context alive, and Context.close() closes its live components first. Each
wrapper closes its handle explicitly (close(), or a ``with`` block) and weakref.finalize is the
safety net when it is simply dropped. A closed object raises gaze.StateError; it never reaches C.
Like the C handles, one object is used by one thread at a time.
"""

import ctypes
import enum
import json
import os
import sys
import traceback
import weakref
from ctypes import byref, c_double, c_uint32
from dataclasses import dataclass, field

from . import _lib
from . import _types as T
from .errors import InternalError, InvalidArgumentError, NotFoundError, StateError
from .geometry import Pose, View

__all__ = ["Context", "Component", "Utility", "ComponentDescriptor", "LogSeverity", "KIND_NAMES"]

#: gaze_component_kind_t -> the kind's name in Python
KIND_NAMES = {
    T.GAZE_KIND_UTILITY: "utility",
    T.GAZE_KIND_GRASP_SYNTHESIZER: "grasp-synthesizer",
    T.GAZE_KIND_CAMERA: "camera",
    T.GAZE_KIND_ROBOT: "robot",
}


class LogSeverity(enum.IntEnum):
    DEBUG = T.GAZE_LOG_DEBUG
    INFO = T.GAZE_LOG_INFO
    WARNING = T.GAZE_LOG_WARNING
    ERROR = T.GAZE_LOG_ERROR


def _text(raw):
    return "" if raw is None else raw.decode("utf-8", "replace")


def _c_string(value, what):
    """str (UTF-8) or bytes as a NUL-terminated C string; refuses embedded NULs."""
    if isinstance(value, str):
        data = value.encode("utf-8")
    elif isinstance(value, bytes):
        data = value
    else:
        raise InvalidArgumentError("%s must be a str, got %s" % (what, type(value).__name__))
    if b"\0" in data:
        raise InvalidArgumentError("%s contains a NUL character: %r" % (what, value))
    return data


def _c_path(path, what="path"):
    if isinstance(path, bytes):
        return _c_string(path, what)
    try:
        return _c_string(os.fsencode(os.fspath(path)), what)
    except TypeError:
        raise InvalidArgumentError("%s must be a path, got %s"
                                   % (what, type(path).__name__)) from None


def _uint(value, bits, what):
    try:
        v = int(value.__index__())
    except (AttributeError, TypeError):
        raise InvalidArgumentError("%s must be an integer, got %r" % (what, value)) from None
    if not 0 <= v < (1 << bits):
        raise InvalidArgumentError("%s must be in [0, 2^%d), got %d" % (what, bits, v))
    return v


@dataclass(frozen=True)
class ComponentDescriptor:
    """A component a Context can create, as its plugin describes it (gaze_component_info_t)."""

    id: str
    kind: str                 # "utility", "grasp-synthesizer", "camera", "robot"
    name: str
    vendor: str
    version: str
    description: str
    features: tuple           # e.g. ("deterministic", "reentrant")
    params: tuple             # dicts {name, type, default, min, max, choices, description}
    plugin_path: str
    kind_code: int = field(default=0, repr=False)

    @classmethod
    def _from_info(cls, info):
        params_json = _text(info.params_json)
        try:
            params = json.loads(params_json) if params_json else []
        except ValueError as e:
            raise InternalError("component %s: params_json is not JSON (%s): %r"
                                % (_text(info.id), e, params_json)) from None
        if not isinstance(params, list):
            raise InternalError("component %s: params_json is not a JSON array: %r"
                                % (_text(info.id), params_json))
        kind = int(info.kind)
        return cls(
            id=_text(info.id),
            kind=KIND_NAMES.get(kind, "unknown-%d" % kind),
            name=_text(info.name),
            vendor=_text(info.vendor),
            version=_text(info.version),
            description=_text(info.description),
            features=tuple(_text(info.features).split()),
            params=tuple(params),
            plugin_path=os.fsdecode(info.plugin_path) if info.plugin_path else "",
            kind_code=kind,
        )

    @property
    def defaults(self):
        """{param name: default value} of the declared params."""
        return {p.get("name"): p.get("default") for p in self.params if isinstance(p, dict)}


class _ContextState:
    """What the finalizers of a context and its components share: the C handle, and the log
    callbacks that must outlive it. `handle` is None once the context is destroyed."""

    __slots__ = ("handle", "log_callbacks")

    def __init__(self):
        self.handle = None
        # Every callback ever registered stays alive until the context is destroyed: another
        # thread may still be inside a replaced one, and plugins log while they unload.
        self.log_callbacks = []


def _destroy_context(lib, state):
    handle, state.handle = state.handle, None
    if handle:
        lib.gaze_context_destroy(handle)  # destroys its remaining instances too
    state.log_callbacks = []


def _destroy_instance(lib, handle, context_state):
    # A context destroyed first has already destroyed this instance.
    if context_state.handle is not None and handle:
        lib.gaze_instance_destroy(handle)


class Context:
    """A set of loaded plugins and the components created from them (gaze_context_t).

    ``Context()`` loads the plugin search path (GAZE_PLUGIN_PATH, then the plugin directory beside
    libgaze.so, then the install's; see `plugin_search_path`); ``load_default=False`` starts empty.
    ``plugins`` is a path or a list of paths to load as well (a file loaded twice is loaded once).
    ``log`` is a callable ``log(severity, source, message)`` that receives the library's and the
    plugins' messages of severity >= ``log_level`` instead of standard error.
    """

    def __init__(self, *, load_default=True, plugins=None, log=None, log_level=LogSeverity.INFO):
        self._lib = _lib.lib()
        self._state = _ContextState()
        self._components = weakref.WeakSet()
        handle = T.gaze_context_p()
        self._lib.gaze_context_create(byref(handle))
        self._state.handle = handle
        self._finalizer = weakref.finalize(self, _destroy_context, self._lib, self._state)
        try:
            if log is not None:
                self.set_log(log, log_level)
            if load_default:
                self.load_default_plugins()
            if plugins is not None:
                for path in ([plugins] if isinstance(plugins, (str, bytes, os.PathLike))
                             else plugins):
                    self.load_plugins(path)
        except BaseException:
            self.close()
            raise

    # -- lifetime ------------------------------------------------------------------------------
    @property
    def closed(self):
        return self._state.handle is None

    def _handle(self):
        handle = self._state.handle
        if handle is None:
            raise StateError("the gaze Context is closed")
        return handle

    def close(self):
        """Closes every live component of this context, then destroys it. Idempotent."""
        if self._state.handle is None:
            return
        for component in list(self._components):
            component.close()
        self._finalizer()

    def __enter__(self):
        self._handle()
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self):
        if self.closed:
            return "<gaze.Context closed>"
        return "<gaze.Context %d components>" % self.component_count

    # -- plugins -------------------------------------------------------------------------------
    def load_plugins(self, path):
        """Loads the plugin file `path`, or every *.so directly inside the directory `path`.

        Returns the number of components registered. A refused file raises (PluginLoadError,
        AbiMismatchError, NotFoundError...) with a message naming it; in a directory the other
        files are loaded all the same.
        """
        count = c_uint32(0)
        self._lib.gaze_context_load_plugins(self._handle(), _c_path(path), byref(count))
        return count.value

    def load_default_plugins(self):
        """Loads the directories of `plugin_search_path`; returns the components registered."""
        count = c_uint32(0)
        self._lib.gaze_context_load_default_plugins(self._handle(), byref(count))
        return count.value

    @property
    def plugin_search_path(self):
        """The colon-separated directories load_default_plugins() reads."""
        raw = self._lib.gaze_context_plugin_search_path(self._handle())
        return os.fsdecode(raw) if raw else ""

    @property
    def component_count(self):
        return int(self._lib.gaze_context_component_count(self._handle()))

    def components(self):
        """Every component loaded so far, in loading order, as ComponentDescriptors."""
        handle = self._handle()
        result = []
        for index in range(int(self._lib.gaze_context_component_count(handle))):
            info = T.gaze_component_info_t()
            self._lib.gaze_context_component_info(handle, index, byref(info))
            result.append(ComponentDescriptor._from_info(info))
        return result

    def component(self, component_id):
        """The descriptor of `component_id`; NotFoundError when no plugin provides it."""
        components = self.components()
        for descriptor in components:
            if descriptor.id == component_id:
                return descriptor
        raise NotFoundError("no component %r is loaded (loaded: %s); load its plugin first or "
                            "check GAZE_PLUGIN_PATH" % (component_id, ", ".join(
                                c.id for c in components) or "none"))

    # -- instances -----------------------------------------------------------------------------
    def create(self, component_id, config=None):
        """Creates component `component_id` with `config` (a dict, a JSON object text, or None).

        Returns a Utility for utilities, a Component for the other kinds. An unknown key, a wrong
        type or a value out of range raises ConfigError naming the key.
        """
        handle = self._handle()
        cid = _c_string(component_id, "component id")
        if config is None:
            config_json = None
        elif isinstance(config, (str, bytes)):
            config_json = _c_string(config, "config")
        else:
            try:
                config_json = json.dumps(config, allow_nan=False).encode("utf-8")
            except (TypeError, ValueError) as e:
                raise InvalidArgumentError("config of %s is not JSON-serialisable: %s"
                                           % (component_id, e)) from None
        instance = T.gaze_instance_p()
        self._lib.gaze_instance_create(handle, cid, config_json, byref(instance))
        try:
            info = T.gaze_component_info_t()
            self._lib.gaze_instance_info(instance, byref(info))
            descriptor = ComponentDescriptor._from_info(info)
        except BaseException:
            self._lib.gaze_instance_destroy(instance)
            raise
        cls = _CLASS_BY_KIND.get(descriptor.kind_code, Component)
        return cls._wrap(self, instance, descriptor)

    def set_log(self, log=None, level=LogSeverity.INFO):
        """Routes log messages to ``log(severity, source, message)``, or with None back to
        standard error, for severity >= `level`. Exceptions raised by `log` are caught and
        reported on standard error; they never reach C. The callback may be called from any
        thread."""
        handle = self._handle()
        try:
            level = LogSeverity(int(level))
        except (TypeError, ValueError):
            raise InvalidArgumentError("log level must be a gaze.LogSeverity, got %r"
                                       % (level,)) from None
        if log is None:
            self._lib.gaze_context_set_log(handle, T.gaze_log_callback_t(), None, level)
            return
        if not callable(log):
            raise InvalidArgumentError("log must be callable or None, got %r" % (log,))

        def trampoline(user_data, severity, source, message):
            try:
                try:
                    sev = LogSeverity(severity)
                except ValueError:
                    sev = severity
                log(sev, _text(source), _text(message))
            except BaseException:  # noqa: B036 - nothing may unwind into C
                try:
                    sys.stderr.write("gaze: exception in the log callback:\n")
                    traceback.print_exc()
                except BaseException:
                    pass

        callback = T.gaze_log_callback_t(trampoline)
        self._state.log_callbacks.append(callback)  # kept alive as long as the C context
        self._lib.gaze_context_set_log(handle, callback, None, level)


class Component:
    """A live component (gaze_instance_t). Keeps its Context alive; closed by Context.close()."""

    def __init__(self, *args, **kwargs):
        raise TypeError("components are created with Context.create(id, config)")

    @classmethod
    def _wrap(cls, context, handle, descriptor):
        self = object.__new__(cls)
        self._context = context
        self._lib = context._lib
        self._handle_value = handle
        self.descriptor = descriptor
        self._finalizer = weakref.finalize(self, _destroy_instance, context._lib, handle,
                                           context._state)
        context._components.add(self)
        return self

    @property
    def context(self):
        return self._context

    @property
    def id(self):
        return self.descriptor.id

    @property
    def kind(self):
        return self.descriptor.kind

    @property
    def closed(self):
        return self._handle_value is None or self._context.closed

    def _handle(self):
        if self._handle_value is None:
            raise StateError("gaze component %s is closed" % self.descriptor.id)
        if self._context.closed:
            raise StateError("gaze component %s: its Context is closed" % self.descriptor.id)
        return self._handle_value

    def close(self):
        """Destroys the instance. Idempotent."""
        if self._handle_value is None:
            return
        self._handle_value = None
        self._finalizer()
        self._context._components.discard(self)

    def __enter__(self):
        self._handle()
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self):
        state = " closed" if self.closed else ""
        return "<gaze.%s %s%s>" % (type(self).__name__, self.descriptor.id, state)

    @property
    def config(self):
        """The effective config (defaults filled in), parsed from gaze_instance_config."""
        raw = self._lib.gaze_instance_config(self._handle())
        text = _text(raw)
        try:
            return json.loads(text) if text else {}
        except ValueError as e:
            raise InternalError("component %s: gaze_instance_config is not JSON (%s): %r"
                                % (self.descriptor.id, e, text)) from None


def _fill_pose(dst, position, orientation, what):
    try:
        px, py, pz = position
        qx, qy, qz, qw = orientation
        dst.position.x, dst.position.y, dst.position.z = float(px), float(py), float(pz)
        dst.orientation.x, dst.orientation.y = float(qx), float(qy)
        dst.orientation.z, dst.orientation.w = float(qz), float(qw)
    except (TypeError, ValueError):
        raise InvalidArgumentError(
            "%s must be a gaze.View, a gaze.Pose or a (position, quaternion xyzw) pair, got %r"
            % (what, (position, orientation))) from None


def _views_array(views):
    """A gaze_view_t array of `views`: View objects, Poses, (position, quaternion) pairs, or an
    N x 7 buffer of doubles (x y z qx qy qz qw per row, e.g. array('d') or a numpy array)."""
    if not isinstance(views, (list, tuple)):
        try:
            mem = memoryview(views)
        except TypeError:
            views = list(views)
        else:
            return _views_from_buffer(mem)
    array = (T.gaze_view_t * len(views))()
    for position, view in enumerate(views):
        dst = array[position]
        what = "view %d" % position
        if isinstance(view, View):
            dst.index = _uint(view.index, 32, what + " index")
            _fill_pose(dst.pose, view.pose.position, view.pose.orientation, what)
        elif isinstance(view, Pose):
            dst.index = position
            _fill_pose(dst.pose, view.position, view.orientation, what)
        elif isinstance(view, T.gaze_view_t):
            array[position] = view
        else:
            try:
                p, q = view
            except (TypeError, ValueError):
                raise InvalidArgumentError(
                    "%s must be a gaze.View, a gaze.Pose or a (position, quaternion xyzw) pair, "
                    "got %r" % (what, view)) from None
            dst.index = position
            _fill_pose(dst.pose, p, q, what)
    return array


def _views_from_buffer(mem):
    if mem.format not in ("d", "<d", "=d", "@d"):
        raise InvalidArgumentError("a view buffer must hold float64 values, got format %r"
                                   % mem.format)
    if mem.ndim == 2 and mem.shape[1] != 7 or mem.ndim not in (1, 2):
        raise InvalidArgumentError("a view buffer must be N x 7 (x y z qx qy qz qw), got shape %r"
                                   % (mem.shape,))
    flat = memoryview(mem.tobytes()).cast("d")  # C order, whatever the strides
    if len(flat) % 7:
        raise InvalidArgumentError("a view buffer must hold 7 numbers per view, got %d"
                                   % len(flat))
    values = flat.tolist()
    array = (T.gaze_view_t * (len(values) // 7))()
    for position in range(len(array)):
        row = values[7 * position: 7 * position + 7]
        array[position].index = position
        _fill_pose(array[position].pose, row[0:3], row[3:7], "view %d" % position)
    return array


def _intrinsics(value):
    result = T.gaze_intrinsics_t()
    if value is None:
        return result  # width 0: the Carmine 1.09 default
    if isinstance(value, T.gaze_intrinsics_t):
        return value
    try:
        items = dict(value)
    except (TypeError, ValueError):
        raise InvalidArgumentError("intrinsics must be a gaze_intrinsics_t or a dict, got %r"
                                   % (value,)) from None
    names = [name for name, _ in T.gaze_intrinsics_t._fields_]
    for key, v in items.items():
        if key not in names:
            raise InvalidArgumentError("intrinsics has no field %r (fields: %s)"
                                       % (key, ", ".join(names)))
        if key in ("width", "height"):
            setattr(result, key, _uint(v, 32, "intrinsics." + key))
        else:
            try:
                setattr(result, key, float(v))
            except (TypeError, ValueError):
                raise InvalidArgumentError("intrinsics.%s must be a number, got %r"
                                           % (key, v)) from None
    return result


class Utility(Component):
    """A view utility u(ξ): scores every view of a candidate set."""

    def evaluate(self, views, visited=(), seed=0, grasp=None, intrinsics=None, *,
                 contact_quality=None, world=None):
        """One float per view of `views`, higher is better (gaze_utility_evaluate).

        `views`: gaze.View objects (their `index` must equal their position), gaze.Pose objects
        or (position, quaternion xyzw) pairs, or an N x 7 float64 buffer. `visited`: positions in
        `views` already visited (V). `grasp`: a gaze.Grasp (τ, its contacts and F_τ), a raw gaze_grasp_t, or None; `contact_quality`: z_i
        per contact of `grasp`, or None. `intrinsics`: a gaze_intrinsics_t, a dict of its fields,
        or None for the default camera. `world`: a gaze.World the utility queries through the
        host (kept alive during the call), or None. The library checks the poses (finite, unit quaternion)
        and the visited positions, and checks the plugin's answer.
        """
        handle = self._handle()
        view_array = _views_array(views)
        visited = [_uint(v, 32, "visited[%d]" % i) for i, v in enumerate(visited)]
        request = T.gaze_utility_request_t()
        request.views = ctypes.cast(view_array, ctypes.POINTER(T.gaze_view_t))
        request.view_count = len(view_array)
        keep = [view_array]  # everything the request points to, alive until C returns
        if visited:
            visited_array = (c_uint32 * len(visited))(*visited)
            keep.append(visited_array)
            request.visited = ctypes.cast(visited_array, ctypes.POINTER(c_uint32))
        request.visited_count = len(visited)
        if grasp is not None:
            from .grasp import Grasp
            if isinstance(grasp, Grasp):
                grasp, held = grasp.to_struct()
                keep.extend(held)
            if isinstance(grasp, T.gaze_grasp_t):
                request.grasp = ctypes.pointer(grasp)
                keep.append(grasp)
            else:
                raise InvalidArgumentError("grasp must be a gaze.Grasp, a gaze_grasp_t or None, "
                                           "got %r" % (grasp,))
        if contact_quality is not None:
            try:
                values = [float(z) for z in contact_quality]
            except (TypeError, ValueError):
                raise InvalidArgumentError("contact_quality must be numbers, got %r"
                                           % (contact_quality,)) from None
            # C reads one z_i per contact of the grasp: the lengths must agree.
            if grasp is None or len(values) != grasp.contact_count:
                raise InvalidArgumentError(
                    "contact_quality needs a grasp and one value per contact: got %d value(s) "
                    "for %s" % (len(values), "no grasp" if grasp is None else
                                "%d contact(s)" % grasp.contact_count))
            quality_array = (c_double * len(values))(*values)
            keep.append(quality_array)
            request.contact_quality = ctypes.cast(quality_array, ctypes.POINTER(c_double))
        if world is not None:
            from .world import _world_handle
            request.world = _world_handle(world)
            keep.append(world)
        request.intrinsics = _intrinsics(intrinsics)
        request.seed = _uint(seed, 64, "seed")
        scores = (c_double * len(view_array))()
        self._lib.gaze_utility_evaluate(handle, byref(request), scores, len(view_array))
        del keep
        return list(scores)


_CLASS_BY_KIND = {T.GAZE_KIND_UTILITY: Utility}
