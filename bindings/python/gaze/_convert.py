"""Python values to the ctypes values of the C API, with gaze.InvalidArgumentError naming the
argument when a value does not fit."""

from ctypes import c_double

from . import _types as T
from .errors import InvalidArgumentError


def vec3(value, what):
    """gaze_vec3_t of three numbers."""
    try:
        x, y, z = value
        return T.gaze_vec3_t(float(x), float(y), float(z))
    except (TypeError, ValueError):
        raise InvalidArgumentError("%s must be three numbers (x, y, z), got %r"
                                   % (what, value)) from None


def doubles(values, what):
    """(c_double array of at least one element, count) of a sequence of numbers."""
    try:
        flat = [float(v) for v in values]
    except (TypeError, ValueError):
        raise InvalidArgumentError("%s must be a sequence of numbers, got %r"
                                   % (what, values)) from None
    return (c_double * max(1, len(flat)))(*flat), len(flat)
