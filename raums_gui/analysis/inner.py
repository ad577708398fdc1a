"""Inner workings: the Lagrange–Euler matrices at a sample, and the checks between methods.

- :func:`inner_workings` — ⁰Aᵢ, Uᵢⱼ, Jⱼ, D, hᵢₖₘ (on request), h, c (and τ = D q̈ + h + c) at one
  sample by the paper's sums (:func:`raums_gui.dynamics.lagrange_euler.terms`), in the scene's link
  frames (the DH frames for DH joints), formatted as text or LaTeX ``bmatrix`` for copying.
- :func:`method_cross_check` — the largest difference between Lagrange–Euler and Newton–Euler τ
  (and mass matrices) along a run.
- :func:`round_trip` — the motion recovered from its own computed torques by a forward
  simulation (RK4, same dt), and the largest error.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

from ..dynamics import kernels
from ..dynamics.lagrange_euler import LagrangeEulerTerms, terms as le_terms
from ..dynamics.rigid import method_code, model_arrays, no_drives
from ._common import chunks, resolve, samples
from .numbers import subscript



@dataclass(frozen=True)
class Matrix:
    """One named matrix or vector: ``key`` (ASCII, e.g. "U_2_1"), ``label`` (Unicode, "U₂₁"),
    ``latex`` ("U_{21}"), ``value`` (ndarray), ``unit`` (a hint, may be empty), ``group`` (A0, U,
    J, D, h_ikm, h, c, tau)."""

    key: str
    label: str
    latex: str
    value: np.ndarray
    group: str
    unit: str = ""


def _idx(*ix) -> str:
    return "".join(str(i) for i in ix) if all(i < 10 for i in ix) else ",".join(str(i) for i in ix)


@dataclass(frozen=True)
class InnerWorkings:
    """The Lagrange–Euler matrices at one sample; ``matrices`` in display order."""

    t: Optional[float]
    q: np.ndarray
    qd: np.ndarray
    qdd: Optional[np.ndarray]
    terms: LagrangeEulerTerms
    matrices: list

    def get(self, key: str) -> Matrix:
        for m in self.matrices:
            if m.key == key:
                return m
        raise KeyError(key)

    def groups(self) -> list[str]:
        seen = []
        for m in self.matrices:
            if m.group not in seen:
                seen.append(m.group)
        return seen

    def select(self, groups=None) -> list:
        return [m for m in self.matrices if groups is None or m.group in groups]

    def text(self, groups=None, precision: int = 6, zero_tol: float = 1e-12) -> str:
        """Plain-text blocks ``label =`` then the aligned rows, one blank line between (entries
        below ``zero_tol`` times the matrix's largest shown as 0)."""
        return "\n\n".join(f"{m.label} =\n{format_text(m.value, precision, zero_tol)}" for m in self.select(groups))

    def latex(self, groups=None, precision: int = 6, zero_tol: float = 1e-12) -> str:
        """LaTeX, one ``label = \\begin{bmatrix} … \\end{bmatrix}`` display per matrix."""
        return "\n\n".join(f"{m.latex} = {format_latex(m.value, precision, zero_tol)}" for m in self.select(groups))


def _num(x: float, precision: int) -> str:
    if x == 0:
        return "0"
    s = f"{x:.{precision}g}"
    return "0" if float(s) == 0 else s


def _prepare(a, zero_tol: float) -> np.ndarray:
    a = np.atleast_1d(np.asarray(a, dtype=float))
    if a.ndim == 1:
        a = a[:, None]
    if zero_tol and a.size:
        a = np.where(np.abs(a) <= zero_tol * np.max(np.abs(a)), 0.0, a)
    return a


def format_text(a, precision: int = 6, zero_tol: float = 0.0) -> str:
    """A matrix (or a vector, as a column) as aligned text rows in brackets; entries with
    |x| ≤ zero_tol·max|a| (rounding noise) as 0."""
    a = _prepare(a, zero_tol)
    cells = [[_num(v, precision) for v in row] for row in a]
    w = max(len(c) for row in cells for c in row)
    rows = ["  ".join(c.rjust(w) for c in row) for row in cells]
    if len(rows) == 1:
        return f"[ {rows[0]} ]"
    out = []
    for k, r in enumerate(rows):
        lb, rb = ("⎡", "⎤") if k == 0 else ("⎣", "⎦") if k == len(rows) - 1 else ("⎢", "⎥")
        out.append(f"{lb} {r} {rb}")
    return "\n".join(out)


def _latex_num(x: float, precision: int) -> str:
    s = _num(x, precision)
    if "e" in s:
        m, e = s.split("e")
        return rf"{m} \times 10^{{{int(e)}}}"
    return s


def format_latex(a, precision: int = 6, zero_tol: float = 0.0) -> str:
    """A matrix (a vector as a column) as ``\\begin{bmatrix} … \\end{bmatrix}``."""
    a = _prepare(a, zero_tol)
    body = r" \\ ".join(" & ".join(_latex_num(v, precision) for v in row) for row in a)
    return rf"\begin{{bmatrix}} {body} \end{{bmatrix}}"


def inner_workings(source, q, qd, qdd=None, gravity=None, include_h_ikm=False, t=None) -> InnerWorkings:
    """The paper's matrices at (q, q̇) [and q̈]: ⁰Aᵢ (link frame i in the world), Uᵢⱼ = ∂⁰Aᵢ/∂qⱼ
    (j ≤ i), Jⱼ (pseudo-inertia about link frame j: kg·m², last column kg·m, corner kg), D (mass
    matrix), hᵢₖₘ as n×n matrices per i (with ``include_h_ikm``), h = Σ hᵢₖₘ q̇ₖq̇ₘ, c (gravity),
    and τ = D q̈ + h + c when q̈ is given (N·m / N). Joint indices from 1 in labels."""
    src = resolve(source, gravity, ())
    model = src.model
    n = model.n
    q = np.asarray(q, dtype=float).reshape(n)
    qd = np.asarray(qd, dtype=float).reshape(n)
    le = le_terms(model, q, qd, gravity=src.gravity)
    mats = []
    for i in range(n):
        mats.append(Matrix(f"A0_{i + 1}", f"⁰A{subscript(i + 1)}", f"{{}}^{{0}}A_{{{i + 1}}}", le.A0[i], "A0", "m"))
    for i in range(n):
        for j in range(i + 1):
            ij = _idx(i + 1, j + 1)
            mats.append(Matrix(f"U_{i + 1}_{j + 1}", f"U{subscript(ij)}", f"U_{{{ij}}}", le.U[i, j], "U"))
    for j in range(n):
        mats.append(Matrix(f"J_{j + 1}", f"J{subscript(j + 1)}", f"J_{{{j + 1}}}", le.J[j], "J", "kg·m²"))
    mats.append(Matrix("D", "D", "D", le.D, "D", "kg·m² / kg"))
    if include_h_ikm:
        for i in range(n):
            mats.append(Matrix(f"h_{i + 1}km", f"h{subscript(i + 1)}ₖₘ", f"h_{{{i + 1}km}}", le.h_ikm[i], "h_ikm"))
    mats.append(Matrix("h", "h", "h", le.h, "h", "N·m / N"))
    mats.append(Matrix("c", "c", "c", le.c, "c", "N·m / N"))
    qdd_a = None
    if qdd is not None:
        qdd_a = np.asarray(qdd, dtype=float).reshape(n)
        mats.append(Matrix("tau", "τ = D·q̈ + h + c", r"\tau = D\ddot{q} + h + c", le.tau(qdd_a), "tau", "N·m / N"))
    return InnerWorkings(t=t, q=q, qd=qd, qdd=qdd_a, terms=le, matrices=mats)


def inner_workings_at(table, row: int, source, gravity=None, include_h_ikm=False) -> InnerWorkings:
    """:func:`inner_workings` at row ``row`` of a ResultTable."""
    src = resolve(source, gravity, ())
    n = src.model.n
    return inner_workings(src, table.block("q", n)[row], table.block("qd", n)[row], table.block("qdd", n)[row],
                          include_h_ikm=include_h_ikm, t=float(table.column("t")[row]))


# --------------------------------------------------------------------------- cross-check


@dataclass(frozen=True)
class CrossCheck:
    """Lagrange–Euler vs Newton–Euler along S samples. ``tau_le``/``tau_ne`` (S, n) N·m or N
    (with the loads, without drive terms); ``max_abs`` the largest |Δτ|, at ``sample``/``joint``
    (from 1) and time ``t``; ``max_rel`` = max_abs / max |τ|; ``per_joint`` (n,) max |Δτ|;
    ``max_abs_mass`` the largest |D_LE − D_NE| (kg·m²)."""

    tau_le: np.ndarray
    tau_ne: np.ndarray
    max_abs: float
    max_rel: float
    sample: int
    joint: int
    t: float
    per_joint: np.ndarray
    max_abs_mass: float


def method_cross_check(source, t, q, qd, qdd, gravity=None, loads=None, should_cancel=None) -> CrossCheck:
    """Compare both methods on the same samples (loads included: LE takes them through Jᵀ F,
    NE inside its recursion — independent paths). ``should_cancel()`` is polled between chunks
    of samples (:func:`~raums_gui.analysis._common.chunks`)."""
    src = resolve(source, gravity, loads)
    model = src.model
    t, q, qd, qdd = samples(model, t, q, qd, qdd)
    S, n = q.shape
    arrays = model_arrays(model)
    rigid = no_drives(n)
    out = {m: (np.empty_like(q), np.empty((S, n, n))) for m in ("lagrange-euler", "newton-euler")}
    for a, b in chunks(S, should_cancel):
        for m, (tau, M) in out.items():
            kernels.batch_drive_torque(method_code(m), arrays, t[a:b], q[a:b], qd[a:b], qdd[a:b], src.gravity,
                                       src.loads, rigid, tau[a:b])
            kernels.batch_mass(method_code(m), arrays, q[a:b], M[a:b])
    d = np.abs(out["lagrange-euler"][0] - out["newton-euler"][0])
    k, j = np.unravel_index(int(np.argmax(d)), d.shape) if d.size else (0, 0)
    scale = float(np.max(np.abs(out["newton-euler"][0]), initial=0.0))
    mx = float(d.max(initial=0.0))
    return CrossCheck(tau_le=out["lagrange-euler"][0], tau_ne=out["newton-euler"][0], max_abs=mx,
                      max_rel=mx / scale if scale > 0 else 0.0, sample=int(k), joint=int(j) + 1,
                      t=float(t[k]) if S else float("nan"), per_joint=d.max(axis=0) if S else np.zeros(n),
                      max_abs_mass=float(np.abs(out["lagrange-euler"][1] - out["newton-euler"][1]).max(initial=0.0)))


def method_cross_check_of(table, source, gravity=None, loads=None, should_cancel=None) -> CrossCheck:
    src = resolve(source, gravity, loads)
    n = src.model.n
    return method_cross_check(src, table.column("t"), table.block("q", n), table.block("qd", n), table.block("qdd", n),
                              should_cancel=should_cancel)


# --------------------------------------------------------------------------- round trip


@dataclass
class RoundTrip:
    """The motion q(t) against the forward simulation driven by its own inverse-dynamics torques.

    ``t`` (S,) s; ``q_motion``/``q_simulated`` (S, n); ``error`` = q_simulated − q_motion; ``max_error``
    (rad or m) at joint ``joint`` (from 1) and time ``t_max``; ``per_joint`` (n,); ``table`` the
    simulation's ResultTable; ``status``/``message`` as the simulation ended."""

    t: np.ndarray
    q_motion: np.ndarray
    q_simulated: np.ndarray
    error: np.ndarray
    max_error: float
    joint: int
    t_max: float
    per_joint: np.ndarray
    dt: float
    table: object
    status: str = "complete"
    message: str = ""
    coulomb: bool = True  # whether the drives' Coulomb friction was kept


def _motion_dt(scene, traj) -> float:
    m = scene.motion
    if m.dt is not None:
        return float(m.dt)
    return float(np.min(np.diff(traj.times))) if len(traj.times) > 1 else 1e-3


def round_trip(scene, method="lagrange-euler", dt=None, integrator="rk4", coulomb=True,
               should_cancel=None, on_progress=None) -> RoundTrip:
    """Simulate the scene's motion's own torques (``from-motion``, RK4, the motion's dt unless
    given) from the motion's start state and compare with the motion. Loads and drive terms are
    in both directions, so only the integration error remains — and Coulomb friction's switch at
    q̇ = 0: a joint the motion holds still (or that stops) chatters about rest in the open-loop
    replay, and the error grows. ``coulomb=False`` drops Coulomb friction from both directions to
    tell the two apart.

    ``should_cancel()`` is polled between the simulation's chunks (:class:`~raums_gui.problems.runner.Cancelled`
    is raised, the rows so far attached); ``on_progress(fraction)`` is told the share done (0..1)."""
    from ..model.components import Simulation, TorqueInput
    from ..model.validation import SceneError
    from ..problems.runner import RunError, forward_dynamics_run
    from ..problems.trajectories import Trajectory

    if scene.motion is None:
        raise SceneError("motion", "the round trip needs the scene's motion", scene.source_path)
    traj = Trajectory(scene.motion)
    step = float(dt) if dt is not None else _motion_dt(scene, traj)
    q0, qd0, _ = traj.evaluate([0.0])
    sc = scene.copy()
    if not coulomb:
        for link in sc.manipulator.links:
            link.drive.coulomb_friction = 0.0
    sc.simulation = Simulation(duration=float(traj.t_end), dt=step, integrator=integrator,
                               initial_q=q0[0].tolist(), initial_qd=qd0[0].tolist(),
                               torques=TorqueInput(type="from-motion"), on_contact="continue")
    status, msg = "complete", ""
    on_chunk = None if on_progress is None else (lambda table, fraction: on_progress(fraction))
    try:  # "continue": contacts do not act
        table = forward_dynamics_run(sc, method=method, check_contacts=False, on_chunk=on_chunk,
                                     should_cancel=should_cancel)
    except RunError as e:
        table, status, msg = e.table, "failed", str(e)
    n = scene.manipulator.n
    t = table.column("t").copy()
    qs = table.block("q", n).copy()
    qm = traj.evaluate(t)[0] if len(t) else np.zeros((0, n))
    err = qs - qm
    a = np.abs(err)
    k, j = np.unravel_index(int(np.argmax(a)), a.shape) if a.size else (0, 0)
    return RoundTrip(t=t, q_motion=qm, q_simulated=qs, error=err, max_error=float(a.max(initial=0.0)), joint=int(j) + 1,
                     t_max=float(t[k]) if len(t) else float("nan"), per_joint=a.max(axis=0) if len(t) else np.zeros(n),
                     dt=step, table=table, status=status, message=msg, coulomb=coulomb)
