"""The background load of the compiled kernels in a real ``raums gui`` process.

With an empty kernel cache (NUMBA_CACHE_DIR pointed at a new folder: a first start, or a numba
upgrade) the window shows, then says "Preparing compiled kernels — first start only" with a
progress bar while numba compiles off the GUI thread, and the GUI thread keeps turning its event
loop meanwhile; Ctrl+Q then ends the process cleanly (the compile under way is waited for, the
rest not started). Asserts on what happened and in which order, never on wall-clock times."""
from __future__ import annotations

import json
import os
import subprocess
import sys

from raums_gui.app import REPO_ROOT, SCENES

DRIVER = r'''
import json, sys

from PySide6.QtCore import QTimer

from raums_gui import cli
from raums_gui.app import threads
from raums_gui.app.application import application
from raums_gui.app.threads import kernel_preload

app = application()
out = {"log": [], "ticks_while_compiling": 0}


def window():
    return next((w for w in app.topLevelWidgets() if w.objectName() == "mainWindow"), None)


def poll():
    w = window()
    if w is None or not w.isVisible():
        return
    if "shown" not in out["log"]:
        out["log"].append("shown")
        out["viewport_waits"] = w.viewport._deferred
    job = kernel_preload.preload()
    status = w.kernel_status
    if status is None or not status.label.isVisible():
        return
    out["ticks_while_compiling"] += 1  # the GUI thread's event loop turns while numba compiles
    if out["ticks_while_compiling"] < 3:
        return
    timer.stop()
    out["log"].append("message")
    out["text"] = status.label.text()
    out["progress_visible"] = status.progress.isVisible()
    out["job_running"] = job.is_running()
    w.actionQuit.trigger()  # Ctrl+Q while the compile goes on
    out["log"].append("closed")
    out["running_after_close"] = [j.name for j in threads.running() if j._thread.isRunning()]


timer = QTimer()
timer.setInterval(20)
timer.timeout.connect(poll)
timer.start()
QTimer.singleShot(600000, app.quit)  # never under way: the test fails on the log
status = cli.main(["gui", "--lang", "en", sys.argv[1]])
print("RESULT " + json.dumps(out), flush=True)
sys.exit(status)
'''


def test_an_empty_kernel_cache_is_said_in_the_window_and_closing_waits_cleanly(tmp_path):
    driver = tmp_path / "driver.py"
    driver.write_text(DRIVER)
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen", PYTHONPATH=str(REPO_ROOT),
               NUMBA_CACHE_DIR=str(tmp_path / "empty-kernel-cache"),
               RAUMS_GUI_CONFIG_DIR=str(tmp_path / "config"), RAUMS_GUI_DATA_DIR=str(tmp_path / "data"))
    env.pop("DISPLAY", None)
    proc = subprocess.run([sys.executable, str(driver), str(SCENES / "puma560.json")], env=env, cwd=tmp_path,
                          capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr
    assert "QThread: Destroyed" not in proc.stderr, proc.stderr
    out = json.loads(next(ln for ln in proc.stdout.splitlines() if ln.startswith("RESULT "))[len("RESULT "):])
    assert out["log"] == ["shown", "message", "closed"], out
    assert out["viewport_waits"], out  # the 3D view waits for its kernels instead of compiling on the GUI thread
    assert out["text"] == "Preparing compiled kernels — first start only", out
    assert out["progress_visible"] and out["job_running"], out
    assert out["ticks_while_compiling"] >= 3, out
    assert out["running_after_close"] == [], out  # the close waited for the compile under way
