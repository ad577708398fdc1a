"""Speed of the dynamics engine against Pinocchio, measured in one process (and, for the whole
simulation command, in processes started the same way). Prints ratios; lower is better.

1. Inverse dynamics of the PUMA 560 over 10,000 samples, one batch call, against Pinocchio's
   ``rnea`` called in a Python loop over the same samples: newton-euler (target <= 1.0) and
   lagrange-euler (target <= 3.0).
2. A 20 s forward simulation at 1 kHz with RK4 of the PUMA 560: the whole
   ``raums solve ... --problem forward-dynamics`` process against a process doing the same with
   Pinocchio's ``aba`` and writing the same CSV (target <= 2.0).

Run:  .venv/bin/python benchmarks/bench_dynamics.py   (needs ``pip install pin``)
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def best_of(fn, repeat=5):
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def bench_inverse_dynamics(samples=10_000):
    import pinocchio as pin

    from raums_gui.dynamics import inverse_dynamics
    from raums_gui.io import load_scene
    from raums_gui.io.pinocchio_bridge import to_pinocchio
    from raums_gui.model.robot import compile_manipulator

    model = compile_manipulator(load_scene(ROOT / "scenes" / "puma560.json").manipulator)
    pm = to_pinocchio(model)
    data = pm.createData()
    rng = np.random.default_rng(0)
    q, qd, qdd = (rng.uniform(-np.pi, np.pi, (samples, model.n)) for _ in range(3))
    rows = [(q[k], qd[k], qdd[k]) for k in range(samples)]

    def pin_loop():
        return [pin.rnea(pm, data, a, b, c) for a, b, c in rows]

    ref = np.array(pin_loop())
    t_pin = best_of(pin_loop)
    results = {}
    for method in ("newton-euler", "lagrange-euler"):
        tau = inverse_dynamics(model, q, qd, qdd, gravity=pm.gravity.linear, method=method)
        err = np.max(np.abs(tau - ref)) / np.max(np.abs(ref))
        t = best_of(lambda: inverse_dynamics(model, q, qd, qdd, gravity=pm.gravity.linear, method=method))
        results[method] = (t, t / t_pin, err)
    print(f"inverse dynamics, PUMA 560, {samples} samples: Pinocchio rnea loop {t_pin * 1e3:.1f} ms")
    for method, (t, ratio, err) in results.items():
        target = 1.0 if method == "newton-euler" else 3.0
        print(f"  {method:15s} {t * 1e3:7.1f} ms   ratio {ratio:5.2f} (target <= {target})   max rel. diff {err:.1e}")
    return results


def bench_forward_process(duration=20.0, dt=1e-3, repeat=3):
    doc = json.loads((ROOT / "scenes" / "puma560.json").read_text())
    for link in doc["manipulator"]["links"]:  # dynamics only: the collision sweep has its own benchmark
        link.pop("shapes", None)
    doc["simulation"] = {
        "duration": duration, "dt": dt, "integrator": "rk4",
        "initial": {"q": [0, 0.3, -0.3, 0, 0.2, 0], "qd": [0, 0, 0, 0, 0, 0]},
        "torques": {"type": "pd", "kp": [280, 420, 100, 12, 11, 12], "kd": [70, 105, 25, 3, 2.75, 3],
                    "target": [0.5, 1.2, -1.2, 0.3, 0.4, 0.2], "gravity_compensation": True},
    }
    tmp = Path(tempfile.mkdtemp())
    scene = tmp / "puma_sim.json"
    scene.write_text(json.dumps(doc))
    raums = [str(Path(sys.executable).with_name("raums")), "solve", str(scene), "--problem", "forward-dynamics",
             "--out", str(tmp / "ours.csv"), "--quiet"]
    ref = [sys.executable, str(ROOT / "benchmarks" / "pin_forward_reference.py"), str(scene), str(tmp / "pin.csv")]
    env = dict(os.environ)
    subprocess.run(raums, check=True, env=env)  # fills the numba cache
    subprocess.run(ref, check=True, env=env)

    def timed(cmd):
        return best_of(lambda: subprocess.run(cmd, check=True, env=env), repeat)

    t_ours = timed(raums)
    t_pin = timed(ref)
    a = np.genfromtxt(tmp / "ours.csv", delimiter=",", names=True, usecols=range(1 + 6 * 4))
    b = np.genfromtxt(tmp / "pin.csv", delimiter=",", names=True, usecols=range(1 + 6 * 4))
    diff = max(np.max(np.abs(a[f"q{j}"] - b[f"q{j}"])) for j in range(1, 7))
    rows = len(a)
    print(f"forward simulation, PUMA 560, {duration:g} s at {1 / dt:g} Hz, RK4 ({rows} rows), whole process:")
    print(f"  raums solve {t_ours:.2f} s, Pinocchio aba reference {t_pin:.2f} s   ratio {t_ours / t_pin:5.2f} (target <= 2.0)"
          f"   max |q difference| {diff:.1e} rad")
    return t_ours / t_pin


if __name__ == "__main__":
    bench_inverse_dynamics()
    bench_forward_process()
