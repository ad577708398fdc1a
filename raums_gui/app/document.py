"""The open scene as seen by the GUI: the Qt-free :class:`Scene`, its file, one undo stack,
the selection, and signals that the widgets subscribe to.

Widgets never change the scene directly: they push commands (:mod:`raums_gui.app.commands`)
onto :attr:`SceneDocument.undo_stack`; each command's redo/undo edits the scene and emits
:attr:`SceneDocument.changed` (or :attr:`structureChanged` when components are added, removed
or reordered).
"""
from __future__ import annotations

from typing import Optional

from PySide6.QtCore import QObject, Signal
from PySide6.QtGui import QUndoStack

from ..model.components import Scene
from ..model.robot import RobotModel, compile_manipulator
from ..model.validation import validate_scene


class SceneDocument(QObject):
    sceneReset = Signal()  # a different scene was loaded (new / open / recover)
    changed = Signal(object)  # a component was edited (the component, or None for "anything")
    structureChanged = Signal()  # components added, removed, reordered
    selectionChanged = Signal(object)  # the selected component (or None)
    dirtyChanged = Signal(bool)
    pathChanged = Signal(str)

    def __init__(self, scene: Optional[Scene] = None, path: Optional[str] = None, parent=None):
        super().__init__(parent)
        self.undo_stack = QUndoStack(self)
        self.undo_stack.cleanChanged.connect(lambda clean: self.dirtyChanged.emit(not clean))
        self.scene = scene if scene is not None else Scene()
        self.path = path
        self.selection = None
        self._model: Optional[RobotModel] = None
        self.changed.connect(self._invalidate)
        self.structureChanged.connect(self._invalidate)
        self.sceneReset.connect(self._invalidate)

    # ------------------------------------------------------------------ state
    @property
    def dirty(self) -> bool:
        return not self.undo_stack.isClean()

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

    def select(self, component) -> None:
        if component is not self.selection:
            self.selection = component
            self.selectionChanged.emit(component)

    def push(self, command) -> None:
        self.undo_stack.push(command)

    # ------------------------------------------------------------------ derived
    def robot_model(self) -> Optional[RobotModel]:
        """The compiled model of the current scene, or None while the scene has errors."""
        if self._model is None:
            if any(f.severity == "error" for f in validate_scene(self.scene)):
                return None
            self._model = compile_manipulator(self.scene.manipulator)
        return self._model

    def snapshot(self) -> Scene:
        """A deep copy of the scene for a worker thread."""
        return self.scene.copy()

    def _invalidate(self, *_):
        self._model = None
