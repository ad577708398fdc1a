"""The batched entry points: rigid-body τ, mass matrix, forward dynamics, drive torques and
energies over (S, n) samples, by either method (``METHOD_LE``, ``METHOD_NE``).

Each takes a :class:`ModelArrays` ``model`` (and :class:`DriveArrays` ``drives``, a
:class:`~raums_gui.model.loads.LoadArrays` ``loads`` where it says so); gravity ``g`` is a
world-frame vector (m/s²); outputs are written into the given arrays.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .lagrange_euler import le_mass, le_tau
from .loads import drive_tau, loads_at, wrench_generalized_forces
from .newton_euler import ne_mass, ne_tau
from .work import JIT, METHOD_LE, make_work


# the method's choice inlined into each caller: a call through one more layer passes every
# field of the ModelArrays and the Work again, measured ~0.1-0.2 us a sample (PUMA)
@njit(inline="always", **JIT)
def rigid_tau(method, model, q, qd, qdd, g, fext, next_, tau, wk):
    """Rigid-body τ minus the generalized forces of the body wrenches ``fext``/``next_``."""
    if method == METHOD_LE:
        le_tau(model, q, qd, qdd, g, tau, wk)
        wrench_generalized_forces(model.joint_type, wk.world_T_body, fext, next_, wk.gen_force)
        for i in range(q.shape[0]):
            tau[i] -= wk.gen_force[i]
    else:
        ne_tau(model, q, qd, qdd, g, fext, next_, tau, wk)


@njit(inline="always", **JIT)
def rigid_mass(method, model, q, M, wk):
    """Mass matrix M (n, n) at q; leaves ``wk.world_T_body`` set."""
    if method == METHOD_LE:
        le_mass(model, q, M, wk)
    else:
        ne_mass(model, q, M, wk)


@njit(**JIT)
def cholesky_solve(M, b, x):
    """Solve M x = b for symmetric positive definite M (n small), allocating nothing: M's lower
    triangle is overwritten by its Cholesky factor L and b by L⁻¹ b. Returns False if not SPD."""
    n = b.shape[0]
    scale = 0.0
    for i in range(n):
        scale = max(scale, abs(M[i, i]))
    for j in range(n):
        s = M[j, j]
        for k in range(j):
            s -= M[j, k] * M[j, k]
        if not s > 1e-14 * max(scale, 1e-300):
            return False
        M[j, j] = np.sqrt(s)
        for i in range(j + 1, n):
            s = M[i, j]
            for k in range(j):
                s -= M[i, k] * M[j, k]
            M[i, j] = s / M[j, j]
    for i in range(n):
        s = b[i]
        for k in range(i):
            s -= M[i, k] * b[k]
        b[i] = s / M[i, i]
    for i in range(n - 1, -1, -1):
        s = b[i]
        for k in range(i + 1, n):
            s -= M[k, i] * x[k]
        x[i] = s / M[i, i]
    return True


@njit(**JIT)
def forward_sample(method, model, q, qd, tau, g, qdd, wk):
    """Rigid-body q̈ = D⁻¹ (τ − h − c) at one sample into ``qdd``; False where D is singular."""
    M, b = wk.mass_matrix, wk.rhs
    rigid_tau(method, model, q, qd, wk.zero, g, wk.no_wrench, wk.no_wrench, b, wk)
    for i in range(q.shape[0]):
        b[i] = tau[i] - b[i]
    rigid_mass(method, model, q, M, wk)
    return cholesky_solve(M, b, qdd)


@njit(**JIT)
def energy(method, model, drives, g, q, qd, wk):
    """Kinetic (incl. the reflected rotor inertia) and potential energy (J) at (q, qd)."""
    n = q.shape[0]
    M = wk.mass_matrix
    rigid_mass(method, model, q, M, wk)
    ke = 0.0
    for i in range(n):
        ke += 0.5 * drives.reflected_inertia[i] * qd[i] * qd[i]
        for k in range(n):
            ke += 0.5 * qd[i] * M[i, k] * qd[k]
    pe = 0.0
    T, com = wk.world_T_body, model.com
    for i in range(n):
        for r in range(3):
            pc = T[i, r, 0] * com[i, 0] + T[i, r, 1] * com[i, 1] + T[i, r, 2] * com[i, 2] + T[i, r, 3]
            pe -= model.mass[i] * g[r] * pc
    return ke, pe


@njit(**JIT)
def batch_tau(method, model, q, qd, qdd, g, out):
    """Rigid-body inverse dynamics for a batch (S, n) of samples, no loads."""
    S, n = q.shape
    wk = make_work(n)
    if method == METHOD_LE:
        for k in range(S):
            rigid_tau(method, model, q[k], qd[k], qdd[k], g, wk.no_wrench, wk.no_wrench, out[k], wk)
    else:  # the method chosen once, outside the loop: ~0.1 us a sample less (PUMA)
        for k in range(S):
            ne_tau(model, q[k], qd[k], qdd[k], g, wk.no_wrench, wk.no_wrench, out[k], wk)


@njit(**JIT)
def batch_mass(method, model, q, out):
    """Mass matrices (S, n, n) at q (S, n)."""
    S, n = q.shape
    wk = make_work(n)
    for k in range(S):
        rigid_mass(method, model, q[k], out[k], wk)


@njit(**JIT)
def batch_forward(method, model, q, qd, tau, g, out):
    """Rigid-body forward dynamics q̈ = D⁻¹ (τ − h − c) for a batch. Returns the index of the
    first sample with a singular mass matrix, or -1."""
    S, n = q.shape
    wk = make_work(n)
    for k in range(S):
        if not forward_sample(method, model, q[k], qd[k], tau[k], g, out[k], wk):
            return k
    return -1


@njit(**JIT)
def batch_drive_torque(method, model, t, q, qd, qdd, g, loads, drives, out):
    """Drive torques along a motion at times ``t`` (S,): rigid body + rotor inertia + friction
    − external loads."""
    S, n = q.shape
    wk = make_work(n)
    for k in range(S):
        loads_at(model, loads, q[k], t[k], wk)
        rigid_tau(method, model, q[k], qd[k], qdd[k], g, wk.f_ext, wk.n_ext, out[k], wk)
        drive_tau(qd[k], qdd[k], drives, out[k])


@njit(**JIT)
def batch_energy(method, model, drives, g, q, qd, ke, pe):
    """Kinetic (incl. reflected rotor inertia) and potential energy (J), (S,) each, for a batch."""
    S, n = q.shape
    wk = make_work(n)
    for k in range(S):
        ke[k], pe[k] = energy(method, model, drives, g, q[k], qd[k], wk)
