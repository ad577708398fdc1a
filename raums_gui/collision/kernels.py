"""Compiled inner loops (numba, ``nogil``, cached) of the collision sweep.

Every geometry *part* (one shape of a link or of an environment object) carries a bounding
*swept-sphere volume* (SSV): a segment ``bseg`` (two end points, part frame) and a radius
``brad``; the points within ``brad`` of the segment contain the part. For spheres and capsules
the SSV *is* the part (its *core* is the point or segment, its radius the shape's).

Distances computed here, per sample and per part pair (``mode``):

* ``MODE_SSV`` (sphere/capsule pairs): ``|core_a, core_b| - r_a - r_b``, exact and signed.
* ``MODE_A_SSV`` / ``MODE_B_SSV`` (sphere/capsule against box or cylinder):
  ``min_s sdf(p(s)) - r`` over the capsule's core segment ``p(s)``, ``sdf`` the body's exact
  signed distance function. For a box the core's distance is piecewise quadratic (exact, closed
  form). Otherwise (cylinders, or a core that meets the box) a golden-section search: the SDF of
  a convex body is convex, so along the segment it is a convex function of ``s`` (found to
  1e-11 m). Positive values are the exact distance; negative ones are
  ``-(depth of the core inside the body) - r``, a penetration measure whose sign is exact.
* ``MODE_GJK`` (other convex pairs: box, cylinder, convex mesh, with each other or with a
  sphere/capsule core): the GJK distance algorithm on support functions (a convex mesh's
  support by hill climbing on its hull's vertex graph), to 1e-10 m (+1e-10 relative; curved
  cylinders converge more slowly, at most ``_GJK_MAX_IT`` iterations). When the cores overlap
  the pair is flagged for FCL, which gives the penetration depth.
* ``MODE_HULL`` (a non-convex mesh): GJK on the convex hulls gives a lower bound; within the
  cap a branch-and-bound search over the mesh's bounding-sphere tree with exact per-triangle
  distances (segment-triangle, box-triangle, triangle-triangle; GJK for cylinders and convex
  meshes) and, when the hull overlaps but no triangle is touched, a ray-parity containment test
  for closed meshes.
* ``MODE_FCL``: always flagged for FCL (used to cross-check).

Every mode first computes the SSV lower bound; a pair whose bound exceeds the cap keeps it
(flag ``BOUND``).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..kinematics.frames import affine_mul as _affine_mul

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


_jit = dict(cache=True, nogil=True)
# Hot helpers that allocate nothing: compiled without numba's reference counting, which would
# otherwise cost ~100 ns a call in atomic increments and decrements of their array arguments.
_hot = dict(cache=True, nogil=True, _nrt=False)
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


@njit(**_hot)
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


@njit(**_hot)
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


# --------------------------------------------------------------------------- GJK


@njit(**_hot)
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


@njit(**_hot)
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


@njit(**_hot)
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


@njit(**_hot)
def _compact(W, n, keep):
    m = 0
    for i in range(n):
        if keep[i]:
            if m != i:
                W[m, 0], W[m, 1], W[m, 2] = W[i, 0], W[i, 1], W[i, 2]
            m += 1
    return m


@njit(**_hot)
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


@njit(**_hot)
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


# --------------------------------------------------------------------------- BVH meshes


@njit(**_jit)
def build_sphere_tree(tri, leaf_size):
    """A binary bounding-sphere tree over triangles ``tri`` (F, 3, 3), top down: each node's
    triangles split at the median of their centroids along the longest extent. Returns
    (centre (N, 3), radius (N,), left (N,), right (N,), start (N,), count (N,), order (F,),
    half (N, 3)): node 0 the root; a leaf (count > 0) holds triangles order[start:start + count];
    each node's sphere is centred on its triangles' bounding box, of half extents ``half``."""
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
        centre[node] = mid_pt
        half[node] = (hi - lo) / 2.0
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
    return (centre[:n_nodes].copy(), radius[:n_nodes].copy(), left[:n_nodes].copy(), right[:n_nodes].copy(),
            start[:n_nodes].copy(), count[:n_nodes].copy(), order, half[:n_nodes].copy())


_TOUCH = 1e-9  # m: a surface distance below this counts as touching


@njit(**_hot)
def _load_triangle(tris, t, verts, base):
    for v in range(3):
        for c in range(3):
            verts[base + v, c] = tris[t, v, c]


@njit(**_jit)
def _to_local(T, x, y, z):
    x -= T[0, 3]
    y -= T[1, 3]
    z -= T[2, 3]
    return (T[0, 0] * x + T[1, 0] * y + T[2, 0] * z, T[0, 1] * x + T[1, 1] * y + T[2, 1] * z,
            T[0, 2] * x + T[1, 2] * y + T[2, 2] * z)


@njit(**_jit)
def _to_world(T, x, y, z):
    return (T[0, 0] * x + T[0, 1] * y + T[0, 2] * z + T[0, 3], T[1, 0] * x + T[1, 1] * y + T[1, 2] * z + T[1, 3],
            T[2, 0] * x + T[2, 1] * y + T[2, 2] * z + T[2, 3])


@njit(**_jit)
def point_triangle_sq(px, py, pz, ax, ay, az, bx, by, bz, cx, cy, cz):
    """Squared distance from p to triangle abc (Ericson 5.1.5, scalars only)."""
    abx, aby, abz = bx - ax, by - ay, bz - az
    acx, acy, acz = cx - ax, cy - ay, cz - az
    apx, apy, apz = px - ax, py - ay, pz - az
    d1 = abx * apx + aby * apy + abz * apz
    d2 = acx * apx + acy * apy + acz * apz
    if d1 <= 0.0 and d2 <= 0.0:
        return apx * apx + apy * apy + apz * apz
    bpx, bpy, bpz = px - bx, py - by, pz - bz
    d3 = abx * bpx + aby * bpy + abz * bpz
    d4 = acx * bpx + acy * bpy + acz * bpz
    if d3 >= 0.0 and d4 <= d3:
        return bpx * bpx + bpy * bpy + bpz * bpz
    vc = d1 * d4 - d3 * d2
    if vc <= 0.0 and d1 >= 0.0 and d3 <= 0.0:
        den = d1 - d3
        t = d1 / den if den > 1e-300 else 0.0
        x, y, z = apx - t * abx, apy - t * aby, apz - t * abz
        return x * x + y * y + z * z
    cpx, cpy, cpz = px - cx, py - cy, pz - cz
    d5 = abx * cpx + aby * cpy + abz * cpz
    d6 = acx * cpx + acy * cpy + acz * cpz
    if d6 >= 0.0 and d5 <= d6:
        return cpx * cpx + cpy * cpy + cpz * cpz
    vb = d5 * d2 - d1 * d6
    if vb <= 0.0 and d2 >= 0.0 and d6 <= 0.0:
        den = d2 - d6
        t = d2 / den if den > 1e-300 else 0.0
        x, y, z = apx - t * acx, apy - t * acy, apz - t * acz
        return x * x + y * y + z * z
    va = d3 * d6 - d5 * d4
    if va <= 0.0 and (d4 - d3) >= 0.0 and (d5 - d6) >= 0.0:
        den = (d4 - d3) + (d5 - d6)
        t = (d4 - d3) / den if den > 1e-300 else 0.0
        x, y, z = bpx - t * (cx - bx), bpy - t * (cy - by), bpz - t * (cz - bz)
        return x * x + y * y + z * z
    sm = va + vb + vc
    if not sm > 1e-300:  # degenerate triangle: its edges
        e1 = segment_distance_xyz(px, py, pz, px, py, pz, ax, ay, az, bx, by, bz)
        e2 = segment_distance_xyz(px, py, pz, px, py, pz, bx, by, bz, cx, cy, cz)
        e3 = segment_distance_xyz(px, py, pz, px, py, pz, cx, cy, cz, ax, ay, az)
        m = min(e1, min(e2, e3))
        return m * m
    v = vb / sm
    w = vc / sm
    x, y, z = apx - abx * v - acx * w, apy - aby * v - acy * w, apz - abz * v - acz * w
    return x * x + y * y + z * z


@njit(**_jit)
def _segment_crosses_triangle(p0x, p0y, p0z, p1x, p1y, p1z, ax, ay, az, bx, by, bz, cx, cy, cz):
    dx, dy, dz = p1x - p0x, p1y - p0y, p1z - p0z
    e1x, e1y, e1z = bx - ax, by - ay, bz - az
    e2x, e2y, e2z = cx - ax, cy - ay, cz - az
    hx, hy, hz = dy * e2z - dz * e2y, dz * e2x - dx * e2z, dx * e2y - dy * e2x
    det = e1x * hx + e1y * hy + e1z * hz
    if det == 0.0:
        return False
    inv = 1.0 / det
    sx, sy, sz = p0x - ax, p0y - ay, p0z - az
    u = (sx * hx + sy * hy + sz * hz) * inv
    if u < 0.0 or u > 1.0:
        return False
    qx, qy, qz = sy * e1z - sz * e1y, sz * e1x - sx * e1z, sx * e1y - sy * e1x
    v = (dx * qx + dy * qy + dz * qz) * inv
    if v < 0.0 or u + v > 1.0:
        return False
    t = (e2x * qx + e2y * qy + e2z * qz) * inv
    return 0.0 <= t <= 1.0


@njit(**_jit)
def segment_triangle_distance(p0x, p0y, p0z, p1x, p1y, p1z, ax, ay, az, bx, by, bz, cx, cy, cz):
    """Least distance between segment p0p1 and triangle abc (0 when the segment crosses it):
    the least of the end points against the triangle and the segment against the three edges."""
    if _segment_crosses_triangle(p0x, p0y, p0z, p1x, p1y, p1z, ax, ay, az, bx, by, bz, cx, cy, cz):
        return 0.0
    d = point_triangle_sq(p0x, p0y, p0z, ax, ay, az, bx, by, bz, cx, cy, cz)
    if p1x != p0x or p1y != p0y or p1z != p0z:
        d = min(d, point_triangle_sq(p1x, p1y, p1z, ax, ay, az, bx, by, bz, cx, cy, cz))
        d = math.sqrt(d)
        d = min(d, segment_distance_xyz(p0x, p0y, p0z, p1x, p1y, p1z, ax, ay, az, bx, by, bz))
        d = min(d, segment_distance_xyz(p0x, p0y, p0z, p1x, p1y, p1z, bx, by, bz, cx, cy, cz))
        d = min(d, segment_distance_xyz(p0x, p0y, p0z, p1x, p1y, p1z, cx, cy, cz, ax, ay, az))
        return d
    return math.sqrt(d)


@njit(**_hot)
def triangle_triangle_distance(t1, t2):
    """Least distance between triangles t1, t2 ((3, 3) arrays, one frame): 0 when they cross,
    else the least of each one's edges against the other."""
    best = np.inf
    for side in range(2):
        A = t1 if side == 0 else t2
        B = t2 if side == 0 else t1
        for e in range(3):
            f = (e + 1) % 3
            d = segment_triangle_distance(A[e, 0], A[e, 1], A[e, 2], A[f, 0], A[f, 1], A[f, 2],
                                          B[0, 0], B[0, 1], B[0, 2], B[1, 0], B[1, 1], B[1, 2], B[2, 0], B[2, 1], B[2, 2])
            if d < best:
                best = d
                if best == 0.0:
                    return 0.0
    return best


@njit(**_hot)
def box_triangle_distance(hx, hy, hz, t, br):
    """Exact distance between the centred box of half extents h and triangle t ((3, 3), box
    frame): 0 when a triangle edge meets the box or a box edge crosses the triangle; else the
    least of the triangle's edges against the box and the box's corners against the triangle
    (the closest features of two convex polytopes are vertex-face or edge-edge pairs)."""
    best = np.inf
    for e in range(3):
        f = (e + 1) % 3
        d = _segment_box(t[e, 0], t[e, 1], t[e, 2], t[f, 0], t[f, 1], t[f, 2], hx, hy, hz, br)
        if d < best:
            best = d
    if best <= 0.0:
        return 0.0
    for c in range(8):
        x = hx if c & 1 else -hx
        y = hy if c & 2 else -hy
        z = hz if c & 4 else -hz
        d = point_triangle_sq(x, y, z, t[0, 0], t[0, 1], t[0, 2], t[1, 0], t[1, 1], t[1, 2], t[2, 0], t[2, 1], t[2, 2])
        if d < best * best:
            best = math.sqrt(d)
        # the three box edges from this corner towards +x, +y, +z
        for ax in range(3):
            bit = 1 << ax
            if c & bit:
                continue
            x1 = hx if ax == 0 else x
            y1 = hy if ax == 1 else y
            z1 = hz if ax == 2 else z
            if _segment_crosses_triangle(x, y, z, x1, y1, z1, t[0, 0], t[0, 1], t[0, 2], t[1, 0], t[1, 1], t[1, 2],
                                         t[2, 0], t[2, 1], t[2, 2]):
                return 0.0
    return best


@njit(**_hot)
def _sphere_bound(how, M, b0x, b0y, b0z, b1x, b1y, b1z, rb, kb, db0, db1, db2, cx, cy, cz, r):
    """Lower bound of the distance from part b to the ball (c, r) (mesh frame): through b's SSV
    (how 0), or b's exact signed distance function (how 1: boxes, cylinders; M = mesh -> b)."""
    if how == 0:
        return segment_distance_xyz(b0x, b0y, b0z, b1x, b1y, b1z, cx, cy, cz, cx, cy, cz) - r - rb
    x = M[0, 0] * cx + M[0, 1] * cy + M[0, 2] * cz + M[0, 3]
    y = M[1, 0] * cx + M[1, 1] * cy + M[1, 2] * cz + M[1, 3]
    z = M[2, 0] * cx + M[2, 1] * cy + M[2, 2] * cz + M[2, 3]
    return _sdf(kb, db0, db1, db2, x, y, z) - r


@njit(**_hot)
def bvh_convex_distance(m, b, best, sa, kind, dims, WT, E, brad, core_r, verts, vstart, adj_start, adj, hint,
                        W, work, keep, keep3, node_c, node_r, node_l, node_rc, node_start, node_count, tris, root, stack,
                        M, tb, br):
    """Least distance between the triangles of BVH mesh part m and convex part b, if below
    ``best`` (else ``best`` is returned): branch and bound over m's sphere tree, nearest child
    first. Per triangle: the exact segment-triangle distance against a sphere's or capsule's
    core; for boxes and cylinders their signed distance to the triangle's bounding ball as a
    bound (convex meshes: the segment-triangle distance to their SSV), then GJK (the triangle
    loaded into scratch part ``sa``). Returns <= 0 when they touch. ``M`` (4, 4), ``tb`` (3, 3) and
    ``br`` (8,) are scratch space."""
    T = WT[m]
    for i in range(4):
        for k in range(4):
            WT[sa, i, k] = T[i, k]
    base = vstart[sa]
    b0x, b0y, b0z = _to_local(T, E[b, 0, 0], E[b, 0, 1], E[b, 0, 2])
    b1x, b1y, b1z = _to_local(T, E[b, 1, 0], E[b, 1, 1], E[b, 1, 2])
    rb = brad[b]
    kb = kind[b]
    ssv = kb == SPHERE or kb == CAPSULE
    how = 1 if (kb == BOX or kb == CYLINDER) else 0
    if how == 1:  # mesh frame -> b's frame (into the scratch M)
        Tb = WT[b]
        for i in range(3):
            for k in range(3):
                M[i, k] = Tb[0, i] * T[0, k] + Tb[1, i] * T[1, k] + Tb[2, i] * T[2, k]
        M[0, 3], M[1, 3], M[2, 3] = _to_local(Tb, T[0, 3], T[1, 3], T[2, 3])
    db0, db1, db2 = dims[b, 0], dims[b, 1], dims[b, 2]
    rt = root[m]
    if _sphere_bound(how, M, b0x, b0y, b0z, b1x, b1y, b1z, rb, kb, db0, db1, db2,
                     node_c[rt, 0], node_c[rt, 1], node_c[rt, 2], node_r[rt]) >= best:
        return best
    sp = 1
    stack[0] = rt
    while sp > 0:
        sp -= 1
        nd = stack[sp]
        if node_count[nd] > 0:
            for t in range(node_start[nd], node_start[nd] + node_count[nd]):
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
                        g = gjk_distance(sa, b, kind, dims, WT, E, verts, vstart, adj_start, adj, hint, W, work, keep, keep3)
                        d = 0.0 if g < 0.0 else g - core_r[b]
                if d < best:
                    best = d
                    if best <= _TOUCH:
                        return min(best, 0.0)
            continue
        # children by their bounds, the nearer searched first
        l, r = node_l[nd], node_rc[nd]
        dl = _sphere_bound(how, M, b0x, b0y, b0z, b1x, b1y, b1z, rb, kb, db0, db1, db2,
                           node_c[l, 0], node_c[l, 1], node_c[l, 2], node_r[l])
        dr = _sphere_bound(how, M, b0x, b0y, b0z, b1x, b1y, b1z, rb, kb, db0, db1, db2,
                           node_c[r, 0], node_c[r, 1], node_c[r, 2], node_r[r])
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


@njit(**_hot)
def bvh_bvh_distance(m1, m2, best, node_c, node_r, node_l, node_rc, node_start, node_count, tris, root, WT, stack, t2, R,
                     seed, j, node_h, AR):
    """Least distance between the triangles of BVH mesh parts m1 and m2, if below ``best``:
    simultaneous descent of both sphere trees (the larger node split, the nearer child first),
    a node pair pruned by its spheres' gap, then by the gap of its bounding boxes along their
    six face normals (``node_h``: the boxes' half extents; tight where surfaces run parallel,
    as the links of an arm do), exact triangle-triangle distances in m1's frame (``t2`` (3, 3),
    ``R`` and ``AR`` (3, 3) scratch).

    ``seed[j]`` holds the closest triangle pair (indices into ``tris``) found for this part pair
    at the previous sample, or -1: along a motion it is usually close to the closest again, and
    its distance, taken first, is a tight bound that prunes most of both trees. The pair found
    now is written back."""
    T1 = WT[m1]
    T2 = WT[m2]
    # m2's frame in m1's: R = R1ᵀ R2, p = R1ᵀ (p2 - p1)
    for i in range(3):
        for k in range(3):
            R[i, k] = T1[0, i] * T2[0, k] + T1[1, i] * T2[1, k] + T1[2, i] * T2[2, k]
    px, py, pz = _to_local(T1, T2[0, 3], T2[1, 3], T2[2, 3])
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
            if best <= _TOUCH:
                return 0.0
    sp = 1
    stack[0, 0] = root[m1]
    stack[0, 1] = root[m2]
    while sp > 0:
        sp -= 1
        n1 = stack[sp, 0]
        n2 = stack[sp, 1]
        cx = R[0, 0] * node_c[n2, 0] + R[0, 1] * node_c[n2, 1] + R[0, 2] * node_c[n2, 2] + px
        cy = R[1, 0] * node_c[n2, 0] + R[1, 1] * node_c[n2, 1] + R[1, 2] * node_c[n2, 2] + py
        cz = R[2, 0] * node_c[n2, 0] + R[2, 1] * node_c[n2, 1] + R[2, 2] * node_c[n2, 2] + pz
        lb = math.sqrt((node_c[n1, 0] - cx) ** 2 + (node_c[n1, 1] - cy) ** 2 + (node_c[n1, 2] - cz) ** 2) - node_r[n1] - node_r[n2]
        if lb >= best:
            continue
        if _box_gap(node_h, n1, n2, cx - node_c[n1, 0], cy - node_c[n1, 1], cz - node_c[n1, 2], R, AR) >= best:
            continue
        leaf1 = node_count[n1] > 0
        leaf2 = node_count[n2] > 0
        if leaf1 and leaf2:
            for i2 in range(node_start[n2], node_start[n2] + node_count[n2]):
                _triangle_into(tris, i2, R, px, py, pz, t2)
                for i1 in range(node_start[n1], node_start[n1] + node_count[n1]):
                    d = triangle_triangle_distance(tris[i1], t2)
                    if d < best:
                        best = d
                        seed[j, 0] = i1
                        seed[j, 1] = i2
                        if best <= _TOUCH:
                            return 0.0
        elif leaf2 or (not leaf1 and node_r[n1] >= node_r[n2]):
            # split n1; the nearer child goes on top (searched first: ``best`` falls sooner)
            a, b = node_l[n1], node_rc[n1]
            da = (node_c[a, 0] - cx) ** 2 + (node_c[a, 1] - cy) ** 2 + (node_c[a, 2] - cz) ** 2
            db = (node_c[b, 0] - cx) ** 2 + (node_c[b, 1] - cy) ** 2 + (node_c[b, 2] - cz) ** 2
            if da < db:
                a, b = b, a
            stack[sp, 0] = a
            stack[sp, 1] = n2
            stack[sp + 1, 0] = b
            stack[sp + 1, 1] = n2
            sp += 2
        else:
            a, b = node_l[n2], node_rc[n2]
            da = _node_gap_sq(R, px, py, pz, node_c, a, node_c[n1, 0], node_c[n1, 1], node_c[n1, 2])
            db = _node_gap_sq(R, px, py, pz, node_c, b, node_c[n1, 0], node_c[n1, 1], node_c[n1, 2])
            if da < db:
                a, b = b, a
            stack[sp, 0] = n1
            stack[sp, 1] = a
            stack[sp + 1, 0] = n1
            stack[sp + 1, 1] = b
            sp += 2
    return best


@njit(**_hot)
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


@njit(**_hot)
def _triangle_into(tris, i, R, px, py, pz, out):
    """Triangle i moved by (R, p) into ``out`` (3, 3)."""
    for v in range(3):
        x, y, z = tris[i, v, 0], tris[i, v, 1], tris[i, v, 2]
        out[v, 0] = R[0, 0] * x + R[0, 1] * y + R[0, 2] * z + px
        out[v, 1] = R[1, 0] * x + R[1, 1] * y + R[1, 2] * z + py
        out[v, 2] = R[2, 0] * x + R[2, 1] * y + R[2, 2] * z + pz


@njit(**_hot)
def _node_gap_sq(R, px, py, pz, node_c, n, x, y, z):
    """Squared distance from (x, y, z) to node n's centre, the node in the other mesh's frame."""
    cx = R[0, 0] * node_c[n, 0] + R[0, 1] * node_c[n, 1] + R[0, 2] * node_c[n, 2] + px
    cy = R[1, 0] * node_c[n, 0] + R[1, 1] * node_c[n, 1] + R[1, 2] * node_c[n, 2] + py
    cz = R[2, 0] * node_c[n, 0] + R[2, 1] * node_c[n, 1] + R[2, 2] * node_c[n, 2] + pz
    return (cx - x) ** 2 + (cy - y) ** 2 + (cz - z) ** 2


@njit(**_hot)
def _ray_parity(m, px, py, pz, ux, uy, uz, node_c, node_r, node_l, node_rc, node_start, node_count, tris, root, stack):
    """Crossings of the half line p + t u (t > 0, mesh frame) with mesh m's triangles: (count,
    ambiguous) — ambiguous when it grazes an edge or vertex."""
    count = 0
    sp = 1
    stack[0] = root[m]
    while sp > 0:
        sp -= 1
        nd = stack[sp]
        vx, vy, vz = node_c[nd, 0] - px, node_c[nd, 1] - py, node_c[nd, 2] - pz
        tp = max(vx * ux + vy * uy + vz * uz, 0.0)
        ex, ey, ez = vx - tp * ux, vy - tp * uy, vz - tp * uz
        if ex * ex + ey * ey + ez * ez > node_r[nd] * node_r[nd]:
            continue
        if node_count[nd] == 0:
            stack[sp] = node_l[nd]
            stack[sp + 1] = node_rc[nd]
            sp += 2
            continue
        for t in range(node_start[nd], node_start[nd] + node_count[nd]):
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


@njit(**_hot)
def bvh_contains(m, px, py, pz, node_c, node_r, node_l, node_rc, node_start, node_count, tris, root, stack):
    """Whether point p (mesh frame) is inside closed mesh m (ray parity, retried on grazes)."""
    count = 0
    for attempt in range(5):
        a = 0.7 + 1.3 * attempt
        ux, uy, uz = math.cos(a) * 0.8, math.sin(a) * 0.8, 0.6 - 0.17 * attempt
        n = math.sqrt(ux * ux + uy * uy + uz * uz)
        count, ambiguous = _ray_parity(m, px, py, pz, ux / n, uy / n, uz / n, node_c, node_r, node_l, node_rc,
                                       node_start, node_count, tris, root, stack)
        if not ambiguous:
            break
    return count % 2 == 1


# --------------------------------------------------------------------------- the sweep


@njit(**_jit)
def pair_values(link_T, kind, owner, base_T, dims, bseg, brad, core_r, verts, vstart, adj_start, adj, bvh,
                pa, pb, mode, cap, val, flag, min_only=False):
    """Fill ``val`` (S, Q) and ``flag`` (S, Q) for the part pairs (pa[j], pb[j]) at every sample
    (``link_T`` (S, n, 4, 4) world_T_link). ``core_r[k]`` is part k's core radius (the sphere's or
    capsule's radius, else 0). ``bvh``: the pooled sphere trees of the BVH mesh parts (node
    centre, radius, left, right, start, count, triangles, root per part, closed per part, first
    triangle per part, and two scratch part indices for single triangles). ``flag``: EXACT,
    BOUND (a lower bound > cap) or NEED_FCL (a lower bound <= cap for FCL to refine).

    ``min_only``: only the least distance over the pairs need be exact (and every contact
    found): at each sample the pairs are taken nearest bound first, and a pair is searched only
    up to the least distance found so far — the others get a lower bound above it (BOUND)."""
    node_c, node_r, node_l, node_rc, node_start, node_count, tris, root, closed, tri_first, sa, sb, node_h = bvh
    stack1 = np.empty(node_c.shape[0] + 2, dtype=np.int64)
    stack2 = np.empty((node_c.shape[0] * 2 + 2, 2), dtype=np.int64)
    t2 = np.empty((3, 3))
    M3 = np.empty((3, 3))
    AR = np.empty((3, 3))
    seed = np.full((pa.shape[0], 2), -1, dtype=np.int64)  # per pair: the last closest triangles
    M4 = np.empty((4, 4))
    tb = np.empty((3, 3))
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
    cap_all = cap
    lbs = np.empty(Q)
    order = np.arange(Q)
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
            lbs[j] = segment_distance_xyz(E[a, 0, 0], E[a, 0, 1], E[a, 0, 2], E[a, 1, 0], E[a, 1, 1], E[a, 1, 2],
                                          E[b, 0, 0], E[b, 0, 1], E[b, 0, 2], E[b, 1, 0], E[b, 1, 1], E[b, 1, 2]) - brad[a] - brad[b]
        if min_only:
            order = np.argsort(lbs)
        least = np.inf
        prev = -1
        for jj in range(Q):
            if prev >= 0 and flag[s, prev] != BOUND and val[s, prev] < least:
                least = val[s, prev]  # the previous pair's distance (a contact: <= 0)
            j = order[jj]
            prev = j
            cap = min(cap_all, max(least, 0.0)) if min_only else cap_all
            if cap <= 0.0:
                search = _TOUCH
            elif cap < np.inf:
                search = cap + 1e-9 * (1.0 + cap)
            else:
                search = np.inf
            a = pa[j]
            b = pb[j]
            lb = lbs[j]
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
                    # hulls: a lower bound (<= 0 when they overlap); within the cap the BVH
                    h = 0.0 if d < 0.0 else max(d - core_r[a] - core_r[b], lb)
                    if h > cap:
                        val[s, j] = h
                        flag[s, j] = BOUND
                        continue
                    if kind[a] == MESH_BVH and kind[b] == MESH_BVH:
                        r = bvh_bvh_distance(a, b, search, node_c, node_r, node_l, node_rc, node_start, node_count, tris, root,
                                             WT, stack2, t2, M3, seed, j, node_h, AR)
                    elif kind[a] == MESH_BVH:
                        r = bvh_convex_distance(a, b, search, sa, kind, dims, WT, E, brad, core_r, verts, vstart, adj_start,
                                                adj, hint, W, work, keep, keep3, node_c, node_r, node_l, node_rc,
                                                node_start, node_count, tris, root, stack1, M4, tb, br)
                    else:
                        r = bvh_convex_distance(b, a, search, sa, kind, dims, WT, E, brad, core_r, verts, vstart, adj_start,
                                                adj, hint, W, work, keep, keep3, node_c, node_r, node_l, node_rc,
                                                node_start, node_count, tris, root, stack1, M4, tb, br)
                    if r <= 0.0:
                        val[s, j] = 0.0  # touching (a BVH gives no depth)
                        flag[s, j] = EXACT
                        continue
                    if h <= 0.0 and (_holds(a, b, sa, kind, dims, WT, E, core_r, verts, vstart, adj_start, adj, hint, W, work,
                                            keep, keep3, node_c, node_r, node_l, node_rc, node_start, node_count, tris, root,
                                            closed, tri_first, stack1)
                                     or _holds(b, a, sa, kind, dims, WT, E, core_r, verts, vstart, adj_start, adj, hint, W,
                                               work, keep, keep3, node_c, node_r, node_l, node_rc, node_start, node_count,
                                               tris, root, closed, tri_first, stack1)):
                        val[s, j] = 0.0  # one inside the other, no surface crossing
                        flag[s, j] = EXACT
                    elif r < search:
                        val[s, j] = r
                        flag[s, j] = EXACT
                    else:
                        val[s, j] = max(h, search)
                        flag[s, j] = BOUND
                elif d < 0.0:
                    val[s, j] = min(lb, 0.0)
                    flag[s, j] = NEED_FCL  # cores overlap: FCL gives the depth
                else:
                    val[s, j] = d - core_r[a] - core_r[b]
                    flag[s, j] = EXACT
            else:
                val[s, j] = lb
                flag[s, j] = NEED_FCL


@njit(**_hot)
def _holds(a, b, sa, kind, dims, WT, E, core_r, verts, vstart, adj_start, adj, hint, W, work, keep, keep3,
           node_c, node_r, node_l, node_rc, node_start, node_count, tris, root, closed, tri_first, stack):
    """Whether part a holds a point of part b (so, with no surface crossing, all of b)."""
    # a point of b, world frame
    kb = kind[b]
    if kb == SPHERE or kb == CAPSULE:
        x, y, z = E[b, 0, 0], E[b, 0, 1], E[b, 0, 2]
    elif kb == MESH_BVH:
        t = tri_first[b]
        x, y, z = _to_world(WT[b], tris[t, 0, 0], tris[t, 0, 1], tris[t, 0, 2])
    elif kb == MESH_CONVEX:
        i = vstart[b]
        x, y, z = _to_world(WT[b], verts[i, 0], verts[i, 1], verts[i, 2])
    else:
        x, y, z = WT[b, 0, 3], WT[b, 1, 3], WT[b, 2, 3]
    ka = kind[a]
    if ka == MESH_BVH:
        if not closed[a]:
            return False
        px, py, pz = _to_local(WT[a], x, y, z)
        return bvh_contains(a, px, py, pz, node_c, node_r, node_l, node_rc, node_start, node_count, tris, root, stack)
    # a convex: the point as a degenerate triangle in the scratch part, GJK against a
    base = vstart[sa]
    for v in range(3):
        verts[base + v, 0] = x
        verts[base + v, 1] = y
        verts[base + v, 2] = z
    for r in range(4):
        for c in range(4):
            WT[sa, r, c] = 1.0 if r == c else 0.0
    hint[sa] = base
    d = gjk_distance(sa, a, kind, dims, WT, E, verts, vstart, adj_start, adj, hint, W, work, keep, keep3)
    return d < 0.0 or d <= core_r[a]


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
