"""The GJK distance between two convex part cores (compiled).

A part k is placed by ``WT[k]`` (4, 4) world_T_part; a sphere's or capsule's core is its segment
``E[k]`` (2, 3), world frame (m); boxes (half extents ``dims[k]``), cylinders (radius, half
length) and convex meshes (hull vertices ``verts[vstart[k]:]``, part frame, with their vertex
graph in CSR form ``adj_start``, ``adj``) are used whole. ``hint[k]`` is the vertex a mesh's
hill climbing starts from (updated: along a motion the support moves little). Distances to
1e-10 m (+1e-10 relative; curved cylinders converge more slowly, at most ``_GJK_MAX_IT``
iterations).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .codes import BOX, CAPSULE, CYLINDER, HOT, SPHERE
from .distance import clamp01

_GJK_TOL_ABS = 1e-10  # m
_GJK_TOL_REL = 1e-10
_GJK_MAX_IT = 96


@njit(**HOT)
def _support(k, kind, dims, WT, E, verts, adj_start, adj, hint, dx, dy, dz, out):
    """Support point of part k's core (world frame) in world direction d, into out[0:3]."""
    kd = kind[k]
    if kd == SPHERE or kd == CAPSULE:
        e0 = (E[k, 1, 0] - E[k, 0, 0]) * dx + (E[k, 1, 1] - E[k, 0, 1]) * dy + (E[k, 1, 2] - E[k, 0, 2]) * dz
        i = 1 if e0 > 0.0 else 0
        out[0] = E[k, i, 0]
        out[1] = E[k, i, 1]
        out[2] = E[k, i, 2]
        return
    R = WT[k]
    lx = R[0, 0] * dx + R[1, 0] * dy + R[2, 0] * dz
    ly = R[0, 1] * dx + R[1, 1] * dy + R[2, 1] * dz
    lz = R[0, 2] * dx + R[1, 2] * dy + R[2, 2] * dz
    if kd == BOX:
        px = dims[k, 0] if lx > 0.0 else -dims[k, 0]
        py = dims[k, 1] if ly > 0.0 else -dims[k, 1]
        pz = dims[k, 2] if lz > 0.0 else -dims[k, 2]
    elif kd == CYLINDER:
        rho = math.sqrt(lx * lx + ly * ly)
        if rho > 1e-300:
            px = dims[k, 0] * lx / rho
            py = dims[k, 0] * ly / rho
        else:
            px = 0.0
            py = 0.0
        pz = dims[k, 1] if lz > 0.0 else -dims[k, 1]
    else:  # mesh hull: hill climbing on the vertex graph
        i = hint[k]
        best = verts[i, 0] * lx + verts[i, 1] * ly + verts[i, 2] * lz
        while True:
            nxt = -1
            for e in range(adj_start[i], adj_start[i + 1]):
                j = adj[e]
                v = verts[j, 0] * lx + verts[j, 1] * ly + verts[j, 2] * lz
                if v > best:
                    best = v
                    nxt = j
            if nxt < 0:
                break
            i = nxt
        hint[k] = i
        px = verts[i, 0]
        py = verts[i, 1]
        pz = verts[i, 2]
    out[0] = R[0, 0] * px + R[0, 1] * py + R[0, 2] * pz + R[0, 3]
    out[1] = R[1, 0] * px + R[1, 1] * py + R[1, 2] * pz + R[1, 3]
    out[2] = R[2, 0] * px + R[2, 1] * py + R[2, 2] * pz + R[2, 3]


@njit(**HOT)
def _closest_segment(W, v):
    """Simplex W[0], W[1] (W[1] newest): closest point to the origin into v; returns new size."""
    ax, ay, az = W[0, 0], W[0, 1], W[0, 2]
    abx, aby, abz = W[1, 0] - ax, W[1, 1] - ay, W[1, 2] - az
    L2 = abx * abx + aby * aby + abz * abz
    t = -(ax * abx + ay * aby + az * abz) / L2 if L2 > 1e-300 else 1.0
    if t >= 1.0:
        W[0, 0], W[0, 1], W[0, 2] = W[1, 0], W[1, 1], W[1, 2]
        v[0], v[1], v[2] = W[0, 0], W[0, 1], W[0, 2]
        return 1
    if t <= 0.0:
        v[0], v[1], v[2] = ax, ay, az
        return 1
    v[0] = ax + t * abx
    v[1] = ay + t * aby
    v[2] = az + t * abz
    return 2


@njit(**HOT)
def _tri_closest(ax, ay, az, bx, by, bz, cx, cy, cz, v, keep):
    """Closest point of triangle abc to the origin (Ericson 5.1.5) into v; keep[0:3] flags the
    vertices of the supporting feature. Returns the squared distance."""
    abx, aby, abz = bx - ax, by - ay, bz - az
    acx, acy, acz = cx - ax, cy - ay, cz - az
    d1 = -(abx * ax + aby * ay + abz * az)
    d2 = -(acx * ax + acy * ay + acz * az)
    keep[0] = False
    keep[1] = False
    keep[2] = False
    if d1 <= 0.0 and d2 <= 0.0:
        v[0], v[1], v[2] = ax, ay, az
        keep[0] = True
        return ax * ax + ay * ay + az * az
    d3 = -(abx * bx + aby * by + abz * bz)
    d4 = -(acx * bx + acy * by + acz * bz)
    if d3 >= 0.0 and d4 <= d3:
        v[0], v[1], v[2] = bx, by, bz
        keep[1] = True
        return bx * bx + by * by + bz * bz
    vc = d1 * d4 - d3 * d2
    if vc <= 0.0 and d1 >= 0.0 and d3 <= 0.0:
        den = d1 - d3
        t = d1 / den if den > 1e-300 else 0.0
        v[0], v[1], v[2] = ax + t * abx, ay + t * aby, az + t * abz
        keep[0] = True
        keep[1] = True
        return v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
    d5 = -(abx * cx + aby * cy + abz * cz)
    d6 = -(acx * cx + acy * cy + acz * cz)
    if d6 >= 0.0 and d5 <= d6:
        v[0], v[1], v[2] = cx, cy, cz
        keep[2] = True
        return cx * cx + cy * cy + cz * cz
    vb = d5 * d2 - d1 * d6
    if vb <= 0.0 and d2 >= 0.0 and d6 <= 0.0:
        den = d2 - d6
        t = d2 / den if den > 1e-300 else 0.0
        v[0], v[1], v[2] = ax + t * acx, ay + t * acy, az + t * acz
        keep[0] = True
        keep[2] = True
        return v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
    va = d3 * d6 - d5 * d4
    if va <= 0.0 and (d4 - d3) >= 0.0 and (d5 - d6) >= 0.0:
        den = (d4 - d3) + (d5 - d6)
        t = (d4 - d3) / den if den > 1e-300 else 0.0
        v[0], v[1], v[2] = bx + t * (cx - bx), by + t * (cy - by), bz + t * (cz - bz)
        keep[1] = True
        keep[2] = True
        return v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
    s = va + vb + vc
    if not s > 1e-300:  # degenerate (flat) triangle: its best edge
        best = np.inf
        for e in range(3):
            if e == 0:
                px, py, pz, qx, qy, qz = ax, ay, az, bx, by, bz
            elif e == 1:
                px, py, pz, qx, qy, qz = ax, ay, az, cx, cy, cz
            else:
                px, py, pz, qx, qy, qz = bx, by, bz, cx, cy, cz
            ex, ey, ez = qx - px, qy - py, qz - pz
            L2 = ex * ex + ey * ey + ez * ez
            t = clamp01(-(px * ex + py * ey + pz * ez) / L2) if L2 > 1e-300 else 0.0
            x, y, z = px + t * ex, py + t * ey, pz + t * ez
            dd = x * x + y * y + z * z
            if dd < best:
                best = dd
                v[0], v[1], v[2] = x, y, z
                keep[0] = e != 2
                keep[1] = e != 1
                keep[2] = e != 0
        return best
    inv = 1.0 / s
    bv = vb * inv
    bw = vc * inv
    v[0] = ax + abx * bv + acx * bw
    v[1] = ay + aby * bv + acy * bw
    v[2] = az + abz * bv + acz * bw
    keep[0] = True
    keep[1] = True
    keep[2] = True
    return v[0] * v[0] + v[1] * v[1] + v[2] * v[2]


@njit(**HOT)
def _compact(W, n, keep):
    m = 0
    for i in range(n):
        if keep[i]:
            if m != i:
                W[m, 0], W[m, 1], W[m, 2] = W[i, 0], W[i, 1], W[i, 2]
            m += 1
    return m


@njit(**HOT)
def _closest_simplex(W, n, v, keep, keep3, tv):
    """Reduce simplex W[0:n] to the least sub-simplex whose hull holds the point closest to the
    origin, that point into v. Returns the new size, or 4 when the origin is inside."""
    if n == 1:
        v[0], v[1], v[2] = W[0, 0], W[0, 1], W[0, 2]
        return 1
    if n == 2:
        return _closest_segment(W, v)
    if n == 3:
        _tri_closest(W[0, 0], W[0, 1], W[0, 2], W[1, 0], W[1, 1], W[1, 2], W[2, 0], W[2, 1], W[2, 2], v, keep3)
        for i in range(3):
            keep[i] = keep3[i]
        return _compact(W, 3, keep)
    # tetrahedron: faces whose plane separates the origin from the opposite vertex
    best = np.inf
    any_face = False
    for f in range(4):
        # the face of all vertices but f
        if f == 0:
            i0, i1, i2 = 1, 2, 3
        elif f == 1:
            i0, i1, i2 = 0, 2, 3
        elif f == 2:
            i0, i1, i2 = 0, 1, 3
        else:
            i0, i1, i2 = 0, 1, 2
        ax, ay, az = W[i0, 0], W[i0, 1], W[i0, 2]
        ux, uy, uz = W[i1, 0] - ax, W[i1, 1] - ay, W[i1, 2] - az
        wx, wy, wz = W[i2, 0] - ax, W[i2, 1] - ay, W[i2, 2] - az
        nx = uy * wz - uz * wy
        ny = uz * wx - ux * wz
        nz = ux * wy - uy * wx
        so = -(nx * ax + ny * ay + nz * az)
        sd = nx * (W[f, 0] - ax) + ny * (W[f, 1] - ay) + nz * (W[f, 2] - az)
        nn = math.sqrt(nx * nx + ny * ny + nz * nz)
        scale = max(abs(ux), abs(uy), abs(uz), abs(wx), abs(wy), abs(wz), 1e-300)
        degenerate = abs(sd) <= 1e-13 * nn * scale
        if degenerate or so * sd < 0.0:
            any_face = True
            dd = _tri_closest(ax, ay, az, W[i1, 0], W[i1, 1], W[i1, 2], W[i2, 0], W[i2, 1], W[i2, 2], tv, keep3)
            if dd < best:
                best = dd
                v[0], v[1], v[2] = tv[0], tv[1], tv[2]
                for i in range(4):
                    keep[i] = False
                keep[i0] = keep3[0]
                keep[i1] = keep3[1]
                keep[i2] = keep3[2]
    if not any_face:
        v[0], v[1], v[2] = 0.0, 0.0, 0.0
        return 4
    return _compact(W, 4, keep)


@njit(**HOT)
def gjk_distance(a, b, kind, dims, WT, E, verts, adj_start, adj, hint, W, work, keep, keep3):
    """Distance between the cores of convex parts a and b (GJK); -1.0 when they overlap.
    ``W`` (4, 3), ``work`` (4, 3), ``keep`` (4,) and ``keep3`` (3,) bool are scratch space."""
    v = work[0]
    sa = work[1]
    sb = work[2]
    tv = work[3]
    # start from the difference of the frame origins
    dx = WT[a, 0, 3] - WT[b, 0, 3]
    dy = WT[a, 1, 3] - WT[b, 1, 3]
    dz = WT[a, 2, 3] - WT[b, 2, 3]
    if dx * dx + dy * dy + dz * dz < 1e-24:
        dx = 1.0
    _support(a, kind, dims, WT, E, verts, adj_start, adj, hint, -dx, -dy, -dz, sa)
    _support(b, kind, dims, WT, E, verts, adj_start, adj, hint, dx, dy, dz, sb)
    W[0, 0] = sa[0] - sb[0]
    W[0, 1] = sa[1] - sb[1]
    W[0, 2] = sa[2] - sb[2]
    n = 1
    v[0], v[1], v[2] = W[0, 0], W[0, 1], W[0, 2]
    vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
    best = vv
    for _ in range(_GJK_MAX_IT):
        if vv < 1e-24:
            return -1.0
        _support(a, kind, dims, WT, E, verts, adj_start, adj, hint, -v[0], -v[1], -v[2], sa)
        _support(b, kind, dims, WT, E, verts, adj_start, adj, hint, v[0], v[1], v[2], sb)
        wx = sa[0] - sb[0]
        wy = sa[1] - sb[1]
        wz = sa[2] - sb[2]
        vw = v[0] * wx + v[1] * wy + v[2] * wz
        nv = math.sqrt(vv)
        if vv - vw <= _GJK_TOL_REL * vv + _GJK_TOL_ABS * nv:
            return nv
        dup = False
        for i in range(n):
            ex = W[i, 0] - wx
            ey = W[i, 1] - wy
            ez = W[i, 2] - wz
            if ex * ex + ey * ey + ez * ez < 1e-26:
                dup = True
        if dup:
            return nv
        W[n, 0] = wx
        W[n, 1] = wy
        W[n, 2] = wz
        n += 1
        n = _closest_simplex(W, n, v, keep, keep3, tv)
        if n == 4:
            return -1.0
        vv_new = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
        if vv_new >= vv * (1.0 - 1e-15):  # no progress: converged as far as numerics allow
            return math.sqrt(min(vv, vv_new))
        vv = vv_new
        best = vv
    return math.sqrt(best)

