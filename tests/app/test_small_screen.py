"""The main window on a 1366×768 screen, as a user with a laptop sees it: the bottom tabs with
icons and short titles that are not cut (the full title in the tab's tool tip and the View menu),
the dynamics inputs without scrolling, the round trip's button whole, legends beside the graphs
(never over a curve), radians as radians on the axes, numbers rounded alike in every view, and
every export dialog starting in the scene's folder.

The window lays itself out for a small screen when the screen is under 900 px high (Qt's
offscreen screen is); the tests ask for that layout, so that they hold on any display.
"""
from __future__ import annotations

import math
import os

import numpy as np
import pytest

pytest.importorskip("pytestqt")

from PySide6.QtCore import QEvent, QPoint  # noqa: E402
from PySide6.QtGui import QHelpEvent  # noqa: E402
from PySide6.QtWidgets import QApplication, QScrollArea, QTabBar, QToolTip  # noqa: E402

from raums_gui.io import save_scene  # noqa: E402
from raums_gui.problems.results import ResultTable  # noqa: E402


TIMEOUT = 90000  # ms: the first use of a kernel may compile it
FULL_TITLES = {"resultsPlotDock": "Results Plot", "resultsTableDock": "Results Table", "torqueTermsDock": "Torque Terms",
               "jointReactionsDock": "Joint Reactions", "driveSizingDock": "Drive Sizing",
               "energyDock": "Energy and Integrators", "innerWorkingsDock": "Inner Workings",
               "runHistoryDock": "Run History", "studyDock": "Study"}


@pytest.fixture
def laptop(make_window, scene_file, qtbot):
    """The main window on the test arm at 1366×768, shown."""
    w = make_window(scene_file)
    w.resize(1366, 768)
    w.apply_default_layout(small=True)  # what a 1366×768 screen gets
    w.show()
    qtbot.waitExposed(w)
    QApplication.processEvents()
    return w


def bottom_tabs(window) -> QTabBar:
    tabs = window.dock_tabs
    bars = [b for b in window.findChildren(QTabBar) if b.isVisible()
            and any(tabs.dock_at(b, i) is window.plot_dock for i in range(b.count()))]
    assert len(bars) == 1, [[b.tabText(i) for i in range(b.count())] for b in bars]
    return bars[0]


def run(window, qtbot, problem):
    panel, a = window.dynamics_panel, window.analysis
    errors = []
    panel.show_error = errors.append
    panel.set_problem(problem)
    before = len(a.history)
    assert panel.run()
    qtbot.waitUntil(lambda: len(a.history) > before, timeout=TIMEOUT)
    qtbot.waitUntil(lambda: not a.busy(), timeout=TIMEOUT)
    assert not errors, errors


def _tab_tip(bar, index) -> str:
    rect = bar.tabRect(index)
    QApplication.sendEvent(bar, QHelpEvent(QEvent.Type.ToolTip, rect.center(), bar.mapToGlobal(rect.center())))
    tip = QToolTip.text()
    QToolTip.hideText()
    return tip


def _check_tabs(window, bar):
    """Every tab in sight with an icon and its dock's full title as tool tip; each text shown
    whole; the raised dock's tab shows its short title, and a tab without its title would not
    have room for it. Returns the tabs' texts."""
    from raums_gui.app.widgets.dock_tabs import full_title

    fm = bar.fontMetrics()
    texts = []
    for i in range(bar.count()):
        text, rect, dock = bar.tabText(i), bar.tabRect(i), window.dock_tabs.dock_at(bar, i)
        assert dock is not None and not bar.tabIcon(i).isNull()
        assert len(text) <= 9 and text in ("", window.dock_tabs.short[dock]), text
        assert rect.width() >= fm.horizontalAdvance(text) + bar.iconSize().width(), text  # not elided
        assert rect.right() <= bar.width(), text  # every tab in sight, no scrolling
        assert _tab_tip(bar, i) == full_title(dock) and full_title(dock) not in ("", text)
        texts.append(text)
    used = sum(bar.tabRect(i).width() for i in range(bar.count()))
    for i, text in enumerate(texts):
        if not text:
            assert used + fm.horizontalAdvance(window.dock_tabs.short[window.dock_tabs.dock_at(bar, i)]) > bar.width()
    assert texts[bar.currentIndex()] == window.dock_tabs.short[window.dock_tabs.dock_at(bar, bar.currentIndex())]
    return texts


def test_tabs_show_short_titles_whole_with_icons_and_the_full_title_as_tool_tip(laptop):
    bar = bottom_tabs(laptop)
    assert bar.count() == len(FULL_TITLES)  # on a small screen the Results Table is a tab here too
    texts = _check_tabs(laptop, bar)
    assert texts[0] == "Plot" and texts.count("") <= 2  # in English nearly every short title fits
    for i in range(bar.count()):
        assert _tab_tip(bar, i) == FULL_TITLES[laptop.dock_tabs.dock_at(bar, i).objectName()]
    # the View menu names the docks in full
    toggles = {a.objectName(): a.text() for a in laptop.view_toggles}
    assert toggles["actionShow_torqueTermsDock"] == "Torque Terms"
    assert toggles["actionShow_energyDock"] == "Energy and Integrators"


@pytest.fixture
def russian_laptop(russian, laptop):
    return laptop


def test_russian_tabs_fit_with_the_raised_one_named(russian_laptop, qtbot):
    """Nine Russian short titles do not fit 1366×768: the raised tab shows its title, then those
    that fit, the others their icons (the full title in the tool tip); raising a tab names it."""
    from raums_gui.app.widgets.dock_tabs import full_title

    w = russian_laptop
    bar = bottom_tabs(w)
    qtbot.waitUntil(lambda: any(not bar.tabText(i) for i in range(bar.count())), timeout=5000)
    texts = _check_tabs(w, bar)
    assert texts[bar.currentIndex()] == "Графики" and texts.count("") >= 1
    energy = next(i for i in range(bar.count()) if w.dock_tabs.dock_at(bar, i).objectName() == "energyDock")
    bar.setCurrentIndex(energy)
    qtbot.waitUntil(lambda: bar.tabText(energy) == "Энергия", timeout=5000)
    assert _check_tabs(w, bar)[energy] == "Энергия"
    toggles = {a.objectName(): a.text() for a in w.view_toggles}
    named = {d.objectName(): full_title(d) for d in w.dock_tabs.short}
    assert all(toggles[f"actionShow_{name}"] == title != "" for name, title in named.items())  # in full, tab or not
    # a dock taken out of the bar has its title again
    dock = w.dock_tabs.dock_at(bar, (energy + 1) % bar.count())
    dock.setFloating(True)
    qtbot.waitUntil(lambda: dock.windowTitle() == w.dock_tabs.short[dock], timeout=5000)
    dock.setFloating(False)


def test_russian_tabs_fit_in_a_window_that_restores_the_layout(russian, make_window, scene_file, qtbot):
    """The next window restores the layout the last one left and is laid out afresh (Qt shows an
    old tab bar a moment while it does): every title that fits shows there too."""
    first = make_window(scene_file)
    first.resize(1366, 768)
    first.show()
    qtbot.waitExposed(first)
    first.close()  # its layout saved
    w = make_window(scene_file)
    w.resize(1366, 768)
    w.apply_default_layout(small=True)  # and laid out afresh on it (View → Reset Layout)
    w.show()
    qtbot.waitExposed(w)

    def one_bar():
        try:
            return bottom_tabs(w)
        except AssertionError:  # Qt's old bar still shows
            return None

    qtbot.waitUntil(lambda: one_bar() is not None, timeout=5000)
    bar = bottom_tabs(w)
    qtbot.waitUntil(lambda: any(not bar.tabText(i) for i in range(bar.count())), timeout=5000)
    qtbot.wait(100)  # the titles are fitted on the next event-loop turns
    _check_tabs(w, bar)


def test_the_window_picks_its_layout_by_the_screen(window):
    from PySide6.QtGui import QGuiApplication

    from raums_gui.app.main_window import SMALL_SCREEN_HEIGHT

    small = QGuiApplication.primaryScreen().availableGeometry().height() < SMALL_SCREEN_HEIGHT
    assert (window.table_dock in window.tabifiedDockWidgets(window.plot_dock)) == small
    window.apply_default_layout(small=False)  # a tall screen: the table under Dynamics
    assert window.table_dock not in window.tabifiedDockWidgets(window.plot_dock)
    assert window.dockWidgetArea(window.table_dock) == window.dockWidgetArea(window.dynamics_dock)


def test_dynamics_inputs_fit_without_scrolling(laptop):
    scroll = laptop.dynamics_panel.findChild(QScrollArea)
    assert scroll.isVisible() and scroll.verticalScrollBar().maximum() == 0
    assert laptop.dynamics_panel.runButton.isVisible()
    # and the left side still shows components over properties
    assert laptop.tree_dock.isVisible() and laptop.property_dock.isVisible()


def _scroll_area_of(widget) -> QScrollArea:
    while not isinstance(widget, QScrollArea):
        widget = widget.parentWidget()
    return widget


def test_the_round_trip_button_is_whole(laptop, qtbot):
    run(laptop, qtbot, "inverse-dynamics")
    laptop.actionShowInnerWorkings.trigger()
    QApplication.processEvents()
    b = laptop.analysis.inner.rt_button
    assert b.isVisible() and b.isEnabled() and b.text() == "Compute round trip"
    assert b.width() >= b.sizeHint().width()
    viewport = _scroll_area_of(b).viewport()
    left = b.mapTo(viewport, QPoint(0, 0)).x()
    assert 0 <= left and left + b.width() <= viewport.width()  # no part of it outside the visible area


def test_legends_sit_beside_the_graphs(laptop, qtbot):
    run(laptop, qtbot, "inverse-dynamics")
    plot = laptop.results_plot
    plot.set_quantities(["q", "tau"])
    laptop.actionShowTorqueTerms.trigger()
    QApplication.processEvents()
    pis = [plot.plots[k].getPlotItem() for k in ("q", "tau")] + [laptop.analysis.terms.plot.getPlotItem()]
    for pi in pis:
        assert pi.legend is not None and pi.legend.items  # it lists the curves
        legend, graph = pi.legend.sceneBoundingRect(), pi.vb.sceneBoundingRect()
        assert legend.height() > 0 and not legend.intersects(graph)


def small_angle_table(scene):
    """A run of ``scene``'s arm whose joint angles stay within a milliradian."""
    from raums_gui.model.robot import compile_manipulator

    model = compile_manipulator(scene.manipulator)
    t = np.linspace(0.0, 1.0, 101)
    q = 6e-4 * np.sin(math.pi * t)[:, None] * np.ones((1, model.n))
    table = ResultTable.for_model(model, len(t), problem="inverse-dynamics")
    table.append({"t": t, "q": q, "qd": np.gradient(q, t, axis=0), "qdd": np.zeros_like(q), "tau": 10 * q})
    return table


def test_small_angles_show_as_radians(scene, qtbot):
    from raums_gui.app.panels.results_plot import ResultsPlot

    plot = ResultsPlot()
    qtbot.addWidget(plot)
    plot.resize(700, 500)
    plot.show()
    plot.set_table(small_angle_table(scene))
    plot.set_quantities(["q"])
    QApplication.processEvents()
    axis = plot.plots["q"].getPlotItem().getAxis("left")
    label = axis.labelString()
    assert "q [rad]" in label and "(x" not in label and "mrad" not in label
    assert axis.autoSIPrefixScale == 1.0
    lo, hi = axis.range
    assert 0 < hi < 1e-3
    ticks = [s for _level, spots in axis.tickValues(lo, hi, axis.height()) for s in
             axis.tickStrings(spots, axis.autoSIPrefixScale, spots[1] - spots[0] if len(spots) > 1 else 1.0)]
    assert ticks and all(abs(float(s.replace("−", "-"))) < 1e-3 for s in ticks)  # 0.0006, not 600


def test_noise_reads_zero_alike_in_drive_sizing_and_torque_terms(make_window, scene, tmp_path, qtbot):
    """Joint 1 turns about the vertical and stands still while the others swing in a vertical
    plane through it: its torque is zero, up to rounding noise, and every view says 0."""
    scene.motion.start = [0.0, 0.1, 0.2]
    scene.motion.goal = [0.0, 1.1, 1.2]
    scene.loads = []
    path = tmp_path / "still_base.json"
    save_scene(scene, path)
    w = make_window(path)
    run(w, qtbot, "inverse-dynamics")
    terms, drives = w.analysis.terms, w.analysis.drives
    peak_terms = [terms.peaks.item(j, 1).text() for j in range(3)]
    peak_drives = [drives.table.item(j, drives.COL["peak"]).text() for j in range(3)]
    assert peak_terms == peak_drives  # one formatting, one rounding
    assert peak_terms[0] == "0" and peak_terms[1] != "0"
    # the Results Table's cells: joint 1's torque is noise beside the others' N·m, so every cell reads 0
    model = w.results_table.results_model()
    table = model.table
    tau1, tau2 = table.index("tau1"), table.index("tau2")
    assert 0 < np.abs(table.data[: table.n_rows, tau1]).max() < 1e-9  # noise there is, and it is small
    cells = {model.data(model.index(r, tau1)) for r in range(model.rowCount())}
    assert cells == {"0"}
    assert model.data(model.index(model.rowCount() // 2, tau2)) not in ("", "0")


def test_every_export_dialog_starts_in_the_scene_folder(window, scene_file, fake_dialogs, qtbot):
    folder = str(scene_file.parent)
    window.results_plot._export_dialog("png")
    window.analysis.terms.plot.export_action.trigger()
    window.files.export_results()
    window.files.export_urdf()
    window.analysis.write_report()
    asked = {c[0]: c[1] for c in fake_dialogs.calls
             if c[0] in ("export_plot", "export_results", "save_urdf", "choose_report_folder")}
    assert set(asked) == {"export_plot", "export_results", "save_urdf", "choose_report_folder"}
    for name, suggested in asked.items():
        assert os.path.dirname(suggested) == folder, (name, suggested)
    # after an export elsewhere, the scene's next export starts there
    elsewhere = scene_file.parent.parent / "exports"
    elsewhere.mkdir()
    fake_dialogs.export_plot_path = elsewhere / "terms.png"
    window.analysis.terms.plot.export_action.trigger()
    assert fake_dialogs.export_plot_path.exists()
    window.results_plot._export_dialog("svg")
    assert os.path.dirname(fake_dialogs.calls[-1][1]) == str(elsewhere)


def test_russian_property_fields_fit_the_dock(russian_laptop):
    """A link's, joint's, drive's and the manipulator's properties in Russian at 1366×768: no
    field reaches past the visible area (the z column included; a row with a long label puts
    its fields under it), a long group title is elided with the full title as tool tip, the DH
    convention combo shows the convention's name."""
    from raums_gui.app.widgets.elided import SectionBox

    w = russian_laptop
    editor = w.property_editor
    man = w.document.scene.manipulator
    for component in (man.links[1], man.links[1].joint, man.links[1].drive, man):  # the link's long labels wrap
        w.document.select(component)
        QApplication.processEvents()
        viewport = editor.scroll.viewport()
        assert editor.fields and editor.content.width() <= viewport.width()
        for name, field in editor.fields.items():
            left = field.mapTo(viewport, QPoint(0, 0)).x()
            assert field.isVisible() and 0 <= left and left + field.width() <= viewport.width(), name
    boxes = {b.full_title: b for b in editor.content.findChildren(SectionBox)}
    tool = boxes["Точка инструмента (в системе координат последнего звена)"]
    assert tool.title().endswith("…") and tool.toolTip() == tool.full_title
    assert tool.fontMetrics().horizontalAdvance(tool.title()) <= tool.width()
    manipulator = boxes["Манипулятор"]
    assert manipulator.title() == manipulator.full_title and manipulator.toolTip() == ""
    dh = next(f for f in editor.fields.values() if f.metaObject().className() == "ChoiceEdit")
    assert dh.currentText().startswith("Стандартная (") and dh.shown_text() == "Стандартная"


def test_problem_combo_shows_a_short_name_closed_and_the_full_one_open(laptop, qtbot):
    combo = laptop.dynamics_panel.problemSelector
    full = combo.currentText()
    assert full.startswith("Inverse dynamics — ")
    assert combo.shown_text() == "Inverse dynamics"  # the name, not a cut sentence
    pos = combo.rect().center()
    QApplication.sendEvent(combo, QHelpEvent(QEvent.Type.ToolTip, pos, combo.mapToGlobal(pos)))
    assert QToolTip.text().startswith(full + "\n")  # then the combo's own tip
    QToolTip.hideText()
    combo.showPopup()
    view = combo.view()
    qtbot.waitUntil(view.isVisible, timeout=5000)
    assert all(view.visualRect(combo.model().index(i, 0)).width() >= view.fontMetrics().horizontalAdvance(
        combo.itemText(i)) for i in range(combo.count()))  # the list shows every item whole
    combo.hidePopup()
    # where there is room, the whole text shows
    combo.resize(combo.fontMetrics().horizontalAdvance(full) + 80, combo.height())
    assert combo.shown_text() == full


def test_russian_dynamics_inputs_fit_the_dock(russian_laptop):
    """The Dynamics panel in Russian at 1366×768, both problems: every field inside the visible
    width (a right-aligned number is not pushed out of sight by long group titles); a title that
    does not fit is elided, the full one in the tool tip."""
    from raums_gui.app.widgets.elided import SectionBox

    panel = russian_laptop.dynamics_panel
    scroll = panel.findChild(QScrollArea)
    for problem in ("inverse-dynamics", "forward-dynamics"):
        panel.set_problem(problem)
        QApplication.processEvents()
        viewport = scroll.viewport()
        assert scroll.widget().width() <= viewport.width()
        for row in panel._rows:
            for field in row.fields:
                if field.isVisible():
                    left = field.mapTo(viewport, QPoint(0, 0)).x()
                    assert 0 <= left and left + field.width() <= viewport.width(), field.objectName()
        for box in scroll.widget().findChildren(SectionBox):
            assert box.fontMetrics().horizontalAdvance(box.title()) <= box.width()
            assert box.toolTip() in ("", box.full_title)
