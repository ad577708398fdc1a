"""One sample, one call: τ, the mass matrix or q̈ of a model packed into one flat array.

numba checks the type of every argument on every call, a named tuple of arrays field by field;
for one sample that check would cost more than the dynamics. So the single-sample entry point
takes few, flat, writable arguments (numba's fast check): the model's arrays packed by
:func:`pack_model` into one float64 array (the joint types stored as int64 bit patterns), and a
flat float64 workspace of :func:`work_size` values, made once per thread and reused. Inside, both
are viewed again as the :class:`ModelArrays` and :class:`Work` the batch kernels read — the batch
callers' ModelArrays are the same views (:func:`model_view`) — so a single sample runs the very
code of a batch (same results, bit for bit). Frames and units as in :mod:`.batch`.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from .batch import forward_sample, rigid_mass, rigid_tau
from .work import JIT, ModelArrays, Work

OP_TAU = 0
OP_MASS = 1
OP_FORWARD = 2
# what :func:`one_sample` returns
ONE_OK = 0
ONE_SINGULAR = 1
ONE_NONFINITE = 2


def model_view(buf: np.ndarray, n: int) -> ModelArrays:
    """The :class:`ModelArrays` viewing a packed model ``buf`` (in Python: numpy views)."""
    return _model_view.py_func(buf, n)


def pack_model(model: ModelArrays) -> np.ndarray:
    """The arrays of ``model`` in one flat float64 array: joint types (int64 bits), parent_T_joint,
    pseudo_inertia, mass, com, inertia — the order :func:`_model_view` reads."""
    n = model.mass.shape[0]
    parts = [model.parent_T_joint, model.pseudo_inertia, model.mass, model.com, model.inertia]
    buf = np.empty(n + sum(p.size for p in parts))
    buf[:n].view(np.int64)[:] = model.joint_type
    np.concatenate([np.ravel(p) for p in parts], out=buf[n:])
    return buf


def work_size(n: int) -> int:
    """Length of the flat workspace :func:`one_sample` reads for n joints (the shapes of ``make_work``)."""
    return 4 * 16 * n + 8 * 16 + 5 * 3 * n + 12 * 3 + 3 * n + n * n


@njit(**JIT)
def _model_view(buf, n):
    o = n
    P = buf[o:o + 16 * n].reshape((n, 4, 4))
    o += 16 * n
    J = buf[o:o + 16 * n].reshape((n, 4, 4))
    o += 16 * n
    mass = buf[o:o + n]
    o += n
    com = buf[o:o + 3 * n].reshape((n, 3))
    o += 3 * n
    inertia = buf[o:o + 9 * n].reshape((n, 3, 3))
    return ModelArrays(buf[:n].view(np.int64), P, J, mass, com, inertia)


@njit(**JIT)
def _mats(buf, o, k, n, rows, cols):
    """The k-th (n, rows, cols) block of ``buf`` from offset o."""
    size = n * rows * cols
    return buf[o + k * size:o + (k + 1) * size].reshape((n, rows, cols))


@njit(**JIT)
def _vecs(buf, o, k, n):
    """The k-th (n, 3) block of ``buf`` from offset o."""
    return buf[o + 3 * k * n:o + 3 * (k + 1) * n].reshape((n, 3))


@njit(**JIT)
def _work_view(buf, n):
    """The :class:`Work` in ``buf``, zero filled once: the fields that must stay zero (the
    external wrenches, ``no_wrench``, ``zero``) are never written."""
    o = 64 * n  # after the four (n, 4, 4) blocks
    mat = _mats(buf, o, 0, 8, 4, 4)
    o += 128
    v = o  # the five (n, 3) blocks
    o += 15 * n
    vec = _vecs(buf, o, 0, 12)
    o += 36
    M = buf[o + 3 * n:o + 3 * n + n * n].reshape((n, n))
    return Work(_mats(buf, 0, 0, n, 4, 4), _mats(buf, 0, 1, n, 4, 4), _mats(buf, 0, 2, n, 4, 4), mat,
                _mats(buf, 0, 3, n, 4, 4), _vecs(buf, v, 0, n), _vecs(buf, v, 1, n), vec, _vecs(buf, v, 2, n),
                _vecs(buf, v, 3, n), _vecs(buf, v, 4, n), buf[o:o + n], buf[o + n:o + 2 * n], M,
                buf[o + 2 * n:o + 3 * n])


@njit(**JIT)
def _finite(a):
    for v in a:
        if not np.isfinite(v):
            return False
    return True


@njit(**JIT)
def one_sample(op, method, model, work, q, qd, x, g, out):
    """At one sample (q, qd, x (n,) each; gravity ``g`` (3,), world frame, m/s²): with
    ``op`` OP_TAU, x = q̈ and out (1, n) = τ; OP_MASS, out (n, n) = D(q) (qd, x unread);
    OP_FORWARD, x = τ and out (1, n) = q̈. Returns ONE_OK, ONE_SINGULAR (a singular mass
    matrix) or ONE_NONFINITE (an input is not finite; nothing computed)."""
    n = q.shape[0]
    if not (_finite(q) and _finite(qd) and _finite(x) and _finite(g)):
        return ONE_NONFINITE
    m = _model_view(model, n)
    wk = _work_view(work, n)
    if op == OP_MASS:
        rigid_mass(method, m, q, out, wk)
    elif op == OP_TAU:
        rigid_tau(method, m, q, qd, x, g, wk.no_wrench, wk.no_wrench, out[0], wk)
    elif not forward_sample(method, m, q, qd, x, g, out[0], wk):
        return ONE_SINGULAR
    return ONE_OK
