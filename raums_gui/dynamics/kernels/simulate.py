"""Forward simulation, compiled: the drive torque source, joint limits that hold, and the
integrators (explicit Euler as the seed paper's eqs. (8)–(9), semi-implicit Euler, RK4).

The settings come as named tuples built once per run (:class:`TorqueSource`,
:class:`Integration`) beside the :class:`ModelArrays`, :class:`DriveArrays` and
:class:`~raums_gui.model.loads.LoadArrays` of the batch kernels; rows go into a :class:`SimRows`.
Times in s, joint values in rad (revolute) or m (prismatic), torques in N·m or N.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from .batch import cholesky_solve, energy, rigid_mass, rigid_tau
from .loads import drive_tau, loads_at
from .work import JIT, make_work

SIM_OK = 0
SIM_SINGULAR = 1
SIM_NONFINITE = 2
BLOW_UP = 1e9  # |q| or |q̇| beyond this: the integration has diverged

SRC_TABLE = 0  # linear interpolation in (t, tau), held outside
SRC_PD = 1  # kp (target - q) - kd qd [+ c(q)], saturated at the drives' torque limits

EULER = 0  # q̇ ← q̇ + q̈Δt, q ← q + q̇_old Δt (the seed paper's eqs. (8)–(9))
SEMI_IMPLICIT_EULER = 1  # q ← q + q̇_new Δt
RK4 = 2


class TorqueSource(NamedTuple):
    """The drive torques a simulation applies (a table or a PD law)."""

    kind: int  # SRC_TABLE or SRC_PD
    t: np.ndarray  # (m,) s, increasing: the table's times
    tau: np.ndarray  # (m, n) the table's torques
    kp: np.ndarray  # (n,) N·m/rad or N/m
    kd: np.ndarray  # (n,) N·m·s/rad or N·s/m
    target: np.ndarray  # (n,) rad or m
    gravity_compensation: bool  # the PD law adds the gravity torques c(q)
    tau_limit: np.ndarray  # (n,) the PD torque saturates at ±tau_limit (nan: none)


class Integration(NamedTuple):
    """How the state advances: the integrator, the step and the joint limits that hold."""

    integrator: int  # EULER, SEMI_IMPLICIT_EULER or RK4
    dt: float  # s
    q_lower: np.ndarray  # (n,), -inf when none
    q_upper: np.ndarray  # (n,), +inf when none


class SimRows(NamedTuple):
    """The rows a :func:`simulate` call fills: row k is the state at its time, the drive torque
    applied then and the acceleration it gives."""

    t: np.ndarray  # (S,) s
    q: np.ndarray  # (S, n)
    qd: np.ndarray  # (S, n)
    qdd: np.ndarray  # (S, n)
    tau: np.ndarray  # (S, n)
    kinetic_energy: np.ndarray  # (S,) J, the rotors' included
    potential_energy: np.ndarray  # (S,) J
    at_limit: np.ndarray  # (S, n) bool: the joint rests on or beyond a limit

    @classmethod
    def empty(cls, rows: int, n: int) -> "SimRows":
        return cls(np.empty(rows), np.empty((rows, n)), np.empty((rows, n)), np.empty((rows, n)),
                   np.empty((rows, n)), np.empty(rows), np.empty(rows), np.empty((rows, n), dtype=np.bool_))

    def head(self, rows: int) -> "SimRows":
        """The first ``rows`` rows (views)."""
        return SimRows(*(a[:rows] for a in self))


@njit(**JIT)
def _source_tau(method, model, g, src, t, q, qd, out, wk):
    """The drive torque commanded at time t in state (q, qd)."""
    n = q.shape[0]
    if src.kind == SRC_TABLE:
        m = src.t.shape[0]
        if m == 1 or t <= src.t[0] or t >= src.t[m - 1]:
            row = 0 if m == 1 or t <= src.t[0] else m - 1
            for i in range(n):  # element by element: an array assignment compiles numba's shape-error text
                out[i] = src.tau[row, i]
        else:
            k = np.searchsorted(src.t, t, side="right") - 1
            u = (t - src.t[k]) / (src.t[k + 1] - src.t[k])
            for i in range(n):
                out[i] = (1.0 - u) * src.tau[k, i] + u * src.tau[k + 1, i]
    else:
        if src.gravity_compensation:
            rigid_tau(method, model, q, wk.zero, wk.zero, g, wk.no_wrench, wk.no_wrench, out, wk)
        else:
            out[:] = 0.0
        for i in range(n):
            out[i] += src.kp[i] * (src.target[i] - q[i]) - src.kd[i] * qd[i]
            lim = src.tau_limit[i]
            if lim == lim:
                out[i] = min(max(out[i], -lim), lim)


@njit(**JIT)
def _accel(method, model, g, loads, drives, t, q, qd, tau, locked, qdd, wk):
    """q̈ from (D + G²Jm) q̈ = τ − h − c − friction + Jᵀ F_loads, locked joints held (q̈ = 0).
    Returns False where the matrix is singular."""
    n = q.shape[0]
    M, b = wk.mass_matrix, wk.rhs
    loads_at(model, loads, q, t, wk)
    rigid_tau(method, model, q, qd, wk.zero, g, wk.f_ext, wk.n_ext, b, wk)
    drive_tau(qd, wk.zero, drives, b)
    for i in range(n):
        b[i] = tau[i] - b[i]
    rigid_mass(method, model, q, M, wk)
    for i in range(n):
        M[i, i] += drives.reflected_inertia[i]
    for i in range(n):
        if locked[i]:
            for k in range(n):
                M[i, k] = 0.0
                M[k, i] = 0.0
            M[i, i] = 1.0
            b[i] = 0.0
    return cholesky_solve(M, b, qdd)


@njit(**JIT)
def _lock_mask(method, model, g, loads, drives, steps, t, q, qd, tau, locked, qdd, wk):
    """Which joints rest against a limit and are pushed into it (so are held there); sets
    ``locked`` and their accelerations ``qdd``. Returns False where the matrix is singular."""
    n = q.shape[0]
    lower, upper = steps.q_lower, steps.q_upper
    for i in range(n):
        locked[i] = False
    for _ in range(n + 1):
        if not _accel(method, model, g, loads, drives, t, q, qd, tau, locked, qdd, wk):
            return False
        changed = False
        for i in range(n):
            if locked[i]:
                continue
            if (q[i] >= upper[i] and qd[i] >= 0.0 and qdd[i] > 0.0) or (q[i] <= lower[i] and qd[i] <= 0.0 and qdd[i] < 0.0):
                locked[i] = True
                changed = True
        if not changed:
            return True
    return True


@njit(**JIT)
def _rk4_step(method, model, g, loads, drives, src, dt, step, q, qd, qdd, locked, wk, stage):
    """One RK4 step from (q, qd) at t = step·dt, whose first stage q̈ is ``qdd``; ``stage`` a
    (12, n) scratch. Returns False where a stage's matrix is singular."""
    n = q.shape[0]
    kq, kv = stage[0:4], stage[4:8]
    qs, qds, taus, acc = stage[8], stage[9], stage[10], stage[11]
    for i in range(n):
        kq[0, i] = qd[i]
        kv[0, i] = qdd[i]
    for st in range(1, 4):
        h = 0.5 * dt if st < 3 else dt
        for i in range(n):
            qs[i] = q[i] + h * kq[st - 1, i]
            qds[i] = qd[i] + h * kv[st - 1, i]
        ts = (step + 0.5) * dt if st < 3 else (step + 1) * dt
        _source_tau(method, model, g, src, ts, qs, qds, taus, wk)
        if not _accel(method, model, g, loads, drives, ts, qs, qds, taus, locked, acc, wk):
            return False
        for i in range(n):
            kq[st, i] = qds[i]
            kv[st, i] = acc[i]
    for i in range(n):
        q[i] += dt / 6.0 * (kq[0, i] + 2.0 * kq[1, i] + 2.0 * kq[2, i] + kq[3, i])
        qd[i] += dt / 6.0 * (kv[0, i] + 2.0 * kv[1, i] + 2.0 * kv[2, i] + kv[3, i])
    return True


@njit(**JIT)
def _onto_limits(q, qd, lower, upper):
    """Set a joint beyond a limit on it, its outward velocity removed. Returns False when the
    state has diverged (|q| or |q̇| >= BLOW_UP, or NaN)."""
    for i in range(q.shape[0]):
        if q[i] > upper[i]:
            q[i] = upper[i]
            if qd[i] > 0.0:
                qd[i] = 0.0
        elif q[i] < lower[i]:
            q[i] = lower[i]
            if qd[i] < 0.0:
                qd[i] = 0.0
        if not (abs(q[i]) < BLOW_UP and abs(qd[i]) < BLOW_UP):  # also catches NaN
            return False
    return True


@njit(**JIT)
def simulate(method, model, g, loads, drives, src, steps, k0, q0, qd0, out):
    """Integrate forward dynamics for ``out.t.shape[0]`` rows from (q0, qd0) at step k0.

    Row k holds the state at t = (k0 + k)·dt (times as ``sample_times`` makes them). After each
    step a joint beyond a limit is set on it with its outward velocity removed. ``q0``/``qd0``
    are overwritten with the state after the last row (the next chunk's start). Returns
    (status, rows written)."""
    S = out.t.shape[0]
    n = q0.shape[0]
    dt = steps.dt
    wk = make_work(n)
    locked = np.zeros(n, dtype=np.bool_)
    q = q0.copy()
    qd = qd0.copy()
    tau = np.empty(n)
    qdd = np.empty(n)
    stage = np.empty((12, n))
    for k in range(S):
        t = (k0 + k) * dt
        _source_tau(method, model, g, src, t, q, qd, tau, wk)
        if not _lock_mask(method, model, g, loads, drives, steps, t, q, qd, tau, locked, qdd, wk):
            return SIM_SINGULAR, k
        ke, pe = energy(method, model, drives, g, q, qd, wk)
        out.t[k] = t
        for i in range(n):
            out.q[k, i] = q[i]
            out.qd[k, i] = qd[i]
            out.qdd[k, i] = qdd[i]
            out.tau[k, i] = tau[i]
            out.at_limit[k, i] = locked[i] or q[i] >= steps.q_upper[i] or q[i] <= steps.q_lower[i]
        out.kinetic_energy[k] = ke
        out.potential_energy[k] = pe
        if steps.integrator == EULER:
            for i in range(n):
                q[i] += qd[i] * dt
                qd[i] += qdd[i] * dt
        elif steps.integrator == SEMI_IMPLICIT_EULER:
            for i in range(n):
                qd[i] += qdd[i] * dt
                q[i] += qd[i] * dt
        elif not _rk4_step(method, model, g, loads, drives, src, dt, k0 + k, q, qd, qdd, locked, wk, stage):
            return SIM_SINGULAR, k + 1
        if not _onto_limits(q, qd, steps.q_lower, steps.q_upper):
            return SIM_NONFINITE, k + 1
    for i in range(n):
        q0[i] = q[i]
        qd0[i] = qd[i]
    return SIM_OK, S
