"""The inner workings of Lagrange–Euler at one sample, and the checks between the methods.

- :class:`MatrixView` (``matrixView``): a tree of the matrices on the left (``matrixTree``:
  ⁰Aᵢ, Uᵢⱼ, Jᵢ, D, hᵢₖₘ on request, h, c, τ), the selected one as a grid on the right
  (``matrixGrid``), "Copy as text" (``copyMatrixText``) and "Copy as LaTeX" (``copyMatrixLatex``,
  a ``bmatrix``) to the clipboard — one matrix, or every matrix of a selected group.
- :class:`InnerWorkingsView` (``innerWorkingsView``): the matrix view at the selected sample of
  the latest run (the results table's current row / the playback's frame; ``set_row``), computed
  in a worker thread (latest wins while the playback moves, and only while the view shows); the
  Lagrange–Euler vs Newton–Euler cross-check of the whole run (``crossCheckLabel``), and the round
  trip — the motion recovered from its own torques by a forward simulation — on demand
  (``roundTripButton``, ``roundTripLabel``; it runs a simulation, in the background, which
  ``roundTripCancelButton`` stops: the label then says "cancelled").
"""
from __future__ import annotations

from typing import Optional

import numpy as np
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt, QTimer, Signal
from PySide6.QtGui import QBrush, QColor, QGuiApplication
from PySide6.QtWidgets import (
    QAbstractItemView, QCheckBox, QHeaderView, QPushButton, QTableWidget, QTableWidgetItem, QTreeWidget,
    QTreeWidgetItem, QVBoxLayout, QWidget,
)

from .base import (
    MUTED, VIEW_SIZE_HINT, CancellableJob, Page, analysis_rows, caption, group_box, header_label, hbox,
    mono_font, num, rich_label, splitter, vbox,
)
from ...analysis.numbers import NOISE, is_noise
from ...dynamics import DEFAULT_METHOD
from ..threads import Job
from ..widgets.scrolling import vertical_scroll
from ..widgets.units import unit_text

GROUP_TITLES = {
    "A0": ("⁰Aᵢ", QT_TRANSLATE_NOOP("MatrixView", "link frames in the world")),
    "U": ("Uᵢⱼ", "∂⁰Aᵢ/∂qⱼ"),
    "J": ("Jᵢ", QT_TRANSLATE_NOOP("MatrixView", "pseudo-inertias")),
    "D": ("D", QT_TRANSLATE_NOOP("MatrixView", "inertia matrix")),
    "h_ikm": ("hᵢₖₘ", QT_TRANSLATE_NOOP("MatrixView", "coupling coefficients, per i (n×n)")),
    "h": ("h", QT_TRANSLATE_NOOP("MatrixView", "velocity coupling Σ hᵢₖₘ qdₖ qdₘ")),
    "c": ("c", QT_TRANSLATE_NOOP("MatrixView", "gravity")),
    "tau": ("τ", "D·qdd + h + c"),
}
NOTES = {"J": QT_TRANSLATE_NOOP("MatrixView", "Jᵢ = ∫ r rᵀ dm about link frame i: the upper 3×3 in kg·m², the last "
                                              "column m·com in kg·m, the corner m in kg."),
         "A0": QT_TRANSLATE_NOOP("MatrixView", "Homogeneous transform of link frame i in the world: rotation (3×3) "
                                               "and origin (m)."),
         "U": QT_TRANSLATE_NOOP("MatrixView", "Uᵢⱼ = ∂⁰Aᵢ/∂qⱼ: how link frame i moves with joint j (j ≤ i)."),
         "D": QT_TRANSLATE_NOOP("MatrixView", "Dᵢₖ = Σⱼ tr(Uⱼₖ Jⱼ Uⱼᵢᵀ): rigid links only (the rotors' G²Jm is added "
                                              "to the diagonal in τ).")}


def group_title(group: str) -> tuple:
    """(symbol, what it is) of a group of matrices, in the installed language."""
    sym, what = GROUP_TITLES.get(group, (group, ""))
    return sym, QCoreApplication.translate("MatrixView", what) if what else what
_KEY = Qt.ItemDataRole.UserRole


class MatrixView(QWidget):
    """Tree of matrices, grid of the selected one, copy buttons (see the module docstring)."""

    copied = Signal(str)  # the text put on the clipboard

    def __init__(self, parent=None):
        super().__init__(parent)
        self.setObjectName("matrixView")
        self.inner = None
        self._key: Optional[str] = "D"
        self.tree = QTreeWidget()
        self.tree.setObjectName("matrixTree")
        self.tree.setHeaderLabels([self.tr("Matrix"), self.tr("Size")])
        self.tree.setUniformRowHeights(True)
        self.tree.setAlternatingRowColors(True)
        self.tree.header().setSectionResizeMode(0, QHeaderView.ResizeMode.Stretch)
        self.tree.header().setSectionResizeMode(1, QHeaderView.ResizeMode.ResizeToContents)
        self.tree.header().setStretchLastSection(False)
        self.tree.currentItemChanged.connect(self._on_tree)
        self.tree.setMinimumWidth(120)
        right = QWidget()
        rl = vbox(right, margins=(4, 0, 0, 0), spacing=4)
        self.title = header_label("matrixTitle")
        self.copy_text = QPushButton(self.tr("Copy as text"))
        self.copy_text.setObjectName("copyMatrixText")
        self.copy_text.setToolTip(self.tr("The selected matrix (or group) as aligned text"))
        self.copy_text.clicked.connect(lambda: self.copy("text"))
        self.copy_latex = QPushButton(self.tr("Copy as LaTeX"))
        self.copy_latex.setObjectName("copyMatrixLatex")
        self.copy_latex.setToolTip(self.tr("The selected matrix (or group) as LaTeX bmatrix"))
        self.copy_latex.clicked.connect(lambda: self.copy("latex"))
        rl.addLayout(hbox(self.title, self.copy_text, self.copy_latex, stretch_at=0))
        self.grid = QTableWidget(0, 0)
        self.grid.setObjectName("matrixGrid")
        self.grid.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.grid.setFont(mono_font())
        self.grid.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.grid.horizontalHeader().setMinimumSectionSize(70)
        self.grid.verticalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Fixed)
        self.grid.verticalHeader().setDefaultSectionSize(max(22, self.grid.fontMetrics().height() + 6))
        self.grid.setWordWrap(False)
        rl.addWidget(self.grid, 1)
        self.note = caption("")
        rl.addWidget(self.note)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.addWidget(splitter(self.tree, right, stretch=(1, 3), sizes=(250, 600)))

    # ---------------------------------------------------------------- feeding
    def set_inner(self, inner) -> None:
        """Show an :class:`~raums_gui.analysis.InnerWorkings` (keeps the selected matrix)."""
        self.inner = inner
        expanded = {self.tree.topLevelItem(i).data(0, _KEY) for i in range(self.tree.topLevelItemCount())
                    if self.tree.topLevelItem(i).isExpanded()}
        first = self.tree.topLevelItemCount() == 0
        self.tree.blockSignals(True)
        self.tree.clear()
        current = None
        if inner is not None:
            for group in inner.groups():
                mats = inner.select([group])
                sym, what = group_title(group)
                if len(mats) == 1:
                    m = mats[0]
                    it = QTreeWidgetItem([f"{m.label} — {what}" if m.label == sym else f"{sym} — {what}",
                                          "×".join(str(d) for d in m.value.shape)])
                    it.setData(0, _KEY, m.key)
                    self.tree.addTopLevelItem(it)
                    if m.key == self._key:
                        current = it
                    continue
                top = QTreeWidgetItem([f"{sym} — {what}", str(len(mats))])
                top.setData(0, _KEY, f"group:{group}")
                f = top.font(0)
                f.setBold(True)
                top.setFont(0, f)
                self.tree.addTopLevelItem(top)
                if f"group:{group}" == self._key:
                    current = top
                for m in mats:
                    child = QTreeWidgetItem([m.label, "×".join(str(d) for d in m.value.shape)])
                    child.setData(0, _KEY, m.key)
                    top.addChild(child)
                    if m.key == self._key:
                        current = child
                top.setExpanded(f"group:{group}" in expanded or (first and group in ("A0",)))
        if current is None and inner is not None:
            current = self._find("D")
        if current is not None:
            self.tree.setCurrentItem(current)
            if current.parent() is not None:
                current.parent().setExpanded(True)
        self.tree.blockSignals(False)
        self._show_current()

    def _find(self, key: str):
        for i in range(self.tree.topLevelItemCount()):
            top = self.tree.topLevelItem(i)
            if top.data(0, _KEY) == key:
                return top
            for k in range(top.childCount()):
                if top.child(k).data(0, _KEY) == key:
                    return top.child(k)
        return None

    def select(self, key: str) -> None:
        """Show the matrix ``key`` ("D", "A0_2", "U_3_1", "h", …) or a group ("group:U")."""
        self._key = key
        it = self._find(key)
        if it is not None:
            self.tree.setCurrentItem(it)
        self._show_current()

    def _on_tree(self, current, previous):
        if current is not None:
            self._key = current.data(0, _KEY)
            self._show_current()

    # ---------------------------------------------------------------- the grid
    def current_matrices(self) -> list:
        """The selected matrix, or every matrix of the selected group."""
        if self.inner is None or self._key is None:
            return []
        if self._key.startswith("group:"):
            return self.inner.select([self._key[6:]])
        try:
            return [self.inner.get(self._key)]
        except KeyError:
            return []

    def current_matrix(self):
        mats = self.current_matrices()
        return mats[0] if len(mats) == 1 else None

    def _show_current(self):
        mats = self.current_matrices()
        g = self.grid
        if not mats:
            g.setRowCount(0)
            g.setColumnCount(0)
            self.title.setText("")
            self.note.setText("")
            return
        if len(mats) > 1:
            sym, what = group_title(mats[0].group)
            self.title.setText(f"<b>{sym}</b> — {what}: "
                               + self.tr("%n matrices (pick one to see it; Copy takes them all)", "", len(mats)))
            g.setRowCount(0)
            g.setColumnCount(0)
            self.note.setText("")
            return
        m = mats[0]
        a = np.atleast_1d(np.asarray(m.value, dtype=float))
        if a.ndim == 1:
            a = a[:, None]
        rows, cols = a.shape
        g.setRowCount(rows)
        g.setColumnCount(cols)
        g.setVerticalHeaderLabels([str(i + 1) for i in range(rows)])
        g.setHorizontalHeaderLabels([str(k + 1) for k in range(cols)] if cols > 1 else [m.label])
        scale = float(np.max(np.abs(a))) if a.size else 0.0
        grey = QBrush(QColor("#a8b1b9"))
        for i in range(rows):
            for k in range(cols):
                v = float(a[i, k])
                it = QTableWidgetItem(num(v, 6, scale))
                it.setTextAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
                it.setToolTip(repr(v))
                it.setData(_KEY, v)
                if is_noise(v, scale):
                    it.setForeground(grey)
                g.setItem(i, k, it)
        sym, what = group_title(m.group)
        unit = f" [{' / '.join(unit_text(u) for u in m.unit.split(' / '))}]" if m.unit else ""
        self.title.setText(f"<b>{m.label}</b>{unit} — {what} <span style='color:{MUTED}'>({rows}×{cols})</span>")
        self.note.setText(self.tr(NOTES[m.group]) if m.group in NOTES else "")

    def values(self) -> Optional[np.ndarray]:
        """The grid's numbers (what is shown, as floats)."""
        g = self.grid
        if g.rowCount() == 0:
            return None
        return np.array([[g.item(i, k).data(_KEY) for k in range(g.columnCount())] for i in range(g.rowCount())])

    # ---------------------------------------------------------------- copying
    def copy(self, kind: str = "text") -> str:
        """Put the selection on the clipboard as "text" or "latex"; returns the text."""
        from ...analysis import format_latex, format_text

        mats = self.current_matrices()
        if not mats:
            return ""
        if kind == "latex":
            text = "\n\n".join(f"{m.latex} = {format_latex(m.value, 6, NOISE)}" for m in mats)
        else:
            text = "\n\n".join(f"{m.label} =\n{format_text(m.value, 6, NOISE)}" for m in mats)
        QGuiApplication.clipboard().setText(text)
        self.copied.emit(text)
        return text


# --------------------------------------------------------------------------------------------


def _inner_job(record, row, h_ikm):
    from ...analysis import inner_workings_at
    from ...analysis._common import resolve

    return row, inner_workings_at(record.table, row, resolve(record.scene, loads=()), include_h_ikm=h_ikm)


def _cross_job(record, should_cancel):
    from ...analysis import method_cross_check
    from ...analysis._common import resolve

    src = resolve(record.scene)
    _, t, q, qd, qdd, _ = analysis_rows(record.table, src.model.n)
    return method_cross_check(src, t, q, qd, qdd, should_cancel=should_cancel)


def _round_trips(scene, method, should_cancel=None, on_progress=None):
    """The round trip; with Coulomb friction in the drives, also without it (its switch at
    qd = 0 makes an open-loop replay of a joint at rest chatter: that is not an integration error)."""
    from ...analysis import round_trip

    coulomb = any(any(link.drive.coulomb_pair) for link in scene.manipulator.links)  # a (0, 0) pair is none
    report = on_progress or (lambda fraction, text="": None)
    share = 0.5 if coulomb else 1.0  # of the whole, per simulation
    rt = round_trip(scene, method=method, should_cancel=should_cancel,
                    on_progress=lambda f: report(share * f, QCoreApplication.translate("InnerWorkingsView",
                                                                                       "with the drives' friction")))
    smooth = None
    if coulomb:
        smooth = round_trip(scene, method=method, coulomb=False, should_cancel=should_cancel,
                            on_progress=lambda f: report(0.5 + 0.5 * f, QCoreApplication.translate(
                                "InnerWorkingsView", "without Coulomb friction")))
    return rt, smooth


STATUSES = {"complete": QT_TRANSLATE_NOOP("InnerWorkingsView", "complete"),
            "failed": QT_TRANSLATE_NOOP("InnerWorkingsView", "failed"),
            "cancelled": QT_TRANSLATE_NOOP("InnerWorkingsView", "cancelled")}


def _status_text(status: str) -> str:
    return QCoreApplication.translate("InnerWorkingsView", STATUSES[status]) if status in STATUSES else status


class InnerWorkingsView(QWidget):
    """Lagrange–Euler matrices at the selected sample, and the method checks (module docstring)."""

    placeholder_text = QT_TRANSLATE_NOOP("AnalysisViews", "Run a problem (F5) to look inside the Lagrange–Euler "
                                         "formulation at any sample: the link transforms ⁰Aᵢ, their derivatives Uᵢⱼ, "
                                         "the pseudo-inertias Jᵢ, D, h and c.")
    computed = Signal()

    def __init__(self, parent=None):
        super().__init__(parent)
        self.setObjectName("innerWorkingsView")
        self.record = None
        self.row = 0
        self.inner = None  # InnerWorkings shown
        self.inner_row = None
        self.cross = None
        self.round_trip = None
        self.round_trip_smooth = None  # without Coulomb friction (when the drives have some)
        self.round_trip_error: Optional[str] = None
        self._dirty = False
        self._cross_pending = False
        self.runner = Job("inner-workings", self)
        self.runner.finished.connect(self._on_inner)
        self.runner.failed.connect(self._on_inner_failed)
        self.cross_runner = Job("cross-check", self)
        self.cross_runner.finished.connect(self._on_cross)
        self.cross_runner.failed.connect(
            lambda m: self.cross_label.setText(self.tr("Cross-check failed: %1").replace("%1", m.splitlines()[0])))
        self.rt_job = CancellableJob("round-trip", "roundTripCancelButton", self.tr("Stop the round trip's simulation"),
                                     self)
        self.rt_cancel_button = self.rt_job.button
        self.rt_job.finished.connect(self._on_round_trip)
        self.rt_job.failed.connect(self._on_round_trip_failed)
        self.rt_job.cancelling.connect(
            lambda: self.rt_label.setText(f"<span style='color:{MUTED}'>" + self.tr("cancelling the round trip…")
                                          + "</span>"))
        self.rt_job.cancelled.connect(self._on_round_trip_cancelled)
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.setInterval(60)  # at most ~15 recomputations a second while the playback runs
        self._timer.timeout.connect(self._compute)

        outer = vbox(self, margins=(4, 4, 4, 4), spacing=4)
        self.page = Page(self.placeholder())
        outer.addWidget(self.page, 1)
        body = vbox(self.page.content, margins=(0, 0, 0, 0), spacing=4)
        self.header = header_label("innerHeader")
        self.h_ikm = QCheckBox(self.tr("include hᵢₖₘ"))
        self.h_ikm.setObjectName("innerHikm")
        self.h_ikm.setToolTip(self.tr("Also compute the coupling coefficients hᵢₖₘ (n matrices n×n)"))
        self.h_ikm.toggled.connect(lambda _on: self._schedule(now=True))
        body.addLayout(hbox(self.header, self.h_ikm, stretch_at=0))
        self.matrices = MatrixView()
        checks = QWidget()
        cl = vbox(checks, margins=(4, 0, 0, 0), spacing=6)
        self.cross_label = rich_label("crossCheckLabel")
        cl.addWidget(group_box(self.tr("Lagrange–Euler vs Newton–Euler"), self.cross_label))
        self.rt_label = rich_label("roundTripLabel", self.tr("Simulate the motion's own torques (rk4, the motion's dt) "
                                                             "and compare with the motion."))
        self.rt_button = QPushButton(self.tr("Compute round trip"))
        self.rt_button.setObjectName("roundTripButton")
        self.rt_button.clicked.connect(lambda: self.compute_round_trip())
        cl.addWidget(group_box(self.tr("Round trip: motion → τ → motion"), self.rt_label,
                               hbox(None, self.rt_cancel_button, self.rt_button)))
        cl.addStretch(1)
        body.addWidget(splitter(self.matrices, vertical_scroll(checks), stretch=(3, 1), sizes=(900, 340)), 1)
        self.matrices.copied.connect(lambda text: self.header.setToolTip(self.tr("Copied to the clipboard")))

    def sizeHint(self):
        return VIEW_SIZE_HINT

    def placeholder(self) -> str:
        """:attr:`placeholder_text` in the installed language."""
        return QCoreApplication.translate("AnalysisViews", self.placeholder_text)

    # ---------------------------------------------------------------- feeding
    def set_record(self, record, row: Optional[int] = None) -> None:
        """Follow ``record`` (the run the results table shows), at ``row`` (default: its last)."""
        if record is not self.record:
            self.cross = None
            self.round_trip = None
            self.round_trip_error = None
            self.cross_runner.forget()
            self.rt_job.forget()
            self.rt_button.setEnabled(record is not None and getattr(record.scene, "motion", None) is not None)
            self.rt_label.setText(self.tr("Simulate the motion's own torques (rk4, the motion's dt) from its start and "
                                          "compare with the motion.") if self.rt_button.isEnabled() else
                                  self.tr("The scene has no motion: nothing to recover."))
        self.record = record
        self.inner = None
        self.inner_row = None
        if record is None or record.rows == 0 or record.scene is None:
            self.runner.forget()
            self.page.show_placeholder(self.placeholder())
            return
        self.row = record.rows - 1 if row is None else int(np.clip(row, 0, record.rows - 1))
        self.cross_label.setText(f"<span style='color:{MUTED}'>" + self.tr("checking the whole run…") + "</span>")
        self._cross_pending = True
        if self.isVisible():
            self._start_cross()
        self._schedule(now=True)

    def _start_cross(self):
        if self._cross_pending and self.record is not None:
            self._cross_pending = False
            record = self.record
            self.cross_runner.start(lambda token: _cross_job(record, token.should_cancel))

    def set_row(self, row: int) -> None:
        """The selected sample moved (results table row / playback frame)."""
        if self.record is None:
            return
        self.row = int(np.clip(row, 0, self.record.rows - 1))
        self._schedule()

    def _schedule(self, now: bool = False):
        if self.record is None:
            return
        if not self.isVisible():
            self._dirty = True  # computed when the view shows
            return
        if now:
            self._timer.stop()
            self._compute()
        elif not self._timer.isActive():
            self._timer.start()

    def showEvent(self, event):
        super().showEvent(event)
        self._start_cross()
        if self._dirty or (self.record is not None and self.inner_row != self.row):
            self._dirty = False
            QTimer.singleShot(0, self._compute)

    def _compute(self):
        if self.record is None:
            return
        self._dirty = False
        self.runner.submit(_inner_job, self.record, self.row, self.h_ikm.isChecked())

    def is_busy(self) -> bool:
        return self.runner.is_busy() or self.cross_runner.is_busy() or self._timer.isActive()

    # ---------------------------------------------------------------- results
    def _on_inner(self, result):
        row, inner = result
        self.inner, self.inner_row = inner, row
        rec = self.record
        self.header.setText(self.tr("Sample <b>%1</b> of %2 · <b>t = %3 s</b> · %4").replace("%1", str(row + 1))
                            .replace("%2", str(rec.rows)).replace("%3", f"{inner.t:.5g}").replace("%4", rec.short())
                            + f" <span style='color:{MUTED}'>"
                            + self.tr("(follows the results table and the playback)") + "</span>")
        self.matrices.set_inner(inner)
        self.page.show_content()
        self.computed.emit()

    def _on_inner_failed(self, message):
        self.page.show_placeholder(self.tr("The matrices could not be computed:\n%1").replace(
            "%1", message.strip().splitlines()[0]))
        self.computed.emit()

    def _on_cross(self, c):
        self.cross = c
        scale = float(np.max(np.abs(c.tau_ne), initial=0.0))
        ok = c.max_abs <= 1e-8 * max(scale, 1.0)  # N·m or N: rounding, not a difference of the methods
        verdict = ("<span style='color:#17692f'><b>" + self.tr("✓ agree") + "</b></span>" if ok else
                   "<span style='color:#a31d1d'><b>" + self.tr("✗ differ") + "</b></span>")
        unit = ""
        if self.record is not None:
            units = sorted({col.unit for col in self.record.table.columns if col.name.startswith("tau") and col.unit})
            unit = " " + " / ".join(unit_text(u) for u in units) if units else ""
        rel = self.tr("; %1 of max |τ|").replace("%1", num(c.max_rel, 2)) if scale > 1e-6 else ""
        self.cross_label.setText(
            self.tr("%1 to <b>%2</b> (largest |τ<sub>LE</sub> − τ<sub>NE</sub>|, joint %3 at t = %4 s%5) over all "
                    "%n sample(s). Mass matrices: max |D<sub>LE</sub> − D<sub>NE</sub>| = %6.", "", len(c.tau_le))
            .replace("%1", verdict).replace("%2", num(c.max_abs, 3) + unit).replace("%3", str(c.joint))
            .replace("%4", f"{c.t:.4g}").replace("%5", rel).replace("%6", num(c.max_abs_mass, 3)))

    # ---------------------------------------------------------------- round trip
    def compute_round_trip(self) -> bool:
        rec = self.record
        if rec is None or getattr(rec.scene, "motion", None) is None:
            return False
        self.round_trip = None
        self.round_trip_error = None
        self.rt_button.setEnabled(False)
        self.rt_label.setText(f"<span style='color:{MUTED}'>" + self.tr("simulating the motion's torques…") + "</span>")
        self.rt_job.submit_cancellable(_round_trips, rec.scene, rec.method or DEFAULT_METHOD)  # one still going is cancelled
        return True

    def cancel_round_trip(self) -> bool:
        """Stop the round trip going (within a chunk of its simulation); the view then says
        "cancelled". False when none is going."""
        return self.rt_job.cancel()

    def _on_round_trip_cancelled(self, _partial=None) -> None:
        self.rt_button.setEnabled(True)
        self.rt_label.setText(self.tr("Round trip cancelled. “Compute round trip” starts it again."))

    def _on_round_trip(self, result):
        rt, smooth = result
        self.round_trip = rt
        self.round_trip_smooth = smooth
        self.rt_button.setEnabled(True)
        unit = "rad"
        if self.record is not None and self.record.table is not None:
            try:
                unit = self.record.table.columns[self.record.table.index(f"q{rt.joint}")].unit or unit
            except KeyError:
                pass
        good = rt.status == "complete" and rt.max_error < 1e-3
        smooth_good = smooth is not None and smooth.status == "complete" and smooth.max_error < 1e-3
        colour = "#17692f" if good else ("#8a5a00" if smooth_good else "#a31d1d")
        per = ", ".join(num(v, 2) for v in rt.per_joint)
        unit = unit_text(unit)
        samples = rt.table.n_rows if rt.table is not None else 0
        error = self.tr("max |q<sub>sim</sub> − q<sub>motion</sub>| = %1 %2").replace("%1", num(rt.max_error, 3))
        text = (f"<span style='color:{colour}'><b>{error.replace('%2', unit)}</b></span> " + self.tr("(joint %1 at t = %2 s) — %n sample(s), rk4, dt = %3 s, %4.", "", samples)
                .replace("%1", str(rt.joint)).replace("%2", f"{rt.t_max:.4g}").replace("%3", f"{rt.dt:g}")
                .replace("%4", _status_text(rt.status))
                + f"<br><span style='color:{MUTED}'>" + self.tr("per joint: %1").replace("%1", per) + "</span>"
                + (f"<br>{rt.message}" if rt.message else ""))
        if smooth is not None:
            text += "<br>" + (self.tr("Without the drives' Coulomb friction: <b>%1 %2</b> (joint %3) — the rest is "
                                      "friction's switch at qd = 0, where the open-loop replay chatters, not the "
                                      "integration.").replace("%1", num(smooth.max_error, 3)).replace("%2", unit)
                              .replace("%3", str(smooth.joint)))
        self.rt_label.setText(text)

    def _on_round_trip_failed(self, message):
        self.round_trip_error = message
        self.rt_button.setEnabled(True)
        self.rt_label.setText("<span style='color:#a31d1d'>" + self.tr("The round trip failed: %1").replace(
            "%1", message.splitlines()[0]) + "</span>")


__all__ = ["MatrixView", "InnerWorkingsView"]
