"""Closing the main window while a job runs, in a real process of its own: the job is cancelled,
its thread ends, and the process exits with status 0 — never "QThread: Destroyed while thread is
still running" (which aborts it).

Each case opens a copy of the PUMA 560 scene (``scenes/puma560.json``) with a motion or a
simulation far longer than the test, starts one kind of job, waits (polling the registry of
running jobs) until that job is under way, and closes the window.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from raums_gui.app import REPO_ROOT, SCENES
from raums_gui.io import load_scene, save_scene

SCRIPT = r'''
import json, sys
from dataclasses import replace

from PySide6.QtCore import QTimer
from PySide6.QtWidgets import QApplication

from raums_gui.app import create_main_window, threads

kind, path = sys.argv[1], sys.argv[2]
w = create_main_window(path)  # makes the application
app = QApplication.instance()
w.show()
panel, analysis = w.dynamics_panel, w.analysis
out = {"seen": False}


def job():
    """The job this case closes the window on, once it is under way (else None)."""
    if kind == "solve":
        j = panel.worker
        ok = j is not None and j.rows > 0
    elif kind == "compare":
        j = analysis.energy.compare
        ok = j.token is not None and j.token.fraction > 0.0
    elif kind == "cross-check":
        j = analysis.inner.cross_runner
        ok = j.is_running()
    else:
        j = analysis.inner.rt_job
        ok = j.token is not None and j.token.fraction > 0.0
    return j if ok and j in threads.running() else None


def start():
    """The run the job needs first, then the job."""
    if kind == "solve":
        panel.set_problem("forward-dynamics")
        panel.run()
        return
    panel.set_problem("forward-dynamics" if kind == "compare" else "inverse-dynamics")
    if kind == "cross-check":
        analysis.show_view("inner")  # the cross-check runs while its view shows
    panel.runFinished.connect(lambda table: QTimer.singleShot(0, follow_up))
    panel.run()


def follow_up():
    if kind == "compare":
        long = analysis.energy.record.scene.copy()
        long.simulation = replace(long.simulation, duration=2000.0)
        analysis.energy.compare_integrators(long)
    elif kind == "round-trip":
        analysis.compute_round_trip()


def poll():
    j = job()
    if j is None:
        return
    timer.stop()
    out.update(seen=True, name=j.name, state=j.state)
    out["closed"] = w.close()
    out["cancel_requested"] = j.token.should_cancel()
    out["thread_ended"] = j._thread is None or j._thread.isFinished()
    out["still_running"] = [r.name for r in threads.running() if r._thread is not None and r._thread.isRunning()]
    app.quit()


timer = QTimer()
timer.setInterval(10)
timer.timeout.connect(poll)
timer.start()
QTimer.singleShot(0, start)
QTimer.singleShot(240000, app.quit)  # never seen under way: the test fails on "seen"
status = app.exec()
print("RESULT " + json.dumps(out), flush=True)
sys.exit(status)
'''


def _long_scene(tmp_path, kind):
    s = load_scene(SCENES / "puma560.json")
    # the problem the case selects, chosen in the file (so selecting it is no edit to save on close)
    s.problem = "forward-dynamics" if kind in ("solve", "compare") else "inverse-dynamics"
    if kind == "solve":
        s.simulation.duration, s.simulation.dt = 400.0, 1e-4  # 4,000,001 samples (the limit is 5,000,000)
    elif kind == "cross-check":
        s.motion.duration, s.motion.dt = 100.0, 1e-3  # the cross-check takes 100,000 samples
    elif kind == "round-trip":
        s.motion.duration, s.motion.dt = 300.0, 1e-3  # the round trip simulates 300,001 samples
    path = tmp_path / f"puma_{kind}.json"
    save_scene(s, path)
    return path


@pytest.mark.parametrize("kind", ["solve", "compare", "cross-check", "round-trip"])
def test_closing_the_window_cancels_the_job_and_exits_cleanly(tmp_path, kind):
    script = tmp_path / "close_while_running.py"
    script.write_text(SCRIPT)
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen", PYTHONPATH=str(REPO_ROOT),
               RAUMS_GUI_CONFIG_DIR=str(tmp_path / "config"), RAUMS_GUI_DATA_DIR=str(tmp_path / "data"))
    env.pop("DISPLAY", None)
    proc = subprocess.run([sys.executable, str(script), kind, str(_long_scene(tmp_path, kind))], env=env,
                          cwd=tmp_path, capture_output=True, text=True, timeout=400)
    assert "QThread: Destroyed" not in proc.stderr, proc.stderr
    assert proc.returncode == 0, proc.stderr
    line = next(ln for ln in proc.stdout.splitlines() if ln.startswith("RESULT "))
    out = json.loads(line[len("RESULT "):])
    assert out["seen"], f"the {kind} job was never seen running:\n{proc.stderr}"
    assert out["closed"] and out["cancel_requested"] and out["thread_ended"], out
    assert out["still_running"] == [], out
    assert out["state"] == "running", out  # under way, not done, when the window closed
