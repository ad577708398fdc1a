"""A motion converted to another type by sampling it (no Qt).

:func:`~raums_gui.model.edits.converted_motion` knows only a motion's ends; here the motion's
q(t) (:class:`~raums_gui.problems.trajectories.Trajectory`) is sampled, so that a via-point or
table motion made from another motion follows it: the user starts editing from the motion they
had, and a table runs at as many samples as the motion did.
"""
from __future__ import annotations

import numpy as np

from ..model.components import Motion, Scene
from ..model.edits import AttrChange, converted_motion, default_motion
from .trajectories import Trajectory, sample_times

VIA_POINT_COUNT = 5  # the via points of a via-point motion made from a point-to-point motion
TABLE_INTERVALS = 100  # at most this many steps between the rows of a table made from a motion


def _rounded(values) -> list:
    """Values (s, rad or m) to 12 significant digits (0.30000000000000004 -> 0.3)."""
    return [float(f"{v:.12g}") for v in values]


def sampled_motion(m: Motion, kind: str, n: int) -> Motion:
    """``m`` as a motion of type ``kind``. A via-point motion made from a point-to-point motion
    gets :data:`VIA_POINT_COUNT` points of it, one made from a table the table's rows; a table
    made from another motion gets its q(t) at its step ``dt`` (at most :data:`TABLE_INTERVALS`
    steps, evenly spaced). Otherwise, and while ``m`` is not a complete motion, as
    :func:`~raums_gui.model.edits.converted_motion`."""
    new = converted_motion(m, kind, n)
    if kind == m.type or kind not in ("via-points", "table"):
        return new
    try:
        trajectory = Trajectory(m)
    except (TypeError, ValueError):  # missing or inconsistent keys: its ends will do
        return new
    t0, t1 = float(trajectory.times[0]), float(trajectory.t_end)
    if kind == "via-points":
        times = np.asarray(m.t, dtype=float) if m.type == "table" else np.linspace(t0, t1, VIA_POINT_COUNT)
    else:
        step = max(float(m.dt or 0.0), (t1 - t0) / TABLE_INTERVALS)
        times = sample_times(t0, t1, step)
    q = trajectory.evaluate(times)[0]
    if q.shape != (len(times), n) or not np.all(np.isfinite(q)):  # a missing start, a short goal
        return new
    times = _rounded(times)
    rows = [_rounded(row) for row in q]
    if kind == "via-points":
        new.points = list(zip(times, rows))
    else:
        new.t, new.q = times, rows
    return new


def motion_type_changes(scene: Scene, kind: str) -> list:
    """The changes that make the scene's motion (a new one if it has none) one of type ``kind``,
    by :func:`sampled_motion`."""
    n = scene.manipulator.n
    return [AttrChange(scene, "motion", sampled_motion(scene.motion or default_motion(n), kind, n))]


__all__ = ["sampled_motion", "motion_type_changes", "VIA_POINT_COUNT", "TABLE_INTERVALS"]
