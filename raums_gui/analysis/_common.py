"""Shared plumbing of the analysis functions: what a "source" is, samples of a table, quadrature."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

from ..model.components import Manipulator, Scene
from ..model.robot import REVOLUTE, RobotModel, as_model, compile_manipulator
from ..model.loads import LoadArrays, compile_loads
from ..problems.runner import Cancelled

DEFAULT_GRAVITY = (0.0, 0.0, -9.81)


@dataclass(frozen=True)
class Source:
    """A resolved analysis source: the compiled model, the manipulator (None when only a
    :class:`RobotModel` was given: no URDF limits then), gravity (world, m/s²) and loads."""

    model: RobotModel
    manipulator: Optional[Manipulator]
    gravity: np.ndarray
    loads: LoadArrays
    scene: Optional[Scene] = None


def resolve(source, gravity=None, loads=None) -> Source:
    """Accept a :class:`Scene`, a :class:`Manipulator` or a :class:`RobotModel`.

    From a scene, gravity and loads default to the scene's; otherwise to (0, 0, −9.81) and none.
    ``loads`` may be a list of :class:`~raums_gui.model.components.Load` or compiled
    :class:`LoadArrays`; pass ``loads=()`` to leave a scene's loads out. A :class:`Source`
    passes through (with gravity or loads replaced when given)."""
    if isinstance(source, Source):
        if gravity is None and loads is None:
            return source
        base = source.scene or source.manipulator or source.model
        g = source.gravity if gravity is None else gravity
        return resolve(base, g, source.loads if loads is None else loads)
    scene = source if isinstance(source, Scene) else None
    if scene is not None:
        manipulator = scene.manipulator
        model = compile_manipulator(manipulator)
        g = scene.gravity if gravity is None else gravity
        ld = scene.loads if loads is None else loads
    else:
        manipulator = source if isinstance(source, Manipulator) else None
        model = as_model(source)
        g = DEFAULT_GRAVITY if gravity is None else gravity
        ld = () if loads is None else loads
    arrays = ld if isinstance(ld, LoadArrays) else compile_loads(list(ld), model)
    g = np.ascontiguousarray(np.asarray(g, dtype=float).reshape(3))
    return Source(model=model, manipulator=manipulator, gravity=g, loads=arrays, scene=scene)


def samples(model: RobotModel, t, q, qd, qdd):
    """Contiguous float arrays (S,), (S, n) ×3; ``t`` may be None (zeros: loads always active
    unless they have a time window)."""
    q = np.ascontiguousarray(np.atleast_2d(np.asarray(q, dtype=float)))
    S = q.shape[0]
    qd = np.ascontiguousarray(np.broadcast_to(np.atleast_2d(np.asarray(qd, dtype=float)), q.shape))
    qdd = np.ascontiguousarray(np.broadcast_to(np.atleast_2d(np.asarray(qdd, dtype=float)), q.shape))
    if q.shape[1] != model.n:
        raise ValueError(f"q: expected {model.n} joints, got {q.shape[1]}")
    t = np.zeros(S) if t is None else np.ascontiguousarray(np.broadcast_to(np.asarray(t, dtype=float), (S,)))
    return t, q, qd, qdd


CHUNK = 2048  # samples a per-sample analysis computes between two polls of should_cancel


def chunks(count: int, should_cancel=None, size: int = CHUNK, on_progress=None):
    """Ranges ``(a, b)`` covering ``range(count)`` in order, ``size`` samples each; before each,
    ``should_cancel()`` (when given) is polled, and :class:`~raums_gui.problems.runner.Cancelled`
    (with no table) raised when it says so, and ``on_progress(fraction)`` (when given) is told the
    share of the samples done (0 before the first range, 1 after the last)."""
    for a in range(0, count, size):
        if should_cancel is not None and should_cancel():
            raise Cancelled(None)
        if on_progress is not None:
            on_progress(a / count)
        yield a, min(a + size, count)
    if on_progress is not None:
        on_progress(1.0)


def table_arrays(table, n: int):
    """(t, q, q̇, q̈, τ) of a ResultTable's filled rows."""
    return (table.column("t").copy(), table.block("q", n).copy(), table.block("qd", n).copy(),
            table.block("qdd", n).copy(), table.block("tau", n).copy())


def trapz(y, t) -> np.ndarray:
    """∫ y dt by the trapezoid rule along axis 0 (0 for fewer than two samples)."""
    y = np.asarray(y, dtype=float)
    t = np.asarray(t, dtype=float)
    if len(t) < 2:
        return np.zeros(y.shape[1:]) if y.ndim > 1 else 0.0
    dt = np.diff(t)
    mid = 0.5 * (y[1:] + y[:-1])
    return np.tensordot(dt, mid, axes=(0, 0))


def cumtrapz(y, t) -> np.ndarray:
    """Running ∫₀ᵗ y dt (trapezoid rule), same length as ``t``, starting at 0."""
    y = np.asarray(y, dtype=float)
    t = np.asarray(t, dtype=float)
    out = np.zeros_like(y)
    if len(t) >= 2:
        inc = 0.5 * (y[1:] + y[:-1]) * (np.diff(t).reshape((-1,) + (1,) * (y.ndim - 1)))
        out[1:] = np.cumsum(inc, axis=0)
    return out


def torque_unit(model: RobotModel, j: int) -> str:
    return "N·m" if model.joint_type[j] == REVOLUTE else "N"


def speed_unit(model: RobotModel, j: int) -> str:
    return "rad/s" if model.joint_type[j] == REVOLUTE else "m/s"
