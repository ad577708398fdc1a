"""The open scene as seen by the GUI: the Qt-free :class:`Scene`, its file, one undo stack,
the selection, and signals that the widgets subscribe to.

Widgets never change the scene directly: they hand edits (:mod:`raums_gui.model.edits`) to the
document, which pushes them as commands (:mod:`raums_gui.app.document.commands`) onto
:attr:`SceneDocument.undo_stack`; each command's redo/undo edits the scene and emits
:attr:`SceneDocument.changed` (or :attr:`structureChanged` when components are added, removed
or reordered).

Every edit of values (the property editor's, the dynamics panel's) goes through
:meth:`SceneDocument.apply_edit`, which first applies the edit to a copy of the scene and
validates it: an edit that makes a new error appear is refused (the scene stays unchanged) and
the findings are returned for the widget to show. Structural edits go through
:meth:`SceneDocument.apply_structural`.
"""
from __future__ import annotations

import copy
from dataclasses import fields, is_dataclass
from typing import Optional

from PySide6.QtCore import QObject, Signal
from PySide6.QtGui import QUndoStack

from ...model.components import Scene
from ...model.edits import Edit
from ...model.robot import RobotModel, compile_manipulator
from ...model.validation import Finding, validate_scene
from .commands import SceneCommand

# attributes whose key in the scene file differs from the component's attribute name
_ATTR_KEYS = {("Simulation", "initial_q"): "initial.q", ("Simulation", "initial_qd"): "initial.qd"}


def attr_key(owner, attr: str) -> str:
    return _ATTR_KEYS.get((type(owner).__name__, attr), attr)


def _join(place: str, key: str) -> str:
    return f"{place}.{key}" if place else key


def index_places(scene: Scene) -> dict:
    """``id(component) -> place`` for every component (dataclass or list) of ``scene``, places
    written as the validator writes them (``manipulator.links[2].inertia``)."""
    places: dict = {}

    def walk(obj, place):
        places[id(obj)] = place
        if isinstance(obj, list):
            for i, item in enumerate(obj):
                if is_dataclass(item):
                    walk(item, f"{place}[{i}]")
            return
        for f in fields(obj):
            if f.name == "source_path":
                continue
            v = getattr(obj, f.name)
            key = attr_key(obj, f.name)
            if is_dataclass(v):
                walk(v, _join(place, key))
            elif isinstance(v, list) and any(is_dataclass(x) for x in v):
                walk(v, _join(place, key))
            elif isinstance(v, list) and f.name in ("links", "environment", "loads", "shapes"):
                walk(v, _join(place, key))  # empty component lists still have a place

    walk(scene, "")
    return places


class SceneDocument(QObject):
    sceneReset = Signal()  # a different scene was loaded (new / open / recover)
    changed = Signal(object)  # a component was edited (the component, or None for "anything")
    structureChanged = Signal()  # components added, removed, reordered
    selectionChanged = Signal(object)  # the selected component (or None)
    dirtyChanged = Signal(bool)
    pathChanged = Signal(str)
    contentChanged = Signal()  # after any of sceneReset / changed / structureChanged

    def __init__(self, scene: Optional[Scene] = None, path: Optional[str] = None, parent=None):
        super().__init__(parent)
        self.undo_stack = QUndoStack(self)
        self.undo_stack.cleanChanged.connect(self._on_clean_changed)
        self.scene = scene if scene is not None else Scene()
        self.path = path
        self.selection = None
        self.revision = 0  # increases with every change of the scene (autosave, caches)
        self._model: Optional[RobotModel] = None
        self._findings: Optional[list] = None
        self._findings_rev = -1
        self._places: Optional[dict] = None
        self._places_rev = -1
        self.changed.connect(self._on_content)
        self.structureChanged.connect(self._on_content)
        self.sceneReset.connect(self._on_content)

    def _on_clean_changed(self, clean: bool) -> None:
        self.dirtyChanged.emit(not clean)

    # ------------------------------------------------------------------ state
    @property
    def dirty(self) -> bool:
        return not self.undo_stack.isClean()

    @property
    def display_name(self) -> str:
        """The file name, or "Untitled" (in the installed language)."""
        if self.path:
            import os

            return os.path.basename(self.path)
        return self.tr("Untitled")

    def reset(self, scene: Scene, path: Optional[str] = None) -> None:
        """Replace the whole scene (clears undo history and selection)."""
        self.scene = scene
        self.path = path
        self.selection = None
        self.undo_stack.clear()
        self.undo_stack.setClean()
        self.sceneReset.emit()
        self.pathChanged.emit(path or "")
        self.selectionChanged.emit(None)
        self.dirtyChanged.emit(False)

    def mark_saved(self, path: str) -> None:
        self.path = path
        self.scene.source_path = path
        self.undo_stack.setClean()
        self.pathChanged.emit(path)
        self.dirtyChanged.emit(False)

    def mark_unsaved(self) -> None:
        """Mark the scene as changed without an undoable command (e.g. recovered work)."""
        self.undo_stack.resetClean()
        self.dirtyChanged.emit(True)

    def select(self, component) -> None:
        if component is not self.selection:
            self.selection = component
            self.selectionChanged.emit(component)

    def push(self, command) -> None:
        self.undo_stack.push(command)

    # ------------------------------------------------------------------ places and findings
    def places(self) -> dict:
        if self._places is None or self._places_rev != self.revision:
            self._places = index_places(self.scene)
            self._places_rev = self.revision
        return self._places

    def place_of(self, component) -> Optional[str]:
        """Where ``component`` sits in the scene (``manipulator.links[2]``), None if not in it."""
        return self.places().get(id(component))

    def place_of_attr(self, owner, attr: str, index: Optional[int] = None) -> str:
        place = _join(self.place_of(owner) or "", attr_key(owner, attr))
        return f"{place}[{index}]" if index is not None else place

    def contains(self, component) -> bool:
        return component is not None and id(component) in self.places()

    def findings(self) -> list[Finding]:
        """Validation findings of the current scene (cached per revision)."""
        if self._findings is None or self._findings_rev != self.revision:
            self._findings = validate_scene(self.scene)
            self._findings_rev = self.revision
        return self._findings

    def errors(self) -> list[Finding]:
        return [f for f in self.findings() if f.severity == "error"]

    # ------------------------------------------------------------------ edits
    def trial(self, changes) -> list[Finding]:
        """Validate ``changes`` applied to a copy of the scene; return the errors at places
        that had no error before (empty: the edit is acceptable). The scene is not touched."""
        memo: dict = {}
        trial_scene = copy.deepcopy(self.scene, memo)
        for change in changes:
            change.mapped(memo).apply(True)
        before = {f.place for f in self.errors()}
        after = [f for f in validate_scene(trial_scene) if f.severity == "error"]
        return [f for f in after if f.place not in before]

    def apply_edit(self, changes, text: str, *, component=None, merge_key=None) -> list[Finding]:
        """Push an edit of values (a list of :mod:`~raums_gui.model.edits` changes) as one
        undoable command, unless it makes a new validation error appear: then nothing changes
        and the new errors are returned (empty: the edit was made, or changed nothing)."""
        changes = [c for c in changes if not c.is_noop()]
        if not changes:
            return []
        refused = self.trial(changes)
        if refused:
            return refused
        self.push(SceneCommand(self, changes, text, component=component, merge_key=merge_key))
        return []

    def apply_structural(self, edit: Optional[Edit]) -> bool:
        """Push a structural :class:`~raums_gui.model.edits.Edit` (components added, removed,
        reordered) as one undoable command and select ``edit.select``; False for None (an edit
        that cannot be made, such as moving the first link up).

        Structural edits are not refused: their builders keep the scene consistent (per-joint
        vectors and loads follow the links), and the places of the errors a scene already has
        move with its components, so "a new error" cannot be told from an old one that moved."""
        if edit is None:
            return False
        self.push(SceneCommand(self, edit.changes, edit.text, structural=True, select=edit.select))
        return True

    # ------------------------------------------------------------------ derived
    def robot_model(self) -> Optional[RobotModel]:
        """The compiled model of the current scene, or None while the scene has errors."""
        if self._model is None:
            if self.errors():
                return None
            self._model = compile_manipulator(self.scene.manipulator)
        return self._model

    def snapshot(self) -> Scene:
        """A deep copy of the scene for a worker thread."""
        return self.scene.copy()

    def _on_content(self, *_):
        self.revision += 1
        self._model = None
        self.contentChanged.emit()
