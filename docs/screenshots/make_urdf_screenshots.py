"""Screenshots of URDF import in the application: the import dialog on a branching vendor arm
(Franka Panda from example-robot-data) and the main window with the imported arm's CAD meshes.

Run under X (OpenGL):
    xvfb-run -a -s "-screen 0 1600x1000x24" env QT_QPA_PLATFORM=xcb \
        .venv/bin/python docs/screenshots/make_urdf_screenshots.py
Writes the PNGs next to this file.
"""
from __future__ import annotations

import importlib.metadata
import os
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1]))
os.environ["RAUMS_GUI_CONFIG_DIR"] = tempfile.mkdtemp(prefix="raums-shots-")  # not the user's settings

from raums_gui.app import create_main_window  # noqa: E402
from raums_gui.app.application import application  # noqa: E402
from raums_gui.app.dialogs.urdf_import import UrdfImportDialog  # noqa: E402
from raums_gui.app.viewport.view3d import Viewport3D, grab_with_gl  # noqa: E402

app = application()
ROBOTS = importlib.metadata.distribution("example-robot-data").locate_file("cmeel.prefix/share/example-robot-data/robots")
PANDA = os.path.join(str(ROBOTS), "panda_description/urdf/panda.urdf")


def pump(seconds=0.3):
    end = time.perf_counter() + seconds
    while time.perf_counter() < end:
        app.processEvents()
        time.sleep(0.01)


window = create_main_window()
window.resize(1600, 1000)
window.show()
pump(1.0)

dialog = UrdfImportDialog(window, path=PANDA, package_dirs=[])
dialog.show()
pump()
dialog.grab().save(str(HERE / "urdf_import_dialog.png"))
print("wrote", HERE / "urdf_import_dialog.png")
result = dialog.result_import
dialog.close()

window.document.reset(result.scene, None)
window.document.select(result.scene.manipulator.links[3])
view = window.findChild(Viewport3D, "viewport3d")
while view.meshes_pending:
    pump(0.1)
view.set_view("iso")
view.fit_to_scene()
pump(0.5)
grab_with_gl(window).save(str(HERE / "main_window_panda_urdf.png"))
print("wrote", HERE / "main_window_panda_urdf.png")
os._exit(0)
