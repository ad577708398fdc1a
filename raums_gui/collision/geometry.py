"""Scene shapes as collision geometry: FCL objects, bounding volumes, the mesh cache.

A :class:`Part` is one shape of a link or of an environment object: its FCL geometry, its pose in
the owner's frame (link frame or world) and a bounding swept-sphere volume (segment + radius, see
:mod:`raums_gui.collision.kernels`).

Shape conventions (docs/scene-format.md, SHAPE): box ``size`` = full edge lengths; cylinder and capsule along
the local z axis, centred; a capsule's ``length`` is that of its cylindrical part (the distance
between its two cap centres, as in FCL), so its total extent is ``length + 2 radius``; meshes are
read with trimesh (STL, OBJ, PLY, OFF, glTF/GLB, DAE with pycollada), the file relative to the
scene file, vertices multiplied by ``scale``.
"""
from __future__ import annotations

import math
import os
import threading
from dataclasses import dataclass, field
from typing import Optional

import fcl
import numpy as np

from ..model.validation import SceneError
from ..spatial import rotation_z_to, transform
from . import kernels as K


class GeometryError(SceneError):
    """Bad collision geometry: ``place`` in the scene (e.g. ``environment[3].shape.file``) and
    ``problem``. A :class:`~raums_gui.model.validation.SceneError`, so the command line prints
    ``file: place: problem`` and exits with status 2."""

    def __init__(self, place: str, problem: str, file: Optional[str] = None):
        super().__init__(place, problem, file)


MESH_MODES = ("auto", "bvh", "hull")


# --------------------------------------------------------------------------- meshes


@dataclass(eq=False)
class MeshGeometry:
    """A loaded, scaled mesh with its FCL geometries (built once, shared) and its convex hull
    (vertices and vertex graph, for the compiled GJK)."""

    vertices: np.ndarray  # (V, 3), scaled
    faces: np.ndarray  # (F, 3)
    is_convex: bool
    bvh: fcl.BVHModel = field(repr=False)
    hull: fcl.Convex = field(repr=False)  # the convex hull (the mesh itself when convex)
    hull_vertices: np.ndarray = field(repr=False)  # (H, 3)
    hull_adj_start: np.ndarray = field(repr=False)  # (H + 1,) CSR of the hull's vertex graph
    hull_adj: np.ndarray = field(repr=False)

    watertight: bool = False  # closed: it has an inside
    _tree: Optional[tuple] = field(default=None, repr=False)

    @property
    def tree(self):
        """Bounding-sphere tree over the triangles (built on first use, see :func:`sphere_tree`)."""
        if self._tree is None:
            self._tree = sphere_tree(self.vertices, self.faces)
        return self._tree

    @property
    def n_triangles(self) -> int:
        return int(len(self.faces))

    def contains(self, p) -> bool:
        """Whether point ``p`` (mesh frame) is inside this closed mesh (generalised winding
        number; False for an open mesh)."""
        if not self.watertight:
            return False
        return abs(_winding_number(self.vertices, self.faces, np.asarray(p, dtype=float))) > 0.5


LEAF_SIZE = 1


def sphere_tree(V: np.ndarray, F: np.ndarray) -> K.SphereTree:
    """A binary bounding-sphere tree over the triangles of vertices ``V`` (mesh frame, m) and
    faces ``F`` (:class:`raums_gui.collision.kernels.SphereTree`, triangles in tree order)."""
    return K.build_sphere_tree(np.ascontiguousarray(V[F], dtype=float), LEAF_SIZE)


def _winding_number(V, F, p) -> float:
    """Generalised winding number of a triangle mesh about p (Jacobson et al. 2013): ~±1 inside
    a closed mesh, ~0 outside."""
    A = V[F[:, 0]] - p
    B = V[F[:, 1]] - p
    C = V[F[:, 2]] - p
    la = np.sqrt((A * A).sum(1))
    lb = np.sqrt((B * B).sum(1))
    lc = np.sqrt((C * C).sum(1))
    det = (A * np.cross(B, C)).sum(1)
    div = la * lb * lc + (A * B).sum(1) * lc + (A * C).sum(1) * lb + (B * C).sum(1) * la
    return float(2.0 * np.arctan2(det, div).sum() / (4.0 * np.pi))


_MESH_CACHE: dict = {}
_MESH_LOCK = threading.Lock()


def clear_mesh_cache() -> None:
    """Forget every cached mesh, read and derived (they are also re-read when a file's size or
    time changes)."""
    from ..io.meshes import clear_cache

    clear_cache()
    with _MESH_LOCK:
        _MESH_CACHE.clear()


def _convex_geometry(vertices: np.ndarray, faces: np.ndarray):
    flat = np.hstack([np.full((len(faces), 1), 3, dtype=np.int64), faces.astype(np.int64)]).ravel()
    return fcl.Convex(np.ascontiguousarray(vertices, dtype=float), len(faces), flat)


def _bvh_geometry(vertices: np.ndarray, faces: np.ndarray):
    bvh = fcl.BVHModel()
    bvh.beginModel(len(vertices), len(faces))
    bvh.addSubModel(np.ascontiguousarray(vertices, dtype=float), np.ascontiguousarray(faces, dtype=np.int64))
    bvh.endModel()
    return bvh


def _hull(V: np.ndarray):
    """Convex hull (vertices, triangles indexing them) by qhull; joggled for flat meshes (a floor
    plate), whose hull is then a sliver ~1e-11 relative thick. (None, None) when degenerate."""
    from scipy.spatial import ConvexHull

    for options in (None, "QJ"):
        try:
            h = ConvexHull(V, qhull_options=options)
        except Exception:
            continue
        idx = np.asarray(h.vertices, dtype=np.int64)
        remap = np.full(len(V), -1, dtype=np.int64)
        remap[idx] = np.arange(len(idx))
        F = remap[np.asarray(h.simplices, dtype=np.int64)]
        if len(F) >= 4 and (F >= 0).all():
            return np.ascontiguousarray(V[idx]), F
    return None, None


def load_mesh(path: str, scale=(1.0, 1.0, 1.0), place: str = "", file: Optional[str] = None) -> MeshGeometry:
    """The collision geometry of a mesh file, scaled (cached per file and scale; the file itself
    is read through the one shared mesh cache, :func:`raums_gui.io.meshes.load_mesh`).

    Raises :class:`GeometryError` at ``place`` when the file is missing, unreadable or holds no
    triangles.
    """
    import trimesh  # heavy; only when meshes are used

    from ..io.meshes import MeshError
    from ..io.meshes import load_mesh as read_mesh

    if not os.path.isfile(path):
        raise GeometryError(place, f"mesh file not found: {path}", file)
    st = os.stat(path)
    sc = tuple(float(v) for v in scale)
    key = (os.path.realpath(path), st.st_mtime_ns, st.st_size, sc)
    with _MESH_LOCK:
        hit = _MESH_CACHE.get(key)
    if hit is not None:
        return hit
    try:
        raw = read_mesh(path)
    except MeshError as e:
        raise GeometryError(place, str(e), file) from None
    merged = trimesh.Trimesh(np.asarray(raw.vertices, dtype=float) * np.asarray(sc), np.asarray(raw.faces), process=True)
    V = np.ascontiguousarray(merged.vertices, dtype=float)
    F = np.asarray(merged.faces, dtype=np.int64)
    scaled = merged
    if np.prod(np.sign(sc)) < 0:  # a mirroring scale turns the faces inside out
        F = F[:, ::-1].copy()
        scaled = trimesh.Trimesh(V, F, process=False)
    try:
        is_convex = bool(scaled.is_convex)
    except Exception:
        is_convex = False
    HV, HF = _hull(V)
    if HV is None:
        raise GeometryError(place, f"mesh file {path} is degenerate (its vertices span no plane)", file)
    edges = np.unique(np.sort(np.vstack([HF[:, [0, 1]], HF[:, [1, 2]], HF[:, [2, 0]]]), axis=1), axis=0)
    both = np.vstack([edges, edges[:, ::-1]])
    order = np.lexsort((both[:, 1], both[:, 0]))
    both = both[order]
    adj_start = np.searchsorted(both[:, 0], np.arange(len(HV) + 1)).astype(np.int64)
    try:
        watertight = bool(scaled.is_watertight)
    except Exception:
        watertight = False
    geom = MeshGeometry(V, F, is_convex, _bvh_geometry(V, F), _convex_geometry(HV, HF), HV,
                        adj_start, np.ascontiguousarray(both[:, 1]), watertight)
    with _MESH_LOCK:
        _MESH_CACHE[key] = geom
    return geom


# --------------------------------------------------------------------------- bounding volumes


def _ssv_volume(seg_len: float, r: float) -> float:
    """Volume (m³) of a capsule of segment length ``seg_len`` and radius ``r`` (m); inf, not an
    OverflowError, for sizes whose volume exceeds a float."""
    return math.pi * r * r * (seg_len + 4.0 / 3.0 * r)


def bounding_ssv(points: np.ndarray):
    """A small swept-sphere volume (segment end points (2, 3), radius) containing ``points``
    (hence their convex hull): the least-volume of a capsule along each principal axis and a
    sphere about the bounding-box centre."""
    P = np.asarray(points, dtype=float)
    c0 = P.mean(axis=0)
    X = P - c0
    try:
        _, _, Vt = np.linalg.svd(X, full_matrices=False)
        axes = list(Vt)
    except np.linalg.LinAlgError:
        axes = []
    axes += [np.eye(3)[k] for k in range(3)]
    # sphere about the principal-frame box centre
    B = np.array(axes[:3]) if len(axes) >= 6 else np.eye(3)
    Y = X @ B.T
    centre = c0 + ((Y.min(axis=0) + Y.max(axis=0)) / 2) @ B
    r_s = float(np.sqrt(((P - centre) ** 2).sum(axis=1)).max())
    best = (np.array([centre, centre]), r_s, _ssv_volume(0.0, r_s))
    for u in axes:
        u = u / np.linalg.norm(u)
        t = X @ u
        perp = X - np.outer(t, u)
        # centre the line in the perpendicular plane (bounding-box centre there)
        lo, hi = perp.min(axis=0), perp.max(axis=0)
        off = (lo + hi) / 2
        off -= u * (off @ u)
        w = perp - off
        rho = np.sqrt((w**2).sum(axis=1))
        R = float(rho.max())
        slack = np.sqrt(np.maximum(R * R - rho * rho, 0.0))
        a = float((t + slack).min())
        b = float((t - slack).max())
        if a > b:
            a = b = (a + b) / 2
        vol = _ssv_volume(b - a, R)
        if vol < best[2]:
            base = c0 + off
            best = (np.array([base + a * u, base + b * u]), R, vol)
    seg, R, _ = best
    # guard against round-off: grow the radius until every point is inside
    d = _point_segment_distances(P, seg[0], seg[1])
    R = max(R, float(d.max())) * (1 + 1e-12) + 1e-12
    return seg, R


def _point_segment_distances(P, a, b):
    d = b - a
    L2 = float(d @ d)
    if L2 < 1e-30:
        return np.sqrt(((P - a) ** 2).sum(axis=1))
    s = np.clip((P - a) @ d / L2, 0.0, 1.0)
    return np.sqrt(((P - a - np.outer(s, d)) ** 2).sum(axis=1))


# --------------------------------------------------------------------------- parts


@dataclass(eq=False)
class Part:
    """One shape of a link (``link`` >= 0, ``owner_T_part`` in the link frame) or of an
    environment object (``link`` = -1, ``owner_T_part`` in the world)."""

    owner_name: str
    link: int  # link index, or -1 for environment objects
    place: str  # scene place of the shape
    kind: int  # kernels.SPHERE … kernels.MESH_BVH
    dims: np.ndarray  # (3,)
    owner_T_part: np.ndarray  # (4, 4)
    bseg: np.ndarray  # (2, 3) bounding segment, part frame
    brad: float
    geom: object = field(repr=False)  # the FCL geometry of obj (FCL contacts name geometries)
    obj: fcl.CollisionObject = field(repr=False)  # exact geometry
    hull_obj: Optional[fcl.CollisionObject] = field(default=None, repr=False)  # convex hull of a non-convex mesh
    mesh: Optional[MeshGeometry] = field(default=None, repr=False)
    default: bool = False  # a default capsule

    def fcl_objects(self):
        return (self.obj,) if self.hull_obj is None else (self.obj, self.hull_obj)


def _positive(place: str, value, file) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise GeometryError(place, f"expected a number, got {value!r}", file) from None
    if not math.isfinite(v):
        raise GeometryError(place, f"must be finite, got {v}", file)
    if not v > 0:
        raise GeometryError(place, f"must be positive, got {v}", file)
    return v


def _fcl_transform(T: np.ndarray) -> fcl.Transform:
    # the 3x3 form: no quaternion-order trap
    return fcl.Transform(np.ascontiguousarray(T[:3, :3]), np.ascontiguousarray(T[:3, 3]))


def make_part(shape, place: str, owner_name: str, link: int, base_dir: str, file: Optional[str], mesh_mode: str) -> Part:
    """Build the :class:`Part` of a scene :class:`~raums_gui.model.components.Shape`."""
    typ = shape.type
    try:
        origin = shape.origin.matrix()
    except Exception as e:
        raise GeometryError(f"{place}.origin", f"bad pose: {e}", file) from None
    mesh = None
    hull_obj = None
    if typ == "sphere":
        r = _positive(f"{place}.radius", shape.radius, file)
        kind, dims = K.SPHERE, np.array([r, 0.0, 0.0])
        geom = fcl.Sphere(r)
        bseg, brad = np.zeros((2, 3)), r
    elif typ == "capsule":
        r = _positive(f"{place}.radius", shape.radius, file)
        L = shape.length
        if L is None or not isinstance(L, (int, float)) or not math.isfinite(L) or L < 0:
            raise GeometryError(f"{place}.length", f"must be a number not below zero, got {L!r}", file)
        L = float(L)
        kind, dims = K.CAPSULE, np.array([r, L / 2, 0.0])
        geom = fcl.Capsule(r, L) if L > 0 else fcl.Sphere(r)
        bseg, brad = np.array([[0.0, 0.0, -L / 2], [0.0, 0.0, L / 2]]), r
    elif typ == "cylinder":
        r = _positive(f"{place}.radius", shape.radius, file)
        L = _positive(f"{place}.length", shape.length, file)
        kind, dims = K.CYLINDER, np.array([r, L / 2, 0.0])
        geom = fcl.Cylinder(r, L)
        rs = math.hypot(r, L / 2)
        if _ssv_volume(0.0, rs) < _ssv_volume(L, r):
            bseg, brad = np.zeros((2, 3)), rs
        else:
            bseg, brad = np.array([[0.0, 0.0, -L / 2], [0.0, 0.0, L / 2]]), r
    elif typ == "box":
        size = shape.size
        if size is None or len(size) != 3:
            raise GeometryError(f"{place}.size", f"a box needs size [lx, ly, lz], got {size!r}", file)
        h = np.array([_positive(f"{place}.size[{k}]", v, file) for k, v in enumerate(size)]) / 2
        kind, dims = K.BOX, h
        geom = fcl.Box(*(2 * h))
        corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * h
        bseg, brad = bounding_ssv(corners)
    elif typ == "mesh":
        if not shape.file:
            raise GeometryError(f"{place}.file", "a mesh needs a file", file)
        scale = shape.scale if shape.scale is not None else (1.0, 1.0, 1.0)
        if len(scale) != 3:
            raise GeometryError(f"{place}.scale", f"expected 3 numbers, got {scale!r}", file)
        for k, v in enumerate(scale):
            if not isinstance(v, (int, float)) or not math.isfinite(v) or v == 0:
                raise GeometryError(f"{place}.scale[{k}]", f"must be a non-zero number, got {v!r}", file)
        path = shape.file if os.path.isabs(shape.file) else os.path.join(base_dir, shape.file)
        mesh = load_mesh(path, scale, f"{place}.file", file)
        dims = np.zeros(3)
        bseg, brad = bounding_ssv(mesh.hull_vertices)
        if (mesh.is_convex and mesh_mode != "bvh") or mesh_mode == "hull":
            kind, geom = K.MESH_CONVEX, mesh.hull  # exact for a convex mesh
        else:
            kind, geom = K.MESH_BVH, mesh.bvh
            hull_obj = fcl.CollisionObject(mesh.hull, fcl.Transform())
    else:
        raise GeometryError(f"{place}.type", f"unknown shape type {typ!r}", file)
    obj = fcl.CollisionObject(geom, _fcl_transform(origin))
    return Part(owner_name, link, place, kind, dims, origin, np.asarray(bseg, float), float(brad), geom, obj, hull_obj, mesh)


def capsule_part(p0, p1, radius: float, owner_name: str, link: int, place: str) -> Part:
    """A capsule of ``radius`` around the segment p0–p1 (owner frame)."""
    p0 = np.asarray(p0, dtype=float)
    p1 = np.asarray(p1, dtype=float)
    d = p1 - p0
    L = float(np.linalg.norm(d))
    T = transform(rotation_z_to(d / L), (p0 + p1) / 2)
    geom = fcl.Capsule(radius, L)
    obj = fcl.CollisionObject(geom, _fcl_transform(T))
    bseg = np.array([[0.0, 0.0, -L / 2], [0.0, 0.0, L / 2]])
    return Part(owner_name, link, place, K.CAPSULE, np.array([radius, L / 2, 0.0]), T, bseg, float(radius), geom, obj, None, None, True)


def inside(A: Part, TA, B: Part, TB) -> bool:
    """Whether a point of part B (its centre, or a mesh vertex) lies inside part A (both at world
    transforms TA, TB). With no surface crossing (FCL's BVH collide false) that decides whether
    one part holds the other."""
    if TA is None or TB is None:
        return False
    if B.mesh is not None:
        local = B.mesh.vertices[0]
    else:
        local = np.zeros(3)
    pw = TB[:3, :3] @ local + TB[:3, 3]
    p = TA[:3, :3].T @ (pw - TA[:3, 3])  # in A's frame
    if A.mesh is not None:
        if A.kind == K.MESH_CONVEX:  # solid: its hull
            H = A.mesh.hull_vertices
            return abs(_winding_number(H, _hull(H)[1], p)) > 0.5 if len(H) >= 4 else False
        return A.mesh.contains(p)
    if A.kind == K.SPHERE:
        return float(p @ p) <= A.dims[0] ** 2
    if A.kind == K.CAPSULE:
        z = min(max(p[2], -A.dims[1]), A.dims[1])
        return float(p[0] ** 2 + p[1] ** 2 + (p[2] - z) ** 2) <= A.dims[0] ** 2
    if A.kind == K.BOX:
        return K.sdf_box(p[0], p[1], p[2], A.dims[0], A.dims[1], A.dims[2]) <= 0
    if A.kind == K.CYLINDER:
        return K.sdf_cylinder(p[0], p[1], p[2], A.dims[0], A.dims[1]) <= 0
    return False
