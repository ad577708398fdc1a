"""First contact times known in closed form: arms turning at constant speed into a box or a sphere."""
import numpy as np
import pytest
from collision_helpers import first_contact_within_one_step, obj, planar_arm, scene

from raums_gui.collision import CollisionWorld
from raums_gui.model import Pose, Shape

R_LINK = 0.05
OMEGA = 1.0  # rad/s
DT = 1e-3


def _times(T=1.5):
    return np.arange(0.0, T + DT / 2, DT)


def _sphere_contact_angle(rho, phi, R):
    """A segment from the origin turning from angle 0 first touches (within radius r) a sphere
    (radius R) at polar (rho, phi) when rho * sin(phi - theta) = R + r."""
    return phi - np.arcsin((R + R_LINK) / rho)


@pytest.mark.parametrize("analytic", [True, False], ids=["compiled", "fcl"])
@pytest.mark.parametrize("explicit", [True, False], ids=["capsule-shape", "default-capsule"])
def test_one_link_into_sphere(analytic, explicit):
    rho, phi, R = 0.8, 0.9, 0.1
    ball = obj("ball", Shape("sphere", radius=R), (rho * np.cos(phi), rho * np.sin(phi), 0.0))
    far = obj("far", Shape("sphere", radius=0.2), (-5.0, -5.0, 0.0))
    w = CollisionWorld(scene(planar_arm([1.0], R_LINK, explicit=explicit), [ball, far]), default_radius=R_LINK)
    assert w.default_capsules == ([] if explicit else ["l1"])
    t = _times()
    res = w.sweep(t, OMEGA * t[:, None], analytic=analytic)
    t_star = _sphere_contact_angle(rho, phi, R) / OMEGA
    first_contact_within_one_step(res, t_star, ("l1", "ball"))
    assert [(c["link"], c["object"]) for c in res.first_contacts] == [("l1", "ball")]
    c = res.first_contacts[0]
    assert c["distance"] <= 0 and c["self"] is False
    assert res.default_capsules == w.default_capsules
    # never the far object
    assert not res.pair_contact[:, res.pair_index("l1", "far")].any()


@pytest.mark.parametrize("analytic", [True, False], ids=["compiled", "fcl"])
@pytest.mark.parametrize("yaw", [0.0, 0.7])
def test_one_link_into_box_corner(analytic, yaw):
    """Box x in [0.2, 0.7], y in [0.5, 0.9]: the turning segment meets the corner (0.7, 0.5) first.
    The whole set-up is turned by ``yaw`` about z (base pose and object pose) — same times."""
    x0, x1, y0, y1 = 0.2, 0.7, 0.5, 0.9
    c, s = np.cos(yaw), np.sin(yaw)
    centre = np.array([(x0 + x1) / 2, (y0 + y1) / 2])
    box = obj("box", Shape("box", size=(x1 - x0, y1 - y0, 0.5)), (c * centre[0] - s * centre[1], s * centre[0] + c * centre[1], 0.0),
              (0.0, 0.0, yaw))
    sc = scene(planar_arm([1.0], R_LINK), [box], base=Pose((0.0, 0.0, 0.0), (0.0, 0.0, yaw)))
    w = CollisionWorld(sc)
    t = _times()
    res = w.sweep(t, OMEGA * t[:, None], analytic=analytic)
    rho, phi = np.hypot(x1, y0), np.arctan2(y0, x1)
    t_star = (phi - np.arcsin(R_LINK / rho)) / OMEGA
    first_contact_within_one_step(res, t_star, ("l1", "box"))
    # before contact the clearance is the corner's distance to the line minus the radius
    early = t < t_star - 0.05
    theta = OMEGA * t[early]
    expect = y0 * np.cos(theta) - x1 * np.sin(theta) - R_LINK
    d = w.sweep(t[early], theta[:, None], distance_cap=np.inf).distance[:, 0]
    np.testing.assert_allclose(d, expect, rtol=0, atol=1e-9)


@pytest.mark.parametrize("analytic", [True, False], ids=["compiled", "fcl"])
def test_two_link_arm_second_joint_turning_into_sphere(analytic):
    q1, L1 = 0.3, 0.6
    J = L1 * np.array([np.cos(q1), np.sin(q1)])
    rho, phi, R = 0.35, 1.0, 0.1  # relative to joint 2, angle from link 1's direction
    centre = J + rho * np.array([np.cos(q1 + phi), np.sin(q1 + phi)])
    ball = obj("ball", Shape("sphere", radius=R), (centre[0], centre[1], 0.0))
    w = CollisionWorld(scene(planar_arm([L1, 0.5], R_LINK), [ball]))
    t = _times()
    q = np.column_stack([np.full_like(t, q1), OMEGA * t])
    res = w.sweep(t, q, analytic=analytic)
    t_star = _sphere_contact_angle(rho, phi, R) / OMEGA
    first_contact_within_one_step(res, t_star, ("l2", "ball"))
    assert not res.pair_contact[:, res.pair_index("l1", "ball")].any()
    # the deepest touching pair is named per sample
    assert set(res.contact_pair[res.contact]) == {"l2/ball"}
    assert (res.contact_pair[~res.contact] == "").all()
    assert res.first_contact_index == int(np.flatnonzero(res.contact)[0])


def test_contact_means_distance_not_positive_and_stays_while_inside():
    ball = obj("ball", Shape("sphere", radius=0.1), (0.8 * np.cos(0.9), 0.8 * np.sin(0.9), 0.0))
    w = CollisionWorld(scene(planar_arm([1.0], R_LINK), [ball]))
    t = _times(2.0)
    res = w.sweep(t, t[:, None])
    np.testing.assert_array_equal(res.contact, res.min_distance <= 0)
    np.testing.assert_array_equal(res.pair_contact[:, 0], res.distance[:, 0] <= 0)
    hits = np.flatnonzero(res.contact)
    assert np.all(np.diff(hits) == 1)  # one contact interval while the link passes through
    # signed: the deepest point is when the link points at the centre (theta = 0.9)
    k = np.argmin(res.distance[:, 0])
    assert abs(t[k] - 0.9) <= DT
    np.testing.assert_allclose(res.distance[k, 0], -(0.1 + R_LINK), rtol=0, atol=1e-6)
