"""The engineering-analysis views (issue #6) in the main window, after real runs through the
dynamics panel: torque terms, joint reactions, drive sizing, energy and integrators, inner
workings (matrices, cross-check, round trip), run history, report.

Runs offscreen (``QT_QPA_PLATFORM=offscreen``); every dialog is faked (conftest).
"""
from __future__ import annotations


import numpy as np
import pytest

pytest.importorskip("pytestqt")

from PySide6.QtCore import Qt  # noqa: E402
from PySide6.QtGui import QAction, QGuiApplication  # noqa: E402
from PySide6.QtWidgets import QDockWidget, QMenu  # noqa: E402

from raums_gui import analysis  # noqa: E402
from raums_gui.dynamics import mass_matrix  # noqa: E402
from raums_gui.io import load_scene, save_scene  # noqa: E402
from raums_gui.model.components import Simulation, TorqueInput  # noqa: E402
from raums_gui.problems.runner import solve  # noqa: E402

from raums_gui.app import SCENES  # noqa: E402
from plot_checks import _pixels, check_png, check_svg  # noqa: E402

TIMEOUT = 90000  # ms: the first use of a kernel may compile it


@pytest.fixture(scope="module", autouse=True)
def warm_kernels():
    """Load (or compile) the dynamics and analysis kernels once, outside the timed waits."""
    scene = load_scene(SCENES / "planar_2link.json")
    for problem in ("inverse-dynamics", "forward-dynamics"):
        table = solve(scene, problem)
    analysis.torque_terms_of(table, scene)
    analysis.joint_reactions_of(table, scene)
    analysis.method_cross_check_of(table, scene)
    analysis.energy_balance(table, scene)


def run(window, qtbot, problem, method="lagrange-euler"):
    """Run ``problem`` through the dynamics panel; wait for the run and the analysis views."""
    panel = window.dynamics_panel
    errors = []
    panel.show_error = errors.append
    panel.set_problem(problem)
    panel.set_method(method)
    a = window.analysis
    before = len(a.history)
    assert panel.run()
    qtbot.waitUntil(lambda: len(a.history) > before, timeout=TIMEOUT)
    qtbot.waitUntil(lambda: not a.busy(), timeout=TIMEOUT)
    assert not errors, errors
    return a.history.records[-1]


@pytest.fixture
def swing_file(tmp_path):
    """``swing_file(integrator, dt, duration=2.0)``: a scene file of the bundled planar 2-link
    arm falling from horizontal under gravity, no drive torques (the energy must balance)."""

    def make(integrator, dt, duration=2.0):
        s = load_scene(SCENES / "planar_2link.json")
        s.simulation = Simulation(duration=duration, dt=dt, integrator=integrator, initial_q=[0.0, 0.0],
                                  initial_qd=[0.0, 0.0], torques=TorqueInput(type="zero"))
        path = tmp_path / f"swing_{integrator}_{dt:g}.json"
        save_scene(s, path)
        return path

    return make


# --------------------------------------------------------------------------------------------


def test_analysis_menu_and_docks(window):
    names = {d.objectName() for d in window.findChildren(QDockWidget)}
    for name in ("torqueTermsDock", "jointReactionsDock", "driveSizingDock", "energyDock", "innerWorkingsDock",
                 "runHistoryDock", "resultsPlotDock"):
        assert name in names
    menu = next(m for m in window.menuBar().findChildren(QMenu) if m.objectName() == "analysisMenu")
    actions = {a.objectName() for a in menu.actions()}
    assert {"actionShowTorqueTerms", "actionShowDriveSizing", "actionShowEnergy", "actionShowInnerWorkings",
            "actionShowRunHistory", "actionCompareIntegrators", "actionRoundTrip", "actionWriteReport"} <= actions
    # the analysis views are tabbed with the results plot, which stays in front
    tabbed = {d.objectName() for d in window.tabifiedDockWidgets(window.plot_dock)}
    assert "torqueTermsDock" in tabbed and "runHistoryDock" in tabbed
    # before any run: placeholders
    assert not window.analysis.terms.page.content_shown()


def test_torque_terms_sum_to_tau(window, qtbot):
    rec = run(window, qtbot, "inverse-dynamics")
    view = window.analysis.terms
    assert view.record is rec and view.result is not None
    n = rec.n
    tau = rec.table.block("tau", n)
    union = set()
    for mode in ("overlaid", "stacked"):
        view.set_mode(mode)
        for j in range(n):
            view.set_joint(j)
            shown = view.shown_terms()
            union |= set(shown)
            assert {"inertial", "rotor"} <= set(shown)
            assert set(view.curves) == set(shown)
            _, ytau = view.tau_curve.getData()
            np.testing.assert_allclose(ytau, tau[:, j], rtol=0, atol=0)
            ys = [view.curves[k].getData()[1] for k in shown]
            total = np.sum(ys, axis=0) if mode == "overlaid" else ys[-1]  # stacked: the stack's top
            np.testing.assert_allclose(total, ytau, rtol=1e-9, atol=1e-9 * max(1.0, np.abs(ytau).max()))
    # the test arm has drives (rotor inertia) and a payload: those terms are there too; the
    # terms left out of a joint's graph are (nearly) zero there, so the sum still holds
    assert {"inertial", "coupling", "gravity", "rotor", "loads"} <= union
    # the peaks table: a row per joint, τ's peak in the second column
    t = view.peaks
    assert t.rowCount() == n
    for j in range(n):
        assert t.item(j, 1).data(Qt.ItemDataRole.UserRole) == pytest.approx(np.abs(tau[:, j]).max())


def test_joint_reactions_view(window, qtbot):
    rec = run(window, qtbot, "inverse-dynamics")
    view = window.analysis.reactions
    terms = window.analysis.terms.result.terms
    n = rec.n
    scene = rec.scene
    r = analysis.joint_reactions_of(rec.table, scene)
    view.set_frame("joint")
    for j in range(n):
        view.set_joint(j)
        w = view.wrench()
        np.testing.assert_allclose(w, r.wrench_joint()[:, j, :])
        # the component along a revolute joint's axis is the rigid-body part of τ (with the loads)
        rigid = terms["inertial"] + terms["coupling"] + terms["gravity"] + terms["loads"]
        np.testing.assert_allclose(view.curves["Mz"].getData()[1], rigid[:, j], atol=1e-9)
    view.set_frame("world")
    np.testing.assert_allclose(view.wrench(), r.wrench_world()[:, n - 1, :])
    from raums_gui.app.analysis.joint_reactions import BASE

    view.set_joint(BASE)
    np.testing.assert_allclose(view.wrench(), r.wrench_world()[:, 0, :])
    assert not view.frame_switch.isEnabled()
    assert "Base reaction" in view.base_label.text()
    assert view.peaks.rowCount() == n


def test_drive_sizing_badges_match_analysis(window, qtbot):
    # tighter limits on the first drive so that some checks fail and others pass
    link = window.document.scene.manipulator.links[0]
    link.drive.torque_limit = 1.0
    link.drive.velocity_limit = 100.0
    window.document.changed.emit(link.drive)
    rec = run(window, qtbot, "inverse-dynamics")
    view = window.analysis.drives
    expected = analysis.drive_sizing(rec.scene, rec.table)
    kind = {True: "pass", False: "fail", None: "none"}
    assert view.badges("Torque") == [kind[j.torque_ok] for j in expected.joints]
    assert view.badges("Speed") == [kind[j.speed_ok] for j in expected.joints]
    assert view.badges("Envelope") == [kind[j.envelope_ok] for j in expected.joints]
    assert "fail" in view.badges("Torque") and "pass" in view.badges("Torque")
    assert "fail" in view.verdict.text()
    # the figures of the table are those of the analysis
    assert view.value(1, "peak") == pytest.approx(expected.joints[1].peak_torque)
    assert view.value(1, "rms") == pytest.approx(expected.joints[1].rms_torque)
    assert view.value(1, "speed") == pytest.approx(expected.joints[1].peak_speed)
    # motor side: the torques divided by the gear ratio
    view.set_side("motor")
    assert view.value(1, "peak") == pytest.approx(expected.joints[1].motor_peak_torque)
    assert view.table.horizontalHeaderItem(view.COL["peak"]).text().startswith("Peak τm")
    assert "Joint 1" in view.details.text() and "torque limit" in view.details.text()
    # the torque–speed scatter: the envelope and the run's points
    assert len(view.scatter.getPlotItem().listDataItems()) >= 3
    # the linear envelope is recomputed in the worker
    view.set_envelope("linear")
    qtbot.waitUntil(lambda: view.result is not None and view.result.envelope == "linear" and not view.is_busy(),
                    timeout=TIMEOUT)
    linear = analysis.drive_sizing(rec.scene, rec.table, envelope="linear")
    assert view.badges("Envelope") == [kind[j.envelope_ok] for j in linear.joints]


def test_energy_warning_for_coarse_euler_not_rk4(make_window, qtbot, swing_file):
    w = make_window(swing_file("euler", 0.01))
    run(w, qtbot, "forward-dynamics")
    view = w.analysis.energy
    assert view.balance is not None and view.balance.verdict == "gains energy"
    assert view.warning_shown()
    text = view.warning.text()
    assert "Energy gain" in text and "creates energy" in text and "smaller step" in text and "rk4" in text
    assert len(view.energy_plot.getPlotItem().listDataItems()) == 4
    assert len(view.residual_plot.getPlotItem().listDataItems()) == 1

    w2 = make_window(swing_file("rk4", 0.001))
    run(w2, qtbot, "forward-dynamics")
    view2 = w2.analysis.energy
    assert view2.balance.verdict == "balanced"
    assert not view2.warning_shown()
    assert "balanced" in view2.summary.text()


def test_compare_integrators_fills_its_table(make_window, qtbot, swing_file):
    w = make_window(swing_file("euler", 0.01, duration=1.0))
    run(w, qtbot, "forward-dynamics")
    view = w.analysis.energy
    assert view.compare_button.isEnabled()
    view.compare_button.click()
    assert view.comparing()
    qtbot.waitUntil(lambda: view.comparison is not None, timeout=TIMEOUT)
    comp = view.comparison
    assert view.compare_error is None
    assert view.compare_table.rowCount() == len(comp.runs) >= 4
    labels = [view.compare_table.item(k, 0).text() for k in range(len(comp.runs))]
    assert any("(reference)" in x for x in labels)
    verdicts = {r["label"]: r["verdict"] for r in comp.summary()}
    assert verdicts["euler, dt = 0.01 s"] == "gains energy"
    # one q curve and one residual curve per run
    assert len(view.compare_q_plot.getPlotItem().listDataItems()) == len(comp.runs)
    assert len(view.compare_residual_plot.getPlotItem().listDataItems()) == len(comp.runs)
    view.set_compare_joint(1)
    assert view.compare_q_plot.getPlotItem().getAxis("left").labelText.startswith("q2")


def test_inner_workings_matrices_and_copy(window, qtbot):
    window.show()
    qtbot.waitExposed(window)
    rec = run(window, qtbot, "inverse-dynamics")
    a = window.analysis
    a.show_view("inner")
    view = a.inner
    qtbot.waitUntil(lambda: view.inner is not None, timeout=TIMEOUT)
    row = 37
    window.dynamics_panel.playback.seek_row(row)  # as the results table's row or the playback would
    qtbot.waitUntil(lambda: view.inner_row == row and not view.is_busy(), timeout=TIMEOUT)
    n = rec.n
    q = rec.table.block("q", n)[row]
    view.matrices.select("D")
    D = view.matrices.values()
    np.testing.assert_allclose(D, mass_matrix(rec.scene.manipulator, q), rtol=1e-12, atol=1e-12)
    assert "t = " in view.header.text()
    # the tree holds the paper's matrices
    keys = [m.key for m in view.inner.matrices]
    assert "A0_1" in keys and "U_3_2" in keys and "J_2" in keys and "h" in keys and "c" in keys
    view.matrices.select("A0_2")
    assert view.matrices.values().shape == (4, 4)
    # copy as LaTeX and as text
    view.matrices.select("D")
    view.matrices.copy_latex.click()
    text = QGuiApplication.clipboard().text()
    assert text.startswith("D = \\begin{bmatrix}") and text.rstrip().endswith("\\end{bmatrix}")
    assert text.count(r"\\") == n - 1
    view.matrices.copy_text.click()
    assert QGuiApplication.clipboard().text().startswith("D =\n⎡")
    # hᵢₖₘ on request
    view.h_ikm.setChecked(True)
    qtbot.waitUntil(lambda: not view.is_busy() and any(m.group == "h_ikm" for m in view.inner.matrices),
                    timeout=TIMEOUT)
    # the cross-check of the run: both methods agree to rounding
    qtbot.waitUntil(lambda: view.cross is not None, timeout=TIMEOUT)
    assert view.cross.max_abs < 1e-8
    assert "agree" in view.cross_label.text()


def test_round_trip_on_demand(window, qtbot):
    run(window, qtbot, "inverse-dynamics")
    view = window.analysis.inner
    assert view.rt_button.isEnabled()
    view.rt_button.click()
    qtbot.waitUntil(lambda: bool(view.round_trip is not None or view.round_trip_error), timeout=TIMEOUT)
    assert view.round_trip_error is None
    assert view.round_trip.status == "complete"
    assert view.round_trip.max_error < 1e-3
    assert "max |q" in view.rt_label.text()


def test_round_trip_replays_without_coulomb_friction_only_when_there_is_some():
    """The second, Coulomb-free round trip runs only for drives with Coulomb friction: a pair
    (0, 0) is none (it was counted as friction, a tuple being true), a pair (0, c) is some."""
    from raums_gui.app.analysis.inner_workings import _round_trips

    scene = load_scene(SCENES / "planar_2link.json")
    for link in scene.manipulator.links:
        link.drive.coulomb_friction = (0.0, 0.0)
    rt, smooth = _round_trips(scene, "newton-euler")
    assert rt.status == "complete" and smooth is None
    scene.manipulator.links[1].drive.coulomb_friction = (0.0, 0.4)
    rt, smooth = _round_trips(scene, "newton-euler")
    assert rt.status == "complete" and smooth is not None and smooth.status == "complete"


def test_run_history_keeps_two_runs_and_compares(window, qtbot):
    r1 = run(window, qtbot, "inverse-dynamics", "lagrange-euler")
    r2 = run(window, qtbot, "inverse-dynamics", "newton-euler")
    view = window.analysis.runs
    assert len(window.analysis.history) == 2
    assert view.list.topLevelItemCount() == 2
    assert view.list.topLevelItem(0).text(2) == "NE"  # newest first
    assert view.pair() == (r1, r2)
    qtbot.waitUntil(lambda: view.difference is not None, timeout=TIMEOUT)
    assert view.table.rowCount() > 0
    expected = analysis.compare_runs(r1.table, r2.table)
    assert view.difference.column("tau2").max_abs == pytest.approx(expected.column("tau2").max_abs)
    # the methods agree: tiny differences
    assert view.difference.column("tau2").max_abs < 1e-8
    view.set_column("tau2")
    curves = view.overlay_curves()
    assert len(curves) == 2
    np.testing.assert_allclose(curves[1].getData()[1], r2.table.column("tau2"))
    assert len(view.delta_plot.getPlotItem().listDataItems()) == 1


def test_run_history_different_grids(make_window, qtbot, tmp_path, scene):
    path = tmp_path / "arm.json"
    save_scene(scene, path)
    w = make_window(path)
    r1 = run(w, qtbot, "inverse-dynamics")
    w.document.scene.motion.dt = 0.02
    w.document.changed.emit(w.document.scene.motion)
    r2 = run(w, qtbot, "inverse-dynamics")
    view = w.analysis.runs
    assert r1.rows != r2.rows
    qtbot.waitUntil(lambda: view.difference is not None, timeout=TIMEOUT)
    assert view.difference.interpolated
    assert "interpolated" in view.status.text()


def test_report_action_writes_html(window, qtbot, fake_dialogs, tmp_path):
    folder = tmp_path / "report"
    fake_dialogs.report_folder = str(folder)
    a = window.analysis
    window.findChild(QAction, "actionWriteReport").trigger()
    assert fake_dialogs.asked("choose_report_folder") == 1
    qtbot.waitUntil(lambda: not a.report_busy(), timeout=TIMEOUT)
    assert a.report_error is None, a.report_error
    assert (folder / "report.html").exists() and (folder / "drive_sizing.csv").exists()
    html = (folder / "report.html").read_text(encoding="utf-8")
    assert "Test arm" in html and "<svg" in html
    assert "report.html" in a.drives.report_label.text()
    # cancelled folder dialog: nothing happens
    fake_dialogs.report_folder = None
    assert not a.write_report()
    # the drive view's button asks too
    a.drives.report_button.click()
    assert fake_dialogs.asked("choose_report_folder") == 3


def test_report_refused_for_a_scene_without_motion_or_simulation(window, fake_dialogs, tmp_path):
    window.document.scene.motion = None
    window.document.scene.simulation = None
    assert not window.analysis.write_report(str(tmp_path / "r"))
    assert fake_dialogs.errors and "motion" in fake_dialogs.errors[-1][1]


def test_views_follow_the_right_runs(window, qtbot):
    inv = run(window, qtbot, "inverse-dynamics")
    fwd = run(window, qtbot, "forward-dynamics")
    a = window.analysis
    # terms, reactions and drives stay on the inverse run; energy takes the forward run
    assert a.terms.record is inv and a.drives.record is inv and a.reactions.record is inv
    assert a.energy.record is fwd and a.energy.balance is not None
    assert a.inner.record is fwd  # the run the results table shows
    assert "Run #1" in a.terms.header.text() and "Run #2" in a.energy.header.text()


def test_after_a_simulation_then_an_inverse_run_each_header_says_which_run_it_follows(window, qtbot):
    """The user guide's order: F5 on forward dynamics (run #1), then on inverse dynamics (run #2).
    Energy stays on the simulation, by design, and says so; the torque views take run #2."""
    fwd = run(window, qtbot, "forward-dynamics")
    inv = run(window, qtbot, "inverse-dynamics")
    a = window.analysis
    assert a.energy.record is fwd and all(v.record is inv for v in (a.terms, a.reactions, a.drives))
    energy = a.energy.header.text()
    assert "Latest simulation (forward dynamics):" in energy and "Run #1" in energy
    for view in (a.terms, a.reactions, a.drives):
        text = view.header.text()
        assert "Latest inverse-dynamics run:" in text and "Run #2" in text, view.objectName()


def test_a_forward_run_alone_is_sized(make_window, qtbot, tmp_path, scene):
    scene.motion = None
    path = tmp_path / "sim_only.json"
    save_scene(scene, path)
    w = make_window(path)
    rec = run(w, qtbot, "forward-dynamics")
    assert w.analysis.drives.record is rec and w.analysis.drives.result is not None
    assert "Latest run (no inverse-dynamics run yet):" in w.analysis.drives.header.text()  # not a mislabel
    assert not w.analysis.inner.rt_button.isEnabled()  # no motion: no round trip


def test_planar_2link_bundled_scene(make_window, qtbot):
    w = make_window(SCENES / "planar_2link.json")
    rec = run(w, qtbot, "inverse-dynamics")
    view = w.analysis.terms
    assert view.shown_terms() == ["inertial", "coupling", "gravity"]  # no drives, no loads
    assert "friction" in view.note.text()
    assert w.analysis.drives.badges("Torque") == ["none", "none"]
    assert rec.scene.name == load_scene(SCENES / "planar_2link.json").name


def test_closing_during_analysis_waits_for_the_threads(make_window, qtbot, swing_file):
    w = make_window(swing_file("rk4", 0.001))
    run(w, qtbot, "forward-dynamics")
    w.analysis.compare_integrators()
    assert w.analysis.busy()
    w.document.undo_stack.setClean()
    w.close()
    assert not w.analysis.energy.compare._thread or w.analysis.energy.compare.wait(1)


@pytest.mark.parametrize("value,text", [(0.0, "0"), (1234.5678, "1235"), (-0.5, "−0.5"), (float("nan"), "—"),
                                        (1.5e-7, "1.500e−7")])
def test_number_format(value, text):
    from raums_gui.app.analysis.base import num

    assert num(value) == text


def test_sample_indices_keep_ends():
    from raums_gui.app.analysis.base import sample_indices

    assert list(sample_indices(5)) == [0, 1, 2, 3, 4]
    idx = sample_indices(100000, 1000)
    assert idx[0] == 0 and idx[-1] == 99999 and len(idx) == 1000 and np.all(np.diff(idx) > 0)


def test_job_latest_wins(qtbot):
    import threading

    from raums_gui.app.threads import Job

    r = Job("test")
    gate = threading.Event()
    got = []
    r.finished.connect(got.append)
    r.submit(lambda: gate.wait(5) and "first")
    r.submit(lambda: "second")
    r.submit(lambda: "third")  # replaces "second" while "first" runs
    gate.set()
    qtbot.waitUntil(lambda: not r.is_busy(), timeout=10000)
    assert got == ["third"]  # "first" was superseded, "second" never ran
    fails = []
    r.failed.connect(fails.append)
    r.submit(lambda: 1 / 0)
    qtbot.waitUntil(lambda: not r.is_busy(), timeout=10000)
    assert fails and "ZeroDivisionError" in fails[0]


def test_long_runs_are_analysed_on_every_kth_sample(window, qtbot, monkeypatch):
    """Per-sample analyses of a long run take every k-th row (and the last): a terms or
    reactions array of millions of samples would take gigabytes."""
    from raums_gui.app.analysis import base as analysis_common

    monkeypatch.setattr(analysis_common, "MAX_ANALYSIS_ROWS", 40)
    rec = run(window, qtbot, "inverse-dynamics")  # 101 rows
    view = window.analysis.terms
    assert view.result.stride == 3 and len(view.result.t) == 35
    assert view.result.t[-1] == rec.table.column("t")[-1]
    np.testing.assert_allclose(view.result.tau, rec.table.block("tau", rec.n)[list(range(0, 101, 3)) + [100]])
    assert "1 sample in 3" in view.header.text()
    # the sum still holds on the samples taken
    view.set_mode("overlaid")
    ys = [view.curves[k].getData()[1] for k in view.shown_terms()]
    np.testing.assert_allclose(np.sum(ys, axis=0), view.tau_curve.getData()[1], atol=1e-9)
    # drive sizing reads every row
    assert window.analysis.drives.result.joints[0].peak_torque == pytest.approx(
        np.abs(rec.table.block("tau", rec.n)[:, 0]).max())


# -------------------------------------------------------------------------------------------- export

def plot_names_asked(fake_dialogs) -> list[str]:
    """The names ``dialogs.export_plot`` (faked, answering ``fake_dialogs.export_plot_path``) was asked with."""
    return [c[1] for c in fake_dialogs.calls if c[0] == "export_plot"]


def _settled_ranges(plots, rounds: int = 50):
    """The plots' view ranges once painting them no longer changes them (each round paints them
    and hands the events it posted to the event loop)."""
    last = None
    for _ in range(rounds):
        for p in plots:
            p.grab()
        QGuiApplication.processEvents()
        now = [p.getPlotItem().viewRange() for p in plots]
        if now == last:
            return now
        last = now
    raise AssertionError(f"the plots' ranges did not settle in {rounds} paints")


def test_every_analysis_view_exports_its_plots(make_window, qtbot, swing_file, scene_file, fake_dialogs,
                                               tmp_path):
    w = make_window(scene_file)
    w.resize(1600, 1000)
    w.show()
    qtbot.waitExposed(w)
    run(w, qtbot, "inverse-dynamics")
    run(w, qtbot, "forward-dynamics")
    a = w.analysis
    a.energy.compare_integrators()
    qtbot.waitUntil(lambda: a.energy.comparison is not None, timeout=TIMEOUT)
    out = tmp_path / "exports"
    out.mkdir()
    # (view, button, the colour of a curve it draws, path/polyline elements at least: curves + axes)
    from raums_gui.app.analysis.torque_terms import TERM_COLORS

    inertial = tuple(int(TERM_COLORS["inertial"][k:k + 2], 16) for k in (1, 3, 5))
    e = a.energy
    cases = [("terms", a.terms.export_button, [a.terms.plot], inertial, 4),
             ("reactions", a.reactions.export_button, [a.reactions.force_plot, a.reactions.moment_plot], (31, 119, 180), 6),
             ("drives", a.drives.export_button, [a.drives.scatter], (163, 29, 29), 3),  # the envelope
             ("energy", e.export_button, [e.energy_plot, e.residual_plot], (214, 39, 40), 5),
             ("energy", e.compare_export_button, [e.compare_q_plot, e.compare_residual_plot], None, len(e.comparison.runs)),
             ("runs", a.runs.export_button, [a.runs.overlay, a.runs.delta_plot], (31, 119, 180), 2)]
    for attr, button, plots, colour, lines in cases:
        a.show_view(attr)
        qtbot.waitUntil(lambda: button.isVisible(), timeout=5000)
        name = button.objectName()
        ranges = _settled_ranges(plots)  # the plots of a view just shown lay out and auto-range when painted
        for ext in ("png", "svg"):
            fake_dialogs.export_plot_path = out / f"{name}.{ext}"
            button.click()
            assert fake_dialogs.export_plot_path.exists(), (name, ext, fake_dialogs.errors)
            if ext == "png":
                check_png(fake_dialogs.export_plot_path, plots, colour)
            else:
                check_svg(fake_dialogs.export_plot_path, lines)
        # the plots on the screen are as they were (ranges of linked plots included)
        for p, before in zip(plots, ranges):
            np.testing.assert_allclose(p.getPlotItem().viewRange(), before, rtol=1e-9, atol=1e-12)
    assert not fake_dialogs.errors
    # in the stacked file the lower plot (linked to the upper one's time axis) shows the whole run too:
    # the drive's moment Mz (dashed red) reaches the right end of its plot area
    px = _pixels(out / "reactionsExport.png")
    lower = px[px.shape[0] // 2:].astype(int)
    cols = np.nonzero(np.all(np.abs(lower - np.array((214, 39, 40))) <= 12, axis=2).any(axis=0))[0]
    assert cols.max() > 0.85 * px.shape[1]
    asked = plot_names_asked(fake_dialogs)
    assert len(asked) == 2 * len(cases) and asked[0].endswith("torque_terms.png")
    # the file dialog starts where the last export went
    assert asked[-1].startswith(str(out))
    assert not list(out.glob(".*.tmp"))  # atomic: no temporary file left


def test_plot_context_menu_exports_that_plot(window, qtbot, fake_dialogs, tmp_path):
    from PySide6.QtCore import QPoint, QTimer
    from PySide6.QtGui import QContextMenuEvent
    from PySide6.QtWidgets import QApplication

    window.resize(1400, 900)
    window.show()
    qtbot.waitExposed(window)
    run(window, qtbot, "inverse-dynamics")
    a = window.analysis
    a.show_view("terms")
    plot = a.terms.plot
    qtbot.waitUntil(plot.isVisible, timeout=5000)
    texts = [act.text() for act in plot.context_menu().actions()]
    assert texts == ["Export…"]
    # a right click on the plot opens the menu; its "Export…" writes this plot alone
    fake_dialogs.export_plot_path = tmp_path / "terms.svg"
    seen = []

    def pick():
        menu = QApplication.activePopupWidget()
        seen.append(menu)
        if menu is not None:
            next(x for x in menu.actions() if x.text() == "Export…").trigger()
            menu.close()

    QTimer.singleShot(200, pick)
    pos = QPoint(plot.width() // 2, plot.height() // 2)
    QApplication.sendEvent(plot.viewport(), QContextMenuEvent(QContextMenuEvent.Reason.Mouse, pos,
                                                              plot.viewport().mapToGlobal(pos)))
    qtbot.waitUntil(lambda: bool(seen), timeout=5000)
    assert seen[0] is not None
    asked = plot_names_asked(fake_dialogs)
    assert len(asked) == 1 and asked[0].endswith("terms_plot.png")
    root = check_svg(tmp_path / "terms.svg", min_lines=len(a.terms.curves) + 1)
    # one plot: one group
    assert len([e for e in root if e.tag.endswith("}g")]) == 1
    # the action itself, as PNG, over an older file: replaced atomically
    target = tmp_path / "terms.png"
    target.write_bytes(b"old")
    fake_dialogs.export_plot_path = target
    plot.export_action.trigger()
    first = plot.getPlotItem().listDataItems()[0].opts["pen"].color()
    check_png(target, [plot], (first.red(), first.green(), first.blue()))
    assert not list(tmp_path.glob(".*.tmp")) and not fake_dialogs.errors


def test_export_failures_are_messages_not_tracebacks(window, qtbot, fake_dialogs, tmp_path):
    run(window, qtbot, "inverse-dynamics")
    view = window.analysis.terms
    # the dialog cancelled: nothing written, nothing said
    fake_dialogs.export_plot_path = None
    view.export_button.click()
    assert plot_names_asked(fake_dialogs) and not fake_dialogs.errors
    # a folder that does not exist
    fake_dialogs.export_plot_path = tmp_path / "missing" / "terms.png"
    view.export_button.click()
    assert not fake_dialogs.export_plot_path.exists()
    title, text = fake_dialogs.errors[-1]
    assert title == "Cannot export the plot" and "does not exist" in text and "Traceback" not in text
    # an ending that is neither .png nor .svg
    fake_dialogs.export_plot_path = tmp_path / "terms.jpg"
    view.export_button.click()
    assert not fake_dialogs.export_plot_path.exists() and ".png or .svg" in fake_dialogs.errors[-1][1]
    assert len(fake_dialogs.errors) == 2
    assert not list(tmp_path.glob(".*.tmp"))


@pytest.mark.parametrize("chosen,filt,expected", [
    ("/x/plot", "SVG drawing (*.svg)", "/x/plot.svg"),
    ("/x/plot", "PNG image (*.png)", "/x/plot.png"),
    ("/x/plot.SVG", "PNG image (*.png)", "/x/plot.SVG"),
    ("", "PNG image (*.png)", None),
])
def test_export_plot_dialog_adds_the_filters_ending(qtbot, monkeypatch, chosen, filt, expected):
    from PySide6.QtWidgets import QFileDialog

    from raums_gui.app.dialogs.service import Dialogs

    asked = []
    monkeypatch.setattr(QFileDialog, "getSaveFileName", lambda *a: asked.append(a) or (chosen, filt))
    assert Dialogs().export_plot(None, "/x/terms.png") == expected
    assert asked[0][2] == "/x/terms.png" and "*.svg" in asked[0][3] and "*.png" in asked[0][3]


# -------------------------------------------------------------------------------------------- cancelling

# Promptness is asserted in events — the job stopped mid-way, at the end of the chunk it was
# computing — never in seconds (the waits' timeouts only keep a broken build from hanging).


def test_compare_integrators_cancels_quickly(make_window, qtbot):
    from dataclasses import replace

    w = make_window(SCENES / "puma560.json")
    rec = run(w, qtbot, "forward-dynamics")
    view = w.analysis.energy
    assert not view.cancel_button.isEnabled()
    long = rec.scene.copy()  # the bundled 2 s simulation, made 40 s: the full comparison would take half a minute
    long.simulation = replace(long.simulation, duration=40.0)
    assert view.compare_integrators(long)
    assert view.compare.state == "running" and view.cancel_button.isEnabled() and not view.compare_button.isEnabled()
    qtbot.waitUntil(lambda: view.compare.token.fraction > 0.0, timeout=TIMEOUT)  # under way
    qtbot.waitUntil(lambda: "%" in view.compare_page.placeholder.text(), timeout=5000)  # the progress shows
    view.cancel_button.click()
    assert view.compare.state == "cancelling"
    qtbot.waitUntil(lambda: view.compare.state == "cancelled", timeout=TIMEOUT)
    print(f"compare integrators cancelled after {100 * view.compare.token.fraction:.1f} % in "
          f"{1000 * view.compare.latency:.0f} ms")
    assert view.compare.token.fraction < 0.5  # stopped mid-way
    assert "cancelled" in view.compare_page.placeholder.text()
    assert view.comparison is None and view.compare_error is None
    assert view.compare_button.isEnabled() and not view.cancel_button.isEnabled()
    qtbot.waitUntil(lambda: not view.comparing(), timeout=5000)
    assert not view.cancel_comparison()  # nothing left to cancel


def test_round_trip_cancels_quickly(make_window, qtbot, tmp_path, scene):
    scene.motion.duration = 30.0  # 30,001 samples: the round trip's simulation takes a second or two
    scene.motion.dt = 1e-3
    path = tmp_path / "long.json"
    save_scene(scene, path)
    w = make_window(path)
    run(w, qtbot, "inverse-dynamics")
    view = w.analysis.inner
    assert view.compute_round_trip()
    assert view.rt_job.state == "running" and view.rt_cancel_button.isEnabled()
    qtbot.waitUntil(lambda: view.rt_job.token.fraction > 0.0, timeout=TIMEOUT)
    view.rt_cancel_button.click()
    qtbot.waitUntil(lambda: view.rt_job.state == "cancelled", timeout=TIMEOUT)
    assert view.rt_job.token.fraction < 1.0  # stopped mid-way
    print(f"round trip cancelled after {100 * view.rt_job.token.fraction:.1f} % in {1000 * view.rt_job.latency:.0f} ms")
    assert "cancelled" in view.rt_label.text() and view.round_trip is None and view.round_trip_error is None
    assert view.rt_button.isEnabled() and not view.rt_cancel_button.isEnabled()
    # it runs again to the end afterwards
    w.analysis.compute_round_trip()
    qtbot.waitUntil(lambda: view.rt_job.state == "finished", timeout=TIMEOUT)
    assert view.round_trip.status == "complete" and view.round_trip.table.n_rows == 30001


def test_closing_cancels_the_long_analyses(make_window, qtbot):
    from dataclasses import replace

    w = make_window(SCENES / "puma560.json")
    rec = run(w, qtbot, "forward-dynamics")
    view = w.analysis.energy
    long = rec.scene.copy()
    long.simulation = replace(long.simulation, duration=40.0)
    view.compare_integrators(long)
    qtbot.waitUntil(lambda: view.compare.token.fraction > 0.0, timeout=TIMEOUT)
    token = view.compare.token
    w.document.undo_stack.setClean()
    w.close()  # shutdown cancels, then waits
    assert token.should_cancel()
    assert view.compare.wait(0)  # the thread had ended when close returned
