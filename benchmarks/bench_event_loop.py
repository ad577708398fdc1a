"""How free the GUI thread stays while a run streams into the dynamics panel, its results table
and plot (and, with ``--viewport``, the 3D view), and how fast the results table model grows.

    QT_QPA_PLATFORM=offscreen .venv/bin/python benchmarks/bench_event_loop.py [--viewport]
    xvfb-run -s "-screen 0 1600x1000x24" env QT_QPA_PLATFORM=xcb \\
        .venv/bin/python benchmarks/bench_event_loop.py --viewport

For each problem on the PUMA 560 (``scenes/puma560.json``; forward dynamics 6 s at 0.1 ms =
60,001 samples, inverse dynamics 100 s at 0.5 ms = 200,001 samples) a 10 ms timer on the GUI
thread records the gaps between its ticks: printed are the run's seconds, the number of table
updates, the longest gap and the 99th percentile (ms). A gap over 100 ms is a stall the user
sees. Then: growing a ResultsTableModel to 100,000 rows in 100 announcements, and reading a
cell of a real run's table (the tests check the behaviour; the timings live here, as they depend on the machine).
"""
from __future__ import annotations

import argparse
import gc
import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

from PySide6.QtCore import QTimer  # noqa: E402
from PySide6.QtWidgets import QApplication, QHBoxLayout, QWidget  # noqa: E402

from raums_gui.app import SCENES  # noqa: E402
from raums_gui.app.document.scene_document import SceneDocument  # noqa: E402
from raums_gui.app.panels.dynamics_panel import DynamicsPanel  # noqa: E402
from raums_gui.app.panels.results_plot import ResultsPlot  # noqa: E402
from raums_gui.app.panels.results_table import ResultsTableModel, ResultsTableView  # noqa: E402
from raums_gui.io import load_scene  # noqa: E402
from raums_gui.problems.runner import solve  # noqa: E402


def long_scene():
    s = load_scene(SCENES / "puma560.json")
    s.simulation.duration, s.simulation.dt = 6.0, 1e-4
    s.motion.duration, s.motion.dt = 100.0, 5e-4
    return s


def run_and_watch(app, problem: str, viewport: bool) -> dict:
    """One run through the panel's run button, a 10 ms timer watching the GUI thread."""
    doc = SceneDocument(long_scene())
    window = QWidget()
    lay = QHBoxLayout(window)
    panel, table, plot = DynamicsPanel(doc), ResultsTableView(), ResultsPlot()
    for w in (panel, table, plot):
        lay.addWidget(w)
    panel.attach_results(table, plot)
    if viewport:
        from raums_gui.app.viewport.view3d import Viewport3D

        view = Viewport3D(doc)
        lay.addWidget(view)
        panel.attach_viewport(view)
    panel.show_error = lambda message: print("error:", message)
    window.resize(1600, 800)
    window.show()
    panel.set_problem(problem)
    gaps, updates, last = [], [0], [time.perf_counter()]

    def tick():
        now = time.perf_counter()
        gaps.append(now - last[0])
        last[0] = now

    table.model().rowsInserted.connect(lambda *a: updates.__setitem__(0, updates[0] + 1))
    timer = QTimer()
    timer.setInterval(10)
    timer.timeout.connect(tick)
    panel.runFinished.connect(lambda _table: app.quit())
    timer.start()
    last[0] = time.perf_counter()
    panel.run()
    app.exec()
    timer.stop()
    panel.shutdown()
    window.close()
    g = np.array(gaps) * 1000
    return {"problem": problem, "rows": panel.last_table.n_rows, "seconds": panel.last_run_seconds,
            "updates": updates[0], "max_gap_ms": float(g.max()), "p99_gap_ms": float(np.percentile(g, 99))}


def table_model_timings() -> dict:
    n = 100_000
    table = solve(long_scene(), "inverse-dynamics")  # 200,001 rows; 100,000 of them shown
    model = ResultsTableModel()
    t0 = time.perf_counter()
    model.set_table(table, rows=0)
    for rows in range(1000, n + 1, 1000):
        model.set_row_count(rows)
    grow = time.perf_counter() - t0
    t0 = time.perf_counter()
    for r in range(0, n, 100):
        for c in range(model.columnCount()):
            model.data(model.index(r, c))
    read = (time.perf_counter() - t0) / (1000 * model.columnCount())
    return {"grow_100000_rows_s": grow, "read_cell_us": read * 1e6}


class GapWatch:
    """A 10 ms timer on the GUI thread: the longest gap between its ticks (wall, ms) and the
    most CPU the GUI thread spent between two ticks (ms: its own work in one event-loop turn,
    which other processes on a loaded machine do not lengthen as much)."""

    def __init__(self):
        self.max_wall = self.max_cpu = 0.0
        self.timer = QTimer()
        self.timer.setInterval(10)
        self.timer.timeout.connect(self.tick)

    def start(self):
        self.last, self.last_cpu = time.perf_counter(), time.thread_time()
        self.timer.start()

    def tick(self):
        now, cpu = time.perf_counter(), time.thread_time()
        self.max_wall = max(self.max_wall, 1000 * (now - self.last))
        self.max_cpu = max(self.max_cpu, 1000 * (cpu - self.last_cpu))
        self.last, self.last_cpu = now, cpu

    def stop(self):
        self.timer.stop()
        self.tick()


def long_run_start(app, seconds: float = 2.0, repeats: int = 3) -> list[tuple[float, float]]:
    """The first ``seconds`` of a 600 s forward simulation of the PUMA 560 at 0.5 ms (1,200,001
    samples) through the dynamics panel, its table and plot, cancelled then: per repeat, the
    longest event-loop gap and the most GUI-thread CPU in one turn (ms)."""
    scene = load_scene(SCENES / "puma560.json")
    solve(scene, "forward-dynamics")  # kernels loaded before the measurement
    scene.simulation.duration, scene.simulation.dt = 600.0, 5e-4
    out = []
    for _ in range(repeats):
        window = QWidget()
        lay = QHBoxLayout(window)
        panel, table, plot = DynamicsPanel(SceneDocument(scene.copy())), ResultsTableView(), ResultsPlot()
        for w in (panel, table, plot):
            lay.addWidget(w)
        panel.attach_results(table, plot)
        panel.show_error = lambda message: None
        window.resize(1600, 800)
        window.show()
        panel.set_problem("forward-dynamics")
        for _ in range(20):
            app.processEvents()
        watch = GapWatch()
        QTimer.singleShot(int(seconds * 1000), panel.cancel)
        panel.runFinished.connect(lambda _table: QTimer.singleShot(100, app.quit))
        watch.start()
        panel.run()
        app.exec()
        watch.stop()
        out.append((watch.max_wall, watch.max_cpu))
        panel.shutdown()
        window.close()
        window.deleteLater()
        app.processEvents()
        gc.collect()  # the last repeat's widgets gone: every repeat starts as the first (a young
        # collection of their garbage inside the next one took 80 ms of the GUI thread)
    return out


def xlsx_export(app, tmp) -> tuple[float, float, float]:
    """File → Export Results… of the PUMA 560's inverse-dynamics table (201 rows) as .xlsx in a
    real main window: (seconds the export took, longest event-loop gap meanwhile, most GUI-thread
    CPU in one turn meanwhile; ms)."""
    os.environ.setdefault("RAUMS_GUI_CONFIG_DIR", f"{tmp}/config")
    os.environ.setdefault("RAUMS_GUI_DATA_DIR", f"{tmp}/data")
    from raums_gui.app import create_main_window

    window = create_main_window(str(SCENES / "puma560.json"))
    window.show()
    panel = window.dynamics_panel
    panel.set_problem("inverse-dynamics")
    panel.runFinished.connect(lambda _table: app.quit())
    panel.run()
    app.exec()
    job = window.files.table_export
    job.finished.connect(lambda _path: app.quit())
    job.failed.connect(lambda message: (print("export failed:", message), app.quit()))
    watch = GapWatch()
    watch.start()
    t0 = time.perf_counter()
    window.files.export_results(f"{tmp}/results.xlsx")
    app.exec()
    seconds = time.perf_counter() - t0
    watch.stop()
    window.document.undo_stack.setClean()
    window.close()
    return seconds, watch.max_wall, watch.max_cpu


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--viewport", action="store_true", help="with the 3D view following the run (OpenGL)")
    args = parser.parse_args()
    app = QApplication.instance() or QApplication(sys.argv)
    for problem in ("forward-dynamics", "inverse-dynamics"):
        solve(load_scene(SCENES / "puma560.json"), problem)  # kernels loaded before the measurement
    for problem in ("forward-dynamics", "inverse-dynamics"):
        r = run_and_watch(app, problem, args.viewport)
        print(f"{r['problem']}: {r['rows']} rows in {r['seconds']:.2f} s, {r['updates']} table updates, "
              f"event-loop gap max {r['max_gap_ms']:.1f} ms, p99 {r['p99_gap_ms']:.1f} ms")
    t = table_model_timings()
    print(f"results table model: 100,000 rows in 100 steps {t['grow_100000_rows_s'] * 1000:.1f} ms, "
          f"data() {t['read_cell_us']:.2f} µs a cell")
    return 0


if __name__ == "__main__":
    sys.exit(main())
