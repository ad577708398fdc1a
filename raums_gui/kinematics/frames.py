"""Compiled joint and frame kernels (numba, ``nogil``, cached), shared by dynamics and collision.

Frames as in :mod:`raums_gui.model.robot`: ``T[i] = world_T_body[i]`` is joint frame i after its
motion; every joint moves about (revolute) or along (prismatic) the local z axis of its joint
frame, ``world_T_body[i] = world_T_body[i-1] @ parent_T_joint[i] @ M_z(q[i])``. Lengths in m,
angles in rad. All transforms are 4x4 rigid transforms whose last row is [0, 0, 0, 1].
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ..model.robot import REVOLUTE

_jit = dict(cache=True, nogil=True)
# no reference counting: these never allocate, and the collision search calls them in hot loops
_hot = dict(cache=True, nogil=True, _nrt=False)


@njit(**_hot)
def affine_mul(A, B, C):
    """C = A @ B for 4x4 rigid transforms (last rows [0, 0, 0, 1])."""
    for r in range(3):
        for s in range(4):
            acc = A[r, 0] * B[0, s] + A[r, 1] * B[1, s] + A[r, 2] * B[2, s]
            if s == 3:
                acc += A[r, 3]
            C[r, s] = acc
    C[3, 0] = 0.0
    C[3, 1] = 0.0
    C[3, 2] = 0.0
    C[3, 3] = 1.0


@njit(**_hot)
def joint_frame(P, jtype, q, C):
    """C = P @ M_z(q): rotation about (revolute) or translation along (prismatic) local z."""
    if jtype == REVOLUTE:
        c = np.cos(q)
        s = np.sin(q)
        for r in range(3):
            C[r, 0] = P[r, 0] * c + P[r, 1] * s
            C[r, 1] = -P[r, 0] * s + P[r, 1] * c
            C[r, 2] = P[r, 2]
            C[r, 3] = P[r, 3]
    else:
        for r in range(3):
            C[r, 0] = P[r, 0]
            C[r, 1] = P[r, 1]
            C[r, 2] = P[r, 2]
            C[r, 3] = P[r, 3] + P[r, 2] * q
    C[3, 0] = 0.0
    C[3, 1] = 0.0
    C[3, 2] = 0.0
    C[3, 3] = 1.0


@njit(**_hot)
def body_transforms_into(jtype, parent_T_joint, q, T, A):
    """T[i] = world_T_body[i] for one configuration q (n,); A is a 4x4 scratch."""
    n = q.shape[0]
    for i in range(n):
        joint_frame(parent_T_joint[i], jtype[i], q[i], A)
        if i == 0:
            for r in range(4):
                for s in range(4):
                    T[0, r, s] = A[r, s]
        else:
            affine_mul(T[i - 1], A, T[i])


@njit(**_jit)
def body_transforms(jtype, parent_T_joint, q, T):
    """T[i] = world_T_body[i] for one configuration q (n,)."""
    body_transforms_into(jtype, parent_T_joint, q, T, np.empty((4, 4)))


@njit(**_jit)
def link_frames(jtype, parent_T_joint, body_T_link, q, out):
    """out[s, i] = world_T_link[i] = world_T_body[i] @ body_T_link[i] at each q[s], q (S, n)."""
    S = q.shape[0]
    n = q.shape[1]
    T = np.empty((n, 4, 4))
    A = np.empty((4, 4))
    for s in range(S):
        body_transforms_into(jtype, parent_T_joint, q[s], T, A)
        for i in range(n):
            affine_mul(T[i], body_T_link[i], out[s, i])
