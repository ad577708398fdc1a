"""The window the desktop application shows first (``create_main_window(deferred=True)``): its
analysis views and its Study dock are made after the first paint, one an event-loop turn, and at
once when something needs them before that (a view's menu action, a finished run, "Vary in
Study…"). Offscreen; real widgets."""
from __future__ import annotations

from raums_gui.app import create_main_window
from raums_gui.app.analysis.controller import VIEWS


def _deferred(qtbot, path):
    w = create_main_window(str(path), deferred=True)
    qtbot.addWidget(w)
    return w


def _close(w):
    w.document.undo_stack.setClean()
    w.close()


def test_views_and_study_dock_are_made_after_the_first_paint(qtbot, scene_file):
    w = _deferred(qtbot, scene_file)
    try:
        a = w.analysis
        assert a.built == [] and w.study_panel is None  # nothing of them before the window shows
        assert [d.objectName() for d in a.docks.values()] == [v[1] for v in VIEWS]
        assert not hasattr(a, "terms")
        w.show()
        qtbot.waitUntil(lambda: a.views_ready() and w.study_panel is not None, timeout=60000)
        assert a.built == [v[0] for v in VIEWS]
        for attr, *_ in VIEWS:
            assert a.docks[attr].widget() is getattr(a, attr)
        assert w.study_dock.widget() is w.study_panel
        assert set(a.jobs()) >= {a.terms.runner, a.energy.compare, a.inner.rt_job, a.runs.runner}
    finally:
        _close(w)


def test_a_view_asked_for_before_it_is_made_is_made_at_once(qtbot, scene_file):
    w = _deferred(qtbot, scene_file)
    try:
        w.actionShowJointReactions.trigger()  # before any paint
        a = w.analysis
        assert a.views_ready()
        assert a.docks["reactions"].widget() is a.reactions
        assert a.reactions.record is None  # no run yet: the view shows "run … first"
    finally:
        _close(w)


def test_a_run_finished_before_the_views_are_made_reaches_them(qtbot, scene_file):
    w = _deferred(qtbot, scene_file)
    try:
        panel = w.dynamics_panel
        panel.set_problem("inverse-dynamics")
        with qtbot.waitSignal(panel.runFinished, timeout=120000):
            panel.run()
        a = w.analysis
        assert a.views_ready()  # made when the run's record arrived
        record = a.history.latest("inverse-dynamics")
        assert record is not None and a.terms.record is record and a.reactions.record is record
    finally:
        _close(w)


def test_vary_in_study_before_the_study_dock_is_made_makes_it(qtbot, scene_file):
    w = _deferred(qtbot, scene_file)
    try:
        assert w.study_panel is None
        w.vary_entries.requested.emit("manipulator.links[0].mass", 1.0)
        assert w.study_panel is not None and w.study_dock.widget() is w.study_panel
    finally:
        _close(w)
