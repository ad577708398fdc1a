"""Compiled inner loops (numba, ``nogil``, cached) of the collision sweep.

Every geometry *part* (one shape of a link or of an environment object) carries a bounding
*swept-sphere volume* (SSV): a segment ``bseg`` (two end points, part frame) and a radius
``brad``; the points within ``brad`` of the segment contain the part. For spheres and capsules
the SSV *is* the part (its *core* is the point or segment, its radius the shape's).

Distances computed here, per sample and per part pair (``mode``):

* ``MODE_SSV`` (sphere/capsule pairs): ``|core_a, core_b| - r_a - r_b``, exact and signed.
* ``MODE_A_SSV`` / ``MODE_B_SSV`` (sphere/capsule against box or cylinder):
  ``min_s sdf(p(s)) - r`` over the capsule's core segment ``p(s)``, ``sdf`` the body's exact
  signed distance function. The SDF of a convex body is convex, so along the segment it is a
  convex function of ``s``: a golden-section search finds its minimum (to 1e-11 m). Positive
  values are the exact distance; negative ones are ``-(depth of the core inside the body) - r``,
  a penetration measure whose sign is exact.
* ``MODE_GJK`` (other convex pairs: box, cylinder, convex mesh, with each other or with a
  sphere/capsule core): the GJK distance algorithm on support functions (a convex mesh's
  support by hill climbing on its hull's vertex graph), to 1e-10 m (+1e-10 relative; curved
  cylinders converge more slowly, at most ``_GJK_MAX_IT`` iterations). When the cores overlap
  the pair is flagged for FCL, which gives the penetration depth.
* ``MODE_HULL`` (a non-convex mesh): GJK on the convex hulls gives a lower bound; within the
  cap the pair is flagged for FCL's BVH.
* ``MODE_FCL``: always flagged for FCL (used to cross-check).

Every mode first computes the SSV lower bound; a pair whose bound exceeds the cap keeps it
(flag ``BOUND``).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

SPHERE = 0
CAPSULE = 1
BOX = 2
CYLINDER = 3
MESH_CONVEX = 4  # a convex polytope (a convex mesh, or any mesh's hull in mesh_mode "hull")
MESH_BVH = 5  # a non-convex mesh (FCL BVH; its hull gives bounds)

MODE_SSV = 0
MODE_A_SSV = 1
MODE_B_SSV = 2
MODE_GJK = 3
MODE_HULL = 4
MODE_FCL = 5

EXACT = 0  # value is the distance (signed where cheap)
BOUND = 1  # value is a lower bound above the cap
NEED_FCL = 2  # value is a lower bound (<= cap) that FCL must refine

REVOLUTE = 0

_jit = dict(cache=True, nogil=True)
_GOLD = 0.6180339887498949
_SEARCH_TOL = 1e-11  # m along a segment (golden section)
_GJK_TOL_ABS = 1e-10  # m
_GJK_TOL_REL = 1e-10
_GJK_MAX_IT = 96


# --------------------------------------------------------------------------- small helpers


@njit(**_jit)
def _clamp01(x):
    return 0.0 if x < 0.0 else (1.0 if x > 1.0 else x)


@njit(**_jit)
def segment_distance_xyz(p0x, p0y, p0z, p1x, p1y, p1z, q0x, q0y, q0z, q1x, q1y, q1z):
    """Least distance between segments [p0, p1] and [q0, q1] (Ericson, Real-Time Collision
    Detection, 5.1.9), robust for degenerate (point) segments."""
    d1x = p1x - p0x
    d1y = p1y - p0y
    d1z = p1z - p0z
    d2x = q1x - q0x
    d2y = q1y - q0y
    d2z = q1z - q0z
    rx = p0x - q0x
    ry = p0y - q0y
    rz = p0z - q0z
    a = d1x * d1x + d1y * d1y + d1z * d1z
    e = d2x * d2x + d2y * d2y + d2z * d2z
    f = d2x * rx + d2y * ry + d2z * rz
    eps = 1e-24
    if a <= eps and e <= eps:
        s = 0.0
        t = 0.0
    elif a <= eps:
        s = 0.0
        t = _clamp01(f / e)
    else:
        c = d1x * rx + d1y * ry + d1z * rz
        if e <= eps:
            t = 0.0
            s = _clamp01(-c / a)
        else:
            b = d1x * d2x + d1y * d2y + d1z * d2z
            denom = a * e - b * b
            s = _clamp01((b * f - c * e) / denom) if denom > 1e-15 * a * e else 0.0
            t = (b * s + f) / e
            if t < 0.0:
                t = 0.0
                s = _clamp01(-c / a)
            elif t > 1.0:
                t = 1.0
                s = _clamp01((b - c) / a)
    cx = rx + d1x * s - d2x * t
    cy = ry + d1y * s - d2y * t
    cz = rz + d1z * s - d2z * t
    return math.sqrt(cx * cx + cy * cy + cz * cz)


@njit(**_jit)
def segment_distance(p0, p1, q0, q1):
    """:func:`segment_distance_xyz` on (3,) arrays."""
    return segment_distance_xyz(p0[0], p0[1], p0[2], p1[0], p1[1], p1[2], q0[0], q0[1], q0[2], q1[0], q1[1], q1[2])


@njit(**_jit)
def sdf_box(x, y, z, hx, hy, hz):
    """Exact signed distance from a point to a centred box of half extents (hx, hy, hz)."""
    qx = abs(x) - hx
    qy = abs(y) - hy
    qz = abs(z) - hz
    ox = max(qx, 0.0)
    oy = max(qy, 0.0)
    oz = max(qz, 0.0)
    return math.sqrt(ox * ox + oy * oy + oz * oz) + min(max(qx, max(qy, qz)), 0.0)


@njit(**_jit)
def sdf_cylinder(x, y, z, r, hl):
    """Exact signed distance from a point to a centred cylinder along z (radius r, half length hl)."""
    dr = math.sqrt(x * x + y * y) - r
    dz = abs(z) - hl
    o1 = max(dr, 0.0)
    o2 = max(dz, 0.0)
    return math.sqrt(o1 * o1 + o2 * o2) + min(max(dr, dz), 0.0)


@njit(**_jit)
def _sdf(kind, d0, d1, d2, x, y, z):
    if kind == BOX:
        return sdf_box(x, y, z, d0, d1, d2)
    return sdf_cylinder(x, y, z, d0, d1)


@njit(**_jit)
def ssv_convex_distance_xyz(p0x, p0y, p0z, p1x, p1y, p1z, radius, kind, d0, d1, d2):
    """``min over the segment [p0, p1] of sdf(p) - radius`` for a box or cylinder (``kind``,
    dims d0..d2) in whose frame p0 and p1 are given: exact piecewise-quadratic for a box that the
    segment does not meet, else a golden-section search (the function is convex)."""
    return _ssv_convex(p0x, p0y, p0z, p1x, p1y, p1z, radius, kind, d0, d1, d2, np.empty(8))


@njit(**_jit)
def _ssv_convex(p0x, p0y, p0z, p1x, p1y, p1z, radius, kind, d0, d1, d2, br):
    dx = p1x - p0x
    dy = p1y - p0y
    dz = p1z - p0z
    L = math.sqrt(dx * dx + dy * dy + dz * dz)
    f0 = _sdf(kind, d0, d1, d2, p0x, p0y, p0z)
    if L < _SEARCH_TOL:
        return f0 - radius
    if kind == BOX:
        u = _segment_box(p0x, p0y, p0z, p1x, p1y, p1z, d0, d1, d2, br)
        if u > 0.0:
            return u - radius
        # the segment meets the box: golden section on the signed distance (the depth)
    f1 = _sdf(kind, d0, d1, d2, p1x, p1y, p1z)
    best = min(f0, f1)
    n_it = int(math.log(L / _SEARCH_TOL) / math.log(1.0 / _GOLD)) + 1
    a = 0.0
    b = 1.0
    c = b - _GOLD * (b - a)
    d = a + _GOLD * (b - a)
    fc = _sdf(kind, d0, d1, d2, p0x + c * dx, p0y + c * dy, p0z + c * dz)
    fd = _sdf(kind, d0, d1, d2, p0x + d * dx, p0y + d * dy, p0z + d * dz)
    for _ in range(n_it):
        if fc < fd:
            b = d
            d = c
            fd = fc
            c = b - _GOLD * (b - a)
            fc = _sdf(kind, d0, d1, d2, p0x + c * dx, p0y + c * dy, p0z + c * dz)
        else:
            a = c
            c = d
            fc = fd
            d = a + _GOLD * (b - a)
            fd = _sdf(kind, d0, d1, d2, p0x + d * dx, p0y + d * dy, p0z + d * dz)
    best = min(best, min(fc, fd))
    return best - radius


@njit(**_jit)
def segment_box_distance_xyz(p0x, p0y, p0z, p1x, p1y, p1z, hx, hy, hz):
    """Unsigned distance from the segment [p0, p1] to the centred box of half extents h (box
    frame), exactly: the squared distance is a quadratic in the segment parameter between the
    points where the segment crosses the box's slab planes; each piece's minimiser is then
    evaluated with the point-box distance. 0 when the segment meets the box."""
    return _segment_box(p0x, p0y, p0z, p1x, p1y, p1z, hx, hy, hz, np.empty(8))


@njit(**_jit)
def _segment_box(p0x, p0y, p0z, p1x, p1y, p1z, hx, hy, hz, br):
    d = (p1x - p0x, p1y - p0y, p1z - p0z)
    p = (p0x, p0y, p0z)
    h = (hx, hy, hz)
    nb = 0
    br[nb] = 0.0
    nb += 1
    br[nb] = 1.0
    nb += 1
    for k in range(3):
        if d[k] != 0.0:
            for sg in (-1.0, 1.0):
                sk = (sg * h[k] - p[k]) / d[k]
                if 0.0 < sk < 1.0:
                    br[nb] = sk
                    nb += 1
    # insertion sort
    for i in range(1, nb):
        x = br[i]
        j = i - 1
        while j >= 0 and br[j] > x:
            br[j + 1] = br[j]
            j -= 1
        br[j + 1] = x
    best = np.inf
    for i in range(nb - 1):
        lo = br[i]
        hi = br[i + 1]
        m = 0.5 * (lo + hi)
        A = 0.0
        B = 0.0
        for k in range(3):
            xk = p[k] + m * d[k]
            if xk > h[k]:
                c = p[k] - h[k]
            elif xk < -h[k]:
                c = p[k] + h[k]
            else:
                continue
            A += d[k] * d[k]
            B += 2.0 * d[k] * c
        if A > 0.0:
            sm = -B / (2.0 * A)
            sm = lo if sm < lo else (hi if sm > hi else sm)
        else:
            sm = lo
        for sv in (sm, lo, hi):
            v = sdf_box(p0x + sv * d[0], p0y + sv * d[1], p0z + sv * d[2], hx, hy, hz)
            if v < best:
                best = v
    return best if best > 0.0 else 0.0


@njit(**_jit)
def ssv_convex_distance(p0, p1, radius, kind, dims):
    """:func:`ssv_convex_distance_xyz` on arrays."""
    return ssv_convex_distance_xyz(p0[0], p0[1], p0[2], p1[0], p1[1], p1[2], radius, kind, dims[0], dims[1], dims[2])


@njit(**_jit)
def _affine_mul(A, B, C):
    """C = A @ B for 4x4 rigid transforms."""
    for r in range(3):
        for s in range(4):
            acc = A[r, 0] * B[0, s] + A[r, 1] * B[1, s] + A[r, 2] * B[2, s]
            if s == 3:
                acc += A[r, 3]
            C[r, s] = acc
    C[3, 0] = 0.0
    C[3, 1] = 0.0
    C[3, 2] = 0.0
    C[3, 3] = 1.0


# --------------------------------------------------------------------------- kinematics


@njit(**_jit)
def link_frames(jtype, parent_T_joint, body_T_link, q, out):
    """out[s, i] = world_T_link[i] at q[s]: world_T_body[i] = world_T_body[i-1] @ parent_T_joint[i]
    @ M_z(q[s, i]) (M_z a rotation about or translation along z), then @ body_T_link[i]
    (the frames of :mod:`raums_gui.model.robot`)."""
    S = q.shape[0]
    n = q.shape[1]
    T = np.empty((4, 4))
    A = np.empty((4, 4))
    B = np.empty((4, 4))
    for s in range(S):
        for r in range(4):
            for c in range(4):
                T[r, c] = 1.0 if r == c else 0.0
        for i in range(n):
            P = parent_T_joint[i]
            x = q[s, i]
            if jtype[i] == REVOLUTE:
                co = math.cos(x)
                si = math.sin(x)
                for r in range(3):
                    A[r, 0] = P[r, 0] * co + P[r, 1] * si
                    A[r, 1] = -P[r, 0] * si + P[r, 1] * co
                    A[r, 2] = P[r, 2]
                    A[r, 3] = P[r, 3]
            else:
                for r in range(3):
                    A[r, 0] = P[r, 0]
                    A[r, 1] = P[r, 1]
                    A[r, 2] = P[r, 2]
                    A[r, 3] = P[r, 3] + P[r, 2] * x
            A[3, 0] = 0.0
            A[3, 1] = 0.0
            A[3, 2] = 0.0
            A[3, 3] = 1.0
            _affine_mul(T, A, B)
            T[:, :] = B
            _affine_mul(T, body_T_link[i], out[s, i])


# --------------------------------------------------------------------------- GJK


@njit(**_jit)
def _support(k, kind, dims, WT, E, verts, vstart, adj_start, adj, hint, dx, dy, dz, out):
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


@njit(**_jit)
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


@njit(**_jit)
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
            t = _clamp01(-(px * ex + py * ey + pz * ez) / L2) if L2 > 1e-300 else 0.0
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


@njit(**_jit)
def _compact(W, n, keep):
    m = 0
    for i in range(n):
        if keep[i]:
            if m != i:
                W[m, 0], W[m, 1], W[m, 2] = W[i, 0], W[i, 1], W[i, 2]
            m += 1
    return m


@njit(**_jit)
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


@njit(**_jit)
def gjk_distance(a, b, kind, dims, WT, E, verts, vstart, adj_start, adj, hint, W, work, keep, keep3):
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
    _support(a, kind, dims, WT, E, verts, vstart, adj_start, adj, hint, -dx, -dy, -dz, sa)
    _support(b, kind, dims, WT, E, verts, vstart, adj_start, adj, hint, dx, dy, dz, sb)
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
        _support(a, kind, dims, WT, E, verts, vstart, adj_start, adj, hint, -v[0], -v[1], -v[2], sa)
        _support(b, kind, dims, WT, E, verts, vstart, adj_start, adj, hint, v[0], v[1], v[2], sb)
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


# --------------------------------------------------------------------------- the sweep


@njit(**_jit)
def pair_values(link_T, kind, owner, base_T, dims, bseg, brad, core_r, verts, vstart, adj_start, adj,
                pa, pb, mode, cap, val, flag):
    """Fill ``val`` (S, Q) and ``flag`` (S, Q) for the part pairs (pa[j], pb[j]) at every sample
    (``link_T`` (S, n, 4, 4) world_T_link). ``core_r[k]`` is part k's core radius (the sphere's or
    capsule's radius, else 0). ``flag``: EXACT, BOUND (a lower bound > cap) or NEED_FCL (a lower
    bound <= cap for FCL to refine)."""
    S = link_T.shape[0]
    K = kind.shape[0]
    Q = pa.shape[0]
    WT = np.empty((K, 4, 4))
    E = np.empty((K, 2, 3))
    W = np.empty((4, 3))
    work = np.empty((4, 3))
    keep = np.zeros(4, dtype=np.bool_)
    keep3 = np.zeros(3, dtype=np.bool_)
    br = np.empty(8)
    hint = vstart.copy()
    for k in range(K):
        if hint[k] < 0:
            hint[k] = 0
    for s in range(S):
        for k in range(K):
            if owner[k] >= 0 or s == 0:
                if owner[k] >= 0:
                    _affine_mul(link_T[s, owner[k]], base_T[k], WT[k])
                else:
                    WT[k] = base_T[k]
                T = WT[k]
                for e in range(2):
                    x, y, z = bseg[k, e, 0], bseg[k, e, 1], bseg[k, e, 2]
                    for r in range(3):
                        E[k, e, r] = T[r, 0] * x + T[r, 1] * y + T[r, 2] * z + T[r, 3]
        for j in range(Q):
            a = pa[j]
            b = pb[j]
            lb = segment_distance_xyz(E[a, 0, 0], E[a, 0, 1], E[a, 0, 2], E[a, 1, 0], E[a, 1, 1], E[a, 1, 2],
                                      E[b, 0, 0], E[b, 0, 1], E[b, 0, 2], E[b, 1, 0], E[b, 1, 1], E[b, 1, 2]) - brad[a] - brad[b]
            m = mode[j]
            if m == MODE_SSV:
                val[s, j] = lb
                flag[s, j] = EXACT
                continue
            if lb > cap:
                val[s, j] = lb
                flag[s, j] = BOUND
                continue
            if m == MODE_A_SSV or m == MODE_B_SSV:
                i = a if m == MODE_A_SSV else b
                c = b if m == MODE_A_SSV else a
                T = WT[c]
                x0 = E[i, 0, 0] - T[0, 3]
                y0 = E[i, 0, 1] - T[1, 3]
                z0 = E[i, 0, 2] - T[2, 3]
                x1 = E[i, 1, 0] - T[0, 3]
                y1 = E[i, 1, 1] - T[1, 3]
                z1 = E[i, 1, 2] - T[2, 3]
                val[s, j] = _ssv_convex(
                    T[0, 0] * x0 + T[1, 0] * y0 + T[2, 0] * z0,
                    T[0, 1] * x0 + T[1, 1] * y0 + T[2, 1] * z0,
                    T[0, 2] * x0 + T[1, 2] * y0 + T[2, 2] * z0,
                    T[0, 0] * x1 + T[1, 0] * y1 + T[2, 0] * z1,
                    T[0, 1] * x1 + T[1, 1] * y1 + T[2, 1] * z1,
                    T[0, 2] * x1 + T[1, 2] * y1 + T[2, 2] * z1,
                    brad[i], kind[c], dims[c, 0], dims[c, 1], dims[c, 2], br,
                )
                flag[s, j] = EXACT
                continue
            # a box partner: the other part's SSV against the box itself is a much tighter
            # bound than SSV-SSV for flat boxes (tables, walls)
            for side in range(2):
                c = b if side == 0 else a
                i = a if side == 0 else b
                if kind[c] != BOX:
                    continue
                T = WT[c]
                x0 = E[i, 0, 0] - T[0, 3]
                y0 = E[i, 0, 1] - T[1, 3]
                z0 = E[i, 0, 2] - T[2, 3]
                x1 = E[i, 1, 0] - T[0, 3]
                y1 = E[i, 1, 1] - T[1, 3]
                z1 = E[i, 1, 2] - T[2, 3]
                lb2 = _segment_box(
                    T[0, 0] * x0 + T[1, 0] * y0 + T[2, 0] * z0,
                    T[0, 1] * x0 + T[1, 1] * y0 + T[2, 1] * z0,
                    T[0, 2] * x0 + T[1, 2] * y0 + T[2, 2] * z0,
                    T[0, 0] * x1 + T[1, 0] * y1 + T[2, 0] * z1,
                    T[0, 1] * x1 + T[1, 1] * y1 + T[2, 1] * z1,
                    T[0, 2] * x1 + T[1, 2] * y1 + T[2, 2] * z1,
                    dims[c, 0], dims[c, 1], dims[c, 2], br,
                ) - brad[i]
                if lb2 > lb:
                    lb = lb2
            if lb > cap:
                val[s, j] = lb
                flag[s, j] = BOUND
                continue
            if m == MODE_GJK or m == MODE_HULL:
                d = gjk_distance(a, b, kind, dims, WT, E, verts, vstart, adj_start, adj, hint, W, work, keep, keep3)
                if m == MODE_HULL:
                    # hulls: a lower bound (<= 0 when they overlap); FCL's BVH within the cap
                    h = 0.0 if d < 0.0 else max(d - core_r[a] - core_r[b], lb)
                    val[s, j] = h
                    flag[s, j] = BOUND if h > cap else NEED_FCL
                elif d < 0.0:
                    val[s, j] = min(lb, 0.0)
                    flag[s, j] = NEED_FCL  # cores overlap: FCL gives the depth
                else:
                    val[s, j] = d - core_r[a] - core_r[b]
                    flag[s, j] = EXACT
            else:
                val[s, j] = lb
                flag[s, j] = NEED_FCL


@njit(**_jit)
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
