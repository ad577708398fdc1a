"""One variant of a study: the scene with the varied paths set, validated, solved, reduced to figures.

:func:`evaluate` is a pure function of (scene document, variant values): the same numbers on any
machine, thread, process or Dask worker. Per joint j it keeps (:data:`FIGURES`, SI units)
``peak_tau`` max|τⱼ|, ``rms_tau`` sqrt(mean τⱼ²) over the samples, ``peak_qd`` max|q̇ⱼ|,
``peak_qdd`` max|q̈ⱼ|, ``peak_power`` max|τⱼ q̇ⱼ|, with τ the drive force of ``raums solve`` (the
scene's drives and loads included); then the least clearance (m, NaN when the scene has nothing
to collide with) and whether anything touched. With a catalog it also keeps what the variant
asks of each candidate drive (:func:`.catalog.pair_figures`, on τ without the scene's drive terms).

A worker parses the scene document once per job and sets each variant's values on that parsed
scene where that gives what parsing the variant's document gives (:mod:`.patch`); when no varied
path can move the collision geometry it also builds the scene's collision world once, and keeps
the latest sweeps of it: variants that share the motion too (a grid varying masses and one
duration) sweep the same configurations, and a sweep is a pure function of them. When the scene
passes validation and the variants are inverse dynamics, they are solved from its validated,
compiled parts (:mod:`.incremental`: only the varied places validated, only the changed links
compiled) — the same numbers as ``solve``, which runs wherever that does not apply.
"""
from __future__ import annotations

import threading
from collections import OrderedDict
from dataclasses import dataclass
from typing import Optional

import numpy as np

from ..dynamics import kernels
from ..dynamics.rigid import DynamicsError, method_code, model_arrays, no_drives
from ..io import scene_from_dict
from ..model.robot import compile_manipulator
from ..model.validation import SceneError, validate_scene
from ..problems import RunError, solve
from ..problems.contacts import collision_world
from ..model.loads import compile_loads
from .catalog import pair_figures
from .incremental import Plan, Run, Samples, plan_for
from .patch import can_patch, keeps_geometry, patched
from .spec import variant_document

FIGURES = ("peak_tau", "rms_tau", "peak_qd", "peak_qdd", "peak_power")
OVERFLOW = "the variant's figures overflow: its torques or speeds are too large to square as doubles"


@dataclass
class VariantResult:
    """Figures of one variant; ``figures`` (len(FIGURES), n) is NaN when ``status`` is not ok."""

    status: str
    figures: Optional[np.ndarray] = None
    min_distance: float = float("nan")
    contact: Optional[int] = None
    pairs: Optional[dict] = None  # catalog.pair_figures, when a catalog was given
    table: object = None  # the variant's ResultTable, when the job keeps tables

    @property
    def ok(self) -> bool:
        return self.status == "ok"


@dataclass(frozen=True)
class Job:
    """What every variant of a study shares (sent once to each worker)."""

    document: dict  # the scene file's JSON document
    scene_file: Optional[str]  # for messages and mesh files
    entries: tuple  # spec.Entry of each varied path
    problem: str
    method: str
    pairs: Optional[dict] = None  # catalog.Catalog.pair_arrays(), or None
    keep_tables: bool = False  # each VariantResult brings its ResultTable back


class _RememberedSweeps:
    """A collision world whose latest :data:`SIZE` sweeps are kept, by their configurations and
    options, and given again (the same :class:`~raums_gui.collision.SweepResult`, read only)."""

    SIZE = 32

    def __init__(self, world):
        self.world = world
        self.links_without_geometry = world.links_without_geometry
        self._kept = OrderedDict()

    def sweep(self, t, q, **options):
        t, q = np.ascontiguousarray(t, dtype=float), np.ascontiguousarray(q, dtype=float)
        key = (t.tobytes(), q.shape, q.tobytes(), tuple(sorted(options.items())))
        result = self._kept.get(key)
        if result is None:
            result = self._kept[key] = self.world.sweep(t, q, **options)
            if len(self._kept) > self.SIZE:
                self._kept.popitem(last=False)
        else:
            self._kept.move_to_end(key)
        return result


@dataclass
class _Base:
    """What a worker keeps of a job between its variants: the parsed scene when the variants can
    be set on it (else None), the scene's collision world when they keep its geometry (else None),
    and the :class:`~.incremental.Plan` of the variants when they can be solved from the scene's
    validated, compiled parts (else None)."""

    job: Job
    scene: object = None
    world: object = None
    plan: Optional[Plan] = None


_LOCAL = threading.local()  # each thread its own _Base (a collision world sweeps under a lock)


def _base(job: Job) -> _Base:
    base = getattr(_LOCAL, "base", None)
    if base is not None and base.job is job:
        return base
    base = _LOCAL.base = _Base(job)
    try:
        scene = scene_from_dict(job.document, job.scene_file, validate=False)
        valid = not any(f.severity == "error" for f in validate_scene(scene))
        model = compile_manipulator(scene.manipulator) if valid else None
        if valid and keeps_geometry(job.entries):
            base.world = _RememberedSweeps(collision_world(scene, model))
    except SceneError:  # every variant then parses its document and meets the error itself
        return base
    if can_patch(job.document, scene, job.entries):
        base.scene = scene
        base.plan = plan_for(job, scene, model) if valid else None
    return base


def _variant(job: Job, values):
    """(the variant's scene, unvalidated; the collision world to reuse or None)."""
    base = _base(job)
    if base.scene is not None:
        return patched(base.scene, job.entries, values), base.world
    return scene_from_dict(variant_document(job.document, job.entries, values), job.scene_file, validate=False), base.world


def _free_drive_torque(run: Run, method: str) -> np.ndarray:
    """(S, n) rigid-body force plus loads along the run's samples, without drive terms."""
    s = run.samples
    out = np.empty_like(s.q)
    kernels.batch_drive_torque(method_code(method), model_arrays(run.model), s.t, s.q, s.qd, s.qdd, run.gravity,
                               run.loads, no_drives(run.model.n), out)
    return out


def _table_run(scene, table) -> Run:
    """The :class:`~.incremental.Run` of a solved table (its samples as contiguous arrays)."""
    n = scene.manipulator.n
    t = np.ascontiguousarray(table.column("t"))
    q, qd, qdd, tau = (np.ascontiguousarray(table.block(k, n)) for k in ("q", "qd", "qdd", "tau"))
    names = table.column_names
    min_distance = float(np.nanmin(table.column("min_distance"))) if "min_distance" in names else float("nan")
    contact = int(np.any(table.column("contact") == 1)) if "contact" in names else 0
    model = compile_manipulator(scene.manipulator)
    return Run(Samples.of(t, q, qd, qdd), tau, model, np.asarray(scene.gravity, dtype=float),
               compile_loads(scene.loads, model), min_distance, contact)


def evaluate(job: Job, values) -> VariantResult:
    """Solve one variant; a variant that the scene validator refuses or whose run fails gets its
    one-line error as ``status``."""
    table = None
    base = _base(job)
    made = []

    def scene_of():  # the variant's scene, made once when needed
        if not made:
            made.append(_variant(job, values))
        return made[0][0]
    try:  # solve validates the scene (parsing it validates nothing, not to do it twice)
        run = base.plan.run(scene_of, values, base.world) if base.plan is not None else None
        if run is None:
            table = solve(scene_of(), job.problem, method=job.method, world=base.world)
            run = _table_run(scene_of(), table)
    except (SceneError, RunError, DynamicsError) as e:
        return VariantResult(status=(str(e).splitlines() or ["error"])[0])
    tau, s = run.tau, run.samples
    figures = np.array([np.abs(tau).max(axis=0), np.sqrt(np.mean(tau * tau, axis=0)), s.peak_qd, s.peak_qdd,
                        np.abs(tau * s.qd).max(axis=0)])
    if not np.all(np.isfinite(figures)):  # τ finite, but τ² or τ·q̇ beyond the largest double
        return VariantResult(status=OVERFLOW)
    pairs = None
    if job.pairs is not None:
        pairs = pair_figures(job.pairs, _free_drive_torque(run, job.method), s.qd, s.qdd)
    return VariantResult("ok", figures, run.min_distance, run.contact, pairs, table if job.keep_tables else None)


def evaluate_batch(job: Job, batch) -> list[VariantResult]:
    """:func:`evaluate` for each variant of ``batch`` (a list of value tuples), in order."""
    return [evaluate(job, values) for values in batch]
