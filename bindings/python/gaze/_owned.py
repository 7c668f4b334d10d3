"""The lifetime every handle-owning object of the package shares: close() (idempotent), a ``with``
block, and weakref.finalize as the safety net when an object is dropped unclosed."""

import weakref

from .errors import StateError


class OwnedHandle:
    """Mixin for objects owning one C handle: call _adopt(handle, destroy) once it exists."""

    #: what _handle() says once the object is closed
    _closed_message = "the object is closed"

    def _adopt(self, handle, destroy):
        self._handle_value = handle
        self._finalizer = weakref.finalize(self, destroy, handle)

    @property
    def closed(self):
        return getattr(self, "_handle_value", None) is None

    def _handle(self):
        handle = getattr(self, "_handle_value", None)
        if handle is None:
            raise StateError(self._closed_message)
        return handle

    def close(self):
        """Frees the C object. Idempotent."""
        if getattr(self, "_handle_value", None) is None:
            return
        self._handle_value = None
        self._finalizer()

    def __enter__(self):
        self._handle()
        return self

    def __exit__(self, *exc):
        self.close()
