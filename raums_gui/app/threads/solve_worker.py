"""Running a problem (:func:`raums_gui.problems.runner.solve`) off the GUI thread: a
:class:`~raums_gui.app.threads.jobs.Job`.

:meth:`SolveWorker.start` takes a snapshot of the scene (``document.snapshot()``, on the GUI
thread, so later edits do not touch the run) and runs ``solve`` on it in the job's thread. On
the GUI thread it emits

- ``progress(float)``: fraction done, 0..1;
- ``partial(object table, int rows)``: the growing :class:`ResultTable` and the number of rows
  that are complete (read only ``rows`` rows: the table may already hold more);
- ``finished(object table)``, ``failed(str message)``, ``cancelled(object table)``: exactly one
  of them ends every run (a ``partial`` with the table's last rows comes first).

``progress`` and ``partial`` are throttled to at most :data:`MAX_RATE` emissions a second each
(the first chunk and the last are always reported). :meth:`cancel` sets the token the runner
polls between chunks (~1/30 s of work each), so a cancel lands well within a second. The numba
kernels release the interpreter lock, so the GUI thread stays responsive.
"""
from __future__ import annotations

import time
from typing import Optional

from PySide6.QtCore import Signal

from ...dynamics import DEFAULT_METHOD
from .jobs import CancelToken, Job

MAX_RATE = 30.0  # signals a second, at most, for progress and for partial


def _solve_compute(scene, problem: str, method: str, min_interval: float):
    """The compute of a run: ``solve`` publishing (table, rows, fraction) at most every
    ``min_interval`` s (and the last chunk)."""
    last = [-1.0]

    def on_chunk(token: CancelToken, table, fraction: float) -> None:
        now = time.perf_counter()
        if fraction >= 1.0 or last[0] < 0 or now - last[0] >= min_interval:
            last[0] = now
            token.publish((table, int(table.n_rows), float(fraction)))

    def compute(token: CancelToken):
        from ...problems.runner import solve  # the kernels: loaded off the GUI thread

        return solve(scene, problem, method, on_chunk=lambda table, f: on_chunk(token, table, f),
                     should_cancel=token.should_cancel)

    return compute


class SolveWorker(Job):
    """One run of ``solve`` in a worker thread (see the module docstring)."""

    progress = Signal(float)
    partial = Signal(object, int)

    def __init__(self, parent=None, max_rate: float = MAX_RATE):
        super().__init__("solve", parent)
        self.min_interval = 1.0 / max_rate
        self.table = None  # the latest table (partial while running)
        self.rows = 0  # rows reported so far
        self.problem = None
        self.method = None
        self.scene = None  # the snapshot the run works on (the analysis views read it)
        self.reported.connect(self._on_report)

    @property
    def outcome(self) -> Optional[str]:
        """"finished", "failed" or "cancelled" once the run has ended, else None."""
        return None if self.state in ("idle", "running", "cancelling") else self.state

    def start(self, document_or_scene, problem: str, method: str = DEFAULT_METHOD) -> None:
        """Run ``problem`` on a snapshot of the document's scene (or on a copy of a scene)."""
        if self.is_running():
            raise RuntimeError("a run is already going")
        scene = document_or_scene.snapshot() if hasattr(document_or_scene, "snapshot") else document_or_scene.copy()
        self.problem, self.method, self.scene = problem, method, scene
        self.table, self.rows = None, 0
        self.name = f"solve-{problem}"
        super().start(_solve_compute(scene, problem, method, self.min_interval))

    def _on_report(self, report) -> None:
        table, rows, fraction = report
        self._show_rows(table, rows)
        if self.is_running():
            self.progress.emit(fraction)

    def _show_rows(self, table, rows: int) -> None:
        if table is not self.table:
            self.table, self.rows = table, rows
        else:
            self.rows = max(self.rows, rows)
        self.partial.emit(table, self.rows)

    def _ending(self, outcome: str, value) -> None:
        if value is not None:  # the table: complete, or as far as the run went
            self._show_rows(value, int(value.n_rows))
        if outcome == "finished":
            self.progress.emit(1.0)


__all__ = ["SolveWorker", "MAX_RATE"]
