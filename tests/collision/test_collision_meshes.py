"""Mesh obstacles (and link meshes) against their primitive twins; file formats; the cache."""
import os

import numpy as np
import pytest
import trimesh
from collision_helpers import link, obj, planar_arm, scene

from raums_gui.collision import CollisionWorld, load_mesh
from raums_gui.model import Pose, Shape

BASE_X = Pose((0.0, 0.0, 0.0), (0.0, np.pi / 2, 0.0))  # prismatic joint along world x
Q = np.linspace(0.0, 3.0, 301)
CAPSULE_Y = Shape("capsule", radius=0.05, length=0.4, origin=Pose((0.0, 0.0, 0.0), (np.pi / 2, 0.0, 0.0)))
STL_TOL = 1e-6  # STL stores float32 vertices


def _slider_world(tmp_path, env, mesh_mode="auto", link_shape=CAPSULE_Y):
    sc = scene([link("slider", kind="prismatic", shapes=[link_shape])], env, base=BASE_X,
               source_path=str(tmp_path / "scene.json"))
    return CollisionWorld(sc, mesh_mode=mesh_mode)


def _box_curve(tmp_path, shape, mesh_mode="auto", pose=((1.5, 0.1, 0.0), (0.2, -0.1, 0.3))):
    w = _slider_world(tmp_path, [obj("box", shape, *pose)], mesh_mode)
    return w.sweep(Q, Q[:, None], distance_cap=np.inf)


@pytest.mark.parametrize("mode, atol", [("auto", STL_TOL), ("hull", STL_TOL), ("bvh", STL_TOL)])
def test_stl_box_matches_primitive_twin(tmp_path, mode, atol):
    trimesh.creation.box(extents=(0.4, 1.0, 0.4)).export(tmp_path / "box.stl")
    prim = _box_curve(tmp_path, Shape("box", size=(0.4, 1.0, 0.4)))
    mesh = _box_curve(tmp_path, Shape("mesh", file="box.stl"), mode)
    touching = prim.distance[:, 0] <= 0
    np.testing.assert_array_equal(mesh.contact, prim.contact)
    np.testing.assert_allclose(mesh.distance[~touching, 0], prim.distance[~touching, 0], rtol=0, atol=atol)
    assert mesh.first_contacts[0]["t"] == prim.first_contacts[0]["t"]
    if mode == "bvh":
        assert (mesh.distance[touching, 0] == 0).all()  # no depth from a BVH
    else:
        assert (mesh.distance[touching, 0] < 0).all()


def test_scaled_mesh_and_origin(tmp_path):
    trimesh.creation.box(extents=(1.0, 1.0, 1.0)).export(tmp_path / "cube.stl")
    origin = Pose((0.1, 0.0, 0.05), (0.0, 0.0, 0.4))
    prim = _box_curve(tmp_path, Shape("box", size=(0.4, 1.0, 0.2), origin=origin))
    mesh = _box_curve(tmp_path, Shape("mesh", file="cube.stl", scale=(0.4, 1.0, 0.2), origin=origin))
    _same_outside(mesh, prim, STL_TOL)


def _same_outside(mesh, prim, atol):
    """Same contacts; same distances where apart (penetration measures differ: FCL's depth for
    the mesh, the core's depth for the primitive)."""
    np.testing.assert_array_equal(mesh.contact, prim.contact)
    apart = ~prim.pair_contact
    np.testing.assert_allclose(mesh.distance[apart], prim.distance[apart], rtol=0, atol=atol)
    assert prim.contact.any()


@pytest.mark.parametrize("ext", ["obj", "ply", "off", "glb", "dae"])
def test_mesh_formats(tmp_path, ext):
    trimesh.creation.box(extents=(0.4, 1.0, 0.4)).export(tmp_path / f"box.{ext}")
    prim = _box_curve(tmp_path, Shape("box", size=(0.4, 1.0, 0.4)))
    mesh = _box_curve(tmp_path, Shape("mesh", file=f"box.{ext}"))
    _same_outside(mesh, prim, STL_TOL)


def test_mesh_path_resolved_against_scene_folder(tmp_path, monkeypatch):
    (tmp_path / "meshes").mkdir()
    trimesh.creation.box(extents=(0.4, 1.0, 0.4)).export(tmp_path / "meshes" / "box.stl")
    monkeypatch.chdir(os.path.dirname(tmp_path))  # not the scene's folder
    res = _box_curve(tmp_path, Shape("mesh", file="meshes/box.stl"))
    assert res.contact.any()
    absolute = _box_curve(tmp_path, Shape("mesh", file=str(tmp_path / "meshes" / "box.stl")))
    np.testing.assert_array_equal(absolute.distance, res.distance)


def test_non_convex_mesh_is_the_union_of_its_parts(tmp_path):
    """Two boxes in one (non-convex) mesh: its distance is the least of the two boxes'."""
    a = trimesh.creation.box(extents=(0.4, 0.4, 0.4), transform=trimesh.transformations.translation_matrix((0.0, 0.5, 0.0)))
    b = trimesh.creation.box(extents=(0.4, 0.4, 0.4), transform=trimesh.transformations.translation_matrix((0.5, -0.4, 0.0)))
    trimesh.util.concatenate([a, b]).export(tmp_path / "two.stl")
    mesh_w = _slider_world(tmp_path, [obj("two", Shape("mesh", file="two.stl"), (1.3, 0.0, 0.0))])
    assert mesh_w.parts[1].hull_obj is not None  # a BVH with its hull as the prefilter
    prim_w = _slider_world(tmp_path, [obj("a", Shape("box", size=(0.4, 0.4, 0.4)), (1.3, 0.5, 0.0)),
                                      obj("b", Shape("box", size=(0.4, 0.4, 0.4)), (1.8, -0.4, 0.0))])
    q = Q[::3]
    m = mesh_w.sweep(q, q[:, None], distance_cap=0.3)
    p = prim_w.sweep(q, q[:, None], distance_cap=np.inf)
    least = p.distance.min(axis=1)
    np.testing.assert_array_equal(m.contact, least <= 0)
    ok = m.exact[:, 0] & (least > 0)
    assert ok.sum() > 10
    np.testing.assert_allclose(m.distance[ok, 0], least[ok], rtol=0, atol=STL_TOL)
    # above the cap: a lower bound (the hull's distance), never above the true distance
    far = ~m.exact[:, 0]
    assert (m.distance[far, 0] > 0.3).all() and (m.distance[far, 0] <= least[far] + STL_TOL).all()
    # in mesh_mode "hull" the mesh is its hull: never farther than the true distance
    h = _slider_world(tmp_path, [obj("two", Shape("mesh", file="two.stl"), (1.3, 0.0, 0.0))], "hull").sweep(q, q[:, None], distance_cap=np.inf)
    assert (h.distance[:, 0] <= least + 1e-6).all()


def test_flat_mesh_floor_plate(tmp_path):
    """A single quad (no volume) works as a BVH with a joggled hull."""
    V = np.array([[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [1.0, 1.0, 0.0], [-1.0, 1.0, 0.0]])
    trimesh.Trimesh(V, [[0, 1, 2], [0, 2, 3]], process=False).export(tmp_path / "plate.stl")
    floor = obj("floor", Shape("mesh", file="plate.stl"), (0.0, 0.0, -0.3))
    w = CollisionWorld(scene(planar_arm([0.5], 0.05), [floor], source_path=str(tmp_path / "s.json")))
    q = np.linspace(0, 1, 11)
    res = w.sweep(q, q[:, None], distance_cap=np.inf)
    np.testing.assert_allclose(res.distance[:, 0], 0.25, rtol=0, atol=1e-9)


def test_link_mesh_against_primitive(tmp_path):
    trimesh.creation.capsule(height=0.4, radius=0.05, count=[32, 32]).export(tmp_path / "cap.stl")
    mesh_link = Shape("mesh", file="cap.stl", origin=CAPSULE_Y.origin)
    box = obj("box", Shape("box", size=(0.4, 1.0, 0.4)), (1.5, 0.0, 0.0))
    m = _slider_world(tmp_path, [box], link_shape=mesh_link).sweep(Q, Q[:, None], distance_cap=np.inf)
    p = _slider_world(tmp_path, [box]).sweep(Q, Q[:, None], distance_cap=np.inf)
    # a faceted capsule (32 sides) lies within the true one and within 0.5 % of its radius of it
    ok = p.distance[:, 0] > 0.01
    np.testing.assert_allclose(m.distance[ok, 0], p.distance[ok, 0], rtol=0, atol=0.05 * (1 - np.cos(np.pi / 32)) + 1e-6)
    assert abs(np.flatnonzero(m.contact)[0] - np.flatnonzero(p.contact)[0]) <= 1


def test_mesh_cache(tmp_path):
    trimesh.creation.icosphere(subdivisions=2).export(tmp_path / "ico.stl")
    path = str(tmp_path / "ico.stl")
    a = load_mesh(path, (1, 1, 1))
    assert load_mesh(path, (1.0, 1.0, 1.0)) is a
    b = load_mesh(path, (2, 2, 2))
    assert b is not a
    np.testing.assert_allclose(b.vertices, 2 * a.vertices, rtol=0, atol=0)
    env = [obj("ico", Shape("mesh", file="ico.stl"), (1.0, 0.0, 0.0))]
    w1 = _slider_world(tmp_path, env)
    w2 = _slider_world(tmp_path, env)
    assert w1.parts[1].mesh is w2.parts[1].mesh is a


def test_mirroring_scale(tmp_path):
    """scale (-1, 1, 1) mirrors the mesh through its frame's y-z plane."""
    off = trimesh.creation.box(extents=(0.4, 1.0, 0.4), transform=trimesh.transformations.translation_matrix((0.3, 0.0, 0.0)))
    off.export(tmp_path / "off.stl")
    for mode in ("auto", "bvh"):
        mirrored = _box_curve(tmp_path, Shape("mesh", file="off.stl", scale=(-1.0, 1.0, 1.0)), mode, pose=((1.5013, 0.0, 0.0), (0, 0, 0)))
        prim = _box_curve(tmp_path, Shape("box", size=(0.4, 1.0, 0.4)), pose=((1.2013, 0.0, 0.0), (0, 0, 0)))
        _same_outside(mirrored, prim, STL_TOL)
