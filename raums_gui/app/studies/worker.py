"""A study run as a :class:`~raums_gui.app.threads.jobs.Job`: the study is prepared on the GUI
thread (from a snapshot of the scene), :func:`raums_gui.studies.run_study` runs in the job's
thread, and on the GUI thread :class:`StudyWorker` emits

- ``progress(int done, int total)``: variants done (of this round);
- ``batch(int round, int start, object results)``: a batch of engine.VariantResult, variants
  ``start`` …, as it comes back (in any order; ``round`` counts the drive-mass re-selection);
- then the Job's ``finished(StudyResult)``, ``cancelled(None)`` or ``failed(message)``.

Cancel: the runners poll the token at least every 0.2 s and cancel the pending batches (Dask
futures too); a batch already running in a pool process is left to finish unobserved.
"""
from __future__ import annotations

from PySide6.QtCore import Signal

from ...studies.study import run_study
from ..threads import Job


def _study_compute(study, scheduler, workers, drive_masses):
    def compute(token):
        try:
            return run_study(study, scheduler=scheduler, workers=workers, drive_masses=drive_masses,
                             on_progress=lambda done, total: token.publish(("progress", done, total)),
                             should_cancel=token.should_cancel,
                             on_results=lambda round_, start, results: token.publish(("batch", round_, start, results)))
        except OSError as e:  # no scheduler at that address, or a pool that could not start
            raise ValueError(f"{scheduler or 'this machine'}: {e}") from None

    return compute


class StudyWorker(Job):
    progress = Signal(int, int)
    batch = Signal(int, int, object)

    def __init__(self, parent=None):
        super().__init__("study", parent)
        self.reported.connect(self._on_report)

    def start_study(self, study, scheduler=None, workers=1, drive_masses=False) -> None:
        """Run the prepared ``study`` on ``scheduler`` (a Dask address) or on ``workers`` local workers."""
        if self.is_running():
            raise RuntimeError("a study is already running")
        self.start(_study_compute(study, scheduler, workers, drive_masses))

    def _on_report(self, report) -> None:
        if report[0] == "progress":
            self.progress.emit(report[1], report[2])
        else:
            self.batch.emit(report[1], report[2], report[3])


__all__ = ["StudyWorker"]
