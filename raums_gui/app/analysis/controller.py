"""Wiring of the analysis views into the main window (issue #6).

:class:`AnalysisController` keeps the session's :class:`RunHistory` (a record per run the
dynamics panel finishes: ``runFinished``, with the scene snapshot the run used), hands each view
the run it is about, and owns the "Analysis" menu's actions:

- torque terms, joint reactions and drive sizing follow the latest **inverse-dynamics** run (the
  latest forward run until there is one);
- energy and integrators follow the latest **forward-dynamics** run;
- inner workings follow the run the results table shows, at the playback's sample;
- the run history lists every run (and compares two).

The views compute off the GUI thread in :class:`~raums_gui.app.threads.Job` objects; the
integrator comparison and the round trip can be cancelled (their views' Cancel buttons); closing the window cancels every job and waits
for it (:func:`raums_gui.app.threads.shutdown`). Every analysis plot exports itself as PNG or SVG ("Export…").

Each view is a dock widget, tabbed with the Results Plot under the 3D view. "Write Report…"
(``actionWriteReport``, also the drive view's "Report…") asks for a folder
(:meth:`raums_gui.app.dialogs.service.Dialogs.choose_report_folder`) and writes the HTML + CSV report of
the open scene with :func:`raums_gui.analysis.build_report` — what ``raums report`` writes — in
a worker thread.
"""
from __future__ import annotations

import gc
import os
import time
from html import escape
from typing import Optional

from PySide6.QtCore import QObject, QTimer, QUrl, Signal
from PySide6.QtGui import QAction, QKeySequence

from ..dialogs.service import dialogs
from ..threads import Job, running
from .drive_sizing import DriveSizingView
from .energy import EnergyView
from .inner_workings import InnerWorkingsView
from .joint_reactions import JointReactionsView
from .run_history import RunHistory, RunHistoryView
from .torque_terms import TorqueTermsView

# (attribute, dock objectName, title, action objectName, menu text, shortcut)
VIEWS = (
    ("terms", "torqueTermsDock", "Torque Terms", "actionShowTorqueTerms", "&Torque Terms", "Ctrl+1"),
    ("reactions", "jointReactionsDock", "Joint Reactions", "actionShowJointReactions", "Joint &Reactions", "Ctrl+2"),
    ("drives", "driveSizingDock", "Drive Sizing", "actionShowDriveSizing", "&Drive Sizing", "Ctrl+3"),
    ("energy", "energyDock", "Energy and Integrators", "actionShowEnergy", "&Energy and Integrators", "Ctrl+4"),
    ("inner", "innerWorkingsDock", "Inner Workings", "actionShowInnerWorkings", "&Inner Workings", "Ctrl+5"),
    ("runs", "runHistoryDock", "Run History", "actionShowRunHistory", "Run &History", "Ctrl+6"),
)


class GuiThreadCollector(QObject):
    """Python's cyclic garbage collector on the GUI thread only: automatic collection off, a
    timer every :attr:`INTERVAL_MS` collects as the interpreter would (young generations past
    their thresholds), full collections at most every :attr:`FULL_EVERY_S` and not while a run
    or an analysis job is going (they pause the GUI; the automatic ones took up to a second
    in the test session).

    Why: the analysis jobs (and the solver) run Python in worker threads; an automatic
    collection that starts there deletes the Qt objects of unreachable cycles (closed windows,
    cleared plot items) in that thread. When the GUI thread deletes Qt objects at the same
    time, each waits for the other for good — the worker in ~QObject for the interpreter lock,
    the GUI thread in ~QAction for Qt's lock the worker holds (seen in the offscreen tests).
    pyqtgraph's ``GarbageCollector`` does the same with a 0.5 s timer, whose young collections
    grow to 50 ms and more here."""

    INTERVAL_MS = 50
    FULL_EVERY_S = 30.0

    def __init__(self, parent=None):
        super().__init__(parent)
        self.threshold = gc.get_threshold()
        self.last_full = time.monotonic()
        gc.disable()
        self.timer = QTimer(self)
        self.timer.setInterval(self.INTERVAL_MS)
        self.timer.timeout.connect(self.check)
        self.timer.start()

    def check(self) -> None:
        (c0, c1, c2), (t0, t1, t2) = gc.get_count(), self.threshold
        if c0 <= t0:
            return
        generation = 0
        if c1 >= t1:
            generation = 1
            if c2 >= t2 and time.monotonic() - self.last_full >= self.FULL_EVERY_S and not running():
                generation = 2
        gc.collect(generation)
        if generation == 2:
            self.last_full = time.monotonic()


_GC: dict = {"collector": None}


def collect_garbage_on_gui_thread() -> GuiThreadCollector:
    """Install the :class:`GuiThreadCollector` (once; it lives as long as the application)."""
    if _GC["collector"] is None:
        from PySide6.QtCore import QCoreApplication

        _GC["collector"] = GuiThreadCollector(QCoreApplication.instance())
    return _GC["collector"]


def _report_job(scene, folder, method, envelope, should_cancel):
    from ...analysis import build_report

    report = build_report(scene, method=method, envelope=envelope, should_cancel=should_cancel)
    paths = report.write(folder)
    return paths, list(report.warnings)


class AnalysisController(QObject):
    """The analysis side of the main window (see the module docstring)."""

    reportWritten = Signal(list)  # the paths written
    reportFailed = Signal(str)

    def __init__(self, window, panel, document):
        super().__init__(window)
        collect_garbage_on_gui_thread()
        self.window = window
        self.panel = panel
        self.document = document
        self.history = RunHistory(self)
        self.terms = TorqueTermsView()
        self.reactions = JointReactionsView()
        self.drives = DriveSizingView()
        self.energy = EnergyView()
        self.inner = InnerWorkingsView()
        self.runs = RunHistoryView(self.history)
        self.docks: dict = {}
        self.actions: dict = {}
        self.report_paths: list = []
        self.report_error: Optional[str] = None
        self.report_runner = Job("report", self)
        self.report_runner.finished.connect(self._on_report)
        self.report_runner.failed.connect(self._on_report_failed)
        self.report_runner.cancelled.connect(self._on_report_cancelled)
        self.drives.reportRequested.connect(lambda: self.write_report())

        finished = getattr(panel, "runFinished", None)
        if finished is not None:
            finished.connect(self.on_run_finished)
        playback = getattr(panel, "playback", None)
        if playback is not None:
            playback.frameChanged.connect(self.on_frame)

    # ---------------------------------------------------------------- window parts
    def make_docks(self, make_dock) -> list:
        """The views as dock widgets (``make_dock(name, title, widget)`` of the main window)."""
        for attr, name, title, *_ in VIEWS:
            self.docks[attr] = make_dock(name, title, getattr(self, attr))
        return list(self.docks.values())

    def make_actions(self) -> dict:
        w = self.window
        for attr, _name, title, action_name, text, shortcut in VIEWS:
            a = QAction(text, w)
            a.setObjectName(action_name)
            a.setShortcut(QKeySequence(shortcut))
            a.setStatusTip(f"Show the {title} view")
            a.triggered.connect(lambda _c=False, attr=attr: self.show_view(attr))
            w.addAction(a)
            self.actions[attr] = a

        def act(name, text, tip, slot):
            a = QAction(text, w)
            a.setObjectName(name)
            a.setStatusTip(tip)
            a.setToolTip(tip)
            a.triggered.connect(lambda _c=False: slot())
            w.addAction(a)
            self.actions[name] = a
            return a

        act("actionCompareIntegrators", "&Compare Integrators",
            "Rerun the simulation with other integrators and steps, and compare (in the background)",
            self.compare_integrators)
        act("actionRoundTrip", "Compute Round &Trip",
            "Recover the motion from its own computed torques by a forward simulation, and show the error",
            self.compute_round_trip)
        act("actionWriteReport", "Write &Report…",
            "Write the engineering report of the scene (HTML with charts, and CSV tables) into a folder",
            self.write_report)
        return self.actions

    def fill_menu(self, menu) -> None:
        for attr, *_ in VIEWS:
            menu.addAction(self.actions[attr])
        menu.addSeparator()
        for name in ("actionCompareIntegrators", "actionRoundTrip"):
            menu.addAction(self.actions[name])
        menu.addSeparator()
        menu.addAction(self.actions["actionWriteReport"])

    def show_view(self, attr: str) -> None:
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

    def route(self) -> None:
        """Give every view the run it follows (see the module docstring)."""
        h = self.history
        sized = h.latest("inverse-dynamics") or h.latest("forward-dynamics")
        for view in (self.terms, self.reactions, self.drives):
            if view.record is not sized:
                view.set_record(sized)
        forward = h.latest("forward-dynamics")
        if self.energy.record is not forward:
            self.energy.set_record(forward)
        latest = h.latest()
        if latest is not None and self.inner.record is not latest:
            playback = getattr(self.panel, "playback", None)
            row = playback.row if playback is not None and getattr(playback, "_table", None) is latest.table else None
            self.inner.set_record(latest, row)

    def on_frame(self, row: int) -> None:
        rec = self.inner.record
        playback = getattr(self.panel, "playback", None)
        if rec is not None and playback is not None and getattr(playback, "_table", None) is rec.table:
            self.inner.set_row(row)

    # ---------------------------------------------------------------- actions
    def compare_integrators(self) -> bool:
        self.show_view("energy")
        rec = self.energy.record
        scene = rec.scene if rec is not None else self.document.snapshot()
        method = rec.method if rec is not None else self._method()
        return self.energy.compare_integrators(scene, method)

    def compute_round_trip(self) -> bool:
        self.show_view("inner")
        if not self.inner.compute_round_trip():
            self._message("The round trip needs a run of a scene with a motion: run inverse dynamics first")
            return False
        return True

    def _method(self) -> str:
        f = getattr(self.panel, "_method", None)
        return f() if callable(f) else "lagrange-euler"

    def _message(self, text: str, ms: int = 8000) -> None:
        sb = self.window.statusBar() if hasattr(self.window, "statusBar") else None
        if sb is not None:
            sb.showMessage(text, ms)

    def write_report(self, folder: Optional[str] = None) -> bool:
        """Write report.html and its CSV tables for the open scene into ``folder`` (asked for when None)."""
        if self.report_runner.is_busy():
            self._message("A report is being written already")
            return False
        doc = self.document
        if folder is None:
            base = os.path.dirname(doc.path) if doc.path else os.path.expanduser("~")
            stem = os.path.splitext(os.path.basename(doc.path))[0] if doc.path else "scene"
            folder = dialogs.choose_report_folder(self.window, os.path.join(base, f"{stem}_report"))
            if not folder:
                return False
        folder = os.fspath(folder)
        if os.path.exists(folder) and not os.path.isdir(folder):
            dialogs.error(self.window, "Cannot write the report", f"{folder}: exists and is not a folder")
            return False
        errors = doc.errors()
        if errors:
            dialogs.error(self.window, "Cannot write the report", "The scene has errors:\n"
                          + "\n".join(str(f) for f in errors[:10]))
            return False
        scene = doc.snapshot()
        if scene.motion is None and scene.simulation is None:
            dialogs.error(self.window, "Cannot write the report",
                          "The report needs a motion (inverse dynamics) or a simulation (forward dynamics).")
            return False
        self.report_paths, self.report_error = [], None
        self.drives.set_report_status(f"Writing the report into {escape(folder)}…", "info")
        self._message(f"Writing the report into {folder}…", 0)
        if "actionWriteReport" in self.actions:
            self.actions["actionWriteReport"].setEnabled(False)
        self.drives.report_button.setEnabled(False)
        method, envelope = self._method(), self.drives.envelope
        self.report_runner.start(lambda token: _report_job(scene, folder, method, envelope, token.should_cancel))
        return True

    def report_busy(self) -> bool:
        return self.report_runner.is_busy()

    def _report_done(self):
        if "actionWriteReport" in self.actions:
            self.actions["actionWriteReport"].setEnabled(True)
        self.drives.report_button.setEnabled(True)

    def _on_report(self, result):
        paths, warnings = result
        self._report_done()
        self.report_paths = paths
        html = next((p for p in paths if p.endswith(".html")), paths[-1] if paths else "")
        url = QUrl.fromLocalFile(html).toString()
        others = ", ".join(os.path.basename(p) for p in paths if p != html)
        text = (f"Report written: <a href='{url}'>{escape(html)}</a>" + (f" with {escape(others)}" if others else "")
                + (f" — {len(warnings)} warning{'s' if len(warnings) != 1 else ''} in it" if warnings else ""))
        self.drives.set_report_status(text, "ok")
        self._message(f"Report written: {html}", 10000)
        self.reportWritten.emit(paths)

    def _on_report_cancelled(self, _partial=None):
        self._report_done()
        self.drives.set_report_status("The report was cancelled.", "info")

    def _on_report_failed(self, message):
        self._report_done()
        self.report_error = message
        first = message.strip().splitlines()[0] if message.strip() else "the report failed"
        self.drives.set_report_status(f"The report failed: {escape(first)}", "error")
        self._message(f"The report failed: {first}", 10000)
        dialogs.error(self.window, "Cannot write the report", message)
        self.reportFailed.emit(message)

    # ---------------------------------------------------------------- jobs
    def jobs(self) -> list:
        """The jobs of the analysis side (the report's and the views')."""
        e, inner = self.energy, self.inner
        return [self.report_runner, self.terms.runner, self.reactions.runner, self.drives.runner, e.runner,
                e.compare, inner.runner, inner.cross_runner, inner.rt_job, self.runs.runner]

    def busy(self) -> bool:
        return any(j.is_busy() for j in self.jobs())


__all__ = ["AnalysisController", "VIEWS"]
