"""A whole study: expand the spec, run every variant (here or on a cluster), take the envelope,
choose drives from a catalog, and optionally repeat the choice with the chosen drives' masses.

:func:`prepare` checks everything a study needs before anything runs (bad spec, paths not in the
scene, bad catalog: :class:`~.spec.SpecError`); :func:`run_study` runs a prepared study and
returns a :class:`StudyResult`; :mod:`.output` writes its files.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from typing import Optional

import numpy as np

from ..io import scene_from_dict
from ..model.validation import SceneError
from .apply import drive_mass_document
from .catalog import Catalog, JointChoice, select, worst_case
from .engine import FIGURES, Job
from .runners import run_dask, run_local
from .spec import SpecError, StudySpec, check_paths, read_json

MAX_ROUNDS = 10  # re-selection with drive masses stops here if the choice keeps changing


@dataclass
class Study:
    """A checked study, ready to run."""

    spec: StudySpec
    document: dict  # the scene file's JSON document
    scene_file: Optional[str]
    scene: object  # the scene as loaded (validated)
    catalog: Optional[Catalog] = None

    def job(self, document=None, keep_tables=False) -> Job:
        return Job(document if document is not None else self.document, self.scene_file, self.spec.entries,
                   self.spec.problem, self.spec.method,
                   None if self.catalog is None else self.catalog.pair_arrays(), keep_tables)


@dataclass
class StudyResult:
    study: Study
    variants: list  # value tuples, in variant order
    results: list  # engine.VariantResult per variant
    wall_time_s: float
    ran_on: str
    selection: Optional[list] = None  # catalog.JointChoice per joint
    rounds: list = field(default_factory=list)  # with drive masses: the choice of every round
    converged: Optional[bool] = None

    @property
    def n(self) -> int:
        return self.study.scene.manipulator.n

    @property
    def ok_count(self) -> int:
        return sum(r.ok for r in self.results)

    def envelope(self) -> dict:
        """``"<figure>{j}": {"value", "variant"}``, the max over ok variants (the first variant
        reaching it), plus ``min_distance``, the least clearance; empty when no variant is ok."""
        ok = [k for k, r in enumerate(self.results) if r.ok]
        if not ok:
            return {}
        stack = np.array([self.results[k].figures for k in ok])  # (V, F, n)
        out = {}
        for j in range(self.n):
            for f, name in enumerate(FIGURES):
                col = stack[:, f, j]
                best = int(np.argmax(col))
                out[f"{name}{j + 1}"] = {"value": float(col[best]), "variant": ok[best]}
        dist = np.array([self.results[k].min_distance for k in ok])
        if not np.all(np.isnan(dist)):
            best = int(np.nanargmin(dist))
            out["min_distance"] = {"value": float(dist[best]), "variant": ok[best]}
        return out


def prepare(scene_file: str, spec: StudySpec, spec_file=None, catalog: Optional[Catalog] = None) -> Study:
    """Load the scene (SceneError when it is bad) and check the spec's paths against it."""
    document = read_json(scene_file, lambda place, problem: SceneError(place, problem, scene_file))
    return prepare_document(document, scene_file, spec, spec_file, catalog)


def prepare_document(document: dict, scene_file, spec: StudySpec, spec_file=None,
                     catalog: Optional[Catalog] = None) -> Study:
    """:func:`prepare` on a scene file's JSON document already in memory (``scene_file``, or None,
    names it in messages and resolves its mesh files)."""
    scene = scene_from_dict(document, scene_file)
    needs = "motion" if spec.problem == "inverse-dynamics" else "simulation"
    if getattr(scene, needs) is None:
        raise SpecError(spec_file, "problem", f"{spec.problem} needs the scene's {needs}, and {scene_file} has none")
    check_paths(spec, document, spec_file, scene_file)
    return Study(spec, document, scene_file, scene, catalog)


def _run(study: Study, variants, document, run, on_results):
    scheduler, workers, pool, on_progress, should_cancel, keep_tables = run
    job = study.job(document, keep_tables)
    if scheduler:
        return run_dask(job, variants, scheduler, on_progress, should_cancel, on_results)
    return run_local(job, variants, workers, pool, on_progress, should_cancel, on_results)


def _selection(study: Study, results) -> Optional[list]:
    """The choice per joint (None without a catalog)."""
    if study.catalog is None:
        return None
    n = study.scene.manipulator.n
    ok = [r.pairs for r in results if r.ok]
    if not ok:
        return [JointChoice(j + 1, reason="no variant ran ok: nothing to size the drives on") for j in range(n)]
    return select(study.catalog, worst_case(ok), n)


def run_study(study: Study, scheduler: Optional[str] = None, workers: Optional[int] = None, pool="process",
              drive_masses=False, on_progress=None, should_cancel=None, on_results=None,
              keep_tables=False) -> StudyResult:
    """Run every variant; with a catalog choose the drives. ``drive_masses``: add each chosen
    drive's mass to the link that carries it and run again until the choice no longer changes
    (at most MAX_ROUNDS rounds); the result is then the last round's.

    ``on_results(round, start, results)`` (optional) gets every batch as it finishes (round 0, 1, …
    of the drive-mass re-selection; ``results[i]`` is variant ``start + i``); with ``keep_tables``
    each of those results holds its ResultTable in ``table`` (dropped once ``on_results`` returns:
    the StudyResult keeps none)."""
    variants = study.spec.variants()
    start = time.perf_counter()
    run = (scheduler, workers, pool, on_progress, should_cancel, keep_tables and on_results is not None)
    results = _run(study, variants, None, run, _round_results(on_results, 0))
    selection = _selection(study, results)
    out = StudyResult(study, variants, results, 0.0, scheduler or "local", selection)
    if drive_masses and selection is not None and any(c.chosen for c in selection):
        out.rounds = [selection]
        out.converged = False
        while len(out.rounds) < MAX_ROUNDS:
            document = drive_mass_document(study.document, study.scene, selection)
            results = _run(study, variants, document, run, _round_results(on_results, len(out.rounds)))
            new = _selection(study, results)
            out = replace(out, results=results, selection=new, rounds=out.rounds + [new])
            if _names(new) == _names(selection):
                out.converged = True
                break
            selection = new
    out.wall_time_s = time.perf_counter() - start
    return out


def _round_results(on_results, round_: int):
    """The runners' ``on_results(start, results)`` of one round: hands the batch on, then drops
    its tables."""
    if on_results is None:
        return None

    def hand_on(start: int, results: list) -> None:
        on_results(round_, start, results)
        for r in results:
            r.table = None

    return hand_on


def _names(selection) -> list:
    return [(c.motor, c.gear) for c in selection]
