"""The analysis views in Russian (issue #14): each view is walked after real runs — placeholders,
headers, buttons, switches, combo items, table headers, tool tips, plot axes and legends — and
no English may be left (tests/app/untranslated.py: units, symbols, acronyms and the scene's
names allowed)."""
from __future__ import annotations

import pytest

pytest.importorskip("pytestqt")

from raums_gui.app import SCENES  # noqa: E402
from raums_gui.app.analysis.joint_reactions import BASE  # noqa: E402
from raums_gui.io import load_scene, save_scene  # noqa: E402
from raums_gui.model.components import Simulation, TorqueInput  # noqa: E402

from untranslated import menu_texts, widget_texts  # noqa: E402
from view_walk import english_left, walk  # noqa: E402
from test_analysis_views import TIMEOUT, run, warm_kernels  # noqa: E402,F401

def test_the_views_before_a_run_are_russian(russian, window):
    a = window.analysis
    items = []
    for attr in ("terms", "reactions", "drives", "energy", "inner", "runs"):
        items += walk(a.docks[attr])
    assert not english_left(items)
    menu = menu_texts(window.menus["analysisMenu"])
    assert ("/analysisMenu/actionShowTorqueTerms.text", "&Составляющие моментов") in menu
    assert not english_left(menu)


def test_torque_terms_reactions_and_drives_are_russian(russian, window, qtbot):
    run(window, qtbot, "inverse-dynamics")
    a = window.analysis
    terms, reactions, drives = a.terms, a.reactions, a.drives
    assert terms.page.content_shown() and reactions.page.content_shown() and drives.page.content_shown()
    items = walk(terms)
    terms.set_mode("stacked")
    terms.set_joint(1)
    items += walk(terms)
    assert terms.peaks.horizontalHeaderItem(1).text() == "τ [Н·м]"
    assert terms.plot.getPlotItem().getAxis("bottom").labelText == "t [с]"
    items += walk(reactions)
    reactions.set_frame("world")
    items += walk(reactions)
    reactions.set_joint(BASE)
    items += walk(reactions)
    assert "Реакция основания" in reactions.base_label.text()
    items += walk(drives)
    drives.set_side("motor")
    items += walk(drives)
    assert drives.table.horizontalHeaderItem(drives.COL["peak"]).text() == "Пиковый τm [Н·м]"
    drives.set_envelope("linear")
    qtbot.waitUntil(lambda: not drives.is_busy(), timeout=TIMEOUT)
    items += walk(drives)
    assert drives.badges("Torque") and set(drives.badges("Torque")) <= {"pass", "fail"}
    assert not english_left(items)


@pytest.fixture
def coarse_euler_file(tmp_path):
    """The planar 2-link arm falling under gravity, integrated by the explicit Euler method at a
    coarse step: it gains energy (the energy view warns)."""
    s = load_scene(SCENES / "planar_2link.json")
    s.simulation = Simulation(duration=1.0, dt=0.01, integrator="euler", initial_q=[0.0, 0.0], initial_qd=[0.0, 0.0],
                              torques=TorqueInput(type="zero"))
    path = tmp_path / "swing.json"
    save_scene(s, path)
    return path


def test_energy_and_the_integrator_comparison_are_russian(russian, make_window, qtbot, coarse_euler_file):
    w = make_window(coarse_euler_file)
    run(w, qtbot, "forward-dynamics")
    view = w.analysis.energy
    assert view.warning_shown() and "Рост энергии" in view.warning.text()
    items = walk(view)
    assert view.compare_integrators()
    qtbot.waitUntil(lambda: view.comparison is not None, timeout=TIMEOUT)
    items += walk(view)
    assert "эталон" in view.compare_status.text()
    assert not english_left(items)


def test_inner_workings_and_the_round_trip_are_russian(russian, window, qtbot):
    window.show()  # the matrices are computed only while the view shows
    qtbot.waitExposed(window)
    run(window, qtbot, "inverse-dynamics")
    view = window.analysis.inner
    window.analysis.show_view("inner")
    qtbot.waitUntil(lambda: view.inner is not None and view.cross is not None, timeout=TIMEOUT)
    items = walk(view)
    view.matrices.select("group:U")
    items += walk(view)
    view.matrices.select("J_1")
    items += walk(view)
    assert view.compute_round_trip()
    qtbot.waitUntil(lambda: view.round_trip is not None, timeout=TIMEOUT)
    items += walk(view)
    assert "совпадают" in view.cross_label.text() and "Отсчёт" in view.header.text()
    assert not english_left(items)


def test_the_run_history_is_russian(russian, window, qtbot):
    run(window, qtbot, "inverse-dynamics")
    run(window, qtbot, "inverse-dynamics", method="newton-euler")
    view = window.analysis.runs
    qtbot.waitUntil(lambda: view.difference is not None, timeout=TIMEOUT)
    items = walk(view)
    assert any("обратная" in t for _, t in items)
    assert view.runA.itemText(0).endswith("101 строка")  # 101: the plural form of 1
    run(window, qtbot, "forward-dynamics")  # another time grid: the comparison interpolates, and says so
    view.set_pair(1, 3)
    qtbot.waitUntil(lambda: view.difference is not None and view.difference.interpolated, timeout=TIMEOUT)
    assert "сетки по времени различаются" in view.status.text()
    items += walk(view)
    assert not english_left(items)


def test_write_report_writes_it_in_the_interface_language(russian, window, qtbot, fake_dialogs, tmp_path):
    a = window.analysis
    folder = tmp_path / "report"
    with qtbot.waitSignal(a.reportWritten, timeout=3 * TIMEOUT) as written:
        assert a.write_report(str(folder))
        assert a.drives.report_label.text().startswith("Запись отчёта в ")
        assert not english_left([("reportStatus", a.drives.report_label.text().replace(str(folder), ""))])
    html = (folder / "report.html").read_text(encoding="utf-8")
    assert str(folder / "report.html") in written.args[0]
    assert '<html lang="ru">' in html and "<h2>Подбор приводов</h2>" in html
    assert a.drives.report_label.text().startswith("Отчёт составлен: ")
    assert not english_left(widget_texts(a.drives))
