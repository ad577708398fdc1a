"""Clearance curves against hand-computed values; what ``distance`` means above the cap."""
import numpy as np
import pytest
from collision_helpers import link, obj, planar_arm, scene

from raums_gui.collision import CollisionWorld
from raums_gui.model import Pose, Shape

# A prismatic joint along world x: the base turns the joint's z axis onto x (Ry(pi/2): z -> x,
# y -> y), so the link frame origin is at (q, 0, 0) and the link frame's y axis is world y.
BASE_X = Pose((0.0, 0.0, 0.0), (0.0, np.pi / 2, 0.0))
Q = np.linspace(0.0, 3.0, 601)
T = Q.copy()


def _slider(shape):
    return [link("slider", kind="prismatic", shapes=[shape])]


def test_sphere_sphere_signed_curve():
    ball = obj("ball", Shape("sphere", radius=0.2), (2.0, 0.1, 0.0))
    w = CollisionWorld(scene(_slider(Shape("sphere", radius=0.1)), [ball], base=BASE_X))
    res = w.sweep(T, Q[:, None], distance_cap=np.inf)
    expect = np.hypot(2.0 - Q, 0.1) - 0.3
    np.testing.assert_allclose(res.distance[:, 0], expect, rtol=0, atol=1e-12)
    assert res.exact.all()
    assert res.distance[:, 0].min() < -0.15  # penetration is signed
    # spheres are exact whatever the cap
    np.testing.assert_allclose(w.sweep(T, Q[:, None]).distance[:, 0], expect, rtol=0, atol=1e-12)


CAPSULE_Y = Shape("capsule", radius=0.05, length=0.4, origin=Pose((0.0, 0.0, 0.0), (np.pi / 2, 0.0, 0.0)))  # core x=q, y in [-0.2, 0.2]


def test_capsule_box_edge_curve():
    """Box x in [1.3, 1.7], y in [0.3, 0.7]: the core's end (q, 0.2) meets the box's edge region."""
    box = obj("box", Shape("box", size=(0.4, 0.4, 0.4)), (1.5, 0.5, 0.0))
    w = CollisionWorld(scene(_slider(CAPSULE_Y), [box], base=BASE_X))
    res = w.sweep(T, Q[:, None], distance_cap=np.inf)
    dx = np.maximum.reduce([1.3 - Q, np.zeros_like(Q), Q - 1.7])
    expect = np.hypot(dx, 0.1) - 0.05
    np.testing.assert_allclose(res.distance[:, 0], expect, rtol=0, atol=1e-12)
    assert not res.contact.any()
    # FCL's GJK (libccd) only approaches the distance from above, and not always closely: here
    # its median error is ~1e-8 m but one sample is 2 cm off (python-fcl 0.7.0.11)
    fcl_d = w.sweep(T, Q[:, None], distance_cap=np.inf, analytic=False).distance[:, 0]
    assert (fcl_d >= expect - 1e-9).all()
    assert np.median(np.abs(fcl_d - expect)) < 1e-6


def test_capsule_box_face_curve_signed_through_the_box():
    """Box x in [1.3, 1.7], y in [-0.5, 0.5]: the core crosses the box; inside, the value is
    -(depth of the core) - r, here max(|q - 1.5| - 0.2, -0.2) - 0.05."""
    box = obj("wall", Shape("box", size=(0.4, 1.0, 0.4)), (1.5, 0.0, 0.0))
    w = CollisionWorld(scene(_slider(CAPSULE_Y), [box], base=BASE_X))
    res = w.sweep(T, Q[:, None], distance_cap=np.inf)
    expect = np.maximum(np.abs(Q - 1.5) - 0.2, -0.2) - 0.05
    np.testing.assert_allclose(res.distance[:, 0], expect, rtol=0, atol=1e-9)
    first = np.flatnonzero(res.contact)[0]
    assert Q[first] >= 1.25 - 1e-12 and Q[first - 1] < 1.25
    c = res.first_contacts[0]
    assert (c["link"], c["object"]) == ("slider", "wall")
    np.testing.assert_allclose(c["t"], T[first], rtol=0, atol=0)
    np.testing.assert_allclose(c["distance"], expect[first], rtol=0, atol=1e-9)


def test_cylinder_link_against_box_curve():
    """A cylinder (compiled GJK against the box) along world y: radius 0.05, y in [-0.2, 0.2]."""
    cyl = Shape("cylinder", radius=0.05, length=0.4, origin=Pose((0.0, 0.0, 0.0), (np.pi / 2, 0.0, 0.0)))
    box = obj("box", Shape("box", size=(0.4, 0.4, 0.4)), (1.5, 0.5, 0.0))
    w = CollisionWorld(scene(_slider(cyl), [box], base=BASE_X))
    q = Q[Q < 1.2]
    res = w.sweep(q, q[:, None], distance_cap=np.inf)
    # the cylinder's rim edge (q + 0.05, 0.2) is nearest the box edge (1.3, 0.3)
    expect = np.hypot(1.3 - (q + 0.05), 0.1)
    np.testing.assert_allclose(res.distance[:, 0], expect, rtol=0, atol=1e-9)


def test_far_object_never_reported_and_cap_semantics():
    near = obj("near", Shape("box", size=(0.4, 1.0, 0.4)), (1.5, 0.0, 0.0))
    far = obj("far", Shape("box", size=(1.0, 1.0, 1.0)), (10.0, 10.0, 10.0))
    w = CollisionWorld(scene(_slider(CAPSULE_Y), [near, far], base=BASE_X))
    cap = 0.1
    res = w.sweep(T, Q[:, None], distance_cap=cap)
    exact = w.sweep(T, Q[:, None], distance_cap=np.inf)
    assert [c["object"] for c in res.first_contacts] == ["near"]
    p_far = res.pair_index("slider", "far")
    assert not res.pair_contact[:, p_far].any()
    assert (res.distance[:, p_far] > cap).all() and not res.exact[:, p_far].any()
    # exact where within the cap; above it a lower bound that is itself above the cap
    d, e = res.distance, exact.distance
    within = e <= cap
    assert res.exact[within].all()
    np.testing.assert_allclose(d[within], e[within], rtol=0, atol=1e-12)
    assert (d[~res.exact] > cap).all() and (d[~res.exact] <= e[~res.exact] + 1e-12).all()
    np.testing.assert_allclose(res.min_distance[res.min_distance <= cap], exact.min_distance[res.min_distance <= cap],
                               rtol=0, atol=1e-12)
    # the far box's exact distance (its nearest corner (9.5, 9.5, 9.5) to the core)
    core_y = np.clip(9.5, -0.2, 0.2)
    expect = np.sqrt((9.5 - np.minimum(Q, 9.5)) ** 2 + (9.5 - core_y) ** 2 + 9.5**2) - 0.05
    np.testing.assert_allclose(exact.distance[:, p_far], expect, rtol=0, atol=1e-9)


def test_contacts_only_mode():
    box = obj("wall", Shape("box", size=(0.4, 1.0, 0.4)), (1.5, 0.0, 0.0))
    w = CollisionWorld(scene(_slider(CAPSULE_Y), [box], base=BASE_X))
    full = w.sweep(T, Q[:, None])
    fast = w.sweep(T, Q[:, None], distances=False)
    np.testing.assert_array_equal(fast.contact, full.contact)
    np.testing.assert_allclose(fast.distance[fast.contact], full.distance[full.contact], rtol=0, atol=1e-12)
    assert (fast.distance[~fast.contact] > 0).all()
    assert fast.first_contacts == full.first_contacts
    assert fast.distance_cap == 0.0


def test_min_distance_contact_pair_and_check_state():
    ball = obj("ball", Shape("sphere", radius=0.1), (0.8 * np.cos(0.9), 0.8 * np.sin(0.9), 0.0))
    wall = obj("wall", Shape("box", size=(0.2, 2.0, 0.5)), (1.3, 0.0, 0.0))
    w = CollisionWorld(scene(planar_arm([1.0]), [ball, wall]))
    assert w.pairs == [("l1", "ball"), ("l1", "wall")]
    t = np.linspace(0, 1.2, 121)
    res = w.sweep(t, t[:, None], distance_cap=np.inf)
    np.testing.assert_allclose(res.min_distance, res.distance.min(axis=1), rtol=0, atol=0)
    # at q = 0 the tip (1.05 with the radius) is 0.15 from the wall's face at x = 1.2
    d0 = w.check_state([0.0])
    assert set(d0) == {("l1", "ball"), ("l1", "wall")}
    np.testing.assert_allclose(d0[("l1", "wall")], 0.15, rtol=0, atol=1e-12)
    np.testing.assert_allclose(d0[("l1", "ball")], 0.8 * np.sin(0.9) - 0.15, rtol=0, atol=1e-12)
    d_in = w.check_state([0.9])
    assert d_in[("l1", "ball")] < 0 < d_in[("l1", "wall")]
    assert w.colliding_links([0.9]) == {"l1", "ball"}
    assert w.colliding_links([0.0]) == set()
    assert set(res.contact_pair[res.contact]) == {"l1/ball"}
    assert res.pair_labels == ["l1/ball", "l1/wall"]


def test_input_checks():
    w = CollisionWorld(scene(planar_arm([1.0]), [obj("ball", Shape("sphere", radius=0.1), (2, 0, 0))]))
    with pytest.raises(ValueError):
        w.sweep(np.zeros(3), np.zeros((3, 2)))
    with pytest.raises(ValueError):
        w.sweep(np.zeros(2), np.zeros((3, 1)))
    with pytest.raises(ValueError):
        w.sweep(np.zeros(1), np.array([[np.nan]]))
    one = w.sweep([0.0], [0.0])  # a single configuration as (n,)
    assert one.distance.shape == (1, 1)


def test_no_pairs():
    w = CollisionWorld(scene(planar_arm([1.0])))
    res = w.sweep(np.zeros(4), np.zeros((4, 1)))
    assert res.pairs == [] and res.distance.shape == (4, 0)
    assert np.isinf(res.min_distance).all() and not res.contact.any() and res.first_contacts == []
