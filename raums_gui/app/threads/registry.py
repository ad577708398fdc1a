"""The one registry of work going on off the GUI thread, and :func:`shutdown` for closing.

Two kinds of entries, both with ``stop()`` (ask to end: cooperative, returns at once) and
``wait(timeout_ms) -> bool`` (block until the threads have ended):

- :class:`~raums_gui.app.threads.jobs.Job` objects, held (strongly: a running QThread must
  outlive its window) from the start of their thread to its end; :func:`running` lists them;
- services with threads of their own (the 3D view's mesh reader), held weakly from
  :func:`register` on: they end when they are no longer used, or at :func:`shutdown`.

:func:`shutdown` stops every entry first (they wind down in parallel), then waits for each; the
main window calls it when it closes, and the application's ``aboutToQuit`` once more.
"""
from __future__ import annotations

import weakref

_RUNNING: set = set()  # jobs whose thread runs
_SERVICES: "weakref.WeakSet" = weakref.WeakSet()
_HOOKED: set = set()  # ids of the applications whose aboutToQuit calls shutdown()


def running() -> list:
    """The jobs whose thread is running now."""
    return list(_RUNNING)


def register(service) -> None:
    """Have :func:`shutdown` stop and wait for ``service`` (held weakly)."""
    _SERVICES.add(service)
    _hook_quit()


def job_started(job) -> None:
    """Called by a job as its thread starts."""
    _RUNNING.add(job)
    _hook_quit()


def job_ended(job) -> None:
    """Called by a job once its thread has ended."""
    _RUNNING.discard(job)


def shutdown(timeout_ms=None, drop_outcomes: bool = False) -> bool:
    """Stop every job and service, then wait for their threads: until they have ended, or up to
    ``timeout_ms`` each. True when all have ended. Without a limit by default: a job can only be
    slow to stop inside one uninterruptible step (a kernel compiled at its first call, on a new
    machine), and a QThread destroyed while it runs aborts the process. ``drop_outcomes``: the
    jobs' outcomes are dropped too (no signal follows), for a window that is going — an outcome
    applied then would only start more work (analysis of a cancelled run) that the exit waits for."""
    jobs = list(_RUNNING)
    for j in jobs:
        if drop_outcomes:
            j.forget()
        else:
            j.stop()
    services = list(_SERVICES)
    for e in services:
        e.stop()
    return all([e.wait(timeout_ms) for e in jobs + services])


def _hook_quit() -> None:
    from PySide6.QtCore import QCoreApplication

    app = QCoreApplication.instance()
    if app is not None and id(app) not in _HOOKED:
        app.aboutToQuit.connect(shutdown)
        _HOOKED.add(id(app))
