"""The editing parts of the interface in Russian: the component tree (its rows, context menus and
actions), the property editor (a link, a joint, a shape, a load, an environment object), the
motion table, the playback bar, the URDF import and Cartesian goal dialogs, the 3D view's toolbar,
the Edit menu's undo text; a validator message at a field; a decimal comma typed into a field."""
from __future__ import annotations

import re
from pathlib import Path

import pytest
from PySide6.QtCore import QCoreApplication, Qt

from raums_gui.app.document.scene_document import SceneDocument
from raums_gui.model.components import Motion, Simulation

from arms import planar_2r, scene_of
from untranslated import english_words, leftovers, menu_texts, widget_texts

# robot and component names of the test scene (conftest.build_scene), the PUMA 560 of a tip, the
# inertia entries' subscripts (xx … yz) and the places "environment" and "loads" of the scene file
NAMES = {"Test", "arm", "upper", "fore", "hand", "table", "payload", "PUMA", "xx", "yy", "zz", "xy", "xz", "yz",
         "environment", "loads"}


def _walk(node):
    for child in node.children:
        yield child
        yield from _walk(child)


def test_the_tree_rows_and_headers_are_russian(russian, window):
    model = window.component_tree.tree_model
    texts = [model.headerData(c, Qt.Orientation.Horizontal) for c in range(2)]
    for node in _walk(model._root):
        index = model._index_of_node(node)
        texts += [model.data(model.index(index.row(), c, index.parent())) for c in range(2)]
    assert texts[:2] == ["Компонент", "Сведения"]
    assert "сила 20 Н на звено hand" in texts
    assert not [t for t in texts if t and english_words(t, NAMES)]


def test_the_tree_context_menus_and_actions_are_russian(russian, window):
    panel = window.tree_panel
    model = window.component_tree.tree_model
    doc = window.document
    items = widget_texts(panel)
    for node in [None, *_walk(model._root)]:
        doc.select(node.obj if node is not None else None)  # the actions' enabled state follows the selection
        items += menu_texts(panel.context_menu_for(node), f"/{node.kind if node else 'none'}")
    assert ("actionAddLink.text", "Добавить &звено") in [(w.split("/")[-1], t) for w, t in items]
    assert not leftovers(items, NAMES)


@pytest.mark.parametrize("select", [
    lambda s: s.manipulator.links[1],
    lambda s: s.manipulator.links[1].joint,
    lambda s: s.manipulator.links[1].drive,
    lambda s: s.manipulator.links[0].shapes[0],
    lambda s: s.loads[0],
    lambda s: s.environment[0],
    lambda s: s.environment,
    lambda s: s.loads,
    lambda s: None,
], ids=["link", "joint", "drive", "shape", "load", "object", "environment", "loads", "nothing"])
def test_the_property_editor_is_russian(russian, window, select):
    window.document.select(select(window.document.scene))
    editor = window.property_editor
    items = [(w, t) for w, t in widget_texts(editor) if not w.endswith("itle.text")]  # elided: their tips are full
    assert not leftovers(items + [("title", editor.title.full_text()), ("subtitle", editor.subtitle.full_text())],
                         NAMES)


def test_property_labels_and_units_follow_the_glossary(russian, window):
    window.document.select(window.document.scene.manipulator.links[0])
    texts = {t for _, t in widget_texts(window.property_editor)}
    assert {"Масса", "Центр масс", "Тензор инерции относительно центра масс", "Осевые моменты", "кг", "кг·м²",
            "Параметры Денавита–Хартенберга (стандартные)", "Передаточное число", "Момент инерции ротора",
            "Н·м·с/рад"} <= texts


def test_the_undo_text_in_the_edit_menu_is_russian(russian, window, qtbot):
    doc = window.document
    doc.select(doc.scene.manipulator.links[0])
    field = window.property_editor.field("mass")
    field.setText("5")
    field.commit()
    assert doc.scene.manipulator.links[0].mass == 5.0
    assert doc.undo_stack.undoText() == "Изменить: масса («upper»)"
    window.tree_panel.add_link()
    assert doc.undo_stack.undoText().startswith("Добавить звено «")
    undo = [(w, t) for w, t in menu_texts(window.menus["editMenu"]) if "Undo" in w and w.endswith(".text")]
    assert undo and all("Добавить звено" in t for _, t in undo)
    assert not leftovers(undo, {"link"})  # the new link's name: link4


def test_a_refused_value_says_why_in_russian_at_the_field(russian, window, qtbot):
    doc = window.document
    doc.select(doc.scene.manipulator.links[0])
    field = window.property_editor.field("mass")
    messages = []
    window.property_editor.statusMessage.connect(messages.append)
    field.setText("-1")
    field.commit()
    assert doc.scene.manipulator.links[0].mass == 4.0
    assert field.error_text == "значение не может быть отрицательным, задано -1.0"
    assert field.row.error_label.text() == field.error_text
    assert messages[-1] == "Отклонено: manipulator.links[0].mass: значение не может быть отрицательным, задано -1.0"


def test_a_warning_is_shown_in_russian_in_the_header(russian, window):
    doc = window.document
    link = doc.scene.manipulator.links[0]
    doc.select(link)
    editor = window.property_editor
    for name, value in (("ixx", "0,2"), ("iyy", "0,05"), ("izz", "0,05")):
        field = editor.field(f"inertia_{name}")
        field.setText(value)
        assert field.commit()
    assert (link.inertia.ixx, link.inertia.iyy, link.inertia.izz) == (0.2, 0.05, 0.05)
    text = editor.findings_label.text()
    assert "<b>Предупреждение</b> · inertia: ixx = 0.2 больше суммы двух других осевых моментов инерции" in text


def test_a_decimal_comma_typed_in_russian_is_the_same_number_and_is_shown_with_a_comma(russian, window, qtbot):
    doc = window.document
    doc.select(doc.scene.manipulator.links[0])
    field = window.property_editor.field("mass")
    assert field.text() == "4"
    field.setFocus()
    field.selectAll()
    qtbot.keyClicks(field, "0,5")
    qtbot.keyClick(field, Qt.Key.Key_Return)
    assert doc.scene.manipulator.links[0].mass == 0.5
    assert field.text() == "0,5" and field.error_text is None
    field.setText(field.text())  # shown as it is and confirmed again: the same number, no new step
    steps = doc.undo_stack.count()
    assert field.commit() and doc.scene.manipulator.links[0].mass == 0.5 and doc.undo_stack.count() == steps


def test_the_motion_table_is_russian(russian, qtbot):
    from raums_gui.app.panels.dynamics_panel import DynamicsPanel

    scene = scene_of(planar_2r(), Motion(type="quintic", duration=1.0, dt=0.01, start=[0.0, 0.0], goal=[1.0, 0.5]),
                     Simulation(duration=0.5, dt=0.001))
    document = SceneDocument(scene)
    panel = DynamicsPanel(document)
    qtbot.addWidget(panel)
    panel.motionType.choose("table")
    editor = panel.motionTable
    items = widget_texts(editor)
    assert {"t (с)", "q1 (рад)", "q2 (рад)"} <= {t for w, t in items if w.endswith(".header")}
    assert not leftovers(items)
    assert editor.add_row() and document.undo_stack.undoText() == "Добавить строку в движение"


def test_the_playback_bar_is_russian(russian, qtbot):
    from raums_gui.app.widgets.playback import PlaybackBar

    bar = PlaybackBar()
    qtbot.addWidget(bar)
    items = widget_texts(bar)
    assert ("playbackTime.text", "t = — с") in items and ("playbackSpeed.item2", "0,5×") in items
    assert not leftovers(items)


def test_the_urdf_import_dialog_is_russian(russian, qtbot, tmp_path):
    from raums_gui.app.dialogs.urdf_import import UrdfImportDialog

    d = UrdfImportDialog(None)
    qtbot.addWidget(d)
    assert not leftovers(widget_texts(d))
    d.set_path(str(tmp_path / "nowhere.urdf"))
    assert d.summary.text().startswith("Не удалось прочитать URDF:")


def test_the_cartesian_goal_dialog_is_russian(russian, qtbot, scene):
    from raums_gui.app.dialogs.cartesian_goal import CartesianGoalDialog

    d = CartesianGoalDialog(SceneDocument(scene))
    qtbot.addWidget(d)
    items = widget_texts(d)
    assert d.windowTitle() == "Цель по декартовым координатам"
    assert not leftovers(items)


def test_the_3d_view_toolbar_is_russian(russian, window):
    view = window.viewport
    items = widget_texts(view.toolbar) + [("placeholder", view.placeholder.text())
                                          if getattr(view, "placeholder", None) is not None else ("", "")]
    assert ("viewFit.text", "Вписать") in [(w.split("/")[-1], t) for w, t in items]
    assert not leftovers(items, {"Xvfb", "Mesa", "xvfb", "run", "offscreen", "xcb"})  # programs, Qt platforms


def test_recovery_texts_are_russian(russian, tmp_path):
    from raums_gui.app.document.autosave import RecoveryInfo

    info = RecoveryInfo(tmp_path / "arm.json", str(tmp_path / "arm.json"), None, 0.0, changed_on_disk=True)
    assert info.describe().startswith("Несохранённые изменения файла arm.json сохранены в резервной копии от ")
    assert "С тех пор файл arm.json изменился на диске" in info.describe()
    assert QCoreApplication.translate("Autosave", "Autosave failed: %1") == "Не удалось выполнить автосохранение: %1"


def test_the_urdf_import_dialog_lists_the_warnings_in_russian(russian, qtbot):
    from raums_gui.app.dialogs.urdf_import import UrdfImportDialog
    from raums_gui.io.urdf import import_urdf_with_report

    FEATURE_ARM = str(Path(__file__).resolve().parents[1] / "io" / "data" / "urdf" / "feature_arm.urdf")
    _, warnings = import_urdf_with_report(FEATURE_ARM, tip="flange")
    assert warnings and all(w.code for w in warnings)
    d = UrdfImportDialog(None)
    qtbot.addWidget(d)
    d.set_path(FEATURE_ARM)
    lines = d.warnings_view.toPlainText().splitlines()
    assert len(lines) == len(warnings)
    assert "зафиксировано в 0" in d.warnings_view.toPlainText()
    # the problems, after the URDF's places ("link 'flange'"), without its element names (<inertial>);
    # its keywords (joint types, the mimic relation) stay as the file writes them
    problems = [re.sub(r"<\w+>", "", t.split(": ", 1)[1]) for t in lines]
    keywords = {"revolute", "prismatic", "continuous", "mimic"}
    keywords |= set(re.findall(r'name="(\w+)"', Path(FEATURE_ARM).read_text()))  # its links and joints
    assert not [(t, english_words(t, keywords)) for t in problems if english_words(t, keywords)]


def test_the_dynamics_panel_speaks_russian_in_its_choices_and_undo_texts(russian, window):
    panel = window.dynamics_panel
    items = {panel.simIntegrator.itemData(k): panel.simIntegrator.itemText(k) for k in range(panel.simIntegrator.count())}
    assert items == {"euler": "явный метод Эйлера", "semi-implicit-euler": "полунеявный метод Эйлера",
                     "rk4": "Рунге–Кутты 4-го порядка"}
    assert panel.problemSelector.itemText(1) == "Прямая задача динамики — движение по τ («обратная» в RAUMS)"
    assert panel.simIntegrator.choose("euler")
    assert window.document.undo_stack.undoText() == "Изменить: моделирование — интегрирование"
    assert panel.motionType.findData("via-points") >= 0
    assert panel.motionType.itemText(panel.motionType.findData("via-points")) == "опорные точки"
