"""Exceptions of the gaze package.

Every failing C call returns a ``gaze_status_t``; the binding turns a non-zero status into the
matching :class:`GazeError` subclass, with the text of ``gaze_last_error()`` as its message. The
Python layer raises the same classes for its own checks (a closed handle is a :class:`StateError`).
Failing to find or load libgaze.so itself is a :class:`LibraryError`, an :class:`ImportError`.
"""

__all__ = [
    "GazeError",
    "InvalidArgumentError",
    "NotFoundError",
    "NotAvailableError",
    "ConfigError",
    "AbiMismatchError",
    "PluginLoadError",
    "PluginFaultError",
    "IoError",
    "StateError",
    "OutOfMemoryError",
    "FailedError",
    "InternalError",
    "LibraryError",
    "STATUS_NAMES",
    "error_class",
    "error_from_status",
]

# status.h, value -> constant name. The C library's gaze_status_name() gives the same text; this
# copy lets an error be named without another call into C (which would overwrite gaze_last_error).
STATUS_NAMES = {
    0: "GAZE_OK",
    1: "GAZE_ERROR_INVALID_ARGUMENT",
    2: "GAZE_ERROR_NOT_FOUND",
    3: "GAZE_ERROR_NOT_AVAILABLE",
    4: "GAZE_ERROR_CONFIG",
    5: "GAZE_ERROR_ABI_MISMATCH",
    6: "GAZE_ERROR_LOAD",
    7: "GAZE_ERROR_PLUGIN_FAULT",
    8: "GAZE_ERROR_IO",
    9: "GAZE_ERROR_STATE",
    10: "GAZE_ERROR_OUT_OF_MEMORY",
    11: "GAZE_ERROR_FAILED",
    12: "GAZE_ERROR_INTERNAL",
}


class GazeError(Exception):
    """A gaze call failed.

    ``code`` is the ``gaze_status_t`` value, ``code_name`` its constant name
    (``"GAZE_ERROR_CONFIG"``) and ``message`` the library's explanation. ``str(error)`` is the
    message.
    """

    #: the status code this class stands for; None on the base class
    status = None

    def __init__(self, message="", code=None, code_name=None):
        if code is None:
            code = self.status if self.status is not None else -1
        code = int(code)
        if code_name is None:
            code_name = STATUS_NAMES.get(code, "GAZE_STATUS_%d" % code)
        self.code = code
        self.code_name = code_name
        self.message = str(message) if message else code_name
        super().__init__(self.message)

    def __reduce__(self):
        # Keep code and name across pickling (worker processes hand errors back).
        return (_rebuild_error, (type(self), self.message, self.code, self.code_name))

    def __repr__(self):
        return "%s(%r, code=%d, code_name=%r)" % (
            type(self).__name__, self.message, self.code, self.code_name)


def _rebuild_error(cls, message, code, code_name):
    return cls(message, code=code, code_name=code_name)


class InvalidArgumentError(GazeError, ValueError):
    """An argument is malformed (NULL, NaN, out of range)."""
    status = 1


class NotFoundError(GazeError, LookupError):
    """An id, file or key does not exist."""
    status = 2


class NotAvailableError(GazeError):
    """A service is not provided by this host or component."""
    status = 3


class ConfigError(GazeError, ValueError):
    """A JSON config is malformed or names an unknown key; the message names the key."""
    status = 4


class AbiMismatchError(GazeError):
    """Versions are incompatible (a plugin, or libgaze.so and this package)."""
    status = 5


class PluginLoadError(GazeError):
    """A plugin file cannot be loaded."""
    status = 6


class PluginFaultError(GazeError):
    """A plugin broke its contract (NaN score, wrong count, exception)."""
    status = 7


class IoError(GazeError, OSError):
    """Reading or writing a file failed."""
    status = 8


class StateError(GazeError):
    """The object is closed, or not in a state for this call."""
    status = 9


class OutOfMemoryError(GazeError, MemoryError):
    status = 10


class FailedError(GazeError):
    """The operation ran and failed; the message says why."""
    status = 11


class InternalError(GazeError):
    """A bug in gaze; please report the message."""
    status = 12


_BY_STATUS = {cls.status: cls for cls in (
    InvalidArgumentError, NotFoundError, NotAvailableError, ConfigError, AbiMismatchError,
    PluginLoadError, PluginFaultError, IoError, StateError, OutOfMemoryError, FailedError,
    InternalError)}


def error_class(code):
    """The exception class for status ``code`` (GazeError itself for an unknown code)."""
    return _BY_STATUS.get(int(code), GazeError)


def error_from_status(code, message, code_name=None):
    """An exception instance for a failed call that returned ``code``."""
    return error_class(code)(message, code=code, code_name=code_name)


class LibraryError(ImportError):
    """libgaze.so cannot be found or loaded, or lacks a function this package needs.

    The message says where the package looked and how to build the library or point
    GAZE_LIBRARY at it.
    """
