"""Trajectories: end conditions and exact derivatives (checked by finite differences)."""
import numpy as np
import pytest

from raums_gui.model.components import Motion
from raums_gui.problems.trajectories import Trajectory, sample_times

MOTIONS = {
    "quintic": Motion(type="quintic", duration=2.0, dt=0.01, start=[0.0, 1.0], goal=[1.5, -0.5]),
    "trapezoidal": Motion(type="trapezoidal", duration=3.0, dt=0.01, start=[0.0, 1.0], goal=[1.5, -0.5]),
    "via-points": Motion(type="via-points", dt=0.01, points=[(0.0, [0, 0]), (1.0, [1, 0.5]), (2.5, [0.2, -1]), (3.0, [0, 0])]),
    "table": Motion(type="table", t=list(np.linspace(0, 2, 21)), q=[[np.sin(t), np.cos(t)] for t in np.linspace(0, 2, 21)]),
}


@pytest.mark.parametrize("kind", list(MOTIONS))
def test_derivatives_are_consistent(kind):
    traj = Trajectory(MOTIONS[kind])
    t = np.linspace(traj.times[0] + 0.013, traj.times[-1] - 0.013, 97)
    h = 1e-6
    q, qd, qdd = traj.evaluate(t)
    qp, qdp, _ = traj.evaluate(t + h)
    qm, qdm, _ = traj.evaluate(t - h)
    np.testing.assert_allclose((qp - qm) / (2 * h), qd, rtol=1e-6, atol=1e-6)
    # the trapezoid's acceleration jumps at the blend ends; stay off them
    if kind == "trapezoidal":
        T = traj.t_end
        keep = (np.abs(t - T / 3) > 2 * h) & (np.abs(t - 2 * T / 3) > 2 * h)
        qdp, qdm, qdd = qdp[keep], qdm[keep], qdd[keep]
    np.testing.assert_allclose((qdp - qdm) / (2 * h), qdd, rtol=1e-5, atol=1e-5)


@pytest.mark.parametrize("kind", ["quintic", "trapezoidal"])
def test_point_to_point_ends(kind):
    m = MOTIONS[kind]
    traj = Trajectory(m)
    q, qd, qdd = traj.evaluate([0.0, m.duration])
    np.testing.assert_allclose(q, [m.start, m.goal], rtol=0, atol=1e-15)
    np.testing.assert_allclose(qd, 0.0, rtol=0, atol=1e-14)
    if kind == "quintic":
        np.testing.assert_allclose(qdd, 0.0, rtol=0, atol=1e-14)


def test_quintic_closed_form_midpoint():
    m = MOTIONS["quintic"]
    q, qd, qdd = Trajectory(m).evaluate([1.0])
    delta = np.subtract(m.goal, m.start)
    np.testing.assert_allclose(q[0], np.add(m.start, 0.5 * delta), rtol=1e-15, atol=1e-15)
    np.testing.assert_allclose(qd[0], delta * 30 * 0.25 * 0.25 / 2.0, rtol=1e-15)  # 30 u²(1-u)²/T
    np.testing.assert_allclose(qdd[0], 0.0, atol=1e-15)


def test_via_points_pass_through_points():
    m = MOTIONS["via-points"]
    t = [p[0] for p in m.points]
    q, qd, _ = Trajectory(m).evaluate(t)
    np.testing.assert_allclose(q, [p[1] for p in m.points], rtol=0, atol=1e-14)
    np.testing.assert_allclose(qd[[0, -1]], 0.0, atol=1e-14)


def test_sample_times_include_both_ends():
    np.testing.assert_allclose(sample_times(0.0, 1.0, 0.1), np.linspace(0, 1, 11), rtol=0, atol=1e-15)
    t = sample_times(0.0, 1.05, 0.1)
    assert t[-1] == 1.05 and np.isclose(t[-2], 1.0)
