"""A :class:`Job`: work off the GUI thread — snapshot on the GUI thread, compute in a thread of
its own, apply on the GUI thread — cancellable, and stopped when the window closes.

:meth:`Job.start` takes ``compute``, a callable of one argument, the run's
:class:`CancelToken`, closed over plain data the caller took on the GUI thread (a scene
snapshot, a table: never widgets). It runs in a :class:`QThread`; what it returns, or raises,
comes back on the GUI thread as one of

- ``finished(value)``: it returned ``value``;
- ``cancelled(partial)``: it raised :class:`~raums_gui.problems.runner.Cancelled` (``partial``
  is the exception's table, or None) — computes poll ``token.should_cancel()`` between chunks
  of their work, so a cancel lands within a chunk;
- ``failed(message)``: any other exception (the message of a ``ValueError`` / ``KeyError``
  alone, else with the exception's type and traceback); never fatal to the GUI.

While it runs, ``token.publish(value)`` hands ``value`` to the GUI thread (``reported``), and
``token.on_progress(fraction, text)`` leaves the progress on the token for the GUI to read.

One compute at a time: a start while one runs cancels that one, drops its outcome and runs
after it (the latest start wins: a view asking again and again, as the playback moves, never
builds a queue). ``state`` is "idle", "running", "cancelling", "finished", "failed" or
"cancelled" — that of the latest start. Running jobs are held by
:mod:`raums_gui.app.threads.registry`, which :func:`~raums_gui.app.threads.registry.shutdown`
stops and waits for.
"""
from __future__ import annotations

import os
import threading
import time
import traceback
from typing import Callable, Optional

from PySide6.QtCore import QObject, QThread, Signal

from ...problems.errors import Cancelled, RunError
from . import registry
from .imports import import_once

WORKER_NICE = 10  # a worker thread's niceness above the process's (Linux: per thread)


class CancelToken:
    """What a compute in a worker thread shares with the GUI thread: the cancel flag
    (:meth:`cancel` from the GUI thread, :meth:`should_cancel` polled by the compute), the
    progress (``fraction`` 0..1 and ``text``, written by the compute through :meth:`on_progress`)
    and :meth:`publish` (a value to the GUI thread)."""

    def __init__(self):
        self._event = threading.Event()
        self.fraction = 0.0
        self.text = ""
        self._publish: Callable = lambda value: None  # set by the thread that runs the compute

    def cancel(self) -> None:
        self._event.set()

    def should_cancel(self) -> bool:
        return self._event.is_set()

    def on_progress(self, fraction: float, text: str = "") -> None:
        self.fraction, self.text = float(fraction), text

    def publish(self, value) -> None:
        """Hand ``value`` to the GUI thread (the job's ``reported`` signal, queued)."""
        self._publish(value)


def error_message(exc: BaseException) -> str:
    """What the user reads of a failed compute."""
    message = str(exc) or type(exc).__name__
    if isinstance(exc, (ValueError, KeyError)):  # SceneError and RunError are ValueErrors
        return message
    return f"{type(exc).__name__}: {message}\n\n{traceback.format_exc(limit=6)}"


def _lower_thread_priority() -> None:
    """Let the GUI thread win the CPU over the worker on a busy machine (Linux nice is per
    thread; elsewhere nothing happens)."""
    try:
        tid = threading.get_native_id()
        os.setpriority(os.PRIO_PROCESS, tid, min(19, os.getpriority(os.PRIO_PROCESS, tid) + WORKER_NICE))
    except (AttributeError, OSError):
        pass


class _Thread(QThread):
    """Runs one compute (no event loop: the thread ends when the compute does). Its signals,
    emitted in the worker thread, reach the job on the GUI thread queued."""

    reported = Signal(int, object)
    ended = Signal(int, str, object, str)  # serial, outcome, value (result or partial), message

    def __init__(self, name: str, serial: int, compute: Callable, token: CancelToken):
        super().__init__()
        self.setObjectName(f"raums-{name}")
        self.serial, self.compute, self.token = serial, compute, token
        token._publish = lambda value: self.reported.emit(serial, value)

    def run(self):
        _lower_thread_priority()
        try:
            import_once()  # the kernels' modules, if this is the first thread to need them
            value = self.compute(self.token)
        except Cancelled as exc:
            self.ended.emit(self.serial, "cancelled", exc.table, "")
        except Exception as exc:  # any error of the compute: reported, never fatal
            self.ended.emit(self.serial, "failed", exc.table if isinstance(exc, RunError) else None,
                            error_message(exc))
        else:
            self.ended.emit(self.serial, "finished", value, "")


class Job(QObject):
    """Computes off the GUI thread, one at a time (see the module docstring)."""

    reported = Signal(object)
    finished = Signal(object)
    failed = Signal(str)
    cancelled = Signal(object)

    def __init__(self, name: str, parent=None):
        super().__init__(parent)
        self.name = name
        self.state = "idle"
        self.token: Optional[CancelToken] = None  # the latest start's
        self.value = None  # the latest outcome's value: the result, or the partial result
        self.error: Optional[str] = None
        self.started_at: Optional[float] = None  # time.perf_counter() of the latest start
        self.cancel_requested_at: Optional[float] = None
        self.ended_at: Optional[float] = None
        self._serial = 0
        self._thread: Optional[_Thread] = None
        self._pending: Optional[tuple] = None  # (serial, compute, token) to start after the running one

    # ---------------------------------------------------------------- control (GUI thread)
    def start(self, compute: Callable[[CancelToken], object]) -> CancelToken:
        """Run ``compute(token)`` off the GUI thread (after the one running, which is cancelled)."""
        if self.token is not None:
            self.token.cancel()
        self._serial += 1
        self.token = CancelToken()
        self.state, self.value, self.error = "running", None, None
        self.started_at, self.cancel_requested_at, self.ended_at = time.perf_counter(), None, None
        if self._thread is None:
            self._launch(self._serial, compute, self.token)
        else:
            self._pending = (self._serial, compute, self.token)
        return self.token

    def submit(self, fn: Callable, *args) -> CancelToken:
        """Run ``fn(*args)`` off the GUI thread (a compute that does not poll the token)."""
        return self.start(lambda token: fn(*args))

    def submit_cancellable(self, fn: Callable, *args) -> CancelToken:
        """Run ``fn(*args, should_cancel=…, on_progress=…)`` off the GUI thread, with the token's
        :meth:`~CancelToken.should_cancel` and :meth:`~CancelToken.on_progress`."""
        return self.start(lambda token: fn(*args, should_cancel=token.should_cancel, on_progress=token.on_progress))

    def cancel(self) -> bool:
        """Ask the latest start to stop (``cancelled`` follows when its compute sees it);
        False when none is going."""
        if self.state != "running":
            return False
        self.token.cancel()
        self.state = "cancelling"
        self.cancel_requested_at = time.perf_counter()
        return True

    def forget(self) -> None:
        """Cancel the latest start and drop its outcome (no signal follows)."""
        if self.token is not None:
            self.token.cancel()
        self._serial += 1
        self._pending = None
        self.state = "idle"

    def stop(self) -> None:
        """For closing: nothing new starts, the running compute is asked to stop."""
        self._pending = None
        if self.token is not None:
            self.token.cancel()

    def is_running(self) -> bool:
        """The latest start has no outcome yet."""
        return self.state in ("running", "cancelling")

    def is_busy(self) -> bool:
        """A thread runs, or a start waits for it."""
        return self._thread is not None or self._pending is not None

    def wait(self, timeout_ms: Optional[int] = None) -> bool:
        """Block until the thread has ended, or for at most ``timeout_ms`` (its signals are still
        delivered later). True when it has ended."""
        thread = self._thread
        if thread is None:
            return True
        return thread.wait() if timeout_ms is None else thread.wait(timeout_ms)

    def shutdown(self, timeout_ms: Optional[int] = None) -> bool:
        """:meth:`stop`, then :meth:`wait`."""
        self.stop()
        return self.wait(timeout_ms)

    # ---------------------------------------------------------------- internals (GUI thread)
    def _launch(self, serial: int, compute: Callable, token: CancelToken) -> None:
        thread = _Thread(self.name, serial, compute, token)
        thread.reported.connect(self._on_reported)
        thread.ended.connect(self._on_ended)
        thread.finished.connect(self._on_thread_finished)
        self._thread = thread
        registry.job_started(self)
        thread.start()

    def _on_reported(self, serial: int, value) -> None:
        if serial == self._serial:
            self.reported.emit(value)

    def _on_ended(self, serial: int, outcome: str, value, message: str) -> None:
        if serial != self._serial:
            return  # superseded or forgotten
        self.state, self.value, self.ended_at = outcome, value, time.perf_counter()
        self._ending(outcome, value)
        if outcome == "finished":
            self.finished.emit(value)
        elif outcome == "cancelled":
            self.cancelled.emit(value)
        else:
            self.error = message
            self.failed.emit(message)

    def _ending(self, outcome: str, value) -> None:
        """Before the outcome's signal: what a subclass keeps of it."""

    def _on_thread_finished(self) -> None:
        registry.job_ended(self)
        self._thread.deleteLater()
        self._thread = None
        pending, self._pending = self._pending, None
        if pending is None:
            return
        serial, compute, token = pending
        if token.should_cancel():  # cancelled before it could start
            self._on_ended(serial, "cancelled", None, "")
        else:
            self._launch(serial, compute, token)


__all__ = ["Job", "CancelToken", "error_message"]
