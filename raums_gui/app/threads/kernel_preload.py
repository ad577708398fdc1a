"""Loading the compiled kernels in the background right after the window shows: a
:class:`~raums_gui.app.threads.jobs.Job`, once a process.

numba loads a kernel from its cache (or compiles it, when the cache misses) at the kernel's first
call, holding the interpreter lock for ~0.5 s of loading (a minute and more of compiling). Done on
the GUI thread before the window shows, or at the first run, it keeps the user waiting. So the
desktop application (:func:`raums_gui.app.application.run`) :func:`announce`-s the preload before
it builds the window, shows the window, and then :func:`start`-s it; the steps come from the
caller (``raums gui`` passes :func:`raums_gui.warmup.steps`: the application layer does not import
the warm-up). Meanwhile the views that need a kernel to draw (the 3D view's link frames) wait for
their step through :func:`when_ready` instead of loading it on the GUI thread.

The job's signals (GUI thread): ``stepDone(str name, int done, int total)``, ``compiling()`` —
the cache missed and numba compiles (the first start of an installation, or after a numba
upgrade or a kernel change), said once — and ``ready()`` when every step has been loaded (also
after a failure or a cancel: then whatever needs a kernel loads it on demand, as without a
preload). Without an announced preload (tests, scripts making the window) nothing waits.
"""
from __future__ import annotations

import importlib
from typing import Callable, Optional

from PySide6.QtCore import QObject, Signal

from ...problems.errors import Cancelled
from .jobs import CancelToken, Job

FRAMES = "frames"  # the step of the link-frame kernels the 3D view draws with
IMPORTS = "imports"  # the kernels' modules imported (by the job's thread, before its steps): the step the views wait for


def _steps_compute(make_steps: Callable[[], list], imports=()):
    """The compute: the modules ``imports`` imported first (what the GUI thread will need next:
    pyqtgraph's OpenGL side for the 3D view), then ``make_steps()`` (imported in the worker, off
    the GUI thread) gives [(name, fn), ...]; each ``fn()`` runs in turn, the token polled
    between steps."""

    def compute(token: CancelToken):
        from ...kernel_cache import on_first_compile

        for name in imports:
            importlib.import_module(name)
        on_first_compile(lambda: _tell_compiling())
        steps = make_steps()
        token.publish((IMPORTS, 0, len(steps)))  # Job.run imported the kernels' modules before this compute
        for done, (name, fn) in enumerate(steps, start=1):
            if token.should_cancel():
                raise Cancelled(None)
            fn()
            token.publish((name, done, len(steps)))
        return len(steps)

    return compute


class KernelPreload(Job):
    """The background load of the kernels (see the module docstring)."""

    stepDone = Signal(str, int, int)
    compiling = Signal()
    ready = Signal()

    def __init__(self, parent=None):
        super().__init__("kernel-preload", parent)
        self.done: set = set()  # the names of the steps loaded
        self.is_ready = False
        self.is_compiling = False
        self.reported.connect(self._on_report)
        self.finished.connect(lambda _value: self._end())
        self.failed.connect(lambda _message: self._end())
        self.cancelled.connect(lambda _value: self._end())

    def start_steps(self, make_steps: Callable[[], list], imports=()) -> None:
        self.start(_steps_compute(make_steps, imports))

    def step_ready(self, name: str) -> bool:
        return self.is_ready or name in self.done

    def _on_report(self, report) -> None:
        if report == "compiling":
            if not self.is_compiling:
                self.is_compiling = True
                self.compiling.emit()
            return
        name, done, total = report
        self.done.add(name)
        self.stepDone.emit(name, done, total)

    def _end(self) -> None:
        self.is_ready = True
        self.ready.emit()


_PRELOAD: dict = {"job": None}


def _tell_compiling() -> None:
    """numba starts compiling (in whichever thread): the GUI is told through the preload's token."""
    job = _PRELOAD["job"]
    if job is not None and job.token is not None:
        job.token.publish("compiling")


def announce(parent=None) -> KernelPreload:
    """A preload will start once the window shows: views wait for its steps from now on."""
    if _PRELOAD["job"] is None:
        _PRELOAD["job"] = KernelPreload(parent)
    return _PRELOAD["job"]


def preload() -> Optional[KernelPreload]:
    """The process's preload (None: never announced)."""
    return _PRELOAD["job"]


def start(make_steps: Callable[[], list], imports=()) -> KernelPreload:
    """Start the announced preload (announcing it if need be) on ``make_steps`` after importing
    ``imports`` (see :func:`_steps_compute`); once a process."""
    job = announce()
    if job.state == "idle":
        job.start_steps(make_steps, imports)
    return job


def is_ready(step: str = FRAMES) -> bool:
    """``step`` can be used on the GUI thread without waiting for its load: no preload was
    announced, or that step (or the whole preload) is done."""
    job = _PRELOAD["job"]
    return job is None or job.step_ready(step)


class _Waiter(QObject):
    """Calls ``fn()`` once the preload's ``step`` is ready; a child of the object that waits, so
    its connections end with it."""

    def __init__(self, job: KernelPreload, step: str, fn: Callable[[], None], context: QObject):
        super().__init__(context)
        self.job, self.step, self.fn = job, step, fn
        job.stepDone.connect(self.check)
        job.ready.connect(self.check)

    def check(self, *_) -> None:
        if self.fn is not None and self.job.step_ready(self.step):
            fn, self.fn = self.fn, None
            self.job.stepDone.disconnect(self.check)
            self.job.ready.disconnect(self.check)
            fn()


def when_ready(step: str, fn: Callable[[], None], context: QObject) -> bool:
    """Call ``fn()`` once ``step`` is ready: now when it is (returns True), else later on the GUI
    thread, unless ``context`` has been destroyed by then (returns False)."""
    if is_ready(step):
        fn()
        return True
    _Waiter(_PRELOAD["job"], step, fn, context)
    return False


__all__ = ["KernelPreload", "announce", "preload", "start", "is_ready", "when_ready", "FRAMES", "IMPORTS"]
