"""Throughput of studies: variants per second on this machine and on Dask, the per-variant overhead,
and a paper estimate for a large cluster. Prints figures; nothing here is a pass/fail test.

1. A 1,000-variant grid study of the PUMA 560 (2 s quintic at 10 ms: 201 samples; payload × upper
   arm mass × duration, 10 values each), run in-process (1 worker), on a local pool of threads and
   of processes (2 workers), against a loop in one process that calls Pinocchio's ``rnea`` per
   sample for the same variants (rigid body only: no validation, no drives, no contacts).
2. The per-variant overhead: the variant set on the parsed scene (against parsing its document),
   the solve (validation, model compile, kernel, energies, contact sweep of the shared world), of
   which the validation, the compile and the contacts alone.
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


def spec_doc(variants: int) -> dict:
    k = max(1, round(variants ** (1 / 3)))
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


def overhead(study, count=40) -> dict:
    """Mean seconds per variant of each part of a variant's evaluation (studies/engine.py): the
    variant set on the parsed scene, against parsing its document; the validation and the model
    compile (both inside the solve); the solve with the worker's shared collision world, and
    without contacts."""
    from raums_gui.io import scene_from_dict
    from raums_gui.model.robot import compile_manipulator
    from raums_gui.model.validation import validate_scene
    from raums_gui.problems import solve
    from raums_gui.studies import engine
    from raums_gui.studies.spec import variant_document

    job = study.job()
    parts = {"variant on the parsed scene": 0.0, "parse the variant's document": 0.0, "validate": 0.0,
             "compile the model": 0.0, "solve, shared world": 0.0, "solve without contacts": 0.0}
    engine._variant(job, study.spec.variants()[0])  # the worker's parsed scene and world, built once
    for values in study.spec.variants()[:count]:
        t, (scene, world) = timed(lambda: engine._variant(job, values))
        parts["variant on the parsed scene"] += t
        parts["parse the variant's document"] += timed(lambda: scene_from_dict(
            variant_document(study.document, study.spec.entries, values), study.scene_file, validate=False))[0]
        parts["validate"] += timed(lambda: validate_scene(scene))[0]
        parts["compile the model"] += timed(lambda: compile_manipulator(scene.manipulator))[0]
        parts["solve, shared world"] += timed(lambda: solve(scene, "inverse-dynamics", method="newton-euler",
                                                           world=world))[0]
        parts["solve without contacts"] += timed(
            lambda: solve(scene, "inverse-dynamics", method="newton-euler", check_contacts=False))[0]
    return {k: v / count for k, v in parts.items()}


def _noop(x):
    return x


def dask_runs(study, workers: int):
    """(study seconds, tasks, seconds a trivial task) on a LocalCluster of ``workers``
    single-thread processes."""
    from distributed import Client, LocalCluster

    from raums_gui.studies import run_study
    from raums_gui.studies.runners import batches

    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        run_study(study, scheduler=cluster.scheduler_address)  # workers load the kernels once
        t, _ = timed(lambda: run_study(study, scheduler=cluster.scheduler_address))
        with Client(cluster.scheduler_address) as client:
            client.gather(client.map(_noop, range(20)))
            t_noop, _ = timed(lambda: client.gather(client.map(_noop, range(500), pure=False)))
    return t, len(batches(study.spec.variants(), workers)), t_noop / 500 * workers


def bench_local(study) -> float:
    """Seconds a variant in-process (the local pools and the Pinocchio loop printed beside it)."""
    total = study.spec.total
    from raums_gui.studies import run_study

    local = {}
    for label, kw in (("in-process, 1 worker", dict(workers=1)), ("2 threads", dict(workers=2, pool="thread")),
                      ("2 processes (default)", dict(workers=2, pool="process"))):
        cpu0 = time.process_time()
        t, _ = timed(lambda: run_study(study, **kw))
        local[label] = t
        cpu = f"   CPU {time.process_time() - cpu0:6.2f} s" if kw["workers"] == 1 else ""
        print(f"  {label:24s} {t:7.2f} s   {total / t:7.1f} variants/s{cpu}")
    try:
        cpu0 = time.process_time()
        t_pin = pinocchio_loop(study)
        print(f"  Pinocchio rnea loop      {t_pin:7.2f} s   {total / t_pin:7.1f} variants/s   "
              f"CPU {time.process_time() - cpu0:6.2f} s (rigid body only)")
    except ImportError:
        print("  Pinocchio not installed (pip install pin): loop skipped")
    parts = overhead(study)
    print("per-variant parts (ms): " + ", ".join(f"{k} {v * 1e3:.2f}" for k, v in parts.items()))
    serial = local["in-process, 1 worker"] / total
    contacts = parts["solve, shared world"] - parts["solve without contacts"]
    print(f"  whole variant in-process {serial * 1e3:.2f} ms; contacts (remembered sweeps) {contacts * 1e3:.2f} ms of it")
    return serial


def bench_dask(study, serial=None) -> None:
    total = study.spec.total
    dask, overhead_task = {}, {}
    for w in (1, 2):
        t, tasks, overhead_task[w] = dask_runs(study, w)
        dask[w] = t
        print(f"  Dask LocalCluster {w} worker{'s' if w > 1 else ' '} {t:7.2f} s   {total / t:7.1f} variants/s   "
              f"{tasks} tasks; a trivial task costs {overhead_task[w] * 1e3:.2f} ms of a worker's time")
    print(f"  Dask speed-up 1 -> 2 workers: {dask[1] / dask[2]:.2f}")
    big, nodes, batch = 1_000_000, 100, 64
    per_variant = min(serial or np.inf, dask[1] / total)
    est = (big * per_variant + big / batch * overhead_task[2]) / nodes
    print(f"estimate: {big:,} variants on {nodes} workers ≈ {est / 60:.1f} min ({per_variant * 1e3:.1f} ms a variant, "
          f"{big // batch:,} tasks of {batch}, {overhead_task[2] * 1e3:.2f} ms overhead a task; perfect scaling assumed)")


def main(variants=1000, parts=("local", "dask")):
    from raums_gui.studies import parse_spec, prepare, run_study

    study = prepare(PUMA, parse_spec(spec_doc(variants)))
    print(f"PUMA 560 grid study, {study.spec.total} variants of {len(study.spec.entries)} paths, 201 samples each")
    run_study(prepare(PUMA, parse_spec(spec_doc(8))), workers=1)  # kernels loaded
    serial = bench_local(study) if "local" in parts else None
    if "dask" in parts:
        bench_dask(study, serial)


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 1000, tuple(sys.argv[2:]) or ("local", "dask"))
