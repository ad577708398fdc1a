"""The compiled distance kernels against independent references (bounded least squares, dense
sampling, brute force over triangles), and the compiled kinematics against raums_gui.kinematics."""
import numpy as np
import pytest
import trimesh
from scipy.optimize import lsq_linear

from raums_gui.collision.kernels.codes import BOX, CAPSULE, CYLINDER, MESH_CONVEX
from raums_gui.collision.kernels.distance import segment_box_distance_xyz, segment_distance, ssv_convex_distance_xyz
from raums_gui.collision.kernels.gjk import _tri_closest, gjk_distance
from raums_gui.collision.geometry import _hull, bounding_ssv
from raums_gui.kinematics import link_transforms
from raums_gui.kinematics.frames import link_frames
from raums_gui.model import DH, Inertia, Joint, Link, Manipulator, Pose, compile_manipulator
from raums_gui.spatial import rpy_to_matrix

rng = np.random.default_rng(20261213)


def _lsq_distance(A, b, lo, hi):
    """min |A x - b| over lo <= x <= hi (exact, bounded-variable least squares)."""
    r = lsq_linear(A, b, bounds=(lo, hi), method="bvls", tol=1e-14)
    return float(np.linalg.norm(A @ r.x - b))


def test_segment_distance_against_bounded_least_squares():
    for _ in range(300):
        p0, p1, q0, q1 = rng.normal(size=(4, 3))
        if rng.random() < 0.2:
            p1 = p0.copy()  # a point
        if rng.random() < 0.2:
            q1 = q0 + (p1 - p0) * rng.normal()  # parallel
        d = segment_distance(p0, p1, q0, q1)
        ref = _lsq_distance(np.column_stack([p1 - p0, -(q1 - q0)]), q0 - p0, [0, 0], [1, 1])
        np.testing.assert_allclose(d, ref, rtol=0, atol=1e-9)


def test_segment_box_distance_against_bounded_least_squares():
    for k in range(400):
        h = rng.uniform(0.01, 0.6, 3)
        p0 = rng.uniform(-1.2, 1.2, 3)
        p1 = p0 + rng.normal(size=3) * rng.uniform(0.0, 1.0)
        if k % 5 == 0:
            p1 = p0.copy()
            p1[k % 3] += 0.5  # along an axis
        d = segment_box_distance_xyz(*p0, *p1, *h)
        ref = _lsq_distance(np.column_stack([p1 - p0, -np.eye(3)]), -p0, np.r_[0.0, -h], np.r_[1.0, h])
        np.testing.assert_allclose(d, ref, rtol=0, atol=1e-9)
        # the capsule distance (radius 0.05) with the same segment
        v = ssv_convex_distance_xyz(*p0, *p1, 0.05, BOX, *h)
        if ref > 1e-9:
            np.testing.assert_allclose(v, ref - 0.05, rtol=0, atol=1e-9)
        elif ref < 1e-12:
            assert v <= -0.05 + 1e-9  # the core meets the box: -(depth of the core) - r


def _pose():
    T = np.eye(4)
    T[:3, :3] = rpy_to_matrix(rng.uniform(-np.pi, np.pi, 3))
    T[:3, 3] = rng.uniform(-0.6, 0.6, 3)
    return T


def _gjk(kinds, dims, Ts, segs=None, verts=None, vstart=(-1, -1), adj_start=None, adj=None):
    WT = np.ascontiguousarray(np.array(Ts))
    E = np.zeros((2, 2, 3)) if segs is None else np.asarray(segs, dtype=float)
    verts = np.zeros((1, 3)) if verts is None else verts
    adj_start = np.zeros(1, np.int64) if adj_start is None else adj_start
    adj = np.zeros(0, np.int64) if adj is None else adj
    return gjk_distance(0, 1, np.array(kinds), np.asarray(dims, float), WT, E, verts, adj_start, adj,
                        np.maximum(np.array(vstart, np.int64), 0), np.empty((4, 3)), np.empty((4, 3)), np.zeros(4, np.bool_),
                        np.zeros(3, np.bool_))


def test_gjk_box_box_against_bounded_least_squares():
    overlaps = 0
    for k in range(400):
        hA, hB = rng.uniform(0.02, 0.4, 3), rng.uniform(0.02, 0.4, 3)
        TA, TB = _pose(), _pose()
        if k % 4 == 0:
            TA[:3, :3] = TB[:3, :3] = np.eye(3)  # parallel faces
        d = _gjk([BOX, BOX], [hA, hB], [TA, TB])
        A = np.hstack([TA[:3, :3], -TB[:3, :3]])
        ref = _lsq_distance(A, TB[:3, 3] - TA[:3, 3], np.r_[-hA, -hB], np.r_[hA, hB])
        if ref > 1e-9:
            np.testing.assert_allclose(d, ref, rtol=0, atol=1e-9)
        else:
            assert d < 0  # overlap
            overlaps += 1
    assert overlaps > 10


def _cylinder_surface(r, hl, n=720, m=60):
    a = np.linspace(0, 2 * np.pi, n, endpoint=False)
    rim = np.stack([r * np.cos(a), r * np.sin(a)], axis=1)
    z = np.linspace(-hl, hl, m)
    side = np.concatenate([np.column_stack([rim, np.full(n, zz)]) for zz in z])
    rr = np.linspace(0, r, m)[:, None, None] * np.stack([np.cos(a), np.sin(a)], axis=1)[None]
    caps = np.concatenate([np.column_stack([rr.reshape(-1, 2), np.full(rr.shape[0] * n, zz)]) for zz in (-hl, hl)])
    return np.vstack([side, caps])


def test_gjk_cylinder_box_against_dense_sampling():
    r, hl = 0.1, 0.15
    pts = _cylinder_surface(r, hl)
    sag = r * (1 - np.cos(np.pi / 720)) + 2 * hl / 59  # sampling resolution bound (generous)
    for _ in range(60):
        h = rng.uniform(0.05, 0.3, 3)
        TA, TB = _pose(), _pose()
        TB[:3, 3] += np.array([0.9, 0.0, 0.0])
        d = _gjk([CYLINDER, BOX], [[r, hl, 0.0], h], [TA, TB])
        w = (TA[:3, :3] @ pts.T).T + TA[:3, 3]
        local = (w - TB[:3, 3]) @ TB[:3, :3]
        q = np.abs(local) - h
        sampled = np.min(np.sqrt((np.maximum(q, 0) ** 2).sum(axis=1)) + np.minimum(q.max(axis=1), 0))
        if sampled > 0.01:
            assert d <= sampled + 1e-9
            assert d >= sampled - sag


def test_golden_capsule_cylinder_against_dense_sampling():
    for _ in range(200):
        p0, p1 = rng.uniform(-0.6, 0.6, (2, 3))
        r, hl = rng.uniform(0.05, 0.3), rng.uniform(0.05, 0.3)
        v = ssv_convex_distance_xyz(*p0, *p1, 0.02, CYLINDER, r, hl, 0.0)
        s = np.linspace(0, 1, 20001)[:, None]
        P = p0 + s * (p1 - p0)
        dr, dz = np.hypot(P[:, 0], P[:, 1]) - r, np.abs(P[:, 2]) - hl
        sdf = np.hypot(np.maximum(dr, 0), np.maximum(dz, 0)) + np.minimum(np.maximum(dr, dz), 0)
        sampled = sdf.min() - 0.02
        assert v <= sampled + 1e-12
        assert v >= sampled - np.linalg.norm(p1 - p0) / 20000


def test_gjk_convex_mesh_against_triangles():
    mesh = trimesh.creation.icosphere(subdivisions=2, radius=0.2)
    HV, HF = _hull(np.asarray(mesh.vertices))
    edges = np.unique(np.sort(np.vstack([HF[:, [0, 1]], HF[:, [1, 2]], HF[:, [2, 0]]]), axis=1), axis=0)
    both = np.vstack([edges, edges[:, ::-1]])
    both = both[np.lexsort((both[:, 1], both[:, 0]))]
    adj_start = np.searchsorted(both[:, 0], np.arange(len(HV) + 1)).astype(np.int64)
    v, keep = np.empty(3), np.zeros(3, np.bool_)
    for _ in range(12):
        TA = _pose()
        p0, p1 = rng.uniform(-1.0, 1.0, (2, 3))  # a capsule core (radius 0.03)
        TB = np.eye(4)
        d = _gjk([MESH_CONVEX, CAPSULE], [[0, 0, 0], [0.03, 0, 0]], [TA, TB], segs=[[p0, p0], [p0, p1]], verts=HV,
                 vstart=(0, -1), adj_start=adj_start, adj=both[:, 1].copy())
        W = (TA[:3, :3] @ HV.T).T + TA[:3, 3]
        # brute force: points along the core against every hull triangle
        best = np.inf
        for x in p0 + np.linspace(0, 1, 201)[:, None] * (p1 - p0):
            near = HF[np.argsort(((W[HF].mean(axis=1) - x) ** 2).sum(axis=1))[:12]]  # the nearest faces suffice
            for f in near:
                best = min(best, _tri_closest(*(W[f[0]] - x), *(W[f[1]] - x), *(W[f[2]] - x), v, keep))
        best = np.sqrt(best) - 0.03
        if best > 1e-3:
            assert d - 0.03 <= best + 1e-9 and d - 0.03 >= best - np.linalg.norm(p1 - p0) / 200


def test_bounding_ssv_contains_points():
    for _ in range(50):
        P = rng.normal(size=(200, 3)) * rng.uniform(0.01, 1.0, 3) @ rpy_to_matrix(rng.uniform(-3, 3, 3)) + rng.normal(size=3)
        seg, R = bounding_ssv(P)
        d = np.array([segment_distance(seg[0], seg[1], p, p) for p in P])
        assert (d <= R).all()


def test_compiled_link_frames_match_kinematics():
    links = [
        Link(name="a", joint=Joint(dh=DH(a=0.3, alpha=0.4, d=0.2, theta=0.1))),
        Link(name="b", joint=Joint(type="prismatic", dh=DH(a=0.1, alpha=-0.7, d=0.3, theta=0.5))),
        Link(name="c", joint=Joint(type="revolute", dh=None, origin=Pose((0.1, 0.2, 0.3), (0.3, -0.2, 0.1)), axis=(0.2, 1.0, 0.3))),
        Link(name="d", joint=Joint(type="prismatic", dh=None, origin=Pose((0.0, 0.1, 0.0)), axis=(1.0, 0.0, 0.0))),
    ]
    for convention in ("standard", "modified"):
        m = compile_manipulator(Manipulator(links=links, dh_convention=convention, base=Pose((0.5, 0, 0.1), (0, 0, 0.3))))
        q = rng.normal(size=(25, 4))
        out = np.empty((25, 4, 4, 4))
        link_frames(m.joint_type, m.parent_T_joint, m.body_T_link, q, out)
        np.testing.assert_allclose(out, link_transforms(m, q), rtol=0, atol=1e-12)
