"""Compile (or load from the cache) every dynamics kernel once, on a tiny arm.

numba compiles a kernel at its first call while holding the interpreter lock; doing it here, at
set-up time (``python -m raums_gui.dynamics.warmup``), keeps the first run of the application
from freezing its window for the half minute a fresh compilation takes.
"""
from __future__ import annotations

import time


def warm() -> float:
    """Run both problems by both methods on a 2-joint arm (revolute and prismatic, with a load
    and drive data); returns the seconds it took."""
    from ..model.components import DH, Drive, Inertia, Joint, Link, Load, Manipulator, Motion, Scene, Simulation, TorqueInput
    from ..problems.runner import solve

    t0 = time.perf_counter()
    links = [
        Link(name="a", joint=Joint(type="revolute", dh=DH(a=0.3)), mass=1.0, com=(-0.1, 0, 0),
             inertia=Inertia(0.01, 0.01, 0.01), drive=Drive(gear_ratio=10, rotor_inertia=1e-4, viscous_friction=0.1)),
        Link(name="b", joint=Joint(type="prismatic", dh=DH(alpha=1.0)), mass=1.0, inertia=Inertia(0.01, 0.01, 0.01),
             drive=Drive(coulomb_friction=(0.2, 0.1))),
    ]
    for torques in (TorqueInput(type="pd", kp=[1, 1], kd=[1, 1], target=[0, 0]), TorqueInput(type="from-motion")):
        scene = Scene(manipulator=Manipulator(links=links), loads=[Load(name="f", link="b", vector=(0, 0, 1))],
                      motion=Motion(type="quintic", duration=0.01, dt=0.005, start=[0, 0], goal=[0.1, 0.1]),
                      simulation=Simulation(duration=0.01, dt=0.005, torques=torques))
        for method in ("lagrange-euler", "newton-euler"):
            for problem in ("inverse-dynamics", "forward-dynamics"):
                solve(scene, problem, method=method, check_contacts=False)
    import numpy as np

    from ..model.robot import compile_manipulator
    from ..problems.loads import compile_loads
    from . import forward_dynamics, inverse_dynamics, kernels, mass_matrix
    from .rigid import method_code, model_args

    model = compile_manipulator(Manipulator(links=links))
    z, zn = np.zeros((1, 2)), np.zeros(2)
    for method in ("lagrange-euler", "newton-euler"):
        tau = inverse_dynamics(model, [0, 0], [0, 0], [0, 0], method=method)
        forward_dynamics(model, [0, 0], [0, 0], tau, method=method)
        mass_matrix(model, [0, 0], method=method)
        # the symmetric-friction entry point (the analysis' method cross-check calls it)
        kernels.batch_tau_full(method_code(method), *model_args(model), np.zeros(1), z, z, z, np.zeros(3),
                               *compile_loads([], model).args(), zn, zn, zn, np.empty((1, 2)))
    return time.perf_counter() - t0


if __name__ == "__main__":
    print(f"dynamics kernels ready ({warm():.1f} s)")
