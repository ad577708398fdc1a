"""Small pieces shared by the analysis views: plots in the results plot's style (each with an
"Export…" entry in its context menu: PNG or SVG, :func:`~raums_gui.app.widgets.plot_export.export_plots`), a page with a
placeholder, number formatting, pass/fail badges, segmented buttons, splitters, decimation for
plotting, and :class:`CancellableJob` for the long jobs a view's Cancel button stops."""
from __future__ import annotations

import re
from typing import Optional

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QRectF, QSize, Qt, QTimer, Signal
from PySide6.QtGui import QAction, QColor, QFont, QFontDatabase, QPainter, QPen
from PySide6.QtWidgets import (
    QAbstractItemView, QButtonGroup, QComboBox, QFrame, QGroupBox, QHBoxLayout, QHeaderView, QLabel, QLayout, QMenu,
    QProgressBar, QPushButton, QSizePolicy, QSplitter, QStackedLayout, QStyle, QStyledItemDelegate, QTableWidget, QTableWidgetItem,
    QToolButton, QVBoxLayout, QWidget,
)

from ..i18n import number
from ..threads import Job
from ..widgets.plot_export import export_plots_as
from ..widgets.units import unit_text

MAX_PLOT_POINTS = 5000  # curves of the analysis views show at most this many samples
MAX_ANALYSIS_ROWS = 100_000  # per-sample analyses (terms, reactions, cross-check) of longer runs take every k-th row

TEXT = "#33414b"
MUTED = "#6b7780"
AXIS_PEN = "#9aa6b0"
PASS_BG, PASS_FG = QColor("#dff3e4"), QColor("#17692f")
FAIL_BG, FAIL_FG = QColor("#fbe0e0"), QColor("#a31d1d")
NONE_BG, NONE_FG = QColor("#eceff2"), QColor("#6b7780")
BADGE_ROLE = Qt.ItemDataRole.UserRole + 1  # "pass", "fail" or "none" on a badge cell

# six components / three axes / a few runs: the colours of the results plot
COLORS = [(31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40), (148, 103, 189),
          (140, 86, 75), (227, 119, 194), (127, 127, 127), (188, 189, 34), (23, 190, 207)]


def color(k: int):
    return COLORS[k % len(COLORS)]


def tint(c, amount: float = 0.78) -> QColor:
    """``c`` mixed with white (``amount`` of white): a quiet cell background."""
    c = QColor(c)
    return QColor(int(c.red() + (255 - c.red()) * amount), int(c.green() + (255 - c.green()) * amount),
                  int(c.blue() + (255 - c.blue()) * amount))


def sample_indices(count: int, max_points: int = MAX_PLOT_POINTS) -> np.ndarray:
    """Row indices to plot: all rows, or an even spread of ``max_points`` that keeps the first
    and the last (the same rows for every curve of a view, so sums stay sums)."""
    if count <= max_points:
        return np.arange(count)
    return np.unique(np.linspace(0, count - 1, max_points).round().astype(np.int64))


def analysis_rows(table, n: int, max_rows: Optional[int] = None):
    """(stride, t, q, qd, qdd, tau) of a table's rows for a per-sample analysis: every row, or
    every k-th (the last one kept) of a run longer than ``max_rows`` — a terms or reactions array
    of 2,000,000 samples of a 6-joint arm would take a gigabyte."""
    rows = int(table.n_rows)
    k = max(1, -(-rows // (max_rows or MAX_ANALYSIS_ROWS)))
    idx = np.arange(rows) if k == 1 else np.unique(np.append(np.arange(0, rows, k), rows - 1))
    t = table.column("t")[idx].copy()
    blocks = [table.block(p, n)[idx].copy() for p in ("q", "qd", "qdd", "tau")]
    return (k, t, *blocks)


def num(v, digits: int = 4, scale: float = 0.0) -> str:
    """A number for a table cell or a text: :func:`raums_gui.app.i18n.number` (the one formatting of
    displayed numbers, in the locale: ``digits`` significant digits, noise beside ``scale`` as 0, "—" for nan/None)."""
    return number(v, digits, scale)


def pct(v) -> str:
    if v is None or not np.isfinite(v):
        return "—"
    return f"{100 * v:.0f} %".replace("-", "−")


class AnalysisPlot(pg.GraphicsLayoutWidget):
    """A white plot in the results plot's style, with its legend in a row of its own above the
    graph (so it never covers a curve). Behaves like a PlotWidget for :meth:`plot`,
    :meth:`clear`, :meth:`getPlotItem` and :meth:`setXLink`; add other items with
    ``getPlotItem().addItem``."""

    def __init__(self, name: str, left: str, bottom: Optional[str] = None, legend: bool = True, legend_columns: int = 4):
        super().__init__()
        if bottom is None:
            bottom = time_axis()
        self.setObjectName(name)
        self.setBackground("w")
        self.setMinimumSize(160, 80)
        self.ci.setContentsMargins(2, 2, 8, 2)
        self.ci.setSpacing(0)
        self.legend = None
        self._max_columns = legend_columns
        if legend:
            self.legend = pg.LegendItem(offset=None, labelTextSize="8pt", labelTextColor=TEXT, colCount=legend_columns,
                                        horSpacing=16, verSpacing=-6)
            self.legend.mouseDragEvent = lambda ev: ev.ignore()  # it sits in the layout, not on the graph
            self.addItem(self.legend, row=0, col=0)
            self.ci.layout.setAlignment(self.legend, Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
        self.plot_item = self.addPlot(row=1, col=0)
        pi = self.plot_item
        pi.legend = self.legend  # named items go into it (PlotItem.addItem / removeItem)
        pi.showGrid(x=True, y=True, alpha=0.22)
        for side in ("left", "bottom"):
            ax = pi.getAxis(side)
            ax.enableAutoSIPrefix(False)
            ax.setPen(pg.mkPen(AXIS_PEN))
            ax.setTextPen(pg.mkPen(TEXT))
        pi.getAxis("left").setWidth(58)
        pi.setLabel("left", left, color=TEXT)
        if bottom:
            pi.setLabel("bottom", bottom, color=TEXT)
        pi.setMenuEnabled(False)
        pi.hideButtons()
        self.clear = self.clear_plot  # GraphicsLayoutWidget binds clear() to the layout's, per instance
        # "Export…" in the plot's context menu: this plot, legend included, as PNG or SVG
        self.export_stem = re.sub(r"(?<!^)(?=[A-Z])", "_", name).lower()  # "termsPlot" -> "terms_plot"
        self.export_action = QAction(QCoreApplication.translate("AnalysisPlot", "Export…"), self)
        self.export_action.setObjectName(f"{name}Export")
        self.export_action.setStatusTip(QCoreApplication.translate("AnalysisPlot",
                                                                   "Write this plot as a PNG image or an SVG drawing"))
        self.export_action.triggered.connect(lambda _c=False: export_plots_as(self, [self], self.export_stem))
        self.setContextMenuPolicy(Qt.ContextMenuPolicy.CustomContextMenu)
        self.customContextMenuRequested.connect(self._show_context_menu)

    def context_menu(self) -> QMenu:
        """The plot's context menu (right click): "Export…"."""
        menu = QMenu(self)
        menu.addAction(self.export_action)
        return menu

    def _show_context_menu(self, pos) -> None:
        menu = self.context_menu()
        menu.exec(self.viewport().mapToGlobal(pos))
        menu.deleteLater()

    def getPlotItem(self):
        return self.plot_item

    def plot(self, *args, **kwargs):
        return self.plot_item.plot(*args, **kwargs)

    def clear_plot(self):
        """Remove the plot's items (curves, fills, lines) and their legend entries."""
        self.plot_item.clear()

    def setXLink(self, other) -> None:
        self.plot_item.setXLink(other.getPlotItem() if other is not None else None)

    def set_legend_columns(self, count: int) -> None:
        """At most ``count`` legend entries a row (fewer when the plot is too narrow for them)."""
        self._max_columns = max(1, int(count))
        QTimer.singleShot(0, self.fit_legend)  # after the caller has added its curves

    def fit_legend(self, width: Optional[float] = None) -> None:
        """As many legend columns as fit the plot's width (or ``width``; so the legend never widens the plot)."""
        lg = self.legend
        if lg is None:
            return
        avail = max((self.width() if width is None else width) - 16, 60)
        for cols in range(max(1, min(self._max_columns, len(lg.items))), 0, -1):
            if lg.columnCount != cols:
                lg.setColumnCount(cols)
            if lg.layout.preferredWidth() <= avail:
                break

    def resizeEvent(self, event):
        super().resizeEvent(event)
        if getattr(self, "legend", None) is not None and event.oldSize().width() != event.size().width():
            self.fit_legend()


def time_axis() -> str:
    """The time axis's label, "t [s]" in the installed language."""
    return QCoreApplication.translate("AnalysisPlot", "t [%1]").replace("%1", unit_text("s"))


def make_plot(name: str, left: str, bottom: Optional[str] = None, legend: bool = True,
              legend_columns: int = 4) -> AnalysisPlot:
    return AnalysisPlot(name, left, bottom, legend, legend_columns)


def set_legend_columns(pw, count: int) -> None:
    """Legends hold up to four entries a row."""
    pw.set_legend_columns(max(1, min(count, 4)))


VIEW_SIZE_HINT = QSize(760, 330)  # what a view asks of the dock area (its minimum stays small)


class Page(QWidget):
    """A view's body with a placeholder page ("run a problem first", an error, or "computing…"
    with a progress bar) in front of it until :meth:`show_content`."""

    def __init__(self, placeholder: str, parent=None):
        super().__init__(parent)
        self._stack = QStackedLayout(self)
        front = QWidget()
        lay = vbox(front, margins=(16, 16, 16, 16))
        lay.addStretch(1)
        self.placeholder = QLabel(placeholder)
        self.placeholder.setObjectName("analysisPlaceholder")
        self.placeholder.setAlignment(Qt.AlignmentFlag.AlignCenter)
        self.placeholder.setWordWrap(True)
        self.placeholder.setStyleSheet(f"QLabel {{ color: {MUTED}; }}")
        lay.addWidget(self.placeholder)
        self.progress = QProgressBar()
        self.progress.setObjectName("analysisProgress")
        self.progress.setMaximumWidth(360)
        self.progress.setVisible(False)
        lay.addWidget(self.progress, 0, Qt.AlignmentFlag.AlignHCenter)
        lay.addStretch(1)
        self._stack.addWidget(front)
        self.content = QWidget()
        self._stack.addWidget(self.content)

    def show_placeholder(self, text: Optional[str] = None) -> None:
        if text is not None:
            self.placeholder.setText(text)
        self.progress.setVisible(False)
        self._stack.setCurrentIndex(0)

    def show_progress(self, text: str, fraction: Optional[float]) -> None:
        """``text`` over a progress bar at ``fraction`` (0..1; None: busy, the share unknown)."""
        self.placeholder.setText(text)
        if fraction is None:
            self.progress.setRange(0, 0)
        else:
            self.progress.setRange(0, 1000)
            self.progress.setValue(int(round(1000 * min(max(fraction, 0.0), 1.0))))
        self.progress.setVisible(True)
        self._stack.setCurrentIndex(0)

    def progress_shown(self) -> bool:
        return self._stack.currentIndex() == 0 and not self.progress.isHidden()

    def show_content(self) -> None:
        self._stack.setCurrentIndex(1)

    def content_shown(self) -> bool:
        return self._stack.currentIndex() == 1


def header_label(name: str) -> QLabel:
    lab = QLabel("")
    lab.setObjectName(name)
    lab.setTextFormat(Qt.TextFormat.RichText)
    lab.setStyleSheet(f"QLabel {{ color: {TEXT}; }}")
    lab.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Preferred)
    lab.setMinimumWidth(40)
    lab.setWordWrap(True)  # a narrow dock shows the whole header on two lines
    return lab


def caption(text: str) -> QLabel:
    lab = QLabel(text)
    lab.setStyleSheet(f"QLabel {{ color: {MUTED}; }}")
    lab.setWordWrap(True)
    return lab


class Segmented(QWidget):
    """Two or more checkable buttons of which one is on (e.g. Overlaid | Stacked)."""

    changed = Signal(str)

    def __init__(self, items, name: str, parent=None):
        super().__init__(parent)
        self.setObjectName(name)
        lay = QHBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.setSpacing(0)
        self.group = QButtonGroup(self)
        self.group.setExclusive(True)
        self.buttons: dict[str, QToolButton] = {}
        for k, (key, text, tip) in enumerate(items):
            b = QToolButton(self)
            b.setObjectName(f"{name}_{key}")
            b.setText(text)
            b.setToolTip(tip)
            b.setCheckable(True)
            b.setChecked(k == 0)
            b.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextOnly)
            first, last = k == 0, k == len(items) - 1
            radius = ("border-top-left-radius: 4px; border-bottom-left-radius: 4px;" if first else "") + \
                     ("border-top-right-radius: 4px; border-bottom-right-radius: 4px;" if last else "")
            b.setStyleSheet(
                "QToolButton { border: 1px solid #b9c4ce; border-radius: 0; padding: 2px 9px; background: #f7f9fb;"
                f" {radius} margin-left: {0 if first else -1}px; }}"
                "QToolButton:checked { background: #d3e4f7; border-color: #8fb3da; color: #12324f; }"
                "QToolButton:hover:!checked { background: #e9f1fa; }")
            self.group.addButton(b)
            self.buttons[key] = b
            b.toggled.connect(lambda on, key=key: on and self.changed.emit(key))
            lay.addWidget(b)

    def value(self) -> str:
        return next(k for k, b in self.buttons.items() if b.isChecked())

    def set_value(self, key: str) -> None:
        self.buttons[key].setChecked(True)


class BadgeDelegate(QStyledItemDelegate):
    """Paints cells whose :data:`BADGE_ROLE` is "pass" / "fail" / "none" as coloured pills."""

    def paint(self, painter: QPainter, option, index):
        kind = index.data(BADGE_ROLE)
        if kind not in ("pass", "fail", "none"):
            return super().paint(painter, option, index)
        bg, fg = {"pass": (PASS_BG, PASS_FG), "fail": (FAIL_BG, FAIL_FG), "none": (NONE_BG, NONE_FG)}[kind]
        painter.save()
        if option.state & QStyle.StateFlag.State_Selected:
            painter.fillRect(option.rect, option.palette.highlight().color().lighter(165))
        text = index.data(Qt.ItemDataRole.DisplayRole) or ""
        font = QFont(option.font)
        font.setBold(kind != "none")
        font.setPointSizeF(max(font.pointSizeF() - 0.5, 6.0))
        painter.setFont(font)
        fm = painter.fontMetrics()
        w = min(fm.horizontalAdvance(text) + 16, option.rect.width() - 6)
        h = min(fm.height() + 4, option.rect.height() - 4)
        r = QRectF(option.rect.x() + (option.rect.width() - w) / 2, option.rect.y() + (option.rect.height() - h) / 2, w, h)
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        painter.setPen(QPen(fg.lighter(150), 1))
        painter.setBrush(bg)
        painter.drawRoundedRect(r, h / 2, h / 2)
        painter.setPen(fg)
        painter.drawText(r, int(Qt.AlignmentFlag.AlignCenter), text)
        painter.restore()

    def sizeHint(self, option, index):
        s = super().sizeHint(option, index)
        if index.data(BADGE_ROLE):
            s.setWidth(s.width() + 18)
        return s


def make_table(name: str, columns, min_height: int = 90) -> QTableWidget:
    """A read-only QTableWidget with alternating rows and the badge delegate."""
    t = QTableWidget(0, len(columns))
    t.setObjectName(name)
    t.setHorizontalHeaderLabels(list(columns))
    t.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
    t.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
    t.setAlternatingRowColors(True)
    t.setWordWrap(False)
    t.verticalHeader().setVisible(False)
    t.verticalHeader().setDefaultSectionSize(max(22, t.fontMetrics().height() + 7))
    hh = t.horizontalHeader()
    hh.setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
    hh.setStretchLastSection(False)
    hh.setDefaultAlignment(Qt.AlignmentFlag.AlignCenter)
    t.setItemDelegate(BadgeDelegate(t))
    t.setMinimumHeight(min_height)
    t.setFrameShape(QFrame.Shape.StyledPanel)
    return t


def cell(text: str, tip: str = "", align_left: bool = False, badge: Optional[str] = None, bold: bool = False,
         background: Optional[QColor] = None, value=None) -> QTableWidgetItem:
    it = QTableWidgetItem(text)
    it.setTextAlignment((Qt.AlignmentFlag.AlignLeft if align_left else Qt.AlignmentFlag.AlignRight)
                        | Qt.AlignmentFlag.AlignVCenter)
    if tip:
        it.setToolTip(tip)
    if badge is not None:
        it.setData(BADGE_ROLE, badge)
        it.setData(Qt.ItemDataRole.UserRole, badge)
        it.setTextAlignment(Qt.AlignmentFlag.AlignCenter)
    elif value is not None:
        it.setData(Qt.ItemDataRole.UserRole, value)
    if bold:
        f = it.font()
        f.setBold(True)
        it.setFont(f)
    if background is not None:
        it.setBackground(background)
    return it


def mono_font() -> QFont:
    f = QFontDatabase.systemFont(QFontDatabase.SystemFont.FixedFont)
    return f


def banner(name: str) -> QLabel:
    """A warning strip (hidden until :func:`set_banner`)."""
    lab = QLabel("")
    lab.setObjectName(name)
    lab.setWordWrap(True)
    lab.setTextFormat(Qt.TextFormat.RichText)
    lab.setVisible(False)
    return lab


def set_banner(lab: QLabel, text: str, kind: str = "warning") -> None:
    styles = {
        "warning": "background: #fff1d6; border: 1px solid #f0c36d; color: #6b4a00;",
        "error": "background: #fbe0e0; border: 1px solid #e3a0a0; color: #7d1414;",
        "ok": "background: #e3f4e7; border: 1px solid #a9d8b5; color: #17562a;",
        "info": "background: #e8f1fb; border: 1px solid #b8d2ee; color: #1d3f66;",
    }
    lab.setStyleSheet(f"QLabel {{ {styles[kind]} border-radius: 4px; padding: 6px 10px; }}")
    lab.setText(text)
    lab.setVisible(bool(text))


def hbox(*widgets, margins=(0, 0, 0, 0), spacing=6, stretch_at=None) -> QHBoxLayout:
    lay = QHBoxLayout()
    lay.setContentsMargins(*margins)
    lay.setSpacing(spacing)
    for k, w in enumerate(widgets):
        if w is None:
            lay.addStretch(1)
        elif isinstance(w, int):
            lay.addSpacing(w)
        else:
            lay.addWidget(w, 1 if k == stretch_at else 0)
    return lay


def vbox(parent=None, margins=(6, 6, 6, 6), spacing=6) -> QVBoxLayout:
    lay = QVBoxLayout(parent) if parent is not None else QVBoxLayout()
    lay.setContentsMargins(*margins)
    lay.setSpacing(spacing)
    return lay


def rich_label(name: str, text: str = "", panel: bool = False) -> QLabel:
    """A word-wrapped rich-text label; ``panel``: on a quiet grey card (details, base reaction)."""
    lab = QLabel(text)
    lab.setObjectName(name)
    lab.setWordWrap(True)
    lab.setTextFormat(Qt.TextFormat.RichText)
    if panel:
        lab.setStyleSheet("QLabel { background: #f3f6f9; border: 1px solid #dde3e8; border-radius: 4px;"
                          f" padding: 5px 8px; color: {TEXT}; }}")
    return lab


def group_box(title: str, *items) -> QGroupBox:
    """A titled box holding ``items`` (widgets or layouts) top to bottom."""
    box = QGroupBox(title)
    lay = QVBoxLayout(box)
    for it in items:
        (lay.addLayout if isinstance(it, QLayout) else lay.addWidget)(it)
    return box


def splitter(*widgets, vertical: bool = False, stretch=(), sizes=None) -> QSplitter:
    """``widgets`` side by side (or one above the other) in a splitter whose panes never collapse,
    with their ``stretch`` factors and initial ``sizes``."""
    split = QSplitter(Qt.Orientation.Vertical if vertical else Qt.Orientation.Horizontal)
    split.setChildrenCollapsible(False)
    for w in widgets:
        split.addWidget(w)
    for k, factor in enumerate(stretch):
        split.setStretchFactor(k, factor)
    if sizes:
        split.setSizes(list(sizes))
    return split


# --------------------------------------------------------------------------------------------
# exporting plots

def export_button(name: str, plots, stem: str, tip: Optional[str] = None):
    """An "Export…" button (objectName ``name``) writing ``plots`` (a callable giving the plots the
    view shows) through :func:`export_plots_as`; ``tip``: its tool tip, translated by the caller."""
    b = QToolButton()
    b.setObjectName(name)
    b.setText(QCoreApplication.translate("AnalysisPlot", "Export…"))
    b.setToolTip(tip or QCoreApplication.translate("AnalysisPlot",
                                                   "Write the plots of this view as a PNG image or an SVG drawing"))
    b.clicked.connect(lambda _c=False: export_plots_as(b, plots, stem))
    return b


# --------------------------------------------------------------------------------------------
# cancellable jobs


class CancellableJob(Job):
    """A view's long job that its Cancel button (``button``, objectName ``button_name``, enabled
    while the job runs) stops: :meth:`submit_cancellable` runs it, ``token`` holds its progress;
    ``cancelling()`` follows Cancel, then ``cancelled(None)`` once the job has stopped, and
    ``latency`` is the seconds between the two."""

    cancelling = Signal()

    def __init__(self, name: str, button_name: str, tip: str, parent=None):
        super().__init__(name, parent)
        self.button = QPushButton(QCoreApplication.translate("AnalysisViews", "Cancel"))
        self.button.setObjectName(button_name)
        self.button.setToolTip(tip)
        self.button.setEnabled(False)
        self.button.clicked.connect(lambda _c=False: self.cancel())

    @property
    def latency(self) -> Optional[float]:
        if self.state != "cancelled" or self.cancel_requested_at is None:
            return None
        return self.ended_at - self.cancel_requested_at

    def start(self, compute):
        self.button.setEnabled(True)
        return super().start(compute)

    def cancel(self) -> bool:
        if not super().cancel():
            return False
        self.button.setEnabled(False)
        self.cancelling.emit()
        return True

    def forget(self) -> None:
        super().forget()
        self.button.setEnabled(False)

    def _ending(self, outcome: str, value) -> None:
        self.button.setEnabled(False)


# --------------------------------------------------------------------------------------------
# the views of a run


def joint_label(j: int, name: str) -> str:
    """"Joint 2 · elbow" (``j`` from 0) in the installed language."""
    return QCoreApplication.translate("AnalysisViews", "Joint %1 · %2").replace("%1", str(j + 1)).replace("%2", name)


def joint_items(combo: QComboBox, names, extra=()) -> None:
    """Fill a joint selector ("1 · waist", …), keeping the chosen index where it still exists."""
    old = combo.currentIndex()
    combo.blockSignals(True)
    combo.clear()
    for j, name in enumerate(names):
        combo.addItem(joint_label(j, name), j)
    for text, data in extra:
        combo.addItem(text, data)
    combo.setCurrentIndex(old if 0 <= old < combo.count() else 0)
    combo.blockSignals(False)


def stride_note(stride: int) -> str:
    """The header's note that a long run is analysed at every ``stride``-th sample."""
    return (f" <span style='color:{MUTED}'>"
            + QCoreApplication.translate("AnalysisViews", "(1 sample in %1)").replace("%1", str(stride)) + "</span>")


PROGRESS_TICK_MS = 100  # how often a view shows its job's progress

# what a view's header says of the run it shows, by the problem it follows (RunView.follows)
FOLLOWS = {
    "inverse-dynamics": QT_TRANSLATE_NOOP("RunView", "Latest inverse-dynamics run:"),
    "forward-dynamics": QT_TRANSLATE_NOOP("RunView", "Latest simulation (forward dynamics):"),
}
FOLLOWS_ANY = QT_TRANSLATE_NOOP("RunView", "Latest run (no inverse-dynamics run yet):")


class RunView(QWidget):
    """The base of the views of one run: ``set_record`` snapshots what the computation needs
    (:meth:`_job_args`: a function and its plain arguments, ``should_cancel=`` and
    ``on_progress=`` too when :attr:`polls_cancel`) and runs it off the GUI thread
    (``runner``, a :class:`~raums_gui.app.threads.Job`); :meth:`_apply` shows its result on the
    GUI thread. ``result`` is the last result applied. While the job works the view says
    "Computing…" over a progress bar (the share done when the job reports it, else busy)."""

    placeholder_text = QT_TRANSLATE_NOOP("AnalysisViews", "Run a problem (F5) to see this analysis.")
    follows: Optional[str] = None  # the problem whose latest run the view shows (the controller routes it)
    polls_cancel = False  # the job function takes should_cancel= and on_progress= (and uses them)
    computed = Signal()

    def __init__(self, name: str, parent=None):
        super().__init__(parent)
        self.setObjectName(name)
        self.record = None
        self.result = None
        self.error: Optional[str] = None
        self.runner = Job(name, self)
        self.runner.finished.connect(self._on_result)
        self.runner.failed.connect(self._on_failed)
        outer = vbox(self, margins=(4, 4, 4, 4), spacing=4)
        self.page = Page(self.placeholder())
        outer.addWidget(self.page, 1)
        self.body = vbox(self.page.content, margins=(0, 0, 0, 0), spacing=4)
        self.header = header_label(f"{name}Header")
        self._progress_tick = QTimer(self)
        self._progress_tick.setInterval(PROGRESS_TICK_MS)
        self._progress_tick.timeout.connect(self._show_progress)

    def sizeHint(self):
        return VIEW_SIZE_HINT

    def placeholder(self) -> str:
        """:attr:`placeholder_text` in the installed language."""
        return QCoreApplication.translate("AnalysisViews", self.placeholder_text)

    def describe(self, record) -> str:
        """The header's line on ``record``: which run it is (the latest of the problem the view
        follows, or any run's until there is one) and the run's :meth:`describe`."""
        if self.follows is None:
            return record.describe()
        said = FOLLOWS[self.follows] if record.problem == self.follows else FOLLOWS_ANY
        return f"<span style='color:{MUTED}'>{QCoreApplication.translate('RunView', said)}</span> {record.describe()}"

    def set_record(self, record) -> None:
        """Show the analysis of ``record`` (None: the placeholder)."""
        self.record = record
        if record is None or record.rows == 0 or record.scene is None:
            self.result = None
            self.runner.forget()
            self._progress_tick.stop()
            self.page.show_placeholder(self.placeholder())
            return
        self.header.setText(self.describe(self.record) + f" <span style='color:{MUTED}'>"
                            + QCoreApplication.translate("AnalysisViews", "— computing…") + "</span>")
        self._submit()

    def _submit(self):
        fn, *args = self._job_args()
        if self.polls_cancel:
            self.runner.submit_cancellable(fn, *args)
        else:
            self.runner.submit(fn, *args)
        self._show_progress()
        self._progress_tick.start()

    def _show_progress(self) -> None:
        """"Computing…" and the share done, while the job runs."""
        if not self.runner.is_running():
            self._progress_tick.stop()
            return
        fraction = self.runner.token.fraction if self.polls_cancel else None
        text = QCoreApplication.translate("AnalysisViews", "Computing the analysis of run #%1…").replace(
            "%1", str(self.record.number))
        self.page.show_progress(text, fraction)

    def _job_args(self) -> tuple:
        raise NotImplementedError

    def is_busy(self) -> bool:
        return self.runner.is_busy()

    def _on_result(self, result):
        self._progress_tick.stop()
        self.result = result
        self.error = None
        if self.record is not None:
            self.header.setText(self.describe(self.record))
        self._apply(result)
        self.page.show_content()
        self.computed.emit()

    def _on_failed(self, message):
        self._progress_tick.stop()
        self.error = message
        self.result = None
        self.page.show_placeholder(QCoreApplication.translate("AnalysisViews", "The analysis failed:\n%1").replace(
            "%1", message.strip().splitlines()[0]))
        self.computed.emit()

    def _apply(self, result) -> None:
        raise NotImplementedError
