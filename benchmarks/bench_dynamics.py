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


def median_per_call(fn, number, repeat=7):
    """The median over ``repeat`` runs of the time (s) of one call of ``fn``, timed over ``number`` calls."""
    return float(np.median(timeit.repeat(fn, number=number, repeat=repeat))) / number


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


def bench_per_call(repeat=7):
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
    rows = [
        ("inverse_dynamics(manipulator) NE", lambda: inverse_dynamics(manipulator, q, qd, qdd, g, "newton-euler"),
         "rnea", lambda: pin.rnea(pm, data, q, qd, qdd)),
        ("inverse_dynamics(model) NE", lambda: inverse_dynamics(model, q, qd, qdd, g, "newton-euler"),
         "rnea", lambda: pin.rnea(pm, data, q, qd, qdd)),
        ("inverse_dynamics(model) LE", lambda: inverse_dynamics(model, q, qd, qdd, g),
         "rnea", lambda: pin.rnea(pm, data, q, qd, qdd)),
        ("mass_matrix(model) NE", lambda: mass_matrix(model, q, "newton-euler"), "crba", lambda: pin.crba(pm, data, q)),
        ("mass_matrix(model) LE", lambda: mass_matrix(model, q), "crba", lambda: pin.crba(pm, data, q)),
        ("forward_dynamics(model) NE", lambda: forward_dynamics(model, q, qd, tau, g, "newton-euler"),
         "aba", lambda: pin.aba(pm, data, q, qd, tau)),
        ("forward_dynamics(model) LE", lambda: forward_dynamics(model, q, qd, tau, g),
         "aba", lambda: pin.aba(pm, data, q, qd, tau)),
    ]
    print("one sample, PUMA 560 (median per call; target ratio <= 3.0):")
    for name, ours, ref_name, ref in rows:
        ours()
        t, t_ref = median_per_call(ours, 2000, repeat), median_per_call(ref, 2000, repeat)
        print(f"  {name:34s} {t * 1e6:8.2f} us   Pinocchio {ref_name} {t_ref * 1e6:6.2f} us   ratio {t / t_ref:6.2f}")


def bench_batches(samples=2000, sizes=(6, 12, 25, 50), repeat=7):
    import pinocchio as pin

    from raums_gui.dynamics import inverse_dynamics
    from raums_gui.io import load_scene
    from raums_gui.io.pinocchio_bridge import to_pinocchio
    from raums_gui.model.robot import compile_manipulator

    targets = {("newton-euler", 6): 0.5, ("newton-euler", 50): 0.7, ("lagrange-euler", 6): 1.0}
    print(f"batches of {samples} samples against a Pinocchio rnea loop (median of {repeat}):")
    for n in sizes:
        arm = load_scene(ROOT / "scenes" / "puma560.json").manipulator if n == 6 else random_arm(n)
        model = compile_manipulator(arm)
        pm = to_pinocchio(model)
        data = pm.createData()
        g = np.array(pm.gravity.linear)
        rng = np.random.default_rng(n)
        q, qd, qdd = (rng.uniform(-np.pi, np.pi, (samples, n)) for _ in range(3))
        rows = [(q[k], qd[k], qdd[k]) for k in range(samples)]
        t_pin = median_per_call(lambda: [pin.rnea(pm, data, a, b, c) for a, b, c in rows], 1, repeat)
        for method in ("newton-euler", "lagrange-euler"):
            call = lambda: inverse_dynamics(model, q, qd, qdd, g, method)  # noqa: E731
            call()
            t = median_per_call(call, 1, repeat)
            target = targets.get((method, n))
            note = f" (target <= {target})" if target else ""
            print(f"  n = {n:2d} {method:15s} {t * 1e3:7.2f} ms   Pinocchio {t_pin * 1e3:7.2f} ms   "
                  f"ratio {t / t_pin:5.2f}{note}")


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
    bench_per_call()
    bench_batches()
    if "--no-process" not in sys.argv:
        bench_forward_process()
