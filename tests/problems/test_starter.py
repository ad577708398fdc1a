"""Starter problems for an arm that arrives without any (an imported URDF): within the joint
limits, and the PD simulation reaches the motion's goal."""
import math

import numpy as np

from raums_gui.model.components import DH, Inertia, Joint, Limits, Link, Manipulator, Scene
from raums_gui.problems.runner import solve
from raums_gui.problems.starter import MARGIN, home_and_goal, starter_problems

ATOL_REACHED = 5e-3  # rad: a critically damped 1 Hz PD after 2 s (12.6 time constants)


def arm():
    links = [
        Link("a", Joint("revolute", dh=DH(d=0.3, alpha=math.pi / 2), limits=Limits(-1.0, 2.0)), mass=3.0,
             com=(0, -0.1, 0), inertia=Inertia(0.02, 0.02, 0.01)),
        Link("b", Joint("revolute", dh=DH(a=0.4), limits=Limits(-3.0, -0.1)), mass=2.0, com=(-0.2, 0, 0),
             inertia=Inertia(0.005, 0.03, 0.03)),
        Link("c", Joint("revolute", dh=DH(a=0.3)), mass=1.0, com=(-0.15, 0, 0), inertia=Inertia(0.002, 0.01, 0.01)),
        Link("d", Joint("prismatic", dh=DH(alpha=0.0), limits=Limits(0.0, 0.2)), mass=0.5, inertia=Inertia(1e-3, 1e-3, 1e-3)),
    ]
    return Manipulator(name="arm", links=links)


def test_home_and_goal_stay_inside_the_limits():
    home, goal = home_and_goal(arm())
    np.testing.assert_allclose(home, [0.0, -3.0 + 2.9 * (1 - MARGIN), 0.0, 0.0 + MARGIN * 0.2], rtol=0, atol=1e-12)
    # towards the middle of each range: up for a, c (no limits: 0.5 rad) and d, down for b
    np.testing.assert_allclose(goal, [0.75, home[1] - 0.25 * 2.9, 0.5, home[3] + 0.25 * 0.2], rtol=0, atol=1e-12)


def test_the_starter_simulation_reaches_the_goal_and_the_motion_runs():
    m = arm()
    motion, sim = starter_problems(m)
    scene = Scene(name="starter", manipulator=m, motion=motion, simulation=sim)
    table = solve(scene, "forward-dynamics", check_contacts=False)
    q_end = table.block("q", m.n)[-1]
    np.testing.assert_allclose(q_end, motion.goal, rtol=0, atol=ATOL_REACHED)
    tau = solve(scene, "inverse-dynamics", check_contacts=False).block("tau", m.n)
    assert np.all(np.isfinite(tau)) and len(tau) == 201


def test_the_ur5_starter_motion_touches_nothing():
    """An imported UR5 (whose quarter-range goal, π on five joints, folds the wrist into the
    forearm at 1.12 s): the starter motion's samples, checked as ``raums check`` does, touch nothing."""
    import importlib.metadata
    import os

    import pytest

    from raums_gui.io.urdf import import_urdf
    from raums_gui.problems.contacts import allow_pairs_touching_at_zero, collision_report

    try:
        root = importlib.metadata.distribution("example-robot-data").locate_file("cmeel.prefix/share/example-robot-data/robots")
    except importlib.metadata.PackageNotFoundError:
        pytest.skip("example-robot-data is not installed")
    path = os.path.join(str(root), "ur_description/urdf/ur5_robot.urdf")
    scene = import_urdf(path, tip="tool0")
    allow_pairs_touching_at_zero(scene)
    unchecked, _ = starter_problems(scene.manipulator)
    scene.motion = unchecked
    assert collision_report(scene).first_contacts  # the quarter-range goal touches
    scene.motion, scene.simulation = starter_problems(scene.manipulator, scene)
    assert collision_report(scene).first_contacts == []
    home, goal = np.array(scene.motion.start), np.array(scene.motion.goal)
    assert np.abs(goal - home).max() >= 0.5  # still a motion worth running
