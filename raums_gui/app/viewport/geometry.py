"""The 3D view's geometry, free of Qt and OpenGL (numpy only): what is drawn where.

Shapes are placed in their parent frame (a link's frame, or an environment object's pose) at
their ``origin``; a link without shapes is a stick figure along :func:`link_segments`. The
camera arithmetic takes the view's ``clip_T_world`` (projection @ view, 4 x 4, world
coordinates to clip coordinates) as a numpy array. Lengths in m, angles in rad unless a name
says degrees.
"""
from __future__ import annotations

import math
from typing import Optional

import numpy as np

from ...io.meshes import DISPLAY_MAX_FACES, cached_display_mesh, resolve_shape_file
from ...model.components import Link, Shape
from ...spatial import inverse, rotation_z_to, transform
from .primitives import primitive


# --------------------------------------------------------------------------------------------
# shapes


def mesh_key(shape: Shape, scene_path: Optional[str]) -> tuple:
    """The display-mesh key of a mesh shape: (absolute path, scale (3,), face budget)."""
    scale = shape.scale if shape.scale is not None else (1.0, 1.0, 1.0)
    return (resolve_shape_file(shape.file, scene_path), tuple(float(v) for v in scale), int(DISPLAY_MAX_FACES))


def drawn_shapes(link: Link, collision: bool = False) -> list:
    """The shapes the 3D view draws for a link: its visual shapes (CAD meshes, say) when it has
    some, else — or with ``collision`` — the collision shapes."""
    return list(link.shapes) if collision or not link.visual_shapes else list(link.visual_shapes)


def shape_geometry(shape: Shape, scene_path: Optional[str]):
    """(vertices, faces) of a scene shape in its own frame (before its ``origin``); a mesh from
    the shared cache, None while it has not been read (never read here, on the GUI thread)."""
    t = shape.type
    if t == "box":
        sx, sy, sz = (float(x) for x in shape.size)
        return primitive("box", sx, sy, sz)
    if t == "sphere":
        return primitive("sphere", float(shape.radius))
    if t in ("cylinder", "capsule"):
        return primitive(t, float(shape.radius), float(shape.length))
    if t == "mesh":
        return cached_display_mesh(*mesh_key(shape, scene_path))
    raise ValueError(f"unknown shape type {t!r}")


def shape_bounding_sphere(shape: Shape, scene_path: Optional[str] = None):
    """A bounding sphere (centre (3,) in the shape's parent frame, radius) of a shape; None for
    a mesh not read yet. A shape whose sizes are not numbers has radius 0 at its origin."""
    o = shape.origin.matrix() if shape.origin is not None else np.eye(4)
    t = shape.type
    try:
        if t == "box":
            r = 0.5 * float(np.linalg.norm(shape.size))
        elif t == "sphere":
            r = float(shape.radius)
        elif t in ("cylinder", "capsule"):
            half = 0.5 * float(shape.length) + (float(shape.radius) if t == "capsule" else 0.0)
            r = math.hypot(half, float(shape.radius))
        else:
            geometry = shape_geometry(shape, scene_path)
            if geometry is None:
                return None
            v = geometry[0]
            lo, hi = v.min(axis=0), v.max(axis=0)
            c = 0.5 * (lo + hi)
            return (o @ np.append(c, 1.0))[:3], 0.5 * float(np.linalg.norm(hi - lo))
    except Exception:
        r = 0.0
    return o[:3, 3].copy(), r


def arrow_geometry(kind: str, length: float, radius: float):
    """(vertices float32, faces int32) of an arrow along +z from 0 to ``length``: a shaft of
    ``0.35 * radius`` and one cone head ("force") or two ("moment")."""
    r = 0.35 * radius
    head = min(0.3 * length, 6 * r)
    shaft = length - head * (2 if kind == "moment" else 1)
    cyl_v, cyl_f = primitive("cylinder", r, max(shaft, 1e-4))
    cone_v, cone_f = primitive("cone", 2.4 * r, head)
    parts = [(cyl_v + np.array([0, 0, shaft / 2], dtype=np.float32), cyl_f),
             (cone_v + np.array([0, 0, length - head], dtype=np.float32), cone_f)]
    if kind == "moment":
        parts.append((cone_v + np.array([0, 0, length - 2 * head], dtype=np.float32), cone_f))
    offsets = np.cumsum([0] + [len(v) for v, _ in parts[:-1]])
    verts = np.vstack([v for v, _ in parts]).astype(np.float32)
    faces = np.vstack([f + off for (_, f), off in zip(parts, offsets)]).astype(np.int32)
    return verts, faces


# --------------------------------------------------------------------------------------------
# the manipulator


def link_segments(model, links, convention: str, i: int) -> list[np.ndarray]:
    """Points (link-i frame, m) of link i's stick figure: joint i's origin, the DH elbow
    (standard DH with both a and d), the link frame's origin, then joint i+1's origin (or the
    tool point); consecutive duplicates dropped."""
    post_inv = inverse(model.body_T_link[i])
    pts = [post_inv[:3, 3].copy()]  # joint (body) origin
    j = links[i].joint
    if j.dh is not None and convention == "standard" and abs(j.dh.d) > 1e-12 and abs(j.dh.a) > 1e-12:
        pts.append((post_inv @ np.array([0.0, 0.0, j.dh.d, 1.0]))[:3])
    pts.append(np.zeros(3))
    nxt = model.parent_T_joint[i + 1] if i + 1 < model.n else model.body_T_tool
    pts.append((post_inv @ nxt)[:3, 3].copy())
    out = [pts[0]]
    for p in pts[1:]:
        if np.linalg.norm(p - out[-1]) > 1e-9:
            out.append(p)
    return out


def segment_transform(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """The frame (4 x 4) of a z-aligned, centred primitive spanning p -> q."""
    return transform(rotation_z_to(q - p), 0.5 * (p + q))


def stick_figure(model, manipulator, i: int, radius: float) -> list:
    """[((vertices, faces), link_T_part)] of link i's stick figure: capsules of ``radius``
    along its segments, or one sphere of 1.25 ``radius`` for a link of no length."""
    pts = link_segments(model, manipulator.links, manipulator.dh_convention, i)
    if len(pts) == 1:
        return [(primitive("sphere", 1.25 * radius), transform(p=pts[0]))]
    return [(primitive("capsule", radius, float(np.linalg.norm(b - a))), segment_transform(a, b))
            for a, b in zip(pts, pts[1:])]


def reach(model, manipulator) -> float:
    """The summed length (m) of all links' stick figures; 1 for an arm of no length (or none)."""
    total = 0.0
    if model is not None:
        for i in range(model.n):
            pts = link_segments(model, manipulator.links, manipulator.dh_convention, i)
            total += sum(float(np.linalg.norm(b - a)) for a, b in zip(pts, pts[1:]))
    return total if total > 1e-6 else 1.0


def joint_axis_segment(model, i: int, half_length: float) -> np.ndarray:
    """(2, 3) float32: the ends (link-i frame) of a segment through joint i's origin along its
    axis (the joint frame's z), ``half_length`` to either side."""
    post_inv = inverse(model.body_T_link[i])
    o, z = post_inv[:3, 3], post_inv[:3, 2]
    return np.array([o - half_length * z, o + half_length * z], dtype=np.float32)


def local_transforms(model, q):
    """(local, world), each (n, 4, 4), at joint values ``q`` (rad or m): world[i] =
    world_T_link[i]; local[0] = world[0], local[i] = inv(world[i-1]) @ world[i]."""
    from ...kinematics import link_transforms  # compiled kernels: not imported before the window shows

    W = link_transforms(model, np.asarray(q, dtype=float))
    L = np.empty_like(W)
    L[0] = W[0]
    if len(W) > 1:
        L[1:] = inverse(W[:-1]) @ W[1:]
    return L, W


def load_transform(load, world_T_link: np.ndarray) -> np.ndarray:
    """link_T_arrow (4 x 4) of a load's arrow, whose +z is the load's vector: at the load's
    point (a moment: at the link frame's origin); a vector given in the world frame is turned
    into the link's frame."""
    v = np.asarray(load.vector, dtype=float)
    if load.frame == "world":
        v = world_T_link[:3, :3].T @ v
    p = np.zeros(3) if load.type == "moment" or load.point is None else np.asarray(load.point, dtype=float)
    return transform(rotation_z_to(v), p)


def shape_extent(shape: Shape, scene_path: Optional[str] = None):
    """Points with radii [(point (3,) in the shape's parent frame, radius), ...] whose spheres
    hold the shape: a box's eight corners (a box is often long and flat: a table, a wall), any
    other shape's bounding sphere; None for a mesh not read yet."""
    if shape.type == "box":
        try:
            half = 0.5 * np.asarray(shape.size, dtype=float).reshape(3)
        except (TypeError, ValueError):
            return [shape_bounding_sphere(shape, scene_path)]
        o = shape.origin.matrix() if shape.origin is not None else np.eye(4)
        corners = np.array([[x, y, z, 1.0] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]) * np.r_[half, 1.0]
        return [(p, 0.0) for p in (corners @ o.T)[:, :3]]
    sphere = shape_bounding_sphere(shape, scene_path)
    return None if sphere is None else [sphere]


def home_configuration(scene, n: int) -> np.ndarray:
    """(n,) joint values to show a scene in: the motion's start, else the simulation's initial
    q, else zeros (a candidate of the wrong length or not numbers is skipped)."""
    m = scene.motion
    for cand in (
        getattr(m, "start", None) if m is not None and m.type in ("quintic", "trapezoidal") else None,
        (m.points[0][1] if m is not None and m.type == "via-points" and m.points else None),
        (m.q[0] if m is not None and m.type == "table" and m.q else None),
        getattr(scene.simulation, "initial_q", None) if scene.simulation is not None else None,
    ):
        if cand is not None and len(cand) == n:
            try:
                return np.asarray(cand, dtype=float)
            except (TypeError, ValueError):
                pass
    return np.zeros(n)


def scene_bounds(scene, model, configurations, radius: float, collision: bool = False):
    """World bounding box (lo (3,), hi (3,)) of the manipulator in each of ``configurations``
    ((k, n); None or non-finite rows skipped) and of the environment; links without drawn
    shapes (or whose meshes are not read yet) count as their segments, ``radius`` thick. The
    box of an empty scene is [-0.5, 0.5] x [-0.5, 0.5] x [0, 1]."""
    from ...kinematics import link_transforms  # compiled kernels: not imported before the window shows

    pts = []
    path = scene.source_path
    man = scene.manipulator
    for q in configurations:
        if model is None or q is None or len(q) != model.n or not np.all(np.isfinite(q)):
            continue
        W = link_transforms(model, np.asarray(q, dtype=float))
        pts.append((man.base.matrix()[:3, 3], 2.2 * radius))
        for i, link in enumerate(man.links):
            extents = [shape_extent(s, path) for s in drawn_shapes(link, collision)]
            if not extents or None in extents:
                spheres = [(p, radius) for p in link_segments(model, man.links, man.dh_convention, i)]
            else:
                spheres = [pr for e in extents for pr in e]
            pts.extend(((W[i] @ np.append(c, 1.0))[:3], r) for c, r in spheres)
    for obj in scene.environment:
        extent = shape_extent(obj.shape, path) or [(np.zeros(3), 0.0)]  # a mesh not read yet: its frame
        pts.extend(((obj.pose.matrix() @ np.append(c, 1.0))[:3], r) for c, r in extent)
    if not pts:
        return np.array([-0.5, -0.5, 0.0]), np.array([0.5, 0.5, 1.0])
    P = np.array([p for p, _ in pts])
    R = np.array([r for _, r in pts])[:, None]
    return (P - R).min(axis=0), (P + R).max(axis=0)


# --------------------------------------------------------------------------------------------
# camera and picking


def grid_spacing(reach_m: float) -> tuple[float, float]:
    """(size, step) in m of a ground grid that spans twice the reach (at least 1 m) on either
    side of the origin, with about ten lines per span at a 1-2-5 step."""
    span = max(2.0 * reach_m, 1.0)
    raw = span / 10.0
    e = 10 ** math.floor(math.log10(raw))
    step = next((m * e for m in (1, 2, 5) if raw <= m * e), 10 * e)
    return math.ceil(span / step) * step * 2, step


def camera_axes(elevation_deg: float, azimuth_deg: float):
    """(back, right, up): unit vectors of an orbit camera at ``elevation_deg`` and ``azimuth_deg``
    (pyqtgraph's GLViewWidget convention): from its centre towards the eye, the picture's right and up."""
    e, a = math.radians(elevation_deg), math.radians(azimuth_deg)
    back = np.array([math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e)])
    right = np.array([-math.sin(a), math.cos(a), 0.0])
    return back, right, np.cross(back, right)


def fit_distance(lo, hi, elevation_deg: float, azimuth_deg: float, fov_deg: float, width: int, height: int,
                 margin: float = 1.08) -> float:
    """The distance (m) from the centre of the box (lo, hi) at which an orbit camera (looking at
    that centre from ``elevation_deg``, ``azimuth_deg``; horizontal field of view ``fov_deg`` on
    a width x height picture) shows all the box's corners, the farthest out ``margin`` times
    inside the picture's edge: an arm stretched across the picture fills it."""
    back, right, up = camera_axes(elevation_deg, azimuth_deg)
    tan_x = math.tan(0.5 * math.radians(fov_deg)) / margin
    tan_y = tan_x * max(height, 1) / max(width, 1)
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    c = 0.5 * (lo + hi)
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]) - c
    toward, across, along_up = corners @ back, np.abs(corners @ right), np.abs(corners @ up)
    need = np.maximum(across / tan_x, along_up / tan_y) + toward
    return max(float(need.max()), float(toward.max()) + 0.05, 0.1)


def box_in_view(clip_T_world: np.ndarray, lo, hi, margin: float = 0.02) -> bool:
    """Whether all eight corners of the world box (lo, hi) lie in front of the camera and
    project inside the picture, ``margin`` (normalised device units) from its edges."""
    corners = np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    p = corners @ np.asarray(clip_T_world, dtype=float).T
    w = p[:, 3]
    if np.any(w <= 1e-9):
        return False
    return bool(np.all(np.abs(p[:, :2] / w[:, None]) <= 1 - margin))


def pixel_ray(clip_T_world: np.ndarray, x: float, y: float, width: int, height: int):
    """(near (4,), far (4,)): the homogeneous world points (w = 1) where the ray through pixel
    (x, y) (from the picture's top left) meets the near and far planes; None when the matrix
    is singular."""
    try:
        world_T_clip = np.linalg.inv(np.asarray(clip_T_world, dtype=float))
    except np.linalg.LinAlgError:
        return None
    nx, ny = 2.0 * x / max(width, 1) - 1.0, 1.0 - 2.0 * y / max(height, 1)
    ends = world_T_clip @ np.array([[nx, ny, -1.0, 1.0], [nx, ny, 1.0, 1.0]]).T
    near, far = (ends / ends[3]).T
    return near, far


def ray_hit(vertices, faces, origin, direction) -> float:
    """The least s >= 0 at which origin + s * direction crosses a triangle of the mesh
    (vertices (V, 3), faces (F, 3)), or inf (Möller–Trumbore, all faces at once)."""
    V = np.asarray(vertices, dtype=float)
    F = np.asarray(faces)
    if not len(F):
        return np.inf
    v0 = V[F[:, 0]]
    e1 = V[F[:, 1]] - v0
    e2 = V[F[:, 2]] - v0
    p = np.cross(direction, e2)
    det = np.einsum("ij,ij->i", e1, p)
    ok = np.abs(det) > 1e-15
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    tv = origin - v0
    u = np.einsum("ij,ij->i", tv, p) * inv
    q = np.cross(tv, e1)
    v = (q @ direction) * inv
    s = np.einsum("ij,ij->i", e2, q) * inv
    hit = ok & (u >= 0.0) & (v >= 0.0) & (u + v <= 1.0) & (s >= 0.0)
    return float(s[hit].min()) if hit.any() else np.inf


def mix(a, b, w: float) -> tuple:
    """The colour (r, g, b, a) ``(1 - w) a + w b`` in rgb, with a's alpha."""
    return tuple((1 - w) * x + w * y for x, y in zip(a[:3], b[:3])) + (a[3],)
