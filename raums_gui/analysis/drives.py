"""Drive sizing: what each joint's drive must deliver along a run, against its limits.

Conventions (all stated per joint; N·m and rad/s for revolute, N and m/s for prismatic joints):

- **Link side** is the joint: τ the generalized force of the result table (rigid body + rotor
  inertia + friction − loads), q̇ the joint velocity.
- **Motor side** through an ideal gear of ratio G (motor turns per joint turn, docs/scene-format.md):
  motor torque τ_m = τ / G, motor speed ω_m = G·q̇ (so τ_m ω_m = τ q̇). The rotor's own inertia is
  already in τ (as G²J_m q̈), so τ_m is the motor's electromagnetic torque. A negative G only flips
  signs; peaks are of magnitudes. For a prismatic joint G is in rad/m (a screw), τ_m in N·m.
- **Power** p = τ q̇ (W). ``peak_power`` is max p (motoring, what the supply must give),
  ``peak_regen_power`` is max (−p) (braking, what a brake resistor or regenerative supply takes),
  ``mean_power`` is the time average of max(p, 0) — the mean *motoring* power.
- **Energy** ``energy_abs`` = ∫ |p| dt, ``energy_net`` = ∫ p dt (J), by the trapezoid rule over
  the samples; RMS torque = √(∫ τ² dt / T).
- **Limits**: the drive's ``torque_limit`` / ``velocity_limit`` and the joint's URDF-style
  ``limits.effort`` / ``limits.velocity`` (joint side); where both are given the smaller counts.
  ``torque_margin`` = 1 − peak|τ| / limit (the fraction of the limit left; negative = exceeded),
  likewise ``speed_margin``; ``torque_ok`` / ``speed_ok`` pass when peak ≤ limit (None when there
  is no limit).
- **Envelope** of the torque–speed plane: ``"rectangle"`` (|τ| ≤ τ_max and |q̇| ≤ q̇_max: the
  limits as given, the default) or ``"linear"`` (|τ| ≤ τ_max (1 − |q̇| / q̇_max): the line of a DC or
  brushless motor at constant supply voltage, whose back-EMF eats the torque as speed rises —
  read τ_max as the stall torque and q̇_max as the no-load speed; conservative where the data are
  peak ratings). ``envelope_utilization`` is the largest max(|τ|/τ_max, |q̇|/q̇_max) (rectangle) or
  |τ|/τ_max + |q̇|/q̇_max (linear) over the run; the run fits when it is ≤ 1.
"""
from __future__ import annotations

import csv
import io
from dataclasses import asdict, dataclass, field
from typing import Optional

import numpy as np

from ..io.atomic import atomic_write_text
from ._common import Source, resolve, speed_unit, torque_unit, trapz

ENVELOPES = ("rectangle", "linear")


@dataclass(frozen=True)
class JointDrive:
    """Sizing figures of one joint's drive (see the module docstring for the conventions)."""

    joint: int  # from 1
    name: str
    torque_unit: str
    speed_unit: str
    gear_ratio: float
    # link (joint) side
    peak_torque: float
    t_peak_torque: float
    rms_torque: float
    peak_speed: float
    t_peak_speed: float
    peak_power: float
    peak_regen_power: float
    mean_power: float
    energy_abs: float
    energy_net: float
    # motor side
    motor_peak_torque: float
    motor_rms_torque: float
    motor_peak_speed: float
    # limits (joint side; nan = none) and checks
    torque_limit: float
    torque_limit_source: str
    speed_limit: float
    speed_limit_source: str
    torque_margin: float
    speed_margin: float
    torque_ok: Optional[bool]
    speed_ok: Optional[bool]
    envelope_utilization: float
    envelope_ok: Optional[bool]

    @property
    def motor_torque_limit(self) -> float:
        return self.torque_limit / abs(self.gear_ratio) if self.gear_ratio else float("nan")

    @property
    def motor_speed_limit(self) -> float:
        return self.speed_limit * abs(self.gear_ratio)

    @property
    def ok(self) -> Optional[bool]:
        """False if any check fails, True if at least one passed and none failed, None if no limits."""
        checks = [c for c in (self.torque_ok, self.speed_ok, self.envelope_ok) if c is not None]
        if not checks:
            return None
        return all(checks)


@dataclass(frozen=True)
class TorqueSpeed:
    """The run's points in the torque–speed plane of one joint and the drive's envelope.

    ``speed`` and ``torque`` (S,) link side; :meth:`motor` gives them motor side. ``polygon``
    (k, 2) (speed, torque) closed outline of the envelope, None when a limit is missing —
    then ``torque_limit``/``speed_limit`` (nan when none) give the lines that exist."""

    joint: int
    speed: np.ndarray
    torque: np.ndarray
    torque_limit: float
    speed_limit: float
    envelope: str
    gear_ratio: float

    @property
    def polygon(self) -> Optional[np.ndarray]:
        return envelope_polygon(self.torque_limit, self.speed_limit, self.envelope)

    def motor(self) -> "TorqueSpeed":
        G = self.gear_ratio
        return TorqueSpeed(self.joint, self.speed * G, self.torque / G, self.torque_limit / abs(G),
                           self.speed_limit * abs(G), self.envelope, 1.0)


def envelope_polygon(torque_limit: float, speed_limit: float, kind: str = "rectangle") -> Optional[np.ndarray]:
    """Closed outline (k, 2) of (speed, torque) of the envelope; None if a limit is nan."""
    tm, wm = torque_limit, speed_limit
    if not (np.isfinite(tm) and np.isfinite(wm)):
        return None
    if kind == "linear":
        return np.array([[wm, 0.0], [0.0, tm], [-wm, 0.0], [0.0, -tm], [wm, 0.0]])
    return np.array([[-wm, -tm], [wm, -tm], [wm, tm], [-wm, tm], [-wm, -tm]])


@dataclass(frozen=True)
class DriveSizing:
    """Sizing of every drive along one run, plus the whole arm's supply figures."""

    joints: list
    torque_speed: list  # TorqueSpeed per joint
    duration: float
    envelope: str
    peak_total_power: float  # max Σᵢ τᵢ q̇ᵢ (W): a shared supply's peak
    energy_total_abs: float  # Σᵢ ∫ |τᵢ q̇ᵢ| dt (J)
    energy_total_net: float  # ∫ Σᵢ τᵢ q̇ᵢ dt (J)
    notes: list = field(default_factory=list)

    @property
    def ok(self) -> Optional[bool]:
        checks = [j.ok for j in self.joints if j.ok is not None]
        return all(checks) if checks else None

    def failures(self) -> list[str]:
        """One sentence per failed check."""
        out = []
        for j in self.joints:
            if j.torque_ok is False:
                out.append(f"joint {j.joint} ({j.name}): peak torque {j.peak_torque:.4g} {j.torque_unit} "
                           f"exceeds the limit {j.torque_limit:.4g} {j.torque_unit} ({j.torque_limit_source})")
            if j.speed_ok is False:
                out.append(f"joint {j.joint} ({j.name}): peak speed {j.peak_speed:.4g} {j.speed_unit} "
                           f"exceeds the limit {j.speed_limit:.4g} {j.speed_unit} ({j.speed_limit_source})")
            if j.envelope_ok is False and j.torque_ok is not False and j.speed_ok is not False:
                out.append(f"joint {j.joint} ({j.name}): the run leaves the {self.envelope} torque–speed "
                           f"envelope (utilization {j.envelope_utilization:.3g})")
        return out

    def rows(self) -> list[dict]:
        """One dict per joint (the CSV's rows; the GUI's table)."""
        out = []
        for j in self.joints:
            d = asdict(j)
            d["motor_torque_limit"] = j.motor_torque_limit
            d["motor_speed_limit"] = j.motor_speed_limit
            d["ok"] = j.ok
            out.append(d)
        return out

    def csv_text(self) -> str:
        rows = self.rows()
        buf = io.StringIO()
        w = csv.DictWriter(buf, fieldnames=list(rows[0].keys()) if rows else ["joint"], lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: _csv_value(v) for k, v in r.items()})
        return buf.getvalue()

    def write_csv(self, path) -> None:
        """Write :meth:`rows` as CSV (one row per joint), atomically."""
        atomic_write_text(path, self.csv_text())


def _csv_value(v):
    if v is None:
        return ""
    if isinstance(v, bool):
        return "pass" if v else "fail"
    if isinstance(v, float):
        return repr(v)
    return v


def _limit(drive_value: float, urdf_value, what: str):
    vals = []
    if np.isfinite(drive_value):
        vals.append((float(drive_value), f"drive {what}"))
    if urdf_value is not None and np.isfinite(float(urdf_value)):
        vals.append((float(urdf_value), "joint limits." + ("effort" if what == "torque_limit" else "velocity")))
    if not vals:
        return float("nan"), ""
    lim = min(v for v, _ in vals)
    return lim, " & ".join(s for v, s in vals if v == lim)


def _peak(x, t):
    if len(x) == 0:
        return float("nan"), float("nan")
    i = int(np.argmax(np.abs(x)))
    return float(abs(x[i])), float(t[i])


def _check(peak: float, limit: float):
    if not np.isfinite(limit):
        return float("nan"), None
    margin = 1.0 - peak / limit if limit > 0 else -np.inf
    return float(margin), bool(peak <= limit * (1 + 1e-12))


def drive_sizing(source, table=None, *, t=None, qd=None, tau=None, envelope="rectangle") -> DriveSizing:
    """Sizing of every drive along a run.

    ``source``: Scene or Manipulator (drive and URDF limits) or RobotModel (drive limits only).
    The run: a ResultTable (its ``t``, ``qd``, ``tau``), or the arrays ``t`` (S,) s, ``qd`` and
    ``tau`` (S, n) joint side. ``envelope``: "rectangle" or "linear" (module docstring)."""
    if envelope not in ENVELOPES:
        raise ValueError(f"unknown envelope {envelope!r}: use one of {', '.join(ENVELOPES)}")
    src = source if isinstance(source, Source) else resolve(source)
    model = src.model
    n = model.n
    if table is not None:
        t, qd, tau = table.column("t"), table.block("qd", n), table.block("tau", n)
    t = np.asarray(t, dtype=float)
    qd = np.asarray(qd, dtype=float).reshape(len(t), n)
    tau = np.asarray(tau, dtype=float).reshape(len(t), n)
    T = float(t[-1] - t[0]) if len(t) > 1 else 0.0
    p = tau * qd
    joints, curves = [], []
    for j in range(n):
        G = float(model.gear_ratio[j])
        limits = src.manipulator.links[j].joint.limits if src.manipulator is not None else None
        tlim, tsrc = _limit(model.torque_limit[j], limits.effort if limits else None, "torque_limit")
        wlim, wsrc = _limit(model.velocity_limit[j], limits.velocity if limits else None, "velocity_limit")
        pk_tau, t_tau = _peak(tau[:, j], t)
        pk_w, t_w = _peak(qd[:, j], t)
        rms = float(np.sqrt(trapz(tau[:, j] ** 2, t) / T)) if T > 0 else (pk_tau if len(t) else float("nan"))
        pj = p[:, j]
        mean_pos = float(trapz(np.maximum(pj, 0.0), t) / T) if T > 0 else float(max(pj.max(initial=0.0), 0.0))
        tm, tok = _check(pk_tau, tlim)
        wm, wok = _check(pk_w, wlim)
        util, eok = _envelope_use(np.abs(tau[:, j]), np.abs(qd[:, j]), tlim, wlim, envelope)
        aG = abs(G) if G else float("nan")
        joints.append(JointDrive(
            joint=j + 1, name=model.link_names[j], torque_unit=torque_unit(model, j), speed_unit=speed_unit(model, j),
            gear_ratio=G, peak_torque=pk_tau, t_peak_torque=t_tau, rms_torque=rms, peak_speed=pk_w, t_peak_speed=t_w,
            peak_power=float(max(pj.max(initial=0.0), 0.0)), peak_regen_power=float(max((-pj).max(initial=0.0), 0.0)),
            mean_power=mean_pos, energy_abs=float(trapz(np.abs(pj), t)), energy_net=float(trapz(pj, t)),
            motor_peak_torque=pk_tau / aG, motor_rms_torque=rms / aG, motor_peak_speed=pk_w * aG,
            torque_limit=tlim, torque_limit_source=tsrc, speed_limit=wlim, speed_limit_source=wsrc,
            torque_margin=tm, speed_margin=wm, torque_ok=tok, speed_ok=wok,
            envelope_utilization=util, envelope_ok=eok))
        curves.append(TorqueSpeed(j + 1, qd[:, j].copy(), tau[:, j].copy(), tlim, wlim, envelope, G))
    total = p.sum(axis=1)
    notes = []
    if envelope == "linear":
        notes.append("linear envelope: torque_limit read as stall torque, velocity_limit as no-load speed")
    return DriveSizing(joints=joints, torque_speed=curves, duration=T, envelope=envelope,
                       peak_total_power=float(total.max(initial=0.0)) if len(t) else float("nan"),
                       energy_total_abs=float(trapz(np.abs(p), t).sum()), energy_total_net=float(trapz(total, t)),
                       notes=notes)


def _envelope_use(atau, aw, tlim, wlim, kind):
    """(max utilization, fits?) of |τ|, |q̇| samples; nan/None without any limit."""
    have_t, have_w = np.isfinite(tlim), np.isfinite(wlim)
    if not (have_t or have_w) or len(atau) == 0:
        return float("nan"), None
    ut = atau / tlim if have_t else np.zeros_like(atau)
    uw = aw / wlim if have_w else np.zeros_like(aw)
    u = ut + uw if (kind == "linear" and have_t and have_w) else np.maximum(ut, uw)
    umax = float(u.max())
    return umax, bool(umax <= 1.0 + 1e-12)
