"""Collision checks of a manipulator against its working environment and itself, along motions.

``CollisionWorld(scene, model)`` turns every link shape and environment shape into collision
geometry once; ``sweep(t, q)`` checks a whole trajectory at once, ``check_state(q)`` one pose.

What is checked ("pairs")
-------------------------
* every link that has geometry against every environment object: ``(link, object)``;
* self-collision: links i and j with ``|i - j| > 1`` (adjacent links touch at their joint by
  construction), except the ``allowed_pairs`` (pairs of link names that touch by design).
  These pairs are ``(link_i, link_j)``, i < j, marked in ``SweepResult.self_collision``.
* ``allowed_pairs`` may also name a link and an environment object (a base bolted to a table).

A link without shapes gets *default capsules* of radius ``default_radius`` along its kinematic
segments, found from the model's frames: from the joint (body frame i origin) to the link frame
origin, and from the link frame origin to the next joint (the origin of joint frame i+1). For
standard DH that is the one straight segment of ``a`` and ``d``; for modified DH the ``d_i``
piece and the ``a_i`` piece (two capsules); for URDF-style joints the segment to the child joint.
Degenerate (shorter than 1e-9 m) pieces are skipped; a link left with none has no geometry and
is in no pair (``links_without_geometry``). The default radius is, unless given, a tenth of the
longest default segment, within [5 mm, 50 mm].

Links i < j count as adjacent (never checked against each other) when j = i + 1 or when every
link between them has no geometry: with a spherical wrist (zero-length DH links) the links on
either side meet at the joint by construction, just as neighbours do.

What ``distance`` means
-----------------------
``distance[s, p]`` is the least distance (m) between the two sides of pair p at sample s:

* **exact wherever it is <= distance_cap** (default :data:`DEFAULT_DISTANCE_CAP`); above the cap
  it may instead be a *lower bound* that is itself above the cap (from bounding volumes or a
  mesh's convex hull). ``SweepResult.exact`` tells which. ``distance_cap=np.inf`` gives exact
  values everywhere (slower for meshes and for boxes/cylinders: see below); pairs of spheres and
  capsules are exact everywhere at no cost. Exact means to ~1e-10 m (cylinders: to ~1e-9 m),
  not FCL's accuracy: python-fcl 0.7's GJK distances are off by up to centimetres at times
  (tests/collision show cases), so FCL is used for distances only in the cross-check mode.
* ``<= 0`` exactly when the pair touches or penetrates (``contact``). When penetrating, the value
  is signed where that is cheap: for a sphere/capsule against a sphere, capsule, box or
  cylinder, ``-(depth of the capsule's core inside the body) - radius``; for other convex pairs
  (boxes, cylinders, convex meshes) minus FCL's penetration depth (from ``collide`` with
  contacts); 0 for a non-convex mesh (a BVH has no depth). A shape wholly inside a closed
  (watertight) mesh is in contact; an open mesh has no inside.

How it is computed
------------------
1. All link frames for all samples (a compiled forward kinematics).
2. A compiled kernel over all samples and part pairs: the distance between bounding swept-sphere
   volumes (exact for sphere/capsule pairs; against a box also the bounding volume against the
   box itself, tight for flat boxes such as tables and walls), then, where that bound is within
   the cap, the exact distance: closed forms for a sphere or capsule against a box (piecewise
   quadratic), golden-section search on the signed distance function for one against a
   cylinder, GJK for other convex pairs (box, cylinder, convex meshes, whose support mapping
   climbs the hull's vertex graph), and for non-convex meshes the hull's GJK distance as a
   bound, then a branch-and-bound search of a bounding-sphere tree over the triangles with exact
   segment–, box– and triangle–triangle distances (GJK for cylinders and convex meshes), plus a
   ray-parity test for containment in closed meshes.
3. FCL only at samples where two convex cores overlap, for the penetration depth (``collide``
   with contacts; FCL's signed distance is not used: its EPA can take seconds or hang on deep
   symmetric overlaps). ``sweep(..., analytic=False)`` sends every pair to FCL instead (a slow
   cross-check: collide for the boolean, distance for clearance, the BVH for non-convex meshes).

Calls on one world are serialised by a lock (FCL objects and scratch arrays carry state); build
one world per thread for parallel sweeps. The compiled kernels release the GIL (``nogil``).
"""
from __future__ import annotations

import math
import os
import threading
from dataclasses import dataclass, field
from typing import Optional

import fcl
import numpy as np

from ..model.robot import RobotModel, as_model
from ..kinematics.frames import link_frames
from . import kernels as K
from .geometry import MESH_MODES, GeometryError, Part, _fcl_transform, capsule_part, inside, make_part

DEFAULT_DISTANCE_CAP = 0.1  # m: distances up to this are exact
DEFAULT_CAPSULE_RADIUS = 0.05  # m: the largest automatic default-capsule radius
_AUTO_RADIUS_FRACTION = 0.1  # of the longest default segment
_AUTO_RADIUS_MIN = 0.005  # m
_DEGENERATE = 1e-9  # m
_TINY = float(np.nextafter(0.0, 1.0))

_SSV_KINDS = (K.SPHERE, K.CAPSULE)
_ANALYTIC_KINDS = (K.BOX, K.CYLINDER)


@dataclass
class SweepResult:
    """Collision checks along a trajectory of S samples, for P pairs.

    ``pairs[p]`` = (link name, object name) — the object is another link's name when
    ``self_collision[p]``. ``distance`` (S, P) in m (see the module docstring: exact up to
    ``distance_cap``, ``exact`` (S, P) says where), ``min_distance`` (S,) the least over pairs
    (``inf`` when nothing is checked), ``contact`` (S,) any pair touching (distance <= 0),
    ``contact_pair`` (S,) ``"link/object"`` of the deepest touching pair or ``""``,
    ``first_contacts`` one dict per pair that ever touches, by time: ``{"t", "link", "object",
    "distance", "self"}`` (``t`` the first sample time of contact, ``distance`` at that sample).
    """

    t: np.ndarray
    pairs: list
    self_collision: np.ndarray
    distance: np.ndarray
    exact: np.ndarray
    min_distance: np.ndarray
    contact: np.ndarray
    contact_pair: np.ndarray
    first_contacts: list
    default_capsules: list
    distance_cap: float
    fcl_queries: int = 0  # narrow-phase FCL pair queries made (diagnostics)

    @property
    def pair_contact(self) -> np.ndarray:
        """(S, P) bool: pair p touches at sample s."""
        return self.distance <= 0.0

    @property
    def pair_labels(self) -> list:
        return [f"{a}/{b}" for a, b in self.pairs]

    @property
    def first_contact_index(self) -> Optional[int]:
        """Index of the first sample with any contact, or None."""
        hits = np.flatnonzero(self.contact)
        return int(hits[0]) if hits.size else None

    def pair_index(self, link: str, obj: str) -> int:
        """Index of pair (link, obj) in ``pairs`` (either order for self-collision pairs)."""
        for p, (a, b) in enumerate(self.pairs):
            if (a, b) == (link, obj) or (self.self_collision[p] and (b, a) == (link, obj)):
                return p
        raise KeyError((link, obj))


class CollisionWorld:
    """Collision geometry of a scene's manipulator and environment, built once.

    ``scene``: a :class:`~raums_gui.model.components.Scene` (mesh files are resolved against the
    folder of ``scene.source_path``, else the working directory); ``model``: its compiled
    :class:`~raums_gui.model.robot.RobotModel` (compiled from ``scene.manipulator`` when None);
    ``allowed_pairs``: ``[name_a, name_b]`` pairs that may touch — two link names (a self-collision
    pair that touches by design) or a link and an environment object (e.g. a base bolted to a
    table); ``default_radius`` (m) of default capsules (None: automatic, see the module
    docstring); ``mesh_mode``: ``"auto"`` (convex meshes as convex polytopes, others as
    triangle meshes with their hull as a prefilter), ``"bvh"`` (every mesh as a triangle mesh) or
    ``"hull"`` (every mesh replaced by its convex hull: fastest, conservative — never farther
    than the true distance); ``self_collision``: check link–link pairs.

    Raises :class:`GeometryError` (a ``SceneError``) naming the scene place of a bad shape.
    """

    def __init__(
        self,
        scene,
        model: Optional[RobotModel] = None,
        allowed_pairs=(),
        *,
        default_radius: Optional[float] = None,
        mesh_mode: str = "auto",
        self_collision: bool = True,
    ):
        if mesh_mode not in MESH_MODES:
            raise ValueError(f"mesh_mode must be one of {MESH_MODES}, got {mesh_mode!r}")
        if default_radius is not None and not (
            isinstance(default_radius, (int, float)) and math.isfinite(default_radius) and default_radius > 0
        ):
            raise ValueError(f"default_radius must be a positive number, got {default_radius!r}")
        manip = scene.manipulator
        self.model = as_model(model if model is not None else manip)
        self.link_names = [l.name for l in manip.links]
        if tuple(self.link_names) != tuple(self.model.link_names):
            raise ValueError("the model's links do not match the scene's manipulator")
        file = scene.source_path
        base_dir = os.path.dirname(os.path.abspath(file)) if file else os.getcwd()  # mesh files are relative to it
        self.source_path = file
        self.mesh_mode = mesh_mode
        self.parts: list[Part] = []
        link_parts = self._link_parts(manip, default_radius, base_dir)
        obj_parts = self._environment_parts(scene.environment, base_dir)
        allowed_self, allowed_env = self._allowed(allowed_pairs)
        self._pair_list(link_parts, obj_parts, allowed_self, allowed_env, self_collision)
        self._kernel_parts = _kernel_parts(self.parts)
        self._pool = _bvh_pool(self.parts)
        m = self.model
        self._jtype = np.ascontiguousarray(m.joint_type, dtype=np.int64)
        self._parent_T_joint = np.ascontiguousarray(m.parent_T_joint, dtype=float)
        self._body_T_link = np.ascontiguousarray(m.body_T_link, dtype=float)
        self._lock = threading.Lock()

    # ------------------------------------------------------------------ construction helpers

    def _link_parts(self, manip, default_radius: Optional[float], base_dir: str) -> list:
        """The links' parts (their shapes, else default capsules) appended to ``self.parts``;
        returns the part indices of each link."""
        link_names, file = self.link_names, self.source_path
        parts = self.parts
        link_parts: list[list[int]] = [[] for _ in link_names]
        self.default_capsules: list[str] = []
        for i, link in enumerate(manip.links):
            for k, shape in enumerate(link.shapes):
                link_parts[i].append(len(parts))
                parts.append(make_part(shape, f"manipulator.links[{i}].shapes[{k}]", link.name, i, base_dir, file, self.mesh_mode))
        segments = {i: self._default_segments(i) for i, link in enumerate(manip.links) if not link.shapes}
        if default_radius is None:
            longest = max([float(np.linalg.norm(b - a)) for segs in segments.values() for a, b in segs] + [0.0])
            default_radius = min(max(_AUTO_RADIUS_FRACTION * longest, _AUTO_RADIUS_MIN), DEFAULT_CAPSULE_RADIUS)
        self.default_radius = float(default_radius)
        for i, segs in segments.items():
            for p0, p1 in segs:
                link_parts[i].append(len(parts))
                parts.append(capsule_part(p0, p1, self.default_radius, link_names[i], i, f"manipulator.links[{i}]"))
            if segs:
                self.default_capsules.append(link_names[i])
        self.links_without_geometry = [link_names[i] for i in range(len(link_names)) if not link_parts[i]]
        return link_parts

    def _environment_parts(self, environment, base_dir: str) -> list:
        """The environment objects' parts (placed in the world) appended to ``self.parts``;
        returns the part indices of each object."""
        file = self.source_path
        self.object_names = []
        obj_parts: list[list[int]] = []
        for k, obj in enumerate(environment):
            place = f"environment[{k}]"
            part = make_part(obj.shape, f"{place}.shape", obj.name, -1, base_dir, file, self.mesh_mode)
            try:
                W = obj.pose.matrix()
            except Exception as e:
                raise GeometryError(f"{place}.pose", f"bad pose: {e}", file) from None
            part.owner_T_part = W @ part.owner_T_part
            tf = _fcl_transform(part.owner_T_part)
            for o in part.fcl_objects():
                o.setTransform(tf)
            self.object_names.append(obj.name)
            obj_parts.append([len(self.parts)])
            self.parts.append(part)
        return obj_parts

    def _allowed(self, allowed_pairs):
        """The allowed pairs, checked: (link-link pairs as frozensets, (link, object) pairs);
        sets ``self.allowed_pairs`` (sorted name pairs)."""
        link_names, obj_names, file = self.link_names, self.object_names, self.source_path
        allowed_self, allowed_env = set(), set()
        for k, item in enumerate(allowed_pairs or ()):
            place = f"manipulator.allowed_collisions[{k}]"
            if isinstance(item, str) or len(item) != 2 or not all(isinstance(x, str) for x in item):
                raise GeometryError(place, f"expected a pair of names, got {item!r}", file)
            a, b = item
            if a in link_names and b in link_names:
                if a == b:
                    raise GeometryError(place, f"a link cannot be paired with itself ({a!r})", file)
                allowed_self.add(frozenset((a, b)))
            elif a in link_names and b in obj_names:
                allowed_env.add((a, b))
            elif b in link_names and a in obj_names:
                allowed_env.add((b, a))
            else:
                unknown = [x for x in (a, b) if x not in link_names and x not in obj_names]
                what = ", ".join(repr(x) for x in unknown) if unknown else f"{a!r} and {b!r} (two environment objects)"
                raise GeometryError(place, f"no link or environment object named {what}" if unknown else f"needs a link: {what}", file)
        self.allowed_pairs = sorted(tuple(sorted(s)) for s in allowed_self) + sorted(allowed_env)
        return allowed_self, allowed_env

    def _pair_list(self, link_parts, obj_parts, allowed_self, allowed_env, self_collision: bool) -> None:
        """The checked pairs (see the module docstring) and their part pairs: ``self.pairs``,
        ``self.self_collision``; per part pair its parts, mode and pair (``_pa``, ``_pb``,
        ``_mode``, ``_pair_of``)."""
        link_names, parts, n = self.link_names, self.parts, self.model.n
        pairs, is_self = [], []
        pa, pb, pmode, pof = [], [], [], []

        def add_pair(name_a, name_b, parts_a, parts_b, self_pair):
            p = len(pairs)
            pairs.append((name_a, name_b))
            is_self.append(self_pair)
            for a in parts_a:
                for b in parts_b:
                    pa.append(a)
                    pb.append(b)
                    pmode.append(_mode(parts[a].kind, parts[b].kind))
                    pof.append(p)

        for i in range(n):
            if not link_parts[i]:
                continue
            for k, name in enumerate(self.object_names):
                if (link_names[i], name) not in allowed_env:
                    add_pair(link_names[i], name, link_parts[i], obj_parts[k], False)
        if self_collision:
            for i in range(n):
                for j in range(i + 2, n):
                    if not any(link_parts[k] for k in range(i + 1, j)):
                        continue  # adjacent through links without geometry
                    if link_parts[i] and link_parts[j] and frozenset((link_names[i], link_names[j])) not in allowed_self:
                        add_pair(link_names[i], link_names[j], link_parts[i], link_parts[j], True)
        self.pairs = pairs
        self._labels = np.array([f"{a}/{b}" for a, b in pairs] + [""])
        self.self_collision = np.array(is_self, dtype=bool)
        self._pa = np.array(pa, dtype=np.int64)
        self._pb = np.array(pb, dtype=np.int64)
        self._mode = np.array(pmode, dtype=np.int64)
        self._pair_of = np.array(pof, dtype=np.int64)

    def _default_segments(self, i: int):
        """Kinematic segments of link i in its link frame (see the module docstring)."""
        m = self.model
        L_inv = np.linalg.inv(m.body_T_link[i])
        joint = L_inv[:3, 3]
        segs = []
        if np.linalg.norm(joint) > _DEGENERATE:
            segs.append((joint, np.zeros(3)))
        if i + 1 < m.n:
            nxt = (L_inv @ m.parent_T_joint[i + 1])[:3, 3]
            if np.linalg.norm(nxt) > _DEGENERATE:
                segs.append((np.zeros(3), nxt))
        return segs

    @property
    def n_pairs(self) -> int:
        return len(self.pairs)

    # ------------------------------------------------------------------ queries

    def sweep(self, t, q, distances: bool = True, distance_cap: float = DEFAULT_DISTANCE_CAP, analytic: bool = True,
              min_only: bool = False) -> SweepResult:
        """Check a trajectory: ``t`` (S,) sample times (s), ``q`` (S, n) joint positions.

        ``distances=False`` computes contacts only (as ``distance_cap=0``: the distances of
        touching pairs are still given, others are lower bounds). ``analytic=False`` sends every
        part pair to FCL (a cross-check; slow). ``min_only``: only each sample's least distance
        over the pairs (and every contact) is wanted exactly; the other pairs' distances may be
        lower bounds above it — much faster with several close non-convex meshes.
        """
        t = np.asarray(t, dtype=float).reshape(-1)
        q = np.asarray(q, dtype=float)
        if q.ndim == 1:
            q = q[None, :]
        n = self.model.n
        if q.ndim != 2 or q.shape[1] != n:
            raise ValueError(f"q must be (S, {n}), got shape {q.shape}")
        S = q.shape[0]
        if t.shape[0] != S:
            raise ValueError(f"t has {t.shape[0]} samples, q has {S}")
        if not np.all(np.isfinite(q)):
            raise ValueError("q holds non-finite values")
        cap = float(distance_cap) if distances else 0.0
        if math.isnan(cap):
            raise ValueError("distance_cap must be a number")
        P, Q = len(self.pairs), len(self._pa)
        link_T = self.link_frames(q)
        val = np.empty((S, Q))
        flag = np.empty((S, Q), dtype=np.int8)
        mode = self._mode if analytic else np.full_like(self._mode, K.MODE_FCL)
        with self._lock:
            if Q:
                K.pair_values(link_T, tuple(self._kernel_parts), tuple(self._pool), self._pa, self._pb, mode, cap, val, flag,
                              min_only)
            n_fcl = self._refine(link_T, val, flag, mode, cap)
        dist = np.empty((S, P))
        exact = np.empty((S, P), dtype=bool)
        if P:
            K.reduce_pairs(val, flag, self._pair_of, P, dist, exact)
        return self._result(t, dist, exact, cap, n_fcl)

    def link_frames(self, q) -> np.ndarray:
        """world_T_link (S, n, 4, 4) for q (S, n) — compiled, the same frames as
        :func:`raums_gui.kinematics.link_transforms`."""
        q = np.ascontiguousarray(q, dtype=float)
        if q.ndim == 1:
            q = q[None, :]
        out = np.empty((q.shape[0], self.model.n, 4, 4))
        link_frames(self._jtype, self._parent_T_joint, self._body_T_link, q, out)
        return out

    def check_state(self, q, distance_cap: float = DEFAULT_DISTANCE_CAP) -> dict:
        """Per-pair distances (m) at one configuration ``q`` (n,): ``{(link, object): distance}``,
        keys as in ``pairs``; a pair touches when its distance is <= 0."""
        res = self.sweep(np.zeros(1), np.asarray(q, dtype=float)[None, :], distance_cap=distance_cap)
        return {pair: float(res.distance[0, p]) for p, pair in enumerate(self.pairs)}

    def colliding_links(self, q) -> set:
        """Names of the links (and objects) in contact at configuration ``q`` (for highlighting)."""
        out = set()
        for (a, b), d in self.check_state(q, distance_cap=0.0).items():
            if d <= 0:
                out.update((a, b))
        return out

    # ------------------------------------------------------------------ internals

    def _refine(self, link_T, val, flag, mode, cap) -> int:
        ss, jj = np.nonzero(flag == K.NEED_FCL)
        if not ss.size:
            return 0
        parts, owner, base_T, pa, pb = self.parts, self._kernel_parts.owner, self._kernel_parts.base_T, self._pa, self._pb
        last = [-1] * len(parts)
        cur = [p.owner_T_part if p.link < 0 else None for p in parts]  # world_T_part now
        for s, j in zip(ss.tolist(), jj.tolist()):
            a, b = int(pa[j]), int(pb[j])
            for k in (a, b):
                if owner[k] >= 0 and last[k] != s:
                    T = link_T[s, owner[k]] @ base_T[k]
                    tf = fcl.Transform(T[:3, :3], T[:3, 3])
                    for o in parts[k].fcl_objects():
                        o.setTransform(tf)
                    last[k] = s
                    cur[k] = T
            val[s, j], flag[s, j] = _narrow(parts[a], parts[b], float(val[s, j]), cap, mode[j] == K.MODE_HULL,
                                            cur[a], cur[b])
        return int(ss.size)

    def _result(self, t, dist, exact, cap, n_fcl) -> SweepResult:
        S, P = dist.shape
        touching = dist <= 0.0
        contact = touching.any(axis=1) if P else np.zeros(S, dtype=bool)
        min_distance = dist.min(axis=1) if P else np.full(S, np.inf)
        labels = self._labels
        which = np.full(S, P, dtype=np.int64)
        if P:
            arg = dist.argmin(axis=1)
            which[contact] = arg[contact]
        contact_pair = labels[which]
        first = []
        for p in np.flatnonzero(touching.any(axis=0)) if P else ():
            s = int(np.argmax(touching[:, p]))
            first.append(
                {
                    "t": float(t[s]),
                    "link": self.pairs[p][0],
                    "object": self.pairs[p][1],
                    "distance": float(dist[s, p]),
                    "self": bool(self.self_collision[p]),
                    "_order": (s, int(p)),
                }
            )
        first.sort(key=lambda d: d["_order"])
        for d in first:
            del d["_order"]
        return SweepResult(
            t=t, pairs=list(self.pairs), self_collision=self.self_collision.copy(), distance=dist, exact=exact,
            min_distance=min_distance, contact=contact, contact_pair=contact_pair, first_contacts=first,
            default_capsules=list(self.default_capsules), distance_cap=cap, fcl_queries=n_fcl,
        )


def _kernel_parts(parts: list) -> K.Parts:
    """The parts as kernel arrays (:class:`~raums_gui.collision.kernels.Parts`), plus one scratch
    part at the end (a triangle or point loaded for GJK; :func:`_bvh_pool`); the convex hulls of
    the mesh parts pooled (vertices in the part frame, vertex graphs in CSR form)."""
    K_all = len(parts) + 1
    vstart = np.full(K_all, -1, dtype=np.int64)
    verts, starts, adjs, nv, na = [np.zeros((0, 3))], [], [], 0, 0
    hulls = [(k, p.mesh.hull_vertices, p.mesh.hull_adj_start, p.mesh.hull_adj) for k, p in enumerate(parts) if p.mesh is not None]
    hulls.append((len(parts), np.zeros((3, 3)), np.array([0, 2, 4], dtype=np.int64), np.array([1, 2, 0, 2, 0, 1], dtype=np.int64)))
    for k, V, A0, A in hulls:
        vstart[k] = nv
        verts.append(V)
        starts.append(np.asarray(A0[: len(V)], dtype=np.int64) + na)
        adjs.append(np.asarray(A, dtype=np.int64) + nv)
        nv += len(V)
        na += len(A)
    return K.Parts(
        kind=np.array([p.kind for p in parts] + [K.MESH_CONVEX], dtype=np.int64),
        owner=np.array([p.link for p in parts] + [-1], dtype=np.int64),
        base_T=np.ascontiguousarray(np.array([p.owner_T_part for p in parts] + [np.eye(4)], dtype=float).reshape(K_all, 4, 4)),
        dims=np.ascontiguousarray(np.array([p.dims for p in parts] + [np.zeros(3)], dtype=float).reshape(K_all, 3)),
        bseg=np.ascontiguousarray(np.array([p.bseg for p in parts] + [np.zeros((2, 3))], dtype=float).reshape(K_all, 2, 3)),
        brad=np.array([p.brad for p in parts] + [0.0], dtype=float),
        core_r=np.array([p.brad if p.kind in _SSV_KINDS else 0.0 for p in parts] + [0.0], dtype=float),
        verts=np.ascontiguousarray(np.vstack(verts)),
        vstart=vstart,
        adj_start=np.concatenate(starts + [np.array([na], dtype=np.int64)]).astype(np.int64),
        adj=np.concatenate(adjs).astype(np.int64),
    )


def _bvh_pool(parts: list) -> K.BvhPool:
    """The sphere trees of the BVH mesh parts, pooled (:class:`~raums_gui.collision.kernels.BvhPool`;
    one empty node when there are none); the scratch part is the one after ``parts``."""
    K_all = len(parts) + 1
    root = np.full(K_all, -1, dtype=np.int64)
    closed = np.zeros(K_all, dtype=np.bool_)
    tri_first = np.zeros(K_all, dtype=np.int64)
    trees, n_nodes, n_tris = [], 0, 0
    for k, p in enumerate(parts):
        if p.kind == K.MESH_BVH:
            tree = p.mesh.tree
            trees.append(tree._replace(left=np.where(tree.left >= 0, tree.left + n_nodes, -1),
                                       right=np.where(tree.right >= 0, tree.right + n_nodes, -1), start=tree.start + n_tris))
            root[k], closed[k], tri_first[k] = n_nodes, p.mesh.watertight, n_tris
            n_nodes += len(tree.centre)
            n_tris += len(tree.tris)
    if not trees:
        trees = [K.SphereTree(np.zeros((1, 3)), np.zeros(1), np.full(1, -1, np.int64), np.full(1, -1, np.int64),
                              np.zeros(1, np.int64), np.zeros(1, np.int64), np.zeros((1, 3, 3)), np.zeros((1, 3)))]

    def cat(field):
        return np.ascontiguousarray(np.concatenate([getattr(t, field) for t in trees]))

    return K.BvhPool(node_centre=cat("centre"), node_radius=cat("radius"), node_left=cat("left"), node_right=cat("right"),
                     node_start=cat("start"), node_count=cat("count"), node_half=cat("half"), tris=cat("tris"),
                     root=root, closed=closed, tri_first=tri_first, scratch=len(parts))


def _mode(ka: int, kb: int) -> int:
    if ka == K.MESH_BVH or kb == K.MESH_BVH:
        return K.MODE_HULL
    if ka in _SSV_KINDS and kb in _SSV_KINDS:
        return K.MODE_SSV
    if ka in _SSV_KINDS and kb in _ANALYTIC_KINDS:
        return K.MODE_A_SSV
    if kb in _SSV_KINDS and ka in _ANALYTIC_KINDS:
        return K.MODE_B_SSV
    return K.MODE_GJK


def _collide(a, b) -> bool:
    return fcl.collide(a, b, fcl.CollisionRequest(), fcl.CollisionResult()) > 0


def _penetration(a, b):
    """None when apart, else the penetration depth FCL's contact gives (>= 0).

    FCL's *signed distance* is not used: for deep, symmetric overlaps its EPA can take seconds
    or never return; ``collide`` with contacts is bounded (measured <= ~9 ms, typically ~20 µs)."""
    res = fcl.CollisionResult()
    if fcl.collide(a, b, fcl.CollisionRequest(enable_contact=True), res) <= 0:
        return None
    return max([c.penetration_depth for c in res.contacts] + [0.0])


def _distance(a, b) -> float:
    """FCL's (unsigned) distance of two objects that do not overlap."""
    return float(fcl.distance(a, b, fcl.DistanceRequest(), fcl.DistanceResult()))


def _narrow(A: Part, B: Part, lb: float, cap: float, hull_checked: bool = False, TA=None, TB=None):
    """FCL narrow phase of one part pair whose lower bound ``lb`` is <= cap: (value, flag) as in
    :mod:`raums_gui.collision.kernels`. ``hull_checked``: ``lb`` is already the distance of the
    convex hulls (<= 0 when they overlap) of a pair with a non-convex mesh. ``TA``, ``TB``: the
    parts' world transforms (their FCL objects are already placed)."""
    floor = lb if lb > 0 else 0.0
    if A.hull_obj is not None or B.hull_obj is not None:
        # a non-convex mesh: its convex hull first (it contains the mesh: a lower bound, and no
        # contact when apart)
        if hull_checked:
            dh = lb
        else:
            ha, hb = A.hull_obj or A.obj, B.hull_obj or B.obj
            dh = 0.0 if lb <= 0 and _collide(ha, hb) else max(_distance(ha, hb), floor)
        if dh > 0:
            if dh > cap or cap <= 0:
                return max(dh, _TINY), K.BOUND
            return max(_distance(A.obj, B.obj), dh), K.EXACT
        # a BVH collides by its surface: no crossing triangles may still mean one inside the other
        if _collide(A.obj, B.obj) or inside(A, TA, B, TB) or inside(B, TB, A, TA):
            return 0.0, K.EXACT  # BVH: no penetration depth
        if cap <= 0:
            return _TINY, K.BOUND
        return max(_distance(A.obj, B.obj), 0.0), K.EXACT
    if lb <= 0:
        depth = _penetration(A.obj, B.obj)
        if depth is not None:
            return -depth, K.EXACT
    return max(_distance(A.obj, B.obj), floor), K.EXACT
