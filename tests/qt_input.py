"""Input as a user gives it, for the GUI tests (pytest-qt's ``qtbot``)."""
from __future__ import annotations

from PySide6.QtCore import Qt


def type_into(qtbot, field, text: str) -> None:
    """Type into a one-line field like a user: select all, type ``text``, press Enter."""
    field.setFocus()
    field.selectAll()
    qtbot.keyClicks(field, text)
    qtbot.keyClick(field, Qt.Key.Key_Return)
