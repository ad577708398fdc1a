"""The dynamics panel: choose a problem and a method, edit its inputs, run it, watch it fill.

The two problems of RAUMS (``problemSelector``):

- "Inverse dynamics — direct problem (RAUMS)" (``"inverse-dynamics"``): the drive forces that
  produce the scene's *motion*;
- "Forward dynamics — inverse problem (RAUMS)" (``"forward-dynamics"``): the motion under the
  *simulation*'s drive torques.

Edits of the motion and the simulation go through undoable commands on the document's undo
stack. ``runButton`` runs the selected problem on a snapshot of the open scene in a worker thread
(:class:`~raums_gui.app.threads.solve_worker.SolveWorker`); it is disabled while the run lasts, ``cancelButton``
stops it. Results stream into the views given to :meth:`DynamicsPanel.attach_results`; the
:class:`~raums_gui.app.widgets.playback.PlaybackBar` at the bottom plays the motion back in the
viewport given to :meth:`DynamicsPanel.attach_viewport`.
"""
from __future__ import annotations

import copy
import math
import os
import time
from typing import Optional

import numpy as np
from PySide6.QtCore import Qt, QTimer, Signal
from PySide6.QtGui import QUndoCommand
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDoubleSpinBox,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QMessageBox,
    QProgressBar,
    QPushButton,
    QScrollArea,
    QSizePolicy,
    QVBoxLayout,
    QWidget,
)

from ...dynamics import METHOD_LABELS
from ...model.components import INTEGRATORS, MOTION_TYPES, ON_CONTACT, TORQUE_TYPES, Motion, Simulation, TorqueInput
from ..widgets.playback import PlaybackBar
from ..threads.solve_worker import SolveWorker

PROBLEM_ITEMS = (
    ("Inverse dynamics — direct problem (RAUMS)", "inverse-dynamics"),
    ("Forward dynamics — inverse problem (RAUMS)", "forward-dynamics"),
)
LIVE_TICK_MS = 40  # the live views' scheduler tick
LIVE_PLOT_INTERVAL = 0.2  # s between redraws of the graphs while a run streams in (at least)
LIVE_TABLE_INTERVAL = 0.3  # s between row announcements to the table (each one repaints it)
LIVE_VIEWPORT_INTERVAL = 0.15  # s between viewport updates


# --------------------------------------------------------------------------------------------
# undoable attribute edits


class _SetAttributeCommand(QUndoCommand):
    """Fallback: ``setattr(obj, attr, value)``, undone by the old value; emits ``changed(obj)``."""

    def __init__(self, document, obj, attr, value, text):
        super().__init__(text)
        self.document, self.obj, self.attr = document, obj, attr
        self.new = value
        self.old = getattr(obj, attr)

    def redo(self):
        setattr(self.obj, self.attr, self.new)
        self.document.changed.emit(self.obj)

    def undo(self):
        setattr(self.obj, self.attr, self.old)
        self.document.changed.emit(self.obj)


def make_set_command(document, obj, attr, value, text):
    """An undo command setting ``obj.attr = value``: 4a's ``SetAttributeCommand`` when there is
    one, else a :class:`SceneCommand` of one :class:`AttrChange`, else a private command."""
    from ..document import commands

    cls = getattr(commands, "SetAttributeCommand", None)
    if cls is not None:
        return cls(document, obj, attr, value, text)
    scene_command = getattr(commands, "SceneCommand", None)
    attr_change = getattr(commands, "AttrChange", None)
    if scene_command is not None and attr_change is not None:
        return scene_command(document, [attr_change(obj, attr, value)], text, component=obj)
    return _SetAttributeCommand(document, obj, attr, value, text)


# --------------------------------------------------------------------------------------------
# small editors


def _format_vector(v) -> str:
    if v is None:
        return ""
    return ", ".join(f"{float(x):.10g}" for x in v)


def parse_vector(text: str):
    """'0, 1.57 -1' -> [0.0, 1.57, -1.0]; '' -> None; ValueError on a bad number."""
    text = text.strip().strip("[]()")
    if not text:
        return None
    parts = [p for p in text.replace(";", ",").replace(" ", ",").split(",") if p.strip()]
    out = []
    for p in parts:
        p = p.strip()
        if p.lower().endswith("deg"):
            out.append(math.radians(float(p[:-3])))
        else:
            out.append(float(p))
    return out


class VectorEdit(QLineEdit):
    """A line edit of comma-separated numbers (rad or m; '30deg' for degrees)."""

    vectorEdited = Signal(object)  # list of floats, or None for empty

    def __init__(self, parent=None, allow_empty=True):
        super().__init__(parent)
        self.allow_empty = allow_empty
        self.setPlaceholderText("e.g. 0, 1.5708, -90deg")
        self.setMinimumWidth(60)
        self.editingFinished.connect(self._finished)
        self._last = None

    def set_vector(self, v):
        self._last = None if v is None else list(v)
        self.setText(_format_vector(v))
        self._mark(True)

    def _mark(self, ok, message=""):
        self.setStyleSheet("" if ok else "QLineEdit { background: #ffd8d8; }")
        self.setToolTip(message)

    def _finished(self):
        try:
            v = parse_vector(self.text())
        except ValueError as exc:
            self._mark(False, f"not a list of numbers: {exc}")
            return
        if v is None and not self.allow_empty:
            self._mark(False, "a value is needed")
            return
        self._mark(True)
        if v != self._last:
            self._last = v
            self.vectorEdited.emit(v)


def _spin(minimum, maximum, decimals, suffix, step):
    s = QDoubleSpinBox()
    s.setRange(minimum, maximum)
    s.setDecimals(decimals)
    s.setSuffix(suffix)
    s.setSingleStep(step)
    s.setKeyboardTracking(False)
    s.setAccelerated(True)
    s.setMinimumWidth(70)
    return s


# --------------------------------------------------------------------------------------------
# the panel


class DynamicsPanel(QWidget):
    """Problem and method choice, their inputs, run / cancel, progress, playback."""

    runStarted = Signal()
    runFinished = Signal(object)  # the table (complete, cancelled or partial of a failed run) or None
    partialResult = Signal(object)  # the growing table
    runFailed = Signal(str)
    runCancelled = Signal(object)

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
        self._refreshing = False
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

        outer = QVBoxLayout(self)
        outer.setContentsMargins(4, 4, 4, 4)
        scroll = QScrollArea(self)
        scroll.setWidgetResizable(True)
        scroll.setFrameShape(QScrollArea.Shape.NoFrame)
        scroll.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
        body = QWidget()
        scroll.setWidget(body)
        lay = QVBoxLayout(body)
        lay.setContentsMargins(0, 0, 0, 0)
        outer.addWidget(scroll, 1)

        # problem and method
        box = QGroupBox("Problem")
        form = QFormLayout(box)
        self.problemSelector = QComboBox()
        self.problemSelector.setObjectName("problemSelector")
        for text, data in PROBLEM_ITEMS:
            self.problemSelector.addItem(text, data)
        self.problemSelector.setToolTip(
            "Inverse dynamics (the direct problem of RAUMS): the drive forces τ(t) of the motion.\n"
            "Forward dynamics (the inverse problem of RAUMS): the motion q(t) under the drive torques.")
        self.problemSelector.currentIndexChanged.connect(self._on_problem_changed)
        form.addRow("Problem", self.problemSelector)
        self.methodSelector = QComboBox()
        self.methodSelector.setObjectName("methodSelector")
        for method, (title, _abbreviation) in METHOD_LABELS.items():
            self.methodSelector.addItem(title, method)
        form.addRow("Method", self.methodSelector)
        lay.addWidget(box)

        # motion
        self.motion_box = QGroupBox("Motion (input of inverse dynamics)")
        self.motion_box.setObjectName("motionInputs")
        mf = QFormLayout(self.motion_box)
        self.motionType = QComboBox()
        self.motionType.setObjectName("motionType")
        for t in MOTION_TYPES:
            self.motionType.addItem(t, t)
        self.motionType.currentIndexChanged.connect(
            lambda: self._edit_motion("type", self.motionType.currentData(), "Change the motion type"))
        mf.addRow("Type", self.motionType)
        self.motionDuration = _spin(1e-6, 1e6, 4, " s", 0.1)
        self.motionDuration.setObjectName("motionDuration")
        self.motionDuration.valueChanged.connect(
            lambda v: self._edit_motion("duration", float(v), "Change the motion's duration"))
        mf.addRow("Duration", self.motionDuration)
        self.motionDt = _spin(1e-7, 1e3, 7, " s", 0.001)
        self.motionDt.setObjectName("motionDt")
        self.motionDt.valueChanged.connect(lambda v: self._edit_motion("dt", float(v), "Change the motion's step"))
        mf.addRow("Step dt", self.motionDt)
        self.motionStart = VectorEdit(allow_empty=False)
        self.motionStart.setObjectName("motionStart")
        self.motionStart.vectorEdited.connect(lambda v: self._edit_motion("start", v, "Change the motion's start"))
        mf.addRow("Start q", self.motionStart)
        self.motionGoal = VectorEdit(allow_empty=False)
        self.motionGoal.setObjectName("motionGoal")
        self.motionGoal.vectorEdited.connect(lambda v: self._edit_motion("goal", v, "Change the motion's goal"))
        mf.addRow("Goal q", self.motionGoal)
        self.motion_note = QLabel("")
        self.motion_note.setWordWrap(True)
        mf.addRow(self.motion_note)
        lay.addWidget(self.motion_box)

        # simulation
        self.sim_box = QGroupBox("Simulation (input of forward dynamics)")
        self.sim_box.setObjectName("simulationInputs")
        sf = QFormLayout(self.sim_box)
        self.simIntegrator = QComboBox()
        self.simIntegrator.setObjectName("simIntegrator")
        for t in INTEGRATORS:
            self.simIntegrator.addItem(t, t)
        self.simIntegrator.setToolTip("euler: the seed paper's equations (8)–(9)")
        self.simIntegrator.currentIndexChanged.connect(
            lambda: self._edit_sim("integrator", self.simIntegrator.currentData(), "Change the integrator"))
        sf.addRow("Integrator", self.simIntegrator)
        self.simDt = _spin(1e-7, 1e3, 7, " s", 0.0001)
        self.simDt.setObjectName("simDt")
        self.simDt.valueChanged.connect(lambda v: self._edit_sim("dt", float(v), "Change the simulation step"))
        sf.addRow("Step dt", self.simDt)
        self.simDuration = _spin(1e-6, 1e7, 4, " s", 0.1)
        self.simDuration.setObjectName("simDuration")
        self.simDuration.valueChanged.connect(
            lambda v: self._edit_sim("duration", float(v), "Change the simulation's duration"))
        sf.addRow("Duration", self.simDuration)
        self.simInitialQ = VectorEdit()
        self.simInitialQ.setObjectName("simInitialQ")
        self.simInitialQ.vectorEdited.connect(lambda v: self._edit_sim("initial_q", v, "Change the initial q"))
        sf.addRow("Initial q", self.simInitialQ)
        self.simInitialQd = VectorEdit()
        self.simInitialQd.setObjectName("simInitialQd")
        self.simInitialQd.vectorEdited.connect(lambda v: self._edit_sim("initial_qd", v, "Change the initial q̇"))
        sf.addRow("Initial qd", self.simInitialQd)
        self.simTorqueType = QComboBox()
        self.simTorqueType.setObjectName("simTorqueType")
        for t in TORQUE_TYPES:
            self.simTorqueType.addItem(t, t)
        self.simTorqueType.currentIndexChanged.connect(self._on_torque_type)
        sf.addRow("Torques", self.simTorqueType)
        self.simTau = VectorEdit()
        self.simTau.setObjectName("simTau")
        self.simTau.vectorEdited.connect(lambda v: self._edit_torques("tau", v, "Change the constant torques"))
        sf.addRow("τ (constant)", self.simTau)
        self.simKp = VectorEdit()
        self.simKp.setObjectName("simKp")
        self.simKp.vectorEdited.connect(lambda v: self._edit_torques("kp", v, "Change the PD gains kp"))
        sf.addRow("kp", self.simKp)
        self.simKd = VectorEdit()
        self.simKd.setObjectName("simKd")
        self.simKd.vectorEdited.connect(lambda v: self._edit_torques("kd", v, "Change the PD gains kd"))
        sf.addRow("kd", self.simKd)
        self.simTarget = VectorEdit()
        self.simTarget.setObjectName("simTarget")
        self.simTarget.vectorEdited.connect(lambda v: self._edit_torques("target", v, "Change the PD target"))
        sf.addRow("PD target", self.simTarget)
        self.simGravityComp = QCheckBox("gravity compensation")
        self.simGravityComp.setObjectName("simGravityComp")
        self.simGravityComp.toggled.connect(
            lambda b: self._edit_torques("gravity_compensation", bool(b), "Toggle gravity compensation"))
        sf.addRow("", self.simGravityComp)
        self._torque_rows = {"constant": [self.simTau], "pd": [self.simKp, self.simKd, self.simTarget, self.simGravityComp]}
        self._sim_form = sf
        self.simOnContact = QComboBox()
        self.simOnContact.setObjectName("simOnContact")
        for t in ON_CONTACT:
            self.simOnContact.addItem(t, t)
        self.simOnContact.currentIndexChanged.connect(
            lambda: self._edit_sim("on_contact", self.simOnContact.currentData(), "Change what a contact does"))
        sf.addRow("On contact", self.simOnContact)
        lay.addWidget(self.sim_box)
        lay.addStretch(1)

        # run row
        run_row = QHBoxLayout()
        self.runButton = QPushButton("Run")
        self.runButton.setObjectName("runButton")
        self.runButton.setToolTip("Run the selected problem on the open scene (in the background)")
        self.runButton.clicked.connect(self.run)
        run_row.addWidget(self.runButton)
        self.cancelButton = QPushButton("Cancel")
        self.cancelButton.setObjectName("cancelButton")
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
        outer.addLayout(run_row)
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
        for combo in self.findChildren(QComboBox):
            if combo.parent() is not self.playback:
                combo.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
                combo.setMinimumContentsLength(8)
        self._on_problem_changed()
        self.refresh()

    # ================================================================ wiring
    def attach_results(self, table_view=None, plot=None) -> None:
        """Stream results into this table view (its model becomes a ResultsTableModel) and plot."""
        from .results_view import ResultsTableModel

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
        self.motion_box.setTitle("Motion (input of inverse dynamics)" + ("  ◀" if inverse else ""))
        self.sim_box.setTitle("Simulation (input of forward dynamics)" + ("" if inverse else "  ◀"))

    def _on_scene_reset(self):
        self.refresh()
        if self.plot is not None and not self.is_running():
            self.plot.set_table(None)
            self._prepare_views()

    def _on_changed(self, component):
        if not self._refreshing:
            self.refresh()

    def _n(self) -> int:
        return len(self.document.scene.manipulator.links)

    @staticmethod
    def _set_combo(combo, value):
        i = combo.findData(value)
        combo.setCurrentIndex(i if i >= 0 else 0)

    def refresh(self) -> None:
        """Show the document's motion and simulation in the editors."""
        self._refreshing = True
        try:
            scene = self.document.scene
            m = scene.motion
            self._set_combo(self.motionType, m.type if m else "quintic")
            self.motionDuration.setValue(float(m.duration) if m and m.duration is not None else 1.0)
            self.motionDt.setValue(float(m.dt) if m and m.dt is not None else 0.01)
            self.motionStart.set_vector(m.start if m else None)
            self.motionGoal.set_vector(m.goal if m else None)
            simple = m is None or m.type in ("quintic", "trapezoidal")
            for w in (self.motionDuration, self.motionStart, self.motionGoal):
                w.setEnabled(simple)
            self.motionDt.setEnabled(m is None or m.type != "table")
            if m is None:
                self.motion_note.setText("The scene has no motion yet: editing a field makes one.")
            elif not simple:
                count = len(m.points or []) if m.type == "via-points" else len(m.t or [])
                self.motion_note.setText(f"{m.type}: {count} points, edited in the scene file.")
            else:
                self.motion_note.setText("")
            s = scene.simulation
            self._set_combo(self.simIntegrator, s.integrator if s else "rk4")
            self.simDt.setValue(float(s.dt) if s else 1e-3)
            self.simDuration.setValue(float(s.duration) if s else 1.0)
            self.simInitialQ.set_vector(s.initial_q if s else None)
            self.simInitialQd.set_vector(s.initial_qd if s else None)
            tq = s.torques if s else TorqueInput()
            self._set_combo(self.simTorqueType, tq.type)
            self.simTau.set_vector(tq.tau if tq.type == "constant" else None)
            self.simKp.set_vector(tq.kp)
            self.simKd.set_vector(tq.kd)
            self.simTarget.set_vector(tq.target)
            self.simGravityComp.setChecked(bool(tq.gravity_compensation))
            self._set_combo(self.simOnContact, s.on_contact if s else "continue")
            self._show_torque_rows(tq.type)
        finally:
            self._refreshing = False

    def _show_torque_rows(self, kind):
        for key, widgets in self._torque_rows.items():
            for w in widgets:
                self._sim_form.setRowVisible(w, key == kind)

    # ---------------------------------------------------------------- edits
    def _push(self, obj, attr, value, text):
        try:
            same = getattr(obj, attr) == value
            same = bool(same) and type(getattr(obj, attr)) is type(value)
        except Exception:
            same = False
        if same:
            return
        self.document.push(make_set_command(self.document, obj, attr, value, text))

    def _default_motion(self) -> Motion:
        n = self._n()
        return Motion(type="quintic", duration=1.0, dt=0.01, start=[0.0] * n, goal=[0.0] * n)

    def _edit_motion(self, attr, value, text):
        if self._refreshing:
            return
        scene = self.document.scene
        if scene.motion is None:
            m = self._default_motion()
            setattr(m, attr, value)
            self._push(scene, "motion", m, "Add a motion")
            return
        m = scene.motion
        if attr == "type" and value in ("quintic", "trapezoidal") and m.type not in ("quintic", "trapezoidal"):
            # from points to a point-to-point motion: give it the points' ends
            new = copy.deepcopy(m)
            new.type = value
            q0, q1, T = self._motion_ends(m)
            new.start, new.goal, new.duration = q0, q1, T
            new.dt = new.dt or 0.01
            self._push(scene, "motion", new, f"Make the motion {value}")
            return
        if attr == "type" and value == "via-points" and not m.points:
            new = copy.deepcopy(m)
            new.type = value
            q0, q1, T = self._motion_ends(m)
            new.points = [(0.0, list(q0)), (T, list(q1))]
            new.dt = new.dt or 0.01
            self._push(scene, "motion", new, "Make the motion via-points")
            return
        if attr == "type" and value == "table" and not m.t:
            new = copy.deepcopy(m)
            new.type = value
            q0, q1, T = self._motion_ends(m)
            new.t, new.q = [0.0, T], [list(q0), list(q1)]
            self._push(scene, "motion", new, "Make the motion a table")
            return
        self._push(m, attr, value, text)

    def _motion_ends(self, m):
        n = self._n()
        try:
            if m.type in ("quintic", "trapezoidal"):
                return list(m.start or [0.0] * n), list(m.goal or [0.0] * n), float(m.duration or 1.0)
            if m.type == "via-points" and m.points:
                return list(m.points[0][1]), list(m.points[-1][1]), float(m.points[-1][0])
            if m.type == "table" and m.t:
                return list(m.q[0]), list(m.q[-1]), float(m.t[-1])
        except Exception:
            pass
        return [0.0] * n, [0.0] * n, 1.0

    def _edit_sim(self, attr, value, text):
        if self._refreshing:
            return
        scene = self.document.scene
        if scene.simulation is None:
            sim = Simulation()
            setattr(sim, attr, value)
            self._push(scene, "simulation", sim, "Add a simulation")
            return
        self._push(scene.simulation, attr, value, text)

    def _edit_torques(self, attr, value, text):
        if self._refreshing:
            return
        scene = self.document.scene
        if scene.simulation is None:
            sim = Simulation()
            setattr(sim.torques, attr, value)
            self._push(scene, "simulation", sim, "Add a simulation")
            return
        self._push(scene.simulation.torques, attr, value, text)

    def _on_torque_type(self, *_):
        kind = self.simTorqueType.currentData()
        self._show_torque_rows(kind)
        if self._refreshing:
            return
        scene = self.document.scene
        n = self._n()
        sim = scene.simulation
        if sim is None:
            sim = Simulation()
            sim.torques.type = kind
            self._fill_torque_defaults(sim.torques, n)
            self._push(scene, "simulation", sim, "Add a simulation")
            return
        new = copy.deepcopy(sim.torques)
        new.type = kind
        self._fill_torque_defaults(new, n)
        self._push(sim, "torques", new, f"Drive torques: {kind}")

    @staticmethod
    def _fill_torque_defaults(tq: TorqueInput, n: int):
        if tq.type == "constant" and (tq.tau is None or len(tq.tau) != n or
                                      (tq.tau and isinstance(tq.tau[0], (list, tuple)))):
            tq.tau = [0.0] * n
        if tq.type == "pd":
            tq.kp = tq.kp if tq.kp is not None and len(tq.kp) == n else [100.0] * n
            tq.kd = tq.kd if tq.kd is not None and len(tq.kd) == n else [20.0] * n
            tq.target = tq.target if tq.target is not None and len(tq.target) == n else [0.0] * n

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
        self.status.setText(f"Running {self.problemSelector.currentText()} ({self.methodSelector.currentText()})…")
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
            self.status.setText("Cancelling…")
            self._worker.cancel()

    def shutdown(self, timeout_ms: int = 5000) -> None:
        """Cancel a run and wait for its thread (before the window closes)."""
        if self._worker is not None:
            self._worker.shutdown(timeout_ms)

    def wait(self, timeout_ms: int = 30000) -> bool:
        return True if self._worker is None else self._worker.wait(timeout_ms)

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
        text = f"Done: {table.n_rows} samples in {self.last_run_seconds:.2f} s"
        if table.warnings:
            text += " — warnings: " + "; ".join(table.warnings)
        self.status.setText(text)
        self.status.setToolTip("\n".join(table.warnings))
        self._end_buttons()
        self.runFinished.emit(table)

    def _on_cancelled(self, table):
        self.last_table = table
        self._remember_scene()
        self.last_run_seconds = self._elapsed()
        self._settle_views(table)
        rows = 0 if table is None else table.n_rows
        t_end = float(table.data[rows - 1, 0]) if rows else 0.0
        self.status.setText(f"Cancelled at t = {t_end:.6g} s ({rows} samples kept)")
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
        first = message.strip().splitlines()[0] if message.strip() else "the run failed"
        self.status.setText(f"Failed: {first}")
        self.status.setToolTip(message)
        self.runFailed.emit(message)
        self.show_error(message)
        self.runFinished.emit(table)

    def show_error(self, message: str) -> None:
        """Tell the user (a window-modal message box that does not block; tests replace it)."""
        box = QMessageBox(QMessageBox.Icon.Critical, "Run failed", message.strip().splitlines()[0][:500]
                          if message.strip() else "The run failed.", QMessageBox.StandardButton.Ok, self)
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
            raise ValueError("there are no results to export yet: run a problem first")
        if ext in (".csv", ".tsv", ".xlsx"):
            self.last_table.write(path)
        elif ext in (".png", ".svg"):
            plot = self.plot
            if plot is None:
                from .results_view import ResultsPlot

                if self._own_plot is None:
                    self._own_plot = ResultsPlot()
                    self._own_plot.resize(1000, 700)
                plot = self._own_plot
            if plot.table is not self.last_table:
                plot.set_table(self.last_table)
            plot.export(path)
        else:
            raise ValueError(f"{path}: results export as .csv, .tsv, .xlsx, .png or .svg, not {ext or 'no ending'}")
        return path


__all__ = ["DynamicsPanel", "PROBLEM_ITEMS", "make_set_command", "parse_vector"]
