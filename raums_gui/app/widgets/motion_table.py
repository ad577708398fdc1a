"""The editor of a via-point or table motion: a grid of t and q per joint.

One row per via point (table: per time), the columns t (s) and q1 … qn (rad or m), each cell
read as a number field reads it (``pi/2``, ``30deg``, ``0,5``). Rows are added after the current
one and removed with the buttons; a spreadsheet's cells paste at the current cell (Ctrl+V or
Paste: tab or ``;`` separated, a decimal comma accepted); a CSV file replaces the rows (Import
CSV…; a results export gives its t and q columns).

Every accepted change — a cell, a row added or removed, a paste, an import — is one validated
edit on the document's undo stack (:meth:`SceneDocument.apply_edit`). What cannot be read or
what the validator refuses (times not increasing, a row of the wrong length, NaN) leaves the
scene unchanged: the message shows under the grid, naming the row and the column, the cell
turns red and keeps what was typed; Esc puts the scene's rows back.
"""
from __future__ import annotations

import re
from typing import Optional

from PySide6.QtCore import QEvent, Qt, Signal
from PySide6.QtGui import QBrush, QColor, QGuiApplication, QKeySequence
from PySide6.QtWidgets import (
    QAbstractItemView, QHBoxLayout, QPushButton, QTableWidget, QTableWidgetItem, QVBoxLayout, QWidget,
)

from ...io.reading import read_input
from ...model.expressions import format_number
from ...model.motion_grid import (
    GRID_MOTIONS, GridError, cell_of_place, grid_changes, is_header, motion_grid, parse_grid, split_cells,
    table_from_text,
)
from ...model.validation import SceneError
from ..dialogs.service import dialogs
from ..i18n import finding_text, problem_text, scene_error_text
from .fields import error_label

INVALID_CELL = QColor("#ffcdd2")
_PLACEHOLDER = re.compile(r"%(\d)")


def _fill(template: str, *args) -> str:
    """``template`` (a translated text) with ``%1``, ``%2`` … replaced by ``args`` in one pass
    (an argument holding ``%2`` stays as it is)."""
    return _PLACEHOLDER.sub(lambda m: str(args[int(m.group(1)) - 1]), template)


class _GridTable(QTableWidget):
    """The grid itself: Ctrl+V pastes, Esc (outside a cell's editor) puts the scene's rows back."""

    def __init__(self, editor: "MotionTableEditor"):
        super().__init__(0, 0, editor)
        self.editor = editor

    def event(self, event):
        if (event.type() == QEvent.Type.ShortcutOverride and event.key() == Qt.Key.Key_Escape
                and self.editor.error_text and self.state() != QAbstractItemView.State.EditingState):
            event.accept()  # Esc puts the rows back here, before any window shortcut (Cancel Run) sees it
            return True
        return super().event(event)

    def keyPressEvent(self, event):
        if event.matches(QKeySequence.StandardKey.Paste):
            self.editor.paste()
            event.accept()
            return
        if event.key() == Qt.Key.Key_Escape and self.state() != QAbstractItemView.State.EditingState:
            self.editor.revert()
            event.accept()
            return
        super().keyPressEvent(event)


class MotionTableEditor(QWidget):
    """The rows of the scene's via-point or table motion, edited through ``document``."""

    statusMessage = Signal(str)
    refused = Signal(str)  # the message of a refused change

    def __init__(self, document, parent=None):
        super().__init__(parent)
        self.setObjectName("motionTableEditor")
        self.document = document
        self.error_text: Optional[str] = None
        self._loading = False
        self._shown = None  # (headers, texts) of the scene's rows while the grid shows just them

        self.table = _GridTable(self)
        self.table.setObjectName("motionTable")
        self.table.setMinimumHeight(150)
        self.table.verticalHeader().setDefaultSectionSize(22)
        self.table.horizontalHeader().setStretchLastSection(True)
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectItems)
        self.table.itemChanged.connect(self._on_item_changed)

        buttons = QHBoxLayout()
        buttons.setContentsMargins(0, 0, 0, 0)
        specs = ((self.tr("Add row"), "motionAddRow", self.tr("Add a row after the current one"), self.add_row),
                 (self.tr("Remove rows"), "motionRemoveRows", self.tr("Remove the selected rows"), self.remove_rows),
                 (self.tr("Paste"), "motionPaste",
                  self.tr("Paste a spreadsheet's cells at the current cell (tab or ; separated)"), self.paste),
                 (self.tr("Import CSV…"), "motionImportCsv",
                  self.tr("Replace the rows by those of a CSV file (t, q1 … qn)"), self.import_csv))
        for text, name, tip, slot in specs:
            button = QPushButton(text)
            button.setObjectName(name)
            button.setToolTip(tip)
            button.clicked.connect(lambda _checked=False, s=slot: s())
            buttons.addWidget(button)
        buttons.addStretch(1)

        self.error_label = error_label("motionTableError")

        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.setSpacing(3)
        lay.addWidget(self.table, 1)
        lay.addLayout(buttons)
        lay.addWidget(self.error_label)

        document.sceneReset.connect(self.load)
        document.structureChanged.connect(self.load)
        document.changed.connect(self.load)
        self.load()

    # ---------------------------------------------------------------- showing
    def motion(self):
        """The scene's motion when it is a via-point or table motion, else None."""
        m = self.document.scene.motion
        return m if m is not None and m.type in GRID_MOTIONS else None

    def column_name(self, column: int) -> str:
        return "t" if column == 0 else f"q{column}"

    def load(self, *_) -> None:
        """Show the scene's rows (and drop what a refused change left in the grid)."""
        m = self.motion()
        scene = self.document.scene
        rows = motion_grid(m) if m is not None else []
        headers = [self.tr("t (s)")]
        for j, link in enumerate(scene.manipulator.links, start=1):
            unit = self.tr("q%1 (m)") if link.joint.type == "prismatic" else self.tr("q%1 (rad)")
            headers.append(_fill(unit, j))
        shown = (headers, [[format_number(v) for v in row] for row in rows])
        if shown != self._shown or self.error_text is not None:  # a long table is not refilled for nothing
            self._set_texts(shown[1], headers)
            self._shown = shown
            self._show_error(None)
        self.setEnabled(m is not None)

    def _set_texts(self, texts, headers=None) -> None:
        self._shown = None
        self._loading = True
        try:
            if headers is not None:
                self.table.setColumnCount(len(headers))
                self.table.setHorizontalHeaderLabels(headers)
            self.table.setRowCount(len(texts))
            for i, row in enumerate(texts):
                for j, text in enumerate(row):
                    item = self.table.item(i, j)
                    if item is None:
                        self.table.setItem(i, j, QTableWidgetItem(text))
                    else:
                        item.setText(text)
                        item.setData(Qt.ItemDataRole.BackgroundRole, None)
                    self.table.item(i, j).setTextAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
        finally:
            self._loading = False

    def texts(self) -> list[list[str]]:
        """The grid's cell texts, as shown."""
        return [[(self.table.item(i, j).text() if self.table.item(i, j) else "")
                 for j in range(self.table.columnCount())] for i in range(self.table.rowCount())]

    def revert(self) -> None:
        """Put the scene's rows back (what Esc does)."""
        self.load()

    # ---------------------------------------------------------------- messages
    def _show_error(self, message: Optional[str], cell=None) -> bool:
        """Show ``message`` under the grid and mark ``cell`` = (row, column) red (None: clear)."""
        self.error_text = message
        self.error_label.setText(message or "")
        self.error_label.setVisible(bool(message))
        if message is None:
            return True
        row, column = cell if cell is not None else (None, None)
        if row is not None and row < self.table.rowCount():
            columns = range(self.table.columnCount()) if column is None else [column]
            self._loading = True
            for j in columns:
                item = self.table.item(row, j)
                if item is not None:
                    item.setBackground(QBrush(INVALID_CELL))
            self._loading = False
            self.table.setCurrentCell(row, column or 0)
        self.refused.emit(message)
        self.statusMessage.emit(_fill(self.tr("Refused: %1"), message))
        return False

    def _located(self, row: Optional[int], column: Optional[int], problem: str) -> str:
        if row is None:
            return problem
        if column is None:
            return _fill(self.tr("Row %1: %2"), row + 1, problem)
        return _fill(self.tr("Row %1, column %2: %3"), row + 1, self.column_name(column), problem)

    def _grid_problem(self, e: GridError) -> str:
        if e.kind == "number":
            return _fill(self.tr("expected a number, got “%1”"), e.text)
        return _fill(self.tr("expected %1 columns, got %2"), e.expected, e.got)

    # ---------------------------------------------------------------- editing
    def _on_item_changed(self, _item) -> None:
        if not self._loading:
            self._shown = None
            self.commit()

    def commit(self, text: Optional[str] = None) -> bool:
        """Edit the motion with the grid as shown (``text``: the undo step's); True when made."""
        m = self.motion()
        if m is None:
            return False
        try:
            rows = parse_grid(self.texts(), self.document.scene.manipulator.n)
        except GridError as e:
            return self._show_error(self._located(e.row, e.column, self._grid_problem(e)), (e.row, e.column))
        return self._apply(m, rows, text)

    def _apply(self, m, rows, text: Optional[str] = None) -> bool:
        default = self.tr("Edit the via points") if m.type == "via-points" else self.tr("Edit the motion table")
        refused = self.document.apply_edit(grid_changes(m, rows), text or default, component=m)
        if not refused:
            self.load()  # the canonical texts (an edit that changed nothing sends no signal)
            return True
        located = [(cell_of_place(f.place), f) for f in refused]
        in_grid = [(cell, f) for cell, f in located if cell is not None] or [(None, f) for f in refused]
        cell, first = in_grid[0]
        if cell is None:
            return self._show_error(finding_text(first))
        return self._show_error(self._located(*cell, problem_text(first)), cell)

    def _current_row(self) -> int:
        row = self.table.currentRow()
        return row if 0 <= row < self.table.rowCount() else self.table.rowCount() - 1

    def add_row(self) -> bool:
        """Add a row after the current one (midway to the next; after the last, one step on)."""
        m = self.motion()
        if m is None:
            return False
        rows = motion_grid(m)
        n = self.document.scene.manipulator.n
        k = self._current_row()
        if not rows:
            new = [0.0] * (n + 1)
        elif k + 1 < len(rows):
            new = [(a + b) / 2 for a, b in zip(rows[k], rows[k + 1])]
        else:
            step = rows[-1][0] - rows[-2][0] if len(rows) > 1 else 1.0
            new = [rows[-1][0] + step, *rows[-1][1:]]
        rows.insert(k + 1, new)
        made = self._apply(m, rows, self.tr("Add a row to the motion"))
        if made:
            self.table.setCurrentCell(k + 1, 0)
        return made

    def remove_rows(self) -> bool:
        """Remove the rows with a selected cell (else the current row)."""
        m = self.motion()
        if m is None or not self.table.rowCount():
            return False
        chosen = {index.row() for index in self.table.selectedIndexes()} or {self._current_row()}
        rows = [row for i, row in enumerate(motion_grid(m)) if i not in chosen]
        return self._apply(m, rows, self.tr("Remove rows from the motion"))

    def paste(self, text: Optional[str] = None) -> bool:
        """Write a spreadsheet's cells (``text``, by default the clipboard's) into the grid from
        the current cell on, adding rows as needed; a first line of column names is left out."""
        if self.motion() is None:
            return False
        if text is None:
            text = QGuiApplication.clipboard().text()
        cells = split_cells(text)
        if cells and is_header(cells[0]):
            cells = cells[1:]
        if not cells:
            return self._show_error(self.tr("Nothing to paste: the clipboard holds no cells"))
        r0 = max(self.table.currentRow(), 0)
        c0 = max(self.table.currentColumn(), 0)
        width, columns = max(len(row) for row in cells), self.table.columnCount()
        if c0 + width > columns:
            return self._show_error(_fill(self.tr("The pasted rows have %1 columns; from column %2 on there are %3"),
                                          width, self.column_name(c0), columns - c0))
        texts = self.texts()
        texts += [[""] * columns for _ in range(r0 + len(cells) - len(texts))]
        for i, row in enumerate(cells):
            texts[r0 + i][c0 : c0 + len(row)] = row
        self._set_texts(texts)
        return self.commit(self.tr("Paste into the motion"))

    def import_csv(self, path: Optional[str] = None) -> bool:
        """Replace the rows by those of a CSV (or tab-separated) file, asked for when ``path`` is
        None."""
        if self.motion() is None:
            return False
        if path is None:
            path = dialogs.open_table(self)
            if not path:
                return False
        try:
            text = read_input(path).decode("utf-8-sig")
        except UnicodeDecodeError:
            return self._show_error(_fill(self.tr("%1 is not a text file (UTF-8)"), path))
        except SceneError as exc:  # not a regular file, too large, unreadable: says which
            return self._show_error(scene_error_text(exc))
        try:
            texts = table_from_text(text, self.document.scene.manipulator.n)
        except GridError as e:
            return self._show_error(_fill(self.tr("Line %1 of %2: %3"), e.row + 1, path, self._grid_problem(e)))
        if not texts:
            return self._show_error(_fill(self.tr("%1 has no rows"), path))
        self._set_texts(texts)
        return self.commit(self.tr("Import the motion from a file"))


__all__ = ["MotionTableEditor"]
