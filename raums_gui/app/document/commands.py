"""The undo step of the scene: a :class:`SceneCommand` wraps one edit (a list of the changes
of :mod:`raums_gui.model.edits`) for the document's ``QUndoStack``."""
from __future__ import annotations

import time

from PySide6.QtGui import QUndoCommand

MERGE_WINDOW = 2.0  # s: consecutive edits of the same field within this time merge into one step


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


__all__ = ["SceneCommand", "MERGE_WINDOW"]
