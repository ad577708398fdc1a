"""The one shared mesh cache (raums_gui.io.meshes): reading once for every caller and thread,
scaling, display decimation, and mesh paths rewritten for a scene saved elsewhere."""
from __future__ import annotations

import os
import threading

import numpy as np
import pytest
import trimesh

from raums_gui.collision import clear_mesh_cache
from raums_gui.collision import load_mesh as collision_mesh
from raums_gui.io import meshes
from raums_gui.io.meshes import (
    DISPLAY_MAX_FACES, MeshError, cached_display_mesh, display_mesh, load_mesh, mesh_shapes, rebased_mesh_files,
    resolve_shape_file,
)
from raums_gui.model.components import EnvironmentObject, Joint, Link, Manipulator, Pose, Scene, Shape

RTOL_FLOAT32 = 1e-6  # STL stores single-precision vertices


@pytest.fixture(autouse=True)
def fresh_cache():
    clear_mesh_cache()
    yield
    clear_mesh_cache()


@pytest.fixture
def reads(monkeypatch):
    """How often each file is really read (the cache's own reader, counted)."""
    counts: dict = {}
    real = meshes._read

    def counting(path):
        counts[path] = counts.get(path, 0) + 1
        return real(path)

    monkeypatch.setattr(meshes, "_read", counting)
    return counts


def write_sphere(path, subdivisions=3, radius=0.1):
    trimesh.creation.icosphere(subdivisions=subdivisions, radius=radius).export(path)
    return str(path)


def test_one_read_serves_the_view_and_the_collision_checker(tmp_path, reads):
    path = write_sphere(tmp_path / "ball.stl")
    raw = load_mesh(path)
    assert load_mesh(path) is raw and not raw.vertices.flags.writeable
    V, F = display_mesh(path, (1.0, 1.0, 2.0))
    geom = collision_mesh(path, (1.0, 1.0, 2.0))
    assert list(reads.values()) == [1]
    np.testing.assert_allclose(np.ptp(V, axis=0), [0.2, 0.2, 0.4], rtol=RTOL_FLOAT32)
    np.testing.assert_allclose(np.ptp(geom.vertices, axis=0), [0.2, 0.2, 0.4], rtol=RTOL_FLOAT32)
    assert geom.is_convex and len(geom.vertices) == 642  # STL's repeated corners merged for collision
    assert cached_display_mesh(path, (1.0, 1.0, 2.0))[0] is V
    assert cached_display_mesh(path) is None  # another scale: not made yet


def test_threads_asking_at_once_read_the_file_once(tmp_path, reads):
    path = write_sphere(tmp_path / "ball.stl", subdivisions=5)
    out, barrier = [], threading.Barrier(6)

    def ask():
        barrier.wait()
        out.append(display_mesh(path))

    threads = [threading.Thread(target=ask) for _ in range(6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert list(reads.values()) == [1]
    assert len(out) == 6 and len({id(v) for v, _ in out}) <= 6
    for v, f in out:
        np.testing.assert_array_equal(v, out[0][0])
        np.testing.assert_array_equal(f, out[0][1])


def test_an_edited_file_is_read_again(tmp_path, reads):
    path = write_sphere(tmp_path / "ball.stl", radius=0.1)
    assert np.ptp(load_mesh(path).vertices[:, 0]) == pytest.approx(0.2)
    write_sphere(tmp_path / "ball.stl", radius=0.3, subdivisions=2)
    os.utime(path, ns=(1, 10**18))  # a different modification time, whatever the clock's grain
    assert np.ptp(load_mesh(path).vertices[:, 0]) == pytest.approx(0.6)
    assert list(reads.values()) == [2]


def test_large_meshes_are_decimated_for_display_only(tmp_path):
    path = write_sphere(tmp_path / "dense.stl", subdivisions=6)  # 81,920 triangles
    V, F = display_mesh(path)
    assert DISPLAY_MAX_FACES * 0.5 < len(F) <= DISPLAY_MAX_FACES * 1.02
    assert V.dtype == np.float32 and F.dtype == np.int32 and not V.flags.writeable
    r = np.linalg.norm(V, axis=1)
    np.testing.assert_allclose(r, 0.1, rtol=0.02)  # still the same sphere
    assert len(load_mesh(path).faces) == 81920  # collision keeps every triangle
    small_V, small_F = display_mesh(path, max_faces=500)
    assert len(small_F) <= 510


def test_a_mirroring_scale_keeps_normals_outward(tmp_path):
    path = write_sphere(tmp_path / "ball.stl", subdivisions=2)
    for scale in ((-1.0, 1.0, 1.0), (1.0, 1.0, 1.0), (-1.0, -1.0, -1.0)):
        V, F = display_mesh(path, scale)
        assert trimesh.Trimesh(V, F, process=True).volume > 0, scale
        assert load_mesh(path, scale).volume > 0, scale


@pytest.mark.parametrize("content, words", [
    (None, ["cannot read the mesh", "No such file"]),
    (b"\x00\x01 not an STL \xff" * 3, ["nonsense.stl"]),
])
def test_bad_files_raise_mesh_errors_naming_the_file(tmp_path, content, words):
    path = tmp_path / "nonsense.stl"
    if content is not None:
        path.write_bytes(content)
    with pytest.raises(MeshError) as info:
        display_mesh(str(path))
    assert str(info.value).startswith(str(path))
    for w in words:
        assert w in str(info.value)
    with pytest.raises(MeshError, match="non-zero"):
        write_sphere(tmp_path / "ok.stl")
        load_mesh(str(tmp_path / "ok.stl"), (1.0, 0.0, 1.0))


def test_resolve_shape_file(tmp_path):
    scene_file = tmp_path / "scenes" / "a.json"
    assert resolve_shape_file("meshes/x.stl", scene_file) == str(tmp_path / "scenes" / "meshes" / "x.stl")
    assert resolve_shape_file("file:///opt/x.stl", scene_file) == "/opt/x.stl"
    assert resolve_shape_file("/opt/../opt/x.stl") == "/opt/x.stl"


def test_rebased_mesh_files_keep_naming_the_same_files(tmp_path):
    link = Link("a", Joint("revolute", dh=None, origin=Pose(), axis=(0, 0, 1)), mass=1.0,
                shapes=[Shape("mesh", file="meshes/a.stl")],
                visual_shapes=[Shape("mesh", file=str(tmp_path / "vendor" / "a.dae")), Shape("box", size=(1, 1, 1))])
    scene = Scene(manipulator=Manipulator(links=[link]),
                  environment=[EnvironmentObject("floor", Shape("mesh", file="package://floor/f.stl"), Pose())])
    assert [s.file for s in mesh_shapes(scene)] == ["meshes/a.stl", str(tmp_path / "vendor" / "a.dae"),
                                                   "package://floor/f.stl"]
    old = tmp_path / "scenes" / "arm.json"
    new = tmp_path / "elsewhere" / "deep" / "arm.json"
    moved = {s.file: f for s, f in rebased_mesh_files(scene, old, new)}
    assert moved == {"meshes/a.stl": "../../scenes/meshes/a.stl"}  # absolute and URIs left alone
    moved = {s.file: f for s, f in rebased_mesh_files(scene, old, new, absolute_too=True)}
    assert moved[str(tmp_path / "vendor" / "a.dae")] == "../../vendor/a.dae"
    assert rebased_mesh_files(scene, old, tmp_path / "scenes" / "copy.json") == []  # same folder
    for shape, file in rebased_mesh_files(scene, old, new, absolute_too=True):
        before = resolve_shape_file(shape.file, old)
        assert resolve_shape_file(file, new) == before
