"""The Study dock in Russian (issue #14): walked before and after a study of two variants with a
drive choice — the spec editor (its kind selector included), where to run, the tabs, the
variants' headers, the plots' axes and legends, the drive choice — and no English may be left."""
from __future__ import annotations

import pytest

pytest.importorskip("pytestqt")

from test_study_dock import RUN_TIMEOUT_MS, vary_from_property_editor, wait_idle  # noqa: E402
from view_walk import english_left, walk  # noqa: E402


@pytest.fixture
def panel(window):
    window.study_panel.workers.setValue(1)
    return window.study_panel


def test_the_study_dock_is_russian_before_and_after_a_study(russian, qtbot, window, panel):
    items = walk(window.study_dock)
    assert ("studyDock.windowTitle", "Серии") in items
    vary_from_property_editor(window, 2, "mass")
    panel.editor.set_numbers(0, "0.25, 2, 2")
    items += walk(window.study_dock)
    assert panel.run()
    wait_idle(qtbot, panel)
    assert panel.worker.state == "finished", panel.status.text()
    qtbot.waitUntil(lambda: panel.model.rowCount() == 2, timeout=RUN_TIMEOUT_MS)
    items += walk(window.study_dock)
    assert any(t == "значения" or t == "диапазон" for _, t in items)
    assert not english_left(items)
