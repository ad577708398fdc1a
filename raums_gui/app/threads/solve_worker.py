"""Running a problem (:func:`raums_gui.problems.runner.solve`) off the GUI thread.

:class:`SolveWorker` lives on the GUI thread. :meth:`SolveWorker.start` takes a snapshot of the
scene (``document.snapshot()``, on the GUI thread, so later edits do not touch the run) and runs
``solve`` on it in a :class:`QThread`. A private job object that lives in that thread reports
through queued signals to the worker, which re-emits them on the GUI thread:

- ``progress(float)``: fraction done, 0..1;
- ``partial(object table, int rows)``: the growing :class:`ResultTable` and the number of rows
  that are complete (read only ``rows`` rows: the table may already hold more);
- ``finished(object table)``, ``failed(str message)``, ``cancelled(object table)``: exactly one
  of them ends every run; afterwards ``done()`` (no arguments).

``progress`` and ``partial`` are throttled to at most :data:`MAX_RATE` emissions a second each
(the first chunk and the last are always reported). Cancellation sets a :class:`threading.Event`
that the runner polls between chunks (~1/30 s of work each), so a cancel lands well within a
second. The numba kernels release the interpreter lock, so the GUI thread stays responsive.
"""
from __future__ import annotations

import threading
import time
import traceback
from typing import Optional

from PySide6.QtCore import QCoreApplication, QObject, QThread, Signal, Slot

from ...dynamics import DEFAULT_METHOD
from ...problems.runner import Cancelled, RunError, solve

MAX_RATE = 30.0  # signals a second, at most, for progress and for partial

# Workers whose thread is still running are kept alive here, so that closing a window during a
# run never destroys a running QThread ("QThread: Destroyed while thread is still running").
_ACTIVE: set = set()


WORKER_NICE = 10  # the worker thread's niceness above the process's (Linux: per thread)


def _lower_thread_priority() -> None:
    """Let the GUI thread win the CPU over the worker on a busy machine (Linux nice is per
    thread; elsewhere nothing happens)."""
    if not WORKER_NICE:
        return
    try:
        import os

        tid = threading.get_native_id()
        os.setpriority(os.PRIO_PROCESS, tid, min(19, os.getpriority(os.PRIO_PROCESS, tid) + WORKER_NICE))
    except (AttributeError, OSError):
        pass


class _Job(QObject):
    """Runs in the worker thread; its signals cross to the GUI thread queued."""

    progress = Signal(float)
    partial = Signal(object, int)
    finished = Signal(object)
    failed = Signal(str, object)
    cancelled = Signal(object)

    def __init__(self, scene, problem, method, cancel_event, min_interval):
        super().__init__()
        self.scene = scene
        self.problem = problem
        self.method = method
        self.cancel_event = cancel_event
        self.min_interval = min_interval
        self._last_emit = -1.0
        self.table = None

    def _on_chunk(self, table, fraction):
        self.table = table
        now = time.perf_counter()
        if fraction >= 1.0 or self._last_emit < 0 or now - self._last_emit >= self.min_interval:
            self._last_emit = now
            self.partial.emit(table, int(table.n_rows))
            self.progress.emit(float(fraction))

    @Slot()
    def run(self):
        _lower_thread_priority()
        try:
            table = solve(self.scene, self.problem, self.method,
                          on_chunk=self._on_chunk, should_cancel=self.cancel_event.is_set)
        except Cancelled as exc:
            if exc.table is not None:
                self.partial.emit(exc.table, int(exc.table.n_rows))
            self.cancelled.emit(exc.table)
        except RunError as exc:
            if exc.table is not None:
                self.partial.emit(exc.table, int(exc.table.n_rows))
            self.failed.emit(str(exc), exc.table)
        except Exception as exc:  # SceneError, DynamicsError, ValueError, and bugs: never kill the GUI
            message = str(exc) or type(exc).__name__
            if not isinstance(exc, ValueError):
                message = f"{type(exc).__name__}: {message}\n\n{traceback.format_exc(limit=6)}"
            self.failed.emit(message, self.table)
        else:
            self.partial.emit(table, int(table.n_rows))
            self.progress.emit(1.0)
            self.finished.emit(table)


class SolveWorker(QObject):
    """One run of ``solve`` in a worker thread (see the module docstring for the signals)."""

    progress = Signal(float)
    partial = Signal(object, int)
    finished = Signal(object)
    failed = Signal(str)
    cancelled = Signal(object)
    done = Signal()

    def __init__(self, parent=None, max_rate: float = MAX_RATE):
        super().__init__(parent)
        self.min_interval = 1.0 / max_rate
        self._thread: Optional[QThread] = None
        self._job: Optional[_Job] = None
        self._cancel = threading.Event()
        self.table = None  # the latest table (partial while running)
        self.rows = 0  # rows reported so far
        self.problem = None
        self.method = None
        self.scene = None  # the snapshot the run works on (the analysis views read it)
        self.error: Optional[str] = None
        self.outcome: Optional[str] = None  # "finished", "failed", "cancelled"
        self.started_at = None
        self.cancel_requested_at = None
        self.ended_at = None

    # ------------------------------------------------------------------ control
    def start(self, document_or_scene, problem: str, method: str = DEFAULT_METHOD) -> None:
        """Run ``problem`` on a snapshot of the document's scene (or on a copy of a scene)."""
        if self.is_running():
            raise RuntimeError("a run is already going")
        scene = document_or_scene.snapshot() if hasattr(document_or_scene, "snapshot") else document_or_scene.copy()
        self.problem, self.method, self.scene = problem, method, scene
        self.table, self.rows, self.error, self.outcome = None, 0, None, None
        self.cancel_requested_at = self.ended_at = None
        self._cancel = threading.Event()
        thread = QThread()
        thread.setObjectName(f"raums-solve-{problem}")
        job = _Job(scene, problem, method, self._cancel, self.min_interval)
        job.moveToThread(thread)
        job.progress.connect(self._on_progress)
        job.partial.connect(self._on_partial)
        job.finished.connect(self._on_finished)
        job.failed.connect(self._on_failed)
        job.cancelled.connect(self._on_cancelled)
        thread.started.connect(job.run)
        thread.finished.connect(self._on_thread_finished)
        self._thread, self._job = thread, job
        _ACTIVE.add(self)
        _install_quit_hook()
        self.started_at = time.perf_counter()
        thread.start()

    def cancel(self) -> None:
        """Ask the run to stop at the end of its current chunk (``cancelled`` follows)."""
        if self.is_running() and not self._cancel.is_set():
            self.cancel_requested_at = time.perf_counter()
            self._cancel.set()

    def is_running(self) -> bool:
        return self._thread is not None and self.outcome is None

    def wait(self, timeout_ms: int = 10000) -> bool:
        """Block until the thread has ended (events of the run are still delivered later)."""
        if self._thread is None:
            return True
        return self._thread.wait(timeout_ms)

    def shutdown(self, timeout_ms: int = 5000) -> bool:
        """Cancel and wait for the thread (for closing the application)."""
        self.cancel()
        return self.wait(timeout_ms)

    # ------------------------------------------------------------------ relays (GUI thread)
    @Slot(float)
    def _on_progress(self, fraction):
        if self.outcome is None:
            self.progress.emit(fraction)

    @Slot(object, int)
    def _on_partial(self, table, rows):
        if table is not self.table:
            self.table, self.rows = table, rows
        else:
            self.rows = max(self.rows, rows)
        self.partial.emit(table, self.rows)

    def _end(self, outcome):
        self.outcome = outcome
        self.ended_at = time.perf_counter()
        if self._thread is not None:
            self._thread.quit()

    @Slot(object)
    def _on_finished(self, table):
        self.table = table
        self._end("finished")
        self.finished.emit(table)
        self.done.emit()

    @Slot(str, object)
    def _on_failed(self, message, table):
        if table is not None:
            self.table = table
        self.error = message
        self._end("failed")
        self.failed.emit(message)
        self.done.emit()

    @Slot(object)
    def _on_cancelled(self, table):
        if table is not None:
            self.table = table
        self._end("cancelled")
        self.cancelled.emit(table)
        self.done.emit()

    @Slot()
    def _on_thread_finished(self):
        _ACTIVE.discard(self)
        if self._thread is not None:
            self._thread.deleteLater()
            self._job.deleteLater()
        self._thread = None
        self._job = None


def shutdown_all(timeout_ms: int = 5000) -> None:
    """Cancel every running worker and wait for their threads (called before the application quits)."""
    for w in list(_ACTIVE):
        w.shutdown(timeout_ms)


_HOOKED: set = set()


def _install_quit_hook():
    app = QCoreApplication.instance()
    if app is not None and id(app) not in _HOOKED:
        app.aboutToQuit.connect(shutdown_all)
        _HOOKED.add(id(app))


__all__ = ["SolveWorker", "shutdown_all", "MAX_RATE"]
