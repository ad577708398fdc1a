"""The compiled narrow phase against FCL's, shape by shape, on random poses (seeded)."""
import copy
import itertools
import zlib

import numpy as np
import pytest
import trimesh
from collision_helpers import link, obj, scene

from raums_gui.collision import CollisionWorld
from raums_gui.model import Pose, Shape

SHAPES = {
    "sphere": Shape("sphere", radius=0.1),
    "capsule": Shape("capsule", radius=0.05, length=0.4),
    "box": Shape("box", size=(0.3, 0.2, 0.1)),
    "cylinder": Shape("cylinder", radius=0.1, length=0.3),
    "convex-mesh": Shape("mesh", file="ico.stl"),
}


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    d = tmp_path_factory.mktemp("meshes")
    trimesh.creation.icosphere(subdivisions=2, radius=0.15).export(d / "ico.stl")
    return d


@pytest.mark.parametrize("a, b", list(itertools.combinations_with_replacement(SHAPES, 2)))
def test_compiled_agrees_with_fcl(folder, a, b):
    rng = np.random.default_rng(zlib.crc32(f"{a}-{b}".encode()))
    env = [obj(f"o{k}", SHAPES[b], rng.uniform(-0.5, 0.5, 3), rng.uniform(-np.pi, np.pi, 3)) for k in range(12)]
    shape = copy.deepcopy(SHAPES[a])
    shape.origin = Pose((0.3, 0.0, 0.0), (0.3, 0.2, 0.1))
    sc = scene([link("l1", alpha=0.7, shapes=[shape])], env, source_path=str(folder / "scene.json"))
    w = CollisionWorld(sc)
    t = np.linspace(0, 1, 120)
    q = 2 * np.pi * t[:, None]
    ours = w.sweep(t, q, distance_cap=np.inf)
    theirs = w.sweep(t, q, distance_cap=np.inf, analytic=False)
    assert ours.exact.all() and theirs.exact.all()
    d, f = ours.distance, theirs.distance
    clear = (np.abs(d) > 2e-3) & (np.abs(f) > 2e-3)
    np.testing.assert_array_equal(d[clear] <= 0, f[clear] <= 0)
    apart = clear & (d > 0)
    assert apart.sum() > 100
    err = np.abs(d - f)[apart]
    # FCL 0.7 (libccd GJK) is looser than the compiled kernels: its errors reach 1e-4..1e-2 m
    assert np.median(err) < 1e-4 and np.percentile(err, 90) < 2e-3
