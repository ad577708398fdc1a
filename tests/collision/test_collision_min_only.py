"""``sweep(..., min_only=True)`` — what result tables and ``raums check`` use: each sample's least
distance over the pairs and every contact exactly as the full sweep gives them, with the other
pairs' values lower bounds above the least. On arms of non-convex meshes (the case it speeds up)
and on a scene of primitives and meshes among objects."""
import numpy as np
import pytest
import trimesh
from collision_helpers import link, obj, scene

from raums_gui.collision import CollisionWorld
from raums_gui.model import Pose, Shape

SEED = 41
ATOL_SAME = 1e-12  # the same computation, searched in another order
ATOL_GJK = 1e-9  # a pair searched with another bound: GJK stops within its tolerance elsewhere


def non_convex_arm(tmp_path, n=5):
    """A folding arm of L-shaped (non-convex) links, so that links nest and face each other."""
    box_a = trimesh.creation.box(extents=(0.30, 0.06, 0.06))
    box_a.apply_translation((-0.15, 0.0, 0.0))
    box_b = trimesh.creation.box(extents=(0.06, 0.16, 0.06))
    box_b.apply_translation((-0.27, 0.08, 0.0))
    ell = trimesh.util.concatenate([box_a, box_b])
    ell = trimesh.Trimesh(ell.vertices, ell.faces)
    ell = ell.subdivide().subdivide()  # a few hundred triangles
    path = tmp_path / "ell.stl"
    ell.export(path)
    links = [link(f"l{i + 1}", a=0.3, alpha=0.4 * (-1) ** i, shapes=[Shape("mesh", file=str(path))]) for i in range(n)]
    env = [obj("post", Shape("cylinder", radius=0.05, length=1.0), (0.35, 0.25, 0.0)),
           obj("slab", Shape("box", size=(0.6, 0.6, 0.04)), (0.0, 0.0, -0.2))]
    return scene(links, env)


@pytest.mark.parametrize("cap", [0.0, 0.05, 0.3, np.inf])
def test_min_only_gives_the_same_least_distance_and_contacts(tmp_path, cap):
    s = non_convex_arm(tmp_path)
    world = CollisionWorld(s)
    rng = np.random.default_rng(SEED)
    q = rng.uniform(-2.5, 2.5, (120, s.manipulator.n))
    t = np.arange(len(q)) * 0.01
    full = world.sweep(t, q, distance_cap=cap)
    fast = world.sweep(t, q, distance_cap=cap, min_only=True)
    assert full.contact.any() and not full.contact.all()  # both kinds of sample are tried
    np.testing.assert_allclose(fast.min_distance, full.min_distance, rtol=0, atol=ATOL_SAME)
    np.testing.assert_array_equal(fast.contact, full.contact)
    np.testing.assert_array_equal(fast.pair_contact, full.pair_contact)
    assert [c["t"] for c in fast.first_contacts] == [c["t"] for c in full.first_contacts]
    # every pair's value is exact or a lower bound: never above the full sweep's exact values
    # (those below the cap), never below the sample's least distance
    exact = full.distance < cap
    assert exact.any() or cap == 0.0
    assert np.all(fast.distance[exact] <= full.distance[exact] + ATOL_GJK)
    assert np.all(fast.distance >= fast.min_distance[:, None] - ATOL_GJK)
