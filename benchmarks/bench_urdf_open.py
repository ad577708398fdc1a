"""How long opening a vendor arm with its CAD meshes takes in the application (< 2 s).

    xvfb-run -s "-screen 0 1600x1000x24" env QT_QPA_PLATFORM=xcb \\
        .venv/bin/python benchmarks/bench_urdf_open.py [--robot panda|ur5|xarm7|kinova|iiwa]

Each measurement runs in a fresh Python process (nothing cached, modules not imported), as a
user double-clicking would: the main window is made and shown, then the URDF is imported as
File → Import URDF does (read the chain ends, import, replace the scene) and the 3D view draws
it. Printed, in seconds from the process start and from the import:

- ``window``: the main window shown (Qt, pyqtgraph, numba kernels from their cache);
- ``arm drawn``: the first frame with the imported arm (stick figures stand in for the links
  whose meshes are still being read);
- ``meshes drawn``: the frame after the last visual mesh arrived (read, merged, decimated to
  at most DISPLAY_MAX_FACES triangles, uploaded);
- the frame time with every mesh (a repaint after an orbit).

Reference, in the same process after the application's run: Pinocchio building its model from
the same file plus trimesh reading the same visual meshes (``trimesh.load``), the work any
viewer must do at least; the ratio ``meshes drawn / reference``.
"""
from __future__ import annotations

import argparse
import importlib.metadata
import json
import os
import subprocess
import sys
import time

ROBOTS = {  # name: (path under example-robot-data's robots folder, tip)
    "panda": ("panda_description/urdf/panda.urdf", "panda_hand_tcp"),
    "ur5": ("ur_description/urdf/ur5_robot.urdf", "tool0"),
    "xarm7": ("xarm_description/urdf/xarm7.urdf", None),
    "kinova": ("kinova_description/robots/kinova.urdf", "j2s6s200_end_effector"),
}


def robot_path(name: str):
    rel, tip = ROBOTS[name]
    dist = importlib.metadata.distribution("example-robot-data")
    return str(dist.locate_file(f"cmeel.prefix/share/example-robot-data/robots/{rel}")), tip


def child(path: str, tip, start: float) -> dict:
    """The measurement, in this (fresh) process."""
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
    from PySide6.QtCore import QEventLoop, QTimer

    from raums_gui.app import create_main_window
    from raums_gui.io.urdf import import_urdf_with_report, urdf_chain_ends

    out = {}
    w = create_main_window()
    w.resize(1600, 1000)
    w.show()
    from raums_gui.app.viewport.view3d import Viewport3D

    view = w.findChild(Viewport3D, "viewport3d")
    gl = view.view

    def next_frame(timeout=10.0):
        loop = QEventLoop()
        gl.frameSwapped.connect(loop.quit)
        QTimer.singleShot(int(timeout * 1000), loop.quit)
        gl.update()
        loop.exec()
        gl.frameSwapped.disconnect(loop.quit)
        return time.perf_counter()

    next_frame()
    out["window"] = time.monotonic() - start  # the clock both processes share
    t0 = time.perf_counter()
    urdf_chain_ends(path)  # what the dialog reads first
    scene, warnings = import_urdf_with_report(path, tip=tip)
    w.document.reset(scene, None)
    out["import"] = time.perf_counter() - t0
    out["arm drawn"] = next_frame() - t0
    out["waiting"] = view.meshes_pending
    if view.meshes_pending:
        loop = QEventLoop()
        view.meshesLoaded.connect(loop.quit)
        QTimer.singleShot(30000, loop.quit)
        loop.exec()
    out["meshes drawn"] = next_frame() - t0
    faces = [it.opts["meshdata"].faceCount() for ms in view.link_meshes for it in ms]
    out["triangles"] = int(sum(faces))
    gl.orbit(10, 0)
    t1 = time.perf_counter()
    out["frame"] = next_frame() - t1
    out["warnings"] = len(view.warnings)

    # reference: Pinocchio's model and trimesh reading the same visual meshes
    import pinocchio
    import trimesh

    files = [s.file for l in scene.manipulator.links for s in l.visual_shapes if s.type == "mesh"]
    t2 = time.perf_counter()
    pinocchio.buildModelFromUrdf(path)
    for f in dict.fromkeys(files):
        trimesh.load(f, force="mesh")
    out["reference"] = time.perf_counter() - t2
    out["meshes"] = len(files)
    return out


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--robot", choices=sorted(ROBOTS), default="panda")
    p.add_argument("--repeat", type=int, default=2, help="fresh processes to run")
    p.add_argument("--child", nargs=2, help=argparse.SUPPRESS)
    a = p.parse_args()
    if a.child:
        path, tip = a.child
        r = child(path, None if tip == "-" else tip, float(os.environ["RAUMS_BENCH_START"]))
        print("RESULT " + json.dumps(r))
        os._exit(0)  # the measurement is done; skip the window's shutdown
    path, tip = robot_path(a.robot)
    print(f"{a.robot}: {path} (tip {tip or 'default'})")
    for k in range(a.repeat):
        env = dict(os.environ, RAUMS_GUI_CONFIG_DIR=os.path.join("/tmp", f"raums-bench-config-{os.getpid()}"))
        env["RAUMS_BENCH_START"] = repr(time.monotonic())
        proc = subprocess.run([sys.executable, __file__, "--child", path, tip or "-"], env=env,
                              capture_output=True, text=True)
        line = next((l for l in proc.stdout.splitlines() if l.startswith("RESULT ")), None)
        if line is None:
            print(proc.stdout, proc.stderr, file=sys.stderr)
            return 1
        r = json.loads(line[7:])
        print(f"  run {k + 1}: window {r['window']:.2f} s after start; import {1e3 * r['import']:.0f} ms; "
              f"arm drawn {r['arm drawn']:.2f} s (waiting for {r['waiting']} meshes); "
              f"{r['meshes']} meshes drawn {r['meshes drawn']:.2f} s after the import "
              f"({r['triangles']} triangles, frame {1e3 * r['frame']:.0f} ms); "
              f"reference (Pinocchio + trimesh.load) {r['reference']:.2f} s, ratio {r['meshes drawn'] / r['reference']:.2f}; "
              f"{r['warnings']} view warnings")
    return 0


if __name__ == "__main__":
    sys.exit(main())
