"""Screenshots of the main window at a given size, one per bottom tab (the Results Plot and each
analysis view raised in turn), after an inverse- and a forward-dynamics run of a scene.

    env QT_QPA_PLATFORM=offscreen python scripts/screenshots.py --size 1366x768 --out /tmp/shots
    xvfb-run -a -s "-screen 0 1920x1080x24" env QT_QPA_PLATFORM=xcb python scripts/screenshots.py ...

Offscreen draws everything but the 3D view (it stays blank); under X (Xvfb) the 3D view is drawn
too. Settings and recovery files go to fresh temporary folders, so the window starts in its default
layout. Prints the path of each PNG written.
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _parse(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--size", default="1366x768", help="window size WIDTHxHEIGHT in pixels (default 1366x768)")
    p.add_argument("--out", default=".", help="folder for the PNG files")
    p.add_argument("--scene", default=str(ROOT / "scenes" / "puma560.json"), help="scene file to open")
    p.add_argument("--no-run", action="store_true", help="do not run the problems first")
    args = p.parse_args(argv)
    width, height = (int(v) for v in args.size.lower().split("x"))
    return args, width, height


def main(argv=None) -> int:
    args, width, height = _parse(argv)
    os.environ["RAUMS_GUI_CONFIG_DIR"] = tempfile.mkdtemp(prefix="raums-shots-")
    os.environ["RAUMS_GUI_DATA_DIR"] = tempfile.mkdtemp(prefix="raums-shots-data-")
    sys.path.insert(0, str(ROOT))
    from PySide6.QtTest import QTest

    from raums_gui.app import create_main_window
    from raums_gui.app.application import application
    from raums_gui.app.viewport.view3d import grab_with_gl

    application()

    def pump(settle_ms=300, until=lambda: True, timeout_s=180.0):
        """Process events for ``settle_ms``, then until ``until()`` holds (at most ``timeout_s``)."""
        QTest.qWait(settle_ms)
        deadline = time.monotonic() + timeout_s
        while not until() and time.monotonic() < deadline:
            QTest.qWait(20)

    w = create_main_window(args.scene)
    w.resize(width, height)
    w.show()
    pump(600)
    panel, analysis = w.dynamics_panel, w.analysis
    panel.show_error = lambda m: print("run error:", m)
    if not args.no_run:
        for problem in ("forward-dynamics", "inverse-dynamics"):
            n = len(analysis.history)
            panel.set_problem(problem)
            panel.run()
            pump(200, until=lambda: len(analysis.history) > n and not analysis.busy())
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    tag = f"{width}x{height}"
    for dock in [w.plot_dock] + list(analysis.docks.values()):
        dock.raise_()
        pump(500, until=lambda: not analysis.busy())
        path = out / f"main_{tag}_{dock.objectName()}.png"
        grab_with_gl(w).save(str(path))
        print(path)
    w.document.undo_stack.setClean()
    w.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
