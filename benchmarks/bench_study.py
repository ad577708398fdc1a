"""Throughput of studies: variants per second on this machine and on Dask, the per-variant overhead,
and a paper estimate for a large cluster. Prints figures; nothing here is a pass/fail test.

1. A 1,000-variant grid study of the PUMA 560 (2 s quintic at 10 ms: 201 samples; payload × upper
   arm mass × duration, 10 values each), run in-process (1 worker), on a local pool of threads and
   of processes (2 workers), against a loop in one process that calls Pinocchio's ``rnea`` per
   sample for the same variants (rigid body only: no validation, no drives, no contacts). The
   in-process study and the loop run in turn, three times, and the least CPU time of each counts
   (the machine is shared: CPU time is what load disturbs least). The same with a random study of
   the same three paths (no two variants share a model or a motion, so nothing kept is reused).
2. The per-variant overhead of the incremental path (studies/incremental.py) as the grid meets it
   (what is kept by value reused): the variant set on the parsed scene, the validation of the
   varied places, the model, the motion's samples, the kernel, the contact sweep, the figures —
   and what each part costs when nothing is kept, and the whole-scene path (``solve``) before it.
3. The same study on a Dask LocalCluster of 1 and 2 single-thread worker processes: speed-up and
   per-task overhead; then the estimate for 1,000,000 variants on 100 workers.

Run:  .venv/bin/python benchmarks/bench_study.py [VARIANTS] [local] [dask]   (``pip install pin`` for 1.)
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
PUMA = str(ROOT / "scenes" / "puma560.json")


def spec_doc(variants: int, mode="grid") -> dict:
    k = max(1, round(variants ** (1 / 3)))
    if mode == "random":
        return {"format": "raums-study", "version": 1, "problem": "inverse-dynamics", "mode": "random",
                "samples": variants, "seed": 1,
                "vary": [{"path": "manipulator.links[5].mass", "uniform": [0.0, 2.5]},
                         {"path": "manipulator.links[2].mass", "uniform": [4.0, 5.6]},
                         {"path": "motion.duration", "uniform": [1.5, 2.5]}]}
    return {"format": "raums-study", "version": 1, "problem": "inverse-dynamics", "mode": "grid",
            "vary": [{"path": "manipulator.links[5].mass", "range": [0.0, 2.5, k]},
                     {"path": "manipulator.links[2].mass", "range": [4.0, 5.6, k]},
                     {"path": "motion.duration", "range": [1.5, 2.5, k]}]}


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def pinocchio_loop(study) -> float:
    """Seconds for the rnea loop over the study's variants (figures kept as the study keeps them)."""
    import pinocchio as pin

    from raums_gui.io.pinocchio_bridge import to_pinocchio
    from raums_gui.model.robot import compile_manipulator
    from raums_gui.problems.trajectories import Trajectory

    scene = study.scene
    model = compile_manipulator(scene.manipulator)
    pm = to_pinocchio(model)
    pm.gravity.linear = np.asarray(scene.gravity, dtype=float)
    data = pm.createData()
    motion = scene.motion
    t0 = time.perf_counter()
    for payload, upper, duration in study.spec.variants():
        for joint, m in ((6, payload), (3, upper)):
            old = pm.inertias[joint]
            pm.inertias[joint] = pin.Inertia(m, old.lever, old.inertia)
        motion.duration = duration
        traj = Trajectory(motion)
        q, qd, qdd = traj.evaluate(traj.times)
        tau = np.array([pin.rnea(pm, data, a, b, c) for a, b, c in zip(q, qd, qdd)])
        np.abs(tau).max(axis=0), np.sqrt(np.mean(tau * tau, axis=0)), np.abs(tau * qd).max(axis=0)
    return time.perf_counter() - t0


def cpu(fn, items) -> float:
    """Mean CPU seconds of ``fn(item)`` over ``items``."""
    c = time.process_time()
    for item in items:
        fn(item)
    return (time.process_time() - c) / len(items)


def overhead(study) -> dict:
    """Mean CPU seconds a variant of each part (see the module docstring), over the study's variants."""
    from raums_gui.dynamics import kernels
    from raums_gui.model.robot import compile_manipulator, recompile_links
    from raums_gui.model.validation import validate_scene
    from raums_gui.problems import solve
    from raums_gui.problems.contacts import CLEARANCE_CAP
    from raums_gui.problems.trajectories import Trajectory
    from raums_gui.studies import engine
    from raums_gui.studies.incremental import plan_for

    job = study.job()
    variants = study.spec.variants()
    base = engine._base(job)
    scenes = [engine._variant(job, v)[0] for v in variants]
    pairs = list(zip(scenes, variants))
    plan = plan_for(job, base.scene, base.plan.base.model)  # a fresh plan: the grid's own reuse
    parts = {}
    parts["variant set on the parsed scene"] = cpu(lambda v: engine._variant(job, v), variants)
    parts["validation of the varied places"] = cpu(lambda sv: plan._validate(lambda: sv[0], sv[1]), pairs)
    parts["model (links compiled again)"] = cpu(lambda sv: plan._compiled(lambda: sv[0], sv[1]), pairs)
    parts["motion samples"] = cpu(lambda sv: plan._motion_samples(lambda: sv[0], sv[1]), pairs)
    runs = [plan.run(lambda: s, v, base.world) for s, v in pairs]
    g, loads = runs[0].gravity, runs[0].loads
    compiled = [plan._compiled(lambda: s, v) for s, v in pairs]
    parts["kernel (drive forces)"] = cpu(lambda k: kernels.batch_drive_torque(
        plan.code, compiled[k].arrays, runs[k].samples.t, runs[k].samples.q, runs[k].samples.qd,
        runs[k].samples.qdd, g, loads, compiled[k].drives, np.empty_like(runs[k].tau)), range(len(runs)))
    parts["contact sweep (kept sweeps)"] = cpu(lambda r: base.world.sweep(r.samples.t, r.samples.q,
                                                                          distance_cap=CLEARANCE_CAP, min_only=True), runs)
    parts["whole variant (engine.evaluate)"] = cpu(lambda v: engine.evaluate(job, v), variants)
    few = pairs[:100]
    links = plan.links
    nothing_kept = {
        "validation of the varied places": cpu(lambda sv: validate_scene(sv[0], [p for _, ps, _ in plan.groups for p in ps]), few),
        "model (links compiled again)": cpu(lambda sv: recompile_links(plan.base.model, sv[0].manipulator, links), few),
        "motion samples": cpu(lambda sv: (lambda tr: tr.evaluate(tr.times))(Trajectory(sv[0].motion)), few),
        "contact sweep (kept sweeps)": cpu(lambda r: base.world.world.sweep(r.samples.t, r.samples.q,
                                                                            distance_cap=CLEARANCE_CAP, min_only=True),
                                           runs[:100]),
    }
    before = {
        "whole validation": cpu(lambda sv: validate_scene(sv[0]), few),
        "whole compile": cpu(lambda sv: compile_manipulator(sv[0].manipulator), few),
        "solve (validation, compile, kernels, energies, contacts)": cpu(
            lambda sv: solve(sv[0], "inverse-dynamics", method="newton-euler", world=base.world), few),
    }
    return parts, nothing_kept, before


def _noop(x):
    return x


def dask_runs(study, workers: int):
    """(study seconds, tasks, seconds a trivial task, the workers' CPU seconds in the study) on a
    LocalCluster of ``workers`` single-thread processes."""
    from distributed import Client, LocalCluster

    from raums_gui.studies import run_study
    from raums_gui.studies.runners import batches

    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster:
        run_study(study, scheduler=cluster.scheduler_address)  # workers load the kernels once
        with Client(cluster.scheduler_address) as client:
            cpu0 = client.run(time.process_time)
            t, _ = timed(lambda: run_study(study, scheduler=cluster.scheduler_address))
            cpu1 = client.run(time.process_time)
            client.gather(client.map(_noop, range(20)))
            t_noop, _ = timed(lambda: client.gather(client.map(_noop, range(500), pure=False)))
    return t, len(batches(study.spec.variants(), workers)), t_noop / 500 * workers, sum(cpu1[a] - cpu0[a] for a in cpu1)


def _in_turn(study, rounds=3):
    """(least CPU s of the in-process study, of the Pinocchio loop or None), run in turn."""
    from raums_gui.studies import run_study

    best_study = best_pin = np.inf
    for _ in range(rounds):
        c = time.process_time()
        run_study(study, workers=1)
        best_study = min(best_study, time.process_time() - c)
        try:
            c = time.process_time()
            pinocchio_loop(study)
            best_pin = min(best_pin, time.process_time() - c)
        except ImportError:
            best_pin = None
    return best_study, best_pin


def bench_local(study, random_study) -> float:
    """Seconds a variant in-process (the local pools and the Pinocchio loop printed beside it)."""
    total = study.spec.total
    from raums_gui.studies import run_study

    for label, kw in (("in-process, 1 worker", dict(workers=1)), ("2 threads", dict(workers=2, pool="thread")),
                      ("2 processes", dict(workers=2, pool="process")), ("default (all cores: measures)", {})):
        t, _ = timed(lambda: run_study(study, **kw))
        print(f"  {label:30s} {t:7.2f} s wall  {total / t:7.1f} variants/s")
    c_grid = None
    for label, s in (("grid", study), ("random", random_study)):
        c_study, c_pin = _in_turn(s)
        c_grid = c_study if c_grid is None else c_grid
        line = f"  {label:6s} in-process {c_study:6.3f} s CPU  {total / c_study:7.1f} variants/CPU-s"
        if c_pin is None:
            print(line + "   (Pinocchio not installed: pip install pin)")
        else:
            print(line + f"   Pinocchio rnea loop {c_pin:6.3f} s CPU  {total / c_pin:7.1f} variants/CPU-s   "
                         f"study / loop speed {c_pin / c_study:.2f}x (loop: rigid body only)")
    parts, nothing_kept, before = overhead(study)
    print("per-variant parts, grid (ms of CPU):")
    for k, v in parts.items():
        cold = f"   (nothing kept: {nothing_kept[k] * 1e3:.3f})" if k in nothing_kept else ""
        print(f"    {k:34s} {v * 1e3:7.3f}{cold}")
    print("  the whole-scene path it replaces: " + ", ".join(f"{k} {v * 1e3:.3f}" for k, v in before.items()))
    return c_grid / total


def bench_dask(study, serial=None) -> None:
    """Wall time on 1 and 2 workers, and the workers' CPU time against the in-process CPU time
    (``serial``, s a variant): on a loaded machine the CPU time shows the overhead that wall time hides."""
    total = study.spec.total
    dask, trivial, tasks, cpu_s = {}, {}, {}, {}
    for w in (1, 2):
        dask[w], tasks[w], trivial[w], cpu_s[w] = dask_runs(study, w)
        print(f"  Dask LocalCluster {w} worker{'s' if w > 1 else ' '} {dask[w]:7.2f} s wall  {total / dask[w]:7.1f} variants/s"
              f"   workers' CPU {cpu_s[w]:6.2f} s; {tasks[w]} tasks; a trivial task {trivial[w] * 1e3:.1f} ms wall")
    print(f"  Dask speed-up 1 -> 2 workers (wall): {dask[1] / dask[2]:.2f}")
    per_variant = serial if serial is not None else cpu_s[1] / total
    per_task = {w: max(0.0, (cpu_s[w] - total * per_variant) / tasks[w]) for w in (1, 2)}
    print(f"  per-task overhead in the workers' CPU time (against {per_variant * 1e3:.2f} ms a variant in-process): "
          f"1 worker {per_task[1] * 1e3:.1f} ms, 2 workers {per_task[2] * 1e3:.1f} ms a task")
    big, nodes, batch = 1_000_000, 100, 64
    overhead = max(per_task[2], trivial[2])
    est = (big * per_variant + big / batch * overhead) / nodes
    print(f"estimate: {big:,} variants on {nodes} workers ≈ {est:.0f} s of computing ({per_variant * 1e3:.2f} ms a "
          f"variant, {big // batch:,} tasks of {batch}, {overhead * 1e3:.1f} ms overhead a task; perfect scaling, "
          "one free core a worker)")


def main(variants=1000, parts=("local", "dask")):
    from raums_gui.studies import parse_spec, prepare, run_study

    study = prepare(PUMA, parse_spec(spec_doc(variants)))
    print(f"PUMA 560 grid study, {study.spec.total} variants of {len(study.spec.entries)} paths, 201 samples each")
    run_study(prepare(PUMA, parse_spec(spec_doc(8))), workers=1)  # kernels loaded
    serial = bench_local(study, prepare(PUMA, parse_spec(spec_doc(study.spec.total, "random")))) if "local" in parts else None
    if "dask" in parts:
        if serial is None:  # the in-process CPU time a variant, to compare the workers' with
            c = time.process_time()
            run_study(study, workers=1)
            serial = (time.process_time() - c) / study.spec.total
        bench_dask(study, serial)


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 1000, tuple(sys.argv[2:]) or ("local", "dask"))
