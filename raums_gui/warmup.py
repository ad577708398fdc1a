"""Compile (or load from the cache) every numba kernel once, on tiny scenes.

numba compiles a kernel at its first call while holding the interpreter lock (about a minute for
the dynamics kernels and half a minute for the collision kernels, fresh); doing it at set-up time,
``python -m raums_gui.warmup``, keeps that out of the first run in the window or the first
``raums`` command. This is the one module that imports every layer below the application.
"""
from __future__ import annotations

import time

import numpy as np

from .analysis.terms import torque_terms
from .collision import kernels as collision_kernels
from .collision.world import CollisionWorld
from .dynamics import forward_dynamics, inverse_dynamics, mass_matrix
from .dynamics.reactions import batch_load_forces, batch_reactions
from .dynamics.rigid import model_arrays
from .kinematics import body_transforms
from .model.components import (
    DH, Drive, EnvironmentObject, Inertia, Joint, Link, Load, Manipulator, Motion, Pose, Scene, Shape, Simulation,
    TorqueInput,
)
from .model.loads import compile_loads
from .model.robot import compile_manipulator
from .problems.runner import solve


def _arm() -> list[Link]:
    """A 2-joint arm, revolute and prismatic, with drive data on both."""
    return [
        Link(name="a", joint=Joint(type="revolute", dh=DH(a=0.3)), mass=1.0, com=(-0.1, 0, 0),
             inertia=Inertia(0.01, 0.01, 0.01), drive=Drive(gear_ratio=10, rotor_inertia=1e-4, viscous_friction=0.1)),
        Link(name="b", joint=Joint(type="prismatic", dh=DH(alpha=1.0)), mass=1.0, inertia=Inertia(0.01, 0.01, 0.01),
             drive=Drive(coulomb_friction=(0.2, 0.1))),
    ]


def warm_dynamics() -> float:
    """Both problems by both methods (PD and from-motion torques, a load), the rigid-body API, the
    joint-reaction and torque-term kernels and the body frames on the 2-joint arm; returns the
    seconds it took."""
    t0 = time.perf_counter()
    links = _arm()
    load = Load(name="f", link="b", vector=(0, 0, 1))
    for torques in (TorqueInput(type="pd", kp=[1, 1], kd=[1, 1], target=[0, 0]), TorqueInput(type="from-motion")):
        scene = Scene(manipulator=Manipulator(links=links), loads=[load],
                      motion=Motion(type="quintic", duration=0.01, dt=0.005, start=[0, 0], goal=[0.1, 0.1]),
                      simulation=Simulation(duration=0.01, dt=0.005, torques=torques))
        for method in ("lagrange-euler", "newton-euler"):
            for problem in ("inverse-dynamics", "forward-dynamics"):
                solve(scene, problem, method=method, check_contacts=False)
    model = compile_manipulator(Manipulator(links=links))
    for method in ("lagrange-euler", "newton-euler"):
        for q in ([0, 0], [[0, 0]]):  # one sample (a kernel of its own) and a batch
            tau = inverse_dynamics(model, q, q, q, method=method)
            forward_dynamics(model, q, q, tau, method=method)
            mass_matrix(model, q, method=method)
    z = np.zeros((1, 2))
    batch_reactions(model_arrays(model), np.zeros(1), z, z, z, np.zeros(3), compile_loads([load], model),
                    *(np.empty((1, 2, 3)) for _ in range(4)))
    batch_load_forces(model_arrays(model), np.zeros(1), z, compile_loads([load], model), np.empty((1, 2)))
    torque_terms(model, None, z, z, z)  # the report's torque terms
    body_transforms(model, np.zeros(2))  # the report's inner workings (the model's read-only arrays)
    return time.perf_counter() - t0


def warm_collision() -> float:
    """One sweep and one state check of a 2-link arm against a sphere, one sphere tree (every
    sweep calls the same kernels with the same argument types); returns the seconds."""
    t0 = time.perf_counter()
    links = [Link(name="a", joint=Joint(dh=DH(a=0.5))), Link(name="b", joint=Joint(type="prismatic", dh=DH(a=0.5)))]
    scene = Scene(manipulator=Manipulator(links=links),
                  environment=[EnvironmentObject("ball", Shape("sphere", radius=0.1), Pose((1.0, 0.5, 0.0)))])
    world = CollisionWorld(scene)
    world.sweep(np.zeros(2), np.zeros((2, 2)))
    world.check_state(np.zeros(2))
    tri = np.array([[[0.0, 0, 0], [1, 0, 0], [0, 1, 0]]] * 9) + np.arange(9.0)[:, None, None]
    collision_kernels.build_sphere_tree(tri, 4)  # compiled at the first non-convex mesh otherwise
    return time.perf_counter() - t0


def warm_frames() -> float:
    """The link-frame kernels (what the 3D view draws with) on the 2-joint arm; returns the seconds."""
    t0 = time.perf_counter()
    body_transforms(compile_manipulator(Manipulator(links=_arm())), np.zeros(2))
    return time.perf_counter() - t0


def steps() -> list:
    """The warm-up in steps, [(name, fn)], the one the 3D view needs first: what the desktop
    application loads in the background after its window shows (``raums gui``)."""
    return [("frames", warm_frames), ("dynamics", warm_dynamics), ("collision", warm_collision)]


def main() -> None:
    print(f"dynamics kernels ready ({warm_dynamics():.1f} s)")
    print(f"collision kernels ready ({warm_collision():.1f} s)")


if __name__ == "__main__":
    main()
