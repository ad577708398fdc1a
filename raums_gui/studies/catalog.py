"""Drive catalogs (``"format": "raums-drives"``, version 1) and the choice of a motor and gear per joint.

The rule, per joint j, over every (motor m, gear g) pair and every ok variant; τ, q̇, q̈ are the
joint's rigid-body force plus loads **without** the scene's own drive terms (the candidate drive
replaces them), in N·m, rad/s, rad/s² (N, m/s, m/s² and G in rad/m for a prismatic joint):

- gear: max|τ| ≤ g.peak_torque, rms(τ) ≤ g.rated_torque, G·max|q̇| ≤ g.max_input_speed;
- motor: τₘ = τ/(G·η) + (m.rotor_inertia + g.inertia)·G·q̈; max|τₘ| ≤ m.peak_torque,
  rms(τₘ) ≤ m.rated_torque, G·max|q̇| ≤ m.max_speed;
- of the pairs passing in every variant the lightest (m.mass + g.mass, masses within 1e-9 kg
  equal), ties by motor name, then gear name. rms is sqrt(mean τ²) over a variant's samples.
"""
from __future__ import annotations

import json
from dataclasses import dataclass

import numpy as np

from .spec import SpecError, _is_number, read_json

FORMAT = "raums-drives"
MOTOR_KEYS = ("name", "rated_torque", "peak_torque", "max_speed", "rotor_inertia", "mass")
GEAR_KEYS = ("name", "ratio", "rated_torque", "peak_torque", "max_input_speed", "efficiency", "inertia", "mass")
# the checks in the order of the rule: (name, the limit's owner and key, text for a reason)
CHECKS = (
    ("gear_peak", "gear", "peak_torque", "gear peak torque (max|τ| above every gear's peak_torque)"),
    ("gear_rms", "gear", "rated_torque", "gear rated torque (rms τ above every gear's rated_torque)"),
    ("gear_speed", "gear", "max_input_speed", "gear input speed (G·max|q̇| above max_input_speed for every gear)"),
    ("motor_peak", "motor", "peak_torque", "motor peak torque (max|τₘ| above peak_torque for every pair)"),
    ("motor_rms", "motor", "rated_torque", "motor rated torque (rms τₘ above rated_torque for every pair)"),
    ("motor_speed", "motor", "max_speed", "motor speed (G·max|q̇| above max_speed for every pair)"),
)
MASS_TOL = 1e-9  # kg


@dataclass(frozen=True)
class Catalog:
    motors: tuple  # of dicts with MOTOR_KEYS
    gears: tuple  # of dicts with GEAR_KEYS
    document: dict

    @property
    def pairs(self) -> list[tuple[int, int]]:
        """(motor index, gear index) of every pair, motor-major."""
        return [(i, k) for i in range(len(self.motors)) for k in range(len(self.gears))]

    def pair_arrays(self) -> dict:
        """Per pair (P,): G, η, J = rotor + gear inertia (kg·m², motor side), mass (kg)."""
        m = [self.motors[i] for i, _ in self.pairs]
        g = [self.gears[k] for _, k in self.pairs]
        return {"ratio": np.array([x["ratio"] for x in g]), "eta": np.array([x["efficiency"] for x in g]),
                "inertia": np.array([a["rotor_inertia"] + b["inertia"] for a, b in zip(m, g)]),
                "mass": np.array([a["mass"] + b["mass"] for a, b in zip(m, g)])}


def _items(file, doc, key, keys) -> tuple:
    items = doc.get(key)
    if not isinstance(items, list) or not items:
        raise SpecError(file, key, "expected a non-empty list")
    out, names = [], set()
    for k, item in enumerate(items):
        place = f"{key}[{k}]"
        if not isinstance(item, dict):
            raise SpecError(file, place, "expected an object")
        unknown = [x for x in item if x not in keys and not str(x).startswith("x-")]
        if unknown:
            raise SpecError(file, f"{place}.{unknown[0]}", f"unknown key (allowed: {', '.join(keys)})")
        name = item.get("name")
        if not isinstance(name, str) or not name:
            raise SpecError(file, f"{place}.name", "missing (a name is required)")
        if name in names:
            raise SpecError(file, f"{place}.name", f"{name!r} is listed twice")
        names.add(name)
        entry = {"name": name}
        for x in keys[1:]:
            v = item.get(x)
            if not _is_number(v) or v < 0:
                raise SpecError(file, f"{place}.{x}", f"expected a number >= 0, got {json.dumps(v)}")
            entry[x] = float(v)
        out.append(entry)
    return tuple(out)


def parse_catalog(doc, file=None) -> Catalog:
    """A :class:`Catalog` from a parsed catalog document (:class:`SpecError` names what is wrong)."""
    if not isinstance(doc, dict):
        raise SpecError(file, "(top level)", "expected a JSON object")
    if doc.get("format") != FORMAT:
        raise SpecError(file, "format", f"expected {FORMAT!r}, got {json.dumps(doc.get('format'))}")
    if doc.get("version") != 1 or isinstance(doc.get("version"), bool):
        raise SpecError(file, "version", f"version {json.dumps(doc.get('version'))} is not supported (this program reads 1)")
    motors = _items(file, doc, "motors", MOTOR_KEYS)
    gears = _items(file, doc, "gears", GEAR_KEYS)
    for k, g in enumerate(gears):
        if g["ratio"] <= 0:
            raise SpecError(file, f"gears[{k}].ratio", f"must be > 0, got {g['ratio']}")
        if not 0 < g["efficiency"] <= 1:
            raise SpecError(file, f"gears[{k}].efficiency", f"must be in (0, 1], got {g['efficiency']}")
    return Catalog(motors, gears, doc)


def load_catalog(path) -> Catalog:
    """Read and parse a catalog file (errors name the file)."""
    return parse_catalog(read_json(path, lambda place, problem: SpecError(path, place, problem)), path)


# --------------------------------------------------------------------------- per variant


def pair_figures(pairs: dict, tau, qd, qdd) -> dict:
    """What one variant asks of each candidate: ``tau``, ``qd``, ``qdd`` (S, n) without the
    scene's drive terms. Returns per joint (n,) ``peak``, ``rms`` (of τ), ``speed`` (max|q̇|) and
    per pair and joint (P, n) ``motor_peak``, ``motor_rms`` (of τₘ)."""
    G = pairs["ratio"][:, None, None]
    tm = tau[None] / (G * pairs["eta"][:, None, None]) + (pairs["inertia"][:, None, None] * G) * qdd[None]
    return {"peak": np.abs(tau).max(axis=0), "rms": np.sqrt(np.mean(tau * tau, axis=0)),
            "speed": np.abs(qd).max(axis=0),
            "motor_peak": np.abs(tm).max(axis=1), "motor_rms": np.sqrt(np.mean(tm * tm, axis=1))}


def worst_case(figures: list[dict]) -> dict:
    """The element-wise max over the variants' :func:`pair_figures`."""
    return {k: np.max([f[k] for f in figures], axis=0) for k in figures[0]}


# --------------------------------------------------------------------------- the choice


@dataclass(frozen=True)
class JointChoice:
    joint: int  # from 1
    motor: str = ""
    gear: str = ""
    ratio: float = float("nan")
    mass: float = float("nan")
    used: dict = None  # check name -> fraction of the catalog limit the worst variant uses
    reason: str = ""

    @property
    def chosen(self) -> bool:
        return not self.reason


def _used(catalog: Catalog, worst: dict, j: int) -> np.ndarray:
    """(6, P) fractions of each limit, in :data:`CHECKS` order, for joint j (a zero need uses
    nothing even of a zero limit)."""
    G = np.array([catalog.gears[k]["ratio"] for _, k in catalog.pairs])
    need = {"gear_peak": np.full(len(G), worst["peak"][j]), "gear_rms": np.full(len(G), worst["rms"][j]),
            "gear_speed": G * worst["speed"][j], "motor_peak": worst["motor_peak"][:, j],
            "motor_rms": worst["motor_rms"][:, j], "motor_speed": G * worst["speed"][j]}
    rows = []
    for name, owner, key, _ in CHECKS:
        lim = np.array([(catalog.motors[i] if owner == "motor" else catalog.gears[k])[key] for i, k in catalog.pairs])
        with np.errstate(divide="ignore", invalid="ignore"):
            rows.append(np.where(need[name] == 0, 0.0, need[name] / lim))
    return np.array(rows)


def select(catalog: Catalog, worst: dict, n: int) -> list[JointChoice]:
    """The choice for each of the n joints from the worst case over the ok variants."""
    pairs = catalog.pairs
    masses = catalog.pair_arrays()["mass"]
    out = []
    for j in range(n):
        used = _used(catalog, worst, j)
        passes = (used <= 1.0).all(axis=0)
        if not passes.any():
            failing = [c for c, row in zip(CHECKS, used) if (row > 1.0).all()]
            reason = failing[0][3] if failing else "every pair fails one of the checks (no check fails them all)"
            out.append(JointChoice(j + 1, reason=reason))
            continue
        ok = np.flatnonzero(passes)
        light = masses[ok].min()
        best = min((p for p in ok if masses[p] <= light + MASS_TOL),
                   key=lambda p: (catalog.motors[pairs[p][0]]["name"], catalog.gears[pairs[p][1]]["name"]))
        i, k = pairs[best]
        out.append(JointChoice(j + 1, catalog.motors[i]["name"], catalog.gears[k]["name"], catalog.gears[k]["ratio"],
                               float(masses[best]), {c[0]: float(used[r, best]) for r, c in enumerate(CHECKS)}))
    return out
