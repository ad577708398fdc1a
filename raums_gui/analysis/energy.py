"""Energy and integrator quality.

Energy balance of the arm (rigid links + motor rotors, J; powers in W):

    dE/dt = q̇·τ − P_friction + P_loads,       E = kinetic (incl. ½ G²J_m q̇²) + potential

with P_friction = Σ (b q̇² + τ_c(q̇) q̇) the power the drives' friction dissipates (τ_c the Coulomb
torque: +c_pos while q̇ > 0, −c_neg while q̇ < 0) and
P_loads = q̇·(Jᵀ F) the power of the external loads on the links. We use the **integrated** form,
which is robust to noise:

    residual(t) = E(t) − E(0) − ∫₀ᵗ (q̇·τ − P_friction + P_loads) dt     (trapezoid rule)

Exact dynamics give residual ≡ 0; a forward simulation's residual is the integrator's energy error
(plus the trapezoid rule's own O(Δt²) error, small beside an explicit Euler's O(Δt)). Positive: the
integrator *creates* energy (the paper's explicit Euler does on any oscillating arm); negative:
numerical damping, or energy taken by joint-limit stops. ``power_residual`` = d(residual)/dt (by
central differences) shows where it happens.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from typing import Optional

import numpy as np

from ..dynamics.reactions import batch_load_forces
from ..dynamics.rigid import model_arrays
from ..problems.results import Column
from ..problems.runner import Cancelled, RunError, forward_dynamics_run
from ._common import resolve, cumtrapz

#: |residual| at the end above this share of the energy scale raises a warning
DEFAULT_TOLERANCE = 1e-3


@dataclass(frozen=True)
class EnergyBalance:
    """Energy bookkeeping along a run. Arrays (S,): ``t`` s; ``kinetic``, ``potential``, ``total``
    J; ``input_power`` q̇·τ, ``friction_power`` (≥ 0, dissipated), ``load_power`` W; ``work`` the
    running ∫(q̇·τ − P_friction + P_loads) dt, J; ``residual`` = total − total[0] − work, J;
    ``power_residual`` its rate, W. ``scale`` J: the energy scale the relative residual is
    measured against (largest of the kinetic energy, |E − E(0)| and ∫|q̇·τ| dt)."""

    t: np.ndarray
    kinetic: np.ndarray
    potential: np.ndarray
    total: np.ndarray
    input_power: np.ndarray
    friction_power: np.ndarray
    load_power: np.ndarray
    work: np.ndarray
    residual: np.ndarray
    power_residual: np.ndarray
    scale: float
    tolerance: float = DEFAULT_TOLERANCE
    limit_samples: int = 0  # samples with a joint held at a position limit

    @property
    def final_residual(self) -> float:
        return float(self.residual[-1]) if len(self.residual) else 0.0

    @property
    def max_abs_residual(self) -> float:
        return float(np.max(np.abs(self.residual))) if len(self.residual) else 0.0

    @property
    def relative_residual(self) -> float:
        """Largest |residual| over the energy scale."""
        return self.max_abs_residual / self.scale if self.scale > 0 else 0.0

    @property
    def verdict(self) -> str:
        """"balanced", "gains energy" or "loses energy"."""
        if self.relative_residual <= self.tolerance:
            return "balanced"
        return "gains energy" if self.residual[int(np.argmax(np.abs(self.residual)))] > 0 else "loses energy"

    def warnings(self, integrator: str = "", dt: Optional[float] = None) -> list[str]:
        """Warnings for a simulation whose energy does not balance (empty when it does)."""
        v = self.verdict
        if v == "balanced":
            return []
        k = int(np.argmax(np.abs(self.residual)))
        what = f"the {integrator} integrator" if integrator else "the integrator"
        step = f" (dt = {dt:g} s)" if dt else ""
        size = f"{self.residual[k]:+.4g} J at t = {self.t[k]:.4g} s, {100 * self.relative_residual:.3g} % of {self.scale:.4g} J"
        if v == "gains energy":
            return [f"energy balance: {what}{step} gains energy ({size}): refine simulation.dt "
                    f"(halve it and compare) or use the rk4 integrator"]
        why = " — the joint-limit stops absorb energy" if self.limit_samples else ""
        return [f"energy balance: {what}{step} loses energy ({size}){why}; if unexpected, refine "
                f"simulation.dt or use the rk4 integrator"]


def energy_balance(table, source, gravity=None, loads=None, tolerance=DEFAULT_TOLERANCE) -> EnergyBalance:
    """The energy balance along a ResultTable's rows (forward or inverse dynamics).

    ``source``: the Scene (or Manipulator / RobotModel) the table was computed for; gravity and
    loads default to the scene's. Uses the table's ``kinetic_energy``, ``potential_energy``,
    ``qd``, ``tau`` columns."""
    src = resolve(source, gravity, loads)
    model = src.model
    n = model.n
    t = table.column("t").copy()
    q, qd, tau = table.block("q", n), table.block("qd", n), table.block("tau", n)
    ke = table.column("kinetic_energy").copy()
    pe = table.column("potential_energy").copy()
    E = ke + pe
    p_in = np.einsum("sj,sj->s", qd, tau)
    p_f = (model.viscous_friction * qd**2 + model.coulomb_torque(qd) * qd).sum(axis=1)
    Q = np.empty_like(q)
    batch_load_forces(model_arrays(model), np.ascontiguousarray(t), np.ascontiguousarray(q), src.loads, Q)
    p_l = np.einsum("sj,sj->s", qd, Q)
    work = cumtrapz(p_in - p_f + p_l, t)
    residual = E - (E[0] if len(E) else 0.0) - work
    rate = np.gradient(residual, t) if len(t) > 2 else np.zeros_like(residual)
    scale = max(float(np.max(ke, initial=0.0)), float(np.max(np.abs(E - E[0]), initial=0.0)) if len(E) else 0.0,
                float(cumtrapz(np.abs(p_in), t)[-1]) if len(t) else 0.0, 1e-12)
    limit = 0
    if "motion1" in table.column_names:
        codes = table.block("motion", n)
        from ..problems.results import AT_LIMIT

        limit = int(np.any(codes == AT_LIMIT, axis=1).sum())
    return EnergyBalance(t=t, kinetic=ke, potential=pe, total=E, input_power=p_in, friction_power=p_f,
                         load_power=p_l, work=work, residual=residual, power_residual=rate, scale=scale,
                         tolerance=tolerance, limit_samples=limit)


def add_energy_columns(table, balance: EnergyBalance) -> None:
    """Add ``input_power, friction_power, load_power`` (W), ``work, energy_residual`` (J) and
    ``power_residual`` (W) to ``table``."""


    spec = (("input_power", "W", balance.input_power), ("friction_power", "W", balance.friction_power),
            ("load_power", "W", balance.load_power), ("work", "J", balance.work),
            ("energy_residual", "J", balance.residual), ("power_residual", "W", balance.power_residual))
    table.set_columns([Column(n, u) for n, u, _ in spec], np.stack([v for _, _, v in spec], axis=1))


# --------------------------------------------------------------------------- integrator comparison


@dataclass
class IntegratorRun:
    """One simulation of a comparison: ``label`` e.g. "rk4, dt = 0.001 s"."""

    label: str
    integrator: str
    dt: float
    table: object  # ResultTable (partial when the run failed)
    balance: Optional[EnergyBalance]
    status: str  # "complete" or "failed"
    message: str = ""
    max_dq: float = float("nan")  # max |q − q_reference| over common times, rad or m
    max_dq_joint: int = 0  # from 1
    seconds: float = 0.0  # wall time


@dataclass
class IntegratorComparison:
    """Reruns of a scene's simulation with other steps and integrators (for overlay plots).

    ``reference`` is the label of the run the others are measured against (the finest RK4)."""

    runs: list
    reference: str
    warnings: list = field(default_factory=list)

    def run(self, label: str) -> IntegratorRun:
        return next(r for r in self.runs if r.label == label)

    def summary(self) -> list[dict]:
        """Per run: label, integrator, dt, status, max |Δq| vs the reference, energy residuals."""
        out = []
        for r in self.runs:
            b = r.balance
            out.append({
                "label": r.label, "integrator": r.integrator, "dt": r.dt, "status": r.status,
                "samples": r.table.n_rows if r.table is not None else 0,
                "max_dq": r.max_dq, "max_dq_joint": r.max_dq_joint,
                "final_residual": b.final_residual if b else float("nan"),
                "max_abs_residual": b.max_abs_residual if b else float("nan"),
                "relative_residual": b.relative_residual if b else float("nan"),
                "verdict": b.verdict if b else r.status,
                "seconds": r.seconds, "message": r.message,
            })
        return out


class ComparisonCancelled(Cancelled):
    """:func:`compare_integrators` was cancelled: ``runs`` the :class:`IntegratorRun` s finished
    before, ``table`` the rows of the run that was going (None between runs)."""

    def __init__(self, runs, table=None):
        super().__init__(table)
        self.runs = runs


def _label(integrator: str, dt: float) -> str:
    return f"{integrator}, dt = {dt:g} s"


def _steps(duration: float, dt: float) -> int:
    return int(np.floor(float(duration) / dt + 1e-9)) + 1


def compare_integrators(scene, integrators=None, halvings: int = 1, method="lagrange-euler",
                        reference_halvings: int = 2, tolerance=DEFAULT_TOLERANCE,
                        should_cancel=None, on_progress=None) -> IntegratorComparison:
    """Rerun the scene's simulation to judge the integration.

    Runs: the scene's integrator at dt, dt/2, … (``halvings`` halvings); each of ``integrators``
    (default: the three of docs/scene-format.md) at dt; and the reference, RK4 at dt / 2**reference_halvings
    (or the finest RK4 run, if finer). Each run's ``max_dq`` is max |q − q_ref| (rad or m) over
    its samples, the reference interpolated linearly onto them (its grid contains theirs).
    A run that fails (diverges) is kept with its partial table and message.

    ``should_cancel()`` is polled before each run and between the chunks of a run (as
    :func:`raums_gui.problems.runner.solve` does): when it answers True,
    :class:`ComparisonCancelled` (a :class:`~raums_gui.problems.runner.Cancelled`) is raised.
    ``on_progress(fraction, label)`` is told the share of all the runs' steps done so far (0..1)
    and the label of the run going."""
    sim = scene.simulation
    if sim is None:
        from ..model.validation import SceneError

        raise SceneError("simulation", "comparing integrators needs the scene's simulation", scene.source_path)
    dt0 = float(sim.dt)
    wanted = [(sim.integrator, dt0 / 2**k) for k in range(halvings + 1)]
    for ig in integrators if integrators is not None else ("euler", "semi-implicit-euler", "rk4"):
        if (ig, dt0) not in wanted:
            wanted.append((ig, dt0))
    ref = ("rk4", dt0 / 2**reference_halvings)
    finest_rk4 = min((d for ig, d in wanted if ig == "rk4"), default=np.inf)
    if finest_rk4 <= ref[1]:
        ref = ("rk4", finest_rk4)
    if ref not in wanted:
        wanted.append(ref)
    src = resolve(scene)
    steps = [_steps(sim.duration, dt) for _, dt in wanted]
    total, done = float(sum(steps)), 0
    runs = []
    for (ig, dt), n_steps in zip(wanted, steps):
        label = _label(ig, dt)
        if should_cancel is not None and should_cancel():
            raise ComparisonCancelled(runs)
        on_chunk = None
        if on_progress is not None:
            on_progress(done / total, label)
            on_chunk = (lambda table, f, base=done, k=n_steps, label=label: on_progress((base + f * k) / total, label))
        sc = scene.copy()
        sc.simulation = replace(sim, integrator=ig, dt=dt)
        t0 = time.perf_counter()
        try:
            table = forward_dynamics_run(sc, method=method, check_contacts=sim.on_contact == "stop",
                                         on_chunk=on_chunk, should_cancel=should_cancel)
            status, msg = "complete", ""
        except RunError as e:
            table, status, msg = e.table, "failed", str(e)
        except Cancelled as e:
            raise ComparisonCancelled(runs, e.table) from None
        secs = time.perf_counter() - t0
        done += n_steps
        bal = energy_balance(table, src, tolerance=tolerance) if table is not None and table.n_rows > 1 else None
        runs.append(IntegratorRun(label, ig, dt, table, bal, status, msg, seconds=secs))
    if on_progress is not None:
        on_progress(1.0, "")
    ref_run = next(r for r in runs if (r.integrator, r.dt) == ref)
    n = src.model.n
    if ref_run.table is not None and ref_run.table.n_rows:
        tr = ref_run.table.column("t")
        qr = ref_run.table.block("q", n)
        for r in runs:
            if r.table is None or r.table.n_rows == 0:
                continue
            t = r.table.column("t")
            keep = t <= tr[-1] + 1e-12
            if not keep.any():
                continue
            qi = np.stack([np.interp(t[keep], tr, qr[:, j]) for j in range(n)], axis=1)
            d = np.abs(r.table.block("q", n)[keep] - qi)
            r.max_dq = float(d.max())
            r.max_dq_joint = int(np.argmax(d.max(axis=0))) + 1
    warnings = []
    for r in runs:
        if r.status == "failed":
            warnings.append(f"{r.label}: {r.message}")
        elif r.balance is not None:
            warnings += [f"{r.label}: {w}" for w in r.balance.warnings(r.integrator, r.dt)]
    return IntegratorComparison(runs=runs, reference=ref_run.label, warnings=warnings)

