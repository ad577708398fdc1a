"""The analysis views say they are working: from the moment a run ends until their result is
in, Torque Terms, Joint Reactions, Drive Sizing and Energy show "Computing…" over a progress bar
(the share done for the views whose computation reports it, a busy bar for the others) instead
of "Run a problem (F5)…"; then their content.

Runs offscreen; every dialog is faked (conftest)."""
from __future__ import annotations

import shutil

import pytest

pytest.importorskip("pytestqt")

from raums_gui.app import SCENES  # noqa: E402

TIMEOUT = 120000  # ms: the first use of a kernel may compile it


def test_views_show_computing_with_progress_until_their_result(make_window, qtbot, tmp_path):
    path = tmp_path / "puma560.json"
    shutil.copy(SCENES / "puma560.json", path)
    w = make_window(path)
    a, panel = w.analysis, w.dynamics_panel
    views = {"terms": a.terms, "reactions": a.reactions, "drives": a.drives}
    for view in views.values():
        assert not view.page.progress_shown() and "F5" in view.page.placeholder.text()
    seen = {}

    def at_run_end(_table):  # after the controller has handed the run to the views
        for key, view in views.items():
            bar = view.page.progress
            seen[key] = (view.page.progress_shown(), view.page.placeholder.text(), bar.minimum(), bar.maximum())

    panel.runFinished.connect(at_run_end)
    errors = []
    panel.show_error = errors.append
    with qtbot.waitSignal(panel.runFinished, timeout=TIMEOUT):
        w.actionRun.trigger()  # F5: inverse dynamics, the scene's choice
    assert not errors, errors
    for key in views:
        shown, text, low, high = seen[key]
        assert shown and text.startswith("Computing") and "F5" not in text, (key, seen[key])
    assert seen["terms"][2:] == (0, 1000) and seen["reactions"][2:] == (0, 1000)  # the share done
    assert seen["drives"][2:] == (0, 0)  # busy: its computation does not report a share
    qtbot.waitUntil(lambda: not a.busy(), timeout=TIMEOUT)
    for view in views.values():
        assert view.result is not None and view.page.content_shown() and not view.page.progress_shown()
