"""The main window: contract object names, actions and shortcuts, docks and their restored
layout, the title's unsaved mark, the close prompt, the run / export delegation, a screenshot."""
from __future__ import annotations

import os
from pathlib import Path

import pytest
from PySide6.QtCore import Qt
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QComboBox, QDockWidget, QMainWindow, QTableView, QTreeView, QWidget

from raums_gui.app.document import files

CONTRACT_WIDGETS = ["componentTree", "propertyEditor", "viewport3d", "dynamicsPanel", "resultsTable", "resultsPlot"]
CONTRACT_ACTIONS = ["actionOpen", "actionSave", "actionSaveAs", "actionExportResults", "actionUndo", "actionRedo"]


def test_create_main_window_is_a_qmainwindow_with_the_contract_names(window):
    assert isinstance(window, QMainWindow)
    for name in CONTRACT_WIDGETS:
        assert window.findChild(QWidget, name) is not None, name
    assert isinstance(window.findChild(QTreeView, "componentTree"), QTreeView)
    assert isinstance(window.findChild(QTableView, "resultsTable"), QTableView)
    for name in CONTRACT_ACTIONS:
        assert window.findChild(QAction, name) is not None, name
    combo = window.findChild(QComboBox, "problemSelector")
    data = {combo.itemData(i) for i in range(combo.count())}
    assert {"inverse-dynamics", "forward-dynamics"} <= data
    for name in ("runButton", "cancelButton"):
        assert window.findChild(QWidget, name) is not None


@pytest.mark.parametrize("name, keys", [
    ("actionNew", "Ctrl+N"), ("actionOpen", "Ctrl+O"), ("actionSave", "Ctrl+S"), ("actionSaveAs", "Ctrl+Shift+S"),
    ("actionUndo", "Ctrl+Z"), ("actionRedo", "Ctrl+Shift+Z"), ("actionRun", "F5"), ("actionCancel", "Esc"),
])
def test_shortcuts(window, name, keys):
    a = window.findChild(QAction, name)
    assert QKeySequence(keys) in a.shortcuts()


def test_menus_and_toolbar(window):
    titles = [a.text().replace("&", "") for a in window.menuBar().actions()]
    assert titles == ["File", "Edit", "View", "Run", "Analysis", "Help"]
    tb_actions = window.toolbar.actions()
    for a in (window.actionNew, window.actionOpen, window.actionSave, window.actionUndo, window.actionRedo,
              window.actionRun, window.actionCancel):
        assert a in tb_actions
    for a in tb_actions:
        if a.isSeparator() or not a.text():
            continue
        assert not a.icon().isNull(), a.text()


def test_docks_are_movable_and_viewport_is_central(window):
    assert window.centralWidget().objectName() == "viewport3d"
    docks = {d.objectName(): d for d in window.findChildren(QDockWidget)}
    expected = {"componentTreeDock": "componentTree", "propertyEditorDock": "propertyEditor",
                "dynamicsPanelDock": "dynamicsPanel", "resultsTableDock": "resultsTable",
                "resultsPlotDock": "resultsPlot"}
    assert set(expected) <= set(docks)
    for dock_name, widget_name in expected.items():
        d = docks[dock_name]
        assert d.features() & QDockWidget.DockWidgetFeature.DockWidgetMovable
        assert d.findChild(QWidget, widget_name) is not None or d.widget().objectName() == widget_name


def test_dock_layout_is_restored_on_the_next_start(make_window, scene_file, tmp_path):
    w = make_window(scene_file)
    w.show()
    w.addDockWidget(Qt.DockWidgetArea.BottomDockWidgetArea, w.property_dock)
    w.tree_dock.hide()
    assert w.close()
    ini = tmp_path / "config" / "raums-gui.ini"
    assert ini.exists()  # the test's settings, not the user's
    w2 = make_window(scene_file)
    w2.show()
    assert w2.dockWidgetArea(w2.property_dock) == Qt.DockWidgetArea.BottomDockWidgetArea
    assert not w2.tree_dock.isVisible()
    w2.actionResetLayout.trigger()
    assert w2.dockWidgetArea(w2.property_dock) == Qt.DockWidgetArea.LeftDockWidgetArea
    assert w2.tree_dock.isVisible()


def test_title_has_file_name_and_unsaved_mark(window, qtbot):
    assert "arm.json[*]" in window.windowTitle()
    assert not window.isWindowModified()
    link = window.document.scene.manipulator.links[0]
    window.document.select(link)
    f = window.property_editor.field("mass")
    f.setText("7")
    f.editingFinished.emit()
    assert window.isWindowModified()
    window.actionUndo.trigger()
    assert not window.isWindowModified()


def test_close_prompt_cancel_save_discard(make_window, scene_file, fake_dialogs):
    from raums_gui.io import load_scene

    w = make_window(scene_file)
    w.show()
    link = w.document.scene.manipulator.links[0]
    w.document.select(link)
    f = w.property_editor.field("mass")
    f.setText("9")
    f.editingFinished.emit()

    fake_dialogs.save_changes_answer = "cancel"
    assert not w.close()
    assert w.isVisible()
    assert fake_dialogs.asked("ask_save_changes") == 1
    assert load_scene(scene_file).manipulator.links[0].mass == 4.0

    fake_dialogs.save_changes_answer = "save"
    assert w.close()
    assert load_scene(scene_file).manipulator.links[0].mass == 9.0


def test_close_discard_leaves_the_file_alone(make_window, scene_file, fake_dialogs):
    before = scene_file.read_bytes()
    w = make_window(scene_file)
    w.show()
    w.document.select(w.document.scene.manipulator.links[0])
    w.tree_panel.remove_selected()
    fake_dialogs.save_changes_answer = "discard"
    assert w.close()
    assert scene_file.read_bytes() == before


def test_clean_close_does_not_prompt(make_window, scene_file, fake_dialogs):
    w = make_window(scene_file)
    w.show()
    assert w.close()
    assert fake_dialogs.asked("ask_save_changes") == 0


def test_starts_on_the_bundled_scene_or_a_new_one(make_window):
    w = make_window(None)
    doc = w.document
    assert doc.path is None  # an unsaved copy: Save asks for a name, the example stays as it is
    if files.DEFAULT_SCENE.exists():
        assert doc.scene.manipulator.n == 6
        assert doc.scene.source_path and Path(doc.scene.source_path).name == "puma560.json"
    else:
        assert doc.scene.manipulator.n >= 1
    assert not doc.dirty
    assert not doc.errors()


def test_start_without_the_bundled_scene_is_a_new_scene(make_window, monkeypatch, tmp_path):
    monkeypatch.setattr(files, "DEFAULT_SCENE", tmp_path / "missing.json")
    w = make_window(None)
    assert w.document.scene.manipulator.n == 1
    assert not w.document.errors()
    assert "Untitled[*]" in w.windowTitle()


def test_bad_scene_is_reported_not_a_crash(make_window, tmp_path, fake_dialogs):
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "raums-scene", "version": 1, "manipulator": {"links": [{"name": "a", '
                   '"joint": {"type": "revolute", "dh": {"a": 0, "alpha": 0, "d": 0, "theta": 0}}, "mass": 1, "com": [0, 0, 0], '
                   '"inertia": {"ixx": -1, "iyy": 1, "izz": 1, "ixy": 0, "ixz": 0, "iyz": 0}}]}}')
    w = make_window(bad)
    assert len(fake_dialogs.errors) == 1
    title, text = fake_dialogs.errors[0]
    assert str(bad) in text and "manipulator.links[0].inertia.ixx" in text
    assert w.document.path is None  # started on a new scene
    # opening it from a running window: message again, the open scene stays
    before = w.document.scene
    assert not w.files.open_file(bad)
    assert w.document.scene is before
    assert len(fake_dialogs.errors) == 2
    garbage = tmp_path / "garbage.json"
    garbage.write_text("{ not json")
    assert not w.files.open_file(garbage)
    assert "not valid JSON" in fake_dialogs.errors[-1][1]
    assert not w.files.open_file(tmp_path / "nowhere.json")
    assert "cannot read the file" in fake_dialogs.errors[-1][1]


def test_recent_files(window, scene_file, tmp_path, make_window):
    other = tmp_path / "other.json"
    assert window.files.save_file_as(other)
    assert window.files.recent_files()[:2] == [str(other), str(scene_file.resolve())]
    window.files.fill_recent_menu(window.recent_menu)
    texts = [a.text() for a in window.recent_menu.actions()]
    assert any("other.json" in t for t in texts)
    w2 = make_window(None)
    assert w2.files.recent_files()[0] == str(other)


def test_f5_runs_and_escape_cancels_through_the_dynamics_panel(window, monkeypatch):
    panel = window.dynamics_panel
    calls = []
    monkeypatch.setattr(panel, "run", lambda: calls.append("run"), raising=False)
    monkeypatch.setattr(panel, "cancel", lambda: calls.append("cancel"), raising=False)
    window.actionRun.setEnabled(True)
    window.actionRun.trigger()
    window.actionCancel.setEnabled(True)
    window.actionCancel.trigger()
    assert calls == ["run", "cancel"]


def test_run_action_follows_the_run_button(window):
    run_button = window.findChild(QWidget, "runButton")
    run_button.setEnabled(False)
    assert not window.actionRun.isEnabled()
    run_button.setEnabled(True)
    assert window.actionRun.isEnabled()


def test_export_results_delegates_to_the_dynamics_panel(window, monkeypatch, fake_dialogs, tmp_path):
    panel = window.dynamics_panel
    got = []
    monkeypatch.setattr(panel, "export_results", lambda path: got.append(path), raising=False)
    assert window.files.export_results(str(tmp_path / "r.csv"))
    fake_dialogs.export_path = str(tmp_path / "plot.svg")
    window.actionExportResults.setEnabled(True)
    window.actionExportResults.trigger()
    assert got == [str(tmp_path / "r.csv"), str(tmp_path / "plot.svg")]
    fake_dialogs.export_path = None
    assert not window.files.export_results()


def test_export_error_is_shown(window, monkeypatch, fake_dialogs, tmp_path):
    def fail(path):
        raise ValueError("there are no results to export yet: run a problem first")

    monkeypatch.setattr(window.dynamics_panel, "export_results", fail, raising=False)
    assert not window.files.export_results(str(tmp_path / "r.csv"))
    assert "no results" in fake_dialogs.errors[-1][1]


def test_problems_indicator(window):
    doc = window.document
    assert window.problems_button.text() == "Scene valid"
    doc.select(doc.scene.manipulator.links[0])
    inertia = doc.scene.manipulator.links[0].inertia
    f = window.property_editor.field("inertia_iyy")
    f.setText("0.5")  # breaks the triangle inequality: a warning, accepted
    f.editingFinished.emit()
    assert inertia.iyy == 0.5
    assert "1 warning" in window.problems_button.text()
    assert "triangle" in window.statusBar().currentMessage()
    doc.select(None)
    window.problems_button.click()
    assert doc.selection is doc.scene.manipulator.links[0]


def test_check_scene_and_help(window, fake_dialogs):
    window.actionCheckScene.trigger()
    assert fake_dialogs.infos[-1][0] == "Scene check"
    window.actionShortcuts.trigger()
    assert "Ctrl+S" in fake_dialogs.infos[-1][1]


def test_screenshot(window, tmp_path):
    window.resize(1600, 1000)
    window.show()
    window.document.select(window.document.scene.manipulator.links[1])
    path = tmp_path / "main_window.png"
    assert window.grab().save(str(path))
    assert path.stat().st_size > 10_000
    target = os.environ.get("RAUMS_SCREENSHOT_DIR")
    if target:
        Path(target).mkdir(parents=True, exist_ok=True)
        window.grab().save(str(Path(target) / "main_window_test.png"))


def test_dropping_a_scene_file_opens_it(window, tmp_path, scene):
    from PySide6.QtCore import QMimeData, QPointF, QUrl
    from PySide6.QtGui import QDropEvent

    from raums_gui.io import save_scene

    scene.name = "Dropped"
    path = tmp_path / "dropped.json"
    save_scene(scene, path)
    mime = QMimeData()
    mime.setUrls([QUrl.fromLocalFile(str(path))])
    event = QDropEvent(QPointF(10, 10), Qt.DropAction.CopyAction, mime, Qt.MouseButton.LeftButton,
                       Qt.KeyboardModifier.NoModifier)
    window.dropEvent(event)
    assert window.document.scene.name == "Dropped"
    assert window.document.path == str(path)
