"""The working environment in the two problems: contacts and clearance along a run.

A :class:`ContactMonitor` sweeps each chunk of a run through the scene's
:class:`~raums_gui.collision.CollisionWorld` and adds to the result table the columns
``min_distance`` (m, least clearance over all checked pairs — exact up to
:data:`CLEARANCE_CAP`; beyond it a lower bound that is itself above the cap; only the least is
searched for exactly, the other pairs only as far as needed to know they are farther), ``contact`` (1 when any pair
touches) and ``contact_pair`` (``"link/object"`` of the deepest touching pair). In a forward
simulation with ``on_contact: "stop"`` the run ends at the first contact sample: that row is
the contact state and the touching links' character of motion reads ``blocked``.

:func:`collision_report` is what ``raums check`` prints.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from ..model.components import Scene
from ..model.robot import RobotModel, compile_manipulator
from ..model.validation_messages import Note
from .results import BLOCKED, Column, ResultTable
from .trajectories import Trajectory

CLEARANCE_CAP = 0.3  # m: clearances up to this are exact in result tables and reports


def collision_world(scene: Scene, model: RobotModel):
    """The scene's collision world (geometry built once; mesh files resolved next to the scene)."""
    from ..collision import CollisionWorld

    return CollisionWorld(scene, model, allowed_pairs=scene.manipulator.allowed_collisions)


def _contract_entry(contact: dict) -> dict:
    """A first contact as a ``raums check --json`` entry (docs/architecture.md); ``self`` is true when the
    ``object`` is another link of the arm (self-collision)."""
    return {"t": float(contact["t"]), "link": contact["link"], "object": contact["object"],
            "distance": float(contact["distance"]), "self": bool(contact.get("self", False))}


def _notes(world, result) -> list[str]:
    notes = []
    if result.default_capsules:
        notes.append(Note("run-default-capsules", ", ".join(result.default_capsules)))
    missing = getattr(world, "links_without_geometry", None)
    if missing:
        notes.append(Note("run-links-without-geometry", ", ".join(missing)))
    return notes


class ContactMonitor:
    """Adds the contact columns to a :class:`ResultTable`, chunk by chunk."""

    def __init__(self, scene: Scene, model: RobotModel, table: ResultTable, world=None):
        self.world = collision_world(scene, model) if world is None else world
        self.model = model
        self.table = table
        self.labels = ("",)
        self.first_contacts: dict = {}
        self.notes: list[str] = []
        self._checked = 0
        self._pair_code: dict[str, int] = {}
        table.set_columns([Column("min_distance", "m"), Column("contact", ""),
                           Column("contact_pair", "", "label", self.labels)])

    def _code(self, label: str) -> int:
        if label not in self._pair_code:
            self.labels = self.labels + (label,)
            self._pair_code[label] = len(self.labels) - 1
            k = self.table.index("contact_pair")
            self.table.columns[k] = Column("contact_pair", "", "label", self.labels)
        return self._pair_code[label]

    def update(self) -> Optional[int]:
        """Sweep the rows added since the last call; the row index of the first contact among
        them, or None."""
        start, stop = self._checked, self.table.n_rows
        if stop <= start:
            return None
        n = self.model.n
        t = self.table.column("t")[start:stop]
        q = self.table.block("q", n)[start:stop]
        res = self.world.sweep(t, q, distance_cap=CLEARANCE_CAP, min_only=True)
        if not self.notes:
            self.notes = _notes(self.world, res)
        rows = slice(start, stop)
        self.table.data[rows, self.table.index("min_distance")] = res.min_distance
        self.table.data[rows, self.table.index("contact")] = res.contact.astype(float)
        codes = np.array([self._code(p) if p else 0 for p in res.contact_pair], dtype=float)
        self.table.data[rows, self.table.index("contact_pair")] = codes
        for c in res.first_contacts:
            key = (c["link"], c["object"])
            if key not in self.first_contacts:
                self.first_contacts[key] = _contract_entry(c)
        self._checked = stop
        first = res.first_contact_index
        return None if first is None else start + first

    def block_contact_row(self, row: int) -> None:
        """Mark the links touching at ``row`` as blocked (character of motion)."""
        names = list(self.model.link_names)
        label = self.table.columns[self.table.index("contact_pair")].labels[int(self.table.data[row, self.table.index("contact_pair")])]
        motion = self.table.index("motion1")
        for name in label.split("/"):
            if name in names:
                self.table.data[row, motion + names.index(name)] = BLOCKED


@dataclass
class CheckReport:
    """What ``raums check`` reports: contacts along the scene's motion (or at its start)."""

    checked: str  # what was checked, in words
    first_contacts: list = field(default_factory=list)  # check --json objects {"t","link","object","distance","self"}
    notes: list = field(default_factory=list)
    least_clearance: Optional[tuple] = None  # (distance m, t s, "link/object")
    pairs_checked: int = 0

    def text(self) -> str:
        lines = [f"collision check along {self.checked}: {self.pairs_checked} link–object pairs"]
        if not self.first_contacts:
            lines.append("  no contacts")
        for c in self.first_contacts:
            kind = " (self-collision)" if c["self"] else ""
            lines.append(f"  CONTACT {c['link']} – {c['object']}{kind}: first at t = {c['t']:.6g} s "
                         f"(distance {c['distance']:.3g} m)")
        if self.least_clearance is not None:
            d, t, pair = self.least_clearance
            lines.append(f"  least clearance {d:.4g} m at t = {t:.6g} s ({pair.replace('/', ' – ')})")
        return "\n".join(lines)


def allow_pairs_touching_at_zero(scene: Scene) -> list:
    """Add to ``scene.manipulator.allowed_collisions`` every pair (two links, or a link and an
    environment object) that touches in the zero configuration q = 0 — for an imported URDF,
    pairs whose collision meshes overlap by construction (MoveIt's setup assistant disables
    them likewise), which would otherwise make every sample a contact. Returns one warning
    (:class:`~raums_gui.model.validation.Finding`) per pair added."""
    from ..model.validation import Finding

    model = compile_manipulator(scene.manipulator)
    world = collision_world(scene, model)
    res = world.sweep(np.zeros(1), np.zeros((1, model.n)), distance_cap=0.0)
    allowed = {frozenset(p) for p in scene.manipulator.allowed_collisions}
    warnings = []
    for c in res.first_contacts:
        pair = (c["link"], c["object"])
        if frozenset(pair) in allowed:
            continue
        allowed.add(frozenset(pair))
        scene.manipulator.allowed_collisions.append(pair)
        what = "links" if c.get("self") else "link and object"
        warnings.append(Finding("warning", "manipulator.allowed_collisions",
                                f"{what} '{pair[0]}' and '{pair[1]}' touch at q = 0 (their collision shapes overlap): "
                                "the pair is allowed, not checked"))
    return warnings


def check_samples(scene: Scene):
    """(t, q, description) of the configurations ``raums check`` examines."""
    n = scene.manipulator.n
    if scene.motion is not None:
        traj = Trajectory(scene.motion)
        q, _, _ = traj.evaluate(traj.times)
        return traj.times, q, f"the motion ({len(traj.times)} samples)"
    q0 = np.zeros(n)
    if scene.simulation is not None and scene.simulation.initial_q is not None:
        q0 = np.asarray(scene.simulation.initial_q, dtype=float)
    return np.zeros(1), q0[None, :], "the initial configuration only (the scene has no motion)"


def collision_report(scene: Scene) -> CheckReport:
    """Contacts of every link–object pair along the scene's motion, first contact times first."""
    model = compile_manipulator(scene.manipulator)
    world = collision_world(scene, model)
    t, q, what = check_samples(scene)
    res = world.sweep(t, q, distance_cap=CLEARANCE_CAP, min_only=True)
    report = CheckReport(checked=what, pairs_checked=len(res.pairs), notes=_notes(world, res))
    report.first_contacts = [_contract_entry(c) for c in res.first_contacts]
    finite = np.isfinite(res.distance)
    if res.distance.size and finite.any():
        d = np.where(finite, res.distance, np.inf)
        s, p = np.unravel_index(np.argmin(d), d.shape)
        report.least_clearance = (float(d[s, p]), float(t[s]), res.pair_labels[p])
    return report
