"""Exact distances between primitives, in closed form or by a convex line search (compiled).

Points, segments and triangles are given by their coordinates (m) in one common frame; a box is
centred at its frame's origin with half extents ``h``, a cylinder centred along its frame's z
axis (radius ``r``, half length ``hl``), and points handed to their signed distance functions
are in that frame (:func:`to_local`, :func:`to_world` move points between frames). Kernels taking
``br`` use it as (8,) scratch space, so they allocate nothing.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .codes import BOX, HOT, JIT

_GOLD = 0.6180339887498949
_SEARCH_TOL = 1e-11  # m along a segment (golden section)


@njit(**JIT)
def clamp01(x):
    """x clamped to [0, 1]."""
    return 0.0 if x < 0.0 else (1.0 if x > 1.0 else x)


@njit(**JIT)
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
        t = clamp01(f / e)
    else:
        c = d1x * rx + d1y * ry + d1z * rz
        if e <= eps:
            t = 0.0
            s = clamp01(-c / a)
        else:
            b = d1x * d2x + d1y * d2y + d1z * d2z
            denom = a * e - b * b
            s = clamp01((b * f - c * e) / denom) if denom > 1e-15 * a * e else 0.0
            t = (b * s + f) / e
            if t < 0.0:
                t = 0.0
                s = clamp01(-c / a)
            elif t > 1.0:
                t = 1.0
                s = clamp01((b - c) / a)
    cx = rx + d1x * s - d2x * t
    cy = ry + d1y * s - d2y * t
    cz = rz + d1z * s - d2z * t
    return math.sqrt(cx * cx + cy * cy + cz * cz)


@njit(**JIT)
def segment_distance(p0, p1, q0, q1):
    """:func:`segment_distance_xyz` on (3,) arrays."""
    return segment_distance_xyz(p0[0], p0[1], p0[2], p1[0], p1[1], p1[2], q0[0], q0[1], q0[2], q1[0], q1[1], q1[2])


@njit(**JIT)
def sdf_box(x, y, z, hx, hy, hz):
    """Exact signed distance from a point to a centred box of half extents (hx, hy, hz)."""
    qx = abs(x) - hx
    qy = abs(y) - hy
    qz = abs(z) - hz
    ox = max(qx, 0.0)
    oy = max(qy, 0.0)
    oz = max(qz, 0.0)
    return math.sqrt(ox * ox + oy * oy + oz * oz) + min(max(qx, max(qy, qz)), 0.0)


@njit(**JIT)
def sdf_cylinder(x, y, z, r, hl):
    """Exact signed distance from a point to a centred cylinder along z (radius r, half length hl)."""
    dr = math.sqrt(x * x + y * y) - r
    dz = abs(z) - hl
    o1 = max(dr, 0.0)
    o2 = max(dz, 0.0)
    return math.sqrt(o1 * o1 + o2 * o2) + min(max(dr, dz), 0.0)


@njit(**JIT)
def sdf(kind, d0, d1, d2, x, y, z):
    """Signed distance from a point to a box (``kind`` BOX, half extents d0..d2) or a cylinder
    (radius d0, half length d1), the point in the body's frame."""
    if kind == BOX:
        return sdf_box(x, y, z, d0, d1, d2)
    return sdf_cylinder(x, y, z, d0, d1)


@njit(**JIT)
def ssv_convex_distance_xyz(p0x, p0y, p0z, p1x, p1y, p1z, radius, kind, d0, d1, d2):
    """``min over the segment [p0, p1] of sdf(p) - radius`` for a box or cylinder (``kind``,
    dims d0..d2) in whose frame p0 and p1 are given: exact piecewise-quadratic for a box that the
    segment does not meet, else a golden-section search (the function is convex)."""
    return ssv_convex_distance(p0x, p0y, p0z, p1x, p1y, p1z, radius, kind, d0, d1, d2, np.empty(8))


@njit(**HOT)
def ssv_convex_distance(p0x, p0y, p0z, p1x, p1y, p1z, radius, kind, d0, d1, d2, br):
    """:func:`ssv_convex_distance_xyz` with ``br`` (8,) scratch space."""
    dx = p1x - p0x
    dy = p1y - p0y
    dz = p1z - p0z
    L = math.sqrt(dx * dx + dy * dy + dz * dz)
    f0 = sdf(kind, d0, d1, d2, p0x, p0y, p0z)
    if L < _SEARCH_TOL:
        return f0 - radius
    if kind == BOX:
        u = segment_box_distance(p0x, p0y, p0z, p1x, p1y, p1z, d0, d1, d2, br)
        if u > 0.0:
            return u - radius
        # the segment meets the box: golden section on the signed distance (the depth)
    f1 = sdf(kind, d0, d1, d2, p1x, p1y, p1z)
    best = min(f0, f1)
    n_it = int(math.log(L / _SEARCH_TOL) / math.log(1.0 / _GOLD)) + 1
    a = 0.0
    b = 1.0
    c = b - _GOLD * (b - a)
    d = a + _GOLD * (b - a)
    fc = sdf(kind, d0, d1, d2, p0x + c * dx, p0y + c * dy, p0z + c * dz)
    fd = sdf(kind, d0, d1, d2, p0x + d * dx, p0y + d * dy, p0z + d * dz)
    for _ in range(n_it):
        if fc < fd:
            b = d
            d = c
            fd = fc
            c = b - _GOLD * (b - a)
            fc = sdf(kind, d0, d1, d2, p0x + c * dx, p0y + c * dy, p0z + c * dz)
        else:
            a = c
            c = d
            fc = fd
            d = a + _GOLD * (b - a)
            fd = sdf(kind, d0, d1, d2, p0x + d * dx, p0y + d * dy, p0z + d * dz)
    best = min(best, min(fc, fd))
    return best - radius


@njit(**JIT)
def segment_box_distance_xyz(p0x, p0y, p0z, p1x, p1y, p1z, hx, hy, hz):
    """Unsigned distance from the segment [p0, p1] to the centred box of half extents h (box
    frame), exactly: the squared distance is a quadratic in the segment parameter between the
    points where the segment crosses the box's slab planes; each piece's minimiser is then
    evaluated with the point-box distance. 0 when the segment meets the box."""
    return segment_box_distance(p0x, p0y, p0z, p1x, p1y, p1z, hx, hy, hz, np.empty(8))


@njit(**HOT)
def segment_box_distance(p0x, p0y, p0z, p1x, p1y, p1z, hx, hy, hz, br):
    """:func:`segment_box_distance_xyz` with ``br`` (8,) scratch space."""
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


@njit(**JIT)
def to_local(T, x, y, z):
    """World point (x, y, z) into the frame placed by T (4, 4)."""
    x -= T[0, 3]
    y -= T[1, 3]
    z -= T[2, 3]
    return (T[0, 0] * x + T[1, 0] * y + T[2, 0] * z, T[0, 1] * x + T[1, 1] * y + T[2, 1] * z,
            T[0, 2] * x + T[1, 2] * y + T[2, 2] * z)


@njit(**JIT)
def to_world(T, x, y, z):
    """Point (x, y, z) of the frame placed by T (4, 4) into the world."""
    return (T[0, 0] * x + T[0, 1] * y + T[0, 2] * z + T[0, 3], T[1, 0] * x + T[1, 1] * y + T[1, 2] * z + T[1, 3],
            T[2, 0] * x + T[2, 1] * y + T[2, 2] * z + T[2, 3])


@njit(**JIT)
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


@njit(**JIT)
def segment_crosses_triangle(p0x, p0y, p0z, p1x, p1y, p1z, ax, ay, az, bx, by, bz, cx, cy, cz):
    """Whether segment p0p1 crosses triangle abc (Moller-Trumbore)."""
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


@njit(**JIT)
def segment_triangle_distance(p0x, p0y, p0z, p1x, p1y, p1z, ax, ay, az, bx, by, bz, cx, cy, cz):
    """Least distance between segment p0p1 and triangle abc (0 when the segment crosses it):
    the least of the end points against the triangle and the segment against the three edges."""
    if segment_crosses_triangle(p0x, p0y, p0z, p1x, p1y, p1z, ax, ay, az, bx, by, bz, cx, cy, cz):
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


@njit(**HOT)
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


@njit(**HOT)
def box_triangle_distance(hx, hy, hz, t, br):
    """Exact distance between the centred box of half extents h and triangle t ((3, 3), box
    frame): 0 when a triangle edge meets the box or a box edge crosses the triangle; else the
    least of the triangle's edges against the box and the box's corners against the triangle
    (the closest features of two convex polytopes are vertex-face or edge-edge pairs)."""
    best = np.inf
    for e in range(3):
        f = (e + 1) % 3
        d = segment_box_distance(t[e, 0], t[e, 1], t[e, 2], t[f, 0], t[f, 1], t[f, 2], hx, hy, hz, br)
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
            if segment_crosses_triangle(x, y, z, x1, y1, z1, t[0, 0], t[0, 1], t[0, 2], t[1, 0], t[1, 1], t[1, 2],
                                         t[2, 0], t[2, 1], t[2, 2]):
                return 0.0
    return best

