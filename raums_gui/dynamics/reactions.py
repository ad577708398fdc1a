"""Compiled kernels of the engineering analysis: joint reactions and load generalized forces.

Frames as in :mod:`raums_gui.model.robot`: body frame i is joint frame i after its motion (origin
on joint i's axis, z along it). Gravity ``g`` is a world-frame vector (m/s²). Loads are the
a :class:`raums_gui.model.loads.LoadArrays` (see :func:`kernels.load_wrenches`).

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

from ..kinematics.frames import body_transforms_into
from .kernels import loads_at, make_work, ne_tau, wrench_generalized_forces
from .kernels.work import JIT


@njit(**JIT)
def ne_reactions(model, q, qd, qdd, g, fext, next_, f_body, n_body, f_world, n_world, wk, tau):
    """Joint reactions at one sample (see the module docstring), from the Newton–Euler pass
    of :func:`kernels.ne_tau` on a :class:`kernels.ModelArrays` ``model``.

    ``fext``/``next_`` (n,3): external force and moment on each body about its origin, body
    coordinates. Outputs (n,3): ``f_body``/``n_body`` in body (joint) frame i, ``f_world``/
    ``n_world`` the same vectors in world axes (the moment still about the joint-i origin).
    ``wk`` a :func:`kernels.make_work` workspace, ``tau`` (n,) scratch."""
    ne_tau(model, q, qd, qdd, g, fext, next_, tau, wk)
    T, F, N = wk.world_T_body, wk.force, wk.moment
    body_transforms_into(model.joint_type, model.parent_T_joint, q, T, wk.mat[7])
    for i in range(q.shape[0]):
        Ti = T[i]
        for r in range(3):
            f_body[i, r] = F[i, r]
            n_body[i, r] = N[i, r]
            f_world[i, r] = Ti[r, 0] * F[i, 0] + Ti[r, 1] * F[i, 1] + Ti[r, 2] * F[i, 2]
            n_world[i, r] = Ti[r, 0] * N[i, 0] + Ti[r, 1] * N[i, 1] + Ti[r, 2] * N[i, 2]


@njit(**JIT)
def batch_reactions(model, t, q, qd, qdd, g, loads, f_body, n_body, f_world, n_world):
    """Joint reactions (S, n, 3) for a batch of samples (S, n) at times ``t`` (S,), the
    :class:`~raums_gui.model.loads.LoadArrays` ``loads`` included."""
    S, n = q.shape
    wk = make_work(n)
    tau = np.empty(n)
    for k in range(S):
        loads_at(model, loads, q[k], t[k], wk)
        ne_reactions(model, q[k], qd[k], qdd[k], g, wk.f_ext, wk.n_ext,
                     f_body[k], n_body[k], f_world[k], n_world[k], wk, tau)


@njit(**JIT)
def batch_load_forces(model, t, q, loads, out):
    """Generalized forces Q = Jᵀ F (S, n) of the external loads acting on the arm (N·m or N)."""
    S, n = q.shape
    wk = make_work(n)
    for k in range(S):
        if loads.link.shape[0] == 0:
            out[k, :] = 0.0
            continue
        loads_at(model, loads, q[k], t[k], wk)
        wrench_generalized_forces(model.joint_type, wk.world_T_body, wk.f_ext, wk.n_ext, wk.gen_force)
        for i in range(n):  # element by element: an array assignment compiles numba's shape-error text
            out[k, i] = wk.gen_force[i]
