"""External loads and drive terms, compiled: the loads' body wrenches, their generalized forces
and the drives' rotor inertia and friction.

Loads are a :class:`raums_gui.model.loads.LoadArrays`; body wrenches are force and moment about
each body's origin in body coordinates (N, N·m), frames as in :mod:`raums_gui.model.robot`.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ...kinematics.frames import body_transforms_into
from ...model.loads import FORCE, IN_WORLD
from ...model.robot import REVOLUTE
from .work import JIT


@njit(**JIT)
def load_wrenches(T, loads, t, fext, next_):
    """External force/moment (n,3) each on every body at time ``t``, with ``T`` world_T_body.

    A load k acts on body ``loads.link[k]``: a force at ``loads.point[k]`` or a moment, its
    vector in world or body coordinates; active for t0 <= t <= t1."""
    fext[:, :] = 0.0
    next_[:, :] = 0.0
    v = np.empty(3)
    vec = loads.vector
    for k in range(loads.link.shape[0]):
        if t < loads.t0[k] or t > loads.t1[k]:
            continue
        b = loads.link[k]
        if loads.frame[k] == IN_WORLD:
            for s in range(3):
                v[s] = T[b, 0, s] * vec[k, 0] + T[b, 1, s] * vec[k, 1] + T[b, 2, s] * vec[k, 2]
        else:
            for s in range(3):
                v[s] = vec[k, s]
        if loads.kind[k] == FORCE:
            pnt = loads.point[k]
            for s in range(3):
                fext[b, s] += v[s]
            next_[b, 0] += pnt[1] * v[2] - pnt[2] * v[1]
            next_[b, 1] += pnt[2] * v[0] - pnt[0] * v[2]
            next_[b, 2] += pnt[0] * v[1] - pnt[1] * v[0]
        else:
            for s in range(3):
                next_[b, s] += v[s]


@njit(**JIT)
def loads_at(model, loads, q, t, wk):
    """The loads' body wrenches at configuration q and time t into ``wk.f_ext``/``wk.n_ext``;
    leaves ``wk.world_T_body`` set when there are loads (nothing to do otherwise)."""
    if loads.link.shape[0] > 0:
        body_transforms_into(model.joint_type, model.parent_T_joint, q, wk.world_T_body, wk.mat[7])
        load_wrenches(wk.world_T_body, loads, t, wk.f_ext, wk.n_ext)


@njit(**JIT)
def wrench_generalized_forces(jtype, T, fext, next_, Q):
    """Q = Jᵀ F: generalized forces (n,) of body wrenches (body origin, body coordinates)."""
    n = T.shape[0]
    fw = np.empty(3)
    mw = np.empty(3)
    t1 = np.empty(3)
    Q[:] = 0.0
    for b in range(n):
        nz = 0.0
        for s in range(3):
            nz += abs(fext[b, s]) + abs(next_[b, s])
        if nz == 0.0:
            continue
        for r in range(3):
            fw[r] = T[b, r, 0] * fext[b, 0] + T[b, r, 1] * fext[b, 1] + T[b, r, 2] * fext[b, 2]
            mw[r] = T[b, r, 0] * next_[b, 0] + T[b, r, 1] * next_[b, 1] + T[b, r, 2] * next_[b, 2]
        ob = T[b, :3, 3]
        for i in range(b + 1):
            z = T[i, :3, 2]
            if jtype[i] == REVOLUTE:
                # moment about o_i: m + (o_b - o_i) x f
                for r in range(3):
                    t1[r] = ob[r] - T[i, r, 3]
                Q[i] += z[0] * (mw[0] + t1[1] * fw[2] - t1[2] * fw[1])
                Q[i] += z[1] * (mw[1] + t1[2] * fw[0] - t1[0] * fw[2])
                Q[i] += z[2] * (mw[2] + t1[0] * fw[1] - t1[1] * fw[0])
            else:
                Q[i] += z[0] * fw[0] + z[1] * fw[1] + z[2] * fw[2]


@njit(**JIT)
def drive_tau(qd, qdd, drives, out):
    """out += G²Jm q̈ + b q̇ + f_c(q̇) (joint side) of a :class:`DriveArrays`, the Coulomb
    friction f_c = +coulomb_pos for q̇ > 0, −coulomb_neg for q̇ < 0 and 0 at q̇ = 0."""
    for i in range(qd.shape[0]):
        fc = 0.0
        if qd[i] > 0.0:
            fc = drives.coulomb_pos[i]
        elif qd[i] < 0.0:
            fc = -drives.coulomb_neg[i]
        out[i] += drives.reflected_inertia[i] * qdd[i] + drives.viscous[i] * qd[i] + fc
