"""The working environment in both problems: contact columns, stop on contact, blocked links."""
import numpy as np
import pytest

from raums_gui.model.components import (DH, EnvironmentObject, Inertia, Joint, Link, Manipulator, Motion, Pose, Scene, Shape,
                                        Simulation, TorqueInput)
from raums_gui.problems import solve
from raums_gui.problems.contacts import collision_report

RADIUS = 0.05


def _scene(on_contact="stop"):
    """A 1 m link turning about z at 1 rad/s, no gravity, towards a box whose lower face is the
    plane y = 0.5: the capsule (radius 0.05 round the link) first touches it at sin(q) = 0.45."""
    capsule = Shape(type="capsule", radius=RADIUS, length=1.0, origin=Pose((-0.5, 0.0, 0.0), (0.0, np.pi / 2, 0.0)))
    link = Link(name="arm", joint=Joint(type="revolute", dh=DH(a=1.0)), mass=1.0, com=(-0.5, 0, 0),
                inertia=Inertia(ixx=1e-3, iyy=0.08, izz=0.08), shapes=[capsule])
    box = EnvironmentObject(name="wall", shape=Shape(type="box", size=(1.8, 1.0, 0.4)), pose=Pose((1.1, 1.0, 0.0)))
    far = EnvironmentObject(name="far ball", shape=Shape(type="sphere", radius=0.2), pose=Pose((-5.0, -5.0, 0.0)))
    sim = Simulation(duration=1.0, dt=1e-3, integrator="rk4", initial_qd=[1.0], torques=TorqueInput(type="zero"),
                     on_contact=on_contact)
    motion = Motion(type="quintic", duration=1.0, dt=1e-3, start=[0.0], goal=[1.0])
    return Scene(name="wall", gravity=(0, 0, 0), manipulator=Manipulator(links=[link]), environment=[box, far],
                 motion=motion, simulation=sim)


T_CONTACT = np.arcsin(0.45)  # s, at 1 rad/s


def test_stop_on_contact_ends_at_the_first_contact_sample_and_blocks_the_link():
    table = solve(_scene("stop"), "forward-dynamics")
    assert table.status == "stopped on contact"
    t = table.column("t")
    assert abs(t[-1] - T_CONTACT) <= 1e-3 + 1e-12
    assert t[-1] >= T_CONTACT - 1e-12  # the first sample at or after the analytic time
    assert table.column("contact")[-1] == 1 and not table.column("contact")[:-1].any()
    labels = table.columns[table.index("motion1")].labels
    assert labels[int(table.column("motion1")[-1])] == "blocked"
    pair_labels = table.columns[table.index("contact_pair")].labels
    assert pair_labels[int(table.column("contact_pair")[-1])] == "arm/wall"
    # clearance before contact: 0.5 - sin(q) - r (the tip sphere is nearest the face); exact up to
    # the cap, a lower bound above it beyond
    from raums_gui.problems.contacts import CLEARANCE_CAP

    q = table.column("q1")
    expected = 0.5 - np.sin(q) - RADIUS
    near = expected <= CLEARANCE_CAP
    assert near.sum() > 100 and (~near).sum() > 10
    np.testing.assert_allclose(table.column("min_distance")[near], expected[near], rtol=0, atol=1e-9)
    far = table.column("min_distance")[~near]
    assert np.all(far >= CLEARANCE_CAP) and np.all(far <= expected[~near] + 1e-9)


def test_continue_records_and_goes_on():
    table = solve(_scene("continue"), "forward-dynamics")
    assert table.status == "complete" and table.n_rows == 1001
    touching = table.column("contact").astype(bool)
    assert touching.any()
    first = np.flatnonzero(touching)[0]
    assert abs(table.column("t")[first] - T_CONTACT) <= 1e-3
    assert any("arm – wall" in w for w in table.warnings)


def test_inverse_dynamics_reports_contacts_along_the_motion():
    table = solve(_scene(), "inverse-dynamics")
    assert table.status == "complete"
    touching = table.column("contact").astype(bool)
    first = np.flatnonzero(touching)[0]
    # quintic 0 -> 1 rad over 1 s reaches asin(0.45) at the u with 10u³-15u⁴+6u⁵ = asin(0.45)
    u = np.linspace(0, 1, 1_000_001)
    u_star = u[np.searchsorted(10 * u**3 - 15 * u**4 + 6 * u**5, T_CONTACT)]
    assert abs(table.column("t")[first] - u_star) <= 1e-3 + 1e-6


def test_check_report_names_pair_and_first_time():
    report = collision_report(_scene())
    assert [(c["link"], c["object"]) for c in report.first_contacts] == [("arm", "wall")]
    assert report.first_contacts[0]["distance"] <= 0
    assert "far ball" not in report.text()
    assert "CONTACT arm – wall" in report.text()
