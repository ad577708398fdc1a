"""One sample, one call: τ, the mass matrix or q̈ of a model packed into one flat array.

numba checks the type of every argument on every call, a named tuple of arrays field by field;
for one sample that check would cost more than the dynamics. So the single-sample entry points
(:func:`one_tau`, :func:`one_mass`, :func:`one_forward`, each compiled at its first use) take
few, flat, writable arguments (numba's fast check): the model's arrays packed by
:func:`pack_model` into one float64 array (the joint types stored as int64 bit patterns), and a
flat float64 workspace of :func:`work_size` values, made once per thread and reused. Inside, both
are viewed again as the :class:`ModelArrays` and :class:`Work` the batch kernels read — the batch
callers' ModelArrays are the same layout (:func:`model_view`) — so a single sample runs the very
code of a batch (same results, bit for bit). Frames and units as in :mod:`.batch`.

The views inside are made by :func:`_at` (a pointer into the buffer, ``numba.carray``): no
reference count and no reshape call, about 1 ns each where ``reshape`` costs some 40 ns — with
twenty of them a call, the difference was the larger part of a sample's cost. They live only
during the call, while the caller holds the buffers.
"""
from __future__ import annotations

import numpy as np
from numba import carray, njit, types
from numba.extending import intrinsic

from .batch import forward_sample, rigid_mass, rigid_tau
from .work import JIT, METHOD_LE, METHOD_NE, ModelArrays, Work

# what the entry points return
ONE_OK = 0
ONE_SINGULAR = 1
ONE_NONFINITE = 2
ONE_NOT_ONE = 3  # an input is not one sample of the model (its length, the gravity's, the method)
FLOATS_PER_JOINT = 46  # a packed model's length per joint


def pack_model(model: ModelArrays) -> np.ndarray:
    """The arrays of ``model`` in one flat float64 array of FLOATS_PER_JOINT values a joint: joint
    types (int64 bits), parent_T_joint, pseudo_inertia, mass, com, inertia — the order
    :func:`model_view` and :func:`_model_view` read."""
    n = model.mass.shape[0]
    parts = [model.parent_T_joint, model.pseudo_inertia, model.mass, model.com, model.inertia]
    buf = np.empty(FLOATS_PER_JOINT * n)
    buf[:n].view(np.int64)[:] = model.joint_type
    np.concatenate([np.ravel(p) for p in parts], out=buf[n:])
    return buf


def model_view(buf: np.ndarray, n: int) -> ModelArrays:
    """The :class:`ModelArrays` viewing a packed model ``buf`` (numpy views, for the batch kernels)."""
    o = np.cumsum([n, 16 * n, 16 * n, n, 3 * n, 9 * n])
    return ModelArrays(buf[:n].view(np.int64), buf[o[0]:o[1]].reshape((n, 4, 4)), buf[o[1]:o[2]].reshape((n, 4, 4)),
                       buf[o[2]:o[3]], buf[o[3]:o[4]].reshape((n, 3)), buf[o[4]:o[5]].reshape((n, 3, 3)))


def work_size(n: int) -> int:
    """Length of the flat workspace the entry points read for n joints (the shapes of ``make_work``)."""
    return 4 * 16 * n + 8 * 16 + 5 * 3 * n + 12 * 3 + 3 * n + n * n


def _pointer_at(kind):
    """An intrinsic ``f(buf, offset)``: the address of ``buf[offset]`` as a pointer to ``kind``."""

    @intrinsic
    def at(typingctx, buf, offset):
        def codegen(context, builder, sig, args):
            array = context.make_array(sig.args[0])(context, builder, value=args[0])
            address = builder.gep(array.data, [args[1]])
            return builder.bitcast(address, context.get_value_type(sig.return_type))

        return types.CPointer(kind)(buf, offset), codegen

    return at


_at = _pointer_at(types.float64)
_ints_at = _pointer_at(types.int64)


@njit(**JIT)
def _model_view(buf, n):
    """The :class:`ModelArrays` in a packed model ``buf`` (the layout of :func:`pack_model`)."""
    o = n
    P = carray(_at(buf, o), (n, 4, 4))
    o += 16 * n
    J = carray(_at(buf, o), (n, 4, 4))
    o += 16 * n
    mass = carray(_at(buf, o), n)
    o += n
    com = carray(_at(buf, o), (n, 3))
    o += 3 * n
    inertia = carray(_at(buf, o), (n, 3, 3))
    return ModelArrays(carray(_ints_at(buf, 0), n), P, J, mass, com, inertia)


@njit(**JIT)
def _work_view(buf, n):
    """The :class:`Work` in ``buf``, zero filled once: the fields that must stay zero (the
    external wrenches, ``no_wrench``, ``zero``) are never written."""
    m = 16 * n  # the four (n, 4, 4) blocks, then the (8, 4, 4) scratch
    v = 4 * m + 128  # the five (n, 3) blocks, then the (12, 3) scratch
    s = v + 15 * n + 36  # the (n,) blocks and the (n, n) mass matrix
    return Work(carray(_at(buf, 0), (n, 4, 4)), carray(_at(buf, m), (n, 4, 4)), carray(_at(buf, 2 * m), (n, 4, 4)),
                carray(_at(buf, 4 * m), (8, 4, 4)), carray(_at(buf, 3 * m), (n, 4, 4)),
                carray(_at(buf, v), (n, 3)), carray(_at(buf, v + 3 * n), (n, 3)),
                carray(_at(buf, v + 15 * n), (12, 3)), carray(_at(buf, v + 6 * n), (n, 3)),
                carray(_at(buf, v + 9 * n), (n, 3)), carray(_at(buf, v + 12 * n), (n, 3)),
                carray(_at(buf, s), n), carray(_at(buf, s + n), n), carray(_at(buf, s + 3 * n), (n, n)),
                carray(_at(buf, s + 2 * n), n))


@njit(**JIT)
def _finite(a):
    for v in a:
        if not np.isfinite(v):
            return False
    return True


@njit(**JIT)
def _check(method, model, xs):
    """ONE_OK when every vector of the tuple ``xs`` is one finite sample of the packed ``model``,
    for a known method; else what is wrong."""
    n = model.shape[0] // FLOATS_PER_JOINT
    if method != METHOD_LE and method != METHOD_NE:
        return ONE_NOT_ONE
    for x in xs:
        if x.shape[0] != n:
            return ONE_NOT_ONE
    for x in xs:
        if not _finite(x):
            return ONE_NONFINITE
    return ONE_OK


@njit(**JIT)
def _check_with_gravity(method, model, xs, g):
    """:func:`_check`, and ``g`` one finite gravity vector."""
    if g.shape[0] != 3:
        return ONE_NOT_ONE
    code = _check(method, model, xs)
    return ONE_NONFINITE if code == ONE_OK and not _finite(g) else code


@njit(**JIT)
def one_tau(method, model, work, q, qd, qdd, g, tau):
    """τ (n,) into ``tau`` at one sample (q, qd, qdd (n,) each; gravity ``g`` (3,), world frame,
    m/s²). Returns ONE_OK, or what is wrong with the inputs (nothing computed)."""
    code = _check_with_gravity(method, model, (q, qd, qdd), g)
    if code != ONE_OK:
        return code
    n = q.shape[0]
    wk = _work_view(work, n)
    rigid_tau(method, _model_view(model, n), q, qd, qdd, g, wk.no_wrench, wk.no_wrench, tau, wk)
    return ONE_OK


@njit(**JIT)
def one_mass(method, model, work, q, M):
    """D(q) (n, n) into ``M``. Returns ONE_OK, or what is wrong with the inputs."""
    code = _check(method, model, (q,))
    if code != ONE_OK:
        return code
    n = q.shape[0]
    rigid_mass(method, _model_view(model, n), q, M, _work_view(work, n))
    return ONE_OK


@njit(**JIT)
def one_forward(method, model, work, q, qd, tau, g, qdd):
    """q̈ (n,) into ``qdd`` given τ. Returns ONE_OK, ONE_SINGULAR (a singular mass matrix), or
    what is wrong with the inputs."""
    code = _check_with_gravity(method, model, (q, qd, tau), g)
    if code != ONE_OK:
        return code
    n = q.shape[0]
    if not forward_sample(method, _model_view(model, n), q, qd, tau, g, qdd, _work_view(work, n)):
        return ONE_SINGULAR
    return ONE_OK
