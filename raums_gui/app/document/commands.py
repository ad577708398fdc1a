"""Undoable edits of the scene.

An edit is a list of *changes* — :class:`AttrChange` (set one attribute of a component) and
:class:`ListChange` (replace the contents of a component list in place: add, remove, reorder)
— wrapped in one :class:`SceneCommand` on the document's undo stack. The functions below
build the structural edits of the component tree (links, shapes, environment objects, loads);
they keep the scene consistent: per-joint vectors of the motion and the simulation follow the
links they belong to, loads follow a renamed link and go with a removed one.
"""
from __future__ import annotations

import copy
import math
import re
import time
from typing import Optional

from PySide6.QtGui import QUndoCommand

from ...model.components import (
    DH, Drive, EnvironmentObject, Inertia, Joint, Link, Load, Pose, Scene, Shape,
)

MERGE_WINDOW = 2.0  # s: consecutive edits of the same field within this time merge into one step


# --------------------------------------------------------------------------- changes


class AttrChange:
    """``setattr(obj, attr, new)``; undone by setting ``old`` back."""

    __slots__ = ("obj", "attr", "old", "new")

    def __init__(self, obj, attr: str, new, old=None, *, take_old=True):
        self.obj = obj
        self.attr = attr
        self.new = new
        self.old = getattr(obj, attr) if take_old else old

    def apply(self, forward: bool) -> None:
        setattr(self.obj, self.attr, self.new if forward else self.old)

    def is_noop(self) -> bool:
        try:
            return bool(self.new == self.old) and type(self.new) is type(self.old)
        except Exception:  # numpy arrays and the like
            return False

    def mapped(self, memo: dict) -> "AttrChange":
        obj = memo.get(id(self.obj))
        if obj is None:
            obj = copy.deepcopy(self.obj, memo)
        return AttrChange(obj, self.attr, copy.deepcopy(self.new, memo), copy.deepcopy(self.old, memo),
                          take_old=False)

    def key(self):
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
        return len(self.old) == len(self.new) and all(a is b for a, b in zip(self.old, self.new))

    def mapped(self, memo: dict) -> "ListChange":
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


class SceneCommand(QUndoCommand):
    """One undoable step: ``changes`` applied in order (undone in reverse).

    ``structural`` commands emit ``document.structureChanged``, the others
    ``document.changed(component)``. ``select`` / ``select_undo`` are the components to select
    after redo / undo. Consecutive commands with the same ``merge_key`` pushed within
    :data:`MERGE_WINDOW` seconds merge into one step."""

    MERGE_ID = 0x52414D  # "RAM"

    def __init__(self, document, changes, text: str, *, component=None, structural=False,
                 select=None, select_undo=None, merge_key=None):
        super().__init__(text)
        self.document = document
        self.changes = list(changes)
        self.component = component
        self.structural = structural
        self.select_redo = select
        self.select_undo = select_undo if select_undo is not None else document.selection
        self.merge_key = merge_key
        self.stamp = time.monotonic()

    def redo(self) -> None:
        for c in self.changes:
            c.apply(True)
        self._notify(self.select_redo)

    def undo(self) -> None:
        for c in reversed(self.changes):
            c.apply(False)
        self._notify(self.select_undo)

    def _notify(self, select) -> None:
        doc = self.document
        if self.structural:
            doc.structureChanged.emit()
            if select is not None and doc.contains(select):
                doc.select(select)
            elif not doc.contains(doc.selection):
                doc.select(None)
        else:
            doc.changed.emit(self.component)

    def id(self) -> int:
        return self.MERGE_ID if self.merge_key is not None and not self.structural else -1

    def mergeWith(self, other) -> bool:
        if not isinstance(other, SceneCommand) or other.merge_key != self.merge_key:
            return False
        if other.stamp - self.stamp > MERGE_WINDOW:
            return False
        mine = {c.key(): c for c in self.changes}
        if set(mine) != {c.key() for c in other.changes}:
            return False
        for c in other.changes:
            mine[c.key()].new = c.new
        self.stamp = other.stamp
        if all(c.is_noop() for c in self.changes):
            self.setObsolete(True)
        return True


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
    lx, ly, lz = size
    return Inertia(mass / 12 * (ly * ly + lz * lz), mass / 12 * (lx * lx + lz * lz), mass / 12 * (lx * lx + ly * ly))


def default_link(scene: Scene, name: Optional[str] = None, like: Optional[Link] = None) -> Link:
    """A plausible new link: 1 kg, 0.3 m long box, a revolute joint in the representation the
    neighbouring link uses (DH, or origin/axis)."""
    m = scene.manipulator
    name = unique_name(name or f"link{m.n + 1}", (l.name for l in m.links))
    size = (0.3, 0.06, 0.06)
    standard = m.dh_convention == "standard"
    if like is not None and like.joint.dh is None:
        joint = Joint("revolute", dh=None, origin=Pose((0.0, 0.0, 0.3)), axis=(0.0, 0.0, 1.0))
        origin = Pose((0.0, 0.0, 0.15), (0.0, math.pi / 2, 0.0))
        com = (0.0, 0.0, 0.15)
        inertia = box_inertia(1.0, (0.06, 0.06, 0.3))
    else:
        joint = Joint("revolute", dh=DH(a=0.3))
        origin = Pose((-0.15, 0.0, 0.0)) if standard else Pose((0.15, 0.0, 0.0))
        com = origin.xyz
        inertia = box_inertia(1.0, size)
    return Link(name=name, joint=joint, mass=1.0, com=com, inertia=inertia,
                shapes=[Shape("box", size=size, origin=origin)], drive=Drive())


SHAPE_DEFAULTS = {
    "box": dict(size=(0.4, 0.4, 0.4)),
    "sphere": dict(radius=0.2),
    "cylinder": dict(radius=0.15, length=0.5),
    "capsule": dict(radius=0.1, length=0.4),
    "mesh": dict(file=None, scale=(1.0, 1.0, 1.0)),
}


def default_shape(kind: str, file: Optional[str] = None) -> Shape:
    s = Shape(kind, **copy.deepcopy(SHAPE_DEFAULTS[kind]))
    if kind == "mesh":
        s.file = file
    return s


def shape_half_height(s: Shape) -> float:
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
    shape = default_shape(kind, file)
    base = kind
    if kind == "mesh" and file:
        base = re.sub(r"\W+", "_", file.replace("\\", "/").rsplit("/", 1)[-1].rsplit(".", 1)[0]) or "mesh"
    name = unique_name(base, (o.name for o in scene.environment))
    k = len(scene.environment)
    pose = Pose((0.9, -0.6 + 0.4 * (k % 4), shape_half_height(shape)))
    return EnvironmentObject(name=name, shape=shape, pose=pose)


def default_load(scene: Scene, kind: str, link: Optional[Link] = None) -> Load:
    links = scene.manipulator.links
    link = link if link is not None else (links[-1] if links else None)
    name = unique_name(kind, (l.name for l in scene.loads))
    vector = (0.0, 0.0, -10.0) if kind == "force" else (0.0, 0.0, 1.0)
    return Load(name=name, type=kind, link=link.name if link else "", vector=vector, frame="world")


def new_scene() -> Scene:
    """The scene of File ▸ New: a one-link arm, ready to be extended."""
    scene = Scene(name="Untitled")
    scene.manipulator.name = "manipulator"
    scene.manipulator.links.append(default_link(scene, "link1"))
    return scene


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


# --------------------------------------------------------------------------- structural edits


def _push(document, changes, text, select=None):
    cmd = SceneCommand(document, changes, text, structural=True, select=select)
    document.push(cmd)
    return cmd


def add_link(document, index: Optional[int] = None, link: Optional[Link] = None) -> Link:
    """Insert a new link at ``index`` (default: the end)."""
    scene = document.scene
    links = scene.manipulator.links
    n = len(links)
    index = n if index is None else max(0, min(index, n))
    like = links[index - 1] if index > 0 else (links[0] if links else None)
    link = link if link is not None else default_link(scene, like=like)
    mapping = list(range(index)) + [None] + list(range(index, n))
    new = links[:index] + [link] + links[index:]
    changes = [ListChange(links, new)] + joint_vector_changes(scene, mapping)
    _push(document, changes, f"Add link {link.name!r}", select=link)
    return link


def remove_link(document, link: Link) -> None:
    """Remove ``link`` (and the loads that act on it)."""
    scene = document.scene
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
    _push(document, changes, text, select=after)


def duplicate_link(document, link: Link) -> Link:
    scene = document.scene
    links = scene.manipulator.links
    i = _index(links, link)
    dup = copy.deepcopy(link)
    dup.name = unique_name(link.name, (l.name for l in links))
    mapping = list(range(i + 1)) + [i] + list(range(i + 1, len(links)))
    changes = [ListChange(links, links[: i + 1] + [dup] + links[i + 1:])] + joint_vector_changes(scene, mapping)
    _push(document, changes, f"Duplicate link {link.name!r}", select=dup)
    return dup


def move_link(document, link: Link, delta: int) -> bool:
    """Move ``link`` up (delta -1) or down (+1) the chain; False when it cannot move."""
    scene = document.scene
    links = scene.manipulator.links
    i = _index(links, link)
    j = i + delta
    if not 0 <= j < len(links):
        return False
    mapping = list(range(len(links)))
    mapping[i], mapping[j] = mapping[j], mapping[i]
    new = [links[k] for k in mapping]
    changes = [ListChange(links, new)] + joint_vector_changes(scene, mapping)
    _push(document, changes, f"Move link {link.name!r} {'up' if delta < 0 else 'down'}", select=link)
    return True


def _index(lst, item) -> int:
    for k, x in enumerate(lst):
        if x is item:
            return k
    raise ValueError(f"{item!r} is not in the list")


def add_item(document, lst: list, item, text: str, index: Optional[int] = None):
    """Insert a shape, environment object or load into its list."""
    index = len(lst) if index is None else max(0, min(index, len(lst)))
    _push(document, [ListChange(lst, lst[:index] + [item] + lst[index:])], text, select=item)
    return item


def remove_item(document, lst: list, item, text: str, select_after=None) -> None:
    i = _index(lst, item)
    rest = [x for x in lst if x is not item]
    if select_after is None and rest:
        select_after = rest[min(i, len(rest) - 1)]
    _push(document, [ListChange(lst, rest)], text, select=select_after)


def duplicate_item(document, lst: list, item, text: str, names=None):
    i = _index(lst, item)
    dup = copy.deepcopy(item)
    if names is not None and hasattr(dup, "name"):
        dup.name = unique_name(item.name, names)
    if isinstance(dup, EnvironmentObject):
        dup.pose = Pose((dup.pose.xyz[0], dup.pose.xyz[1] + 0.3, dup.pose.xyz[2]), dup.pose.rpy)
    _push(document, [ListChange(lst, lst[: i + 1] + [dup] + lst[i + 1:])], text, select=dup)
    return dup


def move_item(document, lst: list, item, delta: int, text: str) -> bool:
    i = _index(lst, item)
    j = i + delta
    if not 0 <= j < len(lst):
        return False
    new = list(lst)
    new[i], new[j] = new[j], new[i]
    _push(document, [ListChange(lst, new)], text, select=item)
    return True


__all__ = [
    "AttrChange", "ListChange", "SceneCommand", "unique_name", "default_link", "default_shape",
    "default_object", "default_load", "new_scene", "joint_vector_changes", "rename_link_changes",
    "add_link", "remove_link", "duplicate_link", "move_link", "add_item", "remove_item",
    "duplicate_item", "move_item",
]
