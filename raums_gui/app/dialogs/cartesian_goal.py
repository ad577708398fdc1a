"""The motion's goal from a Cartesian target: "go to x, y, z, roll, pitch, yaw".

:class:`CartesianGoalDialog` (objectName ``cartesianGoalDialog``) takes the tool point's target
position x, y, z (m, world frame) and orientation roll, pitch, yaw (URDF order: the tool frame's
rotation Rz(yaw)·Ry(pitch)·Rx(roll) in the world; in degrees or radians, as the unit choice
says), or the position alone. *Solve* runs the inverse kinematics
(:func:`raums_gui.kinematics.ik.solve_ik`) from the motion's start as a job off the GUI thread
and says whether the target was reached or how far it stays; *Set goal* writes the solution as
the motion's goal q, one undoable edit through the document. The fields open on the tool's pose
at the current goal. :func:`cartesian_goal_button` is the dynamics panel's "Cartesian…" button.
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING, Optional

import numpy as np
from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import (
    QCheckBox, QComboBox, QDialog, QDialogButtonBox, QFormLayout, QHBoxLayout, QLabel, QLineEdit, QPushButton,
    QVBoxLayout, QWidget,
)

from ...model.edits import POINT_TO_POINT, input_changes
from ...model.expressions import parse_number
from ...spatial import matrix_to_rpy, pose_matrix
from ..i18n import error_text, number
from ..threads.jobs import Job
from ..widgets.fields import field_number

if TYPE_CHECKING:  # the kinematics load compiled kernels: imported when used, not before the window shows
    from ...kinematics.ik import IKResult

POSITION_KEYS = ("x", "y", "z")
ANGLE_KEYS = ("roll", "pitch", "yaw")
DEGREE = math.pi / 180.0


class CartesianGoalDialog(QDialog):
    """The Cartesian target of the motion's goal (see the module docstring)."""

    def __init__(self, document, parent: Optional[QWidget] = None):
        super().__init__(parent)
        self.setObjectName("cartesianGoalDialog")
        self.setWindowTitle(self.tr("Goal from a Cartesian target"))
        self.document = document
        self.solution: Optional[IKResult] = None
        self.job = Job("cartesian-goal", self)
        self.job.finished.connect(self._on_solved)
        self.job.failed.connect(lambda message: self._say(self.tr("Cannot solve: %1").replace("%1", message), True))

        intro = QLabel(self.tr("Where the tool point should be at the end of the motion (world frame). "
                               "The joint values are found from the motion's start."), self)
        intro.setWordWrap(True)
        self.fields = {key: self._field(key) for key in POSITION_KEYS + ANGLE_KEYS}
        self.angle_unit = QComboBox(self)
        self.angle_unit.setObjectName("cartesianAngleUnit")
        self.angle_unit.addItem(self.tr("deg"), "deg")
        self.angle_unit.addItem(self.tr("rad"), "rad")
        self.angle_unit.currentIndexChanged.connect(self._on_unit_changed)
        self._unit = "deg"
        self.position_only = QCheckBox(self.tr("Position only (any orientation)"), self)
        self.position_only.setObjectName("cartesianPositionOnly")
        self.position_only.toggled.connect(self._on_position_only)

        form = QFormLayout()
        self.labels = labels = {"x": self.tr("x"), "y": self.tr("y"), "z": self.tr("z"),
                                "roll": self.tr("roll"), "pitch": self.tr("pitch"), "yaw": self.tr("yaw")}
        for key in POSITION_KEYS:
            form.addRow(labels[key], self._with_unit(self.fields[key], QLabel(self.tr("m"), self)))
        form.addRow(self.tr("Angles in"), self.angle_unit)
        for key in ANGLE_KEYS:
            form.addRow(labels[key], self.fields[key])
        form.addRow("", self.position_only)

        self.status = QLabel("", self)
        self.status.setObjectName("cartesianStatus")
        self.status.setWordWrap(True)
        self.solve_button = QPushButton(self.tr("Solve"), self)
        self.solve_button.setObjectName("cartesianSolve")
        self.solve_button.clicked.connect(self.solve)
        self.buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Cancel, self)
        self.apply_button = self.buttons.addButton(self.tr("Set goal"), QDialogButtonBox.ButtonRole.AcceptRole)
        self.apply_button.setObjectName("cartesianApply")
        self.apply_button.setEnabled(False)
        self.buttons.accepted.connect(self.accept)
        self.buttons.rejected.connect(self.reject)
        row = QHBoxLayout()
        row.addWidget(self.solve_button)
        row.addStretch(1)
        row.addWidget(self.buttons)

        lay = QVBoxLayout(self)
        lay.addWidget(intro)
        lay.addLayout(form)
        lay.addWidget(self.status)
        lay.addLayout(row)
        self._show_pose(self._goal_pose())

    # ------------------------------------------------------------------ building
    def _field(self, key: str) -> QLineEdit:
        edit = QLineEdit(self)
        edit.setObjectName(f"cartesian_{key}")
        edit.textEdited.connect(self._on_edited)
        return edit

    def _with_unit(self, field, unit) -> QWidget:
        box = QWidget(self)
        lay = QHBoxLayout(box)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.addWidget(field, 1)
        lay.addWidget(unit)
        return box

    # ------------------------------------------------------------------ state
    def _start(self) -> np.ndarray:
        """The motion's start (rad or m), zeros without one."""
        scene = self.document.scene
        m = scene.motion
        n = scene.manipulator.n
        start = m.start if m is not None and m.start is not None and len(m.start) == n else [0.0] * n
        return np.asarray(start, dtype=float)

    def _goal_pose(self) -> Optional[np.ndarray]:
        """world_T_tool at the motion's goal (else its start); None while the scene has errors."""
        model = self.document.robot_model()
        if model is None:
            return None
        m = self.document.scene.motion
        q = m.goal if m is not None and m.goal is not None and len(m.goal) == model.n else self._start()
        from ...kinematics import tool_transform

        return tool_transform(model, np.asarray(q, dtype=float))

    def _angle_scale(self) -> float:
        return DEGREE if self._unit == "deg" else 1.0

    def _show_pose(self, T: Optional[np.ndarray]) -> None:
        if T is None:
            return
        values = dict(zip(POSITION_KEYS, T[:3, 3]))
        values.update(zip(ANGLE_KEYS, matrix_to_rpy(T[:3, :3]) / self._angle_scale()))
        for key, v in values.items():
            self.fields[key].setText(field_number(round(float(v), 9)))

    def target(self) -> np.ndarray:
        """world_T_target (4 x 4) from the fields; ValueError naming the field that is not a number."""
        values = {}
        for key, field in self.fields.items():
            scale = self._angle_scale() if key in ANGLE_KEYS else 1.0
            try:
                values[key] = parse_number(field.text(), scale)
            except ValueError as e:
                raise ValueError(self.tr("%1: %2").replace("%1", self.labels[key]).replace("%2", error_text(e))) from None
        return pose_matrix([values[k] for k in POSITION_KEYS], [values[k] for k in ANGLE_KEYS])

    # ------------------------------------------------------------------ slots
    def _on_edited(self, _text=""):
        self.solution = None
        self.apply_button.setEnabled(False)

    def _on_position_only(self, on: bool) -> None:
        for key in ANGLE_KEYS:
            self.fields[key].setEnabled(not on)
        self._on_edited()

    def _on_unit_changed(self, _index: int) -> None:
        """The angles shown again in the new unit (the same angles)."""
        old = self._angle_scale()
        self._unit = self.angle_unit.currentData()
        for key in ANGLE_KEYS:
            try:
                value = parse_number(self.fields[key].text(), old)
            except ValueError:
                continue
            self.fields[key].setText(field_number(round(value / self._angle_scale(), 9)))

    def _say(self, text: str, problem: bool = False) -> None:
        self.status.setStyleSheet("QLabel { color: %s; }" % ("#b00020" if problem else "#1f4d2b"))
        self.status.setText(text)

    def solve(self) -> bool:
        """Start the inverse kinematics (a job); False when the inputs do not allow it (said why)."""
        self._on_edited()
        m = self.document.scene.motion
        if m is not None and m.type not in POINT_TO_POINT:
            self._say(self.tr("The motion is of type %1: it has no single goal to set.").replace("%1", m.type), True)
            return False
        model = self.document.robot_model()
        if model is None:
            self._say(self.tr("The scene has errors: correct them first (see the property editor)."), True)
            return False
        try:
            target = self.target()
        except ValueError as e:
            self._say(str(e), True)
            return False
        start, orientation = self._start(), not self.position_only.isChecked()
        self._say(self.tr("Solving…"))
        self.solve_button.setEnabled(False)
        from ...kinematics.ik import solve_ik

        self.job.start(lambda token: solve_ik(model, target, start, orientation=orientation))
        return True

    def _on_solved(self, result: IKResult) -> None:
        self.solve_button.setEnabled(True)
        if not result.converged:
            self._say(self.tr("The tool cannot reach this target from the motion's start within the joint limits: "
                              "it stays %1 m and %2° away. Nothing was changed.")
                      .replace("%1", number(result.position_error, 3))
                      .replace("%2", number(math.degrees(result.rotation_error), 3)), True)
            return
        self.solution = result
        self.apply_button.setEnabled(True)
        self._say(self.tr("Reached (within %1 m). Goal q: %2").replace("%1", number(result.position_error, 1))
                  .replace("%2", self.tr(", ").join(number(float(v), 6) for v in result.q)))

    def accept(self) -> None:
        """Set the solution as the motion's goal (one undoable edit), then close."""
        if self.solution is None:
            return
        goal = [float(v) for v in self.solution.q]
        changes = input_changes(self.document.scene, "motion", "goal", goal)
        refused = self.document.apply_edit(changes, self.tr("Set the motion's goal from a Cartesian target"))
        if refused:
            self._say("\n".join(str(f) for f in refused), True)
            return
        super().accept()

    def done(self, result: int) -> None:
        self.job.forget()  # a solve still running is dropped with the dialog (it ends within its iterations)
        self.job.wait()
        super().done(result)


def cartesian_goal_button(panel) -> QPushButton:
    """The "Cartesian…" button of the dynamics panel's motion goal: opens the dialog through the
    dialog service on ``panel.document``."""
    from . import dialogs

    button = QPushButton(QCoreApplication.translate("CartesianGoal", "Cartesian…"), panel)
    button.setObjectName("cartesianGoalButton")
    button.setToolTip(QCoreApplication.translate(
        "CartesianGoal", "Set the goal q from where the tool should be: x, y, z, roll, pitch, yaw (inverse kinematics)"))
    button.clicked.connect(lambda: dialogs.cartesian_goal(panel, panel.document))
    return button
