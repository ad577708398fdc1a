"""Torque terms: what each part of the drive torque τ is for.

Per sample and joint (N·m for revolute, N for prismatic joints; joint side)

    τ = inertial + coupling + gravity + friction + loads + rotor

- ``inertial`` D(q) q̈ — the rigid links' inertia (the paper's Σₖ Dᵢₖ q̈ₖ);
- ``coupling`` h(q, q̇) — Coriolis and centrifugal (the paper's Σₖ Σₘ hᵢₖₘ q̇ₖ q̇ₘ);
- ``gravity`` c(q) — holding the links against gravity (the paper's cᵢ);
- ``friction`` b q̇ + f_c(q̇) — the drive's viscous and Coulomb friction (f_c = +c_pos while
  q̇ > 0, −c_neg while q̇ < 0, 0 at rest; c_pos = c_neg = c for a symmetric drive);
- ``loads`` −Jᵀ F — balancing the external forces and moments that act on the links;
- ``rotor`` G² J_m q̈ — accelerating the motor rotor, reflected through the gear.

The sum equals the ``tau`` column of the inverse-dynamics :class:`ResultTable` to rounding, for
either method (the rigid parts are evaluated with the same kernel the run used). In a
forward-dynamics table it equals τ except where a joint is held at a position limit (there the
stop takes up the difference).
"""
from __future__ import annotations

import numpy as np

from ..dynamics import kernels
from ..dynamics.reactions import batch_load_forces
from ..dynamics.rigid import method_code, model_arrays
from ..problems.results import Column
from ._common import chunks, resolve, samples, torque_unit

TERM_NAMES = ("inertial", "coupling", "gravity", "friction", "loads", "rotor")
TERM_LABELS = {
    "inertial": "inertial D·q̈",
    "coupling": "velocity coupling h",
    "gravity": "gravity c",
    "friction": "friction",
    "loads": "external loads −JᵀF",
    "rotor": "rotor inertia G²Jm·q̈",
}


def torque_terms(source, t, q, qd, qdd, gravity=None, loads=None, method="lagrange-euler",
                 should_cancel=None, on_progress=None) -> dict:
    """The six torque terms along samples, ``{name: (S, n) array}`` in :data:`TERM_NAMES` order.

    ``source`` is a Scene (gravity and loads default to the scene's), a Manipulator or a
    RobotModel; ``t`` (S,) s (used for the loads' time windows; None = all at t = 0), ``q``,
    ``qd``, ``qdd`` (S, n) or (n,) in rad, rad/s, rad/s² (m, m/s, m/s² for prismatic joints);
    ``gravity`` world frame, m/s²; ``loads`` a list of Load or LoadArrays. ``should_cancel()``
    is polled between chunks of samples and ``on_progress(fraction)`` told the share done
    (:func:`~raums_gui.analysis._common.chunks`)."""
    src = resolve(source, gravity, loads)
    model = src.model
    t, q, qd, qdd = samples(model, t, q, qd, qdd)
    code = method_code(method)
    arrays = model_arrays(model)
    zero = np.zeros_like(q)
    g0 = np.zeros(3)
    inertial = np.empty_like(q)
    coupling = np.empty_like(q)
    grav = np.empty_like(q)
    Q = np.empty_like(q)
    for a, b in chunks(len(q), should_cancel, on_progress=on_progress):
        kernels.batch_tau(code, arrays, q[a:b], zero[a:b], qdd[a:b], g0, inertial[a:b])
        kernels.batch_tau(code, arrays, q[a:b], qd[a:b], zero[a:b], g0, coupling[a:b])
        kernels.batch_tau(code, arrays, q[a:b], zero[a:b], zero[a:b], src.gravity, grav[a:b])
        batch_load_forces(arrays, t[a:b], q[a:b], src.loads, Q[a:b])
    friction = model.friction_torque(qd)
    rotor = model.reflected_inertia * qdd
    return {"inertial": inertial, "coupling": coupling, "gravity": grav, "friction": friction,
            "loads": -Q, "rotor": rotor}


def torque_terms_of(table, source, method=None, gravity=None, loads=None, should_cancel=None) -> dict:
    """:func:`torque_terms` along the rows of a ResultTable (``method`` defaults to the table's)."""
    src = resolve(source, gravity, loads)
    n = src.model.n
    method = method or table.method or "lagrange-euler"
    return torque_terms(src, table.column("t"), table.block("q", n), table.block("qd", n),
                        table.block("qdd", n), method=method, should_cancel=should_cancel)


def add_torque_term_columns(table, source, method=None, gravity=None, loads=None, should_cancel=None) -> dict:
    """Add ``tau_inertial1..n, tau_coupling1..n, tau_gravity1..n, tau_friction1..n,
    tau_loads1..n, tau_rotor1..n`` to ``table`` (columns already there are overwritten).
    Returns the terms (as :func:`torque_terms`)."""
    src = resolve(source, gravity, loads)
    terms = torque_terms_of(table, src, method=method, should_cancel=should_cancel)
    model = src.model
    cols = [Column(f"tau_{name}{j + 1}", torque_unit(model, j)) for name in TERM_NAMES for j in range(model.n)]
    table.set_columns(cols, np.concatenate([terms[name] for name in TERM_NAMES], axis=1))
    return terms


def term_peaks(terms: dict) -> dict:
    """``{name: (n,) max |term|}`` — the size of each term per joint, for a summary table."""
    return {k: np.max(np.abs(v), axis=0) if len(v) else np.zeros(v.shape[1]) for k, v in terms.items()}
