"""The rigid-body dynamics functions of the public API (docs/architecture.md), for either method.

``q, qd, qdd, tau`` are (n,) for one sample or (S, n) for a batch; the mass matrix is (n, n) or
(S, n, n). Rigid bodies only: no drive terms, no loads (those enter the problems).

A single sample takes a thin path (:mod:`.kernels.single`): the model packed once into one flat
array, a workspace per thread, the finiteness checks inside the kernel. A manipulator given in
place of a model is compiled once and reused while it is unchanged (:func:`~raums_gui.model.robot.as_model`).
"""
from __future__ import annotations

import threading
import weakref

import numpy as np

from ..model.robot import RobotModel, as_model
from . import kernels
from .kernels.single import (
    ONE_NONFINITE, ONE_SINGULAR, OP_FORWARD, OP_MASS, OP_TAU, model_view, one_sample, pack_model, work_size,
)

METHODS = {"lagrange-euler": kernels.METHOD_LE, "newton-euler": kernels.METHOD_NE}
DEFAULT_METHOD = "lagrange-euler"
# how people name each method: (title, abbreviation)
METHOD_LABELS = {"lagrange-euler": ("Lagrange–Euler", "LE"), "newton-euler": ("Newton–Euler", "NE")}


class DynamicsError(ValueError):
    """A configuration in which the dynamics are undefined (singular mass matrix, NaN input)."""


def method_code(method: str) -> int:
    try:
        return METHODS[method]
    except KeyError:
        raise ValueError(f"unknown method {method!r}: use one of {', '.join(METHODS)}") from None


def model_arrays(model: RobotModel) -> kernels.ModelArrays:
    """The kinematic and inertial arrays the kernels read, named: views of the model's packed
    array (:func:`_packed_model`), writable like :func:`drive_arrays` (numba checks writable
    arrays fastest), never written."""
    return _packed_model(model)[1]


def drive_arrays(model: RobotModel) -> kernels.DriveArrays:
    """The drive arrays the kernels read (``kernels.drive_tau``): reflected rotor inertia G²·Jm,
    viscous friction, Coulomb friction while q̇ > 0 and while q̇ < 0 (magnitudes). Fresh writable
    copies, as :func:`no_drives` makes: one array type for the compiled kernels."""
    return kernels.DriveArrays(*(np.array(a, dtype=float) for a in (
        model.reflected_inertia, model.viscous_friction, model.coulomb_pos, model.coulomb_neg)))


def no_drives(n: int) -> kernels.DriveArrays:
    """Drive arrays of n joints without rotor inertia or friction (rigid bodies only)."""
    return kernels.DriveArrays(*(np.zeros(n) for _ in range(4)))


# model -> (its arrays packed into one flat array, the ModelArrays viewing it)
_packed: "weakref.WeakKeyDictionary[RobotModel, tuple]" = weakref.WeakKeyDictionary()
_local = threading.local()  # per thread: {n: flat workspace of work_size(n)}
DEFAULT_GRAVITY = (0.0, 0.0, -9.81)
_DEFAULT_G = np.array(DEFAULT_GRAVITY)


def _packed_model(model: RobotModel) -> tuple:
    """The model's arrays packed for :func:`~.kernels.single.one_sample` and their named views,
    made once per model."""
    entry = _packed.get(model)
    if entry is None:
        buf = pack_model(kernels.ModelArrays(model.joint_type, model.parent_T_joint, model.pseudo_inertia,
                                             model.mass, model.com, model.inertia))
        entry = _packed[model] = (buf, model_view(buf, model.n))
    return entry


def _thread_work(n: int) -> np.ndarray:
    """This thread's flat workspace for n joints, made once."""
    works = getattr(_local, "works", None)
    if works is None:
        works = _local.works = {}
    work = works.get(n)
    if work is None:
        work = works[n] = np.zeros(work_size(n))
    return work


def _one(op, model: RobotModel, method, q, qd, x, gravity, out_rows):
    """One sample by the thin path (``q``, ``qd``, ``x`` (n,) float arrays): the result (n,) or
    (n, n), or None when an input is not finite (the batch path then says which)."""
    g = _DEFAULT_G if gravity is DEFAULT_GRAVITY else np.asarray(gravity, dtype=float).reshape(3)
    out = np.empty((out_rows, model.n))
    code = one_sample(op, method_code(method), _packed_model(model)[0], _thread_work(model.n), q, qd, x, g, out)
    if code == ONE_NONFINITE:
        return None
    if code == ONE_SINGULAR:
        raise DynamicsError(singular_message(model, q))
    return out if op == OP_MASS else out[0]


def _vectors(model: RobotModel, *xs):
    """``xs`` as writable, C-contiguous float64 (n,) arrays (the one type the kernel is compiled
    for), or None unless every one is a single sample."""
    out = []
    for x in xs:
        a = np.asarray(x, dtype=float)
        if a.shape != (model.n,):
            return None
        flags = a.flags
        out.append(a if flags.c_contiguous and flags.writeable else np.array(a))
    return out


def _batch(model: RobotModel, name: str, x) -> tuple[np.ndarray, bool]:
    a = np.asarray(x, dtype=float)
    single = a.ndim == 1
    a = np.ascontiguousarray(np.atleast_2d(a))
    if a.ndim != 2 or a.shape[1] != model.n:
        raise ValueError(f"{name}: expected shape (n,) or (S, n) with n = {model.n}, got {np.shape(x)}")
    if not np.all(np.isfinite(a)):
        bad = np.argwhere(~np.isfinite(a))[0]
        raise DynamicsError(f"{name}: sample {bad[0]}, joint {bad[1] + 1} is not finite ({a[tuple(bad)]})")
    return a, single


def _gravity(gravity) -> np.ndarray:
    g = np.asarray(gravity, dtype=float).reshape(3)
    if not np.all(np.isfinite(g)):
        raise DynamicsError(f"gravity must be finite, got {g.tolist()}")
    return g


def _broadcast(arrays):
    S = max(a.shape[0] for a in arrays)
    out = []
    for a in arrays:
        if a.shape[0] not in (1, S):
            raise ValueError(f"batch sizes differ: {[b.shape[0] for b in arrays]}")
        out.append(np.ascontiguousarray(np.broadcast_to(a, (S, a.shape[1]))))
    return out


def inverse_dynamics(robot, q, qd, qdd, gravity=DEFAULT_GRAVITY, method="lagrange-euler"):
    """Generalized forces τ = D(q) q̈ + h(q, q̇) + c(q) (N·m for revolute, N for prismatic)."""
    model = as_model(robot)
    one = _vectors(model, q, qd, qdd)
    if one is not None:
        tau = _one(OP_TAU, model, method, *one, gravity, 1)
        if tau is not None:
            return tau
    (q, s1), (qd, s2), (qdd, s3) = (_batch(model, k, v) for k, v in (("q", q), ("qd", qd), ("qdd", qdd)))
    q, qd, qdd = _broadcast([q, qd, qdd])
    out = np.empty_like(q)
    kernels.batch_tau(method_code(method), model_arrays(model), q, qd, qdd, _gravity(gravity), out)
    return out[0] if (s1 and s2 and s3) else out


def mass_matrix(robot, q, method="lagrange-euler"):
    """Joint-space inertia (mass) matrix D(q), (n, n) or (S, n, n)."""
    model = as_model(robot)
    one = _vectors(model, q)
    if one is not None:
        D = _one(OP_MASS, model, method, one[0], one[0], one[0], DEFAULT_GRAVITY, model.n)
        if D is not None:
            return D
    q, single = _batch(model, "q", q)
    out = np.empty((q.shape[0], model.n, model.n))
    kernels.batch_mass(method_code(method), model_arrays(model), q, out)
    return out[0] if single else out


def forward_dynamics(robot, q, qd, tau, gravity=DEFAULT_GRAVITY, method="lagrange-euler"):
    """Joint accelerations solving D(q) q̈ = τ − h(q, q̇) − c(q). Raises :class:`DynamicsError`
    where D is singular (a massless chain end, for instance)."""
    model = as_model(robot)
    one = _vectors(model, q, qd, tau)
    if one is not None:
        qdd = _one(OP_FORWARD, model, method, *one, gravity, 1)
        if qdd is not None:
            return qdd
    (q, s1), (qd, s2), (tau, s3) = (_batch(model, k, v) for k, v in (("q", q), ("qd", qd), ("tau", tau)))
    q, qd, tau = _broadcast([q, qd, tau])
    out = np.empty_like(q)
    bad = kernels.batch_forward(method_code(method), model_arrays(model), q, qd, tau, _gravity(gravity), out)
    if bad >= 0:
        raise DynamicsError(singular_message(model, q[bad], bad))
    return out[0] if (s1 and s2 and s3) else out


def singular_message(model: RobotModel, q, sample=None) -> str:
    """Say why the mass matrix is singular at q, naming the links that carry no inertia."""
    where = f" at sample {sample}" if sample is not None else ""
    massless = [model.link_names[i] for i in range(model.n) if model.mass[i] == 0 and not np.any(model.inertia[i])]
    why = f"; links without mass or inertia: {', '.join(massless)}" if massless else ""
    return (f"the mass matrix is singular{where} (q = {np.round(np.asarray(q), 6).tolist()}), so the "
            f"accelerations are undefined{why}")
