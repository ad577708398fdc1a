"""A variant of a valid scene solved from what the worker already holds of that scene.

Most of what ``solve`` does for a variant repeats for every variant: the whole validation, the
model compile, the motion's samples. Where the variants differ from a scene that passes
validation only at their varied paths, an inverse-dynamics variant needs much less, and gets the
same numbers to the last digit (:class:`Plan`, made once per worker and job):

- **validation**: only the checks that read the varied paths (``validate_scene(scene, paths)``):
  every other part of the variant is the base scene's, which passes — so the first error is the
  one the whole validation gives;
- **model**: the base scene's model when no path is in the manipulator; when every manipulator
  path is a link's mass, centre of mass, inertia, drive or joint limits, those links compiled
  again on the base model (:func:`~raums_gui.model.robot.recompile_links`); else the whole
  compile. The model is a pure function of the values of the paths inside the manipulator, and
  is kept by their bits (the latest :data:`MODELS_KEPT`): the variants of a grid whose fastest
  entries lie outside the manipulator share it; a variant with other values never gets it;
- **the motion's samples** t, q, q̇, q̈ and their peaks: a pure function of the motion, kept
  likewise by the bits of the motion's varied values (the base motion when none varies);
- **the kernel**: the drive forces in one call, and the contact sweep as ``solve`` does it.

``solve`` also computes the energies, only to refuse a table with a value that is not finite.
They are finite whenever t, q, q̇, q̈, τ are and |q| ≤ :data:`Q_BOUND`, |q̇| ≤ :data:`QD_BOUND`:
every validated number is within ±1e12 (lengths ±1e6), so a body's speed is at most
n·|q̇|·(n + 2)·1e7 and its kinetic energy, the rotors' G²·Jm·q̇² included, stays below 1e240
(potential energy below 1e35). A variant outside those bounds, or with a value that is not
finite, returns None: the caller runs ``solve``, which names the failure the way it always does.
"""
from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass
from typing import Optional

import numpy as np

from ..dynamics import kernels
from ..dynamics.rigid import drive_arrays, method_code, model_arrays
from ..model.loads import compile_loads
from ..model.robot import RobotModel, compile_manipulator, recompile_links
from ..model.validation import check_places, on_place, raise_on_errors, validate_scene
from ..problems.contacts import CLEARANCE_CAP, collision_world
from ..problems.trajectories import Trajectory

Q_BOUND = 1e7  # rad or m: the joint values for which the energies are known finite
QD_BOUND = 1e100  # rad/s or m/s: ... and the joint speeds
MODELS_KEPT = 256  # models a worker keeps (a few kB each)
SAMPLES_BYTES = 32 << 20  # the motions' samples a worker keeps, in bytes (at least the latest motion)
_LINK_PARTS = ("mass", "com", "inertia", "drive")  # what recompile_links compiles again


def place(tokens: tuple) -> str:
    """A path's tokens as findings name the place: ``("motion", "goal", 1)`` → ``motion.goal[1]``."""
    out = ""
    for tok in tokens:
        out += f"[{tok}]" if isinstance(tok, int) else (f".{tok}" if out else tok)
    return out


def _changed_links(entries) -> Optional[tuple]:
    """The links to compile again for these entries (``()``: none), or None when a path can change
    more than :func:`recompile_links` compiles (joint frames, base, tool)."""
    links = set()
    for e in entries:
        t = e.tokens
        if t[0] != "manipulator":
            continue
        if not (len(t) > 3 and t[1] == "links" and (t[3] in _LINK_PARTS or t[3:5] == ("joint", "limits"))):
            return None
        links.add(t[2])
    return tuple(sorted(links))


def _bits(values, entries) -> bytes:
    """The exact bits of the values of ``entries`` (0.0 and -0.0 apart): a cache key."""
    return np.array([values[k] for k in entries], dtype=float).tobytes()


@dataclass(frozen=True)
class Samples:
    """A motion's samples, and what the figures need of them alone."""

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    peak_qd: np.ndarray  # max |q̇| per joint
    peak_qdd: np.ndarray  # max |q̈| per joint
    bounded: bool  # all finite, |q| <= Q_BOUND, |q̇| <= QD_BOUND

    @classmethod
    def of(cls, t, q, qd, qdd) -> "Samples":
        bounded = bool(np.isfinite(t).all() and np.isfinite(q).all() and np.isfinite(qd).all()
                       and np.isfinite(qdd).all() and np.abs(q).max(initial=0.0) <= Q_BOUND
                       and np.abs(qd).max(initial=0.0) <= QD_BOUND)
        return cls(t, q, qd, qdd, np.abs(qd).max(axis=0), np.abs(qdd).max(axis=0), bounded)

    @property
    def nbytes(self) -> int:
        return self.t.nbytes + 3 * self.q.nbytes


@dataclass
class Run:
    """What a variant's figures are made of: the samples, the drive forces, the model, contacts."""

    samples: Samples
    tau: np.ndarray
    model: RobotModel
    gravity: np.ndarray
    loads: object  # the model's LoadArrays
    min_distance: float = float("nan")
    contact: int = 0


class _Kept:
    """The latest values of a pure function, by key: at most ``count`` of them and ``nbytes``
    bytes (``size(value)``; the latest value is always kept)."""

    def __init__(self, count: int, nbytes: float = float("inf"), size=lambda value: 0):
        self.count, self.nbytes, self.size = count, nbytes, size
        self._kept = OrderedDict()
        self._held = 0

    def __contains__(self, key) -> bool:
        return key in self._kept

    def get(self, key, make):
        value = self._kept.get(key, _MISSING)
        if value is _MISSING:
            value = self._kept[key] = make()
            self._held += self.size(value)
            while len(self._kept) > 1 and (len(self._kept) > self.count or self._held > self.nbytes):
                self._held -= self.size(self._kept.popitem(last=False)[1])
        else:
            self._kept.move_to_end(key)
        return value


_MISSING = object()


@dataclass(frozen=True)
class _Compiled:
    """A variant's model and the arrays the kernels read of it."""

    model: RobotModel
    arrays: object  # kernels.ModelArrays
    drives: object  # kernels.DriveArrays

    @classmethod
    def of(cls, model: RobotModel) -> "_Compiled":
        return cls(model, model_arrays(model), drive_arrays(model))


class Plan:
    """How a worker solves the variants of one job from its base scene (see the module docstring).

    Each part of a variant is a pure function of the values of the entries inside one part of
    the scene, and is kept by their bits: the validation of each check's place (its first
    error), the model (the manipulator), the motion's samples (the motion), gravity, the loads
    (the loads and the manipulator)."""

    def __init__(self, job, scene, model: RobotModel, groups: list):
        self.method = job.method
        self.code = method_code(job.method)
        self.source_path = scene.source_path
        entries = job.entries

        def inside(*tops):
            return tuple(k for k, e in enumerate(entries) if e.tokens[0] in tops)

        self.groups = groups  # (the place of a check, its paths, the indices of their entries), in check order
        self.model_entries = inside("manipulator")
        self.motion_entries = inside("motion")
        self.gravity_entries = inside("gravity")
        self.load_entries = inside("loads", "manipulator")
        self.links = _changed_links(entries)
        self.base = _Compiled.of(model)
        self.has_geometry = bool(scene.environment) or any(link.shapes for link in scene.manipulator.links)
        self._errors = _Kept(MODELS_KEPT * max(len(groups), 1))
        self._models = _Kept(MODELS_KEPT)
        self._samples = _Kept(MODELS_KEPT, SAMPLES_BYTES, lambda s: s.nbytes)
        self._gravity = _Kept(MODELS_KEPT)
        self._loads = _Kept(MODELS_KEPT)

    def _first_errors(self, scene, groups) -> dict:
        """The first error (or None) of each of ``groups`` (indices), from one validation of their paths."""
        paths = [p for k in groups for p in self.groups[k][1]]
        errors = [f for f in validate_scene(scene, paths) if f.severity == "error"]
        if any(not any(on_place(f.place, self.groups[k][0]) for k in groups) for f in errors):
            raise_on_errors(errors, self.source_path)  # an error outside its check's place: not kept
        return {k: next((f for f in errors if on_place(f.place, self.groups[k][0])), None) for k in groups}

    def _validate(self, scene_of, values) -> None:
        """Raise the first error of the variant's validation (as ``solve`` raises it), if any."""
        keys = [(k, _bits(values, entries)) for k, (_, _, entries) in enumerate(self.groups)]
        missing = [k for k, key in enumerate(keys) if key not in self._errors]
        firsts = self._first_errors(scene_of(), missing) if missing else {}
        for k, key in enumerate(keys):
            error = self._errors.get(key, lambda: firsts[k] if k in firsts else self._first_errors(scene_of(), [k])[k])
            if error is not None:
                raise_on_errors([error], self.source_path)

    def _compiled(self, scene_of, values) -> _Compiled:
        if not self.model_entries:
            return self.base

        def make():
            manipulator = scene_of().manipulator
            if self.links is None:
                return _Compiled.of(compile_manipulator(manipulator))
            return _Compiled.of(recompile_links(self.base.model, manipulator, self.links))
        return self._models.get(_bits(values, self.model_entries), make)

    def _motion_samples(self, scene_of, values) -> Samples:
        def make():
            traj = Trajectory(scene_of().motion)
            t = traj.times
            return Samples.of(t, *traj.evaluate(t))
        return self._samples.get(_bits(values, self.motion_entries), make)

    def run(self, scene_of, values, world=None) -> Optional[Run]:
        """The variant (``scene_of()``: the base scene with ``values`` set, made when needed)
        solved, or None where ``solve`` must say what went wrong; a validation error is raised
        (SceneError) as ``solve`` raises it. ``world``: the base scene's collision world, when
        the variants keep its geometry."""
        self._validate(scene_of, values)
        compiled = self._compiled(scene_of, values)
        model = compiled.model
        samples = self._motion_samples(scene_of, values)
        if not samples.bounded:
            return None
        g = self._gravity.get(_bits(values, self.gravity_entries), lambda: np.asarray(scene_of().gravity, dtype=float))
        loads = self._loads.get(_bits(values, self.load_entries), lambda: compile_loads(scene_of().loads, model))
        t, q = samples.t, samples.q
        tau = np.empty_like(q)
        kernels.batch_drive_torque(self.code, compiled.arrays, t, q, samples.qd, samples.qdd, g, loads,
                                   compiled.drives, tau)
        if not np.isfinite(tau).all():
            return None
        run = Run(samples, tau, model, g, loads)
        if self.has_geometry:
            world = collision_world(scene_of(), model) if world is None else world
            swept = world.sweep(t, q, distance_cap=CLEARANCE_CAP, min_only=True)
            run.min_distance = float(np.nanmin(swept.min_distance))
            run.contact = int(np.any(swept.contact))
        return run


def plan_for(job, scene, model: RobotModel) -> Optional[Plan]:
    """The plan for ``job``'s variants of ``scene`` — parsed from the job's document, validated
    without error, its values settable directly (:func:`.patch.can_patch`), ``model`` its
    compiled manipulator — or None where every variant goes through ``solve`` (forward dynamics,
    kept tables, a path that no check of the validator reads)."""
    if job.problem != "inverse-dynamics" or job.keep_tables or scene.motion is None:
        return None
    paths = [place(e.tokens) for e in job.entries]
    places = check_places(scene, paths)
    if places is None:
        return None
    groups = []
    for where in places:
        inside = [k for k, p in enumerate(paths) if on_place(p, where)]
        groups.append((where, tuple(paths[k] for k in inside), tuple(inside)))
    return Plan(job, scene, model, groups)
