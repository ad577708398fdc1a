"""The named arrays every dynamics kernel reads: the model, the drives and the scratch.

Named tuples of arrays, built once in Python (:func:`raums_gui.dynamics.rigid.model_arrays`,
:func:`~raums_gui.dynamics.rigid.drive_arrays`) or by :func:`make_work` inside a kernel; numba
compiles attribute access on them to plain loads. Frames as in :mod:`raums_gui.model.robot`.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

METHOD_LE = 0
METHOD_NE = 1

JIT = dict(cache=True, nogil=True)


class ModelArrays(NamedTuple):
    """Kinematic and inertial arrays of a :class:`~raums_gui.model.robot.RobotModel` (body frames)."""

    joint_type: np.ndarray  # (n,) int64 REVOLUTE or PRISMATIC
    parent_T_joint: np.ndarray  # (n, 4, 4)
    pseudo_inertia: np.ndarray  # (n, 4, 4) J about the body origin (kg·m², kg·m, kg)
    mass: np.ndarray  # (n,) kg
    com: np.ndarray  # (n, 3) m
    inertia: np.ndarray  # (n, 3, 3) about the centre of mass, body axes, kg·m²


class DriveArrays(NamedTuple):
    """Joint-side drive terms (see :func:`raums_gui.dynamics.kernels.loads.drive_tau`)."""

    reflected_inertia: np.ndarray  # (n,) G²·Jm, kg·m² or kg
    viscous: np.ndarray  # (n,) N·m·s/rad or N·s/m
    coulomb_pos: np.ndarray  # (n,) >= 0, the Coulomb friction while q̇ > 0
    coulomb_neg: np.ndarray  # (n,) >= 0, its magnitude while q̇ < 0


class Work(NamedTuple):
    """Scratch of one computation, reused across samples, never shared across threads."""

    world_T_body: np.ndarray  # (n, 4, 4)
    generator: np.ndarray  # (n, 4, 4) Lagrange–Euler: world-frame joint generators W_i
    per_joint: np.ndarray  # (n, 4, 4) Lagrange–Euler: A_j J̃_j (τ) or the composite C_j (mass)
    mat: np.ndarray  # (8, 4, 4) 4x4 scratch
    parent_T_body: np.ndarray  # (n, 4, 4) Newton–Euler
    force: np.ndarray  # (n, 3) Newton–Euler: body forces, then the joint reaction forces (N)
    moment: np.ndarray  # (n, 3) ... and the joint reaction moments about joint i's origin (N·m)
    vec: np.ndarray  # (12, 3) 3-vector scratch
    f_ext: np.ndarray  # (n, 3) external force on each body at its origin, body coordinates (N)
    n_ext: np.ndarray  # (n, 3) external moment on each body, body coordinates (N·m)
    no_wrench: np.ndarray  # (n, 3) zeros, never written: no external wrench
    gen_force: np.ndarray  # (n,) generalized forces Jᵀ F of the external wrenches
    zero: np.ndarray  # (n,) zeros, never written
    mass_matrix: np.ndarray  # (n, n)
    rhs: np.ndarray  # (n,)


@njit(**JIT)
def make_work(n):
    """A :class:`Work` for n joints (the external wrenches zero)."""
    return Work(np.empty((n, 4, 4)), np.empty((n, 4, 4)), np.empty((n, 4, 4)), np.empty((8, 4, 4)),
                np.empty((n, 4, 4)), np.empty((n, 3)), np.empty((n, 3)), np.empty((12, 3)),
                np.zeros((n, 3)), np.zeros((n, 3)), np.zeros((n, 3)), np.empty(n), np.zeros(n),
                np.empty((n, n)), np.empty(n))
