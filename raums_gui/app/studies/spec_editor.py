"""The study spec as the Study dock edits it: the varied paths (path, kind, numbers), the mode
(grid / random), the samples and seed, the problem and the method.

:meth:`SpecEditor.spec_document` gives the ``raums-study`` document (:mod:`raums_gui.studies.spec`),
:meth:`SpecEditor.set_document` shows one; numbers are typed as in every field (``pi/2``,
``30deg``, ``0,5``; separated by ``,`` / ``;`` / spaces). A bad entry is named inline
(:meth:`SpecEditor.show_error`, with the entry's row marked), the way ``raums study`` names it.
"""
from __future__ import annotations

import re
from typing import Optional

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt, Signal
from PySide6.QtGui import QBrush, QColor
from PySide6.QtWidgets import (
    QAbstractItemView, QComboBox, QFormLayout, QHBoxLayout, QHeaderView, QLabel, QPushButton, QSpinBox,
    QTableWidget, QTableWidgetItem, QVBoxLayout, QWidget,
)

from ...model.expressions import format_number, parse_vector
from ...studies.spec import FORMAT, KINDS, METHODS, PROBLEMS, SpecError

# the kinds of a varied entry as the kind selector shows them (the spec keeps the keys)
KIND_NAMES = {"values": QT_TRANSLATE_NOOP("SpecEditor", "values"), "range": QT_TRANSLATE_NOOP("SpecEditor", "range"),
              "uniform": QT_TRANSLATE_NOOP("SpecEditor", "uniform"), "normal": QT_TRANSLATE_NOOP("SpecEditor", "normal")}

SPREAD = 0.2  # a new entry varies its value by ±20 % (±1 around 0)
GRID_COUNT = 5  # values of a new grid range
MAX_SAMPLES = 10_000_000
_ENTRY = re.compile(r"vary\[(\d+)\]")
_BAD = QColor("#ffcdd2")


def entry_around(value: float, mode: str) -> tuple[str, list]:
    """The kind and numbers of a new entry for a number now at ``value``."""
    half = abs(value) * SPREAD if value else 1.0
    low, high = value - half, value + half
    return ("range", [low, high, GRID_COUNT]) if mode == "grid" else ("uniform", [low, high])


def _switched(kind: str, numbers: list, mode: str) -> tuple[str, list]:
    """An entry carried over to ``mode`` (a grid range becomes a uniform draw and back)."""
    if kind in KINDS[mode] or len(numbers) < 2:
        return kind, numbers
    if kind == "range":
        return "uniform", numbers[:2]
    a, b = numbers[:2]
    return "range", ([a, b, GRID_COUNT] if kind == "uniform" else [a - b, a + b, GRID_COUNT])


class SpecEditor(QWidget):
    """The spec's fields (see the module docstring); ``edited`` whenever any of them changes."""

    edited = Signal()

    def __init__(self, parent=None):
        super().__init__(parent)
        self.setObjectName("studySpecEditor")
        self.table = QTableWidget(0, 3)
        self.table.setObjectName("studyEntries")
        self.table.setHorizontalHeaderLabels([self.tr("Path"), self.tr("Kind"), self.tr("Numbers")])
        self.table.horizontalHeader().setSectionResizeMode(0, QHeaderView.ResizeMode.Stretch)
        self.table.horizontalHeader().setSectionResizeMode(2, QHeaderView.ResizeMode.Stretch)
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.table.verticalHeader().setVisible(False)
        self.table.setToolTip(self.tr("Right-click a number in Properties or Dynamics → Vary in Study… adds it.\n"
                                      "values: a, b, c …  range: start, stop, count  uniform: low, high  "
                                      "normal: mean, std"))
        self.table.itemChanged.connect(lambda _item: self.edited.emit())
        self.remove_button = QPushButton(self.tr("Remove"))
        self.remove_button.setObjectName("studyRemoveEntry")
        self.remove_button.clicked.connect(self.remove_selected)

        self.mode = QComboBox()
        self.mode.setObjectName("studyMode")
        self.mode.addItem(self.tr("Grid (every combination)"), "grid")
        self.mode.addItem(self.tr("Random (drawn samples)"), "random")
        self.mode.currentIndexChanged.connect(self._on_mode)
        self.samples = QSpinBox()
        self.samples.setObjectName("studySamples")
        self.samples.setRange(1, MAX_SAMPLES)
        self.samples.setValue(100)
        self.seed = QSpinBox()
        self.seed.setObjectName("studySeed")
        self.seed.setRange(0, 2**31 - 1)
        self.problem = QComboBox()
        self.problem.setObjectName("studyProblem")
        self.problem.addItem(self.tr("Inverse dynamics (torques of the motion)"), PROBLEMS[0])
        self.problem.addItem(self.tr("Forward dynamics (the simulation)"), PROBLEMS[1])
        self.method = QComboBox()
        self.method.setObjectName("studyMethod")
        self.method.addItem(self.tr("Newton–Euler"), METHODS[0])
        self.method.addItem(self.tr("Lagrange–Euler"), METHODS[1])
        for w in (self.samples, self.seed):
            w.valueChanged.connect(lambda _v: self.edited.emit())
        for w in (self.problem, self.method):
            w.currentIndexChanged.connect(lambda _i: self.edited.emit())

        self.error = QLabel()
        self.error.setObjectName("studySpecError")
        self.error.setWordWrap(True)
        self.error.setStyleSheet("color: #c62828;")
        self.error.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.error.hide()

        form = QFormLayout()
        form.addRow(self.tr("Mode"), self.mode)
        self.samples_label = QLabel(self.tr("Samples"))
        form.addRow(self.samples_label, self.samples)
        form.addRow(self.tr("Seed"), self.seed)
        form.addRow(self.tr("Problem"), self.problem)
        form.addRow(self.tr("Method"), self.method)
        head = QHBoxLayout()
        head.addWidget(QLabel(self.tr("Varied numbers")), 1)
        head.addWidget(self.remove_button)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addLayout(head)
        layout.addWidget(self.table, 1)
        layout.addWidget(self.error)
        layout.addLayout(form)
        self._on_mode()

    # ---------------------------------------------------------------- entries
    @property
    def current_mode(self) -> str:
        return self.mode.currentData()

    def paths(self) -> list[str]:
        return [self._text(r, 0) for r in range(self.table.rowCount())]

    def add_entry(self, path: str, value: float) -> int:
        """Vary ``path`` (a number now at ``value``) around its value; a path already listed is
        selected instead. The entry's row."""
        if path in self.paths():
            row = self.paths().index(path)
        else:
            kind, numbers = entry_around(value, self.current_mode)
            row = self._append(path, kind, numbers)
        self.table.selectRow(row)
        return row

    def _append(self, path: str, kind: str, numbers: list) -> int:
        row = self.table.rowCount()
        self.table.blockSignals(True)
        self.table.insertRow(row)
        self.table.setItem(row, 0, QTableWidgetItem(path))
        self.table.setItem(row, 2, QTableWidgetItem(", ".join(format_number(v) for v in numbers)))
        self.table.blockSignals(False)
        combo = QComboBox()
        self._fill_kinds(combo, kind)
        combo.currentIndexChanged.connect(lambda _i: self.edited.emit())
        self.table.setCellWidget(row, 1, combo)
        self.edited.emit()
        return row

    def _fill_kinds(self, combo: QComboBox, kind: str) -> None:
        combo.blockSignals(True)
        combo.clear()
        for k in KINDS[self.current_mode]:
            combo.addItem(QCoreApplication.translate("SpecEditor", KIND_NAMES[k]) if k in KIND_NAMES else k, k)
        if combo.findData(kind) < 0:
            combo.addItem(kind, kind)  # left as it is: the spec names it as not allowed in this mode
        combo.setCurrentIndex(combo.findData(kind))
        combo.blockSignals(False)

    def remove_selected(self) -> None:
        for row in sorted({i.row() for i in self.table.selectedIndexes()}, reverse=True):
            self.table.removeRow(row)
        self.edited.emit()

    def clear(self) -> None:
        self.table.setRowCount(0)

    def kind(self, row: int) -> str:
        return self.table.cellWidget(row, 1).currentData()

    def set_numbers(self, row: int, text: str) -> None:
        self.table.item(row, 2).setText(text)

    def _text(self, row: int, col: int) -> str:
        item = self.table.item(row, col)
        return item.text().strip() if item is not None else ""

    def _on_mode(self, *_) -> None:
        mode = self.current_mode
        random = mode == "random"
        self.samples.setVisible(random)
        self.samples_label.setVisible(random)
        self.table.blockSignals(True)
        for row in range(self.table.rowCount()):
            try:
                numbers = parse_vector(self._text(row, 2)) or []
            except ValueError:
                numbers = []
            kind, numbers = _switched(self.kind(row), numbers, mode)
            if numbers:
                self.table.item(row, 2).setText(", ".join(format_number(v) for v in numbers))
            self._fill_kinds(self.table.cellWidget(row, 1), kind)
        self.table.blockSignals(False)
        self.edited.emit()

    # ---------------------------------------------------------------- the document
    def spec_document(self) -> dict:
        """The ``raums-study`` document of the fields (SpecError for numbers that do not read)."""
        vary = []
        for row in range(self.table.rowCount()):
            path, kind = self._text(row, 0), self.kind(row)
            try:
                numbers = parse_vector(self._text(row, 2)) or []
            except ValueError as e:
                raise SpecError(None, f"vary[{row}] ({path}).{kind}", str(e)) from None
            vary.append({"path": path, kind: numbers})
        doc = {"format": FORMAT, "version": 1, "problem": self.problem.currentData(),
               "method": self.method.currentData(), "mode": self.current_mode}
        if self.current_mode == "random":
            doc["samples"] = self.samples.value()
        doc["seed"] = self.seed.value()
        doc["vary"] = vary
        return doc

    def set_document(self, doc: dict) -> None:
        """Show the (valid) spec document ``doc``."""
        self.clear()
        for w, key in ((self.mode, "mode"), (self.problem, "problem"), (self.method, "method")):
            w.blockSignals(True)
            w.setCurrentIndex(max(0, w.findData(doc.get(key, "newton-euler" if key == "method" else None))))
            w.blockSignals(False)
        self.samples.setValue(int(doc.get("samples", self.samples.value())))
        self.seed.setValue(int(doc.get("seed", 0)))
        for entry in doc.get("vary", []):
            kind = next(k for k in ("values", "range", "uniform", "normal") if k in entry)
            self._append(entry["path"], kind, entry[kind])
        self._on_mode()

    # ---------------------------------------------------------------- errors
    def show_error(self, message: Optional[str]) -> None:
        """``message`` under the entries (None: no error); the entry it names is marked."""
        self.error.setText(message or "")
        self.error.setVisible(bool(message))
        bad = _ENTRY.search(message or "")
        self.table.blockSignals(True)
        for row in range(self.table.rowCount()):
            for col in (0, 2):
                item = self.table.item(row, col)
                if item is not None:
                    item.setBackground(QBrush(_BAD) if bad and int(bad.group(1)) == row else QBrush())
        self.table.blockSignals(False)


__all__ = ["SpecEditor", "entry_around"]
