"""Work off the GUI thread, one mechanism for all of it: snapshot on the GUI thread, compute in
a worker thread (on plain data, never widgets), apply on the GUI thread; cancellable; stopped
and waited for when the window closes.

- :mod:`.jobs`: :class:`Job` (one compute at a time, the latest start wins) and its
  :class:`CancelToken`;
- :mod:`.registry`: the jobs running (:func:`running`), other threads' owners
  (:func:`register`), and :func:`shutdown`;
- :mod:`.solve_worker`: :class:`~.solve_worker.SolveWorker`, a run of a problem.
"""
from .jobs import CancelToken, Job
from .registry import register, running, shutdown

__all__ = ["Job", "CancelToken", "register", "running", "shutdown"]
