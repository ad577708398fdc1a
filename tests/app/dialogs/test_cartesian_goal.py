"""The motion's goal from a Cartesian target: the dynamics panel's "Cartesian…" button opens the
dialog; typing x, y, z (and roll, pitch, yaw) and pressing Solve finds the joint values from the
motion's start; Set goal writes them as one undoable edit; an unreachable target says so and
changes nothing."""
from __future__ import annotations

import importlib.metadata
import math
import os

import numpy as np
import pytest
from PySide6.QtCore import Qt, QTimer
from PySide6.QtWidgets import QApplication

from raums_gui.app.dialogs.cartesian_goal import CartesianGoalDialog
from raums_gui.app.document.scene_document import SceneDocument
from raums_gui.kinematics import tool_transform
from raums_gui.spatial import matrix_to_rpy

ATOL_POSITION = 1e-5  # m: the solver's tolerance is 1e-6 m; the fields show 9 decimals


def fill(qtbot, dialog, values: dict):
    for key, text in values.items():
        field = dialog.fields[key]
        field.selectAll()
        field.clear()
        qtbot.keyClicks(field, text)


def solve(qtbot, dialog):
    qtbot.mouseClick(dialog.solve_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: dialog.solve_button.isEnabled(), timeout=60000)


def open_dialog(qtbot, document, parent=None):
    d = CartesianGoalDialog(document, parent)
    qtbot.addWidget(d)
    d.show()
    return d


def test_the_button_opens_the_dialog_on_the_windows_scene(window, qtbot):
    button = window.dynamics_panel.findChild(type(window.dynamics_panel.runButton), "cartesianGoalButton")
    assert button is not None and button.text() == "Cartesian…"
    seen = []

    def answer():
        d = QApplication.activeModalWidget()
        seen.append(d)
        d.reject()

    QTimer.singleShot(0, answer)
    qtbot.mouseClick(button, Qt.MouseButton.LeftButton)
    assert len(seen) == 1 and isinstance(seen[0], CartesianGoalDialog) and seen[0].document is window.document


def test_a_position_target_becomes_the_goal_in_one_undoable_edit(window, qtbot):
    doc = window.document
    old_goal = list(doc.scene.motion.goal)
    d = open_dialog(qtbot, doc, window)
    # the fields open on the tool's pose at the current goal
    T_goal = tool_transform(doc.scene.manipulator, old_goal)
    assert float(d.fields["x"].text()) == pytest.approx(T_goal[0, 3], abs=1e-8)
    target = tool_transform(doc.scene.manipulator, [0.3, 0.5, -0.4])[:3, 3]
    qtbot.mouseClick(d.position_only, Qt.MouseButton.LeftButton)
    assert d.position_only.isChecked() and not d.fields["roll"].isEnabled()
    fill(qtbot, d, {k: repr(float(v)) for k, v in zip("xyz", target)})
    assert not d.apply_button.isEnabled()
    solve(qtbot, d)
    assert d.apply_button.isEnabled(), d.status.text()
    assert d.status.text().startswith("Reached")
    qtbot.mouseClick(d.apply_button, Qt.MouseButton.LeftButton)
    assert not d.isVisible()
    goal = doc.scene.motion.goal
    np.testing.assert_allclose(tool_transform(doc.scene.manipulator, goal)[:3, 3], target, rtol=0, atol=ATOL_POSITION)
    assert window.dynamics_panel.motionGoal.text() != ""  # the panel shows the new goal
    assert doc.undo_stack.undoText() == "Set the motion's goal from a Cartesian target"
    doc.undo_stack.undo()
    assert doc.scene.motion.goal == old_goal


def test_an_unreachable_target_says_so_and_changes_nothing(window, qtbot):
    doc = window.document
    old_goal = list(doc.scene.motion.goal)
    count = doc.undo_stack.count()
    d = open_dialog(qtbot, doc, window)
    d.position_only.setChecked(True)
    fill(qtbot, d, {"x": "5", "y": "0", "z": "1"})
    solve(qtbot, d)
    assert "cannot reach" in d.status.text() and not d.apply_button.isEnabled()
    d.accept()  # Enter or a click on the disabled button: nothing happens
    assert doc.scene.motion.goal == old_goal and doc.undo_stack.count() == count
    fill(qtbot, d, {"x": "one"})
    assert not d.solve() and "x" in d.status.text() and "expected a number" in d.status.text()


def test_a_full_pose_in_degrees_on_the_ur5(qtbot):
    try:
        root = importlib.metadata.distribution("example-robot-data").locate_file("cmeel.prefix/share/example-robot-data/robots")
    except importlib.metadata.PackageNotFoundError:
        pytest.skip("example-robot-data is not installed")
    from raums_gui.io.urdf import import_urdf
    from raums_gui.problems.starter import starter_problems

    scene = import_urdf(os.path.join(str(root), "ur_description/urdf/ur5_robot.urdf"), tip="tool0")
    scene.motion, scene.simulation = starter_problems(scene.manipulator)
    scene.motion.start = [0.0, -1.0, 1.0, -1.5, -1.5, 0.0]  # a bent arm, away from the singular stretch
    doc = SceneDocument(scene)
    d = open_dialog(qtbot, doc)
    T = tool_transform(scene.manipulator, [0.4, -1.2, 1.3, -1.0, -1.2, 0.5])
    rpy = np.degrees(matrix_to_rpy(T[:3, :3]))
    assert d.angle_unit.currentData() == "deg"
    fill(qtbot, d, {**{k: repr(float(v)) for k, v in zip("xyz", T[:3, 3])},
                    **{k: repr(float(v)) for k, v in zip(("roll", "pitch", "yaw"), rpy)}})
    d.angle_unit.setCurrentIndex(d.angle_unit.findData("rad"))  # the same angles, shown in rad
    assert float(d.fields["yaw"].text()) == pytest.approx(math.radians(rpy[2]), abs=1e-8)
    solve(qtbot, d)
    assert d.apply_button.isEnabled(), d.status.text()
    qtbot.mouseClick(d.apply_button, Qt.MouseButton.LeftButton)
    reached = tool_transform(scene.manipulator, doc.scene.motion.goal)
    np.testing.assert_allclose(reached, T, rtol=0, atol=1e-5)


def test_a_scene_with_errors_is_told_so(qtbot):
    from raums_gui.model.components import Scene

    d = open_dialog(qtbot, SceneDocument(Scene(name="empty")))  # no links: an error of the scene
    assert d.fields["x"].text() == ""  # no pose to start from
    fill(qtbot, d, {k: "0" for k in ("x", "y", "z", "roll", "pitch", "yaw")})
    assert not d.solve() and d.status.text().startswith("The scene has errors")
