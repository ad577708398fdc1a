"""The variants of a running study as a table that grows: one row per variant, in variant order,
the columns and the text of ``variants.csv`` (:func:`raums_gui.studies.output.variant_header`).

Batches come back in any order (a pool, a cluster); :meth:`VariantsModel.add` keeps those that
arrive early and appends rows as soon as they continue the table, so the rows shown are always
variants 0 … k−1. A new round of the drive-mass re-selection (:meth:`VariantsModel.start`)
begins the table again.
"""
from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, QAbstractTableModel, QCoreApplication, QModelIndex, Qt

from ...studies.output import variant_header, variant_row

# the words among the columns of variants.csv (the others are the scene's places and figure names)
HEADERS = {"variant": QT_TRANSLATE_NOOP("VariantsModel", "variant"),
           "status": QT_TRANSLATE_NOOP("VariantsModel", "status")}


class VariantsModel(QAbstractTableModel):
    def __init__(self, parent=None):
        super().__init__(parent)
        self.header: list[str] = []
        self.n = 0
        self.variants: list = []  # the value tuples of every variant of the study
        self.results: list = []  # engine.VariantResult of rows 0 … len-1
        self._cells: list = []
        self._early: dict = {}  # variant index -> result, ahead of the table

    # ---------------------------------------------------------------- filling
    def start(self, paths, n: int, variants: list) -> None:
        """An empty table for the variants ``variants`` of ``paths`` on an arm of ``n`` joints."""
        self.beginResetModel()
        self.header = variant_header(paths, n)
        self.n, self.variants = n, list(variants)
        self.results, self._cells, self._early = [], [], {}
        self.endResetModel()

    def add(self, start: int, results: list) -> None:
        """The results of variants ``start`` … (a batch); rows are appended in variant order."""
        for i, r in enumerate(results):
            if start + i >= len(self.results):
                self._early[start + i] = r
        first = len(self.results)
        last = first
        while last in self._early:
            last += 1
        if last == first:
            return
        self.beginInsertRows(QModelIndex(), first, last - 1)
        for k in range(first, last):
            r = self._early.pop(k)
            self.results.append(r)
            self._cells.append(variant_row(k, self.variants[k], r, self.n))
        self.endInsertRows()

    # ---------------------------------------------------------------- reading
    def column_of(self, name: str) -> int:
        return self.header.index(name)

    # ---------------------------------------------------------------- the model
    def rowCount(self, parent=QModelIndex()) -> int:
        return 0 if parent.isValid() else len(self._cells)

    def columnCount(self, parent=QModelIndex()) -> int:
        return 0 if parent.isValid() else len(self.header)

    def data(self, index, role=Qt.ItemDataRole.DisplayRole):
        if not index.isValid():
            return None
        if role in (Qt.ItemDataRole.DisplayRole, Qt.ItemDataRole.ToolTipRole):
            return self._cells[index.row()][index.column()]
        if role == Qt.ItemDataRole.TextAlignmentRole and index.column() < len(self.header) - 1:
            return int(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
        return None

    def headerData(self, section, orientation, role=Qt.ItemDataRole.DisplayRole):
        if role == Qt.ItemDataRole.DisplayRole and orientation == Qt.Orientation.Horizontal and section < len(self.header):
            name = self.header[section]
            return QCoreApplication.translate("VariantsModel", HEADERS[name]) if name in HEADERS else name
        return None


__all__ = ["VariantsModel"]
