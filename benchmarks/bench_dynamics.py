"""Speed of the dynamics engine against Pinocchio, measured in one process (and, for the whole
simulation command, in processes started the same way). Prints ratios; lower is better.

1. Inverse dynamics of the PUMA 560 over 10,000 samples, one batch call, against Pinocchio's
   ``rnea`` called in a Python loop over the same samples: newton-euler (target <= 1.0) and
   lagrange-euler (target <= 3.0).
2. Per call, one sample of the PUMA 560: ``inverse_dynamics`` given the manipulator (the
   README's way) and given a compiled model, ``mass_matrix``, ``forward_dynamics``, against
   Pinocchio's ``rnea``, ``crba`` and ``aba`` (target <= 3.0 each).
3. Batches of 2000 samples, n = 6 (PUMA 560) and random 12, 25, 50-joint arms: newton-euler
   against a Pinocchio ``rnea`` loop (target <= 0.5 at n = 6, <= 0.7 at n = 50), lagrange-euler
   (target <= 1.0 at n = 6).
4. A 20 s forward simulation at 1 kHz with RK4 of the PUMA 560: the whole
   ``raums solve ... --problem forward-dynamics`` process against a process doing the same with
   Pinocchio's ``aba`` and writing the same CSV (target <= 2.0).

Each of 1-3 is a function returning its rows as (name, ratio, target or None), for a script that
prints every benchmark in one run. Timing on a loaded machine: the functions compared run in
turn, round after round, and the least time of each is kept (:func:`interleaved_best`).

Run:  .venv/bin/python benchmarks/bench_dynamics.py [--no-process]   (needs ``pip install pin``;
``--no-process`` leaves out 4)
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
import timeit
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def interleaved_best(calls, number=1, repeat=40):
    """Per call, the least time (s) of each of ``calls`` (name -> function) over ``repeat`` rounds,
    each round timing every function in turn over ``number`` calls: on a loaded machine, the
    ratio of two least times taken side by side is the steadiest figure."""
    for fn in calls.values():
        fn()
    best = dict.fromkeys(calls, np.inf)
    for _ in range(repeat):
        for name, fn in calls.items():
            best[name] = min(best[name], timeit.timeit(fn, number=number) / number)
    return best


def random_arm(n, seed=0):
    """An n-joint standard-DH arm (a fifth of the joints prismatic), seeded, as a manipulator."""
    from raums_gui.model.components import DH, Inertia, Joint, Link, Manipulator

    rng = np.random.default_rng(seed)
    links = []
    for i in range(n):
        kind = "prismatic" if i % 5 == 4 else "revolute"
        dh = DH(a=float(rng.normal(scale=0.3)), alpha=float(rng.uniform(-np.pi, np.pi)),
                d=float(rng.normal(scale=0.3)), theta=float(rng.uniform(-np.pi, np.pi)))
        ixx, iyy, izz = rng.uniform(0.01, 0.05, 3)
        links.append(Link(name=f"link{i + 1}", joint=Joint(type=kind, dh=dh), mass=float(rng.uniform(0.5, 5.0)),
                          com=tuple(float(c) for c in rng.normal(scale=0.1, size=3)),
                          inertia=Inertia(ixx + iyy, iyy + izz, izz + ixx)))
    return Manipulator(name=f"random {n}", links=links)


def bench_per_call(repeat=100):
    """One sample of the PUMA 560 against Pinocchio: rows (name, ratio, target)."""
    import pinocchio as pin

    from raums_gui.dynamics import forward_dynamics, inverse_dynamics, mass_matrix
    from raums_gui.io import load_scene
    from raums_gui.io.pinocchio_bridge import to_pinocchio
    from raums_gui.model.robot import compile_manipulator

    manipulator = load_scene(ROOT / "scenes" / "puma560.json").manipulator
    model = compile_manipulator(manipulator)
    pm = to_pinocchio(model)
    data = pm.createData()
    g = np.array(pm.gravity.linear)
    rng = np.random.default_rng(1)
    q, qd, qdd = (rng.uniform(-np.pi, np.pi, model.n) for _ in range(3))
    tau = pin.rnea(pm, data, q, qd, qdd).copy()
    refs = {"rnea": lambda: pin.rnea(pm, data, q, qd, qdd), "crba": lambda: pin.crba(pm, data, q),
            "aba": lambda: pin.aba(pm, data, q, qd, tau)}
    ours = {
        "inverse_dynamics(manipulator) NE": ("rnea", lambda: inverse_dynamics(manipulator, q, qd, qdd, g, "newton-euler")),
        "inverse_dynamics(model) NE": ("rnea", lambda: inverse_dynamics(model, q, qd, qdd, g, "newton-euler")),
        "inverse_dynamics(model) LE": ("rnea", lambda: inverse_dynamics(model, q, qd, qdd, g)),
        "mass_matrix(model) NE": ("crba", lambda: mass_matrix(model, q, "newton-euler")),
        "mass_matrix(model) LE": ("crba", lambda: mass_matrix(model, q)),
        "forward_dynamics(model) NE": ("aba", lambda: forward_dynamics(model, q, qd, tau, g, "newton-euler")),
        "forward_dynamics(model) LE": ("aba", lambda: forward_dynamics(model, q, qd, tau, g)),
    }
    best = interleaved_best({**refs, **{name: fn for name, (_, fn) in ours.items()}}, number=300, repeat=repeat)
    print("one sample, PUMA 560 (least of interleaved runs; target ratio <= 3.0):")
    rows = []
    for name, (ref, _) in ours.items():
        t, t_ref = best[name], best[ref]
        print(f"  {name:34s} {t * 1e6:8.2f} us   Pinocchio {ref} {t_ref * 1e6:6.2f} us   ratio {t / t_ref:6.2f}")
        rows.append((f"one sample, {name} vs {ref}", t / t_ref, 3.0))
    return rows


def bench_batches(samples=2000, sizes=(6, 12, 25, 50), repeat=40):
    """Batches of ``samples`` against a Pinocchio rnea loop: rows (name, ratio, target or None)."""
    import pinocchio as pin

    from raums_gui.dynamics import inverse_dynamics
    from raums_gui.io import load_scene
    from raums_gui.io.pinocchio_bridge import to_pinocchio
    from raums_gui.model.robot import compile_manipulator

    targets = {("newton-euler", 6): 0.5, ("newton-euler", 50): 0.7, ("lagrange-euler", 6): 1.0}
    print(f"batches of {samples} samples against a Pinocchio rnea loop (least of {repeat} interleaved runs):")
    rows = []
    for n in sizes:
        arm = load_scene(ROOT / "scenes" / "puma560.json").manipulator if n == 6 else random_arm(n)
        model = compile_manipulator(arm)
        pm = to_pinocchio(model)
        data = pm.createData()
        g = np.array(pm.gravity.linear)
        rng = np.random.default_rng(n)
        q, qd, qdd = (rng.uniform(-np.pi, np.pi, (samples, n)) for _ in range(3))
        samples_in_rows = [(q[k], qd[k], qdd[k]) for k in range(samples)]
        methods = ("newton-euler", "lagrange-euler")
        calls = {"pin": lambda: [pin.rnea(pm, data, a, b, c) for a, b, c in samples_in_rows]}
        for method in methods:
            calls[method] = lambda method=method: inverse_dynamics(model, q, qd, qdd, g, method)
        best = interleaved_best(calls, repeat=repeat)
        for method in methods:
            target = targets.get((method, n))
            note = f" (target <= {target})" if target else ""
            ratio = best[method] / best["pin"]
            print(f"  n = {n:2d} {method:15s} {best[method] * 1e3:7.2f} ms   Pinocchio {best['pin'] * 1e3:7.2f} ms   "
                  f"ratio {ratio:5.2f}{note}")
            rows.append((f"{samples} samples, {method} batch vs an rnea loop, n = {n}", ratio, target))
    return rows


def best_of(fn, repeat=5):
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def bench_inverse_dynamics(samples=10_000):
    """The PUMA 560 over ``samples`` samples, one batch call: rows (name, ratio, target)."""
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
    rows = []
    for method, (t, ratio, err) in results.items():
        target = 1.0 if method == "newton-euler" else 3.0
        print(f"  {method:15s} {t * 1e3:7.1f} ms   ratio {ratio:5.2f} (target <= {target})   max rel. diff {err:.1e}")
        rows.append((f"inverse dynamics, PUMA 560, {samples} samples, {method} batch vs an rnea loop", ratio, target))
    return rows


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
    bench_per_call()
    bench_batches()
    if "--no-process" not in sys.argv:
        bench_forward_process()
