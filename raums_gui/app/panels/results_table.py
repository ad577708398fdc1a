"""The table view of a run's :class:`~raums_gui.problems.results.ResultTable`.

- :class:`ResultsTableModel`: a Qt model straight over the table's numpy array (no per-row
  Python objects; 100,000s of rows are fine). Its row count is the count the worker reported,
  so rows appear (``beginInsertRows``/``endInsertRows``) as a run streams them in.
- :class:`ResultsTableView` (objectName ``resultsTable``): the table, Ctrl+C copies the
  selection as tab-separated text.
"""
from __future__ import annotations

from typing import Optional

import numpy as np
from PySide6.QtCore import QAbstractTableModel, QModelIndex, Qt
from PySide6.QtGui import QAction, QFont, QFontMetrics, QGuiApplication, QKeySequence
from PySide6.QtWidgets import QAbstractItemView, QHeaderView, QMenu, QTableView

from ..i18n import number
from ..widgets.columns import column_header, label_text


HEADER_PADDING = 18  # px beside a header's text (the sort indicator's room and the margins)
_DISPLAY = Qt.ItemDataRole.DisplayRole.value
_ALIGN = Qt.ItemDataRole.TextAlignmentRole.value
_USER = Qt.ItemDataRole.UserRole.value
_LEFT = int((Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignVCenter).value)
_RIGHT = int((Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter).value)


class _LiveLabels:
    """The label columns of a table, read live: a run may add labels to a column as it goes
    (the contact pairs, for instance). ``get`` gives them as shown (in the installed language),
    ``raw`` as in the table."""

    def __init__(self, table):
        self._table = table
        self._cols = set() if table is None else {k for k, c in enumerate(table.columns) if c.kind == "label"}
        self._shown = {}  # column -> (the table's labels, their texts)

    def __contains__(self, c) -> bool:
        return c in self._cols

    def raw(self, c):
        if c not in self._cols:
            return None
        return self._table.columns[c].labels

    def get(self, c):
        labels = self.raw(c)
        if labels is None:
            return None
        seen = self._shown.get(c)
        if seen is None or seen[0] is not labels:
            seen = self._shown[c] = (labels, tuple(label_text(x) for x in labels))
        return seen[1]


def _label(labels, v: float) -> str:
    if v != v:
        return ""
    k = int(v)
    return labels[k] if 0 <= k < len(labels) else str(k)


class _UnitScales:
    """The scale a number column is shown against (:func:`raums_gui.app.i18n.number`: rounding
    noise beside it reads 0): the largest finite magnitude of every column with the same unit
    (all joint torques in N·m together), over the rows shown; kept up to date as rows stream in."""

    def __init__(self, table, label_cols):
        self._table = table
        self._rows = 0
        units = [] if table is None else [c.unit for c in table.columns]
        self._groups = {u: [c for c, cu in enumerate(units) if cu == u and c not in label_cols]
                        for u in dict.fromkeys(units)}
        self._unit_of = units
        self._max = {u: 0.0 for u in self._groups}

    def grow(self, rows: int) -> None:
        """Take rows up to ``rows`` into the scales (a shrink starts over)."""
        if self._table is None or rows == self._rows:
            return
        start = 0 if rows < self._rows else self._rows
        if start == 0:
            self._max = {u: 0.0 for u in self._groups}
        block = np.abs(self._table.data[start:rows])
        for u, cols in self._groups.items():
            if cols:
                part = block[:, cols]
                finite = part[np.isfinite(part)]
                if finite.size:
                    self._max[u] = max(self._max[u], float(finite.max()))
        self._rows = rows

    def of(self, c: int) -> float:
        return self._max.get(self._unit_of[c], 0.0)


def _fmt(v: float, digits: int, scale: float) -> str:
    if v != v:  # NaN: a sample not computed (yet)
        return ""
    return number(v, digits, scale)


class ResultsTableModel(QAbstractTableModel):
    """A read-only model over a :class:`ResultTable`: one row per sample, one column per table
    column. Headers carry units in the installed language ("τ₁ [N·m]", «τ₁ [Н·м]»); label columns
    (``motion1``…) show their text (the character of motion in words), numbers the locale's decimal
    point. Copies (:meth:`tsv`) keep the table's own names, labels and full-precision numbers."""

    def __init__(self, table=None, parent=None):
        super().__init__(parent)
        self._table = None
        self._rows = 0
        self._headers: list[str] = []  # as shown
        self._names: list[str] = []  # as in the table ("tau1 [N·m]")
        self._labels = _LiveLabels(None)
        self._scales = _UnitScales(None, self._labels)
        if table is not None:
            self.set_table(table)

    # ---------------------------------------------------------------- feeding
    @property
    def table(self):
        return self._table

    def set_table(self, table, rows: Optional[int] = None) -> None:
        """Show ``table`` (its first ``rows`` rows; default all it has). A table with the same
        columns as the one shown, while no rows show, is swapped in without a model reset
        (rows are inserted), which keeps the start of a run cheap for the view."""
        rows_new = 0 if table is None else int(table.n_rows if rows is None else rows)
        if (table is not None and self._table is not None and self._rows == 0
                and table.header(units=True) == self._names):
            self._table = table
            self._labels = _LiveLabels(table)
            self._scales = _UnitScales(table, self._labels)
            self.set_row_count(rows_new)
            return
        self.beginResetModel()
        self._table = table
        self._rows = 0 if table is None else int(table.n_rows if rows is None else rows)
        if table is not None:
            self._names = table.header(units=True)
            self._headers = [column_header(c) for c in table.columns]
            self._labels = _LiveLabels(table)
        else:
            self._names, self._headers, self._labels = [], [], _LiveLabels(None)
        self._scales = _UnitScales(table, self._labels)
        self._scales.grow(self._rows)
        self.endResetModel()

    def set_row_count(self, rows: int) -> None:
        """The worker reported ``rows`` complete rows: announce the new ones."""
        if self._table is None:
            return
        rows = int(min(rows, self._table.data.shape[0]))
        if rows > self._rows:
            self.beginInsertRows(QModelIndex(), self._rows, rows - 1)
            self._rows = rows
            self._scales.grow(rows)
            self.endInsertRows()
        elif rows < self._rows:
            self.beginRemoveRows(QModelIndex(), rows, self._rows - 1)
            self._rows = rows
            self._scales.grow(rows)
            self.endRemoveRows()

    def clear(self) -> None:
        self.set_table(None)

    # ---------------------------------------------------------------- Qt model
    def rowCount(self, parent=QModelIndex()):
        return 0 if parent.isValid() else self._rows

    def columnCount(self, parent=QModelIndex()):
        return 0 if parent.isValid() or self._table is None else len(self._headers)

    def flags(self, index):
        if not index.isValid():
            return Qt.ItemFlag.NoItemFlags
        return Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsSelectable | Qt.ItemFlag.ItemNeverHasChildren

    def data(self, index, role=Qt.ItemDataRole.DisplayRole):
        if not index.isValid() or self._table is None:
            return None
        r, c = index.row(), index.column()
        if r >= self._rows or c >= len(self._headers):
            return None
        if role == Qt.ItemDataRole.DisplayRole:
            v = float(self._table.data[r, c])
            labels = self._labels.get(c)
            if labels is not None:
                return _label(labels, v)
            return _fmt(v, 10 if c == 0 else 7, self._scales.of(c))
        if role == Qt.ItemDataRole.ToolTipRole:
            v = float(self._table.data[r, c])
            labels = self._labels.get(c)
            if labels is not None:
                return None
            return f"{self._headers[c]} = {v!r}"
        if role == Qt.ItemDataRole.TextAlignmentRole:
            return _LEFT if c in self._labels else _RIGHT
        if role == Qt.ItemDataRole.UserRole:  # the raw number (label code for label columns)
            return float(self._table.data[r, c])
        return None

    def multiData(self, index, span):
        """All roles a delegate asks for in one call (Qt 6 asks for seven roles a cell: one
        Python call instead of seven keeps repaints cheap while a worker thread computes)."""
        if not index.isValid() or self._table is None:
            return
        r, c = index.row(), index.column()
        if r >= self._rows or c >= len(self._headers):
            return
        for rd in span:
            role = rd.role()
            if role == _DISPLAY:
                v = float(self._table.data[r, c])
                labels = self._labels.get(c)
                if labels is not None:
                    rd.setData(_label(labels, v))
                else:
                    rd.setData(_fmt(v, 10 if c == 0 else 7, self._scales.of(c)))
            elif role == _ALIGN:
                rd.setData(_LEFT if c in self._labels else _RIGHT)
            elif role == _USER:
                rd.setData(float(self._table.data[r, c]))
            else:
                rd.clearData()

    def headerData(self, section, orientation, role=Qt.ItemDataRole.DisplayRole):
        if role != Qt.ItemDataRole.DisplayRole:
            return None
        if orientation == Qt.Orientation.Horizontal:
            if 0 <= section < len(self._headers):
                return self._headers[section]
            return None
        if 0 <= section < self._rows:
            return str(section + 1)
        return None

    # ---------------------------------------------------------------- helpers
    def cell_copy_text(self, r: int, c: int) -> str:
        """Full-precision text of a cell (as in the CSV export)."""
        v = float(self._table.data[r, c])
        labels = self._labels.raw(c)
        if labels is not None:
            return _label(labels, v)
        return "" if v != v else repr(v)

    def tsv(self, top: int, bottom: int, left: int, right: int, headers=False, mask=None) -> str:
        """Tab-separated text of rows top..bottom and columns left..right (inclusive).
        ``mask`` (bool, shape of the block) blanks unselected cells."""
        lines = []
        if headers:
            lines.append("\t".join(self._names[left : right + 1]))
        data = self._table.data
        label_cols = self._labels
        for r in range(top, bottom + 1):
            row = data[r, left : right + 1].tolist()
            cells = []
            for k, v in enumerate(row):
                c = left + k
                if mask is not None and not mask[r - top, k]:
                    cells.append("")
                elif v != v:
                    cells.append("")
                elif c in label_cols:
                    cells.append(_label(label_cols.raw(c), v))
                else:
                    cells.append(repr(v))
            lines.append("\t".join(cells))
        return "\n".join(lines) + "\n"


class _RowHeader(QHeaderView):
    """The vertical header (sample numbers). Its size hint is worked out from the row count
    alone: Qt's own asks the model for the labels of ~200 rows each time rows arrive."""

    def __init__(self, parent=None):
        super().__init__(Qt.Orientation.Vertical, parent)
        self.setSectionResizeMode(QHeaderView.ResizeMode.Fixed)
        self.setDefaultAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
        self._hint_key = None
        self._hint = None

    def sizeHint(self):
        from PySide6.QtCore import QSize

        count = self.count()
        key = (len(str(count)), self.defaultSectionSize())
        if key != self._hint_key:
            fm = self.fontMetrics()
            self._hint = QSize(fm.horizontalAdvance("9" * key[0]) + 14, key[1])
            self._hint_key = key
        return self._hint


class ResultsTableView(QTableView):
    """The results table (objectName ``resultsTable``); Ctrl+C copies the selection as TSV."""

    def __init__(self, parent=None, model: Optional[ResultsTableModel] = None):
        super().__init__(parent)
        self.setObjectName("resultsTable")
        self.setModel(model if model is not None else ResultsTableModel(parent=self))
        self.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectItems)
        self.setSelectionMode(QAbstractItemView.SelectionMode.ExtendedSelection)
        self.setAlternatingRowColors(True)
        self.setWordWrap(False)
        self.setVerticalHeader(_RowHeader(self))
        vh = self.verticalHeader()
        vh.setDefaultSectionSize(max(18, self.fontMetrics().height() + 4))
        hh = self.horizontalHeader()
        hh.setSectionResizeMode(QHeaderView.ResizeMode.Interactive)
        hh.setDefaultSectionSize(108)
        self._copy_action = QAction(self.tr("Copy"), self)
        self._copy_action.setShortcut(QKeySequence.StandardKey.Copy)
        self._copy_action.setShortcutContext(Qt.ShortcutContext.WidgetWithChildrenShortcut)
        self._copy_action.triggered.connect(lambda: self.copy_selection())
        self.addAction(self._copy_action)
        self._copy_headers_action = QAction(self.tr("Copy with headers"), self)
        self._copy_headers_action.triggered.connect(lambda: self.copy_selection(with_headers=True))
        self.setContextMenuPolicy(Qt.ContextMenuPolicy.CustomContextMenu)
        self.customContextMenuRequested.connect(self._context_menu)

    def setModel(self, model) -> None:
        super().setModel(model)
        if model is not None:
            model.modelReset.connect(self._fit_headers)
            self._fit_headers()

    def _fit_headers(self) -> None:
        """Every column at least as wide as its header («кинетическая энергия [Дж]»), from the
        header texts alone (no cell is measured)."""
        model, hh = self.model(), self.horizontalHeader()
        font = QFont(hh.font())
        font.setBold(True)  # the widest a style draws a header in
        fm = QFontMetrics(font)
        for c in range(model.columnCount()):
            text = model.headerData(c, Qt.Orientation.Horizontal) or ""
            hh.resizeSection(c, max(hh.defaultSectionSize(), fm.horizontalAdvance(text) + HEADER_PADDING))

    def results_model(self) -> ResultsTableModel:
        return self.model()

    def keyPressEvent(self, event):
        if event.matches(QKeySequence.StandardKey.Copy):
            self.copy_selection()
            event.accept()
            return
        super().keyPressEvent(event)

    def _context_menu(self, pos):
        menu = QMenu(self)
        menu.addAction(self._copy_action)
        menu.addAction(self._copy_headers_action)
        menu.exec(self.viewport().mapToGlobal(pos))

    def selection_tsv(self, with_headers=False) -> str:
        """The selected cells as TSV (the bounding box of the selection; unselected cells blank)."""
        model = self.model()
        sm = self.selectionModel()
        if sm is None or not isinstance(model, ResultsTableModel) or model.table is None:
            return ""
        ranges = [(r.top(), r.bottom(), r.left(), r.right()) for r in sm.selection() if r.isValid()]
        if not ranges:
            idx = self.currentIndex()
            if not idx.isValid():
                return ""
            ranges = [(idx.row(), idx.row(), idx.column(), idx.column())]
        top = min(r[0] for r in ranges)
        bottom = min(max(r[1] for r in ranges), model.rowCount() - 1)
        left = min(r[2] for r in ranges)
        right = max(r[3] for r in ranges)
        if bottom < top:
            return ""
        mask = None
        if len(ranges) > 1:
            mask = np.zeros((bottom - top + 1, right - left + 1), dtype=bool)
            for t, b, l, r in ranges:
                mask[t - top : b - top + 1, l - left : r - left + 1] = True
        return model.tsv(top, bottom, left, right, headers=with_headers, mask=mask)

    def copy_selection(self, with_headers=False) -> str:
        text = self.selection_tsv(with_headers)
        if text:
            QGuiApplication.clipboard().setText(text)
        return text

    def select_row(self, row: int) -> None:
        """Select sample ``row`` and scroll to it (playback)."""
        model = self.model()
        if model is None or not (0 <= row < model.rowCount()):
            return
        self.selectRow(row)
        self.scrollTo(model.index(row, 0), QAbstractItemView.ScrollHint.EnsureVisible)


__all__ = ["ResultsTableModel", "ResultsTableView"]
