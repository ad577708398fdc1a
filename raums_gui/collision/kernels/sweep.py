"""The compiled sweep: every part pair's distance value at every sample, and its reduction.

A world's parts are handed over as one :class:`Parts` (K parts, the last of them the
:class:`~raums_gui.collision.kernels.bvh.BvhPool`'s scratch part); ``link_T`` (S, n, 4, 4) holds
world_T_link per sample. A part's world pose is ``WT[k] = link_T[s, owner[k]] @ base_T[k]``
(``base_T[k]`` world_T_part itself for an environment part, owner -1) and its SSV segment in the
world ``E[k]`` (2, 3). Distances in m; flags as in :mod:`raums_gui.collision.kernels.codes`.
"""
from __future__ import annotations

from collections import namedtuple

import numpy as np
from numba import njit

from ...kinematics.frames import affine_mul
from .bvh import TOUCH, BvhPool, bvh_bvh_distance, bvh_convex_distance, part_holds
from .codes import (BOUND, BOX, EXACT, HOT, JIT, MESH_BVH, MODE_A_SSV, MODE_B_SSV, MODE_GJK, MODE_HULL, MODE_SSV,
                    NEED_FCL)
from .distance import segment_box_distance, segment_distance_xyz, ssv_convex_distance, to_local
from .gjk import gjk_distance

Parts = namedtuple("Parts", "kind owner base_T dims bseg brad core_r verts vstart adj_start adj")
Parts.__doc__ = """The K parts of a world, as arrays: ``kind`` (K,) part kinds; ``owner`` (K,) the link index, -1 for
the environment; ``base_T`` (K, 4, 4) link_T_part (world_T_part when owner is -1); ``dims`` (K, 3)
shape sizes (m: box half extents; cylinder or capsule radius and half length; sphere radius; 0 for meshes);
``bseg`` (K, 2, 3) the SSV segment's end points (part frame, m) and ``brad`` (K,) its radius
(m); ``core_r`` (K,) the core radius (a sphere's or capsule's radius, else 0); ``verts`` the
pooled hull vertices of the mesh parts (part frame, m) from ``vstart[k]`` (-1 for other parts),
their vertex graphs in CSR form (``adj_start``, ``adj``, indices into ``verts``)."""

_Scratch = namedtuple("_Scratch", "hint W work keep keep3 br stack1 stack2 t2 R AR M tb seed")


@njit(**JIT)
def _scratch(parts, pool, Q):
    """Work space of one sweep: GJK's hill-climbing hints and simplex, the BVH searches' stacks
    and matrices, and per part pair the last closest triangle pair (-1: none yet)."""
    hint = parts.vstart.copy()
    for k in range(hint.shape[0]):
        if hint[k] < 0:
            hint[k] = 0
    N = pool.node_centre.shape[0]
    return _Scratch(hint, np.empty((4, 3)), np.empty((4, 3)), np.zeros(4, dtype=np.bool_), np.zeros(3, dtype=np.bool_),
                    np.empty(8), np.empty(N + 2, dtype=np.int64), np.empty((N * 2 + 2, 2), dtype=np.int64), np.empty((3, 3)),
                    np.empty((3, 3)), np.empty((3, 3)), np.empty((4, 4)), np.empty((3, 3)),
                    np.full((Q, 2), -1, dtype=np.int64))


@njit(**JIT)
def _place_parts(s, link_T, parts, WT, E):
    """The parts' world poses ``WT`` and world SSV segments ``E`` at sample s (the environment's
    only at s = 0: they do not move)."""
    owner, base_T, bseg = parts.owner, parts.base_T, parts.bseg
    for k in range(owner.shape[0]):
        if owner[k] >= 0 or s == 0:
            if owner[k] >= 0:
                affine_mul(link_T[s, owner[k]], base_T[k], WT[k])
            else:  # element by element: an array assignment compiles numba's shape-error text (seconds)
                for r in range(4):
                    for c in range(4):
                        WT[k, r, c] = base_T[k, r, c]
            T = WT[k]
            for e in range(2):
                x, y, z = bseg[k, e, 0], bseg[k, e, 1], bseg[k, e, 2]
                for r in range(3):
                    E[k, e, r] = T[r, 0] * x + T[r, 1] * y + T[r, 2] * z + T[r, 3]


@njit(**HOT)
def _ssv_bounds(pa, pb, E, brad, lbs):
    """Per part pair j: the distance of the two SSVs into ``lbs[j]`` (a lower bound, m)."""
    for j in range(pa.shape[0]):
        a = pa[j]
        b = pb[j]
        lbs[j] = segment_distance_xyz(E[a, 0, 0], E[a, 0, 1], E[a, 0, 2], E[a, 1, 0], E[a, 1, 1], E[a, 1, 2],
                                      E[b, 0, 0], E[b, 0, 1], E[b, 0, 2], E[b, 1, 0], E[b, 1, 1], E[b, 1, 2]) - brad[a] - brad[b]


@njit(**HOT)
def _ssv_to_body(i, c, kind, dims, brad, WT, E, br):
    """Part i's SSV (a sphere's or capsule's own shape) against box or cylinder c: exact, signed."""
    T = WT[c]
    x0, y0, z0 = to_local(T, E[i, 0, 0], E[i, 0, 1], E[i, 0, 2])
    x1, y1, z1 = to_local(T, E[i, 1, 0], E[i, 1, 1], E[i, 1, 2])
    return ssv_convex_distance(x0, y0, z0, x1, y1, z1, brad[i], kind[c], dims[c, 0], dims[c, 1], dims[c, 2], br)


@njit(**HOT)
def _box_bound(a, b, lb, kind, dims, brad, WT, E, br):
    """``lb`` raised by a box partner: the other part's SSV against the box itself, a much
    tighter bound than SSV-SSV for flat boxes (tables, walls)."""
    for side in range(2):
        c = b if side == 0 else a
        i = a if side == 0 else b
        if kind[c] != BOX:
            continue
        T = WT[c]
        x0, y0, z0 = to_local(T, E[i, 0, 0], E[i, 0, 1], E[i, 0, 2])
        x1, y1, z1 = to_local(T, E[i, 1, 0], E[i, 1, 1], E[i, 1, 2])
        lb2 = segment_box_distance(x0, y0, z0, x1, y1, z1, dims[c, 0], dims[c, 1], dims[c, 2], br) - brad[i]
        if lb2 > lb:
            lb = lb2
    return lb


@njit(**JIT)
def _hull_value(j, a, b, d, lb, cap, parts, pool, WT, E, sc):
    """(value, flag) of part pair j = (a, b) with a non-convex mesh, given ``d`` the GJK distance
    of their cores (hulls; < 0 when they overlap) and ``lb`` their bound (<= cap): the hulls'
    distance as a bound, within the cap the BVH search, then containment in a closed mesh."""
    h = 0.0 if d < 0.0 else max(d - parts.core_r[a] - parts.core_r[b], lb)
    if h > cap:
        return h, BOUND
    if cap <= 0.0:
        search = TOUCH
    elif cap < np.inf:
        search = cap + 1e-9 * (1.0 + cap)
    else:
        search = np.inf
    kind = parts.kind
    if kind[a] == MESH_BVH and kind[b] == MESH_BVH:
        r = bvh_bvh_distance(a, b, search, pool, WT, sc.stack2, sc.t2, sc.R, sc.AR, sc.seed, j)
    else:
        m, c = (a, b) if kind[a] == MESH_BVH else (b, a)
        r = bvh_convex_distance(m, c, search, kind, parts.dims, WT, E, parts.brad, parts.core_r, parts.verts, parts.vstart,
                                parts.adj_start, parts.adj, sc.hint, sc.W, sc.work, sc.keep, sc.keep3, pool, sc.stack1,
                                sc.M, sc.tb, sc.br)
    if r <= 0.0:
        return 0.0, EXACT  # touching (a BVH gives no depth)
    if h <= 0.0 and (_holds(a, b, parts, pool, WT, E, sc) or _holds(b, a, parts, pool, WT, E, sc)):
        return 0.0, EXACT  # one inside the other, no surface crossing
    if r < search:
        return r, EXACT
    return max(h, search), BOUND


@njit(**JIT)
def _holds(a, b, parts, pool, WT, E, sc):
    """:func:`~raums_gui.collision.kernels.bvh.part_holds` on the sweep's arrays."""
    return part_holds(a, b, parts.kind, parts.dims, WT, E, parts.core_r, parts.verts, parts.vstart, parts.adj_start, parts.adj,
                      sc.hint, sc.W, sc.work, sc.keep, sc.keep3, pool, sc.stack1)


@njit(**JIT)
def pair_values(link_T, parts, pool, pa, pb, mode, cap, val, flag, min_only=False):
    """Fill ``val`` (S, Q) and ``flag`` (S, Q) for the part pairs (pa[j], pb[j]) of ``mode[j]``
    at every sample (``link_T`` (S, n, 4, 4) world_T_link; ``parts`` the fields of a
    :class:`Parts`, ``pool`` those of the :class:`~raums_gui.collision.kernels.bvh.BvhPool` of
    the BVH mesh parts, both as plain tuples: numba types a plain tuple of arrays at each call in
    C, a named tuple in Python, ~5 µs slower). ``flag``: EXACT, BOUND (a lower bound > cap) or
    NEED_FCL (a lower bound <= cap for FCL to refine).

    ``min_only``: only the least distance over the pairs need be exact (and every contact
    found): at each sample the pairs are taken nearest bound first, and a pair is searched only
    up to the least distance found so far — the others get a lower bound above it (BOUND)."""
    parts = Parts(*parts)
    pool = BvhPool(*pool)
    K = parts.kind.shape[0]
    Q = pa.shape[0]
    kind, dims, brad, core_r = parts.kind, parts.dims, parts.brad, parts.core_r
    WT = np.empty((K, 4, 4))
    E = np.empty((K, 2, 3))
    sc = _scratch(parts, pool, Q)
    lbs = np.empty(Q)
    order = np.arange(Q)
    for s in range(link_T.shape[0]):
        _place_parts(s, link_T, parts, WT, E)
        _ssv_bounds(pa, pb, E, brad, lbs)
        if min_only:
            order = np.argsort(lbs)
        least = np.inf
        prev = -1
        for jj in range(Q):
            if prev >= 0 and flag[s, prev] != BOUND and val[s, prev] < least:
                least = val[s, prev]  # the previous pair's distance (a contact: <= 0)
            j = order[jj]
            prev = j
            cap_j = min(cap, max(least, 0.0)) if min_only else cap
            a = pa[j]
            b = pb[j]
            lb = lbs[j]
            m = mode[j]
            if m == MODE_SSV:
                val[s, j], flag[s, j] = lb, EXACT
                continue
            if lb > cap_j:
                val[s, j], flag[s, j] = lb, BOUND
                continue
            if m == MODE_A_SSV:
                val[s, j], flag[s, j] = _ssv_to_body(a, b, kind, dims, brad, WT, E, sc.br), EXACT
                continue
            if m == MODE_B_SSV:
                val[s, j], flag[s, j] = _ssv_to_body(b, a, kind, dims, brad, WT, E, sc.br), EXACT
                continue
            lb = _box_bound(a, b, lb, kind, dims, brad, WT, E, sc.br)
            if lb > cap_j:
                val[s, j], flag[s, j] = lb, BOUND
                continue
            if m != MODE_GJK and m != MODE_HULL:  # MODE_FCL
                val[s, j], flag[s, j] = lb, NEED_FCL
                continue
            d = gjk_distance(a, b, kind, dims, WT, E, parts.verts, parts.adj_start, parts.adj, sc.hint, sc.W, sc.work, sc.keep,
                             sc.keep3)
            if m == MODE_HULL:
                val[s, j], flag[s, j] = _hull_value(j, a, b, d, lb, cap_j, parts, pool, WT, E, sc)
            elif d < 0.0:
                val[s, j], flag[s, j] = min(lb, 0.0), NEED_FCL  # cores overlap: FCL gives the depth
            else:
                val[s, j], flag[s, j] = d - core_r[a] - core_r[b], EXACT


@njit(**JIT)
def reduce_pairs(val, flag, pair_of, P, dist, exact):
    """Per (link, object) pair: the least part-pair value and whether it is exact.

    A pair's least value is exact when the least part pair is exact (a lower bound above the cap
    can never undercut an exact value within it)."""
    S = val.shape[0]
    Q = val.shape[1]
    for s in range(S):
        for p in range(P):
            dist[s, p] = np.inf
            exact[s, p] = True
        for j in range(Q):
            p = pair_of[j]
            v = val[s, j]
            if v < dist[s, p]:
                dist[s, p] = v
                exact[s, p] = flag[s, j] == EXACT
