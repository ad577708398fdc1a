"""Closing the window of a real ``raums gui`` process during a long simulation (the PUMA 560,
F5, Ctrl+Q): the window hides at once — while the run's thread still runs — the run is cancelled
and its outcome dropped (no analysis of it starts while the process winds down), every job has
ended when the close returns, and the process exits with status 0.

Asserts on the order of what happened and on flags, never on wall-clock times."""
from __future__ import annotations

import json
import os
import subprocess
import sys

from raums_gui.app import REPO_ROOT, SCENES
from raums_gui.io import load_scene, save_scene

DRIVER = r'''
import json, sys

from PySide6.QtCore import QEvent, QObject, QTimer

from raums_gui import cli
from raums_gui.app import threads
from raums_gui.app.application import application

app = application()  # `raums gui` takes this application and makes its window on it
log = []  # what happened, in order
out = {"log": log}


def window():
    return next((w for w in app.topLevelWidgets() if w.objectName() == "mainWindow"), None)


class HideWatch(QObject):
    def eventFilter(self, obj, event):
        if event.type() == QEvent.Type.Hide and obj is window():
            worker = obj.dynamics_panel.worker
            log.append("hidden")
            out["run_thread_running_when_hidden"] = worker._thread is not None and worker._thread.isRunning()
        return False


watch = HideWatch()


def start():
    w = window()
    w.installEventFilter(watch)
    assert w.dynamics_panel.problemSelector.currentData() == "forward-dynamics"  # the scene's choice
    w.dynamics_panel.runFinished.connect(lambda table: log.append("run finished"))
    w.actionRun.trigger()  # F5
    timer.start()


def poll():
    w = window()
    worker = w.dynamics_panel.worker
    if worker is None or worker.rows == 0 or worker not in threads.running():
        return
    timer.stop()
    out["history_before"] = len(w.analysis.history)
    token = worker.token
    log.append("close")
    w.actionQuit.trigger()  # Ctrl+Q
    log.append("close returned")
    out["cancelled"] = token.should_cancel()
    out["running_after_close"] = [j.name for j in threads.running() if j._thread.isRunning()]
    app.aboutToQuit.connect(lambda: quitting(w))


def quitting(w):
    log.append("about to quit")
    out["running_at_quit"] = [j.name for j in threads.running()]
    out["history_at_quit"] = len(w.analysis.history)


timer = QTimer()
timer.setInterval(10)
timer.timeout.connect(poll)
QTimer.singleShot(0, start)
QTimer.singleShot(240000, app.quit)  # never under way: the test fails on the log
status = cli.main(["gui", sys.argv[1]])
print("RESULT " + json.dumps(out), flush=True)
sys.exit(status)
'''


def test_quit_during_a_long_simulation_hides_at_once_and_exits_cleanly(tmp_path):
    s = load_scene(SCENES / "puma560.json")
    s.simulation.duration, s.simulation.dt = 600.0, 5e-4  # the user's: 1,200,001 samples
    s.problem = "forward-dynamics"  # chosen in the file: the window closes with nothing to save
    scene = tmp_path / "puma_long.json"
    save_scene(s, scene)
    driver = tmp_path / "driver.py"
    driver.write_text(DRIVER)
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen", PYTHONPATH=str(REPO_ROOT),
               RAUMS_GUI_CONFIG_DIR=str(tmp_path / "config"), RAUMS_GUI_DATA_DIR=str(tmp_path / "data"))
    env.pop("DISPLAY", None)
    proc = subprocess.run([sys.executable, str(driver), str(scene)], env=env, cwd=tmp_path, capture_output=True,
                          text=True, timeout=400)
    assert proc.returncode == 0, proc.stderr
    assert "QThread: Destroyed" not in proc.stderr, proc.stderr
    out = json.loads(next(ln for ln in proc.stdout.splitlines() if ln.startswith("RESULT "))[len("RESULT "):])
    # the window hid inside the close, before the run's thread had ended; nothing of the run was shown
    assert out["log"] == ["close", "hidden", "close returned", "about to quit"], out
    assert out["run_thread_running_when_hidden"], out
    assert out["cancelled"] and out["running_after_close"] == [], out
    # no work started while the process wound down (the cancelled run was not analysed)
    assert out["running_at_quit"] == [] and out["history_at_quit"] == out["history_before"], out
