"""Wiring of the analysis views into the main window.

:class:`AnalysisController` keeps the session's :class:`RunHistory` (a record per run the
dynamics panel finishes: ``runFinished``, with the scene snapshot the run used), hands each view
the run it is about, and does what the "Analysis" menu's actions ask (the menu is declared in
:mod:`raums_gui.app.actions.table`):

- torque terms, joint reactions and drive sizing follow the latest **inverse-dynamics** run (the
  latest forward run until there is one);
- energy and integrators follow the latest **forward-dynamics** run;
  (each view's ``follows``; its header says which: "Latest inverse-dynamics run: Run #2 · …");
- inner workings follow the run the results table shows, at the playback's sample;
- the run history lists every run (and compares two), with the scene it ran on.

A different scene (``document.sceneReset``: New, Open, Import URDF) empties the views: they follow
only the runs made since (the history keeps the earlier ones).

The views compute off the GUI thread in :class:`~raums_gui.app.threads.Job` objects; the
integrator comparison and the round trip can be cancelled (their views' Cancel buttons); closing the window cancels every job and waits
for it (:func:`raums_gui.app.threads.shutdown`). Every analysis plot exports itself as PNG or SVG ("Export…").

Each view is a dock widget, tabbed with the Results Plot under the 3D view. "Write Report…"
(``actionWriteReport``, also the drive view's "Report…") asks for a folder, proposing
``<scene>_report`` next to the scene's file
(:meth:`raums_gui.app.dialogs.service.Dialogs.choose_report_folder`; a new folder is created),
writes the HTML + CSV report of the open scene with :func:`raums_gui.analysis.build_report` —
what ``raums report`` writes — as a job, its stage shown as it goes, and opens report.html
when done (:meth:`~raums_gui.app.dialogs.service.Dialogs.open_document`).
"""
from __future__ import annotations

import os
from html import escape
from typing import Optional

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QObject, QTimer, QUrl, Signal
from PySide6.QtWidgets import QWidget

from ...dynamics import DEFAULT_METHOD
from .. import i18n
from ..dialogs.service import dialogs
from ..threads import Job
from .drive_sizing import DriveSizingView
from .energy import EnergyView
from .inner_workings import InnerWorkingsView
from .joint_reactions import JointReactionsView
from .run_history import RunHistory, RunHistoryView
from .torque_terms import TorqueTermsView

# (attribute, dock objectName, title, action objectName, menu text, shortcut, the action's tip); the
# title in the context "AnalysisViews", the menu text and the tip in "Actions" (actions/builder.py)
VIEWS = (
    ("terms", "torqueTermsDock", QT_TRANSLATE_NOOP("AnalysisViews", "Torque Terms"), "actionShowTorqueTerms",
     QT_TRANSLATE_NOOP("Actions", "&Torque Terms"), "Ctrl+1", QT_TRANSLATE_NOOP("Actions", "Show the Torque Terms view")),
    ("reactions", "jointReactionsDock", QT_TRANSLATE_NOOP("AnalysisViews", "Joint Reactions"), "actionShowJointReactions",
     QT_TRANSLATE_NOOP("Actions", "Joint &Reactions"), "Ctrl+2",
     QT_TRANSLATE_NOOP("Actions", "Show the Joint Reactions view")),
    ("drives", "driveSizingDock", QT_TRANSLATE_NOOP("AnalysisViews", "Drive Sizing"), "actionShowDriveSizing",
     QT_TRANSLATE_NOOP("Actions", "&Drive Sizing"), "Ctrl+3", QT_TRANSLATE_NOOP("Actions", "Show the Drive Sizing view")),
    ("energy", "energyDock", QT_TRANSLATE_NOOP("AnalysisViews", "Energy and Integrators"), "actionShowEnergy",
     QT_TRANSLATE_NOOP("Actions", "&Energy and Integrators"), "Ctrl+4",
     QT_TRANSLATE_NOOP("Actions", "Show the Energy and Integrators view")),
    ("inner", "innerWorkingsDock", QT_TRANSLATE_NOOP("AnalysisViews", "Inner Workings"), "actionShowInnerWorkings",
     QT_TRANSLATE_NOOP("Actions", "&Inner Workings"), "Ctrl+5",
     QT_TRANSLATE_NOOP("Actions", "Show the Inner Workings view")),
    ("runs", "runHistoryDock", QT_TRANSLATE_NOOP("AnalysisViews", "Run History"), "actionShowRunHistory",
     QT_TRANSLATE_NOOP("Actions", "Run &History"), "Ctrl+6", QT_TRANSLATE_NOOP("Actions", "Show the Run History view")),
)


REPORT_TICK_MS = 200  # how often the report's stage is shown while it is written
# the stages build_report names as it goes, as the GUI shows them
STAGES = {"inverse dynamics": QT_TRANSLATE_NOOP("AnalysisController", "inverse dynamics"),
          "forward dynamics": QT_TRANSLATE_NOOP("AnalysisController", "forward dynamics"),
          "integrator comparison": QT_TRANSLATE_NOOP("AnalysisController", "integrator comparison"),
          "torque terms and reactions": QT_TRANSLATE_NOOP("AnalysisController", "torque terms and reactions"),
          "cross-check": QT_TRANSLATE_NOOP("AnalysisController", "cross-check"),
          "round trip": QT_TRANSLATE_NOOP("AnalysisController", "round trip")}


def _report_job(scene, folder, method, envelope, language, token):
    """The report of ``scene`` in ``language`` written into ``folder``: (paths, warnings). The stage
    under way is left in ``token.text``."""
    from ...analysis import build_report

    report = build_report(scene, method=method, envelope=envelope, should_cancel=token.should_cancel,
                          on_progress=lambda stage: token.on_progress(0.0, stage), language=language)
    token.on_progress(0.0, QCoreApplication.translate("AnalysisController", "writing the files"))
    paths = report.write(folder)
    return paths, list(report.warnings)


class AnalysisController(QObject):
    """The analysis side of the main window (see the module docstring)."""

    reportWritten = Signal(list)  # the paths written
    reportFailed = Signal(str)

    def __init__(self, window, panel, document, deferred: bool = False):
        super().__init__(window)
        self.window = window
        self.panel = panel
        self.document = document
        self.history = RunHistory(self)
        self.built: list = []  # the attributes of the views made so far (VIEWS order)
        self.docks: dict = {}
        self.first_run = 1  # the number of the open scene's first run: the views follow no earlier one
        self.report_paths: list = []
        self.report_error: Optional[str] = None
        self.report_runner = Job("report", self)
        self.report_runner.finished.connect(self._on_report)
        self.report_runner.failed.connect(self._on_report_failed)
        self.report_runner.cancelled.connect(self._on_report_cancelled)
        self.report_folder: Optional[str] = None
        self._report_timer = QTimer(self)
        self._report_timer.setInterval(REPORT_TICK_MS)
        self._report_timer.timeout.connect(self._show_report_stage)
        if not deferred:
            self.ensure_views()

        finished = getattr(panel, "runFinished", None)
        if finished is not None:
            finished.connect(self.on_run_finished)
        playback = getattr(panel, "playback", None)
        if playback is not None:
            playback.frameChanged.connect(self.on_frame)
        document.sceneReset.connect(self.on_scene_reset)

    # ---------------------------------------------------------------- window parts
    def _make_view(self, attr: str) -> None:
        view = {"terms": TorqueTermsView, "reactions": JointReactionsView, "drives": DriveSizingView,
                "energy": EnergyView, "inner": InnerWorkingsView}.get(attr)
        view = view() if view is not None else RunHistoryView(self.history)
        setattr(self, attr, view)
        self.built.append(attr)
        if attr == "drives":
            view.reportRequested.connect(lambda: self.write_report())
        if attr in self.docks:
            self.docks[attr].setWidget(view)

    def views_ready(self) -> bool:
        return len(self.built) == len(VIEWS)

    def ensure_views(self) -> None:
        """Make the views not made yet (a window made with ``deferred`` makes them after it shows:
        :meth:`make_views_later`), and give them their runs."""
        if self.views_ready():
            return
        for attr, *_ in VIEWS:
            if attr not in self.built:
                self._make_view(attr)
        self.route()

    def make_views_later(self, then=None) -> None:
        """Make the views one an event-loop turn (the window stays responsive), then call ``then()``."""
        missing = [attr for attr, *_ in VIEWS if attr not in self.built]
        if not missing:
            self.route()
            if then is not None:
                then()
            return
        self._make_view(missing[0])
        QTimer.singleShot(0, lambda: self.make_views_later(then))

    def make_docks(self, make_dock) -> list:
        """The views as dock widgets (``make_dock(name, title, widget)`` of the main window; an
        empty widget stands in for a view not made yet)."""
        for attr, name, title, *_ in VIEWS:
            self.docks[attr] = make_dock(name, QCoreApplication.translate("AnalysisViews", title),
                                         getattr(self, attr) if attr in self.built else QWidget())
        return list(self.docks.values())

    def show_view(self, attr: str) -> None:
        self.ensure_views()
        d = self.docks.get(attr)
        if d is not None:
            d.show()
            d.raise_()

    # ---------------------------------------------------------------- runs
    def on_run_finished(self, table=None) -> None:
        if table is None or getattr(table, "n_rows", 0) == 0:
            return
        scene = getattr(self.panel, "last_scene", None)
        if scene is None:
            scene = self.document.snapshot()
        self.history.add(table, scene, getattr(self.panel, "last_run_seconds", None))
        self.route()

    def on_scene_reset(self) -> None:
        """A different scene was loaded: the views show none of the earlier runs (their jobs are
        dropped); the history keeps them."""
        self.first_run = self.history.next_number
        if not self.views_ready():
            return  # the views, made later, follow the runs from here on
        self.route()
        self.inner.set_record(None)

    def route(self) -> None:
        """Give every view the run it follows (see the module docstring)."""
        if not self.views_ready():
            self.ensure_views()  # a run ended before they were all made: made now (route() again)
            return
        h, since = self.history, self.first_run
        for view in (self.terms, self.reactions, self.drives, self.energy):  # each by its ``follows``
            record = h.latest(view.follows, since)
            if record is None and view.follows == "inverse-dynamics":
                record = h.latest("forward-dynamics", since)
            if view.record is not record:
                view.set_record(record)
        latest = h.latest(since=since)
        if latest is not None and self.inner.record is not latest:
            playback = getattr(self.panel, "playback", None)
            row = playback.row if playback is not None and getattr(playback, "_table", None) is latest.table else None
            self.inner.set_record(latest, row)

    def on_frame(self, row: int) -> None:
        if not self.views_ready():
            return
        rec = self.inner.record
        playback = getattr(self.panel, "playback", None)
        if rec is not None and playback is not None and getattr(playback, "_table", None) is rec.table:
            self.inner.set_row(row)

    # ---------------------------------------------------------------- actions
    def compare_integrators(self) -> bool:
        self.show_view("energy")  # (the views made, if need be)
        rec = self.energy.record
        scene = rec.scene if rec is not None else self.document.snapshot()
        method = rec.method if rec is not None else self._method()
        return self.energy.compare_integrators(scene, method)

    def compute_round_trip(self) -> bool:
        self.show_view("inner")
        if not self.inner.compute_round_trip():
            self._message(self.tr("The round trip needs a run of a scene with a motion: run inverse dynamics first"))
            return False
        return True

    def _method(self) -> str:
        f = getattr(self.panel, "_method", None)
        return f() if callable(f) else DEFAULT_METHOD

    def _message(self, text: str, ms: int = 8000) -> None:
        sb = self.window.statusBar() if hasattr(self.window, "statusBar") else None
        if sb is not None:
            sb.showMessage(text, ms)

    def write_report(self, folder: Optional[str] = None) -> bool:
        """Write report.html and its CSV tables for the open scene into ``folder`` (asked for when None)."""
        if self.report_runner.is_busy():
            self._message(self.tr("A report is being written already"))
            return False
        doc = self.document
        if folder is None:
            folder = dialogs.choose_report_folder(self.window, self.proposed_report_folder())
            if not folder:
                return False
        folder = os.fspath(folder)
        cannot = self.tr("Cannot write the report")
        if os.path.exists(folder) and not os.path.isdir(folder):
            dialogs.error(self.window, cannot, self.tr("%1: exists and is not a folder").replace("%1", folder))
            return False
        errors = doc.errors()
        if errors:
            dialogs.error(self.window, cannot, self.tr("The scene has errors:") + "\n"
                          + "\n".join(i18n.finding_text(f) for f in errors[:10]))
            return False
        scene = doc.snapshot()
        if scene.motion is None and scene.simulation is None:
            dialogs.error(self.window, cannot,
                          self.tr("The report needs a motion (inverse dynamics) or a simulation (forward dynamics)."))
            return False
        try:
            os.makedirs(folder, exist_ok=True)  # a new folder is made now: a refusal shows before the work
        except OSError as e:
            dialogs.error(self.window, cannot, f"{folder}: {e.strerror or e}")
            return False
        self.ensure_views()
        self.report_paths, self.report_error, self.report_folder = [], None, folder
        self._report_enabled(False)
        method, envelope = self._method(), self.drives.envelope
        language = i18n.language()  # the report speaks the interface's language
        self.report_runner.start(lambda token: _report_job(scene, folder, method, envelope, language, token))
        self._show_report_stage()
        self._report_timer.start()
        return True

    def proposed_report_folder(self) -> str:
        """Where Write Report… proposes the report: ``<scene>_report`` next to the scene's file
        (a new scene: in the home folder)."""
        doc = self.document
        base = os.path.dirname(doc.path) if doc.path else os.path.expanduser("~")
        stem = os.path.splitext(os.path.basename(doc.path))[0] if doc.path else "scene"
        return os.path.join(base, f"{stem}_report")

    def _show_report_stage(self) -> None:
        """The report's progress: the stage under way, in the drive view and the status bar."""
        token = self.report_runner.token
        stage = token.text if token is not None and token.text else self.tr("starting")
        stage = self.tr(STAGES[stage]) if stage in STAGES else stage
        text = self.tr("Writing the report into %1: %2…").replace("%1", self.report_folder or "").replace("%2", stage)
        self.drives.set_report_status(escape(text), "info")
        self._message(text, 0)

    def report_busy(self) -> bool:
        return self.report_runner.is_busy()

    def _report_enabled(self, enabled: bool) -> None:
        """Both ways to start a report: Analysis → Write Report… and the drive view's button."""
        self.window.actionWriteReport.setEnabled(enabled)
        self.drives.report_button.setEnabled(enabled)

    def _report_done(self):
        self._report_timer.stop()
        self._report_enabled(True)

    def _on_report(self, result):
        paths, warnings = result
        self._report_done()
        self.report_paths = paths
        html = next((p for p in paths if p.endswith(".html")), paths[-1] if paths else "")
        url = QUrl.fromLocalFile(html).toString()
        others = ", ".join(os.path.basename(p) for p in paths if p != html)
        text = self.tr("Report written: %1").replace("%1", f"<a href='{url}'>{escape(html)}</a>")
        if others:
            text += " " + self.tr("with %1").replace("%1", escape(others))
        if warnings:
            text += " — " + self.tr("%n warning(s) in it", "", len(warnings))
        self.drives.set_report_status(text, "ok")
        self._message(self.tr("Report written: %1").replace("%1", html), 10000)
        if html:
            dialogs.open_document(self.window, html)
        self.reportWritten.emit(paths)

    def _on_report_cancelled(self, _partial=None):
        self._report_done()
        self.drives.set_report_status(self.tr("The report was cancelled."), "info")

    def _on_report_failed(self, message):
        self._report_done()
        self.report_error = message
        first = message.strip().splitlines()[0] if message.strip() else self.tr("the report failed")
        failed = self.tr("The report failed: %1")
        self.drives.set_report_status(failed.replace("%1", escape(first)), "error")
        self._message(failed.replace("%1", first), 10000)
        dialogs.error(self.window, self.tr("Cannot write the report"), message)
        self.reportFailed.emit(message)

    # ---------------------------------------------------------------- jobs
    def jobs(self) -> list:
        """The jobs of the analysis side (the report's and the views' made so far)."""
        jobs = [self.report_runner]
        for attr in self.built:
            view = getattr(self, attr)
            jobs += [j for j in (getattr(view, name, None) for name in ("runner", "compare", "cross_runner", "rt_job"))
                     if isinstance(j, Job)]
        return jobs

    def busy(self) -> bool:
        return any(j.is_busy() for j in self.jobs())


__all__ = ["AnalysisController", "VIEWS"]
