"""The runs of the session and their comparison.

- :class:`RunRecord`: one finished (or cancelled, or failed with partial results) run — its
  :class:`ResultTable`, the snapshot of the scene it was computed on, problem, method, time.
- :class:`RunHistory`: the last :data:`MAX_RUNS` records, newest last (signal ``changed``).
- :class:`RunHistoryView` (objectName ``runHistoryView``): the list of runs (``runHistory``),
  two of them chosen as A and B (``runA``, ``runB``), a column (``runColumn``, e.g. tau2) overlaid
  on a graph (``runOverlay``) with the difference B − A under it (``runDeltaPlot``), and the
  difference table of all shared columns (``runDiffTable``, :func:`raums_gui.analysis.compare_runs`,
  computed in a worker thread); "Export…" (``runExport``) writes both plots as PNG or SVG.
"""
from __future__ import annotations

import datetime as _dt
from dataclasses import dataclass, field
from typing import Optional

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QObject, Qt, Signal
from PySide6.QtWidgets import QAbstractItemView, QComboBox, QHeaderView, QLabel, QTreeWidget, QTreeWidgetItem, QWidget

from ...dynamics import METHOD_LABELS
from .base import (
    MUTED, VIEW_SIZE_HINT, Page, caption, cell, color, export_button, header_label, hbox, make_plot, make_table, num,
    pct, sample_indices, splitter, vbox,
)
from ..threads import Job
from ..widgets.units import unit_text

MAX_RUNS = 20
PROBLEM_SHORT = {"inverse-dynamics": QT_TRANSLATE_NOOP("RunRecord", "inverse dynamics"),
                 "forward-dynamics": QT_TRANSLATE_NOOP("RunRecord", "forward dynamics")}
PROBLEM_TINY = {"inverse-dynamics": QT_TRANSLATE_NOOP("RunRecord", "inverse"),
                "forward-dynamics": QT_TRANSLATE_NOOP("RunRecord", "forward")}
STATUSES = {"complete": QT_TRANSLATE_NOOP("RunRecord", "complete"),
            "cancelled": QT_TRANSLATE_NOOP("RunRecord", "cancelled"),
            "failed": QT_TRANSLATE_NOOP("RunRecord", "failed")}


def _shown(names: dict, key: str) -> str:
    """``names[key]`` in the installed language (``key`` itself when it has none)."""
    return QCoreApplication.translate("RunRecord", names[key]) if key in names else key


def _abbreviation(method: str) -> str:
    """"LE", "NE" (an unknown method: its name)."""
    return METHOD_LABELS[method][1] if method in METHOD_LABELS else method


@dataclass
class RunRecord:
    number: int
    table: object  # ResultTable
    scene: object  # Scene snapshot the run used (None when unknown)
    problem: str
    method: str
    finished: _dt.datetime = field(default_factory=_dt.datetime.now)
    seconds: Optional[float] = None
    status: str = "complete"

    @property
    def rows(self) -> int:
        return int(self.table.n_rows) if self.table is not None else 0

    @property
    def n(self) -> int:
        names = set(self.table.column_names)
        k = 0
        while f"q{k + 1}" in names:
            k += 1
        return k

    @property
    def scene_name(self) -> str:
        return getattr(self.scene, "name", "") or getattr(self.table, "scene_name", "") or ""

    @property
    def integrator(self) -> str:
        sim = getattr(self.scene, "simulation", None)
        return sim.integrator if sim is not None and self.problem == "forward-dynamics" else ""

    @property
    def dt(self) -> float:
        sim = getattr(self.scene, "simulation", None)
        return float(sim.dt) if sim is not None and self.problem == "forward-dynamics" else float("nan")

    def short(self) -> str:
        """"#3 inverse dynamics · LE" """
        return f"#{self.number} {_shown(PROBLEM_SHORT, self.problem)} · {_abbreviation(self.method)}"

    def describe(self) -> str:
        """One line for a view's header."""
        parts = ["<b>" + QCoreApplication.translate("RunRecord", "Run #%1").replace("%1", str(self.number)) + "</b>",
                 _shown(PROBLEM_SHORT, self.problem), _abbreviation(self.method)]
        if self.integrator:
            parts.append(f"{self.integrator}, dt = {self.dt:g} {unit_text('s')}")
        parts.append(QCoreApplication.translate("RunRecord", "%n sample(s)", None, self.rows))
        if self.status and self.status != "complete":
            parts.append(f"<span style='color:#a31d1d'>{_shown(STATUSES, self.status)}</span>")
        if self.scene_name:
            parts.append(f"<span style='color:{MUTED}'>{self.scene_name}</span>")
        return " · ".join(parts)


class RunHistory(QObject):
    """The session's runs, newest last (at most :data:`MAX_RUNS`: the oldest go first)."""

    changed = Signal()

    def __init__(self, parent=None, max_runs: int = MAX_RUNS):
        super().__init__(parent)
        self.max_runs = max_runs
        self.records: list[RunRecord] = []
        self._next = 1

    def add(self, table, scene, seconds=None) -> RunRecord:
        rec = RunRecord(self._next, table, scene, getattr(table, "problem", ""), getattr(table, "method", ""),
                        seconds=seconds, status=getattr(table, "status", "") or "complete")
        self._next += 1
        self.records.append(rec)
        del self.records[:-self.max_runs]
        self.changed.emit()
        return rec

    @property
    def next_number(self) -> int:
        """The number the next run will get."""
        return self._next

    def latest(self, problem: Optional[str] = None, since: int = 0) -> Optional[RunRecord]:
        """The newest run with rows (of ``problem``; numbered ``since`` or later), or None."""
        for r in reversed(self.records):
            if r.rows > 0 and r.number >= since and (problem is None or r.problem == problem):
                return r
        return None

    def get(self, number: int) -> Optional[RunRecord]:
        return next((r for r in self.records if r.number == number), None)

    def __len__(self) -> int:
        return len(self.records)


def _rel(v: float) -> str:
    return pct(v) if v >= 0.01 else f"{num(100 * v, 2)} %"


def _compare(a: RunRecord, b: RunRecord):
    from ...analysis import compare_runs

    return compare_runs(a.table, b.table)


class RunHistoryView(QWidget):
    """The run list and the comparison of two runs (see the module docstring)."""

    def __init__(self, history: RunHistory, parent=None):
        super().__init__(parent)
        self.setObjectName("runHistoryView")
        self.history = history
        self.difference = None  # the last RunDifference shown
        self._pair = None
        self.runner = Job("compare-runs", self)
        self.runner.finished.connect(self._on_difference)
        self.runner.failed.connect(self._on_failed)

        # the list
        left = QWidget()
        ll = vbox(left, margins=(0, 0, 0, 0), spacing=4)
        ll.addWidget(caption(self.tr("Runs of this session — pick two to compare (Ctrl+click)")))
        self.list = QTreeWidget()
        self.list.setObjectName("runHistory")
        self.list.setHeaderLabels(["#", self.tr("Problem"), self.tr("Method"), self.tr("Finished"), self.tr("Rows"),
                                   self.tr("Status"), self.tr("Scene")])
        self.list.setRootIsDecorated(False)
        self.list.setAlternatingRowColors(True)
        self.list.setSelectionMode(QAbstractItemView.SelectionMode.ExtendedSelection)
        self.list.setUniformRowHeights(True)
        self.list.setMinimumWidth(150)
        hh = self.list.header()
        hh.setStretchLastSection(True)
        hh.setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.list.itemSelectionChanged.connect(self._on_list_selection)
        ll.addWidget(self.list, 1)

        # the comparison
        right = QWidget()
        rl = vbox(right, margins=(0, 0, 0, 0), spacing=4)
        self.runA = QComboBox()
        self.runA.setObjectName("runA")
        self.runB = QComboBox()
        self.runB.setObjectName("runB")
        self.column = QComboBox()
        self.column.setObjectName("runColumn")
        self.column.setMinimumContentsLength(6)
        self.column.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        for combo in (self.runA, self.runB):
            combo.setMinimumContentsLength(10)
            combo.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToContents)
            combo.currentIndexChanged.connect(self._on_pair_changed)
        self.column.currentIndexChanged.connect(self._draw_column)
        self.export_button = export_button("runExport", lambda: [self.overlay, self.delta_plot], "run_comparison",
                                           self.tr("Write the overlay and the difference plots as a PNG image or an SVG "
                                                   "drawing"))
        rl.addLayout(hbox(QLabel("A"), self.runA, QLabel("B"), self.runB, 8, QLabel(self.tr("Column")), self.column,
                          None, self.export_button))
        self.body = Page(self.tr("Run a problem twice (F5) to compare two runs: the graphs overlay them and the table "
                                 "lists the largest differences of every column."))
        bl = vbox(self.body.content, margins=(0, 0, 0, 0), spacing=4)
        self.status = header_label("runCompareStatus")
        self.status.setWordWrap(True)
        bl.addWidget(self.status)
        self.overlay = make_plot("runOverlay", self.tr("value"))
        self.delta_plot = make_plot("runDeltaPlot", "Δ = B − A")
        self.delta_plot.setXLink(self.overlay)
        self.table = make_table("runDiffTable", [self.tr("Column"), self.tr("Unit"), "max |Δ|", self.tr("RMS Δ"),
                                                 f"t max [{unit_text('s')}]", "max |A|", self.tr("relative")])
        self.table.setSortingEnabled(False)
        self.table.itemSelectionChanged.connect(self._on_table_pick)
        plots = splitter(self.overlay, self.delta_plot, vertical=True, sizes=(3, 2))
        bl.addWidget(splitter(plots, self.table, stretch=(3, 2), sizes=(480, 560)), 1)
        rl.addWidget(self.body, 1)
        vbox(self, margins=(4, 4, 4, 4)).addWidget(splitter(left, right, stretch=(2, 5), sizes=(360, 1000)), 1)
        self._filling = False
        self._user_pair = False  # the user chose A and B (else they follow the two newest runs)
        for combo in (self.runA, self.runB):
            combo.activated.connect(self._on_user_pick)
        history.changed.connect(self.refresh)
        self.refresh()

    def sizeHint(self):
        return VIEW_SIZE_HINT

    # ---------------------------------------------------------------- list
    def refresh(self) -> None:
        """Show the history; A and B become the two newest runs unless chosen."""
        recs = self.history.records
        self._filling = True
        try:
            self.list.clear()
            for r in reversed(recs):
                it = QTreeWidgetItem([str(r.number), _shown(PROBLEM_TINY, r.problem),
                                      _abbreviation(r.method), r.finished.strftime("%H:%M:%S"),
                                      str(r.rows), _shown(STATUSES, r.status), r.scene_name])
                it.setData(0, Qt.ItemDataRole.UserRole, r.number)
                it.setToolTip(1, f"{r.scene_name}\n{r.integrator + ', dt = ' + format(r.dt, 'g') + ' s' if r.integrator else ''}")
                for c in (0, 4):
                    it.setTextAlignment(c, Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
                self.list.addTopLevelItem(it)
            old = (self.runA.currentData(), self.runB.currentData())
            for combo in (self.runA, self.runB):
                combo.clear()
                for r in reversed(recs):
                    combo.addItem(f"#{r.number} {_shown(PROBLEM_TINY, r.problem)} · {_abbreviation(r.method)} · "
                                  + self.tr("%n row(s)", "", r.rows), r.number)
                    combo.setItemData(combo.count() - 1, f"{r.short()}, {r.finished.strftime('%H:%M:%S')}, {r.scene_name}",
                                      Qt.ItemDataRole.ToolTipRole)
            newest = [r.number for r in reversed(recs) if r.rows > 0]
            keep = self._user_pair and all(x is not None and self.history.get(x) for x in old)
            a, b = old if keep else ((newest[1] if len(newest) > 1 else (newest[0] if newest else None)),
                                     (newest[0] if newest else None))
            self._select(self.runA, a)
            self._select(self.runB, b)
        finally:
            self._filling = False
        self._on_pair_changed()

    @staticmethod
    def _select(combo, number):
        i = combo.findData(number)
        if i >= 0:
            combo.setCurrentIndex(i)

    def _on_user_pick(self, *_):
        self._user_pair = True

    def set_pair(self, a: int, b: int, column: Optional[str] = None) -> None:
        """Compare run ``a`` (A) with run ``b`` (B), by their numbers."""
        self._user_pair = True
        self._filling = True
        self._select(self.runA, a)
        self._select(self.runB, b)
        self._filling = False
        self._on_pair_changed()
        if column is not None:
            self.set_column(column)

    def set_column(self, name: str) -> None:
        i = self.column.findData(name)
        if i >= 0:
            self.column.setCurrentIndex(i)

    def _on_list_selection(self):
        if self._filling:
            return
        nums = [it.data(0, Qt.ItemDataRole.UserRole) for it in self.list.selectedItems()]
        if len(nums) >= 2:
            nums = sorted(nums)[:2]
            self.set_pair(nums[0], nums[1], self.column.currentData())

    # ---------------------------------------------------------------- comparing
    def pair(self):
        a = self.history.get(self.runA.currentData()) if self.runA.currentData() is not None else None
        b = self.history.get(self.runB.currentData()) if self.runB.currentData() is not None else None
        return a, b

    def _on_pair_changed(self, *_):
        if self._filling:
            return
        a, b = self.pair()
        if a is None or b is None or a.rows == 0 or b.rows == 0:
            self.difference = None
            self._pair = None
            self.body.show_placeholder()
            return
        if a is b:
            self.difference = None
            self._pair = (a, b)
            self._fill_columns(a, b)
            self.body.show_placeholder(self.tr("A and B are the same run: choose another one to compare."))
            return
        if self._pair == (a, b) and self.difference is not None:
            return
        self._pair = (a, b)
        self.difference = None
        self._fill_columns(a, b)
        self.status.setText(self.tr("Comparing %1 (A) with %2 (B)…").replace("%1", a.short()).replace("%2", b.short()))
        self.body.show_content()
        self.table.setRowCount(0)
        self._draw_column()
        self.runner.submit(_compare, a, b)

    def _fill_columns(self, a, b):
        old = self.column.currentData()
        shared = [c.name for c in a.table.columns if c.name != "t" and c.kind != "label"
                  and c.name in set(b.table.column_names)]
        self.column.blockSignals(True)
        self.column.clear()
        for name in shared:
            self.column.addItem(name, name)
        default = old if old in shared else next((c for c in ("tau2", "tau1", "q1") if c in shared), shared[0] if shared else None)
        if default is not None:
            self.column.setCurrentIndex(self.column.findData(default))
        self.column.blockSignals(False)

    def _on_difference(self, diff):
        a, b = self._pair if self._pair else (None, None)
        self.difference = diff
        grid = self.tr("interpolated onto a common grid") if diff.interpolated else self.tr("same time grid")
        self.status.setText(self.tr("<b>B − A</b>: %1 minus %2 — %n sample(s), %3.", "", len(diff.t))
                            .replace("%1", b.short() if b else "").replace("%2", a.short() if a else "")
                            .replace("%3", grid) + self._notes(diff, a, b))
        cols = [c for c in diff.columns if np.isnan(c.mismatch)]
        # largest relative difference first; a column that is (nearly) zero in A is measured against
        # the largest of its unit, so rounding noise (1e-17 against 1e-17) does not come first
        scale: dict = {}
        for c in cols:
            if np.isfinite(c.max_abs_a):
                scale[c.unit] = max(scale.get(c.unit, 0.0), c.max_abs_a)

        def rel(c):
            if not np.isfinite(c.max_abs):
                return -1.0
            return c.max_abs / max(c.max_abs_a, 1e-9 * scale.get(c.unit, 0.0), 1e-300)

        cols.sort(key=lambda c: -rel(c))
        self.table.setRowCount(len(cols))
        for k, c in enumerate(cols):
            self.table.setItem(k, 0, cell(c.name, align_left=True, value=c.name))
            self.table.setItem(k, 1, cell(unit_text(c.unit), align_left=True))
            self.table.setItem(k, 2, cell(num(c.max_abs), value=c.max_abs))
            self.table.setItem(k, 3, cell(num(c.rms), value=c.rms))
            self.table.setItem(k, 4, cell(num(c.t_max), value=c.t_max))
            self.table.setItem(k, 5, cell(num(c.max_abs_a), value=c.max_abs_a))
            noisy = c.max_abs_a <= 1e-9 * scale.get(c.unit, 0.0)
            self.table.setItem(k, 6, cell("—" if noisy or not np.isfinite(c.relative) else _rel(c.relative),
                                          "max |Δ| / max |A|", value=c.relative))
        self._draw_column()

    def _notes(self, diff, a, b) -> str:
        """What the comparison had to do (the core's notes, in the installed language)."""
        notes = []
        if diff.interpolated:
            t = diff.t
            notes.append(self.tr("time grids differ (%1 and %2 samples): compared on %3 samples in %4–%5 s by linear "
                                 "interpolation").replace("%1", str(a.rows if a else 0)).replace("%2", str(b.rows if b else 0))
                         .replace("%3", str(len(t))).replace("%4", f"{t[0]:g}").replace("%5", f"{t[-1]:g}")
                         if len(t) else self.tr("no common samples"))
        if diff.only_a or diff.only_b:
            notes.append(self.tr("columns only in a: %1; only in b: %2").replace("%1", ", ".join(diff.only_a) or "—")
                         .replace("%2", ", ".join(diff.only_b) or "—"))
        return f" <span style='color:{MUTED}'>{' '.join(notes)}</span>" if notes else ""

    def _on_failed(self, message):
        self.difference = None
        self.status.setText("<span style='color:#a31d1d'>" + self.tr("Cannot compare: %1").replace(
            "%1", message.splitlines()[0]) + "</span>")
        self.table.setRowCount(0)

    def _on_table_pick(self):
        items = self.table.selectedItems()
        if items:
            name = self.table.item(items[0].row(), 0).data(Qt.ItemDataRole.UserRole)
            if name:
                self.set_column(name)

    # ---------------------------------------------------------------- drawing
    def _draw_column(self, *_):
        self.overlay.clear()
        self.delta_plot.clear()
        if self._pair is None:
            return
        a, b = self._pair
        name = self.column.currentData()
        if name is None:
            return
        for k, (label, r) in enumerate((("A", a), ("B", b))):
            if name not in r.table.column_names:
                continue
            t, y = r.table.column("t"), r.table.column(name)
            idx = sample_indices(len(t))
            pen = pg.mkPen(color(0 if k == 0 else 3), width=1.6, style=Qt.PenStyle.SolidLine if k == 0 else Qt.PenStyle.DashLine)
            self.overlay.plot(t[idx], y[idx], pen=pen, name=f"{label}: {r.short()}")
        unit = next((c.unit for c in a.table.columns if c.name == name), "")
        unit = unit_text(unit)
        self.overlay.getPlotItem().setLabel("left", f"{name} [{unit}]" if unit else name)
        d = self.difference
        if d is not None and name in d.names:
            idx = sample_indices(len(d.t))
            self.delta_plot.plot(d.t[idx], d.delta_of(name)[idx], pen=pg.mkPen(color(4), width=1.4), name=f"Δ{name}")
        self.delta_plot.getPlotItem().setLabel("left", f"Δ{name} [{unit}]" if unit else f"Δ{name}")

    def overlay_curves(self) -> list:
        return self.overlay.getPlotItem().listDataItems()


__all__ = ["RunRecord", "RunHistory", "RunHistoryView", "MAX_RUNS"]
