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
from .common import DynamicsError
from .kernels.single import (
    ONE_OK, ONE_SINGULAR, model_view, one_forward, one_mass, one_tau, pack_model, work_size,
)

METHODS = {"lagrange-euler": kernels.METHOD_LE, "newton-euler": kernels.METHOD_NE}


def method_code(method: str) -> int:
    try:
        return METHODS[method]
    except KeyError:
        raise ValueError(f"unknown method {method!r}: use one of {', '.join(METHODS)}") from None


def model_arrays(model: RobotModel) -> kernels.ModelArrays:
    """The kinematic and inertial arrays the kernels read, named: views of the model's packed
    array (:func:`_packed_model`), writable like :func:`drive_arrays` (numba checks writable
    arrays fastest), never written."""
    return _packed_model(model)[2]


def drive_arrays(model: RobotModel) -> kernels.DriveArrays:
    """The drive arrays the kernels read (``kernels.drive_tau``): reflected rotor inertia G²·Jm,
    viscous friction, Coulomb friction while q̇ > 0 and while q̇ < 0 (magnitudes). Fresh writable
    copies, as :func:`no_drives` makes: one array type for the compiled kernels."""
    return kernels.DriveArrays(*(np.array(a, dtype=float) for a in (
        model.reflected_inertia, model.viscous_friction, model.coulomb_pos, model.coulomb_neg)))


def no_drives(n: int) -> kernels.DriveArrays:
    """Drive arrays of n joints without rotor inertia or friction (rigid bodies only)."""
    return kernels.DriveArrays(*(np.zeros(n) for _ in range(4)))


# id(model) -> (a weak reference to it, its arrays packed into one flat array, the ModelArrays viewing it)
_packed: dict = {}
_local = threading.local()  # per thread: {n: flat workspace of work_size(n)}
DEFAULT_GRAVITY = (0.0, 0.0, -9.81)
_DEFAULT_G = np.array(DEFAULT_GRAVITY)


def _packed_model(model: RobotModel) -> tuple:
    """The model's arrays packed for the single-sample kernels (:mod:`.kernels.single`) and their
    named views, made once per model (kept while the model lives)."""
    entry = _packed.get(id(model))
    if entry is None or entry[0]() is not model:
        buf = pack_model(kernels.ModelArrays(model.joint_type, model.parent_T_joint, model.pseudo_inertia,
                                             model.mass, model.com, model.inertia))
        ref = weakref.ref(model, lambda _, key=id(model): _packed.pop(key, None))
        entry = _packed[id(model)] = (ref, buf, model_view(buf, model.n))
    return entry


def _thread_work(n: int) -> np.ndarray:
    """This thread's flat workspace for n joints, made once."""
    try:
        return _local.works[n]
    except AttributeError:
        _local.works = {}
    except KeyError:
        pass
    work = _local.works[n] = np.zeros(work_size(n))
    return work


def _vector(x):
    """``x`` as a writable, aligned, C-contiguous float64 vector (the one type the single-sample
    kernels are compiled for), or None when it is not a vector."""
    x = np.asarray(x, dtype=float)
    if x.ndim != 1:
        return None
    return x if x.flags.carray else np.array(x)


# the single-sample kernels compiled (or loaded) for their one argument type, their compilation
# then disabled: any other argument type raises TypeError at once instead of compiling
_ready: set = set()
_ready_lock = threading.Lock()


def _first_call(kernel, *args):
    """``kernel(*args)`` (the arguments of its type), then its compilation disabled if it was not."""
    if kernel in _ready:
        return kernel(*args)
    with _ready_lock:
        code = kernel(*args)
        if kernel not in _ready:
            kernel.disable_compile()
            _ready.add(kernel)
    return code


def _one(kernel, model: RobotModel, method, xs: tuple, gravity, shape):
    """One sample by the thin path: ``kernel`` (:mod:`.kernels.single`) on ``xs`` (q first) and
    ``gravity`` (None: not an argument) into a fresh array of ``shape``. Arrays of the kernel's
    type go straight in (the kernel checks their lengths and values), others are converted. None
    when the inputs are not one finite sample (the batch path then takes them and says what is
    wrong)."""
    buf = _packed_model(model)[1]
    work = _thread_work(model.n)
    out = np.empty(shape)
    if gravity is not None:
        xs += (_DEFAULT_G if gravity is DEFAULT_GRAVITY else gravity,)
    code = None
    if kernel in _ready:
        try:
            code = kernel(METHODS.get(method, -1), buf, work, *xs, out)
        except TypeError:  # not the kernel's argument types: converted below
            pass
    if code is None:
        xs = tuple(map(_vector, xs))
        if any(x is None for x in xs):
            return None
        code = _first_call(kernel, METHODS.get(method, -1), buf, work, *xs, out)
    if code == ONE_SINGULAR:
        raise DynamicsError(singular_message(model, xs[0]))
    return out if code == ONE_OK else None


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
    model = robot if type(robot) is RobotModel else as_model(robot)
    tau = _one(one_tau, model, method, (q, qd, qdd), gravity, model.n)
    if tau is not None:
        return tau
    (q, s1), (qd, s2), (qdd, s3) = (_batch(model, k, v) for k, v in (("q", q), ("qd", qd), ("qdd", qdd)))
    q, qd, qdd = _broadcast([q, qd, qdd])
    out = np.empty_like(q)
    kernels.batch_tau(method_code(method), model_arrays(model), q, qd, qdd, _gravity(gravity), out)
    return out[0] if (s1 and s2 and s3) else out


def mass_matrix(robot, q, method="lagrange-euler"):
    """Joint-space inertia (mass) matrix D(q), (n, n) or (S, n, n)."""
    model = robot if type(robot) is RobotModel else as_model(robot)
    D = _one(one_mass, model, method, (q,), None, (model.n, model.n))
    if D is not None:
        return D
    q, single = _batch(model, "q", q)
    out = np.empty((q.shape[0], model.n, model.n))
    kernels.batch_mass(method_code(method), model_arrays(model), q, out)
    return out[0] if single else out


def forward_dynamics(robot, q, qd, tau, gravity=DEFAULT_GRAVITY, method="lagrange-euler"):
    """Joint accelerations solving D(q) q̈ = τ − h(q, q̇) − c(q). Raises :class:`DynamicsError`
    where D is singular (a massless chain end, for instance)."""
    model = robot if type(robot) is RobotModel else as_model(robot)
    qdd = _one(one_forward, model, method, (q, qd, tau), gravity, model.n)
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
