"""The dynamics panel: both problems through runButton, streaming into the table and the plot,
cancellation, a responsive event loop, errors, undoable input edits, export, playback.

Runs offscreen (``QT_QPA_PLATFORM=offscreen``); also passes on xcb.
"""
from __future__ import annotations

import copy
import math
import time
import xml.etree.ElementTree as ET

import numpy as np
import pytest

pytest.importorskip("pytestqt")

from PySide6.QtCore import Qt  # noqa: E402
from PySide6.QtGui import QGuiApplication, QImage  # noqa: E402
from PySide6.QtWidgets import QComboBox, QHBoxLayout, QLabel, QLineEdit, QPushButton, QWidget  # noqa: E402

import pyqtgraph as pg  # noqa: E402

from raums_gui.app.document.scene_document import SceneDocument  # noqa: E402
from raums_gui.app.panels.dynamics_panel import DynamicsPanel  # noqa: E402
from raums_gui.app.panels.results_plot import ResultsPlot  # noqa: E402
from raums_gui.app.panels.results_table import ResultsTableModel, ResultsTableView  # noqa: E402
from raums_gui.app.viewport.view3d import Viewport3D  # noqa: E402
from raums_gui.model.components import (  # noqa: E402
    DH, Inertia, Joint, Link, Manipulator, Motion, Scene, Simulation, TorqueInput,
)
from raums_gui.model.expressions import parse_number  # noqa: E402
from raums_gui.model.validation import validate_scene  # noqa: E402
from raums_gui.problems.runner import solve  # noqa: E402

SIX_DH = [(0.0, math.pi / 2, 0.5), (0.4, 0.0, 0.0), (0.05, math.pi / 2, 0.0),
          (0.0, -math.pi / 2, 0.4), (0.0, math.pi / 2, 0.0), (0.0, 0.0, 0.1)]
SIX_MASS = [5.0, 4.0, 3.0, 1.5, 1.0, 0.5]


def six_link_scene(sim_duration=0.5, sim_dt=1e-3, motion_duration=1.0, motion_dt=0.005, integrator="rk4"):
    """A 6-joint arm (standard DH) with a quintic motion and a PD-controlled simulation."""
    links = []
    for i, ((a, alpha, d), m) in enumerate(zip(SIX_DH, SIX_MASS)):
        links.append(Link(name=f"link{i + 1}", joint=Joint(dh=DH(a=a, alpha=alpha, d=d)), mass=m,
                          com=(-a / 2, 0.0, -d / 2), inertia=Inertia(0.02 * m, 0.02 * m, 0.02 * m)))
    n = len(links)
    goal = [0.5, -0.4, 0.3, 0.2, -0.3, 0.1]
    return Scene(
        name="six", manipulator=Manipulator(name="six", links=links),
        motion=Motion(type="quintic", duration=motion_duration, dt=motion_dt, start=[0.0] * n, goal=goal),
        simulation=Simulation(duration=sim_duration, dt=sim_dt, integrator=integrator, initial_q=[0.0] * n,
                              initial_qd=[0.0] * n,
                              torques=TorqueInput(type="pd", kp=[200.0, 150.0, 80.0, 10.0, 5.0, 2.0],
                                                  kd=[40.0, 30.0, 15.0, 2.0, 1.0, 0.4], target=goal,
                                                  gravity_compensation=True)))


@pytest.fixture(scope="module", autouse=True)
def warm_kernels():
    """Load (or compile) the numba kernels once, outside the timed runs: compiling holds the
    interpreter lock, which is the kernels' business, not the GUI's."""
    scene = six_link_scene(sim_duration=0.01)
    for problem in ("inverse-dynamics", "forward-dynamics"):
        for method in ("lagrange-euler", "newton-euler"):
            solve(scene, problem, method)


class Rig:
    def __init__(self, qtbot, scene):
        self.document = SceneDocument(scene)
        self.window = QWidget()
        qtbot.addWidget(self.window)
        lay = QHBoxLayout(self.window)
        self.panel = DynamicsPanel(self.document)
        self.table = ResultsTableView()
        self.plot = ResultsPlot()
        lay.addWidget(self.panel)
        lay.addWidget(self.table)
        lay.addWidget(self.plot)
        self.panel.attach_results(self.table, self.plot)
        self.errors = []
        self.panel.show_error = self.errors.append  # no dialog in tests
        self.window.resize(1400, 700)
        self.window.show()
        qtbot.waitExposed(self.window)
        self.qtbot = qtbot
        self.run_button = self.window.findChild(QPushButton, "runButton")
        self.cancel_button = self.window.findChild(QPushButton, "cancelButton")
        self.selector = self.window.findChild(QComboBox, "problemSelector")

    def select(self, problem):
        self.selector.setCurrentIndex(self.selector.findData(problem))

    def click_run_and_wait(self, timeout=60000):
        with self.qtbot.waitSignal(self.panel.runFinished, timeout=timeout) as blocker:
            self.qtbot.mouseClick(self.run_button, Qt.MouseButton.LeftButton)
            assert not self.run_button.isEnabled()
        return blocker.args[0]


@pytest.fixture
def rig(qtbot):
    r = Rig(qtbot, six_link_scene())
    yield r
    r.panel.shutdown()


def test_problem_selector_and_buttons(rig):
    sel = rig.selector
    assert sel is not None and sel.count() == 2
    assert [sel.itemData(i) for i in range(2)] == ["inverse-dynamics", "forward-dynamics"]
    assert sel.itemText(0) == "Inverse dynamics — direct problem (RAUMS)"
    assert sel.itemText(1) == "Forward dynamics — inverse problem (RAUMS)"
    assert rig.panel.objectName() == "dynamicsPanel"
    assert rig.run_button.isEnabled() and not rig.cancel_button.isEnabled()
    methods = rig.window.findChild(QComboBox, "methodSelector")
    assert [methods.itemData(i) for i in range(methods.count())] == ["lagrange-euler", "newton-euler"]


@pytest.mark.parametrize("method", ["lagrange-euler", "newton-euler"])
def test_inverse_dynamics_through_run_button(rig, method):
    rig.select("inverse-dynamics")
    rig.panel.set_method(method)
    started = []
    rig.panel.runStarted.connect(lambda: started.append(True))
    table = rig.click_run_and_wait()
    assert started and not rig.errors
    assert table is rig.panel.last_table and table.status == "complete"
    assert table.problem == "inverse-dynamics" and table.method == method
    assert table.n_rows == 201  # 1 s at 5 ms, both ends
    assert rig.run_button.isEnabled() and not rig.cancel_button.isEnabled()
    model = rig.table.model()
    assert isinstance(model, ResultsTableModel) and model.rowCount() == 201
    assert model.headerData(table.index("tau1"), Qt.Orientation.Horizontal) == "τ₁ [N·m]"
    # the same numbers as the runner gives
    ref = solve(rig.document.scene, "inverse-dynamics", method)
    np.testing.assert_allclose(table.block("tau", 6), ref.block("tau", 6), rtol=1e-12, atol=1e-12)
    # the plot's curves show the columns
    pw = rig.plot.findChild(pg.PlotWidget)
    items = pw.getPlotItem().listDataItems()
    assert len(items) == 6
    for j, item in enumerate(items):
        x, y = item.getData()
        assert len(x) == 201
        np.testing.assert_allclose(y, table.column(f"q{j + 1}"))
    tau_items = rig.plot.curves("tau")
    assert all(len(c.getData()[0]) == 201 for c in tau_items)
    assert rig.panel.progress.value() == 1000


def test_forward_dynamics_through_run_button(rig):
    rig.select("forward-dynamics")
    table = rig.click_run_and_wait()
    assert not rig.errors, rig.errors
    assert table.status == "complete" and table.problem == "forward-dynamics"
    assert table.n_rows == 501  # 0.5 s at 1 ms
    assert rig.table.model().rowCount() == 501
    assert all(len(c.getData()[0]) == 501 for c in rig.plot.curves("q"))
    # the PD controller moves the arm towards its target
    q_end = table.block("q", 6)[-1]
    assert abs(q_end[0]) > 0.1
    assert rig.run_button.isEnabled()


@pytest.mark.parametrize("problem", ["forward-dynamics", "inverse-dynamics"])
def test_table_and_plot_fill_as_the_rows_arrive(qtbot, paced_solve, problem):
    # forward: 6 s at 0.1 ms = 60,001 samples; inverse: 100 s at 0.5 ms = 200,001 samples.
    # How long the GUI thread waits between events during such runs is measured by
    # benchmarks/bench_event_loop.py, not asserted here.
    scene = six_link_scene(sim_duration=6.0, sim_dt=1e-4, motion_duration=100.0, motion_dt=5e-4)
    r = Rig(qtbot, scene)
    r.select(problem)
    model = r.table.model()
    paced_solve(model.rowsInserted)
    counts = []
    model.rowsInserted.connect(lambda *a: counts.append(model.rowCount()))
    plot_sizes = []

    def plot_size(_table):
        curves = r.plot.curves("q")
        x = curves[0].getData()[0] if curves else None
        plot_sizes.append(0 if x is None else len(x))

    r.panel.partialResult.connect(plot_size)
    table = r.click_run_and_wait(timeout=120000)
    assert table.status == "complete", r.errors
    rows = table.n_rows
    assert rows == (60_001 if problem == "forward-dynamics" else 200_001)
    assert model.rowCount() == rows
    # the model grew in steps, in order, as the rows arrived, and ends complete
    assert len(counts) >= paced_solve.chunks and counts == sorted(counts) and counts[-1] == rows
    assert any(0 < s for s in plot_sizes[1:])  # the plot showed data before the end
    x, y = r.plot.curves("q")[0].getData()
    assert x[-1] == table.data[rows - 1, 0]
    r.panel.shutdown()


MAX_CHUNK_ROWS = 1 << 16  # the runner's largest chunk


def test_long_run_is_cancelled_at_the_end_of_its_chunk(qtbot):
    scene = six_link_scene(sim_duration=200.0, sim_dt=1e-4)  # 2,000,001 samples: ~100 s of work
    r = Rig(qtbot, scene)
    r.select("forward-dynamics")
    qtbot.mouseClick(r.run_button, Qt.MouseButton.LeftButton)
    assert not r.run_button.isEnabled() and r.cancel_button.isEnabled()
    qtbot.waitUntil(lambda: r.table.model().rowCount() > 5000, timeout=60000)
    growing = r.panel.worker.table  # filled by the worker thread as it goes
    with qtbot.waitSignal(r.panel.runFinished, timeout=60000) as blocker:
        rows_at_cancel = growing.n_rows
        qtbot.mouseClick(r.cancel_button, Qt.MouseButton.LeftButton)
    table = blocker.args[0]
    print(f"\ncancelled after {table.n_rows} rows, {table.n_rows - rows_at_cancel} of them after the click")
    # the run stopped at the end of the chunk it was computing (at most one chunk more)
    assert table is growing and table.n_rows - rows_at_cancel <= MAX_CHUNK_ROWS
    assert table.status == "cancelled" and 5000 < table.n_rows < 2_000_001
    assert r.panel.last_table is table and not r.errors
    assert r.run_button.isEnabled() and not r.cancel_button.isEnabled()
    assert r.table.model().rowCount() == table.n_rows
    assert "Cancelled" in r.panel.status.text()
    # the panel can run again after a cancel
    r.select("inverse-dynamics")
    again = r.click_run_and_wait()
    assert again.status == "complete"


def test_worker_reports_at_most_30_times_a_second(qtbot):
    """The throttle of the worker's reports, timed where they are made (in the worker thread);
    how soon the GUI thread takes them is not the worker's business."""
    from raums_gui.app.threads.solve_worker import MAX_RATE, SolveWorker

    doc = SceneDocument(six_link_scene(sim_duration=3.0, sim_dt=1e-4))
    worker = SolveWorker()
    made = []  # (perf_counter in the worker thread, rows) of each report
    partial, progress = [], []
    worker.partial.connect(lambda table, rows: partial.append(rows))
    worker.progress.connect(progress.append)
    worker.start(doc, "forward-dynamics")
    publish = worker.token._publish
    worker.token._publish = lambda value: made.append((time.perf_counter(), value[1])) or publish(value)
    doc.scene.simulation.duration = 99.0  # the run works on a snapshot
    assert worker.is_running()
    with qtbot.waitSignal(worker.finished, timeout=60000) as blocker:
        pass
    table = blocker.args[0]
    assert table.n_rows == 30_001 and table.status == "complete"
    assert partial == sorted(partial) and partial[-1] == 30_001
    span = made[-1][0] - made[0][0]
    assert len(made) <= MAX_RATE * span + 3, f"{len(made)} reports in {span:.2f} s"
    assert progress == sorted(progress) and progress[-1] == 1.0
    assert worker.wait(5000) and not worker.is_running()
    assert worker.outcome == "finished"


def test_run_button_ignores_a_second_run(rig):
    rig.select("forward-dynamics")
    assert rig.panel.run() is True
    assert rig.panel.run() is False  # one at a time
    with rig.qtbot.waitSignal(rig.panel.runFinished, timeout=30000):
        pass
    assert rig.run_button.isEnabled()


def test_invalid_scene_reports_an_error(qtbot):
    scene = six_link_scene()
    scene.motion.goal = [0.0, 1.0]  # 2 values for 6 joints
    r = Rig(qtbot, scene)
    r.select("inverse-dynamics")
    failed = []
    r.panel.runFailed.connect(failed.append)
    result = r.click_run_and_wait()
    assert result is None
    assert r.errors and r.errors == failed
    assert "motion.goal" in r.panel.last_error
    assert r.run_button.isEnabled() and not r.cancel_button.isEnabled()
    assert r.panel.status.text().startswith("Failed")


def test_singular_model_fails_cleanly(qtbot):
    scene = six_link_scene()
    for link in scene.manipulator.links[3:]:
        link.mass = 0.0  # massless wrist: a singular mass matrix
        link.inertia = Inertia()
    scene.simulation.torques = TorqueInput(type="zero")
    r = Rig(qtbot, scene)
    r.select("forward-dynamics")
    r.click_run_and_wait()
    assert r.errors and r.panel.last_error
    assert "singular" in r.panel.last_error.lower() or "mass" in r.panel.last_error.lower()
    assert r.run_button.isEnabled()


def test_error_dialog_does_not_block(qtbot):
    doc = SceneDocument(six_link_scene())
    panel = DynamicsPanel(doc)
    qtbot.addWidget(panel)
    panel.show()
    panel.show_error("first line\nmore detail")
    box = panel._error_box
    assert box is not None and box.isVisible()
    assert box.text() == "first line" and "more detail" in box.detailedText()
    box.close()


def test_inputs_edit_the_scene_through_undo(rig):
    doc, panel = rig.document, rig.panel
    scene = doc.scene
    old = scene.motion.duration
    panel.motionDuration.setValue(2.5)
    assert scene.motion.duration == 2.5
    doc.undo_stack.undo()
    assert scene.motion.duration == old
    assert panel.motionDuration.value() == old  # the editor follows the undo
    doc.undo_stack.redo()
    assert scene.motion.duration == 2.5
    # vectors
    panel.motionGoal.setText("0.1, 0.2, 0.3, 0.4, 0.5, 30deg")
    panel.motionGoal.editingFinished.emit()
    assert scene.motion.goal[:5] == [0.1, 0.2, 0.3, 0.4, 0.5]
    assert scene.motion.goal[5] == pytest.approx(math.radians(30))
    doc.undo_stack.undo()
    assert scene.motion.goal[0] == 0.5
    panel.motionGoal.setText("1, x")
    panel.motionGoal.editingFinished.emit()  # not a number: nothing changes
    assert scene.motion.goal[0] == 0.5
    # simulation fields
    panel.simIntegrator.setCurrentIndex(panel.simIntegrator.findData("euler"))
    assert scene.simulation.integrator == "euler"
    panel.simDt.setValue(0.002)
    assert scene.simulation.dt == 0.002
    panel.simOnContact.setCurrentIndex(panel.simOnContact.findData("stop"))
    assert scene.simulation.on_contact == "stop"
    # torque type: constant gets a zero vector, one undo step
    depth = doc.undo_stack.count()
    panel.simTorqueType.setCurrentIndex(panel.simTorqueType.findData("constant"))
    assert scene.simulation.torques.type == "constant" and scene.simulation.torques.tau == [0.0] * 6
    assert doc.undo_stack.count() == depth + 1
    assert not panel.simKp.isVisibleTo(panel) and panel.simTau.isVisibleTo(panel)
    panel.simTau.setText("1, 2, 3, 4, 5, 6")
    panel.simTau.editingFinished.emit()
    assert scene.simulation.torques.tau == [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
    doc.undo_stack.undo()
    doc.undo_stack.undo()
    assert scene.simulation.torques.type == "pd"
    assert panel.simTorqueType.currentData() == "pd"
    # the run uses the edited scene
    panel.simDuration.setValue(0.1)
    rig.select("forward-dynamics")
    table = rig.click_run_and_wait()
    assert table.n_rows == 51  # 0.1 s at 2 ms


def test_a_scene_without_motion_gets_one_on_first_edit(qtbot):
    scene = six_link_scene()
    scene.motion = None
    r = Rig(qtbot, scene)
    r.panel.motionDuration.setValue(0.5)
    m = r.document.scene.motion
    assert m is not None and m.duration == 0.5 and m.start == [0.0] * 6
    r.document.undo_stack.undo()
    assert r.document.scene.motion is None


def _type_into(qtbot, field, text):
    """Type like a user: select all, type, press Enter."""
    field.setFocus()
    field.selectAll()
    qtbot.keyClicks(field, text)
    qtbot.keyClick(field, Qt.Key.Key_Return)


@pytest.mark.parametrize("name, attr, owner, text", [
    ("motionDuration", "duration", "motion", "-1"),
    ("motionDt", "dt", "motion", "0"),
    ("simDuration", "duration", "simulation", "-0.5"),
    ("simDt", "dt", "simulation", "0*pi"),
])
def test_invalid_duration_or_step_is_refused_with_the_validators_message(qtbot, name, attr, owner, text):
    r = Rig(qtbot, six_link_scene())
    doc = r.document
    field = r.panel.findChild(QLineEdit, name)
    before = copy.deepcopy(doc.scene)
    depth = doc.undo_stack.count()
    refused = []
    r.panel.refused.connect(refused.append)
    _type_into(qtbot, field, text)
    assert doc.scene == before  # nothing changed
    assert doc.undo_stack.count() == depth  # and there is nothing to undo
    # the validator's own message, shown under the field
    expected = [f.problem for f in validate_scene(_with(before, owner, attr, parse_number(text)))
                if f.place == f"{owner}.{attr}"]
    assert expected and expected[0].startswith("must be positive")
    assert refused == [expected[0]]
    assert field.error_text == expected[0]
    assert field.row.error_label.isVisibleTo(r.panel) and field.row.error_label.text() == expected[0]
    assert field.text() == text  # what was refused stays to be corrected
    # a valid value is taken and clears the message
    _type_into(qtbot, field, "0.25")
    assert getattr(getattr(doc.scene, owner), attr) == 0.25
    assert doc.undo_stack.count() == depth + 1
    assert field.error_text is None and not field.row.error_label.isVisibleTo(r.panel)


def _with(scene, owner, attr, value):
    trial = copy.deepcopy(scene)
    setattr(getattr(trial, owner), attr, value)
    return trial


def test_input_fields_read_expressions(rig, qtbot):
    scene = rig.document.scene
    _type_into(qtbot, rig.panel.motionDuration, "2*pi")
    assert scene.motion.duration == pytest.approx(2 * math.pi)
    _type_into(qtbot, rig.panel.motionGoal, "pi/2; -1.5e-3 30deg 0 0 0")
    assert scene.motion.goal == pytest.approx([math.pi / 2, -1.5e-3, math.radians(30), 0.0, 0.0, 0.0])
    depth = rig.document.undo_stack.count()
    _type_into(qtbot, rig.panel.motionGoal, "1, 2")  # two values for six joints: the validator says no
    assert scene.motion.goal[0] == pytest.approx(math.pi / 2)
    assert rig.document.undo_stack.count() == depth
    assert "6" in rig.panel.motionGoal.error_text


def test_export_results(rig, tmp_path):
    with pytest.raises(ValueError):
        rig.panel.export_results(tmp_path / "none.csv")  # nothing run yet
    rig.select("inverse-dynamics")
    table = rig.click_run_and_wait()
    csv = rig.panel.export_results(tmp_path / "r.csv")
    lines = open(csv, encoding="utf-8").read().splitlines()
    assert lines[0].startswith("t,q1,q2,q3,q4,q5,q6,qd1")
    assert len(lines) == table.n_rows + 1
    assert float(lines[-1].split(",")[0]) == pytest.approx(1.0)
    tsv = rig.panel.export_results(tmp_path / "r.tsv")
    assert open(tsv, encoding="utf-8").readline().startswith("t\tq1")
    xlsx = rig.panel.export_results(tmp_path / "r.xlsx")
    openpyxl = pytest.importorskip("openpyxl")
    ws = openpyxl.load_workbook(xlsx, read_only=True)["results"]
    rows = list(ws.iter_rows(values_only=True))
    assert rows[0][0] == "t [s]" and len(rows) == table.n_rows + 1
    png = rig.panel.export_results(tmp_path / "r.png")
    img = QImage(str(png))
    assert not img.isNull() and img.width() > 500
    arr = np.frombuffer(img.constBits(), dtype=np.uint8)
    assert arr.std() > 5
    svg = rig.panel.export_results(tmp_path / "r.svg")
    assert ET.parse(svg).getroot().tag.endswith("svg")
    with pytest.raises(ValueError):
        rig.panel.export_results(tmp_path / "r.doc")


def test_export_without_attached_plot(qtbot, tmp_path):
    doc = SceneDocument(six_link_scene())
    panel = DynamicsPanel(doc)
    qtbot.addWidget(panel)
    panel.show_error = lambda m: None
    with qtbot.waitSignal(panel.runFinished, timeout=30000):
        panel.run()
    path = panel.export_results(tmp_path / "p.png")
    assert not QImage(str(path)).isNull()


def test_playback_moves_viewport_plot_and_table(rig, qtbot):
    viewport = Viewport3D(rig.document)
    qtbot.addWidget(viewport)
    rig.panel.attach_viewport(viewport)
    if QGuiApplication.platformName() == "offscreen":
        label = viewport.findChild(QLabel, "viewport3dPlaceholder")
        assert label is not None and "OpenGL" in label.text()
        assert viewport.view is None
    rig.select("forward-dynamics")
    table = rig.click_run_and_wait()
    pb = rig.panel.playback
    assert pb.isEnabled() and pb.rows == table.n_rows
    assert pb.row == table.n_rows - 1  # the end of the run is shown
    pb.seek_row(123)
    t = table.data[123, 0]
    assert rig.plot.cursor_value() == t
    assert rig.table.currentIndex().row() == 123
    np.testing.assert_allclose(viewport.configuration(), table.block("q", 6)[123])
    # the plot's cursor seeks
    rig.plot._cursors["q"].setValue(0.3)
    rig.plot._on_cursor_dragged("q", rig.plot._cursors["q"])
    assert abs(table.data[pb.row, 0] - 0.3) < 1e-9
    # picking a table row seeks
    rig.table.setCurrentIndex(rig.table.model().index(50, 0))
    assert pb.row == 50
    # play advances in real time and stops at the end
    pb.seek_row(0)
    pb.play()
    assert pb.is_playing()
    qtbot.wait(300)
    assert pb.row > 0
    qtbot.waitUntil(lambda: not pb.is_playing(), timeout=3000)  # 0.5 s of motion
    assert pb.row == table.n_rows - 1


def test_playback_shows_recorded_contacts(qtbot):
    from raums_gui.app.widgets.playback import PlaybackBar
    from raums_gui.problems.results import Column

    table = solve(six_link_scene(), "inverse-dynamics")
    table.add_column(Column("contact_pair", "", "label", ("", "link6/wall")))
    k = table.index("contact_pair")
    table.data[: table.n_rows, k] = 0
    table.data[150:160, k] = 1

    class FakeViewport:
        robot_model = type("M", (), {"link_names": tuple(f"link{i}" for i in range(1, 7))})()

        def __init__(self):
            self.calls = []

        def set_configuration(self, q):
            self.q = q

        def set_colliding(self, links, objects):
            self.calls.append((list(links), list(objects)))

    bar = PlaybackBar()
    qtbot.addWidget(bar)
    view = FakeViewport()
    bar.attach(viewport=view)
    bar.set_table(table)
    bar.seek_row(10)
    assert view.calls == []  # nothing touches, nothing to clear
    bar.seek_row(155)
    assert view.calls[-1] == (["link6"], ["wall"])
    bar.seek_row(170)
    assert view.calls[-1] == ([], [])


def test_viewport_placeholder_keeps_its_api(qtbot):
    doc = SceneDocument(six_link_scene())
    viewport = Viewport3D(doc)
    qtbot.addWidget(viewport)
    assert viewport.objectName() == "viewport3d"
    viewport.set_configuration(np.full(6, 0.1))
    np.testing.assert_allclose(viewport.configuration(), 0.1)
    viewport.set_colliding(["link2"], [])
    assert viewport.colliding() == ({"link2"}, set())
    viewport.fit_to_scene()
    viewport.set_view("iso")
    for name in ("front", "top", "side"):
        getattr(viewport, f"view_{name}")()
    with pytest.raises(ValueError):
        viewport.set_configuration(np.zeros(3))
    if QGuiApplication.platformName() == "offscreen":
        assert viewport.grab_image() is None
        assert viewport.findChild(QLabel, "viewport3dPlaceholder").isVisibleTo(viewport)
