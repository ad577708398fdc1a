"""The dynamics panel: choose a problem and a method, edit its inputs, run it, watch it fill.

The two problems of RAUMS (``problemSelector``):

- "Inverse dynamics — direct problem (RAUMS)" (``"inverse-dynamics"``): the drive forces that
  produce the scene's *motion*;
- "Forward dynamics — inverse problem (RAUMS)" (``"forward-dynamics"``): the motion under the
  *simulation*'s drive torques.

The inputs (the motion, the simulation) are fields of :mod:`raums_gui.app.widgets.fields`, bound
to the scene through :class:`~raums_gui.model.edits.InputBinding`: every edit is validated by
the document like a property edit (:meth:`SceneDocument.apply_edit`), and a value the scene
cannot take (a zero step, a negative duration) is refused with the validator's message under
the field. ``runButton`` runs the selected problem on a snapshot of the open scene in a worker
thread (:class:`~raums_gui.app.threads.solve_worker.SolveWorker`); it is disabled while the run
lasts, ``cancelButton`` stops it. Results stream into the views given to
:meth:`DynamicsPanel.attach_results`; the :class:`~raums_gui.app.widgets.playback.PlaybackBar`
at the bottom plays the motion back in the viewport given to :meth:`DynamicsPanel.attach_viewport`.

A via-point or table motion is edited in a grid
(:class:`~raums_gui.app.widgets.motion_table.MotionTableEditor`); switching the motion's type to
one of them samples the motion it was (:mod:`raums_gui.problems.motion_samples`).
"""
from __future__ import annotations

import os
import time
from typing import Optional

import numpy as np
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QLocale, Qt, QTimer, Signal
from PySide6.QtWidgets import (
    QComboBox,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QMessageBox,
    QProgressBar,
    QPushButton,
    QScrollArea,
    QSizePolicy,
    QVBoxLayout,
    QWidget,
)

from ...dynamics import METHOD_LABELS
from ...model.components import INTEGRATORS, MOTION_TYPES, ON_CONTACT, TORQUE_TYPES
from ...model.edits import POINT_TO_POINT, AttrChange, InputBinding
from ...model.motion_grid import GRID_MOTIONS
from ...problems.motion_samples import motion_type_changes
from ..i18n import note_text, number
from ..widgets.elided import ElidedComboBox, SectionBox
from ..widgets.fields import CheckEdit, ChoiceEdit, FieldForm, FieldRow, NumberEdit, VectorEdit, add_row
from ..widgets.motion_table import MotionTableEditor
from ..dialogs.cartesian_goal import cartesian_goal_button
from ..widgets.playback import PlaybackBar
from ..widgets.units import unit_text
from ..threads.solve_worker import SolveWorker

PROBLEM_ITEMS = (  # texts marked for translation, translated where shown
    (QT_TRANSLATE_NOOP("DynamicsPanel", "Inverse dynamics — direct problem (RAUMS)"), "inverse-dynamics"),
    (QT_TRANSLATE_NOOP("DynamicsPanel", "Forward dynamics — inverse problem (RAUMS)"), "forward-dynamics"),
)
METHOD_TITLES = {"lagrange-euler": QT_TRANSLATE_NOOP("DynamicsPanel", "Lagrange–Euler"),  # dynamics.METHOD_LABELS
                 "newton-euler": QT_TRANSLATE_NOOP("DynamicsPanel", "Newton–Euler")}
# the scene file's words for the inputs' choices, by (part, attribute), as the selectors show them
# (English: the word itself)
CHOICE_TEXTS = {
    ("motion", "type"): {
        "quintic": QT_TRANSLATE_NOOP("DynamicsPanel", "quintic"),
        "trapezoidal": QT_TRANSLATE_NOOP("DynamicsPanel", "trapezoidal"),
        "via-points": QT_TRANSLATE_NOOP("DynamicsPanel", "via-points"),
        "table": QT_TRANSLATE_NOOP("DynamicsPanel", "table")},
    ("simulation", "integrator"): {
        "euler": QT_TRANSLATE_NOOP("DynamicsPanel", "euler"),
        "semi-implicit-euler": QT_TRANSLATE_NOOP("DynamicsPanel", "semi-implicit-euler"),
        "rk4": QT_TRANSLATE_NOOP("DynamicsPanel", "rk4")},
    ("torques", "type"): {
        "zero": QT_TRANSLATE_NOOP("DynamicsPanel", "zero"),
        "constant": QT_TRANSLATE_NOOP("DynamicsPanel", "constant"),
        "table": QT_TRANSLATE_NOOP("DynamicsPanel", "table"),
        "from-motion": QT_TRANSLATE_NOOP("DynamicsPanel", "from-motion"),
        "pd": QT_TRANSLATE_NOOP("DynamicsPanel", "pd")},
    ("simulation", "on_contact"): {
        "stop": QT_TRANSLATE_NOOP("DynamicsPanel", "stop"),
        "continue": QT_TRANSLATE_NOOP("DynamicsPanel", "continue")},
}
LIVE_TICK_MS = 40  # the live views' scheduler tick
LIVE_PLOT_INTERVAL = 0.2  # s between redraws of the graphs while a run streams in (at least)
LIVE_TABLE_INTERVAL = 0.3  # s between row announcements to the table (each one repaints it)
LIVE_VIEWPORT_INTERVAL = 0.15  # s between viewport updates
_PART_NAMES = {"motion": QT_TRANSLATE_NOOP("DynamicsPanel", "motion"),
               "simulation": QT_TRANSLATE_NOOP("DynamicsPanel", "simulation"),
               "torques": QT_TRANSLATE_NOOP("DynamicsPanel", "drive torques")}


def _translated(text: str) -> str:
    return QCoreApplication.translate("DynamicsPanel", text)


def _form(box) -> QFormLayout:
    """The form of one of the panel's boxes: a row too wide for a narrow dock puts its fields under
    the label (long Russian labels, the goal with its Cartesian… button)."""
    form = QFormLayout(box)
    form.setRowWrapPolicy(QFormLayout.RowWrapPolicy.WrapLongRows)
    return form


class DynamicsPanel(QWidget, FieldForm):
    """Problem and method choice, their inputs, run / cancel, progress, playback."""

    runStarted = Signal()
    runFinished = Signal(object)  # the table (complete, cancelled or partial of a failed run) or None
    partialResult = Signal(object)  # the growing table
    runFailed = Signal(str)
    runCancelled = Signal(object)
    statusMessage = Signal(str)  # what a refused input edit (or a new warning) says
    resultsCleared = Signal()  # a different scene was loaded: no results are shown any more
    refused = Signal(str)  # the message of a refused input edit

    def __init__(self, document, parent=None):
        super().__init__(parent)
        self.setObjectName("dynamicsPanel")
        self.document = document
        self.last_table = None
        self.last_scene = None  # the snapshot of the scene that last_table was computed on
        self.last_error: Optional[str] = None
        self.last_run_seconds: Optional[float] = None
        self.table_view = None
        self.plot = None
        self.viewport = None
        self._worker: Optional[SolveWorker] = None
        self._shown_table = None
        self._error_box = None
        self._own_plot = None
        self._live_rows = 0
        self._live_fraction = 0.0
        self._live_done = {}
        self._live_last = {}
        self._plot_cost = 0.0
        self._live_timer = QTimer(self)
        self._live_timer.setInterval(LIVE_TICK_MS)
        self._live_timer.timeout.connect(self._live_tick)
        self._rows: list[FieldRow] = []
        self._showing_choice = False

        outer = QVBoxLayout(self)
        outer.setContentsMargins(4, 4, 4, 4)
        outer.addWidget(self._build_inputs(), 1)
        for combo in self.findChildren(QComboBox):
            combo.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
            combo.setMinimumContentsLength(8)
        outer.addLayout(self._build_run_row())
        self.status = QLabel("")
        self.status.setObjectName("runStatus")
        self.status.setWordWrap(True)
        self.status.setSizePolicy(QSizePolicy.Policy.Preferred, QSizePolicy.Policy.Minimum)
        outer.addWidget(self.status)
        self.playback = PlaybackBar(self)
        outer.addWidget(self.playback)

        document.sceneReset.connect(self._on_scene_reset)
        document.structureChanged.connect(self.refresh)
        document.changed.connect(self._on_changed)
        self._on_problem_changed()
        self.refresh()

    # ================================================================ building
    def _build_inputs(self) -> QScrollArea:
        """The problem, the motion and the simulation, in a scroll area."""
        scroll = QScrollArea(self)
        scroll.setWidgetResizable(True)
        scroll.setFrameShape(QScrollArea.Shape.NoFrame)
        scroll.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
        body = QWidget()
        scroll.setWidget(body)
        lay = QVBoxLayout(body)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.addWidget(self._build_problem_box())
        lay.addWidget(self._build_motion_box())
        lay.addWidget(self._build_sim_box())
        lay.addStretch(1)
        return scroll

    def _build_problem_box(self) -> QGroupBox:
        box = SectionBox(self.tr("Problem"))
        form = _form(box)
        self.problemSelector = ElidedComboBox()
        self.problemSelector.setObjectName("problemSelector")
        for text, data in PROBLEM_ITEMS:
            self.problemSelector.addItem(_translated(text), data)
        self.problemSelector.setToolTip(self.tr(
            "Inverse dynamics (the direct problem of RAUMS): the drive forces τ(t) of the motion.\n"
            "Forward dynamics (the inverse problem of RAUMS): the motion q(t) under the drive torques."))
        self.problemSelector.currentIndexChanged.connect(self._on_problem_changed)
        self.problemSelector.currentIndexChanged.connect(lambda _i: self._choose("problem", self._problem()))
        form.addRow(self.tr("Problem"), self.problemSelector)
        self.methodSelector = ElidedComboBox()
        self.methodSelector.setObjectName("methodSelector")
        for method, (title, _abbreviation) in METHOD_LABELS.items():
            self.methodSelector.addItem(_translated(METHOD_TITLES.get(method, title)), method)
        self.methodSelector.currentIndexChanged.connect(lambda _i: self._choose("method", self._method()))
        form.addRow(self.tr("Method"), self.methodSelector)
        return box

    def _choose(self, attr: str, value: str) -> None:
        """The problem or method picked in its selector saved in the scene (``scene.problem`` /
        ``scene.method``): an undoable edit that marks the scene changed."""
        scene = self.document.scene
        if self._showing_choice or getattr(scene, attr) == value:
            return
        text = self.tr("Choose the problem") if attr == "problem" else self.tr("Choose the method")
        self.document.apply_edit([AttrChange(scene, attr, value)], text, component=scene)

    def _show_choice(self) -> None:
        """The scene's problem and method in the selectors (no edit)."""
        scene = self.document.scene
        self._showing_choice = True
        try:
            for combo, value in ((self.problemSelector, scene.problem), (self.methodSelector, scene.method)):
                i = combo.findData(value)
                if i >= 0:
                    combo.setCurrentIndex(i)
        finally:
            self._showing_choice = False

    def _build_motion_box(self) -> QGroupBox:
        self.motion_box = SectionBox("")
        self.motion_box.setObjectName("motionInputs")
        form = _form(self.motion_box)
        self.motionType = self._choice(form, self.tr("Type"), "motion", "type", "motionType", MOTION_TYPES,
                                       changes_fn=lambda kind: motion_type_changes(self.document.scene, kind))
        self.motionDuration = self._number(form, self.tr("Duration"), "motion", "duration", "motionDuration", "s")
        self.motionDt = self._number(form, self.tr("Step dt"), "motion", "dt", "motionDt", "s")
        self.motionStart = self._vector(form, self.tr("Start q"), "motion", "start", "motionStart", optional=False)
        self.motionGoal = VectorEdit(self, self._input("motion", "goal"), optional=False, name="motionGoal")
        self._rows.append(add_row(form, self.tr("Goal q"), FieldRow([self.motionGoal], extra=cartesian_goal_button(self))))
        self.motion_note = QLabel("")
        self.motion_note.setWordWrap(True)
        form.addRow(self.motion_note)
        self.motionTable = MotionTableEditor(self.document)
        self.motionTable.statusMessage.connect(self.statusMessage)
        self.motionTable.refused.connect(self.refused)
        form.addRow(self.motionTable)
        self._motion_form = form
        return self.motion_box

    def _build_sim_box(self) -> QGroupBox:
        self.sim_box = SectionBox("")
        self.sim_box.setObjectName("simulationInputs")
        form = self._sim_form = _form(self.sim_box)
        self.simIntegrator = self._choice(form, self.tr("Integrator"), "simulation", "integrator", "simIntegrator",
                                          INTEGRATORS, tip=self.tr("euler: the seed paper's equations (8)–(9)"))
        self.simDt = self._number(form, self.tr("Step dt"), "simulation", "dt", "simDt", "s")
        self.simDuration = self._number(form, self.tr("Duration"), "simulation", "duration", "simDuration", "s")
        self.simInitialQ = self._vector(form, self.tr("Initial q"), "simulation", "initial_q", "simInitialQ")
        self.simInitialQd = self._vector(form, self.tr("Initial qd"), "simulation", "initial_qd", "simInitialQd")
        self.simTorqueType = self._choice(form, self.tr("Torques"), "torques", "type", "simTorqueType", TORQUE_TYPES)
        self.simTau = self._vector(form, self.tr("τ (constant)"), "torques", "tau", "simTau")
        self.simKp = self._vector(form, "kp", "torques", "kp", "simKp")
        self.simKd = self._vector(form, "kd", "torques", "kd", "simKd")
        self.simTarget = self._vector(form, self.tr("PD target"), "torques", "target", "simTarget")
        self.simGravityComp = CheckEdit(self, self._input("torques", "gravity_compensation"),
                                        self.tr("gravity compensation"), name="simGravityComp")
        self._add(form, "", self.simGravityComp)
        self._torque_rows = {"constant": [self.simTau.row],
                             "pd": [f.row for f in (self.simKp, self.simKd, self.simTarget, self.simGravityComp)]}
        self.simOnContact = self._choice(form, self.tr("On contact"), "simulation", "on_contact", "simOnContact",
                                         ON_CONTACT)
        return self.sim_box

    def _build_run_row(self) -> QHBoxLayout:
        run_row = QHBoxLayout()
        self.runButton = QPushButton(self.tr("Run"))
        self.runButton.setObjectName("runButton")
        self.runButton.setToolTip(self.tr("Run the selected problem on the open scene (in the background)"))
        self.runButton.clicked.connect(self.run)
        run_row.addWidget(self.runButton)
        self.cancelButton = QPushButton(self.tr("Cancel"))
        self.cancelButton.setObjectName("cancelButton")
        self.cancelButton.setToolTip(self.tr("Stop the run (the results so far are kept)"))
        self.cancelButton.setEnabled(False)
        self.cancelButton.clicked.connect(self.cancel)
        run_row.addWidget(self.cancelButton)
        self.progress = QProgressBar()
        self.progress.setObjectName("runProgress")
        self.progress.setRange(0, 1000)
        self.progress.setValue(0)
        self.progress.setTextVisible(True)
        self.progress.setFormat("%p%")
        run_row.addWidget(self.progress, 1)
        return run_row

    # ---------------------------------------------------------------- fields
    def _input(self, part: str, attr: str) -> InputBinding:
        return InputBinding(lambda: self.document.scene, part, attr)

    def _add(self, form: QFormLayout, label: str, field, unit: str = "", tip: str = ""):
        self._rows.append(add_row(form, label, FieldRow([field], unit), tip))
        return field

    def _number(self, form, label, part, attr, name, unit) -> NumberEdit:
        return self._add(form, label, NumberEdit(self, self._input(part, attr), name=name), unit_text(unit))

    def _vector(self, form, label, part, attr, name, optional=True) -> VectorEdit:
        return self._add(form, label, VectorEdit(self, self._input(part, attr), optional=optional, name=name))

    def _choice(self, form, label, part, attr, name, values, tip="", changes_fn=None) -> ChoiceEdit:
        texts = CHOICE_TEXTS[(part, attr)]
        choices = [(v, _translated(texts[v]) if v in texts else v) for v in values]
        return self._add(form, label, ChoiceEdit(self, self._input(part, attr), choices, name=name,
                                                 changes_fn=changes_fn), tip=tip)

    def edit_text(self, field) -> str:
        return self.tr("Change the %1: %2").replace("%1", _translated(_PART_NAMES[field.binding.part])).replace(
            "%2", field.label_text)

    def edit_component(self, field):
        return field.binding.owner


    # ================================================================ wiring
    def attach_results(self, table_view=None, plot=None) -> None:
        """Stream results into this table view (its model becomes a ResultsTableModel) and plot."""
        from .results_table import ResultsTableModel

        if table_view is not None and hasattr(table_view, "setModel"):
            if not isinstance(table_view.model(), ResultsTableModel):
                table_view.setModel(ResultsTableModel(parent=table_view))
            self.table_view = table_view
        if plot is not None and all(hasattr(plot, a) for a in ("set_table", "set_rows", "refresh", "finish")):
            self.plot = plot
        self.playback.attach(plot=self.plot, table_view=self.table_view)
        self._prepare_views()

    def attach_viewport(self, viewport) -> None:
        self.viewport = viewport
        self.playback.attach(viewport=viewport)

    @property
    def table_model(self):
        return None if self.table_view is None else self.table_view.model()

    def _prepare_views(self):
        """Make the plot's curves for the current robot ahead of a run (so the run's first
        results do not wait for them)."""
        if self.plot is None or self.plot.table is not None or self.is_running():
            return
        try:
            model = self.document.robot_model()
        except Exception:
            model = None
        if model is None:
            return
        from ...problems.results import ResultTable

        self.plot.set_table(ResultTable.for_model(model, 1), rows=0)

    # ================================================================ inputs
    def _problem(self) -> str:
        return self.problemSelector.currentData()

    def _method(self) -> str:
        return self.methodSelector.currentData()

    def set_problem(self, problem: str) -> None:
        i = self.problemSelector.findData(problem)
        if i < 0:
            raise ValueError(f"unknown problem {problem!r}")
        self.problemSelector.setCurrentIndex(i)

    def set_method(self, method: str) -> None:
        i = self.methodSelector.findData(method)
        if i < 0:
            raise ValueError(f"unknown method {method!r}")
        self.methodSelector.setCurrentIndex(i)

    def _on_problem_changed(self, *_):
        inverse = self._problem() == "inverse-dynamics"
        self.motion_box.setProperty("active", inverse)
        self.motion_box.set_full_title(self.tr("Motion (input of inverse dynamics)") + ("  ◀" if inverse else ""))
        self.sim_box.set_full_title(self.tr("Simulation (input of forward dynamics)") + ("" if inverse else "  ◀"))

    def _on_scene_reset(self):
        self.clear_results()
        self.refresh()
        self._prepare_views()

    def clear_results(self) -> None:
        """Show no results (a different scene was loaded): a run still going is cancelled and its
        outcome dropped; the table, the plot, the playback, the status line and the progress
        start empty. ``resultsCleared`` follows."""
        if self._worker is not None:
            self._worker.forget()
        self._live_timer.stop()
        self.last_table = self.last_scene = self.last_error = self.last_run_seconds = None
        self._shown_table = None
        if self.table_view is not None:
            self.table_view.model().set_table(None)
        if self.plot is not None:
            self.plot.set_table(None)
        self.playback.set_table(None)
        self.status.setText("")
        self.status.setToolTip("")
        self.progress.setValue(0)
        self._end_buttons()
        self.resultsCleared.emit()

    def _on_changed(self, _component):
        self.refresh()

    def refresh(self) -> None:
        """Show the document's problem, method, motion and simulation in the fields."""
        self._show_choice()
        for row in self._rows:
            row.load()
        m = self.document.scene.motion
        simple = m is None or m.type in POINT_TO_POINT
        for w in (self.motionDuration, self.motionStart, self.motionGoal):
            w.setEnabled(simple)
        self.motionDt.setEnabled(m is None or m.type != "table")
        self.motion_note.setText(self.tr("The scene has no motion yet: editing a field makes one.") if m is None else "")
        self._motion_form.setRowVisible(self.motionTable, m is not None and m.type in GRID_MOTIONS)
        self._show_torque_rows(self.simTorqueType.current_value())

    def _show_torque_rows(self, kind):
        for key, rows in self._torque_rows.items():
            for row in rows:
                self._sim_form.setRowVisible(row, key == kind)

    # ================================================================ running
    def is_running(self) -> bool:
        return self._worker is not None and self._worker.is_running()

    @property
    def worker(self) -> Optional[SolveWorker]:
        return self._worker

    def run(self) -> bool:
        """Run the selected problem on the open scene in a worker thread (False if one runs)."""
        if self.is_running():
            return False
        self._prepare_views()
        if self.table_view is not None:
            self.table_view.model().set_row_count(0)  # now, not when the worker is busy
        self.last_error = None
        self._shown_table = None
        worker = SolveWorker()
        worker.progress.connect(self._on_progress)
        worker.partial.connect(self._on_partial)
        worker.finished.connect(self._on_finished)
        worker.failed.connect(self._on_failed)
        worker.cancelled.connect(self._on_cancelled)
        self._worker = worker
        self.runButton.setEnabled(False)
        self.cancelButton.setEnabled(True)
        self.progress.setValue(0)
        problem = self._problem()
        self.status.setText(self.tr("Running %1 (%2)…").replace("%1", self.problemSelector.currentText()).replace(
            "%2", self.methodSelector.currentText()))
        self.playback.pause()
        self.runStarted.emit()
        try:
            worker.start(self.document, problem, self._method())
        except Exception as exc:  # a snapshot that cannot be taken, for instance
            self._worker = None
            self._end_buttons()
            self._fail(f"{type(exc).__name__}: {exc}", None)
            return False
        return True

    def cancel(self) -> None:
        """Stop the run at the end of its current chunk (results so far are kept)."""
        if self.is_running():
            self.cancelButton.setEnabled(False)
            self.status.setText(self.tr("Cancelling…"))
            self._worker.cancel()

    def shutdown(self) -> None:
        """Cancel a run and wait for its thread to end."""
        if self._worker is not None:
            self._worker.shutdown()

    # ---------------------------------------------------------------- live views
    # Results arrive up to 30 times a second. The views are refreshed from one scheduler tick
    # (every LIVE_TICK_MS), each tick doing at most one of: redraw the graphs, announce the new
    # rows to the table (with the progress bar and the playback slider), move the viewport.
    # So no two repaints pile into one event-loop turn, and each waits its interval.
    def _on_progress(self, fraction):
        self._live_fraction = float(min(max(fraction, 0.0), 1.0))

    def _on_partial(self, table, rows):
        if table is not self._shown_table:
            # the new table goes in empty; its rows follow on the scheduler's ticks, one view
            # at a time (the first paints of a view are its dearest)
            self._shown_table = table
            self._live_rows = rows
            now = time.perf_counter()
            self._live_done = {"plot": 0, "table": 0, "view": 0}
            self._live_last = {"plot": now - LIVE_PLOT_INTERVAL + 0.06, "table": now - LIVE_TABLE_INTERVAL + 0.12,
                               "view": 0.0}
            if self.table_view is not None:
                self.table_view.model().set_table(table, 0)
            if self.plot is not None:
                self.plot.set_table(table, 0, live=True)
            self.playback.set_table(table, 0)
            if not self._live_timer.isActive():
                self._live_timer.start()
        else:
            self._live_rows = max(self._live_rows, rows)
        self.partialResult.emit(table)

    def _live_tick(self):
        table = self._shown_table
        if table is None or not self.is_running():
            return
        rows = self._live_rows
        now = time.perf_counter()
        intervals = {"plot": max(LIVE_PLOT_INTERVAL, 4.0 * self._plot_cost),
                     "table": LIVE_TABLE_INTERVAL, "view": LIVE_VIEWPORT_INTERVAL}
        best, late = None, 0.0
        for key, interval in intervals.items():
            if key == "plot" and self.plot is None or key == "view" and self.viewport is None:
                continue
            if rows <= self._live_done[key] and key != "table":
                continue
            over = now - self._live_last[key] - interval
            if over >= 0 and (best is None or over > late):
                best, late = key, over
        if best is None:
            return
        self._live_last[best] = now
        self._live_done[best] = rows
        if best == "plot":
            t0 = time.perf_counter()
            self.plot.set_rows(rows)
            self.plot.refresh()
            self._plot_cost = time.perf_counter() - t0
        elif best == "table":
            if self.table_view is not None:
                self.table_view.model().set_row_count(rows)
            self.playback.set_rows(rows)
            value = int(round(1000 * self._live_fraction))
            if value != self.progress.value():
                self.progress.setValue(value)
        elif best == "view" and rows:
            try:
                k = table.index("q1")
                n = len(self.document.scene.manipulator.links)
                q = np.array(table.data[rows - 1, k : k + n])
                if np.all(np.isfinite(q)):
                    self.viewport.set_configuration(q)
            except Exception:
                pass

    def _end_buttons(self):
        self.runButton.setEnabled(True)
        self.cancelButton.setEnabled(False)

    def _settle_views(self, table):
        self._live_timer.stop()
        rows = 0 if table is None else int(table.n_rows)
        if table is not None and table is not self._shown_table:
            self._on_partial(table, rows)
        if table is not None:
            if self.table_view is not None:
                self.table_view.model().set_row_count(rows)
            if self.plot is not None:
                self.plot.finish(rows)
            self.playback.set_rows(rows)
            if rows:
                self.playback.seek_row(rows - 1)
            self._fit_viewport(table, rows)

    def _fit_viewport(self, table, rows):
        """The playback range is known: re-fit the 3D view when the motion leaves the picture."""
        fit = getattr(self.viewport, "ensure_motion_visible", None)
        if not callable(fit) or not rows:
            return
        try:
            n = len(self.document.scene.manipulator.links)
            k = table.index("q1")
            fit(table.data[:rows, k : k + n])
        except Exception:
            pass

    def _elapsed(self):
        w = self._worker
        if w is None or w.started_at is None:
            return None
        return (w.ended_at or time.perf_counter()) - w.started_at

    def _remember_scene(self):
        w = self._worker
        self.last_scene = None if w is None else w.scene

    def _on_finished(self, table):
        self.last_table = table
        self._remember_scene()
        self.last_run_seconds = self._elapsed()
        self._settle_views(table)
        self.progress.setValue(1000)
        seconds = QLocale().toString(float(self.last_run_seconds or 0.0), "f", 2)
        text = self.tr("Done: %n sample(s) in %1 s", "", table.n_rows).replace("%1", seconds)
        if table.warnings:
            notes = [note_text(w) for w in table.warnings]
            text = self.tr("%1 — warnings: %2").replace("%1", text).replace("%2", "; ".join(notes))
        self.status.setText(text)
        self.status.setToolTip("\n".join(note_text(w) for w in table.warnings))
        self._end_buttons()
        self.runFinished.emit(table)

    def _on_cancelled(self, table):
        self.last_table = table
        self._remember_scene()
        self.last_run_seconds = self._elapsed()
        self._settle_views(table)
        rows = 0 if table is None else table.n_rows
        t_end = float(table.data[rows - 1, 0]) if rows else 0.0
        self.status.setText(self.tr("Cancelled at t = %1 s (%n sample(s) kept)", "", rows).replace("%1", number(t_end)))
        self._end_buttons()
        self.runCancelled.emit(table)
        self.runFinished.emit(table)

    def _on_failed(self, message):
        table = self._worker.table if self._worker is not None else None
        self.last_run_seconds = self._elapsed()
        if table is not None:
            self.last_table = table
            self._remember_scene()
            self._settle_views(table)
        self._end_buttons()
        self._fail(message, table)

    def _fail(self, message, table):
        self.last_error = message
        first = message.strip().splitlines()[0] if message.strip() else self.tr("the run failed")
        self.status.setText(self.tr("Failed: %1").replace("%1", first))
        self.status.setToolTip(message)
        self.runFailed.emit(message)
        self.show_error(message)
        self.runFinished.emit(table)

    def show_error(self, message: str) -> None:
        """Tell the user (a window-modal message box that does not block; tests replace it)."""
        box = QMessageBox(QMessageBox.Icon.Critical, self.tr("Run failed"), message.strip().splitlines()[0][:500]
                          if message.strip() else self.tr("The run failed."), QMessageBox.StandardButton.Ok, self)
        box.setObjectName("runErrorBox")
        if "\n" in message.strip():
            box.setDetailedText(message)
        box.setWindowModality(Qt.WindowModality.WindowModal)
        self._error_box = box
        box.open()

    # ================================================================ export
    def export_results(self, path) -> str:
        """Write the last run's results by the file's ending: .csv / .tsv / .xlsx (the table),
        .png / .svg (the graphs)."""
        path = os.fspath(path)
        ext = os.path.splitext(path)[1].lower()
        if self.last_table is None:
            raise ValueError(self.tr("there are no results to export yet: run a problem first"))
        if ext in (".csv", ".tsv", ".xlsx"):
            self.last_table.write(path)
        elif ext in (".png", ".svg"):
            plot = self.plot
            if plot is None:
                from .results_plot import ResultsPlot

                if self._own_plot is None:
                    self._own_plot = ResultsPlot()
                    self._own_plot.resize(1000, 700)
                plot = self._own_plot
            if plot.table is not self.last_table:
                plot.set_table(self.last_table)
            plot.export(path)
        else:
            raise ValueError(self.tr("%1: results export as .csv, .tsv, .xlsx, .png or .svg, not %2").replace(
                "%1", path).replace("%2", ext or self.tr("no ending")))
        return path


__all__ = ["DynamicsPanel", "PROBLEM_ITEMS"]
