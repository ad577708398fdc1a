"""Edits of a scene, without Qt: the changes an undo step is made of and the builders of edits.

An edit is a list of *changes*: :class:`AttrChange` (set one attribute of a component) and
:class:`ListChange` (replace the items of a component list in place: add, remove, reorder).
Each change can be applied forwards and backwards, tells whether it changes nothing
(:meth:`~AttrChange.is_noop`) and can be carried over to a deep copy of the scene
(:meth:`~AttrChange.mapped`, for validating an edit on a trial copy before it is made).

The builders keep the scene consistent: per-joint vectors of the motion and the simulation
follow the links they belong to (:func:`joint_vector_changes`), loads follow a renamed link and
go with a removed one, a motion converted to another type keeps its ends
(:func:`converted_motion`). The structural builders (:func:`add_link` ... :func:`move_item`)
return an :class:`Edit`; the GUI's document pushes it as one undoable step.
"""
from __future__ import annotations

import copy
import os
import re
from dataclasses import dataclass
from typing import Callable, Optional

from .components import (
    DH, Drive, EnvironmentObject, Inertia, Joint, Link, Load, Motion, Pose, Scene, Shape, Simulation, TorqueInput,
)

# --------------------------------------------------------------------------- changes


class AttrChange:
    """``setattr(obj, attr, new)``; undone by setting ``old`` back (by default the value
    ``obj.attr`` holds when the change is made)."""

    __slots__ = ("obj", "attr", "old", "new")

    def __init__(self, obj, attr: str, new, old=None, *, take_old=True):
        self.obj = obj
        self.attr = attr
        self.new = new
        self.old = getattr(obj, attr) if take_old else old

    def apply(self, forward: bool) -> None:
        setattr(self.obj, self.attr, self.new if forward else self.old)

    def is_noop(self) -> bool:
        """True when ``new`` equals ``old`` and has its type (1 and 1.0 differ in a scene file)."""
        try:
            return bool(self.new == self.old) and type(self.new) is type(self.old)
        except (TypeError, ValueError):  # numpy arrays compare element-wise
            return False

    def mapped(self, memo: dict) -> "AttrChange":
        """The same change on the deep copy that ``memo`` (``copy.deepcopy``'s memo) made."""
        obj = memo.get(id(self.obj))
        if obj is None:
            obj = copy.deepcopy(self.obj, memo)
        return AttrChange(obj, self.attr, copy.deepcopy(self.new, memo), copy.deepcopy(self.old, memo),
                          take_old=False)

    def key(self):
        """What the change edits; two changes with one key merge into one undo step."""
        return (id(self.obj), self.attr)

    def __repr__(self):
        return f"AttrChange({type(self.obj).__name__}.{self.attr}: {self.old!r} -> {self.new!r})"


class ListChange:
    """Replace the items of ``lst`` in place (``lst[:] = new``); the list object stays the same."""

    __slots__ = ("lst", "old", "new")

    def __init__(self, lst: list, new: list):
        self.lst = lst
        self.old = list(lst)
        self.new = list(new)

    def apply(self, forward: bool) -> None:
        self.lst[:] = self.new if forward else self.old

    def is_noop(self) -> bool:
        """True when the list keeps the same items in the same order."""
        return len(self.old) == len(self.new) and all(a is b for a, b in zip(self.old, self.new))

    def mapped(self, memo: dict) -> "ListChange":
        """The same change on the deep copy that ``memo`` made."""
        lst = memo.get(id(self.lst))
        if lst is None:
            lst = copy.deepcopy(self.lst, memo)
        c = ListChange.__new__(ListChange)
        c.lst = lst
        c.old = [copy.deepcopy(x, memo) for x in self.old]
        c.new = [copy.deepcopy(x, memo) for x in self.new]
        return c

    def key(self):
        return (id(self.lst), None)

    def __repr__(self):
        return f"ListChange({len(self.old)} -> {len(self.new)} items)"


# --------------------------------------------------------------------------- names


def unique_name(base: str, existing) -> str:
    """``base`` if free, else ``base_2``, ``base_3``, ... (a trailing ``_N`` of base is replaced)."""
    existing = set(existing)
    if base not in existing:
        return base
    stem = re.sub(r"_\d+$", "", base) or base
    k = 2
    while f"{stem}_{k}" in existing:
        k += 1
    return f"{stem}_{k}"


# --------------------------------------------------------------------------- defaults


def box_inertia(mass: float, size) -> Inertia:
    """The principal moments (kg·m²) of a solid box of ``mass`` (kg) and edges ``size`` (m)."""
    lx, ly, lz = size
    return Inertia(mass / 12 * (ly * ly + lz * lz), mass / 12 * (lx * lx + lz * lz), mass / 12 * (lx * lx + ly * ly))


def default_link(scene: Scene, name: Optional[str] = None, like: Optional[Link] = None) -> Link:
    """A plausible new link: 1 kg spread like a 0.3 m long, 0.06 m thick bar, a revolute joint in
    the representation the neighbouring link uses (DH, or origin/axis). It has no shapes: its
    collision geometry and its picture follow its joint (capsules along its segments, see
    docs/scene-format.md) until the user gives it a shape."""
    m = scene.manipulator
    name = unique_name(name or f"link{m.n + 1}", (l.name for l in m.links))
    if like is not None and like.joint.dh is None:
        joint = Joint("revolute", dh=None, origin=Pose((0.0, 0.0, 0.3)), axis=(0.0, 0.0, 1.0))
        com = (0.0, 0.0, 0.15)
        inertia = box_inertia(1.0, (0.06, 0.06, 0.3))
    else:
        joint = Joint("revolute", dh=DH(a=0.3))
        com = (-0.15, 0.0, 0.0) if m.dh_convention == "standard" else (0.15, 0.0, 0.0)
        inertia = box_inertia(1.0, (0.3, 0.06, 0.06))
    return Link(name=name, joint=joint, mass=1.0, com=com, inertia=inertia, shapes=[], drive=Drive())


SHAPE_DEFAULTS = {
    "box": dict(size=(0.4, 0.4, 0.4)),
    "sphere": dict(radius=0.2),
    "cylinder": dict(radius=0.15, length=0.5),
    "capsule": dict(radius=0.1, length=0.4),
    "mesh": dict(file=None, scale=(1.0, 1.0, 1.0)),
}


def default_shape(kind: str, file: Optional[str] = None) -> Shape:
    """A new shape of type ``kind`` with the sizes of :data:`SHAPE_DEFAULTS` (m)."""
    s = Shape(kind, **copy.deepcopy(SHAPE_DEFAULTS[kind]))
    if kind == "mesh":
        s.file = file
    return s


def shape_half_height(s: Shape) -> float:
    """Half the extent (m) of ``s`` along its z axis (0 for a mesh)."""
    if s.type == "box" and s.size:
        return s.size[2] / 2
    if s.type == "sphere" and s.radius:
        return s.radius
    if s.type == "cylinder" and s.radius is not None:
        return (s.length or 0) / 2
    if s.type == "capsule" and s.radius is not None:
        return (s.length or 0) / 2 + s.radius
    return 0.0


def default_object(scene: Scene, kind: str, file: Optional[str] = None) -> EnvironmentObject:
    """A new environment object: a ``kind`` shape standing on the floor beside the arm, named
    after its kind (or its mesh file)."""
    shape = default_shape(kind, file)
    base = kind
    if kind == "mesh" and file:
        base = re.sub(r"\W+", "_", file.replace("\\", "/").rsplit("/", 1)[-1].rsplit(".", 1)[0]) or "mesh"
    name = unique_name(base, (o.name for o in scene.environment))
    k = len(scene.environment)
    pose = Pose((0.9, -0.6 + 0.4 * (k % 4), shape_half_height(shape)))
    return EnvironmentObject(name=name, shape=shape, pose=pose)


def default_load(scene: Scene, kind: str, link: Optional[Link] = None) -> Load:
    """A new force (10 N down) or moment (1 N·m about z), in the world frame, on ``link``
    (default: the last link)."""
    links = scene.manipulator.links
    link = link if link is not None else (links[-1] if links else None)
    name = unique_name(kind, (l.name for l in scene.loads))
    vector = (0.0, 0.0, -10.0) if kind == "force" else (0.0, 0.0, 1.0)
    return Load(name=name, type=kind, link=link.name if link else "", vector=vector, frame="world")


UNTITLED = "Untitled"  # the name of a new scene, until it is saved (see :func:`file_scene_name`)


def new_scene() -> Scene:
    """The scene of File ▸ New: a one-link arm, ready to be extended."""
    scene = Scene(name=UNTITLED)
    scene.manipulator.name = "manipulator"
    scene.manipulator.links.append(default_link(scene, "link1"))
    return scene


def file_scene_name(scene: Scene, path: str) -> Optional[str]:
    """The name a scene takes when it is saved to ``path``: the file's name without its ending
    when the scene has none yet (empty, or :data:`UNTITLED`); None when it keeps its own."""
    if (scene.name or "").strip() not in ("", UNTITLED):
        return None
    return os.path.splitext(os.path.basename(path))[0] or None


# --------------------------------------------------------------------------- per-joint vectors


def joint_vector_changes(scene: Scene, mapping) -> list:
    """Changes that re-index every per-joint vector of the motion and the simulation.

    ``mapping[j]`` is the old joint index of new joint ``j`` (None: a new joint, value 0).
    Vectors that do not have one entry per (old) joint are left alone."""
    n = scene.manipulator.n
    changes = []

    def remap(v):
        return [float(v[o]) if o is not None else 0.0 for o in mapping]

    def is_vec(v):
        return isinstance(v, (list, tuple)) and len(v) == n and all(not isinstance(x, (list, tuple)) for x in v)

    def is_rows(v):
        return isinstance(v, (list, tuple)) and v and all(isinstance(r, (list, tuple)) and len(r) == n for r in v)

    def remap_attrs(obj, vectors=(), rows=()):
        """Re-index ``obj``'s per-joint vectors (attributes ``vectors``) and tables of per-joint
        rows (``rows``; an attribute in both is taken as whichever it holds)."""
        for attr in dict.fromkeys(vectors + rows):
            v = getattr(obj, attr)
            if attr in vectors and is_vec(v):
                changes.append(AttrChange(obj, attr, remap(v)))
            elif attr in rows and is_rows(v):
                changes.append(AttrChange(obj, attr, [remap(r) for r in v]))

    m = scene.motion
    if m is not None:
        remap_attrs(m, vectors=("start", "goal"))
        if m.points and all(is_vec(q) for _, q in m.points):
            changes.append(AttrChange(m, "points", [(t, remap(q)) for t, q in m.points]))
        remap_attrs(m, rows=("q",))
    s = scene.simulation
    if s is not None:
        remap_attrs(s, vectors=("initial_q", "initial_qd"))
        remap_attrs(s.torques, vectors=("tau", "kp", "kd", "target"), rows=("tau",))
    return changes


def rename_link_changes(scene: Scene, link: Link, new_name: str) -> list:
    """Rename ``link`` and every load that acts on it."""
    changes = [AttrChange(link, "name", new_name)]
    for load in scene.loads:
        if load.link == link.name:
            changes.append(AttrChange(load, "link", new_name))
    return changes


# --------------------------------------------------------------------------- bound values


class Binding:
    """One value of the scene: ``owner.attr`` or ``owner.attr[index]``. ``tag`` tells apart the
    edits of two fields on the same value (they must not merge into one undo step)."""

    def __init__(self, owner, attr: str, index: Optional[int] = None, tag: Optional[str] = None):
        self.owner = owner
        self.attr = attr
        self.index = index
        self.tag = tag

    def get(self):
        v = getattr(self.owner, self.attr)
        if self.index is None:
            return v
        return None if v is None or self.index >= len(v) else v[self.index]

    def changes(self, value) -> list:
        """The changes that set the value (an entry of a 3-vector: the whole vector, its type kept)."""
        if self.index is None:
            return [AttrChange(self.owner, self.attr, value)]
        old = getattr(self.owner, self.attr)
        seq = list(old) if old is not None else [0.0, 0.0, 0.0]
        seq[self.index] = value
        return [AttrChange(self.owner, self.attr, tuple(seq) if isinstance(old, tuple) or old is None else seq)]

    def key(self):
        return (id(self.owner), self.attr, self.index, self.tag)


# --------------------------------------------------------------------------- motion and simulation

POINT_TO_POINT = ("quintic", "trapezoidal")
INPUT_PARTS = ("motion", "simulation", "torques")


def default_motion(n: int) -> Motion:
    """The motion a scene without one gets on its first edit: quintic, 1 s at 10 ms, q = 0 (rad or m)."""
    return Motion(type="quintic", duration=1.0, dt=0.01, start=[0.0] * n, goal=[0.0] * n)


def motion_ends(m: Motion, n: int):
    """``(q_start, q_goal, T)`` of ``m``: its first and last configuration (n values, rad or m)
    and its end time (s)."""
    if m.type == "via-points" and m.points:
        return list(m.points[0][1]), list(m.points[-1][1]), float(m.points[-1][0])
    if m.type == "table" and m.t and m.q:
        return list(m.q[0]), list(m.q[-1]), float(m.t[-1])
    zeros = [0.0] * n
    return list(m.start or zeros), list(m.goal or zeros), float(m.duration or 1.0)


def converted_motion(m: Motion, kind: str, n: int) -> Motion:
    """A copy of ``m`` of type ``kind``. What the new type needs and ``m`` lacks is made from
    ``m``'s ends (:func:`motion_ends`): a point-to-point motion between them, two via points,
    a two-row table."""
    new = copy.deepcopy(m)
    new.type = kind
    q0, q1, T = motion_ends(m, n)
    if kind in POINT_TO_POINT and m.type not in POINT_TO_POINT:
        new.start, new.goal, new.duration = q0, q1, T
        new.dt = new.dt or 0.01
    elif kind == "via-points" and not m.points:
        new.points = [(0.0, list(q0)), (T, list(q1))]
        new.dt = new.dt or 0.01
    elif kind == "table" and not m.t:
        new.t, new.q = [0.0, T], [list(q0), list(q1)]
    return new


def with_torque_defaults(tq: TorqueInput, n: int) -> TorqueInput:
    """``tq`` (changed in place) with the vectors its type needs: zero constant torques
    (N·m or N), PD gains kp = 100, kd = 20 and a zero target, where they are missing or not n long."""
    if tq.type == "constant" and (tq.tau is None or len(tq.tau) != n or
                                  (tq.tau and isinstance(tq.tau[0], (list, tuple)))):
        tq.tau = [0.0] * n
    if tq.type == "pd":
        tq.kp = tq.kp if tq.kp is not None and len(tq.kp) == n else [100.0] * n
        tq.kd = tq.kd if tq.kd is not None and len(tq.kd) == n else [20.0] * n
        tq.target = tq.target if tq.target is not None and len(tq.target) == n else [0.0] * n
    return tq


def _with_torques(sim: Simulation, n: int) -> Simulation:
    with_torque_defaults(sim.torques, n)
    return sim


def input_owner(scene: Scene, part: str):
    """The scene's motion, simulation or the simulation's drive torques (``part`` one of
    :data:`INPUT_PARTS`); None when the scene has none."""
    if part == "motion":
        return scene.motion
    sim = scene.simulation
    if part == "simulation" or sim is None:
        return sim
    return sim.torques


def input_changes(scene: Scene, part: str, attr: str, value) -> list:
    """The changes that set ``attr`` of the motion, the simulation or its drive torques to ``value``.

    A scene without a motion (simulation) gets a new one (:func:`default_motion`,
    ``Simulation()``) holding the value; a new motion type converts the motion
    (:func:`converted_motion`), a new torque type fills in its vectors (:func:`with_torque_defaults`)."""
    n = scene.manipulator.n
    if part == "motion":
        m = scene.motion
        if attr == "type":
            return [AttrChange(scene, "motion", converted_motion(m or default_motion(n), value, n))]
        if m is None:
            m = default_motion(n)
            setattr(m, attr, value)
            return [AttrChange(scene, "motion", m)]
        return [AttrChange(m, attr, value)]
    sim = scene.simulation
    if sim is None:
        sim = Simulation()
        setattr(sim if part == "simulation" else sim.torques, attr, value)
        return [AttrChange(scene, "simulation", sim if part == "simulation" else _with_torques(sim, n))]
    if part == "torques" and attr == "type":
        tq = copy.deepcopy(sim.torques)
        tq.type = value
        return [AttrChange(sim, "torques", with_torque_defaults(tq, n))]
    return [AttrChange(input_owner(scene, part), attr, value)]


class InputBinding:
    """A value of the scene's motion, simulation or drive torques (``part``), edited through
    :func:`input_changes`; ``scene_of()`` gives the scene (the document's current one). While
    the scene has no motion (simulation), :meth:`get` gives the value a new one would have."""

    index = None

    def __init__(self, scene_of: Callable[[], Scene], part: str, attr: str):
        if part not in INPUT_PARTS:
            raise ValueError(f"part must be one of {INPUT_PARTS}, got {part!r}")
        self.scene_of = scene_of
        self.part = part
        self.attr = attr

    @property
    def owner(self):
        return input_owner(self.scene_of(), self.part)

    def get(self):
        owner = self.owner
        if owner is None:
            n = self.scene_of().manipulator.n
            owner = input_owner(Scene(motion=default_motion(n), simulation=Simulation()), self.part)
        return getattr(owner, self.attr)

    def changes(self, value) -> list:
        return input_changes(self.scene_of(), self.part, self.attr, value)

    def key(self):
        return ("input", self.part, self.attr)


# --------------------------------------------------------------------------- structural edits


@dataclass
class Edit:
    """An edit as one undo step: ``changes`` in order, the undo ``text``, and the component to
    select once it is made (None: keep the selection if it is still in the scene)."""

    changes: list
    text: str
    select: object = None


def add_link(scene: Scene, index: Optional[int] = None, link: Optional[Link] = None) -> Edit:
    """Insert ``link`` (default: :func:`default_link`) at ``index`` (default: the end)."""
    links = scene.manipulator.links
    n = len(links)
    index = n if index is None else max(0, min(index, n))
    like = links[index - 1] if index > 0 else (links[0] if links else None)
    link = link if link is not None else default_link(scene, like=like)
    mapping = list(range(index)) + [None] + list(range(index, n))
    changes = [ListChange(links, links[:index] + [link] + links[index:])] + joint_vector_changes(scene, mapping)
    return Edit(changes, f"Add link {link.name!r}", link)


def remove_link(scene: Scene, link: Link) -> Edit:
    """Remove ``link`` and the loads that act on it."""
    links = scene.manipulator.links
    i = _index(links, link)
    mapping = [k for k in range(len(links)) if k != i]
    changes = [ListChange(links, [l for l in links if l is not link])]
    gone = [l for l in scene.loads if l.link == link.name]
    if gone:
        changes.append(ListChange(scene.loads, [l for l in scene.loads if l.link != link.name]))
    changes += joint_vector_changes(scene, mapping)
    after = links[i + 1] if i + 1 < len(links) else (links[i - 1] if i > 0 else None)
    text = f"Remove link {link.name!r}" + (f" and {len(gone)} load(s) on it" if gone else "")
    return Edit(changes, text, after)


def duplicate_link(scene: Scene, link: Link) -> Edit:
    """A copy of ``link`` (a free name) right after it."""
    links = scene.manipulator.links
    i = _index(links, link)
    dup = copy.deepcopy(link)
    dup.name = unique_name(link.name, (l.name for l in links))
    mapping = list(range(i + 1)) + [i] + list(range(i + 1, len(links)))
    changes = [ListChange(links, links[: i + 1] + [dup] + links[i + 1:])] + joint_vector_changes(scene, mapping)
    return Edit(changes, f"Duplicate link {link.name!r}", dup)


def move_link(scene: Scene, link: Link, delta: int) -> Optional[Edit]:
    """Move ``link`` up (delta -1) or down (+1) the chain; None when it cannot move."""
    links = scene.manipulator.links
    i = _index(links, link)
    j = i + delta
    if not 0 <= j < len(links):
        return None
    mapping = list(range(len(links)))
    mapping[i], mapping[j] = mapping[j], mapping[i]
    changes = [ListChange(links, [links[k] for k in mapping])] + joint_vector_changes(scene, mapping)
    return Edit(changes, f"Move link {link.name!r} {'up' if delta < 0 else 'down'}", link)


def _index(lst, item) -> int:
    for k, x in enumerate(lst):
        if x is item:
            return k
    raise ValueError(f"{item!r} is not in the list")


def add_item(lst: list, item, text: str, index: Optional[int] = None) -> Edit:
    """Insert a shape, environment object or load into its list (default: at the end)."""
    index = len(lst) if index is None else max(0, min(index, len(lst)))
    return Edit([ListChange(lst, lst[:index] + [item] + lst[index:])], text, item)


def remove_item(lst: list, item, text: str, select_after=None) -> Edit:
    """Remove ``item``; then select ``select_after`` (default: its neighbour)."""
    i = _index(lst, item)
    rest = [x for x in lst if x is not item]
    if select_after is None and rest:
        select_after = rest[min(i, len(rest) - 1)]
    return Edit([ListChange(lst, rest)], text, select_after)


def duplicate_item(lst: list, item, text: str, names=None) -> Edit:
    """A copy of ``item`` right after it, named apart from ``names``; an environment object's
    copy stands 0.3 m further along y."""
    i = _index(lst, item)
    dup = copy.deepcopy(item)
    if names is not None and hasattr(dup, "name"):
        dup.name = unique_name(item.name, names)
    if isinstance(dup, EnvironmentObject):
        dup.pose = Pose((dup.pose.xyz[0], dup.pose.xyz[1] + 0.3, dup.pose.xyz[2]), dup.pose.rpy)
    return Edit([ListChange(lst, lst[: i + 1] + [dup] + lst[i + 1:])], text, dup)


def move_item(lst: list, item, delta: int, text: str) -> Optional[Edit]:
    """Swap ``item`` with its neighbour (delta -1 or +1); None when it cannot move."""
    i = _index(lst, item)
    j = i + delta
    if not 0 <= j < len(lst):
        return None
    new = list(lst)
    new[i], new[j] = new[j], new[i]
    return Edit([ListChange(lst, new)], text, item)


__all__ = [
    "AttrChange", "ListChange", "Edit", "Binding", "InputBinding", "unique_name", "box_inertia", "default_link",
    "SHAPE_DEFAULTS", "default_shape", "shape_half_height", "default_object", "default_load", "new_scene",
    "UNTITLED", "file_scene_name",
    "joint_vector_changes", "rename_link_changes", "default_motion", "motion_ends", "converted_motion",
    "with_torque_defaults", "input_owner", "input_changes", "add_link", "remove_link", "duplicate_link",
    "move_link", "add_item", "remove_item", "duplicate_item", "move_item",
]
