"""A different scene starts with no results: after File → Open, New or Import URDF the results
table, the plot, the playback, the run status, Export Results and the analysis views show none
of the previous scene's run (the run history keeps it, labelled with its scene); a run still
going when the scene is replaced is cancelled and its result never shown.

Runs offscreen; every dialog is faked (conftest)."""
from __future__ import annotations

import csv
import os
import shutil

import pytest

pytest.importorskip("pytestqt")

from raums_gui.app import SCENES  # noqa: E402
from raums_gui.app.dialogs.urdf_import import UrdfImport  # noqa: E402
from raums_gui.io import load_scene, save_scene  # noqa: E402
from raums_gui.io.urdf import import_urdf_with_report  # noqa: E402

TIMEOUT = 120000  # ms: the first use of a kernel may compile it
URDF = os.path.normpath(os.path.join(os.path.dirname(__file__), os.pardir, "io", "data", "urdf", "feature_arm.urdf"))


def run_f5(window, qtbot):
    """F5 (Run) on the open scene; wait for the run and the analysis views it feeds."""
    panel, a = window.dynamics_panel, window.analysis
    errors = []
    panel.show_error = errors.append
    before = len(a.history)
    with qtbot.waitSignal(panel.runFinished, timeout=TIMEOUT):
        window.actionRun.trigger()
    qtbot.waitUntil(lambda: len(a.history) > before and not a.busy(), timeout=TIMEOUT)
    assert not errors, errors
    return panel.last_table


def assert_no_results(window, fake_dialogs, tmp_path):
    """What the user sees of results on a scene just loaded: nothing."""
    panel, a = window.dynamics_panel, window.analysis
    assert panel.last_table is None and panel.last_scene is None
    assert window.results_table.model().rowCount() == 0
    assert window.results_plot.rows == 0
    assert all(c.getData()[0] is None or len(c.getData()[0]) == 0 for c in window.results_plot.curves())
    assert panel.playback.rows == 0 and not panel.playback.isEnabled()
    assert panel.status.text() == "" and panel.progress.value() == 0
    assert panel.runButton.isEnabled() and not panel.cancelButton.isEnabled()
    assert not window.actionExportResults.isEnabled()
    out = tmp_path / "stale.csv"
    errors = len(fake_dialogs.errors)
    assert not window.files.export_results(str(out))
    assert not out.exists() and len(fake_dialogs.errors) == errors + 1
    for view in (a.terms, a.reactions, a.drives, a.energy):
        assert view.record is None and view.result is None and not view.page.content_shown()
    assert a.inner.record is None and a.inner.inner is None and not a.inner.page.content_shown()


@pytest.fixture
def puma_window(make_window, tmp_path):
    path = tmp_path / "puma560.json"
    shutil.copy(SCENES / "puma560.json", path)
    return make_window(path)


def test_open_shows_none_of_the_previous_scenes_results(puma_window, qtbot, fake_dialogs, tmp_path):
    w = puma_window
    puma = run_f5(w, qtbot)
    assert puma.n_rows > 0 and "q6" in puma.column_names
    assert w.actionExportResults.isEnabled() and w.analysis.terms.record is not None

    fake_dialogs.open_scene_path = str(SCENES / "planar_2link.json")
    w.actionOpen.trigger()
    assert w.document.path == str(SCENES / "planar_2link.json")
    assert_no_results(w, fake_dialogs, tmp_path)
    # the history keeps the PUMA's run, labelled with its scene
    history = w.analysis.history
    assert len(history) == 1 and history.records[0].scene_name.startswith("PUMA 560")
    listed = w.analysis.runs.list.topLevelItem(0)
    assert listed.text(listed.columnCount() - 1).startswith("PUMA 560")

    # the two-link arm's own run: its results, exported, are its own
    planar = run_f5(w, qtbot)
    out = tmp_path / "planar.csv"
    assert w.files.export_results(str(out))
    qtbot.waitUntil(lambda: w.files.table_export.state == "finished", timeout=60000)  # written off the GUI thread
    with open(out, newline="") as f:
        header = next(csv.reader(f))
    assert "q2" in " ".join(header) and not any(h.startswith("q3") for h in header)
    assert w.results_table.model().rowCount() == planar.n_rows
    # the views follow the new scene's run, not the PUMA's
    assert w.analysis.terms.record.table is planar
    qtbot.waitUntil(lambda: w.analysis.terms.page.content_shown(), timeout=TIMEOUT)


def test_new_and_import_urdf_start_with_no_results(puma_window, qtbot, fake_dialogs, tmp_path):
    w = puma_window
    run_f5(w, qtbot)
    assert w.actionNew.objectName() == "actionNew"
    w.actionNew.trigger()
    assert w.document.path is None and not w.document.dirty
    assert w.document.scene.motion is None and w.document.scene.simulation is None  # a new, empty scene
    assert_no_results(w, fake_dialogs, tmp_path)

    w.files.open_file(str(SCENES / "puma560.json"))
    run_f5(w, qtbot)
    scene, warnings = import_urdf_with_report(URDF, tip="flange")
    fake_dialogs.urdf_import = UrdfImport(URDF, "flange", [], scene, warnings)
    w.actionImportUrdf.trigger()
    assert w.document.scene is scene
    assert_no_results(w, fake_dialogs, tmp_path)


def test_a_run_going_when_the_scene_is_replaced_is_cancelled_and_never_shown(make_window, qtbot, fake_dialogs,
                                                                              tmp_path):
    s = load_scene(SCENES / "puma560.json")
    s.simulation.duration, s.simulation.dt = 400.0, 1e-4  # far longer than the test
    path = tmp_path / "puma_long.json"
    save_scene(s, path)
    w = make_window(path)
    panel = w.dynamics_panel
    panel.set_problem("forward-dynamics")
    finished = []
    panel.runFinished.connect(finished.append)
    assert panel.run()
    worker = panel.worker
    qtbot.waitUntil(lambda: worker.rows > 0, timeout=TIMEOUT)
    token = worker.token

    fake_dialogs.open_scene_path = str(SCENES / "planar_2link.json")
    w.actionOpen.trigger()
    assert token.should_cancel()  # cancelled at once
    assert_no_results(w, fake_dialogs, tmp_path)
    # its thread has ended (what it sent on its way out was delivered before this)
    qtbot.waitUntil(lambda: not worker.is_busy(), timeout=TIMEOUT)
    assert finished == [] and len(w.analysis.history) == 0
    assert_no_results(w, fake_dialogs, tmp_path)
