"""Compiled inner loops (numba, ``nogil``, cached) of both dynamics methods.

Frames as in :mod:`raums_gui.model.robot`: ``T[i] = world_T_body[i]``; every joint moves about or
along the local z axis of its joint frame (the shared joint and frame kernels are in
:mod:`raums_gui.kinematics.frames`). The arrays come as named tuples (:mod:`.work`).

- :mod:`.lagrange_euler`, :mod:`.newton_euler`: τ and the mass matrix at one sample;
- :mod:`.loads`: the external loads' wrenches and generalized forces, the drive terms;
- :mod:`.batch`: the entry points over batches of samples;
- :mod:`.simulate`: forward simulation.

numba keys each cached kernel on its own file only; :mod:`raums_gui.kernel_cache` keys the cache
folder on all kernel sources, so editing one of these modules recompiles the kernels that call it.
"""
from .batch import batch_drive_torque, batch_energy, batch_forward, batch_mass, batch_tau, cholesky_solve
from .lagrange_euler import le_mass, le_tau
from .loads import drive_tau, load_wrenches, loads_at, wrench_generalized_forces
from .newton_euler import ne_mass, ne_tau
from .simulate import (
    BLOW_UP, EULER, RK4, SEMI_IMPLICIT_EULER, SIM_NONFINITE, SIM_OK, SIM_SINGULAR, SRC_PD, SRC_TABLE, Integration,
    SimRows, TorqueSource, simulate,
)
from .work import METHOD_LE, METHOD_NE, DriveArrays, ModelArrays, Work, make_work

__all__ = [
    "ModelArrays", "DriveArrays", "Work", "make_work", "METHOD_LE", "METHOD_NE",
    "le_tau", "le_mass", "ne_tau", "ne_mass", "load_wrenches", "loads_at", "wrench_generalized_forces", "drive_tau",
    "batch_tau", "batch_mass", "batch_forward", "batch_drive_torque", "batch_energy", "cholesky_solve",
    "simulate", "TorqueSource", "Integration", "SimRows", "SIM_OK", "SIM_SINGULAR", "SIM_NONFINITE", "BLOW_UP",
    "SRC_TABLE", "SRC_PD", "EULER", "SEMI_IMPLICIT_EULER", "RK4",
]
