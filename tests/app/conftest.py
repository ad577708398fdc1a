"""Shared fixtures of the GUI tests.

- Without a display the tests run on Qt's ``offscreen`` platform (the OpenGL tests run under
  Xvfb through pytest-xvfb, which sets DISPLAY).
- The QApplication is the program's own (:func:`raums_gui.app.application.application`), in
  English whatever the machine's locale (``RAUMS_LANG=en`` unless the run sets it).
- Settings and recovery files go to the test's tmp folder, never to the user's.
- Every dialog is replaced by :class:`FakeDialogs` (answers set per test), so nothing blocks.
- ``paced_solve`` paces runs by what a view shows, so that assertions on live updates hold
  whatever the machine's speed.
"""
from __future__ import annotations

import math
import os

if not os.environ.get("DISPLAY"):
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
os.environ.setdefault("RAUMS_LANG", "en")

import pytest


@pytest.fixture(scope="session", autouse=True)
def raums_application():
    """The QApplication set up as the program sets it up (style, pyqtgraph workarounds, garbage
    collection on the GUI thread, the switch interval), made before pytest-qt would make its own."""
    from raums_gui.app.application import application

    return application()


@pytest.fixture(autouse=True)
def isolated_gui_settings(tmp_path, monkeypatch):
    """QSettings and the recovery folder in tmp_path."""
    monkeypatch.setenv("RAUMS_GUI_CONFIG_DIR", str(tmp_path / "config"))
    monkeypatch.setenv("RAUMS_GUI_DATA_DIR", str(tmp_path / "data"))
    from PySide6.QtCore import QSettings

    for fmt in (QSettings.Format.IniFormat, QSettings.Format.NativeFormat):
        for scope in (QSettings.Scope.UserScope, QSettings.Scope.SystemScope):
            QSettings.setPath(fmt, scope, str(tmp_path / "qsettings"))
    yield tmp_path


class FakeDialogs:
    """Stands in for :data:`raums_gui.app.dialogs.service.dialogs`; records calls, answers from fields."""

    def __init__(self):
        self.calls: list = []
        self.errors: list = []  # (title, text)
        self.infos: list = []
        self.save_changes_answer = "discard"
        self.recover_answer = True
        self.open_scene_path = None
        self.save_scene_path = None
        self.mesh_path = None
        self.table_path = None  # what dialogs.open_table hands back (a motion's CSV file)
        self.export_path = None
        self.export_plot_path = None  # what dialogs.export_plot hands back (a .png or .svg path)
        self.report_folder = None
        self.urdf_import = None  # what File → Import URDF's dialog hands back (a UrdfImport)
        self.save_urdf_path = None

    def open_scene(self, parent, directory=""):
        self.calls.append(("open_scene", directory))
        return self.open_scene_path

    def save_scene(self, parent, suggested=""):
        self.calls.append(("save_scene", suggested))
        return self.save_scene_path

    def open_mesh(self, parent, directory=""):
        self.calls.append(("open_mesh", directory))
        return self.mesh_path

    def open_table(self, parent, directory=""):
        self.calls.append(("open_table", directory))
        return None if self.table_path is None else str(self.table_path)

    def export_results(self, parent, suggested=""):
        self.calls.append(("export_results", suggested))
        return self.export_path

    def export_plot(self, parent, suggested=""):
        self.calls.append(("export_plot", suggested))
        return None if self.export_plot_path is None else str(self.export_plot_path)

    def choose_report_folder(self, parent, suggested=""):
        self.calls.append(("choose_report_folder", suggested))
        return self.report_folder

    def open_document(self, parent, path):
        self.calls.append(("open_document", path))

    def import_urdf(self, parent, path=""):
        self.calls.append(("import_urdf", path))
        return self.urdf_import

    def save_urdf(self, parent, suggested=""):
        self.calls.append(("save_urdf", suggested))
        return self.save_urdf_path

    def ask_save_changes(self, parent, name):
        self.calls.append(("ask_save_changes", name))
        return self.save_changes_answer

    def ask_recover(self, parent, info):
        self.calls.append(("ask_recover", info))
        return self.recover_answer

    def error(self, parent, title, text):
        self.calls.append(("error", title, text))
        self.errors.append((title, text))

    def info(self, parent, title, text):
        self.calls.append(("info", title, text))
        self.infos.append((title, text))

    def asked(self, name) -> int:
        return sum(1 for c in self.calls if c[0] == name)


@pytest.fixture(autouse=True)
def fake_dialogs(monkeypatch):
    from raums_gui.app import dialogs as module

    fake = FakeDialogs()
    for name in ("open_scene", "save_scene", "open_mesh", "open_table", "export_results", "export_plot",
                 "choose_report_folder", "ask_save_changes", "ask_recover", "error", "info", "import_urdf", "save_urdf",
                 "open_document"):
        monkeypatch.setattr(module.dialogs, name, getattr(fake, name))
    return fake


def build_scene():
    """A valid 3-link arm (standard DH) with an obstacle, a load, a motion and a simulation."""
    from raums_gui.model.components import (
        DH, Drive, EnvironmentObject, Inertia, Joint, Limits, Link, Load, Manipulator, Motion, Pose, Scene,
        Shape, Simulation, TorqueInput,
    )

    def link(name, a, alpha, mass):
        return Link(
            name=name,
            joint=Joint("revolute", dh=DH(a=a, alpha=alpha), limits=Limits(-math.pi, math.pi, 3.0, 50.0)),
            mass=mass,
            com=(-a / 2, 0.0, 0.0),
            inertia=Inertia(0.01, 0.05, 0.05),
            shapes=[Shape("box", size=(a, 0.08, 0.08), origin=Pose((-a / 2, 0.0, 0.0)))],
            drive=Drive(gear_ratio=50.0, rotor_inertia=1e-4),
        )

    return Scene(
        name="Test arm",
        gravity=(0.0, 0.0, -9.81),
        manipulator=Manipulator(
            name="arm",
            base=Pose((0.0, 0.0, 0.2)),
            dh_convention="standard",
            links=[link("upper", 0.5, math.pi / 2, 4.0), link("fore", 0.4, 0.0, 2.5), link("hand", 0.1, 0.0, 0.5)],
        ),
        environment=[EnvironmentObject("table", Shape("box", size=(1.0, 0.6, 0.05)), Pose((0.8, 0.0, 0.4)))],
        loads=[Load("payload", "force", "hand", (0.0, 0.0, -20.0), (0.05, 0.0, 0.0), "world")],
        motion=Motion(type="quintic", duration=1.0, dt=0.01, start=[0.0, 0.1, 0.2], goal=[1.0, 1.1, 1.2]),
        simulation=Simulation(duration=0.5, dt=0.001, integrator="rk4", initial_q=[0.0, 0.1, 0.2],
                              initial_qd=[0.0, 0.0, 0.0], torques=TorqueInput(type="zero")),
    )


@pytest.fixture
def russian():
    """The interface in Russian for the test, English again after it."""
    from raums_gui.app import i18n

    i18n.install("ru")
    yield
    i18n.install("en")


@pytest.fixture
def scene():
    return build_scene()


@pytest.fixture
def scene_file(tmp_path):
    from raums_gui.io import save_scene

    path = tmp_path / "scenes" / "arm.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    save_scene(build_scene(), path)
    return path


@pytest.fixture
def make_window(qtbot):
    """``make_window(path=None)``: a main window on ``path``, closed (unsaved work discarded)
    at the end of the test."""
    from raums_gui.app import create_main_window

    windows = []

    def make(path=None):
        w = create_main_window(None if path is None else str(path))
        qtbot.addWidget(w)
        windows.append(w)
        return w

    yield make
    for w in windows:
        try:
            w.document.undo_stack.setClean()
            w.close()
        except RuntimeError:  # already deleted
            pass


@pytest.fixture
def window(make_window, scene_file):
    return make_window(scene_file)


PACED_CHUNKS = 5  # the first chunks of a paced run, each held until a view has shown them


@pytest.fixture
def paced_solve(monkeypatch):
    """``paced_solve(signal)``: runs of the solve worker go through the real ``solve``, whose
    first :data:`PACED_CHUNKS` (``paced_solve.chunks``) chunks each wait until ``signal`` (a view's: the results table's
    ``rowsInserted``, the 3D view's ``configurationChanged``) has fired — so the view updates at
    least that often during a run whatever the machine's speed; the rest runs free. (The wait's
    timeout only keeps a broken build from hanging.)"""
    import threading

    from raums_gui.problems import runner  # the solve worker imports runner.solve when a run starts

    real = runner.solve

    def install(signal):
        shown = threading.Event()
        signal.connect(lambda *a: shown.set())

        def paced(scene, problem, method, on_chunk=None, should_cancel=None):
            count = [0]

            def chunk(table, fraction):
                count[0] += 1
                held = count[0] <= PACED_CHUNKS and fraction < 1.0
                shown.clear()
                on_chunk(table, fraction)
                if held:
                    shown.wait(30.0)

            return real(scene, problem, method, on_chunk=chunk, should_cancel=should_cancel)

        monkeypatch.setattr(runner, "solve", paced)

    install.chunks = PACED_CHUNKS
    return install
