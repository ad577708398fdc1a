"""Whole-process times of the command line: ``raums solve`` (20 s of the PUMA 560 at 1 kHz, RK4)
against a Pinocchio process writing the same CSV (pin_forward_reference.py), and ``raums report``
on the PUMA. Each command runs REPEATS times, alternating; the medians of the wall-clock time and
of the CPU time (user + system of the child process) are printed. With ``cold`` it also runs
the first ``raums solve`` of an empty kernel cache (a fresh NUMBA_CACHE_DIR). Prints figures;
nothing here is a pass/fail test.

Run:  .venv/bin/python benchmarks/bench_process.py [REPEATS] [cold]   (``pip install pin`` for the reference)
"""
from __future__ import annotations

import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PUMA = ROOT / "scenes" / "puma560.json"


def timed_process(argv, env=None) -> tuple[float, float]:
    """(wall s, CPU s) of one child process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(argv, check=True, env=env, cwd=ROOT, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main(repeats=3, cold=False):
    with tempfile.TemporaryDirectory() as tmp:
        scene = Path(tmp) / "puma_20s.json"
        doc = json.loads(PUMA.read_text())
        doc["simulation"]["duration"] = 20.0  # 20,001 samples at dt = 1 ms
        scene.write_text(json.dumps(doc))
        py = sys.executable
        commands = {
            "raums solve (20 s, 1 kHz, RK4)": [py, "-m", "raums_gui.cli", "solve", str(scene), "--problem",
                                               "forward-dynamics", "--out", f"{tmp}/raums.csv", "--quiet"],
            "Pinocchio process, same CSV": [py, str(ROOT / "benchmarks" / "pin_forward_reference.py"), str(scene),
                                            f"{tmp}/pin.csv"],
            "raums report (PUMA 560)": [py, "-m", "raums_gui.cli", "report", str(PUMA), "--out", f"{tmp}/report",
                                        "--quiet"],
        }
        for argv in commands.values():  # kernels compiled or loaded once, files cached by the system
            timed_process(argv)
        runs = {label: [] for label in commands}
        for _ in range(repeats):
            for label, argv in commands.items():
                runs[label].append(timed_process(argv))
        for label, times in runs.items():
            wall = statistics.median(w for w, _ in times)
            cpu = statistics.median(c for _, c in times)
            print(f"  {label:32s} wall {wall:6.2f} s   CPU {cpu:6.2f} s   (median of {repeats})")
        solve, pin = (statistics.median(c for _, c in runs[k]) for k in list(commands)[:2])
        print(f"  solve / Pinocchio process, CPU: {solve / pin:.2f}")
        if cold:
            env = {**os.environ, "NUMBA_CACHE_DIR": f"{tmp}/empty-cache"}
            wall, cpu = timed_process(commands["raums solve (20 s, 1 kHz, RK4)"], env=env)
            print(f"  first raums solve, empty kernel cache: wall {wall:6.1f} s   CPU {cpu:6.1f} s")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 and sys.argv[1].isdigit() else 3, "cold" in sys.argv[1:])
