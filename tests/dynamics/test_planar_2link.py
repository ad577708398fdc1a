"""The planar 2-link arm (scenes/planar_2link.json) against its closed-form equations of motion.

Standard DH a1 = 1.0 m, a2 = 0.8 m, α = 0; the base is rolled by π/2 about world x, so the joint
axes are horizontal and gravity (world −z) acts along the base's −y axis: q = 0 is the arm
stretched horizontally. With lᵢ the distance from joint i to the centre of mass of link i and Iᵢ
its moment of inertia about the centre of mass (about the joint axis direction),

    M11 = m1 l1² + I1 + m2 (a1² + l2² + 2 a1 l2 cos q2) + I2
    M12 = M21 = m2 (l2² + a1 l2 cos q2) + I2
    M22 = m2 l2² + I2
    h   = m2 a1 l2 sin q2
    τ1  = M11 q̈1 + M12 q̈2 − h (2 q̇1 q̇2 + q̇2²) + (m1 l1 + m2 a1) g cos q1 + m2 l2 g cos(q1 + q2)
    τ2  = M21 q̈1 + M22 q̈2 + h q̇1²                + m2 l2 g cos(q1 + q2)

The scene's mass model is uniform thin rods (lᵢ = aᵢ/2, Iᵢ = mᵢ aᵢ²/12); the same equations with
lᵢ = aᵢ, Iᵢ = 0 cover point masses at the link ends, checked on a modified copy of the scene.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from raums_gui.dynamics import forward_dynamics, inverse_dynamics, mass_matrix
from raums_gui.io import load_scene
from raums_gui.model.components import Inertia
from raums_gui.model.robot import compile_manipulator

SCENE = Path(__file__).resolve().parents[2] / "scenes" / "planar_2link.json"
METHODS = ("lagrange-euler", "newton-euler")
A1, A2, M1, M2, G = 1.0, 0.8, 2.0, 1.5, 9.81
SAMPLES = 32

RTOL = 1e-12
ATOL_TAU = 1e-12  # N·m; the torques are O(10)
ATOL_MASS = 1e-13  # kg·m²
ATOL_QDD = 1e-11  # rad/s²


def closed_form(p, q, qd, qdd):
    """(M, Coriolis/centrifugal τ, gravity τ, total τ) for parameters p = (l1, l2, I1, I2)."""
    l1, l2, I1, I2 = p
    q1, q2 = q[:, 0], q[:, 1]
    c2, s2 = np.cos(q2), np.sin(q2)
    S = len(q)
    M = np.empty((S, 2, 2))
    M[:, 0, 0] = M1 * l1**2 + I1 + M2 * (A1**2 + l2**2 + 2 * A1 * l2 * c2) + I2
    M[:, 0, 1] = M[:, 1, 0] = M2 * (l2**2 + A1 * l2 * c2) + I2
    M[:, 1, 1] = M2 * l2**2 + I2
    h = M2 * A1 * l2 * s2
    coriolis = np.stack([-h * (2 * qd[:, 0] * qd[:, 1] + qd[:, 1] ** 2), h * qd[:, 0] ** 2], axis=1)
    c12 = np.cos(q1 + q2)
    gravity = np.stack([(M1 * l1 + M2 * A1) * G * np.cos(q1) + M2 * l2 * G * c12, M2 * l2 * G * c12], axis=1)
    tau = np.einsum("sij,sj->si", M, qdd) + coriolis + gravity
    return M, coriolis, gravity, tau


RODS = (A1 / 2, A2 / 2, M1 * A1**2 / 12, M2 * A2**2 / 12)
POINT_MASSES = (A1, A2, 0.0, 0.0)


@pytest.fixture(scope="module")
def scene():
    return load_scene(SCENE)


def robot_for(scene, mass_model):
    """The scene's compiled arm, or a copy with point masses at the link ends."""
    if mass_model == "rods":
        return compile_manipulator(scene.manipulator), RODS
    manipulator = scene.copy().manipulator
    for link in manipulator.links:
        link.com = (0.0, 0.0, 0.0)  # the DH frame sits at the link's end
        link.inertia = Inertia()
    return compile_manipulator(manipulator), POINT_MASSES


def states(seed):
    rng = np.random.default_rng(seed)
    q = rng.uniform(-np.pi, np.pi, size=(SAMPLES, 2))
    qd = rng.normal(0.0, 2.0, size=(SAMPLES, 2))
    qdd = rng.normal(0.0, 3.0, size=(SAMPLES, 2))
    tau = rng.normal(0.0, 20.0, size=(SAMPLES, 2))
    return q, qd, qdd, tau


def test_scene_is_the_documented_arm(scene):
    m = scene.manipulator
    assert m.n == 2 and m.dh_convention == "standard"
    np.testing.assert_allclose(m.base.rpy, [np.pi / 2, 0, 0], rtol=0, atol=0)
    np.testing.assert_allclose(scene.gravity, [0, 0, -9.81], rtol=0, atol=0)
    for link, a, mass in zip(m.links, (A1, A2), (M1, M2)):
        assert link.joint.type == "revolute"
        dh = link.joint.dh
        assert (dh.a, dh.alpha, dh.d, dh.theta) == (a, 0.0, 0.0, 0.0)
        assert link.mass == mass
        np.testing.assert_allclose(link.com, [-a / 2, 0, 0], rtol=1e-15, atol=0)
        np.testing.assert_allclose(link.inertia.izz, mass * a * a / 12, rtol=1e-15, atol=0)
        assert link.shapes


def test_base_rotation_puts_gravity_in_the_plane(scene):
    """In the base frame, gravity is −9.81 along y: the arm swings in its own plane."""
    R = scene.manipulator.base.matrix()[:3, :3]
    np.testing.assert_allclose(R.T @ np.asarray(scene.gravity), [0, -G, 0], rtol=0, atol=1e-14)


@pytest.mark.parametrize("mass_model", ["rods", "point-masses"])
@pytest.mark.parametrize("method", METHODS)
def test_inverse_dynamics(scene, method, mass_model):
    robot, p = robot_for(scene, mass_model)
    q, qd, qdd, _ = states(seed=12)
    _, coriolis, gravity, tau = closed_form(p, q, qd, qdd)
    g = scene.gravity
    np.testing.assert_allclose(inverse_dynamics(robot, q, qd, qdd, gravity=g, method=method), tau,
                               rtol=RTOL, atol=ATOL_TAU)
    # the three parts one by one: c(q), h(q, q̇), and single samples as well as batches
    zero = np.zeros_like(q)
    np.testing.assert_allclose(inverse_dynamics(robot, q, zero, zero, gravity=g, method=method), gravity,
                               rtol=RTOL, atol=ATOL_TAU)
    np.testing.assert_allclose(inverse_dynamics(robot, q, qd, zero, gravity=(0, 0, 0), method=method), coriolis,
                               rtol=RTOL, atol=ATOL_TAU)
    np.testing.assert_allclose(inverse_dynamics(robot, q[3], qd[3], qdd[3], gravity=g, method=method), tau[3],
                               rtol=RTOL, atol=ATOL_TAU)


@pytest.mark.parametrize("mass_model", ["rods", "point-masses"])
@pytest.mark.parametrize("method", METHODS)
def test_mass_matrix(scene, method, mass_model):
    robot, p = robot_for(scene, mass_model)
    q, qd, qdd, _ = states(seed=34)
    M, _, _, _ = closed_form(p, q, qd, qdd)
    np.testing.assert_allclose(mass_matrix(robot, q, method=method), M, rtol=RTOL, atol=ATOL_MASS)
    np.testing.assert_allclose(mass_matrix(robot, q[0], method=method), M[0], rtol=RTOL, atol=ATOL_MASS)


@pytest.mark.parametrize("mass_model", ["rods", "point-masses"])
@pytest.mark.parametrize("method", METHODS)
def test_forward_dynamics(scene, method, mass_model):
    robot, p = robot_for(scene, mass_model)
    q, qd, _, tau = states(seed=56)
    M, coriolis, gravity, _ = closed_form(p, q, qd, np.zeros_like(q))
    expected = np.linalg.solve(M, (tau - coriolis - gravity)[..., None])[..., 0]
    np.testing.assert_allclose(forward_dynamics(robot, q, qd, tau, gravity=scene.gravity, method=method), expected,
                               rtol=RTOL, atol=ATOL_QDD)


@pytest.mark.parametrize("method", METHODS)
def test_forward_then_inverse_round_trip(scene, method):
    robot, p = robot_for(scene, "rods")
    q, qd, qdd, _ = states(seed=78)
    _, _, _, tau = closed_form(p, q, qd, qdd)
    np.testing.assert_allclose(forward_dynamics(robot, q, qd, tau, gravity=scene.gravity, method=method), qdd,
                               rtol=RTOL, atol=ATOL_QDD)
