"""Bad geometry raises GeometryError (a SceneError) naming the scene place and the problem."""
import numpy as np
import pytest
import trimesh
from collision_helpers import link, obj, planar_arm, scene

from raums_gui.collision import CollisionWorld, GeometryError
from raums_gui.model import Pose, SceneError, Shape


def _world_with_object(tmp_path, shape, **kw):
    env = [obj("ok", Shape("sphere", radius=0.1), (2.0, 0.0, 0.0)), obj("bad", shape)]
    return CollisionWorld(scene(planar_arm([1.0]), env, source_path=str(tmp_path / "scene.json")), **kw)


def _raises(tmp_path, shape, place, words):
    with pytest.raises(GeometryError) as info:
        _world_with_object(tmp_path, shape)
    e = info.value
    assert isinstance(e, SceneError)
    assert e.place == place
    for w in words:
        assert w in e.problem, e.problem
    assert e.file == str(tmp_path / "scene.json")
    assert str(e).startswith(f"{tmp_path / 'scene.json'}: {place}: ")
    return e


def test_missing_mesh_file(tmp_path):
    _raises(tmp_path, Shape("mesh", file="nowhere.stl"), "environment[1].shape.file", ["not found", "nowhere.stl"])


def test_unreadable_mesh_file(tmp_path):
    (tmp_path / "junk.stl").write_bytes(b"\x00\x01 this is not an STL file \xff" * 3)
    _raises(tmp_path, Shape("mesh", file="junk.stl"), "environment[1].shape.file", ["junk.stl"])


def test_unknown_mesh_format(tmp_path):
    (tmp_path / "model.xyz123").write_text("solid nothing\n")
    _raises(tmp_path, Shape("mesh", file="model.xyz123"), "environment[1].shape.file", ["cannot read the mesh", "not supported"])


def test_mesh_without_triangles(tmp_path):
    (tmp_path / "empty.obj").write_text("# no faces\nv 0 0 0\nv 1 0 0\n")
    _raises(tmp_path, Shape("mesh", file="empty.obj"), "environment[1].shape.file", ["no triangles"])


def test_degenerate_mesh(tmp_path):
    V = np.array([[0.0, 0, 0], [1.0, 0, 0], [2.0, 0, 0]])
    trimesh.Trimesh(V, [[0, 1, 2]], process=False).export(tmp_path / "line.obj")
    _raises(tmp_path, Shape("mesh", file="line.obj"), "environment[1].shape.file", ["degenerate"])


def test_missing_link_mesh_names_the_link_shape(tmp_path):
    links = [link("l1", a=1.0), link("l2", a=1.0, shapes=[Shape("sphere", radius=0.1), Shape("mesh", file="gone.dae")])]
    with pytest.raises(GeometryError) as info:
        CollisionWorld(scene(links, source_path=str(tmp_path / "scene.json")))
    assert info.value.place == "manipulator.links[1].shapes[1].file"


@pytest.mark.parametrize(
    "shape, place",
    [
        (Shape("box", size=(1.0, 0.0, 1.0)), "environment[1].shape.size[1]"),
        (Shape("box", size=(1.0, 1.0, -2.0)), "environment[1].shape.size[2]"),
        (Shape("box", size=(1.0, 1.0)), "environment[1].shape.size"),
        (Shape("sphere", radius=0.0), "environment[1].shape.radius"),
        (Shape("sphere", radius=-0.1), "environment[1].shape.radius"),
        (Shape("sphere", radius=None), "environment[1].shape.radius"),
        (Shape("cylinder", radius=0.1, length=0.0), "environment[1].shape.length"),
        (Shape("cylinder", radius=-0.1, length=1.0), "environment[1].shape.radius"),
        (Shape("capsule", radius=0.1, length=-1.0), "environment[1].shape.length"),
        (Shape("capsule", radius=0.0, length=1.0), "environment[1].shape.radius"),
        (Shape("mesh", file="x.stl", scale=(1.0, 0.0, 1.0)), "environment[1].shape.scale[1]"),
        (Shape("mesh", file=""), "environment[1].shape.file"),
        (Shape("cone", radius=1.0), "environment[1].shape.type"),
    ],
)
def test_bad_sizes(tmp_path, shape, place):
    e = _raises(tmp_path, shape, place, [])
    assert e.problem


def test_zero_length_capsule_is_a_sphere(tmp_path):
    w = _world_with_object(tmp_path, Shape("capsule", radius=0.2, length=0.0, origin=Pose((0.5, 0.6, 0.0))))
    d = w.check_state([0.0])[("l1", "bad")]
    np.testing.assert_allclose(d, 0.6 - 0.2 - 0.05, rtol=0, atol=1e-12)


def test_bad_allowed_pair(tmp_path):
    sc = scene(planar_arm([1.0, 1.0, 1.0]), [obj("ball", Shape("sphere", radius=0.1), (3.0, 0, 0))])
    with pytest.raises(GeometryError) as info:
        CollisionWorld(sc, allowed_pairs=[["l1", "l3"], ["l1", "nobody"]])
    assert info.value.place == "manipulator.allowed_collisions[1]" and "nobody" in info.value.problem
    with pytest.raises(GeometryError):
        CollisionWorld(sc, allowed_pairs=[["l1"]])
    with pytest.raises(GeometryError):
        CollisionWorld(sc, allowed_pairs=[["l1", "l1"]])


def test_bad_mesh_mode():
    with pytest.raises(ValueError):
        CollisionWorld(scene(planar_arm([1.0])), mesh_mode="voxels")
