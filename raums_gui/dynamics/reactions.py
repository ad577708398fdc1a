"""Compiled kernels of the engineering analysis: joint reactions and load generalized forces.

Frames as in :mod:`raums_gui.model.robot`: body frame i is joint frame i after its motion (origin
on joint i's axis, z along it). Gravity ``g`` is a world-frame vector (m/s²). Loads are the
arrays of :class:`raums_gui.problems.loads.LoadArrays` (see :func:`kernels.load_wrenches`).

The joint reaction of joint i is the wrench that link i−1 (the base for i = 0) exerts on link i,
reduced to the joint-i origin: force f_i (N) and moment n_i (N·m) of the recursive Newton–Euler
backward pass (Luh, Walker & Paul)

    f_i = m_i (a_ci − g) − f_ext,i + R_{i+1} f_{i+1}
    n_i = I_ci α_i + ω_i × I_ci ω_i + c_i × m_i (a_ci − g) − n_ext,i
          + R_{i+1} n_{i+1} + p_{i+1} × (R_{i+1} f_{i+1})

(external wrenches about the body origin). Its component along the joint axis is the rigid-body
generalized force minus the loads' (n_i·z for revolute, f_i·z for prismatic joints); the other
five components are carried by the bearing / guide.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .kernels import REVOLUTE, _affine_mul, _body_transforms, _cross, _joint_frame, load_wrenches, wrench_generalized_forces

_jit = dict(cache=True, nogil=True)


@njit(**_jit)
def ne_reactions(jtype, parent_T_joint, mass, com, inertia, q, qd, qdd, g, fext, next_,
                 f_body, n_body, f_world, n_world, T, X, Fb, Nb):
    """Joint reactions at one sample (see the module docstring).

    ``fext``/``next_`` (n,3): external force and moment on each body about its origin, body
    coordinates. Outputs (n,3): ``f_body``/``n_body`` in body (joint) frame i, ``f_world``/
    ``n_world`` the same vectors in world axes (the moment still about the joint-i origin).
    ``T`` (n,4,4) receives world_T_body, ``X`` (n,4,4) parent_T_body; ``Fb``/``Nb`` (n,3) scratch."""
    n = q.shape[0]
    w = np.zeros(3)
    dw = np.zeros(3)
    a = np.empty(3)
    t1 = np.empty(3)
    t2 = np.empty(3)
    t3 = np.empty(3)
    wn = np.empty(3)
    dwn = np.empty(3)
    an = np.empty(3)
    p = np.empty(3)
    f = np.empty(3)
    m = np.empty(3)
    a[0] = -g[0]
    a[1] = -g[1]
    a[2] = -g[2]
    for i in range(n):
        A = X[i]
        _joint_frame(parent_T_joint[i], jtype[i], q[i], A)
        if i == 0:
            T[0, :, :] = A
        else:
            _affine_mul(T[i - 1], A, T[i])
        for r in range(3):
            p[r] = A[r, 3]
        _cross(dw, p, t1)
        _cross(w, p, t2)
        _cross(w, t2, t3)
        for r in range(3):
            t1[r] = a[r] + t1[r] + t3[r]
        for s in range(3):
            wn[s] = A[0, s] * w[0] + A[1, s] * w[1] + A[2, s] * w[2]
            dwn[s] = A[0, s] * dw[0] + A[1, s] * dw[1] + A[2, s] * dw[2]
            an[s] = A[0, s] * t1[0] + A[1, s] * t1[1] + A[2, s] * t1[2]
        if jtype[i] == REVOLUTE:
            dwn[0] += wn[1] * qd[i]
            dwn[1] += -wn[0] * qd[i]
            dwn[2] += qdd[i]
            wn[2] += qd[i]
        else:
            an[0] += 2.0 * wn[1] * qd[i]
            an[1] += -2.0 * wn[0] * qd[i]
            an[2] += qdd[i]
        for r in range(3):
            w[r] = wn[r]
            dw[r] = dwn[r]
            a[r] = an[r]
        c = com[i]
        _cross(dw, c, t1)
        _cross(w, c, t2)
        _cross(w, t2, t3)
        I = inertia[i]
        for r in range(3):
            Fb[i, r] = mass[i] * (a[r] + t1[r] + t3[r])
            t2[r] = I[r, 0] * w[0] + I[r, 1] * w[1] + I[r, 2] * w[2]
        _cross(w, t2, t3)
        for r in range(3):
            Nb[i, r] = I[r, 0] * dw[0] + I[r, 1] * dw[1] + I[r, 2] * dw[2] + t3[r]
        _cross(c, Fb[i], t1)
        for r in range(3):
            Nb[i, r] += t1[r] - next_[i, r]
            Fb[i, r] -= fext[i, r]
    for i in range(n - 1, -1, -1):
        if i < n - 1:
            Xk = X[i + 1]
            for r in range(3):
                t1[r] = Xk[r, 0] * f[0] + Xk[r, 1] * f[1] + Xk[r, 2] * f[2]
                t2[r] = Xk[r, 0] * m[0] + Xk[r, 1] * m[1] + Xk[r, 2] * m[2]
                p[r] = Xk[r, 3]
            _cross(p, t1, t3)
            for r in range(3):
                f[r] = Fb[i, r] + t1[r]
                m[r] = Nb[i, r] + t2[r] + t3[r]
        else:
            for r in range(3):
                f[r] = Fb[i, r]
                m[r] = Nb[i, r]
        Ti = T[i]
        for r in range(3):
            f_body[i, r] = f[r]
            n_body[i, r] = m[r]
            f_world[i, r] = Ti[r, 0] * f[0] + Ti[r, 1] * f[1] + Ti[r, 2] * f[2]
            n_world[i, r] = Ti[r, 0] * m[0] + Ti[r, 1] * m[1] + Ti[r, 2] * m[2]


@njit(**_jit)
def batch_reactions(jtype, P, mass, com, inertia, t, q, qd, qdd, g,
                    load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1,
                    f_body, n_body, f_world, n_world):
    """Joint reactions (S, n, 3) for a batch of samples (S, n) at times ``t`` (S,), loads included."""
    S, n = q.shape
    T = np.empty((n, 4, 4))
    X = np.empty((n, 4, 4))
    Fb = np.empty((n, 3))
    Nb = np.empty((n, 3))
    fext = np.zeros((n, 3))
    next_ = np.zeros((n, 3))
    tmp = np.empty((4, 4))
    for k in range(S):
        if load_link.shape[0] > 0:
            _body_transforms(jtype, P, q[k], T, tmp)
            load_wrenches(T, load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1, t[k], fext, next_)
        ne_reactions(jtype, P, mass, com, inertia, q[k], qd[k], qdd[k], g, fext, next_,
                     f_body[k], n_body[k], f_world[k], n_world[k], T, X, Fb, Nb)


@njit(**_jit)
def batch_load_forces(jtype, P, t, q, load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1, out):
    """Generalized forces Q = Jᵀ F (S, n) of the external loads acting on the arm (N·m or N)."""
    S, n = q.shape
    T = np.empty((n, 4, 4))
    fext = np.zeros((n, 3))
    next_ = np.zeros((n, 3))
    tmp = np.empty((4, 4))
    Q = np.empty(n)
    for k in range(S):
        if load_link.shape[0] == 0:
            out[k, :] = 0.0
            continue
        _body_transforms(jtype, P, q[k], T, tmp)
        load_wrenches(T, load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1, t[k], fext, next_)
        wrench_generalized_forces(jtype, T, fext, next_, Q)
        out[k, :] = Q
