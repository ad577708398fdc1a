"""The field widgets on a small form of their own, bound to a real document's scene."""
from __future__ import annotations

import math

import pytest

pytest.importorskip("pytestqt")

from PySide6.QtCore import Qt, Signal  # noqa: E402
from PySide6.QtWidgets import QFormLayout, QWidget  # noqa: E402

from raums_gui.app.document.scene_document import SceneDocument  # noqa: E402
from raums_gui.app.widgets.fields import (  # noqa: E402
    CheckEdit, ChoiceEdit, FieldForm, FieldRow, NumberEdit, VectorEdit, add_row,
)
from raums_gui.model.edits import Binding, InputBinding  # noqa: E402
from qt_input import type_into  # noqa: E402


class Form(QWidget, FieldForm):
    statusMessage = Signal(str)
    refused = Signal(str)

    def __init__(self, document, degrees=True):
        super().__init__()
        self.document = document
        self.degrees = degrees
        self.layout_ = QFormLayout(self)
        self.messages = []
        self.refused.connect(self.messages.append)

    def add(self, label, field):
        add_row(self.layout_, label, FieldRow([field]))
        self.show()  # a row added to a shown form is shown on the next event loop turn: now
        field.row.show()
        return field


@pytest.fixture
def form(qtbot, scene):
    f = Form(SceneDocument(scene))
    qtbot.addWidget(f)
    return f


def test_an_angle_shows_degrees_and_takes_expressions(form, qtbot):
    dh = form.document.scene.manipulator.links[0].joint.dh
    alpha = form.add("Alpha", NumberEdit(form, Binding(dh, "alpha"), angle=True, name="alpha"))
    assert alpha.text() == "90"  # pi/2 in the scene
    type_into(qtbot, alpha, "45")
    assert dh.alpha == pytest.approx(math.pi / 4)
    type_into(qtbot, alpha, "30deg")  # marked degrees are not scaled a second time
    assert dh.alpha == pytest.approx(math.radians(30))
    assert alpha.text() == "30"
    form.degrees = False
    alpha.load()
    assert float(alpha.text()) == pytest.approx(dh.alpha)
    type_into(qtbot, alpha, "2*pi")
    assert dh.alpha == pytest.approx(2 * math.pi)
    assert form.document.undo_stack.undoText() == "Set alpha"


def test_a_refused_value_shows_why_and_esc_puts_the_scene_value_back(form, qtbot):
    link = form.document.scene.manipulator.links[0]
    mass = form.add("Mass", NumberEdit(form, Binding(link, "mass"), name="mass"))
    depth = form.document.undo_stack.count()
    type_into(qtbot, mass, "-2")
    assert link.mass == 4.0 and form.document.undo_stack.count() == depth
    assert form.messages == ["must not be negative, got -2.0"]
    assert mass.row.error_label.isVisibleTo(form) and mass.row.error_label.text() == form.messages[0]
    type_into(qtbot, mass, "two")  # not a number: refused before the validator
    assert mass.error_text == "expected a number, got 'two'"
    qtbot.keyClick(mass, Qt.Key.Key_Escape)
    assert mass.text() == "4" and mass.error_text is None and not mass.row.error_label.isVisibleTo(form)
    mass.setText("")
    assert not mass.commit() and mass.error_text == "expected a number, got nothing"


def test_vectors_optional_or_not(form, qtbot):
    scene = form.document.scene
    qd = form.add("Initial qd", VectorEdit(form, InputBinding(lambda: scene, "simulation", "initial_qd"), name="qd"))
    goal = form.add("Goal", VectorEdit(form, InputBinding(lambda: scene, "motion", "goal"), optional=False,
                                       name="goal"))
    assert goal.text() == "1, 1.1, 1.2"
    type_into(qtbot, goal, "0 -pi/2 30deg")
    assert scene.motion.goal == pytest.approx([0.0, -math.pi / 2, math.radians(30)])
    goal.setText("")
    assert not goal.commit() and goal.error_text == "a value is needed"
    qd.setText("")
    assert qd.commit() and scene.simulation.initial_qd is None


def test_choices_and_checks_commit_and_reload_when_refused(form, qtbot):
    scene = form.document.scene
    integrator = form.add("Integrator", ChoiceEdit(form, InputBinding(lambda: scene, "simulation", "integrator"),
                                                   [("euler", "Euler"), ("rk4", "RK4")], name="integrator"))
    integrator.setCurrentIndex(integrator.findData("euler"))
    assert scene.simulation.integrator == "euler"
    shape = scene.environment[0].shape
    kind = form.add("Type", ChoiceEdit(form, Binding(shape, "type"), [("box", "Box"), ("mesh", "Mesh")],
                                       name="kind", changes_fn=lambda t: None))  # a cancelled choice
    kind.setCurrentIndex(kind.findData("mesh"))
    assert shape.type == "box" and kind.currentData() == "box"
    tq = scene.simulation.torques
    gravity = form.add("", CheckEdit(form, Binding(tq, "gravity_compensation"), "gravity compensation", name="g"))
    gravity.setChecked(False)
    assert tq.gravity_compensation is False
    assert form.document.undo_stack.undoText() == "Set gravity compensation"
