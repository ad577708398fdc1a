"""Screenshots of the engineering-analysis views (issue #6) and of the main window with them.

Run under X (OpenGL for the 3D view):
    xvfb-run -a -s "-screen 0 1600x1000x24" env QT_QPA_PLATFORM=xcb \
        .venv/bin/python docs/screenshots/make_analysis_screenshots.py
Writes the PNGs next to this file.
"""
from __future__ import annotations

import os
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT))
os.environ["RAUMS_GUI_CONFIG_DIR"] = tempfile.mkdtemp(prefix="raums-shots-")  # a fresh default layout
os.environ["RAUMS_GUI_DATA_DIR"] = tempfile.mkdtemp(prefix="raums-shots-data-")

from raums_gui.app import SCENES, create_main_window  # noqa: E402
from raums_gui.app.application import application  # noqa: E402
from raums_gui.app.viewport.view3d import grab_with_gl  # noqa: E402

app = application()
VIEW_SIZE = (1440, 560)


def pump(seconds=0.3, until=None, timeout=120.0):
    t0 = time.perf_counter()
    while True:
        app.processEvents()
        elapsed = time.perf_counter() - t0
        if elapsed >= seconds and (until is None or until() or elapsed > timeout):
            return
        time.sleep(0.01)


def window(scene):
    w = create_main_window(str(SCENES / scene))
    w.resize(1600, 1000)
    w.show()
    pump(0.6)
    w.dynamics_panel.show_error = lambda m: print("run error:", m)
    return w


def run(w, problem, method="lagrange-euler"):
    a, panel = w.analysis, w.dynamics_panel
    panel.set_problem(problem)
    panel.set_method(method)
    n = len(a.history)
    panel.run()
    pump(0.2, until=lambda: len(a.history) > n and not a.busy())
    return a.history.records[-1]


def view_shot(w, attr, name, size=VIEW_SIZE, before=None):
    """The view's dock alone, floated at ``size``."""
    d = w.analysis.docks[attr]
    d.setFloating(True)
    d.resize(*size)
    d.move(80, 80)
    d.show()
    d.raise_()
    pump(0.4)
    if before is not None:
        before()
        pump(0.4)
    img = d.grab()
    img.save(str(HERE / name))
    print("wrote", HERE / name)
    d.setFloating(False)
    pump(0.3)


def close(w):
    w.document.undo_stack.setClean()
    w.close()
    pump(0.2)


# 1. PUMA 560: torque terms, reactions, inner workings of an inverse-dynamics run
w = window("puma560.json")
run(w, "inverse-dynamics")
a = w.analysis
a.terms.set_joint(1)
view_shot(w, "terms", "analysis_torque_terms_overlaid.png")
a.terms.set_mode("stacked")
view_shot(w, "terms", "analysis_torque_terms_stacked.png")
a.terms.set_mode("overlaid")
a.reactions.set_joint(1)
view_shot(w, "reactions", "analysis_joint_reactions.png")
w.dynamics_panel.playback.seek_row(60)
a.inner.matrices.select("D")


def inner_ready():
    pump(0.1, until=lambda: a.inner.inner_row == 60 and not a.inner.is_busy())
    a.inner.compute_round_trip()
    pump(0.1, until=lambda: a.inner.round_trip is not None or a.inner.round_trip_error)
    a.inner.matrices.select("D")


view_shot(w, "inner", "analysis_inner_workings.png", size=(1440, 520), before=inner_ready)
# a second, faster motion, then compare the two runs
w.dynamics_panel.motionDuration.setValue(1.5)
pump(0.2)
run(w, "inverse-dynamics")
a.runs.set_column("tau2")
pump(0.2, until=lambda: a.runs.difference is not None)
view_shot(w, "runs", "analysis_run_history.png")
close(w)

# 2. SCARA with a motion too fast for its drives: drive sizing with passes and failures
w = window("scara.json")
w.dynamics_panel.motionDuration.setValue(0.55)
pump(0.2)
run(w, "inverse-dynamics")
a = w.analysis
a.drives.set_joint(0)
view_shot(w, "drives", "analysis_drive_sizing.png", size=(1600, 520))
a.show_view("drives")
w.dynamics_panel.playback.seek_row(a.drives.result.joints[0].t_peak_torque and
                                   int(round(a.drives.result.joints[0].t_peak_torque / 0.005)))
pump(0.8)
grab_with_gl(w).save(str(HERE / "main_window_drive_sizing.png"))
print("wrote", HERE / "main_window_drive_sizing.png")
close(w)

# 3. The planar 2-link arm swinging under the paper's explicit Euler at a coarse step
w = window("planar_2link.json")
panel = w.dynamics_panel
panel.simIntegrator.setCurrentIndex(panel.simIntegrator.findData("euler"))
panel.simDt.setValue(0.01)
panel.simDuration.setValue(2.0)
pump(0.2)
run(w, "forward-dynamics")
a = w.analysis
a.compare_integrators()
pump(0.2, until=lambda: a.energy.comparison is not None or a.energy.compare_error)
view_shot(w, "energy", "analysis_energy_integrators.png", size=(1500, 600))
close(w)

# 4. The main window with the analysis docks: PUMA 560 after an inverse-dynamics run, the
#    drive-sizing view in front, playback at the most loaded instant
w = window("puma560.json")
rec = run(w, "inverse-dynamics")
a = w.analysis
w.dynamics_panel.playback.seek_row(rec.rows // 3)
a.show_view("terms")
a.terms.set_joint(1)
w.viewport.fit_to_scene()
pump(0.8)
grab_with_gl(w).save(str(HERE / "main_window_analysis.png"))
print("wrote", HERE / "main_window_analysis.png")
close(w)
