"""How soon the window of ``raums gui`` is on the screen, and how soon a first run is done.

Each repeat starts a fresh process (``raums gui`` on the PUMA 560, through ``cli.main`` as the
user's command does) and reads, from the process's own clock, the seconds from the interpreter's
start to

- ``shown``: the main window's first paint (and ``shown_cpu``, the process's CPU seconds until
  then: less sensitive to other processes on a loaded machine than the wall-clock time);
- ``kernels``: the background load of the compiled kernels ended (:mod:`raums_gui.app.threads.kernel_preload`);
- ``first_run``: a first inverse-dynamics run (F5 as soon as the kernels are loaded) finished, and
  how long that run itself took (``run_s``: Run pressed → "Done"); then how long the Torque Terms
  and Joint Reactions views took to show it (``views_s``), and a first forward-dynamics run
  (``run_forward_s``).

With ``--importtime`` it prints instead the modules that take longest to import before the window
shows (``python -X importtime``, self time). Prints figures; nothing here is a pass/fail test.

    QT_QPA_PLATFORM=offscreen .venv/bin/python benchmarks/bench_window.py [REPEATS] [--importtime]
"""
from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PUMA = ROOT / "scenes" / "puma560.json"

DRIVER = r'''
import json, sys, time
T0 = float(sys.argv[2])  # the parent's CLOCK_MONOTONIC just before it started this process


def now():
    return time.clock_gettime(time.CLOCK_MONOTONIC) - T0


from PySide6.QtCore import QEvent, QObject, QTimer

from raums_gui import cli
from raums_gui.app.application import application
try:
    from raums_gui.app.threads import kernel_preload
except ImportError:  # a tree before the preload (for a comparison)
    kernel_preload = None

app = application()
out = {}


def window():
    return next((w for w in app.topLevelWidgets() if w.objectName() == "mainWindow"), None)


class Watch(QObject):
    def eventFilter(self, obj, event):
        if event.type() == QEvent.Type.Paint and "shown" not in out and obj is window():
            out["shown"] = now()
            out["shown_cpu"] = time.process_time()  # one thread ran until now: the GUI thread's CPU
            QTimer.singleShot(0, wire)
        return False


def wire():
    w = window()
    panel = w.dynamics_panel
    views = lambda: (w.analysis.terms.runner, w.analysis.reactions.runner)  # made after the first paint

    def ran_inverse(table):
        out["first_run"] = now()
        out["run_s"] = panel.last_run_seconds
        panel.runFinished.disconnect(ran_inverse)
        done = now()

        def poll():
            if all(job.state == "finished" for job in views()):
                out["views_s"] = now() - done
                timer.stop()
                panel.set_problem("forward-dynamics")
                panel.runFinished.connect(ran_forward)
                w.actionRun.trigger()

        timer = QTimer(w)
        timer.setInterval(5)
        timer.timeout.connect(poll)
        timer.start()

    def ran_forward(table):
        out["run_forward_s"] = panel.last_run_seconds
        if sys.argv[3] == "quit":
            w.files.maybe_save = lambda: True
            w.close()

    def ready():
        out["kernels"] = now()
        panel.set_problem("inverse-dynamics")
        panel.runFinished.connect(ran_inverse)
        w.actionRun.trigger()

    job = kernel_preload.preload() if kernel_preload is not None else None
    if job is None or job.is_ready:
        ready()
    else:
        job.ready.connect(ready)


watch = Watch()
app.installEventFilter(watch)
QTimer.singleShot(120000, app.quit)
status = cli.main(["gui", sys.argv[1]])
print("RESULT " + json.dumps(out), flush=True)
sys.exit(status)
'''


LABELS = (("shown", "window shown"), ("shown_cpu", "  CPU until shown"), ("kernels", "kernels loaded"),
          ("first_run", "first run finished"), ("run_s", "first inverse-dynamics run"),
          ("views_s", "Torque Terms + Joint Reactions after it"), ("run_forward_s", "first forward-dynamics run"))


def window_runs(repeats: int = 3) -> list[dict]:
    """``repeats`` fresh processes (after one that fills the system's file cache): their figures."""
    with tempfile.TemporaryDirectory() as tmp:
        driver = Path(tmp) / "driver.py"
        driver.write_text(DRIVER)
        one(driver, tmp)
        return [one(driver, tmp) for _ in range(repeats)]


def one(driver: Path, tmp: str) -> dict:
    env = dict(os.environ, RAUMS_GUI_CONFIG_DIR=f"{tmp}/config", RAUMS_GUI_DATA_DIR=f"{tmp}/data",
               PYTHONPATH=str(ROOT))
    env.setdefault("QT_QPA_PLATFORM", "offscreen")
    import time

    start = time.clock_gettime(time.CLOCK_MONOTONIC)
    proc = subprocess.run([sys.executable, str(driver), str(PUMA), repr(start), "quit"], env=env, cwd=tmp,
                          capture_output=True, text=True, timeout=300)
    line = next((ln for ln in proc.stdout.splitlines() if ln.startswith("RESULT ")), None)
    if line is None:
        raise RuntimeError(proc.stderr[-2000:])
    return json.loads(line[len("RESULT "):])


def importtime(tmp: str, top: int = 25) -> None:
    """The slowest imports (self time) of a process that builds the window and quits."""
    code = ("import sys; from PySide6.QtCore import QTimer; from raums_gui import cli; "
            "from raums_gui.app.application import application; app = application(); "
            "QTimer.singleShot(0, app.quit); sys.exit(cli.main(['gui', sys.argv[1]]))")
    env = dict(os.environ, RAUMS_GUI_CONFIG_DIR=f"{tmp}/config", RAUMS_GUI_DATA_DIR=f"{tmp}/data",
               PYTHONPATH=str(ROOT))
    env.setdefault("QT_QPA_PLATFORM", "offscreen")
    proc = subprocess.run([sys.executable, "-X", "importtime", "-c", code, str(PUMA)], env=env, cwd=tmp,
                          capture_output=True, text=True, timeout=300)
    rows = []
    for ln in proc.stderr.splitlines():
        if ln.startswith("import time:") and "|" in ln and "self" not in ln:
            self_us, cumulative, name = (p.strip() for p in ln[len("import time:"):].split("|"))
            rows.append((int(self_us), int(cumulative), name.strip()))
    total = sum(r[0] for r in rows)
    print(f"imports before the window: {total / 1e6:.2f} s (self times summed); the slowest:")
    for self_us, cumulative, name in sorted(rows, reverse=True)[:top]:
        print(f"  {self_us / 1000:7.1f} ms  (cumulative {cumulative / 1000:7.1f} ms)  {name}")
    heavy = [name for name in ("numba", "scipy", "pinocchio", "openpyxl", "fcl", "trimesh") if
             any(r[2] == name for r in rows)]
    print("heavy packages imported before the window:", ", ".join(heavy) or "none")


def main(argv) -> int:
    repeats = int(argv[0]) if argv and argv[0].isdigit() else 3
    if "--importtime" in argv:
        with tempfile.TemporaryDirectory() as tmp:
            importtime(tmp)
        return 0
    runs = window_runs(repeats)
    for key, label in LABELS:
        values = [r[key] for r in runs if key in r]
        if values:
            print(f"  {label:40s} {min(values):6.2f}–{max(values):6.2f} s   median "
                  f"{statistics.median(values):6.2f} s   ({len(values)} runs)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
