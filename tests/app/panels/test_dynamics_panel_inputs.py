"""The dynamics panel's number and vector fields as a user meets them: a wrong length refused on
entry with the message under the field, a decimal comma, the expressions of the property editor,
Esc, undo; the same field type in both panels; a context-menu hook for other parts."""
from __future__ import annotations

import math

import pytest

pytest.importorskip("pytestqt")

from PySide6.QtCore import Qt  # noqa: E402
from PySide6.QtWidgets import QLineEdit, QWidget  # noqa: E402

from raums_gui.app.document.scene_document import SceneDocument  # noqa: E402
from raums_gui.app.panels.dynamics_panel import DynamicsPanel  # noqa: E402
from raums_gui.app.panels.property_editor import PropertyEditor  # noqa: E402
from raums_gui.app.widgets.fields import NumberEdit, VectorEdit, add_field_menu_hook  # noqa: E402
from raums_gui.model.components import Motion, Simulation  # noqa: E402
from arms import planar_2r, scene_of  # noqa: E402
from qt_input import type_into  # noqa: E402


def two_joint_scene():
    return scene_of(planar_2r(), Motion(type="quintic", duration=1.0, dt=0.01, start=[0.0, 0.0], goal=[1.0, 0.5]),
                    Simulation(duration=0.5, dt=0.001, initial_q=[0.0, 0.0], initial_qd=[0.0, 0.0]))


@pytest.fixture
def panel(qtbot):
    document = SceneDocument(two_joint_scene())
    p = DynamicsPanel(document)
    qtbot.addWidget(p)
    p.resize(480, 900)
    p.show()
    qtbot.waitExposed(p)
    return p


def test_a_wrong_length_is_refused_on_entry_with_the_message_under_the_field(panel, qtbot):
    doc, field = panel.document, panel.simInitialQ
    depth = doc.undo_stack.count()
    refused = []
    panel.refused.connect(refused.append)
    type_into(qtbot, field, "1, 2, 3")  # three values on a 2-joint arm
    assert doc.scene.simulation.initial_q == [0.0, 0.0] and doc.undo_stack.count() == depth
    assert refused and "expected 2 numbers" in refused[0]
    assert field.error_text == refused[0] and field.property("invalid") is True
    label = field.row.error_label
    assert label.isVisibleTo(panel) and label.text() == refused[0]  # inline, not only in a tooltip
    assert field.text() == "1, 2, 3"  # left to be corrected
    qtbot.keyClick(field, Qt.Key.Key_Escape)
    assert field.text() == "0, 0" and field.error_text is None and not label.isVisibleTo(panel)
    assert doc.scene.simulation.initial_q == [0.0, 0.0]


def test_decimal_commas_and_expressions_as_in_the_property_editor(panel, qtbot):
    doc, field = panel.document, panel.simInitialQ
    type_into(qtbot, field, "0,5; 1,5")
    assert doc.scene.simulation.initial_q == [0.5, 1.5]
    assert field.text() == "0.5, 1.5"
    type_into(qtbot, field, "pi/2; -30deg")
    assert doc.scene.simulation.initial_q == pytest.approx([math.pi / 2, -math.pi / 6])
    type_into(qtbot, panel.motionDuration, "2,5")
    assert doc.scene.motion.duration == 2.5
    type_into(qtbot, panel.motionGoal, "pi/2 -pi/4")
    assert doc.scene.motion.goal == pytest.approx([math.pi / 2, -math.pi / 4])
    # an accepted entry is an undoable step
    doc.undo_stack.undo()
    assert doc.scene.motion.goal == [1.0, 0.5] and panel.motionGoal.text() == "1, 0.5"
    doc.undo_stack.undo()
    assert doc.scene.motion.duration == 1.0 and panel.motionDuration.text() == "1"
    assert doc.scene.simulation.initial_q == pytest.approx([math.pi / 2, -math.pi / 6])
    # the property editor reads the same text the same way
    editor = PropertyEditor(doc)
    qtbot.addWidget(editor)
    doc.select(doc.scene.manipulator.links[0])
    mass = editor.field("mass")
    type_into(qtbot, mass, "pi/2")
    assert doc.scene.manipulator.links[0].mass == pytest.approx(math.pi / 2)
    type_into(qtbot, mass, "0,5")
    assert doc.scene.manipulator.links[0].mass == 0.5


def test_one_field_type_for_numbers_and_vectors_in_both_panels(panel, qtbot):
    editor = PropertyEditor(panel.document)
    qtbot.addWidget(editor)
    panel.document.select(panel.document.scene.manipulator.links[0])
    assert type(editor.field("mass")) is type(panel.motionDuration) is NumberEdit
    assert type(panel.simInitialQ) is VectorEdit
    for method in ("commit", "keyPressEvent", "load", "field_menu"):  # one copy of the logic
        assert getattr(NumberEdit, method) is getattr(VectorEdit, method)
    line_fields = [w for w in panel.findChildren(QLineEdit) if w.objectName().startswith(("motion", "sim"))]
    assert line_fields and all(isinstance(w, (NumberEdit, VectorEdit)) for w in line_fields)


def test_other_parts_add_to_a_fields_context_menu(panel):
    seen = []

    def hook(field, menu):
        seen.append(field.binding.attr)
        menu.addAction("Vary in study…")

    remove = add_field_menu_hook(hook)
    try:
        menu = panel.simInitialQ.field_menu()
        texts = [a.text() for a in menu.actions()]
        assert texts[-1] == "Vary in study…" and len(texts) > 1  # after the standard editing actions
        assert seen == ["initial_q"]
        menu = panel.simIntegrator.field_menu()  # a choice: the hook's actions only
        assert [a.text() for a in menu.actions()] == ["Vary in study…"] and seen[-1] == "integrator"
    finally:
        remove()
    assert [a.text() for a in panel.motionDuration.field_menu().actions()][-1] != "Vary in study…"
    assert panel.simIntegrator.field_menu().actions() == []


def test_esc_in_a_field_puts_the_value_back_before_cancel_run_sees_it(window, qtbot, monkeypatch):
    """In the main window Esc is also Cancel Run: a field with something to put back takes it first."""
    panel = window.dynamics_panel
    cancels = []
    monkeypatch.setattr(panel, "cancel", lambda: cancels.append("cancel"), raising=False)
    with qtbot.waitActive(window):  # window shortcuts need the active window
        window.show()
        window.activateWindow()
    panel.cancelButton.setEnabled(True)  # as while a run lasts (Cancel Run follows the button)
    assert window.actionCancel.isEnabled()
    field = panel.simInitialQ
    shown = field.text()
    type_into(qtbot, field, "1, 2")  # three joints: refused
    assert field.error_text
    qtbot.keyClick(field, Qt.Key.Key_Escape)
    assert field.text() == shown and field.error_text is None
    assert cancels == []
    qtbot.keyClick(field, Qt.Key.Key_Escape)  # nothing to put back: Esc cancels the run
    assert cancels == ["cancel"]
    assert isinstance(window.findChild(QWidget, "dynamicsPanel"), DynamicsPanel)
