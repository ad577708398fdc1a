"""Screenshots of the dynamics side of the GUI (3D view, results, the main window after a run).

Run under X (OpenGL):
    xvfb-run -a -s "-screen 0 1280x1024x24" env QT_QPA_PLATFORM=xcb \
        .venv/bin/python docs/screenshots/make_dynamics_screenshots.py
Writes the PNGs next to this file.
"""
from __future__ import annotations

import math
import os
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT))

from raums_gui.app.application import application  # noqa: E402

app = application()

from raums_gui.app.document.scene_document import SceneDocument  # noqa: E402
from raums_gui.app.viewport.view3d import Viewport3D, grab_with_gl  # noqa: E402
from raums_gui.io import load_scene  # noqa: E402
from raums_gui.model.components import DH, Inertia, Joint, Link, Manipulator, Motion, Scene  # noqa: E402


def pump(seconds=0.2):
    end = time.perf_counter() + seconds
    while time.perf_counter() < end:
        app.processEvents()
        time.sleep(0.01)


def viewport(scene, size=(800, 600)):
    doc = SceneDocument(scene)
    view = Viewport3D(doc)
    view.resize(*size)
    view.show()
    pump()
    return doc, view


def save(view_or_widget, name):
    path = HERE / name
    img = view_or_widget.grab_image() if hasattr(view_or_widget, "grab_image") else view_or_widget.grab()
    img.save(str(path))
    print("wrote", path)


def standing_arm():
    links = [
        Link(name="shoulder", joint=Joint(dh=DH(d=0.4, alpha=math.pi / 2)), mass=3.0, inertia=Inertia(0.05, 0.05, 0.01)),
        Link(name="upper", joint=Joint(dh=DH(a=0.4, theta=math.pi / 2)), mass=2.0, inertia=Inertia(0.01, 0.03, 0.03)),
        Link(name="fore", joint=Joint(dh=DH(a=0.3)), mass=1.0, inertia=Inertia(0.005, 0.01, 0.01)),
    ]
    return Scene(name="standing arm", manipulator=Manipulator(name="arm", links=links),
                 motion=Motion(type="quintic", duration=1.0, dt=0.01, start=[0.0] * 3, goal=[0.5, 0.3, -0.3]))


# 1. the GL test's scene: an arm standing up, front view
doc, view = viewport(standing_arm())
view.set_show_joint_axes(False)
view.set_view("front")
view.fit_to_scene()
pump()
save(view, "viewport3d_standing_arm_front.png")
view.close()

# 2. PUMA 560: iso view, joint axes and link frames, the shoulder selected, a pose
puma = load_scene(ROOT / "scenes" / "puma560.json")
doc, view = viewport(puma)
view.set_show_link_frames(True)
view.set_configuration([0.4, 0.7, -1.9, 0.3, 0.8, 0.0])
doc.select(puma.manipulator.links[1])
view.set_view("iso")
view.fit_to_scene()
pump()
save(view, "viewport3d_puma560_iso.png")
view.close()

# 3. the environment demo at its first contact, the touching pair in red
env_path = ROOT / "scenes" / "environment_demo.json"
if env_path.exists():
    from raums_gui.collision.world import CollisionWorld
    from raums_gui.model.robot import compile_manipulator
    from raums_gui.problems.trajectories import Trajectory

    scene = load_scene(env_path)
    model = compile_manipulator(scene.manipulator)
    world = CollisionWorld(scene, model)
    traj = Trajectory(scene.motion)
    q, _, _ = traj.evaluate(traj.times)
    res = world.sweep(traj.times, q)
    k = res.first_contact_index
    k = len(traj.times) - 1 if k is None else k
    touching = world.colliding_links(q[k])
    links = {l.name for l in scene.manipulator.links}
    doc, view = viewport(scene)
    view.set_configuration(q[k])
    view.set_colliding(touching & links, touching - links)
    view.set_view("iso")
    view.fit_to_scene()
    pump()
    save(view, "viewport3d_environment_contact.png")
    print(f"   contact at t = {traj.times[k]:.3f} s: {sorted(touching)}")
    view.close()

# 4. the main window after a forward-dynamics run on the PUMA 560, played back to the middle
from raums_gui.app import create_main_window  # noqa: E402

w = create_main_window(str(ROOT / "scenes" / "puma560.json"))
w.resize(1600, 1000)
w.show()
pump(0.5)
panel = w.dynamics_panel
panel.show_error = lambda m: print("run error:", m)
panel.set_problem("forward-dynamics")
done = []
panel.runFinished.connect(done.append)
panel.run()
t0 = time.perf_counter()
while not done and time.perf_counter() - t0 < 60:
    pump(0.05)
table = panel.last_table
panel.playback.seek_row(table.n_rows // 3)
w.results_plot.set_quantities(["q", "qd", "tau"])
w.viewport.fit_to_scene()
pump(0.5)
img = grab_with_gl(w)
img.save(str(HERE / "main_window_forward_dynamics_run.png"))
print("wrote", HERE / "main_window_forward_dynamics_run.png")
panel.export_results(HERE / "results_plot_forward_dynamics.png")
print("wrote", HERE / "results_plot_forward_dynamics.png")
w.document.undo_stack.setClean()
w.close()
