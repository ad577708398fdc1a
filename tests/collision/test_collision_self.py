"""Self-collision: non-adjacent links, allowed pairs, default capsules from the model's frames."""
import numpy as np
import pytest
from collision_helpers import capsule_along_x, link, obj, planar_arm, scene

from raums_gui.collision import CollisionWorld
from raums_gui.collision.kernels import segment_distance
from raums_gui.model import Joint, Link, Pose, Shape, compile_manipulator
from raums_gui.kinematics import link_transforms

R = 0.05


def _fold():
    """Three links (1.0, 0.3, 1.0 m) in the plane; joint 2 folds from 0 to 2.9 rad, so link 3
    comes back over link 1."""
    t = np.linspace(0.0, 1.0, 1001)
    q = np.column_stack([np.zeros_like(t), 2.9 * t, np.zeros_like(t)])
    return t, q


def _segments(model, q, lengths):
    """Link cores (world) of the planar arm: from each link frame back along its x by a."""
    T = link_transforms(model, q)
    ends = T[..., :3, 3]
    starts = ends - T[..., :3, 0] * np.asarray(lengths)[:, None]
    return starts, ends


def test_folding_arm_touches_itself():
    lengths = [1.0, 0.3, 1.0]
    sc = scene(planar_arm(lengths, R))
    w = CollisionWorld(sc)
    assert w.pairs == [("l1", "l3")] and w.self_collision.tolist() == [True]
    t, q = _fold()
    res = w.sweep(t, q, distance_cap=np.inf)
    # against the segment distance of the cores, computed independently
    starts, ends = _segments(compile_manipulator(sc.manipulator), q, lengths)
    expect = np.array([segment_distance(starts[s, 0], ends[s, 0], starts[s, 2], ends[s, 2]) for s in range(len(t))]) - 2 * R
    np.testing.assert_allclose(res.distance[:, 0], expect, rtol=0, atol=1e-12)
    assert res.contact.any() and not res.contact[0]
    c = res.first_contacts[0]
    assert (c["link"], c["object"], c["self"]) == ("l1", "l3", True)
    s = np.flatnonzero(expect <= 0)[0]
    assert c["t"] == t[s]
    assert set(res.contact_pair[res.contact]) == {"l1/l3"}
    assert res.pair_index("l3", "l1") == 0  # either order for a self pair


def test_allowed_pairs_are_not_checked():
    sc = scene(planar_arm([1.0, 0.3, 1.0], R))
    w = CollisionWorld(sc, allowed_pairs=[["l3", "l1"]])
    assert w.pairs == [] and w.allowed_pairs == [("l1", "l3")]
    t, q = _fold()
    res = w.sweep(t, q)
    assert not res.contact.any() and res.first_contacts == []


def test_link_object_allowed_pair():
    table = obj("table", Shape("box", size=(2.0, 2.0, 0.1)), (0.0, 0.0, -0.05))
    other = obj("ball", Shape("sphere", radius=0.1), (0.0, 0.0, 2.0))
    links = [link("base", d=0.3, shapes=[Shape("cylinder", radius=0.1, length=0.3, origin=Pose((0.0, 0.0, -0.15)))])]
    w = CollisionWorld(scene(links, [table, other]), allowed_pairs=[("table", "base")])
    assert w.pairs == [("base", "ball")]
    assert w.allowed_pairs == [("base", "table")]
    w2 = CollisionWorld(scene(links, [table, other]))
    assert w2.sweep([0.0], [[0.0]]).first_contacts[0]["object"] == "table"


def test_four_links_pairs_and_self_flag():
    w = CollisionWorld(scene(planar_arm([0.5, 0.5, 0.5, 0.5], R), [obj("ball", Shape("sphere", radius=0.1), (3.0, 0.0, 0.0))]))
    env = [p for p, s in zip(w.pairs, w.self_collision) if not s]
    own = [p for p, s in zip(w.pairs, w.self_collision) if s]
    assert env == [("l1", "ball"), ("l2", "ball"), ("l3", "ball"), ("l4", "ball")]
    assert own == [("l1", "l3"), ("l1", "l4"), ("l2", "l4")]


def test_links_without_geometry_make_their_neighbours_adjacent():
    """A zero-length link (a spherical-wrist DH link) between two links: they meet at the joint by
    construction, so they are not checked — unless the middle link has a shape."""
    links = [link("l1", a=1.0), link("wrist"), link("l3", a=1.0)]
    w = CollisionWorld(scene(links))
    assert w.default_capsules == ["l1", "l3"] and w.links_without_geometry == ["wrist"]
    assert w.pairs == []
    links[1].shapes = [Shape("sphere", radius=0.02)]
    w = CollisionWorld(scene(links))
    assert w.pairs == [("l1", "l3")]


# --------------------------------------------------------------------------- default capsules


def _capsule_ends_world(w, q):
    model = w.model
    T = link_transforms(model, q)
    out = {}
    for p in w.parts:
        if p.default:
            Tw = T[p.link] @ p.owner_T_part
            ends = [Tw[:3, :3] @ e + Tw[:3, 3] for e in p.bseg]
            out.setdefault(p.owner_name, []).append(ends)
    return out


def test_default_capsules_standard_dh_run_between_frame_origins():
    links = [link("l1", a=0.4, d=0.3, alpha=np.pi / 2), link("l2", a=0.5, d=0.1), link("l3", a=0.0, d=0.0)]
    w = CollisionWorld(scene(links), default_radius=0.03)
    assert w.default_capsules == ["l1", "l2"] and w.links_without_geometry == ["l3"]
    q = np.array([0.3, -0.7, 0.2])
    T = link_transforms(w.model, q)
    ends = _capsule_ends_world(w, q)
    origins = [np.zeros(3), T[0, :3, 3], T[1, :3, 3]]
    for i, name in enumerate(["l1", "l2"]):
        (a, b), = ends[name]
        np.testing.assert_allclose(sorted([tuple(a), tuple(b)]), sorted([tuple(origins[i]), tuple(origins[i + 1])]), rtol=0, atol=1e-12)
    assert all(p.brad == 0.03 for p in w.parts)


def test_default_capsules_modified_dh_cover_d_and_a():
    """Modified DH: link i carries d_i (joint i to its frame) and a_i (to joint i + 1)."""
    links = [link("l1", a=0.0, d=0.3), link("l2", a=0.4, d=0.2, alpha=np.pi / 2), link("l3", a=0.5, d=0.0)]
    w = CollisionWorld(scene(links, convention="modified"), default_radius=0.02)
    q = np.array([0.5, 0.4, -0.3])
    ends = _capsule_ends_world(w, q)
    body = link_transforms(w.model, q)  # modified DH: link frame = joint frame
    lengths = {name: sorted(round(float(np.linalg.norm(b - a)), 12) for a, b in segs) for name, segs in ends.items()}
    assert lengths == {"l1": [0.3, 0.4], "l2": [0.2, 0.5]}
    # l2's a-piece ends at joint 3's origin
    (a, b) = [seg for seg in ends["l2"] if abs(np.linalg.norm(seg[1] - seg[0]) - 0.5) < 1e-9][0]
    np.testing.assert_allclose(b, body[2, :3, 3], rtol=0, atol=1e-12)


def test_default_capsules_urdf_joints_reach_the_child_joint():
    links = [
        Link(name="a", joint=Joint(type="revolute", dh=None, origin=Pose((0, 0, 0.1)), axis=(0, 0, 1))),
        Link(name="b", joint=Joint(type="revolute", dh=None, origin=Pose((0.4, 0.0, 0.2)), axis=(0, 1, 0))),
        Link(name="c", joint=Joint(type="prismatic", dh=None, origin=Pose((0.0, 0.3, 0.0)), axis=(1, 0, 0))),
    ]
    w = CollisionWorld(scene(links), default_radius=0.02)
    assert w.default_capsules == ["a", "b"] and w.links_without_geometry == ["c"]
    q = np.array([0.3, 0.6, 0.1])
    T = link_transforms(w.model, q)
    ends = _capsule_ends_world(w, q)
    (a0, a1), = ends["a"]
    np.testing.assert_allclose(a1, T[1, :3, 3] - 0.0, rtol=0, atol=1e-12)  # to joint b's origin
    np.testing.assert_allclose(a0, T[0, :3, 3], rtol=0, atol=1e-12)


def test_automatic_default_radius():
    w = CollisionWorld(scene([link("l1", a=0.4), link("l2", a=0.3)]))
    np.testing.assert_allclose(w.default_radius, 0.04, rtol=0, atol=1e-15)
    w = CollisionWorld(scene([link("l1", a=3.0)]))
    assert w.default_radius == 0.05
    with pytest.raises(ValueError):
        CollisionWorld(scene([link("l1", a=3.0)]), default_radius=-1.0)


def test_explicit_shapes_replace_default_capsules():
    links = [link("l1", a=1.0, shapes=[capsule_along_x(1.0, R)]), link("l2", a=1.0)]
    w = CollisionWorld(scene(links))
    assert w.default_capsules == ["l2"]
