"""The Study dock driven as a user drives it: "Vary in Study…" from a field's context menu, Run,
the variants table and the plots filling with the numbers of the Qt-free engine, Cancel, a bad
entry named inline, Apply (one undoable edit) and a re-run that shows the new drive limits,
Save / Load of the spec, and where to run remembered."""
from __future__ import annotations

import json
from dataclasses import asdict

import numpy as np
import pytest
from PySide6.QtGui import QAction

from raums_gui.app.studies.dock import DEFAULT_CATALOG, StudyPanel
from raums_gui.io import scene_to_dict
from raums_gui.studies import apply_selection, load_catalog, parse_spec, prepare_document, run_study

RUN_TIMEOUT_MS = 300_000  # a failure guard only: a study of a few variants on a loaded machine


@pytest.fixture
def panel(window):
    w = window
    w.study_panel.workers.setValue(1)  # in the job's own thread: quick to start, and the engine's own path
    return w.study_panel


def vary_from_property_editor(window, link: int, field_name: str) -> None:
    """Select link ``link`` and choose "Vary in Study…" in the context menu of its ``field_name`` field."""
    doc = window.document
    doc.select(doc.scene.manipulator.links[link])
    field = window.property_editor.field(field_name)
    assert field is not None
    menu = window.vary_entries.context_menu(field)
    action = menu.findChild(QAction, "actionVaryInStudy")
    assert action is not None and action.isEnabled()
    action.trigger()


def wait_idle(qtbot, panel) -> None:
    qtbot.waitUntil(lambda: not panel.is_running(), timeout=RUN_TIMEOUT_MS)


def engine_result(window, panel, catalog=DEFAULT_CATALOG, drive_masses=False):
    """The same spec run by the Qt-free engine on the document's scene."""
    spec = parse_spec(panel.editor.spec_document())
    study = prepare_document(scene_to_dict(window.document.scene), window.document.path, spec, None,
                             load_catalog(catalog))
    return run_study(study, workers=1, drive_masses=drive_masses)


def test_vary_a_mass_run_and_see_the_engine_numbers(qtbot, window, panel):
    vary_from_property_editor(window, 2, "mass")
    assert panel.editor.paths() == ["manipulator.links[2].mass"]
    assert window.study_dock.isVisibleTo(window)
    panel.editor.set_numbers(0, "0.25, 2, 4")  # range: start, stop, count
    assert panel.run()
    wait_idle(qtbot, panel)
    assert panel.worker.state == "finished", panel.status.text()
    want = engine_result(window, panel)
    total = len(want.results)
    assert total == 4 and want.ok_count == 4
    model = panel.model
    assert model.rowCount() == total
    assert panel.table.model() is model
    for k, (got, exp) in enumerate(zip(model.results, want.results)):
        assert got.status == exp.status == "ok"
        assert np.array_equal(got.figures, exp.figures), k
    column = model.column_of("manipulator.links[2].mass")
    assert [float(model.index(k, column).data()) for k in range(total)] == [0.25, 0.25 + 1.75 / 3, 0.25 + 3.5 / 3, 2.0]
    peak1 = model.column_of("peak_tau1")
    assert [float(model.index(k, peak1).data()) for k in range(total)] == [r.figures[0, 0] for r in want.results]
    plots = panel.plots
    assert len(plots.scatter_items) == window.document.scene.manipulator.n
    for j, item in enumerate(plots.scatter_items):
        x, y = item.getData()
        assert len(x) == total
        assert list(y) == [r.figures[0, j] for r in want.results]
        assert list(x) == [v[0] for v in want.variants]
    assert list(plots.envelope) == [want.envelope()[f"peak_tau{j + 1}"]["value"] for j in range(3)]
    got_choice = [(c.joint, c.motor, c.gear) for c in panel.result.selection]
    assert got_choice == [(c.joint, c.motor, c.gear) for c in want.selection]
    assert panel.selection.table.rowCount() == 3
    assert "4 variants" in panel.status.text()


def test_vary_the_duration_from_the_dynamics_panel(window, panel):
    menu = window.vary_entries.context_menu(window.dynamics_panel.motionDuration)
    menu.findChild(QAction, "actionVaryInStudy").trigger()
    menu = window.vary_entries.context_menu(window.dynamics_panel.motionGoal)  # a vector: one entry per number
    menu.findChild(QAction, "actionVaryInStudy_motion.goal[1]").trigger()
    assert panel.editor.paths() == ["motion.duration", "motion.goal[1]"]
    doc = panel.editor.spec_document()
    assert doc["vary"][0] == {"path": "motion.duration", "range": [0.8, 1.2, 5.0]}
    assert doc["vary"][1]["range"] == pytest.approx([1.1 * 0.8, 1.1 * 1.2, 5.0])
    menu = window.vary_entries.context_menu(window.dynamics_panel.motionDuration)
    menu.findChild(QAction, "actionVaryInStudy").trigger()  # listed already: selected, not added again
    assert panel.editor.paths() == ["motion.duration", "motion.goal[1]"]
    panel.editor.remove_button.click()
    assert panel.editor.paths() == ["motion.goal[1]"]


def test_a_bad_entry_is_named_inline_and_nothing_runs(window, panel):
    vary_from_property_editor(window, 1, "mass")
    panel.editor.set_numbers(0, "1, 2, 0")  # a range of count 0
    assert not panel.run()
    assert not panel.is_running()
    text = panel.editor.error.text()
    assert text.startswith("vary[0] (manipulator.links[1].mass).range: count must be a whole number")
    assert panel.editor.error.isVisibleTo(panel)
    panel.editor.set_numbers(0, "1, two, 3")
    assert not panel.run()
    assert panel.editor.error.text().startswith("vary[0] (manipulator.links[1].mass).range:")
    assert "two" in panel.editor.error.text()


def run_and_cancel(qtbot, panel) -> None:
    """Run a 4,000-variant study of the entry in the table (a variant takes well under a
    millisecond: enough that it still runs when the cancel comes), cancel it once rows show, wait for the
    end: the rows shown are the batches that came back before the cancel, and no more."""
    panel.editor.set_numbers(0, "0.1, 5, 4000")
    assert panel.run()
    qtbot.waitUntil(lambda: panel.model.rowCount() > 0, timeout=RUN_TIMEOUT_MS)
    assert panel.cancel()
    wait_idle(qtbot, panel)
    assert panel.worker.state == "cancelled"
    shown = panel.model.rowCount()
    assert 0 < shown < 4000
    assert panel.status.text() == f"Cancelled: {shown} of 4000 variants came back (shown); no drive choice."


def test_cancel_ends_the_job_and_leaves_the_rows_that_came_back(qtbot, window, panel):
    vary_from_property_editor(window, 2, "mass")
    run_and_cancel(qtbot, panel)
    assert panel.run_button.isEnabled() and not panel.cancel_button.isEnabled()
    assert panel.result is None and not panel.selection.apply_button.isEnabled()


def test_apply_writes_the_drives_as_one_undo_step_and_a_rerun_shows_the_new_limits(qtbot, window, panel):
    doc = window.document
    before = [_drive_values(link.drive) for link in doc.scene.manipulator.links]
    vary_from_property_editor(window, 2, "mass")
    panel.editor.set_numbers(0, "0.5, 1, 2")
    assert panel.run()
    wait_idle(qtbot, panel)
    assert panel.worker.state == "finished"
    assert panel.plots.limits == [None, None, None]  # the scene's drives give no torque limit
    result = panel.result
    assert any(c.chosen for c in result.selection)
    expected = apply_selection(doc.scene, result.selection, result.study.catalog)
    steps = doc.undo_stack.count()
    assert panel.selection.apply_button.isEnabled()
    panel.selection.apply_button.click()
    assert doc.undo_stack.count() == steps + 1
    limits = [link.drive.torque_limit for link in doc.scene.manipulator.links]
    assert limits == [link.drive.torque_limit for link in expected.manipulator.links]
    assert [link.drive.gear_ratio for link in doc.scene.manipulator.links] == \
        [link.drive.gear_ratio for link in expected.manipulator.links]
    assert panel.run()
    wait_idle(qtbot, panel)
    assert panel.plots.limits == limits and all(v is not None for v in limits)
    doc.undo_stack.undo()
    assert [_drive_values(link.drive) for link in doc.scene.manipulator.links] == before


def _drive_values(drive) -> dict:
    return asdict(drive)


def test_reselect_with_drive_masses_matches_the_engine(qtbot, window, panel):
    vary_from_property_editor(window, 2, "mass")
    panel.editor.set_numbers(0, "0.5, 1.5, 2")
    assert panel.run()
    wait_idle(qtbot, panel)
    panel.selection.reselect_button.click()
    assert panel.is_running()
    wait_idle(qtbot, panel)
    assert panel.worker.state == "finished"
    want = engine_result(window, panel, drive_masses=True)
    assert len(panel.result.rounds) == len(want.rounds) and panel.result.converged == want.converged
    assert [(c.motor, c.gear) for c in panel.result.selection] == [(c.motor, c.gear) for c in want.selection]
    assert panel.model.rowCount() == 2
    for got, exp in zip(panel.model.results, want.results):
        assert np.array_equal(got.figures, exp.figures)


def test_save_and_load_the_spec(window, panel, tmp_path, monkeypatch):
    from raums_gui.app.dialogs import dialogs

    vary_from_property_editor(window, 1, "mass")
    panel.editor.mode.setCurrentIndex(panel.editor.mode.findData("random"))  # the range becomes a uniform draw
    panel.editor.samples.setValue(7)
    panel.editor.seed.setValue(11)
    path = tmp_path / "my_study.json"
    monkeypatch.setattr(dialogs, "save_study_spec", lambda parent, suggested="": str(path))
    monkeypatch.setattr(dialogs, "open_study_spec", lambda parent, directory="": str(path))
    assert panel.save_spec()
    saved = json.loads(path.read_text())
    assert saved == {"format": "raums-study", "version": 1, "problem": "inverse-dynamics", "method": "newton-euler",
                     "mode": "random", "samples": 7, "seed": 11,
                     "vary": [{"path": "manipulator.links[1].mass", "uniform": [2.0, 3.0]}]}
    panel.editor.clear()
    assert panel.load_spec()
    assert panel.editor.spec_document() == saved
    path.write_text(json.dumps({**saved, "vary": [{"path": "manipulator.links[1].mass", "values": []}]}))
    assert not panel.load_spec()
    assert "vary[0] (manipulator.links[1].mass).values" in panel.editor.error.text()


def test_where_to_run_is_remembered(window, panel, qtbot):
    panel.where.setCurrentIndex(panel.where.findData("scheduler"))
    panel.scheduler.setText("tcp://10.0.0.5:8786")
    panel.scheduler.editingFinished.emit()
    panel.workers.setValue(3)
    other = StudyPanel(window.document)
    qtbot.addWidget(other)
    assert other.where.currentData() == "scheduler" and other.scheduler.text() == "tcp://10.0.0.5:8786"
    assert other.workers.value() == 3 and other.catalog.text() == DEFAULT_CATALOG
    panel.scheduler.setText("10.0.0.5")
    vary_from_property_editor(window, 1, "mass")
    assert not panel.run()
    assert "tcp://HOST:PORT" in panel.editor.error.text()


def test_closing_the_window_cancels_a_running_study(qtbot, window, panel):
    from raums_gui.app.threads import registry

    vary_from_property_editor(window, 2, "mass")
    panel.editor.set_numbers(0, "0.1, 5, 4000")
    assert panel.run()
    assert panel.worker in registry.running()
    qtbot.waitUntil(lambda: panel.model.rowCount() > 0, timeout=RUN_TIMEOUT_MS)
    window.document.undo_stack.setClean()
    window.close()
    assert panel.worker.token.should_cancel()
    assert panel.worker.wait(0)  # its thread has ended: closing waited for it
    qtbot.waitUntil(lambda: panel.worker not in registry.running(), timeout=RUN_TIMEOUT_MS)
    assert panel.model.rowCount() < 4000


def test_a_name_field_has_no_vary_entry(window):
    doc = window.document
    doc.select(doc.scene.manipulator.links[0])
    name = next(f for f in window.property_editor.fields.values() if getattr(f.binding, "attr", "") == "name")
    menu = window.vary_entries.context_menu(name)
    assert menu.findChild(QAction, "actionVaryInStudy") is None
    assert menu.actions()  # the field's own entries (undo, copy, paste…) stay


def test_a_right_click_on_a_field_offers_the_entry(window, panel):
    from PySide6.QtCore import QPoint, QTimer
    from PySide6.QtGui import QContextMenuEvent
    from PySide6.QtWidgets import QApplication

    doc = window.document
    doc.select(doc.scene.manipulator.links[2])
    field = window.property_editor.field("mass")
    chosen = []

    def choose():  # inside the menu's own event loop
        menu = QApplication.activePopupWidget()
        if menu is None:
            QTimer.singleShot(20, choose)
            return
        action = menu.findChild(QAction, "actionVaryInStudy")
        chosen.append(action is not None)
        if action is not None:
            action.trigger()
        menu.close()

    QTimer.singleShot(0, choose)
    at = QPoint(4, 4)
    QApplication.sendEvent(field, QContextMenuEvent(QContextMenuEvent.Reason.Mouse, at, field.mapToGlobal(at)))
    assert chosen == [True]
    assert panel.editor.paths() == ["manipulator.links[2].mass"]


def test_no_scheduler_at_the_address_is_one_line_in_the_status(qtbot, window, panel):
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]  # free once closed: nothing listens there
    vary_from_property_editor(window, 1, "mass")
    panel.where.setCurrentIndex(panel.where.findData("scheduler"))
    panel.scheduler.setText(f"tcp://127.0.0.1:{port}")
    assert panel.run()
    wait_idle(qtbot, panel)
    assert panel.worker.state == "failed"
    text = panel.status.text()
    assert text.startswith(f"The study failed: tcp://127.0.0.1:{port}: ") and "\n" not in text
    assert panel.model.rowCount() == 0 and panel.run_button.isEnabled()


@pytest.fixture(scope="module")
def cluster(request):
    from dask_cluster import start_cluster

    return start_cluster(request, 1)


def test_a_study_on_a_dask_cluster_runs_and_cancels(qtbot, window, panel, cluster):
    address, _ = cluster
    vary_from_property_editor(window, 2, "mass")
    panel.editor.set_numbers(0, "0.25, 2, 3")
    panel.where.setCurrentIndex(panel.where.findData("scheduler"))
    panel.scheduler.setText(address)
    assert panel.run()
    wait_idle(qtbot, panel)
    assert panel.worker.state == "finished", panel.status.text()
    assert panel.result.ran_on == address
    want = engine_result(window, panel)  # on this machine
    assert panel.model.rowCount() == 3
    for got, exp in zip(panel.model.results, want.results):
        assert np.array_equal(got.figures, exp.figures)
    run_and_cancel(qtbot, panel)
