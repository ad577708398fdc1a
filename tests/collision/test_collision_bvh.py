"""Non-convex meshes: the compiled sphere-tree search, its triangle distances, containment."""
import numpy as np
import pytest
import trimesh
from collision_helpers import link, obj, scene
from scipy.optimize import minimize

from raums_gui.collision import CollisionWorld
from raums_gui.collision.kernels.codes import MESH_BVH
from raums_gui.collision.kernels.distance import box_triangle_distance, segment_triangle_distance, triangle_triangle_distance
from raums_gui.collision.geometry import sphere_tree
from raums_gui.model import Pose, Shape
from raums_gui.spatial import rpy_to_matrix

rng = np.random.default_rng(31)
BASE_X = Pose((0.0, 0.0, 0.0), (0.0, np.pi / 2, 0.0))  # prismatic joint along world x
CAPSULE_Y = Shape("capsule", radius=0.05, length=0.4, origin=Pose((0.0, 0.0, 0.0), (np.pi / 2, 0.0, 0.0)))


def _qp(f, n_free, bounds, tri_vars):
    """min f(x) with a triangle's barycentric (s, t) >= 0, s + t <= 1 among the variables."""
    cons = [{"type": "ineq", "fun": (lambda x, i=i: 1.0 - x[i] - x[i + 1])} for i in tri_vars]
    best = np.inf
    for _ in range(4):
        x0 = np.array([rng.uniform(lo, hi) for lo, hi in bounds])
        for i in tri_vars:
            x0[i], x0[i + 1] = 0.3, 0.3
        r = minimize(f, x0, method="SLSQP", bounds=bounds, constraints=cons, options={"ftol": 1e-15, "maxiter": 1000})
        best = min(best, np.sqrt(max(r.fun, 0.0)))
    return best


def _tri():
    return rng.normal(size=(3, 3)) * 0.4


def test_segment_triangle_distance():
    for _ in range(60):
        p0, p1 = rng.normal(size=(2, 3)) * 0.5
        T = _tri()
        d = segment_triangle_distance(*p0, *p1, *T.ravel())
        f = lambda x: (((p0 + x[0] * (p1 - p0)) - (T[0] + x[1] * (T[1] - T[0]) + x[2] * (T[2] - T[0]))) ** 2).sum()
        ref = _qp(f, 3, [(0, 1), (0, 1), (0, 1)], [1])
        np.testing.assert_allclose(d, ref, rtol=0, atol=1e-6)


def test_box_triangle_distance():
    for _ in range(60):
        h = rng.uniform(0.05, 0.3, 3)
        T = _tri() + rng.normal(size=3) * 0.3
        d = box_triangle_distance(*h, np.ascontiguousarray(T), np.empty(8))
        f = lambda x: (((T[0] + x[0] * (T[1] - T[0]) + x[1] * (T[2] - T[0])) - x[2:]) ** 2).sum()
        ref = _qp(f, 5, [(0, 1), (0, 1)] + [(-v, v) for v in h], [0])
        np.testing.assert_allclose(d, ref, rtol=0, atol=1e-6)


def test_triangle_triangle_distance():
    for _ in range(60):
        A, B = _tri(), _tri() + rng.normal(size=3) * 0.3
        d = triangle_triangle_distance(np.ascontiguousarray(A), np.ascontiguousarray(B))
        f = lambda x: (((A[0] + x[0] * (A[1] - A[0]) + x[1] * (A[2] - A[0])) - (B[0] + x[2] * (B[1] - B[0]) + x[3] * (B[2] - B[0]))) ** 2).sum()
        ref = _qp(f, 4, [(0, 1)] * 4, [0, 2])
        np.testing.assert_allclose(d, ref, rtol=0, atol=1e-6)


def test_sphere_tree_bounds_its_triangles():
    m = trimesh.creation.torus(major_radius=0.3, minor_radius=0.05, major_sections=24, minor_sections=12)
    c, r, left, right, start, count, tris, half = sphere_tree(np.asarray(m.vertices), np.asarray(m.faces))
    assert count.sum() == len(m.faces) and (count <= 4).all()

    def leaves(nd):
        if count[nd]:
            return list(range(start[nd], start[nd] + count[nd]))
        return leaves(left[nd]) + leaves(right[nd])

    for nd in range(len(c)):
        pts = tris[leaves(nd)].reshape(-1, 3)
        assert (np.linalg.norm(pts - c[nd], axis=1) <= r[nd]).all()


@pytest.fixture(scope="module")
def torus(tmp_path_factory):
    d = tmp_path_factory.mktemp("torus")
    trimesh.creation.torus(major_radius=0.3, minor_radius=0.06, major_sections=64, minor_sections=32).export(d / "torus.stl")
    return d


def _torus_distance(p, R=0.3, r=0.06):
    """Distance from points to the true torus (axis z at the origin)."""
    return np.hypot(np.hypot(p[..., 0], p[..., 1]) - R, p[..., 2]) - r


@pytest.mark.parametrize("name, shape", [("sphere", Shape("sphere", radius=0.05)), ("capsule", CAPSULE_Y),
                                         ("box", Shape("box", size=(0.1, 0.3, 0.1))),
                                         ("cylinder", Shape("cylinder", radius=0.04, length=0.3,
                                                            origin=Pose((0, 0, 0), (np.pi / 2, 0, 0))))])
def test_link_through_a_torus(torus, name, shape):
    """The link slides along the ring's axis (world x) through its hole. Compared with FCL's BVH
    (the same triangles) and, for spheres and capsules, with the true torus."""
    ring = obj("ring", Shape("mesh", file="torus.stl"), (1.5, 0.0, 0.0), (0.0, np.pi / 2, 0.0))
    w = CollisionWorld(scene([link("slider", kind="prismatic", shapes=[shape])], [ring], base=BASE_X,
                             source_path=str(torus / "s.json")))
    assert w.parts[1].kind == MESH_BVH
    q = np.linspace(0.8, 2.2, 141)
    ours = w.sweep(q, q[:, None], distance_cap=np.inf)
    theirs = w.sweep(q, q[:, None], distance_cap=np.inf, analytic=False)
    np.testing.assert_array_equal(ours.contact, theirs.contact)
    apart = ~ours.contact
    err = np.abs(ours.distance[apart, 0] - theirs.distance[apart, 0])
    assert np.median(err) < 1e-6
    if name in ("sphere", "capsule"):
        # against the true torus, within the facets' sag (inside on the outer rim, outside on the
        # saddle-shaped inner side that faces the axis)
        ends = [(0.0, -0.2, 0.0), (0.0, 0.2, 0.0)] if name == "capsule" else [(0.0, 0.0, 0.0)]
        rr = 0.05
        s = np.linspace(0, 1, 401)
        best = np.full(len(q), np.inf)
        for k, qq in enumerate(q):
            a, b = np.array(ends[0]), np.array(ends[-1])
            pts = a + s[:, None] * (b - a) + np.array([qq, 0.0, 0.0])
            local = (pts - [1.5, 0.0, 0.0]) @ rpy_to_matrix((0.0, np.pi / 2, 0.0))
            best[k] = _torus_distance(local).min() - rr
        sag = 0.3 * (1 - np.cos(np.pi / 64)) + 0.06 * (1 - np.cos(np.pi / 32)) + 1e-6
        ok = best > 0
        assert ok.sum() > 50
        np.testing.assert_allclose(ours.distance[ok, 0], best[ok], rtol=0, atol=sag)


def test_mesh_mesh(torus, tmp_path):
    """A BVH link mesh against a BVH obstacle mesh: exact triangle pairs, checked against FCL's
    BVH-BVH distance (exact triangle distances there too)."""
    trimesh.creation.box(extents=(0.2, 0.6, 0.2)).export(tmp_path / "bar.stl")
    bar = Shape("mesh", file=str(tmp_path / "bar.stl"))
    ring = obj("ring", Shape("mesh", file="torus.stl"), (1.5, 0.0, 0.1), (0.0, 0.4, 0.2))
    w = CollisionWorld(scene([link("slider", kind="prismatic", shapes=[bar])], [ring], base=BASE_X,
                             source_path=str(torus / "s.json")), mesh_mode="bvh")
    assert [p.kind for p in w.parts] == [MESH_BVH, MESH_BVH]
    q = np.linspace(0.5, 2.5, 101)
    ours = w.sweep(q, q[:, None], distance_cap=np.inf)
    theirs = w.sweep(q, q[:, None], distance_cap=np.inf, analytic=False)
    np.testing.assert_array_equal(ours.contact, theirs.contact)
    apart = ~ours.contact
    assert ours.contact.any() and apart.sum() > 20
    np.testing.assert_allclose(ours.distance[apart, 0], theirs.distance[apart, 0], rtol=0, atol=1e-6)


def test_inside_a_closed_mesh_is_contact(tmp_path):
    """A small ball deep inside a closed non-convex mesh touches no triangle, yet is in contact;
    inside the hull but outside the solid (a notch) it is not."""
    a = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    b = trimesh.creation.box(extents=(1.0, 1.0, 1.0), transform=trimesh.transformations.translation_matrix((1.5, 1.5, 0.0)))
    trimesh.util.concatenate([a, b]).export(tmp_path / "two.stl")  # two closed cubes apart
    block = obj("block", Shape("mesh", file="two.stl"), (0.0, 0.0, 0.0))
    links = [link("ball", kind="prismatic", shapes=[Shape("sphere", radius=0.05)])]
    w = CollisionWorld(scene(links, [block], base=BASE_X, source_path=str(tmp_path / "s.json")))
    assert w.parts[1].kind == MESH_BVH and w.parts[1].mesh.watertight
    # along x at y = z = 0: inside cube a for x in (-0.45, 0.45); at 0.9 between the cubes,
    # inside their hull; at 1.3 outside the hull
    q = np.array([-0.2, 0.0, 0.2, 0.9, 1.3])
    res = w.sweep(q, q[:, None], distance_cap=np.inf)
    np.testing.assert_array_equal(res.contact, [True, True, True, False, False])
    np.testing.assert_allclose(res.distance[3:, 0], [0.4 - 0.05, 0.8 - 0.05], rtol=0, atol=1e-6)
    assert (res.distance[:3, 0] == 0).all()
    # and the reverse: the mesh inside a big box link
    links = [link("crate", kind="prismatic", shapes=[Shape("box", size=(5.0, 5.0, 5.0))])]
    w = CollisionWorld(scene(links, [block], base=BASE_X, source_path=str(tmp_path / "s.json")))
    assert w.sweep([0.0], [[0.0]]).contact[0]


@pytest.mark.parametrize("F", [1, 2, 3, 4, 5, 9, 10, 17, 20, 40, 80, 160, 333])
def test_sphere_tree_sizes(F):
    """Every triangle in exactly one leaf, for counts that split unevenly."""
    V = rng.normal(size=(3 * F, 3))
    c, r, left, right, start, count, tris, half = sphere_tree(V, np.arange(3 * F).reshape(F, 3))
    assert count.sum() == F and (count[count > 0] <= 4).all()
    assert len(c) <= 2 * F
    leaves = np.flatnonzero(count)
    covered = np.concatenate([np.arange(start[k], start[k] + count[k]) for k in leaves])
    np.testing.assert_array_equal(np.sort(covered), np.arange(F))
    np.testing.assert_allclose(np.sort(tris.reshape(-1, 3), axis=0), np.sort(V, axis=0), rtol=0, atol=0)
