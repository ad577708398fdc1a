"""Analysis work off the GUI thread: :class:`TaskRunner` runs one callable at a time in a
:class:`QThread` and hands its result back on the GUI thread.

``runner.submit(fn, *args)`` starts ``fn(*args)`` in a worker thread (or, while one runs, keeps
it as the next job: a newer submission replaces an older waiting one — *latest wins*, so a view
asking again and again, as the playback moves, never builds a queue). When the job ends the
runner emits, on the GUI thread, ``finished(result)`` or ``failed(message)`` — only for the
latest submission (older results are dropped: the view has moved on) — then ``idle()`` when
nothing is left to do.

The job object lives in the worker thread and reports through queued signals, as
:mod:`raums_gui.app.threads.solve_worker` does for the solver; running runners are kept alive in
:data:`raums_gui.app.threads.solve_worker._ACTIVE` so that closing the window never destroys a running thread
(``shutdown_all`` waits for them before the application quits).
"""
from __future__ import annotations

import traceback
from typing import Callable, Optional

from PySide6.QtCore import QObject, QThread, Signal, Slot

from . import solve_worker as _worker


class _Job(QObject):
    done = Signal(int, object)
    error = Signal(int, str)

    def __init__(self, serial: int, fn: Callable, args: tuple):
        super().__init__()
        self.serial, self.fn, self.args = serial, fn, args

    @Slot()
    def run(self):
        _worker._lower_thread_priority()
        try:
            result = self.fn(*self.args)
        except Exception as exc:  # any error of the analysis: reported, never fatal
            message = str(exc) or type(exc).__name__
            if not isinstance(exc, (ValueError, KeyError)) and type(exc).__name__ != "SceneError":
                message = f"{type(exc).__name__}: {message}\n\n{traceback.format_exc(limit=6)}"
            self.error.emit(self.serial, message)
        else:
            self.done.emit(self.serial, result)
        finally:
            QThread.currentThread().quit()  # ends the thread even while the GUI thread waits for it


class TaskRunner(QObject):
    """Runs callables one at a time in a worker thread (see the module docstring)."""

    started = Signal()
    finished = Signal(object)
    failed = Signal(str)
    idle = Signal()

    def __init__(self, name: str = "analysis", parent=None):
        super().__init__(parent)
        self.name = name
        self._serial = 0
        self._thread: Optional[QThread] = None
        self._job: Optional[_Job] = None
        self._pending: Optional[tuple] = None
        self.result = None
        self.error: Optional[str] = None

    def submit(self, fn: Callable, *args) -> int:
        """Run ``fn(*args)`` in the worker thread (after the job running now, if any)."""
        self._serial += 1
        if self._thread is not None:
            self._pending = (self._serial, fn, args)
        else:
            self._start(self._serial, fn, args)
        return self._serial

    def is_busy(self) -> bool:
        return self._thread is not None or self._pending is not None

    def forget(self) -> None:
        """Drop the waiting job and the result of the running one."""
        self._serial += 1
        self._pending = None

    def wait(self, timeout_ms: int = 30000) -> bool:
        return True if self._thread is None else self._thread.wait(timeout_ms)

    def shutdown(self, timeout_ms: int = 5000) -> bool:
        """Called before the application quits: nothing new starts, the running job is awaited."""
        self._pending = None
        return self.wait(timeout_ms)

    cancel = forget

    # ---------------------------------------------------------------- internals
    def _start(self, serial, fn, args):
        thread = QThread()
        thread.setObjectName(f"raums-{self.name}")
        job = _Job(serial, fn, args)
        job.moveToThread(thread)
        job.done.connect(self._on_done)
        job.error.connect(self._on_error)
        thread.started.connect(job.run)
        thread.finished.connect(self._on_thread_finished)
        self._thread, self._job = thread, job
        _worker._ACTIVE.add(self)
        _worker._install_quit_hook()
        self.started.emit()
        thread.start()

    @Slot(int, object)
    def _on_done(self, serial, result):
        if serial == self._serial:
            self.result, self.error = result, None
            self.finished.emit(result)

    @Slot(int, str)
    def _on_error(self, serial, message):
        if serial == self._serial:
            self.error = message
            self.failed.emit(message)

    @Slot()
    def _on_thread_finished(self):
        _worker._ACTIVE.discard(self)
        if self._thread is not None:
            self._thread.deleteLater()
            self._job.deleteLater()
        self._thread = self._job = None
        if self._pending is not None:
            serial, fn, args = self._pending
            self._pending = None
            self._start(serial, fn, args)
        else:
            self.idle.emit()


__all__ = ["TaskRunner"]
