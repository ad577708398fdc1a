"""Triangle meshes of the primitive shapes, for drawing (numpy only: the 3D view opens without
importing trimesh, which costs about a second and is only needed once mesh files are read).

Every primitive is centred at the origin of its own frame, with its axis along z (cylinder,
capsule; the cone stands with its base disc at z = 0 and its tip at z = height), as the scene's
shapes are. Faces wind counter-clockwise seen from outside (outward normals). Round shapes are
surfaces of revolution: each profile "strip" (a polyline of (r, z) points, outside on its right
as it climbs) is swept about z on its own vertices, so that a cylinder's rims stay sharp under
smooth shading while a capsule or sphere is smooth all over.
"""
from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

SECTIONS = 32  # around the axis
ARC_STEPS = 10  # per quarter circle


def _revolve(strips, sections: int = SECTIONS):
    """(vertices (V,3) float32, faces (F,3) int32) of the profile strips swept about z."""
    phi = np.linspace(0.0, 2.0 * math.pi, sections, endpoint=False)
    c, s = np.cos(phi), np.sin(phi)
    verts, faces, base = [], [], 0
    for strip in strips:
        rz = np.asarray(strip, dtype=float)
        k = len(rz)
        ring = np.empty((k, sections, 3))
        ring[:, :, 0] = rz[:, :1] * c
        ring[:, :, 1] = rz[:, :1] * s
        ring[:, :, 2] = rz[:, 1:2]
        idx = base + np.arange(k * sections).reshape(k, sections)
        nxt = np.roll(idx, -1, axis=1)
        for a in range(k - 1):
            p, p1, q, q1 = idx[a], nxt[a], idx[a + 1], nxt[a + 1]
            if rz[a, 0] > 0.0:  # below a pole ring only one triangle per quad has an area
                faces.append(np.stack([p, p1, q1], axis=1))
            if rz[a + 1, 0] > 0.0:
                faces.append(np.stack([p, q1, q], axis=1))
        verts.append(ring.reshape(-1, 3))
        base += k * sections
    return np.vstack(verts).astype(np.float32), np.vstack(faces).astype(np.int32)


def _arc(r: float, z0: float, a0: float, a1: float):
    """(r, z) points of a circle of radius r about (0, z0), angles a0 -> a1 from the +z axis."""
    t = np.linspace(a0, a1, ARC_STEPS + 1)
    rho = r * np.sin(t)
    rho[np.abs(rho) < 1e-12 * r] = 0.0  # sin(pi) is 1e-16, not 0: the pole must be exact
    return np.stack([rho, z0 + r * np.cos(t)], axis=1)


def box(lx: float, ly: float, lz: float):
    h = np.array([lx, ly, lz], dtype=float) / 2
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float) * h
    # the 6 sides, each as two triangles (corner index = 4·[x>0] + 2·[y>0] + [z>0])
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    faces = [[a, b, c] for a, b, c, _ in quads] + [[a, c, d] for a, _, c, d in quads]
    return corners.astype(np.float32), np.array(faces, dtype=np.int32)


def sphere(r: float):
    return _revolve([_arc(r, 0.0, math.pi, 0.0)])


def cylinder(r: float, length: float):
    h = length / 2
    return _revolve([[(0.0, -h), (r, -h)], [(r, -h), (r, h)], [(r, h), (0.0, h)]])


def capsule(r: float, length: float):
    """A capsule of radius r whose straight part is ``length`` long (total length + 2r)."""
    h = length / 2
    return _revolve([np.vstack([_arc(r, -h, math.pi, math.pi / 2), _arc(r, h, math.pi / 2, 0.0)])])


def cone(r: float, height: float):
    return _revolve([[(0.0, 0.0), (r, 0.0)], [(r, 0.0), (0.0, height)]])


@lru_cache(maxsize=256)
def primitive(kind: str, a: float = 0.0, b: float = 0.0, c: float = 0.0):
    """(vertices float32, faces int32), read-only and cached, of "box" (a, b, c = sizes),
    "sphere" (a = radius), "cylinder" / "capsule" (a = radius, b = length), "cone" (a = base
    radius, b = height)."""
    if kind == "box":
        v, f = box(a, b, c)
    elif kind == "sphere":
        v, f = sphere(a)
    elif kind == "cylinder":
        v, f = cylinder(a, b)
    elif kind == "capsule":
        v, f = capsule(a, b)
    elif kind == "cone":
        v, f = cone(a, b)
    else:
        raise ValueError(f"unknown primitive {kind!r}")
    v.setflags(write=False)
    f.setflags(write=False)
    return v, f
