"""The graphs of a run's :class:`~raums_gui.problems.results.ResultTable`.

:class:`ResultsPlot` (objectName ``resultsPlot``): one pyqtgraph :class:`PlotWidget` per
quantity (q, q̇, q̈, τ per joint, energies, other numeric columns such as a clearance), x axes
linked; a chooser of quantities × joints, legends, a crosshair readout, a time cursor
(:class:`InfiniteLine`) for playback; live, throttled ``setData`` while a run goes; export
as PNG or SVG.
"""
from __future__ import annotations

import math
import time
from typing import Optional

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt, QTimer, Signal
from PySide6.QtGui import QAction
from PySide6.QtWidgets import QCheckBox, QLabel, QMenu, QSizePolicy, QSplitter, QToolButton, QVBoxLayout, QWidget

from ...analysis.numbers import column_scale
from ..i18n import number
from ..widgets.columns import column_title
from ..widgets.flow_layout import FlowLayout
from ..widgets.locale_axis import locale_axes
from ..widgets.units import unit_text
from ..widgets.plot_export import EXPORT_SCALE, export_plots, export_plots_as

JOINT_QUANTITIES = (
    ("q", "q", "position"),
    ("qd", "qd", "velocity"),  # q̇ and q̈: the combining dots do not show in every font
    ("qdd", "qdd", "acceleration"),
    ("tau", "τ", "drive force"),
)
ENERGY_COLUMNS = ("kinetic_energy", "potential_energy", "total_energy")
QUANTITY_KEYS = ("q", "qd", "qdd", "tau", "energy", "other")
# the chooser's boxes: the math names (the combining dots of q̇ do not show in every font), words translated
QUANTITY_TITLES = {"q": "q", "qd": "qd", "qdd": "qdd", "tau": "τ", "energy": QT_TRANSLATE_NOOP("ResultsPlot", "energies"),
                   "other": QT_TRANSLATE_NOOP("ResultsPlot", "other")}
QUANTITY_TIPS = {
    "q": QT_TRANSLATE_NOOP("ResultsPlot", "generalized coordinates q (rad or m)"),
    "qd": QT_TRANSLATE_NOOP("ResultsPlot", "velocities qd (rad/s or m/s)"),
    "qdd": QT_TRANSLATE_NOOP("ResultsPlot", "accelerations qdd (rad/s² or m/s²)"),
    "tau": QT_TRANSLATE_NOOP("ResultsPlot", "generalized forces τ (N·m or N)"),
    "energy": QT_TRANSLATE_NOOP("ResultsPlot", "kinetic, potential and total energy (J)"),
    "other": QT_TRANSLATE_NOOP("ResultsPlot", "further columns (least distance, …)"),
}


def _translated(text: str) -> str:
    """A text of the plot in the installed language (a symbol without a translation as it is)."""
    return QCoreApplication.translate("ResultsPlot", text)


DEFAULT_QUANTITIES = ("q", "tau")

MAX_BINS = 1024  # a curve shows at most ~2 points a bin (min and max), so ~4,000 points
LIVE_NEW_CURVES = 3  # curves made a frame while a run streams in (a curve with its legend entry: ~4 ms)

_JOINT_COLORS = [
    (31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40), (148, 103, 189),
    (140, 86, 75), (227, 119, 194), (127, 127, 127), (188, 189, 34), (23, 190, 207),
]
_ENERGY_COLORS = [(214, 39, 40), (31, 119, 180), (40, 40, 40)]


def joint_color(j: int):
    if j < len(_JOINT_COLORS):
        return _JOINT_COLORS[j]
    return pg.intColor(j, hues=12)


def _legend_above(pi) -> None:
    """``pi``'s legend in the row above its graph (the title's row), right-aligned, so that it never
    covers a curve; named curves go into it (PlotItem.addItem)."""
    legend = pg.LegendItem(offset=None, labelTextSize="8pt", horSpacing=12, verSpacing=-6)
    legend.mouseDragEvent = lambda ev: ev.ignore()  # it sits in the layout, not on the graph
    legend.setSizePolicy(QSizePolicy.Policy.Maximum, QSizePolicy.Policy.Maximum)
    grid = pi.layout
    grid.removeItem(pi.titleLabel)  # the results plot shows no titles
    grid.addItem(legend, 0, 1)
    grid.setAlignment(legend, Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
    grid.setRowMaximumHeight(0, 10_000)
    grid.setRowStretchFactor(0, 0)
    pi.legend = legend


class Envelope:
    """A min/max envelope of all columns of a growing table, kept up to date incrementally:
    each update reads only the rows that arrived since the last one (so a live plot of 2,000,000
    samples costs as little as one of 2,000). Bins hold ``step`` rows; when there are more than
    ``max_bins`` bins, neighbours merge and ``step`` doubles. While ``step`` is 1 the raw rows are
    used. The time column (0) is taken as increasing."""

    def __init__(self, max_bins: int = MAX_BINS):
        self.max_bins = max_bins
        self.reset()

    def reset(self):
        self.step = 1
        self.done = 0  # rows folded into complete bins
        self.bins = 0
        self.t0 = self.t1 = None  # (cap,) first / last time of a bin
        self.lo = self.hi = None  # (cap, C)
        self.n = 0

    def update(self, data: np.ndarray, n: int) -> None:
        self.n = n
        if self.step == 1 and n <= 2 * self.max_bins:
            return  # raw rows suffice
        if self.lo is None:
            cap = 2 * self.max_bins + 2
            C = data.shape[1]
            self.t0, self.t1 = np.empty(cap), np.empty(cap)
            self.lo, self.hi = np.empty((cap, C)), np.empty((cap, C))
            self.step = max(1, int(2 ** math.ceil(math.log2(max(n, 1) / self.max_bins))))
            self.done = 0
            self.bins = 0
        while n - self.done >= self.step:
            k = min((n - self.done) // self.step, self.lo.shape[0] - self.bins)
            block = data[self.done : self.done + k * self.step]
            blk = block.reshape(k, self.step, block.shape[1])
            b = self.bins
            self.lo[b : b + k] = np.fmin.reduce(blk, axis=1)
            self.hi[b : b + k] = np.fmax.reduce(blk, axis=1)
            self.t0[b : b + k] = blk[:, 0, 0]
            self.t1[b : b + k] = blk[:, -1, 0]
            self.bins += k
            self.done += k * self.step
            if self.bins > self.max_bins:
                self._merge()

    def _merge(self):
        m = self.bins // 2
        if self.bins % 2:  # the odd last bin goes back to the raw tail
            self.done -= self.step
        lo, hi = self.lo, self.hi
        lo[:m] = np.fmin(lo[0 : 2 * m : 2], lo[1 : 2 * m : 2])
        hi[:m] = np.fmax(hi[0 : 2 * m : 2], hi[1 : 2 * m : 2])
        self.t0[:m] = self.t0[0 : 2 * m : 2]
        self.t1[:m] = self.t1[1 : 2 * m : 2]
        self.bins = m
        self.step *= 2

    def xy(self, data: np.ndarray, column: int):
        """(x, y) for one column: the raw rows or the envelope (then a raw tail)."""
        n = self.n
        if self.lo is None:
            return data[:n, 0], data[:n, column]
        b = self.bins
        x = np.empty(2 * b)
        y = np.empty(2 * b)
        x[0::2] = self.t0[:b]
        x[1::2] = self.t1[:b]
        y[0::2] = self.lo[:b, column]
        y[1::2] = self.hi[:b, column]
        if self.done < n:
            x = np.concatenate([x, data[self.done : n, 0]])
            y = np.concatenate([y, data[self.done : n, column]])
        return x, y


def envelope_range(data: np.ndarray, i0: int, i1: int, columns, max_bins: int = MAX_BINS):
    """(x, {column: y}) for rows i0..i1 (a zoomed view), min/max binned to about max_bins."""
    m = i1 - i0
    if m <= 2 * max_bins:
        return data[i0:i1, 0], {c: data[i0:i1, c] for c in columns}
    step = int(math.ceil(m / max_bins))
    k = m // step
    t = data[i0 : i0 + k * step : step, 0]
    t_last = data[i0 + step - 1 : i0 + k * step : step, 0]
    x = np.empty(2 * k)
    x[0::2], x[1::2] = t, t_last
    ys = {}
    for c in columns:
        blk = data[i0 : i0 + k * step, c].reshape(k, step)
        y = np.empty(2 * k)
        y[0::2] = np.fmin.reduce(blk, axis=1)
        y[1::2] = np.fmax.reduce(blk, axis=1)
        ys[c] = y
    if i0 + k * step < i1:
        x = np.concatenate([x, data[i0 + k * step : i1, 0]])
        ys = {c: np.concatenate([y, data[i0 + k * step : i1, c]]) for c, y in ys.items()}
    return x, ys


class _Series:
    """One curve: which table column, in which plot, drawn by which PlotDataItem."""

    __slots__ = ("key", "quantity", "column", "name", "joint", "curve")

    def __init__(self, key, quantity, column, name, joint, curve=None):
        self.key, self.quantity, self.column, self.name, self.joint, self.curve = key, quantity, column, name, joint, curve


class ResultsPlot(QWidget):
    """Graphs of a result table (objectName ``resultsPlot``). See the module docstring."""

    cursorMoved = Signal(float)  # the user dragged the time cursor (s)

    def __init__(self, parent=None, min_interval_ms: int = 100):
        super().__init__(parent)
        self.setObjectName("resultsPlot")
        self.min_interval_ms = min_interval_ms
        self._table = None
        self._rows = 0
        self._live = False
        self._n = 0
        self._envelope = Envelope()
        self._structure = None
        self._zoomed = None  # (i0, i1) rows of a zoomed view drawn in detail
        self._user_ranged: set = set()  # plots the user zoomed or panned during a live run
        self._live_y: dict = {}
        self._live_x = None
        self._series: dict[tuple, _Series] = {}
        self._quantities_present: list[str] = []
        self._selected_quantities = set(DEFAULT_QUANTITIES)
        self._selected_joints: Optional[set] = None  # None: all
        self._cursor_t: Optional[float] = None
        self._last_refresh_s = 0.0
        self.refresh_count = 0

        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.setSpacing(2)
        # chooser
        chooser = QWidget(self)
        chooser.setObjectName("plotChooser")
        # a flow layout: at narrow widths the row wraps instead of squeezing the boxes together
        ch = FlowLayout(chooser, spacing=8, margins=(4, 2, 4, 2))
        ch.addWidget = ch.add_widget
        self.quantity_boxes: dict[str, QCheckBox] = {}
        for key in QUANTITY_KEYS:
            box = QCheckBox(_translated(QUANTITY_TITLES[key]), chooser)
            box.setObjectName(f"plotQuantity_{key}")
            box.setToolTip(_translated(QUANTITY_TIPS[key]))
            box.setChecked(key in self._selected_quantities)
            box.toggled.connect(self._on_chooser)
            self.quantity_boxes[key] = box
            ch.addWidget(box)
        self.joints_button = QToolButton(chooser)
        self.joints_button.setObjectName("plotJointsButton")
        self.joints_button.setText(self.tr("Joints"))
        self.joints_button.setToolTip(self.tr("The joints whose curves show"))
        self.joints_button.setPopupMode(QToolButton.ToolButtonPopupMode.InstantPopup)
        self._joints_menu = QMenu(self.joints_button)
        self.joints_button.setMenu(self._joints_menu)
        ch.addWidget(self.joints_button)
        self.joint_actions: list[QAction] = []
        self.readout = QLabel(" ", chooser)
        self.readout.setObjectName("plotReadout")
        self.readout.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.readout.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Preferred)
        self.readout.setMinimumWidth(0)
        self.readout.setStyleSheet("QLabel { color: #445; }")
        ch.add_widget(self.readout, fill=True)
        self.export_button = QToolButton(chooser)
        self.export_button.setText(self.tr("Export…"))
        self.export_button.setToolTip(self.tr("Write the shown graphs as a PNG image or an SVG drawing"))
        self.export_button.setObjectName("plotExportButton")
        self.export_button.setPopupMode(QToolButton.ToolButtonPopupMode.InstantPopup)
        menu = QMenu(self.export_button)
        menu.addAction(self.tr("PNG image…"), lambda: self._export_dialog("png"))
        menu.addAction(self.tr("SVG drawing…"), lambda: self._export_dialog("svg"))
        self.export_button.setMenu(menu)
        self.export_button.setProperty("flowRight", True)
        ch.addWidget(self.export_button)
        layout.addWidget(chooser)
        # plots, one per quantity, created up front (first: q) so findChild(PlotWidget) finds q
        self._splitter = QSplitter(Qt.Orientation.Vertical, self)
        layout.addWidget(self._splitter, 1)
        self.plots: dict[str, pg.PlotWidget] = {}
        self._cursors: dict[str, pg.InfiniteLine] = {}
        self._hover: dict[str, tuple] = {}
        # QSplitter lists its widgets' QObjects newest first; made from the last quantity to the
        # first and each inserted on top, q is both the top plot and the first child found
        for key in reversed(QUANTITY_KEYS):
            pw = pg.PlotWidget(axisItems=locale_axes())
            pw.setObjectName(f"resultsPlot_{key}")
            pw.setBackground("w")
            pi = pw.getPlotItem()
            pi.showGrid(x=True, y=True, alpha=0.25)
            _legend_above(pi)
            for side in ("left", "bottom"):  # plain ticks in the label's unit: rad stays rad, never "(x0.001)"
                pi.getAxis(side).enableAutoSIPrefix(False)
            pi.setLabel("left", _translated(QUANTITY_TITLES[key]))
            cursor = pg.InfiniteLine(angle=90, movable=True, pen=pg.mkPen((200, 40, 40), width=1.5),
                                     hoverPen=pg.mkPen((255, 0, 0), width=3))
            cursor.setZValue(20)
            cursor.setVisible(False)
            cursor.sigDragged.connect(lambda line, k=key: self._on_cursor_dragged(k, line))
            pi.addItem(cursor, ignoreBounds=True)
            vline = pg.InfiniteLine(angle=90, movable=False, pen=pg.mkPen((120, 120, 120), style=Qt.PenStyle.DotLine))
            hline = pg.InfiniteLine(angle=0, movable=False, pen=pg.mkPen((120, 120, 120), style=Qt.PenStyle.DotLine))
            for line in (vline, hline):
                line.setVisible(False)
                line.setZValue(10)
                pi.addItem(line, ignoreBounds=True)
            self._hover[key] = (vline, hline)
            pw.scene().sigMouseMoved.connect(lambda pos, k=key: self._on_mouse_moved(k, pos))
            pi.vb.sigXRangeChanged.connect(self._on_x_range_changed)
            pi.vb.sigRangeChangedManually.connect(lambda *_, k=key: self._user_ranged.add(k))
            pi.getAxis("left").setWidth(62)  # no relayout when tick labels change width
            self.plots[key] = pw
            self._cursors[key] = cursor
            self._splitter.insertWidget(0, pw)
        self.plots = {key: self.plots[key] for key in QUANTITY_KEYS}
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.timeout.connect(self._refresh)
        self._zoom_timer = QTimer(self)
        self._zoom_timer.setSingleShot(True)
        self._zoom_timer.setInterval(60)
        self._zoom_timer.timeout.connect(self._refresh)
        self._update_visibility()

    # ---------------------------------------------------------------- feeding
    @property
    def table(self):
        return self._table

    @property
    def rows(self) -> int:
        return self._rows

    def clear(self) -> None:
        self.set_table(None)

    def set_table(self, table, rows: Optional[int] = None, live: bool = False) -> None:
        """Show ``table`` (``live``: a run is filling it; data follow through :meth:`update_rows`)."""
        self._timer.stop()
        self._table = table
        self._rows = 0 if table is None else int(table.n_rows if rows is None else rows)
        self._live = live
        self._envelope.reset()
        self._zoomed = None
        structure = None if table is None else tuple((c.name, c.unit, c.kind) for c in table.columns)
        if structure != self._structure:
            self._structure = structure
            self._build_series(table)
            self._rebuild_joint_boxes()
        else:
            for s in self._series.values():
                if s.curve is not None:
                    s.curve.setData([], [])
        self._update_visibility()
        self._user_ranged = set()
        self._live_y = {}
        self._live_x = None
        for pw in self.plots.values():
            vb = pw.getPlotItem().vb
            if live:
                vb.disableAutoRange()  # ranges set by _live_ranges (cheap frames)
            else:
                vb.enableAutoRange()
        self._refresh()

    def _live_ranges(self, shown):
        """While a run streams in, the view ranges change seldom: x spans the whole run as
        expected from the table's capacity, y grows (with a margin) only when the data leave it.
        Frames where only curves change are cheap to paint (axes are not redone)."""
        data = self._table.data
        n = self._rows
        if n < 2:
            return
        t0 = float(data[0, 0])
        t_last = float(data[n - 1, 0])
        dt = float(data[1, 0] - data[0, 0])
        t_end = t0 + dt * max(self._table.capacity - 1, 1) if dt > 0 else t_last
        if t_end < t_last:
            t_end = t_last
        x = (t0, t_end)
        by_quantity: dict = {}
        for s in shown:
            _, y = s.curve.getData() if s.curve is not None else (None, None)
            if y is None or not len(y):
                continue
            lo, hi = float(np.nanmin(y)), float(np.nanmax(y))
            if lo == lo and hi == hi:
                a, b = by_quantity.get(s.quantity, (lo, hi))
                by_quantity[s.quantity] = (min(a, lo), max(b, hi))
        for key, (lo, hi) in by_quantity.items():
            if key in self._user_ranged:
                continue
            vb = self.plots[key].getPlotItem().vb
            cur = self._live_y.get(key)
            if cur is None or lo < cur[0] or hi > cur[1]:
                span = max(hi - lo, 1e-9 * max(abs(lo), abs(hi), 1.0), 1e-12)
                cur = (lo - 0.12 * span, hi + 0.12 * span)
                self._live_y[key] = cur
                vb.setYRange(*cur, padding=0)
            if self._live_x != x:
                vb.setXRange(*x, padding=0.01)
        self._live_x = x

    def _build_series(self, table):
        for s in self._series.values():
            if s.curve is not None:
                pi = self.plots[s.quantity].getPlotItem()
                if pi.legend is not None:
                    pi.legend.removeItem(s.curve)
                pi.removeItem(s.curve)
        self._series.clear()
        self._quantities_present = []
        self._n = 0
        if table is None:
            return
        names = table.column_names
        index = {nm: k for k, nm in enumerate(names)}
        n = 0
        while f"q{n + 1}" in index:
            n += 1
        self._n = n
        cols = table.columns
        used = {"t"}
        for key, sym, _ in JOINT_QUANTITIES:
            units = []
            for j in range(n):
                name = f"{key}{j + 1}"
                if name not in index:
                    continue
                used.add(name)
                units.append(cols[index[name]].unit)
                self._series[(key, j)] = _Series((key, j), key, index[name], f"{sym}{j + 1}", j)
            if units:
                self._quantities_present.append(key)
                u = sorted(set(units), key=units.index)
                self.plots[key].getPlotItem().setLabel("left", f"{sym} [{' | '.join(unit_text(x) for x in u)}]")
        energy = [nm for nm in ENERGY_COLUMNS if nm in index]
        if energy:
            self._quantities_present.append("energy")
            for k, nm in enumerate(energy):
                used.add(nm)
                self._series[("energy", nm)] = _Series(("energy", nm), "energy", index[nm], column_title(nm), k)
            self.plots["energy"].getPlotItem().setLabel("left", self.tr("energy [%1]").replace("%1", unit_text("J")))
        other = [c for c in cols if c.name not in used and c.kind == "number"]
        if other:
            self._quantities_present.append("other")
            units = sorted({unit_text(c.unit) for c in other if c.unit})
            for k, c in enumerate(other):
                self._series[("other", c.name)] = _Series(("other", c.name), "other", index[c.name], column_title(c.name), k)
            title = _translated(QUANTITY_TITLES["other"])
            self.plots["other"].getPlotItem().setLabel("left", f"{title} [{' | '.join(units)}]" if units else title)

    def _ensure_curve(self, s: _Series):
        """Curves are made when first shown (a PlotDataItem with its legend entry costs ~4 ms)."""
        if s.curve is None:
            legend = self.plots[s.quantity].getPlotItem().legend
            if legend is not None:
                count = sum(1 for x in self._series.values() if x.quantity == s.quantity)
                cols = min(count, 6)  # rows of up to six above the graph
                if legend.columnCount != cols:
                    legend.setColumnCount(cols)
            if s.quantity == "energy":
                color = _ENERGY_COLORS[s.joint % len(_ENERGY_COLORS)]
            else:
                color = joint_color(s.joint)
            s.curve = self.plots[s.quantity].getPlotItem().plot([], [], pen=pg.mkPen(color, width=1), name=s.name)
        return s.curve

    def update_rows(self, rows: int) -> None:
        """The worker reported ``rows`` complete rows: redraw soon (throttled)."""
        self._rows = max(self._rows, int(rows))
        if not self._timer.isActive():
            interval = max(self.min_interval_ms, int(4000 * self._last_refresh_s))
            self._timer.start(interval)

    def set_rows(self, rows: int) -> None:
        """``rows`` rows are complete (drawn at the next :meth:`refresh`)."""
        self._rows = max(self._rows, int(rows))

    def refresh(self) -> None:
        """Redraw now (the caller throttles)."""
        self._timer.stop()
        self._refresh()

    def finish(self, rows: Optional[int] = None) -> None:
        """The run has ended: draw all its rows now."""
        if rows is not None:
            self._rows = max(self._rows, int(rows))
        self._timer.stop()
        was_live = self._live
        self._live = False
        if was_live:
            for key, pw in self.plots.items():
                if key not in getattr(self, "_user_ranged", ()):
                    pw.getPlotItem().vb.enableAutoRange()
        self._refresh()

    # ---------------------------------------------------------------- chooser
    def _rebuild_joint_boxes(self):
        menu = self._joints_menu
        menu.clear()
        self.joint_actions = []
        every = menu.addAction(self.tr("All joints"))
        every.triggered.connect(lambda: self.set_joints(None))
        menu.addSeparator()
        for j in range(self._n):
            a = menu.addAction(self.tr("Joint %1").replace("%1", str(j + 1)))
            a.setObjectName(f"plotJoint_{j + 1}")
            a.setCheckable(True)
            a.setChecked(self._selected_joints is None or j in self._selected_joints)
            a.toggled.connect(self._on_chooser)
            self.joint_actions.append(a)
        self.joints_button.setEnabled(self._n > 0)

    def set_quantities(self, keys) -> None:
        """Show these quantities (of "q", "qd", "qdd", "tau", "energy", "other")."""
        keys = set(keys)
        for key, box in self.quantity_boxes.items():
            box.blockSignals(True)
            box.setChecked(key in keys)
            box.blockSignals(False)
        self._on_chooser()

    def set_joints(self, joints) -> None:
        """Show these joints (0-based indices), or all with ``None``."""
        self._selected_joints = None if joints is None else set(joints)
        for j, a in enumerate(self.joint_actions):
            a.blockSignals(True)
            a.setChecked(self._selected_joints is None or j in self._selected_joints)
            a.blockSignals(False)
        self._on_chooser()

    def _on_chooser(self, *_):
        self._selected_quantities = {k for k, b in self.quantity_boxes.items() if b.isChecked()}
        if self.joint_actions:
            chosen = {j for j, a in enumerate(self.joint_actions) if a.isChecked()}
            self._selected_joints = None if len(chosen) == len(self.joint_actions) else chosen
        self._update_visibility()
        self._refresh()

    def visible_quantities(self) -> list[str]:
        return [k for k in QUANTITY_KEYS if k in self._selected_quantities and
                (k in self._quantities_present or (self._table is None and k in DEFAULT_QUANTITIES))]

    def _series_visible(self, s: _Series) -> bool:
        if s.quantity not in self._selected_quantities:
            return False
        if s.quantity in ("q", "qd", "qdd", "tau") and self._selected_joints is not None:
            return s.joint in self._selected_joints
        return True

    def _update_visibility(self):
        visible = set(self.visible_quantities())
        for key, pw in self.plots.items():
            pw.setVisible(key in visible)
        for key in self.quantity_boxes:
            self.quantity_boxes[key].setEnabled(self._table is None or key in self._quantities_present)
        for s in self._series.values():
            if s.curve is not None:
                s.curve.setVisible(self._series_visible(s))
        shown = [k for k in QUANTITY_KEYS if k in visible]
        # x axes linked among the shown plots only (pyqtgraph aligns linked views by their
        # on-screen geometry, which a hidden plot does not have)
        for key, pw in self.plots.items():
            vb = pw.getPlotItem().vb
            target = self.plots[shown[0]].getPlotItem().vb if key in shown and key != shown[0] else None
            if vb.linkedView(vb.XAxis) is not target:
                pw.setXLink(target)
        for k, key in enumerate(shown):
            pi = self.plots[key].getPlotItem()
            pi.setLabel("bottom", f"t [{unit_text('s')}]" if k == len(shown) - 1 else None)
            pi.showAxis("bottom", True)

    # ---------------------------------------------------------------- drawing
    def _visible_rows(self):
        """Rows i0..i1 in the x range of the shown plots, or None when (nearly) all rows show."""
        n = self._rows
        if self._live or n < 4 * MAX_BINS or self._table is None:
            return None
        shown = self.visible_quantities()
        if not shown:
            return None
        vb = self.plots[shown[0]].getPlotItem().vb
        if vb.autoRangeEnabled()[0]:
            return None  # following the data, not zoomed by the user
        x0, x1 = vb.viewRange()[0]
        t = self._table.data[:n, 0]
        i0 = max(0, int(np.searchsorted(t, x0)) - 1)
        i1 = min(n, int(np.searchsorted(t, x1)) + 1)
        if i1 - i0 > 0.7 * n:
            return None
        return i0, i1

    def _refresh(self):
        table = self._table
        if table is None:
            return
        t0 = time.perf_counter()
        data = table.data
        n = min(self._rows, data.shape[0])
        self._rows = n
        self._envelope.update(data, n)
        shown = [s for s in self._series.values() if self._series_visible(s)]
        if self._live:  # a run streams in: a few new curves a frame, the rest at the next ones
            new = [s for s in shown if s.curve is None][LIVE_NEW_CURVES:]
            if new:
                shown = [s for s in shown if s not in new]
                self._timer.start(0)
        zoom = self._visible_rows()
        self._zoomed = zoom
        if zoom is not None:
            x, ys = envelope_range(data, zoom[0], zoom[1], [s.column for s in shown])
            for s in shown:
                self._ensure_curve(s).setData(x, ys[s.column])
        else:
            for s in shown:
                x, y = self._envelope.xy(data, s.column)
                self._ensure_curve(s).setData(x, y)
        if self._live:
            self._live_ranges(shown)
        self.refresh_count += 1
        self._last_refresh_s = time.perf_counter() - t0

    def _on_x_range_changed(self, *_):
        if not self._live and self._table is not None and self._rows >= 4 * MAX_BINS:
            self._zoom_timer.start()

    def curves(self, quantity: Optional[str] = None) -> list:
        """The PlotDataItems made so far (of one quantity, or all)."""
        return [s.curve for s in self._series.values()
                if s.curve is not None and (quantity is None or s.quantity == quantity)]

    def series_names(self, quantity: Optional[str] = None) -> list[str]:
        return [s.name for s in self._series.values() if quantity is None or s.quantity == quantity]

    # ---------------------------------------------------------------- cursor and readout
    def set_cursor(self, t: Optional[float]) -> None:
        """Put the time cursor at ``t`` s in every plot (None hides it)."""
        self._cursor_t = t
        for cursor in self._cursors.values():
            if t is None:
                cursor.setVisible(False)
            else:
                cursor.blockSignals(True)
                cursor.setValue(float(t))
                cursor.blockSignals(False)
                cursor.setVisible(True)

    def cursor_value(self) -> Optional[float]:
        return self._cursor_t

    def _on_cursor_dragged(self, key, line):
        t = float(line.value())
        self.set_cursor(t)
        self.cursorMoved.emit(t)

    def _row_at(self, t: float) -> int:
        n = min(self._rows, self._table.data.shape[0])
        times = self._table.data[:n, 0]
        k = int(np.searchsorted(times, t))
        if k <= 0:
            return 0
        if k >= n:
            return n - 1
        return k if abs(times[k] - t) < abs(times[k - 1] - t) else k - 1

    def readout_text(self, key: str, t: float) -> str:
        if self._table is None or self._rows == 0:
            return ""
        r = self._row_at(t)
        data = self._table.data
        shown = [s for s in self._series.values() if s.quantity == key and self._series_visible(s)]
        scale = column_scale(data[r, s.column] for s in shown)  # noise beside the others reads 0
        parts = [f"t = {number(data[r, 0])} {unit_text('s')}"]
        parts += [f"{s.name} = {number(data[r, s.column], scale=scale)}" for s in shown]
        return "   ".join(parts)

    def _on_mouse_moved(self, key, pos):
        pw = self.plots[key]
        vb = pw.getPlotItem().vb
        vline, hline = self._hover[key]
        if not vb.sceneBoundingRect().contains(pos):
            vline.setVisible(False)
            hline.setVisible(False)
            return
        p = vb.mapSceneToView(pos)
        vline.setValue(p.x())
        hline.setValue(p.y())
        vline.setVisible(True)
        hline.setVisible(True)
        self.readout.setText(self.readout_text(key, p.x()))

    # ---------------------------------------------------------------- export
    def _export_dialog(self, kind):
        """Ask for a file (dialogs.export_plot, ``results.<kind>`` suggested) and write the shown
        graphs there; a failure is a message (dialogs.error)."""
        return export_plots_as(self, self._export_plots, "results", ext=kind)

    def _export_plots(self) -> list:
        plots = [self.plots[k] for k in self.visible_quantities()]
        return plots or [self.plots["q"]]

    def export(self, path, scale: float = EXPORT_SCALE) -> str:
        """Write the shown graphs, stacked, to ``path``: ``.png`` or ``.svg``, as the analysis
        views' plots (:func:`~raums_gui.app.widgets.plot_export.export_plots`). Returns the path; raises
        ValueError (another ending) or OSError (cannot write)."""
        return export_plots(self._export_plots(), path, scale)

    export_image = export


__all__ = ["ResultsPlot", "QUANTITY_KEYS"]
