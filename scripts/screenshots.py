"""Screenshots of the application: one per bottom tab of the main window (the default), or the user
guide's set (``--guide``), in English or Russian (``--lang``).

    env QT_QPA_PLATFORM=offscreen python scripts/screenshots.py --size 1366x768 --out /tmp/shots
    xvfb-run -a -s "-screen 0 1920x1080x24" env QT_QPA_PLATFORM=xcb python scripts/screenshots.py --guide --lang ru

- default: after an inverse- and a forward-dynamics run of ``--scene``, the window with the Results
  Plot and each analysis view raised in turn, ``main_<size>_<dock>.png`` in ``--out``.
- ``--guide``: the pictures docs/guide.<lang>.md shows, ``docs/screenshots/<lang>/<name>.png`` (or in
  ``--out``): the PUMA 560's runs and views, a 3-link arm built from scratch through the GUI's
  commands with an obstacle it touches, a payload, the URDF import of the UR5 (example-robot-data),
  the Study dock and the View → Language menu open over the window; ``--extras`` adds ``ur5_main_window.png`` (the
  imported UR5 in the main window).

Offscreen draws everything but the 3D view (it stays blank); under X (Xvfb) the 3D view is drawn
too. A window under 900 px high takes the small-screen layout (the Results Table among the bottom
tabs), whatever the X screen's size; the status bar names scene files relative to the repository. Settings and recovery files go to fresh temporary folders, so the window starts in its default
layout. PNGs are made smaller (256 colours with Pillow, optipng, when installed). Prints the path of each PNG written.
"""
from __future__ import annotations

import argparse
import importlib.metadata
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GUIDE = ("main_window", "dh_link", "environment_contact", "loads", "inverse_dynamics_run", "forward_dynamics_run",
         "torque_terms", "joint_reactions", "drive_sizing", "energy_integrators", "inner_workings", "run_history",
         "urdf_import", "study", "language_menu")
VIEWS = {"torque_terms": "terms", "joint_reactions": "reactions", "drive_sizing": "drives",
         "energy_integrators": "energy", "inner_workings": "inner", "run_history": "runs"}


def _parse(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--size", default="1366x768", help="window size WIDTHxHEIGHT in pixels (default 1366x768)")
    p.add_argument("--out", default=None, help="folder for the PNG files (default: . , or docs/screenshots/<lang> with --guide)")
    p.add_argument("--scene", default=str(ROOT / "scenes" / "puma560.json"), help="scene file to open")
    p.add_argument("--lang", choices=("en", "ru"), default="en", help="the interface language (default en)")
    p.add_argument("--guide", action="store_true", help="the user guide's screenshots (see above)")
    p.add_argument("--extras", action="store_true", help="with --guide: also the UR5 in the main window")
    p.add_argument("--no-run", action="store_true", help="do not run the problems first (default mode)")
    args = p.parse_args(argv)
    width, height = (int(v) for v in args.size.lower().split("x"))
    if args.out is None:
        args.out = str(ROOT / "docs" / "screenshots" / args.lang) if args.guide else "."
    return args, width, height


class Shooter:
    """The application, one main window, and the saving of pictures."""

    def __init__(self, out: Path, width: int, height: int):
        from PySide6.QtTest import QTest

        from raums_gui.app import main_window
        from raums_gui.app.application import application

        shown_path = main_window.path_text  # the status bar names the scene's file from the repository, not /work/…
        main_window.path_text = lambda doc: _relative(shown_path(doc))

        self.app = application()
        self._wait = QTest.qWait
        self.out = out
        self.out.mkdir(parents=True, exist_ok=True)
        self.size = (width, height)
        self.window = None

    def pump(self, settle_ms=300, until=lambda: True, timeout_s=1200.0):
        """Process events for ``settle_ms``, then until ``until()`` holds (at most ``timeout_s``)."""
        self._wait(settle_ms)
        deadline = time.monotonic() + timeout_s
        while not until() and time.monotonic() < deadline:
            self._wait(20)

    def open(self, scene_path=None):
        from raums_gui.app import create_main_window
        from raums_gui.app.main_window import SMALL_SCREEN_HEIGHT

        if self.window is not None:
            self.window.document.undo_stack.setClean()
            self.window.close()
        w = self.window = create_main_window(scene_path)
        w.resize(*self.size)
        if self.size[1] < SMALL_SCREEN_HEIGHT:
            w.apply_default_layout(small=True)  # what a screen of this size gets, whatever Xvfb's is
        w.show()
        w.dynamics_panel.show_error = lambda m: print("run error:", m)
        self.pump(600)
        w.statusBar().clearMessage()  # "Opened /work/…/scene.json"
        return w

    def run(self, problem: str) -> None:
        panel, analysis = self.window.dynamics_panel, self.window.analysis
        n = len(analysis.history)
        panel.set_problem(problem)
        panel.run()
        self.pump(200, until=lambda: len(analysis.history) > n and not analysis.busy())

    def settle(self):
        """Until the views and the 3D view's meshes are done."""
        from raums_gui.app.viewport.view3d import Viewport3D

        view = self.window.findChild(Viewport3D, "viewport3d")
        self.pump(400, until=lambda: not self.window.analysis.busy() and not (view and view.meshes_pending))

    def save(self, name: str, widget=None, popups=()) -> Path:
        from raums_gui.app.viewport.view3d import grab_with_gl

        path = self.out / f"{name}.png"
        image = grab_with_gl(self.window) if widget is None else widget.grab()
        if widget is None and popups:
            from PySide6.QtGui import QPainter

            painter = QPainter(image)
            for popup in popups:  # menus are windows of their own: painted in where they show
                painter.drawPixmap(self.window.mapFromGlobal(popup.pos()), popup.grab())
            painter.end()
        image.save(str(path))
        shrink(path)
        print(path)
        return path


def _relative(text: str) -> str:
    """A path under the repository as a relative one (other texts as they are)."""
    return os.path.relpath(text, ROOT) if os.path.isabs(text) and text.startswith(str(ROOT)) else text


def shrink(path: Path) -> None:
    """A smaller PNG: 256 colours (Pillow, when installed; the window's flat colours survive it),
    then optipng when installed."""
    try:
        from PIL import Image
    except ImportError:
        Image = None
    if Image is not None:
        with Image.open(path) as im:
            small = im.convert("RGB").quantize(256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
        small.save(path, optimize=True)
    if shutil.which("optipng"):
        subprocess.run(["optipng", "-quiet", "-o2", str(path)], check=False)


def tab_shots(s: Shooter, args) -> None:
    """The default mode: the window with each bottom tab raised."""
    w = s.open(args.scene)
    if not args.no_run:
        for problem in ("forward-dynamics", "inverse-dynamics"):
            s.run(problem)
    tag = f"{s.size[0]}x{s.size[1]}"
    for dock in [w.plot_dock] + list(w.analysis.docks.values()):
        dock.raise_()
        s.settle()
        s.save(f"main_{tag}_{dock.objectName()}")


def build_arm_with_obstacle(w) -> None:
    """File → New, two links added in the tree (three in all), their DH lengths and an obstacle set
    through the document's edits (what the property editor does), a motion that sweeps into it."""
    from raums_gui.model import edits
    from raums_gui.model.components import Pose

    w.files.new_file()
    doc = w.document
    for _ in range(2):
        doc.select(doc.scene.manipulator.links[-1])
        w.tree_panel.add_link()
    for link, a in zip(doc.scene.manipulator.links, (0.5, 0.4, 0.3)):
        doc.apply_edit([edits.AttrChange(link.joint.dh, "a", a)], "a")
    ball = w.tree_panel.add_object("sphere")
    doc.apply_edit([edits.AttrChange(ball, "pose", Pose((0.75, 0.45, 0.0)))], "place")
    doc.apply_edit([edits.AttrChange(ball.shape, "radius", 0.12)], "size")
    for attr, value in (("goal", [1.2, -0.6, -0.4]), ("duration", 2.0)):  # what the Dynamics panel's fields do
        doc.apply_edit(edits.input_changes(doc.scene, "motion", attr, value), attr)
    doc.select(ball)


def ur5_import(s: Shooter):
    """The URDF import dialog on the UR5 (its preview shown) and what it imports."""
    from raums_gui.app.dialogs.urdf_import import UrdfImportDialog

    robots = importlib.metadata.distribution("example-robot-data").locate_file(
        "cmeel.prefix/share/example-robot-data/robots")
    dialog = UrdfImportDialog(s.window, path=os.path.join(str(robots), "ur_description/urdf/ur5_robot.urdf"))
    dialog.resize(760, 560)
    dialog.show()
    s.pump(500)
    s.save("urdf_import", dialog)
    result = dialog.result_import
    dialog.close()
    return result


def language_menu(s: Shooter) -> None:
    """View → Language, open over the window."""
    from PySide6.QtWidgets import QMenu

    w = s.window
    language = w.findChild(QMenu, "languageMenu")
    view = next(m for m in w.findChildren(QMenu) if language.menuAction() in m.actions())
    bar = w.menuBar()
    view.popup(bar.mapToGlobal(bar.actionGeometry(view.menuAction()).bottomLeft()))
    s.pump(300)
    view.setActiveAction(language.menuAction())
    language.popup(view.mapToGlobal(view.actionGeometry(language.menuAction()).topRight()))
    s.pump(300)
    s.save("language_menu", popups=(view, language))
    language.close()
    view.close()


def guide_shots(s: Shooter, args) -> None:
    """The user guide's pictures (:data:`GUIDE`), and with ``--extras`` the UR5 in the main window."""
    from raums_gui.app.dialogs.service import dialogs

    w = s.open(ROOT / "scenes" / "puma560.json")
    s.run("forward-dynamics")
    w.plot_dock.raise_()
    s.settle()
    s.save("forward_dynamics_run")
    s.run("inverse-dynamics")
    w.plot_dock.raise_()
    s.settle()
    s.save("main_window")
    w.table_dock.raise_()
    s.settle()
    s.save("inverse_dynamics_run")
    for name, attr in VIEWS.items():
        w.analysis.show_view(attr)
        s.settle()
        s.save(name)
    w.study_dock.show()
    w.study_dock.raise_()
    s.settle()
    s.save("study")
    w.document.select(w.document.scene.manipulator.links[1])
    s.pump(300)
    s.save("dh_link", w.property_dock)
    language_menu(s)
    w = s.open(ROOT / "scenes" / "payload_cell.json")
    if w.document.scene.loads:
        w.document.select(w.document.scene.loads[0])
    w.plot_dock.raise_()
    s.settle()
    s.save("loads")
    w.document.undo_stack.setClean()
    build_arm_with_obstacle(w)
    s.run("inverse-dynamics")
    w.plot_dock.raise_()
    s.settle()
    s.save("environment_contact")
    result = ur5_import(s)
    if args.extras and result is not None:
        w.document.undo_stack.setClean()
        asked, dialogs.import_urdf = dialogs.import_urdf, lambda *a, **k: result
        try:
            w.files.import_urdf(result.path)
        finally:
            dialogs.import_urdf = asked
        s.run("inverse-dynamics")
        w.plot_dock.raise_()
        s.settle()
        s.save("ur5_main_window")


def main(argv=None) -> int:
    args, width, height = _parse(argv)
    os.environ["RAUMS_GUI_CONFIG_DIR"] = tempfile.mkdtemp(prefix="raums-shots-")
    os.environ["RAUMS_GUI_DATA_DIR"] = tempfile.mkdtemp(prefix="raums-shots-data-")
    os.environ["RAUMS_LANG"] = args.lang
    sys.path.insert(0, str(ROOT))
    s = Shooter(Path(args.out), width, height)
    (guide_shots if args.guide else tab_shots)(s, args)
    s.window.document.undo_stack.setClean()
    s.window.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
