"""Every row of issue 15's performance table in one run, side by side with Pinocchio (and the
Robotics Toolbox where it applies and is installed), as ratios where there is a peer, else the
measured figure against its target.

    QT_QPA_PLATFORM=offscreen .venv/bin/python benchmarks/run_all.py [--quick] [--cold]

The rows come from the benchmarks that measure them (nothing is measured twice here):
``bench_dynamics`` (per call, batches: its row functions), ``bench_process`` (whole ``raums``
processes), ``bench_window`` (fresh ``raums gui`` processes: window shown, first runs, analysis
views) and ``bench_event_loop`` (a long run's start, the XLSX export, in this process).
``--cold`` adds the first ``raums solve`` with an empty kernel cache (a minute and more);
``--quick`` repeats less; ``--only gui window`` runs some groups of rows (dynamics, gui, process, window). Timing on a shared machine is noisy: ratios taken side by side are the
steadiest figures; the wall-clock rows give ranges over the repeats. Prints; asserts nothing.
"""
from __future__ import annotations

import argparse
import importlib.util
import json
import os
import statistics
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(HERE))
os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import bench_dynamics  # noqa: E402
import bench_event_loop  # noqa: E402
import bench_process  # noqa: E402
import bench_window  # noqa: E402

GROUPS = ("dynamics", "gui", "process", "window")
ROWS: list = []  # (what, ours, reference, ratio or None, target, met or None)


def row(what: str, ours: str, reference: str, ratio, target: str, met) -> None:
    ROWS.append((what, ours, reference, ratio, target, met))


def spread(values, unit="s", scale=1.0) -> str:
    values = [v * scale for v in values]
    if len(values) == 1:
        return f"{values[0]:.2f} {unit}"
    return f"{min(values):.2f}–{max(values):.2f} {unit}"


def toolbox_rows(quick: bool) -> None:
    """One sample of the Robotics Toolbox's own PUMA 560 (``rne``) against ours on the PUMA 560
    scene given as a manipulator (the README's way) and Pinocchio's ``rnea`` (the same arm)."""
    if importlib.util.find_spec("roboticstoolbox") is None:
        row("one sample, Robotics Toolbox rne (PUMA 560)", "not installed", "roboticstoolbox is not importable",
            None, "—", None)
        return
    import numpy as np
    import pinocchio as pin
    import roboticstoolbox as rtb

    from raums_gui.dynamics import inverse_dynamics
    from raums_gui.io import load_scene
    from raums_gui.io.pinocchio_bridge import to_pinocchio
    from raums_gui.model.robot import compile_manipulator

    manipulator = load_scene(ROOT / "scenes" / "puma560.json").manipulator
    pm = to_pinocchio(compile_manipulator(manipulator))
    data = pm.createData()
    puma = rtb.models.DH.Puma560()
    q, qd, qdd = (np.random.default_rng(k).uniform(-1, 1, 6) for k in range(3))
    g = np.array(pm.gravity.linear)
    best = bench_dynamics.interleaved_best({
        "rtb": lambda: puma.rne(q, qd, qdd), "pin": lambda: pin.rnea(pm, data, q, qd, qdd),
        "ours": lambda: inverse_dynamics(manipulator, q, qd, qdd, g, "newton-euler"),
    }, number=50 if quick else 200, repeat=10 if quick else 30)
    row("one sample, inverse_dynamics(manipulator) NE vs the Robotics Toolbox's Puma560.rne",
        f"{best['ours'] * 1e6:.1f} µs", f"rne {best['rtb'] * 1e6:.1f} µs, Pinocchio rnea {best['pin'] * 1e6:.2f} µs",
        best["ours"] / best["rtb"], "—", None)


def dynamics_rows(quick: bool) -> None:
    """Per call and batches, from bench_dynamics' row functions: (name, ratio, target)."""
    for name, ratio, target in bench_dynamics.bench_per_call(repeat=30 if quick else 100):
        row(name, "", "Pinocchio", ratio, f"≤ {target:g}×", ratio <= target)
    for name, ratio, target in bench_dynamics.bench_batches(repeat=10 if quick else 40):
        row(name, "", "Pinocchio rnea loop", ratio, f"≤ {target:g}×" if target else "—",
            None if target is None else ratio <= target)


def process_rows(repeats: int, cold: bool) -> None:
    """``raums solve`` (20 s at 1 kHz, RK4) against the Pinocchio process, ``raums report``; the
    cold start."""
    with tempfile.TemporaryDirectory() as tmp:
        scene = Path(tmp) / "puma_20s.json"
        doc = json.loads((ROOT / "scenes" / "puma560.json").read_text())
        doc["simulation"]["duration"] = 20.0
        scene.write_text(json.dumps(doc))
        py = sys.executable
        solve = [py, "-m", "raums_gui.cli", "solve", str(scene), "--problem", "forward-dynamics",
                 "--out", f"{tmp}/raums.csv", "--quiet"]
        pin = [py, str(HERE / "pin_forward_reference.py"), str(scene), f"{tmp}/pin.csv"]
        report = [py, "-m", "raums_gui.cli", "report", str(ROOT / "scenes" / "puma560.json"), "--out",
                  f"{tmp}/report", "--quiet"]
        for argv in (solve, pin, report):
            bench_process.timed_process(argv)  # kernels and files cached
        times = {"solve": [], "pin": [], "report": []}
        for _ in range(repeats):
            for key, argv in (("solve", solve), ("pin", pin), ("report", report)):
                times[key].append(bench_process.timed_process(argv)[0])
        ratios = [a / b for a, b in zip(times["solve"], times["pin"])]
        row("raums solve 20 s at 1 kHz RK4 (PUMA), whole process", spread(times["solve"]),
            f"Pinocchio process {spread(times['pin'])}", statistics.median(ratios), "≤ 1.0×",
            statistics.median(ratios) <= 1.0)
        report_s = statistics.median(times["report"])
        row("raums report (PUMA 560)", spread(times["report"]), "—", None, "≤ 5 s", report_s <= 5.0)
        if cold:
            env = {**os.environ, "NUMBA_CACHE_DIR": f"{tmp}/empty-kernel-cache"}
            wall, _cpu = bench_process.timed_process(solve, env=env)
            row("first raums solve, empty kernel cache", f"{wall:.1f} s", "Pinocchio: none", None, "≤ 15 s",
                wall <= 15.0)
        else:
            row("first raums solve, empty kernel cache", "not run (--cold)", "", None, "≤ 15 s", None)


def window_rows(repeats: int) -> None:
    runs = bench_window.window_runs(repeats)

    def values(key):
        return [r[key] for r in runs if key in r]

    shown = values("shown")
    row("window shown after `raums gui` starts", spread(shown) + f" (CPU {spread(values('shown_cpu'))})", "—",
        None, "≤ 1.5 s", statistics.median(shown) <= 1.5)
    first = values("run_s") + values("run_forward_s")
    row("first run of each problem in a fresh GUI process (PUMA)", spread(first), "—", None, "≤ 0.5 s",
        max(first) <= 0.5 if first else None)
    views = values("views_s")
    row("Torque Terms + Joint Reactions after the first run", spread(views), "—", None, "≤ 0.5 s",
        statistics.median(views) <= 0.5 if views else None)


def gui_rows(repeats: int) -> None:
    from raums_gui.app.application import application

    app = application()
    with tempfile.TemporaryDirectory() as tmp:
        seconds, gap, cpu = bench_event_loop.xlsx_export(app, tmp)
    row("XLSX export of a 201-row table from the GUI", f"{seconds:.2f} s in a job",
        f"event-loop gap {gap:.0f} ms, GUI-thread CPU {cpu:.0f} ms", None, "off the GUI thread", cpu <= 50)
    starts = bench_event_loop.long_run_start(app, repeats=repeats)
    walls, cpus = [w for w, _ in starts], [c for _, c in starts]
    row("longest event-loop stall when a 600 s simulation starts", spread(walls, "ms"),
        f"GUI-thread CPU in one turn {spread(cpus, 'ms')}", None, "≤ 50 ms", max(cpus) <= 50)


def print_table() -> None:
    print()
    for what, ours, reference, ratio, target, met in ROWS:
        r = f"ratio {ratio:.2f}" if ratio is not None else ""
        m = "met" if met else ("NOT met" if met is not None else "")
        print(f"{what}\n    ours: {ours or '—'}   reference: {reference or '—'}   {r}   target {target}   {m}")
    print()
    print(f"load average while measuring: {', '.join(f'{x:.1f}' for x in os.getloadavg())} "
          f"(on {os.cpu_count()} cores: the wall-clock rows are only as good as the machine is quiet)")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="fewer repeats")
    p.add_argument("--cold", action="store_true", help="also the first raums solve with an empty kernel cache")
    p.add_argument("--only", nargs="+", choices=GROUPS, help="only these groups of rows")
    a = p.parse_args(argv)
    repeats = 2 if a.quick else 3
    groups = a.only or GROUPS
    if "dynamics" in groups:
        dynamics_rows(a.quick)
        toolbox_rows(a.quick)
    if "gui" in groups:
        gui_rows(repeats)
    if "process" in groups:
        process_rows(repeats, a.cold)
    if "window" in groups:
        window_rows(repeats)
    print_table()
    return 0


if __name__ == "__main__":
    sys.exit(main())
