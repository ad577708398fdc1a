"""Joint reactions: the full wrench transmitted through each joint.

For joint i (numbered from 1 in columns), the force F (N) and moment M (N·m) that link i−1 (the
base, for joint 1) exerts on link i, the moment taken about the joint-i origin. Given

- in the **joint frame** (body frame i: joint frame i after its motion, z along the joint axis):
  columns ``Fx1, Fy1, Fz1, Mx1, My1, Mz1``, …;
- in **world axes** (the same vectors, the moment still about the joint-i origin): columns
  ``Fx1_world, …, Mz1_world``.

Rigid-body reactions including gravity and the external loads; the drive's friction and rotor
inertia act inside the drive and are not part of them. So for a revolute joint Mz = τ − friction −
rotor (the torque the gear output puts into the link), for a prismatic joint Fz likewise; the other
components are what the bearing or guide carries. The reaction of joint 1 is the wrench the base
(foundation) must take up.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..dynamics.reactions import batch_reactions
from ..dynamics.rigid import model_arrays
from ..model.robot import REVOLUTE
from ..problems.results import Column
from ._common import chunks, resolve, samples


COMPONENTS = ("Fx", "Fy", "Fz", "Mx", "My", "Mz")


@dataclass(frozen=True)
class JointReactions:
    """Reactions along S samples of an n-joint arm, each array (S, n, 3).

    ``force_joint``/``moment_joint`` in the joint frames, ``force_world``/``moment_world`` in world
    axes; moments about the joint origins. ``t`` (S,) s; ``axial``: the joint-axis index of the
    drive component (5 = Mz for revolute, 2 = Fz for prismatic) per joint."""

    t: np.ndarray
    force_joint: np.ndarray
    moment_joint: np.ndarray
    force_world: np.ndarray
    moment_world: np.ndarray
    joint_type: np.ndarray

    @property
    def n(self) -> int:
        return self.force_joint.shape[1]

    def wrench_joint(self) -> np.ndarray:
        """(S, n, 6): Fx, Fy, Fz, Mx, My, Mz in the joint frames."""
        return np.concatenate([self.force_joint, self.moment_joint], axis=2)

    def wrench_world(self) -> np.ndarray:
        """(S, n, 6) in world axes."""
        return np.concatenate([self.force_world, self.moment_world], axis=2)

    def drive_component(self) -> np.ndarray:
        """(S, n): the component along the joint axis (Mz revolute, Fz prismatic)."""
        w = self.wrench_joint()
        idx = np.where(self.joint_type == REVOLUTE, 5, 2)
        return np.take_along_axis(w, idx[None, :, None], axis=2)[:, :, 0]

    def bearing_loads(self) -> dict:
        """Per sample and joint (S, n), what the bearing (revolute) or guide (prismatic) carries:
        ``axial_force`` |Fz|, ``radial_force`` √(Fx²+Fy²), ``bending_moment`` √(Mx²+My²), and
        for prismatic joints also ``torsion`` |Mz| (zero-filled for revolute joints), in N / N·m."""
        F, M = self.force_joint, self.moment_joint
        prism = (self.joint_type != REVOLUTE)[None, :]
        return {
            "axial_force": np.where(prism, 0.0, np.abs(F[:, :, 2])),
            "radial_force": np.hypot(F[:, :, 0], F[:, :, 1]),
            "bending_moment": np.hypot(M[:, :, 0], M[:, :, 1]),
            "torsion": np.where(prism, np.abs(M[:, :, 2]), 0.0),
            "force_magnitude": np.linalg.norm(F, axis=2),
            "moment_magnitude": np.linalg.norm(M, axis=2),
        }

    def peaks(self) -> list[dict]:
        """Per joint: the peak of each bearing load (:meth:`bearing_loads`) and its time."""
        b = self.bearing_loads()
        out = []
        for j in range(self.n):
            row = {"joint": j + 1}
            for k, v in b.items():
                if len(self.t):
                    i = int(np.argmax(v[:, j]))
                    row[k] = float(v[i, j])
                    row[f"t_{k}"] = float(self.t[i])
                else:
                    row[k] = row[f"t_{k}"] = float("nan")
            out.append(row)
        return out


def joint_reactions(source, t, q, qd, qdd, gravity=None, loads=None, should_cancel=None,
                    on_progress=None) -> JointReactions:
    """Joint reactions along samples. ``source``: Scene (gravity and loads default to the
    scene's), Manipulator or RobotModel; ``t`` (S,) s (the loads' time windows), ``q, qd, qdd``
    (S, n) SI; ``gravity`` world, m/s²; ``loads`` a list of Load or LoadArrays.
    ``should_cancel()`` is polled between chunks of samples and ``on_progress(fraction)`` told the
    share done (:func:`~raums_gui.analysis._common.chunks`)."""
    src = resolve(source, gravity, loads)
    model = src.model
    t, q, qd, qdd = samples(model, t, q, qd, qdd)
    S, n = q.shape
    out = [np.empty((S, n, 3)) for _ in range(4)]
    arrays = model_arrays(model)
    for a, b in chunks(S, should_cancel, on_progress=on_progress):
        batch_reactions(arrays, t[a:b], q[a:b], qd[a:b], qdd[a:b], src.gravity, src.loads, *(o[a:b] for o in out))
    return JointReactions(t=t, force_joint=out[0], moment_joint=out[1], force_world=out[2], moment_world=out[3],
                          joint_type=np.asarray(model.joint_type))


def joint_reactions_of(table, source, gravity=None, loads=None, should_cancel=None) -> JointReactions:
    """:func:`joint_reactions` along the rows of a ResultTable."""
    src = resolve(source, gravity, loads)
    n = src.model.n
    return joint_reactions(src, table.column("t"), table.block("q", n), table.block("qd", n), table.block("qdd", n),
                           should_cancel=should_cancel)


def reaction_column_names(n: int, world: bool = False) -> list[str]:
    sfx = "_world" if world else ""
    return [f"{c}{j + 1}{sfx}" for j in range(n) for c in COMPONENTS]


def add_reaction_columns(table, source, gravity=None, loads=None, world=True, should_cancel=None) -> JointReactions:
    """Add ``Fx1, Fy1, Fz1, Mx1, My1, Mz1, …`` (joint frames) and, with ``world``, ``Fx1_world …``
    to ``table`` (N, N·m). Returns the reactions."""
    r = joint_reactions_of(table, source, gravity=gravity, loads=loads, should_cancel=should_cancel)
    for frame, w in (("", r.wrench_joint()), ("_world", r.wrench_world())):
        if frame and not world:
            continue
        cols = [Column(f"{c}{j + 1}{frame}", "N" if c[0] == "F" else "N·m") for j in range(r.n) for c in COMPONENTS]
        table.set_columns(cols, w.reshape(len(r.t), -1))
    return r
