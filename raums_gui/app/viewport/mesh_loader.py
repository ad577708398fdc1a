"""Reading mesh files for the 3D view off the GUI thread.

:meth:`MeshLoader.request` answers at once with a mesh already in the shared cache
(:func:`raums_gui.io.meshes.display_mesh`), else starts reading it on a background thread and
returns None; :attr:`MeshLoader.loaded` then fires on the GUI thread with the request key and
either ``(vertices, faces)`` or the :class:`~raums_gui.io.meshes.MeshError`'s message. A file
asked for by several shapes is read once. One reader thread: parsing (pycollada, numpy) holds
the GIL, so more threads would not read faster, and the GUI thread stays responsive between
the reader's slices. The reader is registered with :mod:`raums_gui.app.threads.registry`:
closing the window drops the reads not started and waits for the one going.
"""
from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from typing import Optional

from PySide6.QtCore import QObject, QTimer, Signal
from PySide6.QtWidgets import QWidget

from ...io.meshes import MeshError, cached_display_mesh, display_mesh
from ..application import after_first_paint
from ..threads import register
from ..threads.imports import import_once


def _import_readers() -> None:
    try:
        import_once(("trimesh", "trimesh.exchange.dae"))  # .dae: pycollada
    except ImportError:  # reported when a mesh is read
        pass


class MeshLoader(QObject):
    """Background reading of display meshes; one per 3D view (lives on the GUI thread)."""

    loaded = Signal(object, object)  # key (path, scale, max_faces), (V, F) or an error message (str)
    _done = Signal(object, object)  # from the reader thread, queued to this object's thread

    def __init__(self, parent=None):
        super().__init__(parent)
        self._pool: Optional[ThreadPoolExecutor] = None  # made at the first read
        self._stopped_pool: Optional[ThreadPoolExecutor] = None  # stopped, not waited for yet
        self._pending: set = set()
        self._done.connect(self._finish)
        # trimesh and its readers take ~1 s to import, holding the interpreter lock: do it once
        # the window has painted (not while it builds its first picture), before a mesh is asked for
        warm = lambda: self._submit(_import_readers)  # noqa: E731
        if isinstance(parent, QWidget):
            after_first_paint(parent.window(), warm)
        else:
            QTimer.singleShot(0, warm)
        register(self)

    def request(self, key):
        """``(vertices, faces)`` of the mesh of ``key`` (:func:`.geometry.mesh_key`) when cached;
        else None, and :attr:`loaded` fires later."""
        hit = cached_display_mesh(*key)
        if hit is not None:
            return hit
        if key not in self._pending:
            self._pending.add(key)
            self._submit(self._read, key)
        return None

    def stop(self) -> None:
        """For closing: the reads not started are dropped (a later request reads anew)."""
        if self._pool is not None:
            self._pool.shutdown(wait=False, cancel_futures=True)
            self._stopped_pool, self._pool = self._pool, None
            self._pending.clear()

    def wait(self, timeout_ms=None) -> bool:
        """Block until the read going has ended (one file, not cut short: ``timeout_ms``, the
        registry's common argument, is not used)."""
        if self._stopped_pool is not None:
            self._stopped_pool.shutdown(wait=True)
            self._stopped_pool = None
        return True

    def _submit(self, fn, *args) -> None:
        if self._pool is None:
            self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="raums-meshes")
        self._pool.submit(fn, *args)

    def _read(self, key) -> None:
        try:
            result = display_mesh(*key)
        except MeshError as e:
            result = str(e)
        except Exception as e:  # a reader's own failure: report it like a bad file
            result = f"{key[0]}: cannot read the mesh: {type(e).__name__}: {e}"
        try:
            self._done.emit(key, result)
        except RuntimeError:  # the loader was deleted while the file was read
            pass

    def _finish(self, key, result) -> None:
        self._pending.discard(key)
        self.loaded.emit(key, result)
