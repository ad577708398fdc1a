"""Coulomb friction of the drives, symmetric (a number c) and asymmetric (a pair [c_pos, c_neg]).

Convention (``Drive.coulomb_friction``): both magnitudes >= 0; the torque the drive must add is
+c_pos while q̇ > 0, −c_neg while q̇ < 0 and 0 at q̇ = 0. Checked by hand values on a one-link
arm, through the inverse-dynamics run on a random arm, by forward dynamics (one step and the
round trip motion → τ → motion), and the number form against the pair (c, c) and the formula
c·sign(q̇) bit for bit. Random arms and states are seeded.
"""
from __future__ import annotations

import numpy as np
import pytest

from arms import random_arm, scene_of
from raums_gui.dynamics import inverse_dynamics, kernels
from raums_gui.dynamics.rigid import drive_arrays, method_code, model_arrays
from raums_gui.model.components import DH, Drive, Inertia, Joint, Link, Manipulator, Motion, Simulation, TorqueInput
from raums_gui.model.loads import compile_loads
from raums_gui.model.robot import compile_manipulator
from raums_gui.problems import solve
from raums_gui.problems.trajectories import Trajectory

METHODS = ("lagrange-euler", "newton-euler")
ATOL_TAU = 1e-12  # N·m: hand values of a one-link arm
RTOL_TAU = 1e-12
ATOL_QDD = 1e-9  # rad/s²: forward dynamics against the inverse on the same state
ATOL_ROUND_TRIP_Q = 1e-8  # rad: RK4 at dt = 1 ms over 1 s, the friction switching at each turn
ATOL_ROUND_TRIP_QD = 1e-6  # rad/s
GRAVITY = (0.0, 0.0, -9.81)


def drive_torques(model, q, qd, qdd, method, gravity=GRAVITY):
    """τ the drives deliver (rigid body + G²Jm q̈ + friction), no loads: the kernel the
    inverse-dynamics run calls."""
    q, qd, qdd = (np.ascontiguousarray(np.atleast_2d(np.asarray(x, dtype=float))) for x in (q, qd, qdd))
    out = np.empty_like(q)
    kernels.batch_drive_torque(method_code(method), model_arrays(model), np.zeros(len(q)), q, qd, qdd,
                               np.asarray(gravity, dtype=float), compile_loads([], model), drive_arrays(model), out)
    return out


def turntable(coulomb):
    """One revolute joint about the vertical axis (gravity does no work), I about it = 0.05 + 2·0.3²
    = 0.23 kg·m², G²Jm = 10²·1e-3 = 0.1 kg·m², b = 0.4 N·m·s/rad."""
    link = Link(name="table", joint=Joint(type="revolute", dh=DH()), mass=2.0, com=(0.3, 0.0, 0.0),
                inertia=Inertia(0.01, 0.05, 0.05),
                drive=Drive(gear_ratio=10.0, rotor_inertia=1e-3, viscous_friction=0.4, coulomb_friction=coulomb))
    return Manipulator(name="turntable", links=[link])


@pytest.mark.parametrize("method", METHODS)
def test_asymmetric_friction_hand_values(method):
    model = compile_manipulator(turntable((0.7, 0.3)))
    qdd = 0.5
    # τ = (0.23 + 0.1)·q̈ + 0.4·q̇ + f_c: +0.7 while q̇ > 0, −0.3 while q̇ < 0, 0 at rest
    cases = [(1.5, 0.33 * qdd + 0.4 * 1.5 + 0.7), (-1.5, 0.33 * qdd - 0.4 * 1.5 - 0.3), (0.0, 0.33 * qdd)]
    for qd, expected in cases:
        tau = drive_torques(model, [0.2], [qd], [qdd], method)
        np.testing.assert_allclose(tau[0, 0], expected, rtol=RTOL_TAU, atol=ATOL_TAU, err_msg=f"qd = {qd}")
    np.testing.assert_array_equal(model.coulomb_torque([1.5, -1.5, 0.0]), [0.7, -0.3, 0.0])


def _mixed_arm(seed=7, n=3):
    """A random arm whose drives all have asymmetric Coulomb friction (one pair with a zero side)."""
    rng = np.random.default_rng(seed)
    arm = random_arm(rng, n, "standard", prismatic_share=0.3)
    pairs = [(1.2, 0.4), (0.0, 0.9), (0.35, 2.5), (0.8, 0.8)]
    for link, pair in zip(arm.links, pairs):
        link.drive = Drive(gear_ratio=float(rng.uniform(5, 50)), rotor_inertia=float(rng.uniform(1e-5, 1e-4)),
                           viscous_friction=float(rng.uniform(0, 0.5)), coulomb_friction=pair)
    return arm


@pytest.mark.parametrize("method", METHODS)
def test_inverse_dynamics_run_adds_the_friction_of_each_direction(method):
    """Joints moving out and back (via points): the τ column is the rigid body plus G²Jm q̈ + b q̇
    + (c_pos where q̇ > 0, −c_neg where q̇ < 0)."""
    arm = _mixed_arm()
    points = [(0.0, [0.0, 0.0, 0.0]), (0.6, [0.5, -0.3, 0.2]), (1.2, [-0.2, 0.4, -0.1]), (1.8, [0.1, 0.0, 0.3])]
    scene = scene_of(arm, motion=Motion(type="via-points", dt=0.01, points=points), gravity=GRAVITY)
    table = solve(scene, "inverse-dynamics", method=method, check_contacts=False)
    model = compile_manipulator(arm)
    q, qd, qdd = (table.block(k, 3) for k in ("q", "qd", "qdd"))
    assert (qd > 0).any(axis=0).all() and (qd < 0).any(axis=0).all(), "every joint moves both ways"
    c_pos = np.array([1.2, 0.0, 0.35])
    c_neg = np.array([0.4, 0.9, 2.5])
    friction = np.where(qd > 0, c_pos, np.where(qd < 0, -c_neg, 0.0))
    expected = (inverse_dynamics(model, q, qd, qdd, gravity=GRAVITY, method=method)
                + model.reflected_inertia * qdd + model.viscous_friction * qd + friction)
    np.testing.assert_allclose(table.block("tau", 3), expected, rtol=RTOL_TAU, atol=1e-10)


@pytest.mark.parametrize("method", METHODS)
def test_forward_dynamics_inverts_the_drive_torques_state_by_state(method):
    """τ of (q, q̇, q̈) by the inverse kernel, then one forward step under that constant τ: the
    acceleration at the first row is q̈ again — with q̇ of either sign and zero on some joints."""
    arm = _mixed_arm(seed=21)
    model = compile_manipulator(arm)
    rng = np.random.default_rng(5)
    for k in range(6):
        q = rng.uniform(-1.0, 1.0, 3)
        qd = rng.normal(size=3) * (rng.random(3) < 0.7)  # some joints at rest
        qdd = rng.normal(size=3)
        tau = drive_torques(model, q, qd, qdd, method)[0]
        sim = Simulation(duration=1e-3, dt=1e-3, integrator="euler", initial_q=list(q), initial_qd=list(qd),
                         torques=TorqueInput(type="constant", tau=list(tau)))
        table = solve(scene_of(arm, simulation=sim, gravity=GRAVITY), "forward-dynamics", method=method,
                      check_contacts=False)
        np.testing.assert_allclose(table.block("qdd", 3)[0], qdd, rtol=0, atol=ATOL_QDD, err_msg=f"state {k}")


@pytest.mark.parametrize("method", METHODS)
def test_round_trip_motion_torques_motion_with_asymmetric_friction(method):
    """Motion → τ (inverse) → motion (forward, RK4) on an arm with asymmetric friction: the motion
    comes back. It starts moving and every joint turns round once (a start from rest would
    switch the friction on inside the first RK4 step, an integration error of its own)."""
    arm = _mixed_arm(seed=3)
    t = np.linspace(0.0, 1.0, 201)
    amplitude, omega, phase = np.array([0.5, -0.4, 0.3]), np.array([3.0, 4.0, 2.5]), np.array([0.3, 0.5, 0.2])
    q = amplitude * np.sin(omega * t[:, None] + phase)
    motion = Motion(type="table", t=list(t), q=q.tolist())
    sim = Simulation(duration=1.0, dt=1e-3, integrator="rk4", torques=TorqueInput(type="from-motion"))
    scene = scene_of(arm, motion=motion, simulation=sim, gravity=GRAVITY)
    fwd = solve(scene, "forward-dynamics", method=method, check_contacts=False)
    q_ref, qd_ref, _ = Trajectory(motion).evaluate(fwd.column("t"))
    assert (qd_ref > 0).any(axis=0).all() and (qd_ref < 0).any(axis=0).all() and np.all(qd_ref[0] != 0)
    np.testing.assert_allclose(fwd.block("q", 3), q_ref, rtol=0, atol=ATOL_ROUND_TRIP_Q)
    np.testing.assert_allclose(fwd.block("qd", 3), qd_ref, rtol=0, atol=ATOL_ROUND_TRIP_QD)


@pytest.mark.parametrize("method", METHODS)
def test_number_form_is_the_pair_c_c_and_c_sign_qd_bit_for_bit(method):
    """A number c gives exactly what the pair (c, c) gives, and exactly the formula of the
    symmetric model: rigid + (G²Jm q̈ + b q̇ + c·sign(q̇)) — inverse and forward runs alike."""
    rng = np.random.default_rng(12)
    arm = random_arm(rng, 4, "standard", prismatic_share=0.25)
    for link in arm.links:
        link.drive = Drive(gear_ratio=float(rng.uniform(5, 50)), rotor_inertia=float(rng.uniform(1e-5, 1e-4)),
                           viscous_friction=float(rng.uniform(0, 0.5)), coulomb_friction=float(rng.uniform(0, 2)))
    paired = scene_of(arm).copy().manipulator
    for link in paired.links:
        link.drive.coulomb_friction = (link.drive.coulomb_friction, link.drive.coulomb_friction)
    number, pair = compile_manipulator(arm), compile_manipulator(paired)
    q, qd, qdd = rng.uniform(-np.pi, np.pi, (50, 4)), rng.normal(size=(50, 4)), rng.normal(size=(50, 4))
    qd[::5, 1] = 0.0
    tau = drive_torques(number, q, qd, qdd, method)
    np.testing.assert_array_equal(tau, drive_torques(pair, q, qd, qdd, method))
    c = np.array([l.drive.coulomb_friction for l in arm.links])
    rigid = inverse_dynamics(number, q, qd, qdd, gravity=GRAVITY, method=method)
    np.testing.assert_array_equal(tau, rigid + (number.reflected_inertia * qdd + number.viscous_friction * qd
                                                + c * np.sign(qd)))
    motion = Motion(type="quintic", duration=0.5, dt=1e-3, start=[0.0] * 4, goal=[0.4, -0.3, 0.2, -0.1])
    sim = Simulation(duration=0.5, dt=1e-3, integrator="rk4", torques=TorqueInput(type="from-motion"))
    runs = []
    for manipulator in (arm, paired):
        scene = scene_of(manipulator, motion=motion, simulation=sim, gravity=GRAVITY)
        tables = [solve(scene, p, method=method, check_contacts=False) for p in ("inverse-dynamics", "forward-dynamics")]
        runs.append([t.data[:t.n_rows] for t in tables])
    for a, b in zip(*runs):
        np.testing.assert_array_equal(a, b)
