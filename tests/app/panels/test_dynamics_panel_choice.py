"""The problem and method chosen in the dynamics panel are saved with the scene: choosing is an
undoable edit that marks the scene changed; a forward-dynamics scene saved and opened again
shows forward dynamics and F5 runs it (before, F5 said "the scene has no motion").

Runs offscreen; every dialog is faked (conftest)."""
from __future__ import annotations

import pytest

pytest.importorskip("pytestqt")

from PySide6.QtWidgets import QComboBox  # noqa: E402

from raums_gui.io import load_scene, save_scene  # noqa: E402

TIMEOUT = 120000  # ms: the first use of a kernel may compile it


@pytest.fixture
def forward_only_file(tmp_path, scene):
    """A scene with a simulation and no motion: only forward dynamics can run on it."""
    scene.motion = None
    path = tmp_path / "forward_only.json"
    save_scene(scene, path)
    return path


def test_the_choice_is_an_undoable_edit_saved_with_the_scene(make_window, forward_only_file, qtbot, fake_dialogs):
    w = make_window(forward_only_file)
    doc, panel = w.document, w.dynamics_panel
    problems = w.findChild(QComboBox, "problemSelector")
    methods = w.findChild(QComboBox, "methodSelector")
    assert problems.currentData() == "inverse-dynamics" and not doc.dirty  # the file has no choice: the default
    depth = doc.undo_stack.count()
    problems.setCurrentIndex(problems.findData("forward-dynamics"))  # what the user picks
    assert doc.scene.problem == "forward-dynamics" and doc.dirty and doc.undo_stack.count() == depth + 1
    doc.undo_stack.undo()
    assert doc.scene.problem == "inverse-dynamics" and problems.currentData() == "inverse-dynamics"
    assert not doc.dirty
    doc.undo_stack.redo()
    assert problems.currentData() == "forward-dynamics"
    methods.setCurrentIndex(methods.findData("newton-euler"))
    assert doc.scene.method == "newton-euler" and doc.undo_stack.count() == depth + 2
    assert w.files.save_file()
    saved = load_scene(forward_only_file)
    assert (saved.problem, saved.method) == ("forward-dynamics", "newton-euler")

    # opened again (another window), the panel shows the choice and F5 runs it
    again = make_window(forward_only_file)
    p2 = again.dynamics_panel
    assert p2.problemSelector.currentData() == "forward-dynamics" and p2.methodSelector.currentData() == "newton-euler"
    assert not again.document.dirty
    errors = []
    p2.show_error = errors.append
    with qtbot.waitSignal(p2.runFinished, timeout=TIMEOUT) as done:
        again.actionRun.trigger()
    assert not errors, errors
    table = done.args[0]
    assert table.problem == "forward-dynamics" and table.method == "newton-euler" and table.status == "complete"


def test_open_shows_each_scenes_own_choice(make_window, forward_only_file, scene_file, fake_dialogs):
    w = make_window(forward_only_file)
    w.dynamics_panel.set_problem("forward-dynamics")
    assert w.files.save_file()
    assert w.files.open_file(str(scene_file))  # a file without a choice
    assert w.dynamics_panel.problemSelector.currentData() == "inverse-dynamics" and not w.document.dirty
    assert w.files.open_file(str(forward_only_file))
    assert w.dynamics_panel.problemSelector.currentData() == "forward-dynamics" and not w.document.dirty
