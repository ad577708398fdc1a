"""Problems to start from, for an arm that arrives without any (an imported URDF).

:func:`starter_problems` gives a motion (inverse dynamics) and a simulation (forward dynamics)
that respect the joints' position limits, so that Run works at once on a freshly imported arm:

- home: q = 0 where 0 lies inside the limits with a margin, else the nearer limit moved 10 %
  of the range inwards (Panda's joint 4, whose range is [-3.07, -0.07] rad);
- the motion: a 2 s quintic from home to a goal 25 % of each joint's range towards the middle
  of its range (0.5 rad, or 0.1 m for a prismatic joint, without limits), sampled every 10 ms;
  given the scene, the motion is swept through its collision world (its environment, its allowed
  pairs) and the step from home is halved, up to three times, until no sample touches anything
  (the UR5's quarter ranges, π on five joints, fold its wrist into its forearm); when even the
  smallest step touches (home itself in contact), that smallest step is kept and the check
  reports the contact;
- the simulation: 2 s with RK4, from home at rest, drives as PD controllers with gravity
  compensation towards the goal, tuned per joint on the mass matrix's diagonal at home
  (kp = ω²·D_ii with ω = 2π·1 Hz, raised where needed so that 2 % of the step from the goal
  kp·e still equals the joint's Coulomb friction; kd = 2ζ·√(kp·D_ii), ζ = 1: each joint alone
  critically damped);
  the step 1 ms, or smaller when the damping (the drives' viscous friction and kd) is stiff for
  the inertia — URDFs often give light wrist links a damping of several N·m·s/rad: the step is
  the power of ten at or below 1/λ_max, λ_max the largest rate of D⁻¹·(B + Kd), within RK4's
  stability bound (|λ·dt| < 2.78) with room to spare.
"""
from __future__ import annotations

import math
from typing import Optional

import numpy as np

from ..model.components import Manipulator, Motion, Scene, Simulation, TorqueInput
from ..model.robot import compile_manipulator
from ..model.validation import SceneError

MARGIN = 0.1  # of a joint's range, kept between home and a limit
STEP = 0.25  # of a joint's range, from home to the goal
FREE_STEP = {"revolute": 0.5, "prismatic": 0.1}  # rad, m: the step of a joint without limits
OMEGA = 2.0 * math.pi * 1.0  # rad/s, the PD controllers' natural frequency (at least)
ZETA = 1.0
FRICTION_ERROR = 0.02  # of the step: where the PD torque equals the joint's Coulomb friction
STEP_SCALES = (1.0, 0.5, 0.25, 0.125)  # of the step from home to the goal, tried in turn for a motion free of contact
DURATION, DT = 2.0, 0.01  # s: the starter motion's length and sampling


def _bounds(joint):
    lim = joint.limits
    lo = lim.lower if lim is not None and lim.lower is not None else -math.inf
    hi = lim.upper if lim is not None and lim.upper is not None else math.inf
    return float(lo), float(hi)


def home_and_goal(manipulator: Manipulator) -> tuple[np.ndarray, np.ndarray]:
    """(home, goal) joint values (rad or m), both inside every joint's limits."""
    home, goal = [], []
    for link in manipulator.links:
        lo, hi = _bounds(link.joint)
        if math.isfinite(lo) and math.isfinite(hi):
            span = hi - lo
            q0 = min(max(0.0, lo + MARGIN * span), hi - MARGIN * span)
            middle = 0.5 * (lo + hi)
            step = STEP * span * (1.0 if middle >= q0 else -1.0)
            q1 = min(max(q0 + step, lo + MARGIN * span), hi - MARGIN * span)
        else:
            q0 = min(max(0.0, lo), hi)
            step = FREE_STEP.get(link.joint.type, 0.5)
            q1 = q0 + step if q0 + step <= hi else q0 - step
        home.append(q0)
        goal.append(q1)
    return np.array(home), np.array(goal)


def _motion(home, goal) -> Motion:
    return Motion(type="quintic", duration=DURATION, dt=DT, start=list(map(float, home)), goal=list(map(float, goal)))


def collision_free_goal(scene: Scene, home: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """The goal (rad or m) of the first of :data:`STEP_SCALES` whose quintic from ``home`` touches
    nothing of ``scene`` (link–link and link–object, the allowed pairs skipped), else the smallest.
    A scene whose geometry the checker refuses keeps ``goal``: the scene check names the shape."""
    from .contacts import collision_world
    from .trajectories import Trajectory

    try:
        world = collision_world(scene, compile_manipulator(scene.manipulator))
    except SceneError:
        return goal
    candidate = goal
    for scale in STEP_SCALES:
        candidate = home + scale * (goal - home)
        trajectory = Trajectory(_motion(home, candidate))
        q, _, _ = trajectory.evaluate(trajectory.times)
        if not world.sweep(trajectory.times, q, distances=False).first_contacts:
            return candidate
    return candidate


def starter_problems(manipulator: Manipulator, scene: Optional[Scene] = None) -> tuple[Motion, Simulation]:
    """A motion and a simulation to start from (see the module docstring); with ``scene`` (the
    one ``manipulator`` belongs to) the motion is free of contact where any step of it is."""
    from ..dynamics import mass_matrix

    home, goal = home_and_goal(manipulator)
    if scene is not None:
        goal = collision_free_goal(scene, home, goal)
    motion = _motion(home, goal)
    reflected = np.array([(l.drive.gear_ratio or 1.0) ** 2 * (l.drive.rotor_inertia or 0.0) for l in manipulator.links])
    M = mass_matrix(manipulator, home) + np.diag(reflected)
    inertia = np.diag(M)
    coulomb = np.array([max(l.drive.coulomb_pair) for l in manipulator.links])
    step = np.maximum(np.abs(goal - home), 1e-9)
    kp = np.maximum(OMEGA ** 2 * inertia, coulomb / (FRICTION_ERROR * step))
    kd = 2 * ZETA * np.sqrt(kp * inertia)
    torques = TorqueInput(type="pd", kp=kp.tolist(), kd=kd.tolist(), target=goal.tolist(), gravity_compensation=True)
    viscous = np.array([l.drive.viscous_friction or 0.0 for l in manipulator.links])
    rates = np.linalg.eigvals(np.linalg.solve(M, np.diag(viscous + kd))).real
    rate = max(float(rates.max()) if len(rates) else 0.0, float(np.sqrt(kp / inertia).max()) if len(kp) else 0.0)
    dt = 1e-3 if rate * 1e-3 <= 1.0 else 10.0 ** math.floor(math.log10(1.0 / rate))
    simulation = Simulation(duration=DURATION, dt=dt, integrator="rk4", initial_q=home.tolist(),
                            initial_qd=[0.0] * len(home), torques=torques)
    return motion, simulation
