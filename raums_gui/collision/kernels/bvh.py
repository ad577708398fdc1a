"""Bounding-sphere trees over the triangles of non-convex meshes, and their searches (compiled).

A tree's nodes and triangles are in its mesh part's frame (m); a mesh part m is placed by
``WT[m]`` (4, 4) world_T_part. The trees of all BVH mesh parts of a world are pooled into one
:class:`BvhPool` (node and triangle indices global to the pool). The searches are branch and
bound: a node pair or node is pruned when a lower bound of its distance is not below the best
distance found so far (``best``, m); a distance at or below :data:`TOUCH` counts as touching.
"""
from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from numba import njit

from .codes import BOX, CAPSULE, CYLINDER, HOT, JIT, MESH_BVH, MESH_CONVEX, SPHERE
from .distance import (box_triangle_distance, sdf, segment_distance_xyz, segment_triangle_distance, to_local, to_world,
                       triangle_triangle_distance)
from .gjk import gjk_distance

TOUCH = 1e-9  # m: a surface distance below this counts as touching

SphereTree = namedtuple("SphereTree", "centre radius left right start count tris half")
SphereTree.__doc__ = """A binary bounding-sphere tree of N nodes over F triangles, mesh frame (m): ``centre`` (N, 3)
and ``radius`` (N,) of each node's sphere, ``left``, ``right`` (N,) its children (-1 at a leaf),
``start``, ``count`` (N,) a leaf's triangles ``tris[start:start + count]`` (count 0 at inner
nodes), ``tris`` (F, 3, 3) the triangles in tree order, ``half`` (N, 3) the half extents of each
node's bounding box (centred on its sphere's centre). Node 0 is the root."""

BvhPool = namedtuple(
    "BvhPool", "node_centre node_radius node_left node_right node_start node_count node_half tris root closed tri_first scratch"
)
BvhPool.__doc__ = """The sphere trees of a world's BVH mesh parts, concatenated: the node arrays and ``tris`` as in
:class:`SphereTree` (indices global to the pool), then per part k (K,): ``root[k]`` its root node
(-1 for other parts), ``closed[k]`` whether its mesh is watertight (has an inside),
``tri_first[k]`` its first triangle; ``scratch``: the index of a scratch convex part of 3
vertices into which single triangles (or points) are loaded for GJK."""


@njit(**JIT)
def build_sphere_tree(tri, leaf_size):
    """A binary bounding-sphere tree over triangles ``tri`` (F, 3, 3), top down: each node's
    triangles split at the median of their centroids along the longest extent. Returns a
    :class:`SphereTree` of N nodes, its triangles reordered so that a leaf's are contiguous."""
    F = tri.shape[0]
    cap = 2 * F + 1  # a binary tree with at most F leaves
    centre = np.empty((cap, 3))
    half = np.empty((cap, 3))
    radius = np.empty(cap)
    left = np.full(cap, -1, dtype=np.int64)
    right = np.full(cap, -1, dtype=np.int64)
    start = np.zeros(cap, dtype=np.int64)
    count = np.zeros(cap, dtype=np.int64)
    cen = np.empty((F, 3))
    for f in range(F):
        for c in range(3):
            cen[f, c] = (tri[f, 0, c] + tri[f, 1, c] + tri[f, 2, c]) / 3.0
    order = np.arange(F)
    stack = np.empty((cap, 3), dtype=np.int64)  # node, begin, end
    n_nodes = 1
    sp = 1
    stack[0, 0], stack[0, 1], stack[0, 2] = 0, 0, F
    while sp > 0:
        sp -= 1
        node, b, e = stack[sp, 0], stack[sp, 1], stack[sp, 2]
        lo = np.full(3, np.inf)
        hi = np.full(3, -np.inf)
        for i in range(b, e):
            f = order[i]
            for v in range(3):
                for c in range(3):
                    lo[c] = min(lo[c], tri[f, v, c])
                    hi[c] = max(hi[c], tri[f, v, c])
        mid_pt = (lo + hi) / 2.0
        r2 = 0.0
        for i in range(b, e):
            f = order[i]
            for v in range(3):
                d = (tri[f, v, 0] - mid_pt[0]) ** 2 + (tri[f, v, 1] - mid_pt[1]) ** 2 + (tri[f, v, 2] - mid_pt[2]) ** 2
                r2 = max(r2, d)
        for c in range(3):  # element by element: an array assignment compiles numba's shape-error text
            centre[node, c] = mid_pt[c]
            half[node, c] = (hi[c] - lo[c]) / 2.0
        radius[node] = math.sqrt(r2) * (1.0 + 1e-12) + 1e-12
        if e - b <= leaf_size:
            start[node] = b
            count[node] = e - b
            continue
        # the longest extent of the centroids
        clo = np.full(3, np.inf)
        chi = np.full(3, -np.inf)
        for i in range(b, e):
            for c in range(3):
                clo[c] = min(clo[c], cen[order[i], c])
                chi[c] = max(chi[c], cen[order[i], c])
        axis = 0
        for c in range(1, 3):
            if chi[c] - clo[c] > chi[axis] - clo[axis]:
                axis = c
        keys = np.empty(e - b)
        for i in range(b, e):
            keys[i - b] = cen[order[i], axis]
        srt = np.argsort(keys, kind="mergesort")
        seg = order[b:e].copy()
        for i in range(e - b):
            order[b + i] = seg[srt[i]]
        m = b + (e - b) // 2
        ln = n_nodes
        rn = n_nodes + 1
        n_nodes += 2
        left[node] = ln
        right[node] = rn
        stack[sp, 0], stack[sp, 1], stack[sp, 2] = ln, b, m
        stack[sp + 1, 0], stack[sp + 1, 1], stack[sp + 1, 2] = rn, m, e
        sp += 2
    return SphereTree(centre[:n_nodes].copy(), radius[:n_nodes].copy(), left[:n_nodes].copy(), right[:n_nodes].copy(),
                      start[:n_nodes].copy(), count[:n_nodes].copy(), tri[order], half[:n_nodes].copy())


@njit(**HOT)
def _load_triangle(tris, t, verts, base):
    """Triangle t's vertices into ``verts[base:base + 3]``."""
    for v in range(3):
        for c in range(3):
            verts[base + v, c] = tris[t, v, c]


@njit(**HOT)
def _sphere_bound(how, M, b0x, b0y, b0z, b1x, b1y, b1z, rb, kb, db0, db1, db2, cx, cy, cz, r):
    """Lower bound of the distance from part b to the ball (c, r) (mesh frame): through b's SSV
    (how 0), or b's exact signed distance function (how 1: boxes, cylinders; M = mesh -> b)."""
    if how == 0:
        return segment_distance_xyz(b0x, b0y, b0z, b1x, b1y, b1z, cx, cy, cz, cx, cy, cz) - r - rb
    x = M[0, 0] * cx + M[0, 1] * cy + M[0, 2] * cz + M[0, 3]
    y = M[1, 0] * cx + M[1, 1] * cy + M[1, 2] * cz + M[1, 3]
    z = M[2, 0] * cx + M[2, 1] * cy + M[2, 2] * cz + M[2, 3]
    return sdf(kb, db0, db1, db2, x, y, z) - r


@njit(**HOT)
def bvh_convex_distance(m, b, best, kind, dims, WT, E, brad, core_r, verts, vstart, adj_start, adj, hint,
                        W, work, keep, keep3, pool, stack, M, tb, br):
    """Least distance between the triangles of BVH mesh part m and convex part b, if below
    ``best`` (else ``best`` is returned): branch and bound over m's sphere tree, nearest child
    first. Per triangle: the exact segment-triangle distance against a sphere's or capsule's
    core; for boxes and cylinders their signed distance to the triangle's bounding ball as a
    bound (convex meshes: the segment-triangle distance to their SSV), then GJK (the triangle
    loaded into the pool's scratch part). Returns <= 0 when they touch. ``M`` (4, 4), ``tb``
    (3, 3) and ``br`` (8,) are scratch space; the part arrays as in :func:`gjk_distance`, ``brad``
    the parts' SSV radii (m), ``core_r`` their core radii (m)."""
    centre, radius, tris, sa = pool.node_centre, pool.node_radius, pool.tris, pool.scratch
    T = WT[m]
    for i in range(4):
        for k in range(4):
            WT[sa, i, k] = T[i, k]
    base = vstart[sa]
    b0x, b0y, b0z = to_local(T, E[b, 0, 0], E[b, 0, 1], E[b, 0, 2])
    b1x, b1y, b1z = to_local(T, E[b, 1, 0], E[b, 1, 1], E[b, 1, 2])
    rb = brad[b]
    kb = kind[b]
    ssv = kb == SPHERE or kb == CAPSULE
    how = 1 if (kb == BOX or kb == CYLINDER) else 0
    if how == 1:  # mesh frame -> b's frame (into the scratch M)
        Tb = WT[b]
        for i in range(3):
            for k in range(3):
                M[i, k] = Tb[0, i] * T[0, k] + Tb[1, i] * T[1, k] + Tb[2, i] * T[2, k]
        M[0, 3], M[1, 3], M[2, 3] = to_local(Tb, T[0, 3], T[1, 3], T[2, 3])
    db0, db1, db2 = dims[b, 0], dims[b, 1], dims[b, 2]
    rt = pool.root[m]
    if _sphere_bound(how, M, b0x, b0y, b0z, b1x, b1y, b1z, rb, kb, db0, db1, db2,
                     centre[rt, 0], centre[rt, 1], centre[rt, 2], radius[rt]) >= best:
        return best
    sp = 1
    stack[0] = rt
    while sp > 0:
        sp -= 1
        nd = stack[sp]
        if pool.node_count[nd] > 0:
            for t in range(pool.node_start[nd], pool.node_start[nd] + pool.node_count[nd]):
                if ssv:
                    d = segment_triangle_distance(b0x, b0y, b0z, b1x, b1y, b1z, tris[t, 0, 0], tris[t, 0, 1], tris[t, 0, 2],
                                                  tris[t, 1, 0], tris[t, 1, 1], tris[t, 1, 2], tris[t, 2, 0], tris[t, 2, 1],
                                                  tris[t, 2, 2]) - rb
                else:
                    if how == 1:
                        cx = (tris[t, 0, 0] + tris[t, 1, 0] + tris[t, 2, 0]) / 3.0
                        cy = (tris[t, 0, 1] + tris[t, 1, 1] + tris[t, 2, 1]) / 3.0
                        cz = (tris[t, 0, 2] + tris[t, 1, 2] + tris[t, 2, 2]) / 3.0
                        rr = 0.0
                        for v in range(3):
                            rr = max(rr, (tris[t, v, 0] - cx) ** 2 + (tris[t, v, 1] - cy) ** 2 + (tris[t, v, 2] - cz) ** 2)
                        lbt = _sphere_bound(1, M, b0x, b0y, b0z, b1x, b1y, b1z, rb, kb, db0, db1, db2, cx, cy, cz, math.sqrt(rr))
                    else:
                        lbt = segment_triangle_distance(b0x, b0y, b0z, b1x, b1y, b1z, tris[t, 0, 0], tris[t, 0, 1],
                                                        tris[t, 0, 2], tris[t, 1, 0], tris[t, 1, 1], tris[t, 1, 2],
                                                        tris[t, 2, 0], tris[t, 2, 1], tris[t, 2, 2]) - rb
                    if lbt >= best:
                        continue
                    if kb == BOX:
                        for v in range(3):
                            x, y, z = tris[t, v, 0], tris[t, v, 1], tris[t, v, 2]
                            tb[v, 0] = M[0, 0] * x + M[0, 1] * y + M[0, 2] * z + M[0, 3]
                            tb[v, 1] = M[1, 0] * x + M[1, 1] * y + M[1, 2] * z + M[1, 3]
                            tb[v, 2] = M[2, 0] * x + M[2, 1] * y + M[2, 2] * z + M[2, 3]
                        d = box_triangle_distance(db0, db1, db2, tb, br)
                    else:
                        _load_triangle(tris, t, verts, base)
                        hint[sa] = base
                        g = gjk_distance(sa, b, kind, dims, WT, E, verts, adj_start, adj, hint, W, work, keep, keep3)
                        d = 0.0 if g < 0.0 else g - core_r[b]
                if d < best:
                    best = d
                    if best <= TOUCH:
                        return min(best, 0.0)
            continue
        # children by their bounds, the nearer searched first
        l, r = pool.node_left[nd], pool.node_right[nd]
        dl = _sphere_bound(how, M, b0x, b0y, b0z, b1x, b1y, b1z, rb, kb, db0, db1, db2,
                           centre[l, 0], centre[l, 1], centre[l, 2], radius[l])
        dr = _sphere_bound(how, M, b0x, b0y, b0z, b1x, b1y, b1z, rb, kb, db0, db1, db2,
                           centre[r, 0], centre[r, 1], centre[r, 2], radius[r])
        if dl > dr:
            l, r = r, l
            dl, dr = dr, dl
        if dr < best:
            stack[sp] = r
            sp += 1
        if dl < best:
            stack[sp] = l
            sp += 1
    return best


@njit(**HOT)
def bvh_bvh_distance(m1, m2, best, pool, WT, stack, t2, R, AR, seed, j):
    """Least distance between the triangles of BVH mesh parts m1 and m2, if below ``best``:
    simultaneous descent of both sphere trees (the larger node split, the nearer child first),
    a node pair pruned by its spheres' gap, then by the gap of its bounding boxes along their
    six face normals (``pool.node_half``: tight where surfaces run parallel, as the links of an
    arm do), exact triangle-triangle distances in m1's frame (``stack`` (N, 2) int, ``t2``,
    ``R`` and ``AR`` (3, 3) scratch).

    ``seed[j]`` holds the closest triangle pair (indices into ``pool.tris``) found for this part
    pair at the previous sample, or -1: along a motion it is usually close to the closest again,
    and its distance, taken first, is a tight bound that prunes most of both trees. The pair
    found now is written back."""
    centre, radius, tris = pool.node_centre, pool.node_radius, pool.tris
    T1 = WT[m1]
    T2 = WT[m2]
    # m2's frame in m1's: R = R1ᵀ R2, p = R1ᵀ (p2 - p1)
    for i in range(3):
        for k in range(3):
            R[i, k] = T1[0, i] * T2[0, k] + T1[1, i] * T2[1, k] + T1[2, i] * T2[2, k]
    px, py, pz = to_local(T1, T2[0, 3], T2[1, 3], T2[2, 3])
    for i in range(3):
        for k in range(3):
            AR[i, k] = abs(R[i, k])
    s1 = seed[j, 0]
    s2 = seed[j, 1]
    if s1 >= 0:
        _triangle_into(tris, s2, R, px, py, pz, t2)
        d = triangle_triangle_distance(tris[s1], t2)
        if d < best:
            best = d
            if best <= TOUCH:
                return 0.0
    sp = 1
    stack[0, 0] = pool.root[m1]
    stack[0, 1] = pool.root[m2]
    while sp > 0:
        sp -= 1
        n1 = stack[sp, 0]
        n2 = stack[sp, 1]
        cx = R[0, 0] * centre[n2, 0] + R[0, 1] * centre[n2, 1] + R[0, 2] * centre[n2, 2] + px
        cy = R[1, 0] * centre[n2, 0] + R[1, 1] * centre[n2, 1] + R[1, 2] * centre[n2, 2] + py
        cz = R[2, 0] * centre[n2, 0] + R[2, 1] * centre[n2, 1] + R[2, 2] * centre[n2, 2] + pz
        lb = math.sqrt((centre[n1, 0] - cx) ** 2 + (centre[n1, 1] - cy) ** 2 + (centre[n1, 2] - cz) ** 2) - radius[n1] - radius[n2]
        if lb >= best:
            continue
        if _box_gap(pool.node_half, n1, n2, cx - centre[n1, 0], cy - centre[n1, 1], cz - centre[n1, 2], R, AR) >= best:
            continue
        leaf1 = pool.node_count[n1] > 0
        leaf2 = pool.node_count[n2] > 0
        if leaf1 and leaf2:
            for i2 in range(pool.node_start[n2], pool.node_start[n2] + pool.node_count[n2]):
                _triangle_into(tris, i2, R, px, py, pz, t2)
                for i1 in range(pool.node_start[n1], pool.node_start[n1] + pool.node_count[n1]):
                    d = triangle_triangle_distance(tris[i1], t2)
                    if d < best:
                        best = d
                        seed[j, 0] = i1
                        seed[j, 1] = i2
                        if best <= TOUCH:
                            return 0.0
        elif leaf2 or (not leaf1 and radius[n1] >= radius[n2]):
            # split n1; the nearer child goes on top (searched first: ``best`` falls sooner)
            a, b = pool.node_left[n1], pool.node_right[n1]
            da = (centre[a, 0] - cx) ** 2 + (centre[a, 1] - cy) ** 2 + (centre[a, 2] - cz) ** 2
            db = (centre[b, 0] - cx) ** 2 + (centre[b, 1] - cy) ** 2 + (centre[b, 2] - cz) ** 2
            if da < db:
                a, b = b, a
            stack[sp, 0] = a
            stack[sp, 1] = n2
            stack[sp + 1, 0] = b
            stack[sp + 1, 1] = n2
            sp += 2
        else:
            a, b = pool.node_left[n2], pool.node_right[n2]
            da = _node_gap_sq(R, px, py, pz, centre, a, centre[n1, 0], centre[n1, 1], centre[n1, 2])
            db = _node_gap_sq(R, px, py, pz, centre, b, centre[n1, 0], centre[n1, 1], centre[n1, 2])
            if da < db:
                a, b = b, a
            stack[sp, 0] = n1
            stack[sp, 1] = a
            stack[sp + 1, 0] = n1
            stack[sp + 1, 1] = b
            sp += 2
    return best


@njit(**HOT)
def _box_gap(node_h, n1, n2, dx, dy, dz, R, AR):
    """A lower bound of the distance between node n1's box (axes of m1's frame) and node n2's
    box (axes the columns of R), their centres ``d`` apart (in m1's frame): the largest gap of
    their projections on the six face normals (separating-axis test)."""
    a0, a1, a2 = node_h[n1, 0], node_h[n1, 1], node_h[n1, 2]
    b0, b1, b2 = node_h[n2, 0], node_h[n2, 1], node_h[n2, 2]
    g = abs(dx) - a0 - (b0 * AR[0, 0] + b1 * AR[0, 1] + b2 * AR[0, 2])
    g = max(g, abs(dy) - a1 - (b0 * AR[1, 0] + b1 * AR[1, 1] + b2 * AR[1, 2]))
    g = max(g, abs(dz) - a2 - (b0 * AR[2, 0] + b1 * AR[2, 1] + b2 * AR[2, 2]))
    for i in range(3):
        proj = abs(dx * R[0, i] + dy * R[1, i] + dz * R[2, i])
        g = max(g, proj - (a0 * AR[0, i] + a1 * AR[1, i] + a2 * AR[2, i]) - node_h[n2, i])
    return g


@njit(**HOT)
def _triangle_into(tris, i, R, px, py, pz, out):
    """Triangle i moved by (R, p) into ``out`` (3, 3)."""
    for v in range(3):
        x, y, z = tris[i, v, 0], tris[i, v, 1], tris[i, v, 2]
        out[v, 0] = R[0, 0] * x + R[0, 1] * y + R[0, 2] * z + px
        out[v, 1] = R[1, 0] * x + R[1, 1] * y + R[1, 2] * z + py
        out[v, 2] = R[2, 0] * x + R[2, 1] * y + R[2, 2] * z + pz


@njit(**HOT)
def _node_gap_sq(R, px, py, pz, centre, n, x, y, z):
    """Squared distance from (x, y, z) to node n's centre, the node in the other mesh's frame."""
    cx = R[0, 0] * centre[n, 0] + R[0, 1] * centre[n, 1] + R[0, 2] * centre[n, 2] + px
    cy = R[1, 0] * centre[n, 0] + R[1, 1] * centre[n, 1] + R[1, 2] * centre[n, 2] + py
    cz = R[2, 0] * centre[n, 0] + R[2, 1] * centre[n, 1] + R[2, 2] * centre[n, 2] + pz
    return (cx - x) ** 2 + (cy - y) ** 2 + (cz - z) ** 2


@njit(**HOT)
def _ray_parity(m, px, py, pz, ux, uy, uz, pool, stack):
    """Crossings of the half line p + t u (t > 0, mesh frame) with mesh m's triangles: (count,
    ambiguous) — ambiguous when it grazes an edge or vertex."""
    centre, radius, tris = pool.node_centre, pool.node_radius, pool.tris
    count = 0
    sp = 1
    stack[0] = pool.root[m]
    while sp > 0:
        sp -= 1
        nd = stack[sp]
        vx, vy, vz = centre[nd, 0] - px, centre[nd, 1] - py, centre[nd, 2] - pz
        tp = max(vx * ux + vy * uy + vz * uz, 0.0)
        ex, ey, ez = vx - tp * ux, vy - tp * uy, vz - tp * uz
        if ex * ex + ey * ey + ez * ez > radius[nd] * radius[nd]:
            continue
        if pool.node_count[nd] == 0:
            stack[sp] = pool.node_left[nd]
            stack[sp + 1] = pool.node_right[nd]
            sp += 2
            continue
        for t in range(pool.node_start[nd], pool.node_start[nd] + pool.node_count[nd]):
            # Moller-Trumbore
            ax, ay, az = tris[t, 0, 0], tris[t, 0, 1], tris[t, 0, 2]
            e1x, e1y, e1z = tris[t, 1, 0] - ax, tris[t, 1, 1] - ay, tris[t, 1, 2] - az
            e2x, e2y, e2z = tris[t, 2, 0] - ax, tris[t, 2, 1] - ay, tris[t, 2, 2] - az
            hx, hy, hz = uy * e2z - uz * e2y, uz * e2x - ux * e2z, ux * e2y - uy * e2x
            det = e1x * hx + e1y * hy + e1z * hz
            scale = math.sqrt((e1x * e1x + e1y * e1y + e1z * e1z) * (e2x * e2x + e2y * e2y + e2z * e2z))
            if abs(det) <= 1e-12 * scale:
                continue  # parallel to the triangle's plane
            inv = 1.0 / det
            sx, sy, sz = px - ax, py - ay, pz - az
            bu = (sx * hx + sy * hy + sz * hz) * inv
            qx, qy, qz = sy * e1z - sz * e1y, sz * e1x - sx * e1z, sx * e1y - sy * e1x
            bv = (ux * qx + uy * qy + uz * qz) * inv
            tt = (e2x * qx + e2y * qy + e2z * qz) * inv
            if tt <= 0.0 or bu < -1e-9 or bv < -1e-9 or bu + bv > 1.0 + 1e-9:
                continue
            if bu < 1e-9 or bv < 1e-9 or bu + bv > 1.0 - 1e-9:
                return count, True
            count += 1
    return count, False


@njit(**HOT)
def bvh_contains(m, px, py, pz, pool, stack):
    """Whether point p (mesh frame) is inside closed mesh m (ray parity, retried on grazes)."""
    count = 0
    for attempt in range(5):
        a = 0.7 + 1.3 * attempt
        ux, uy, uz = math.cos(a) * 0.8, math.sin(a) * 0.8, 0.6 - 0.17 * attempt
        n = math.sqrt(ux * ux + uy * uy + uz * uz)
        count, ambiguous = _ray_parity(m, px, py, pz, ux / n, uy / n, uz / n, pool, stack)
        if not ambiguous:
            break
    return count % 2 == 1


@njit(**HOT)
def part_holds(a, b, kind, dims, WT, E, core_r, verts, vstart, adj_start, adj, hint, W, work, keep, keep3, pool, stack):
    """Whether part a holds a point of part b (so, with no surface crossing, all of b)."""
    # a point of b, world frame
    kb = kind[b]
    if kb == SPHERE or kb == CAPSULE:
        x, y, z = E[b, 0, 0], E[b, 0, 1], E[b, 0, 2]
    elif kb == MESH_BVH:
        t = pool.tri_first[b]
        x, y, z = to_world(WT[b], pool.tris[t, 0, 0], pool.tris[t, 0, 1], pool.tris[t, 0, 2])
    elif kb == MESH_CONVEX:
        i = vstart[b]
        x, y, z = to_world(WT[b], verts[i, 0], verts[i, 1], verts[i, 2])
    else:
        x, y, z = WT[b, 0, 3], WT[b, 1, 3], WT[b, 2, 3]
    ka = kind[a]
    if ka == MESH_BVH:
        if not pool.closed[a]:
            return False
        px, py, pz = to_local(WT[a], x, y, z)
        return bvh_contains(a, px, py, pz, pool, stack)
    # a convex: the point as a degenerate triangle in the scratch part, GJK against a
    sa = pool.scratch
    base = vstart[sa]
    for v in range(3):
        verts[base + v, 0] = x
        verts[base + v, 1] = y
        verts[base + v, 2] = z
    for r in range(4):
        for c in range(4):
            WT[sa, r, c] = 1.0 if r == c else 0.0
    hint[sa] = base
    d = gjk_distance(sa, a, kind, dims, WT, E, verts, adj_start, adj, hint, W, work, keep, keep3)
    return d < 0.0 or d <= core_r[a]
