"""The torque-terms view (``torqueTermsView``): per joint, the parts of τ — inertial D·qdd,
velocity coupling h, gravity c, friction, external loads, rotor inertia — overlaid or stacked
(their stack ends on τ), and a table of each term's peak per joint (``termsPeaks``); "Export…"
(``termsExport``) writes the plot. The terms are computed off the GUI thread
(:func:`raums_gui.analysis.torque_terms`) on the run's table, never changed.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt
from PySide6.QtGui import QBrush, QColor
from PySide6.QtWidgets import QComboBox, QWidget

from ...analysis.numbers import is_noise
from ...dynamics import DEFAULT_METHOD
from .base import (
    RunView, Segmented, analysis_rows, caption, cell, export_button, hbox, joint_items, make_plot,
    make_table, num, sample_indices, set_legend_columns, splitter, stride_note, tint, vbox,
)
from ..widgets.units import unit_text

TERM_NAMES = ("inertial", "coupling", "gravity", "friction", "loads", "rotor")
# plain "qdd" rather than q̈: the combining dots do not render in every font
TERM_DISPLAY = {"inertial": QT_TRANSLATE_NOOP("TorqueTerms", "inertial D·qdd"),
                "coupling": QT_TRANSLATE_NOOP("TorqueTerms", "velocity coupling h"),
                "gravity": QT_TRANSLATE_NOOP("TorqueTerms", "gravity c"),
                "friction": QT_TRANSLATE_NOOP("TorqueTerms", "friction"),
                "loads": QT_TRANSLATE_NOOP("TorqueTerms", "external loads −JᵀF"),
                "rotor": QT_TRANSLATE_NOOP("TorqueTerms", "rotor inertia G²Jm·qdd")}
TERM_SHORT = {"inertial": QT_TRANSLATE_NOOP("TorqueTerms", "inertial"),
              "coupling": QT_TRANSLATE_NOOP("TorqueTerms", "coupling"),
              "gravity": QT_TRANSLATE_NOOP("TorqueTerms", "gravity"),
              "friction": QT_TRANSLATE_NOOP("TorqueTerms", "friction"),
              "loads": QT_TRANSLATE_NOOP("TorqueTerms", "loads"),
              "rotor": QT_TRANSLATE_NOOP("TorqueTerms", "rotor")}
TERM_COLORS = {"inertial": "#1f77b4", "coupling": "#ff7f0e", "gravity": "#2ca02c", "friction": "#8c564b",
               "loads": "#9467bd", "rotor": "#17becf"}




def term_display(k: str) -> str:
    """A term's long name ("velocity coupling h") in the installed language."""
    return QCoreApplication.translate("TorqueTerms", TERM_DISPLAY[k])


def term_short(k: str) -> str:
    """A term's column header ("coupling") in the installed language."""
    return QCoreApplication.translate("TorqueTerms", TERM_SHORT[k])

# --------------------------------------------------------------------------------------------
# torque terms


@dataclass
class TermsResult:
    t: np.ndarray
    tau: np.ndarray  # (S, n)
    terms: dict  # name -> (S, n)
    names: tuple
    units: list
    stride: int = 1  # every stride-th row of the run (long runs)


def _terms_job(record, should_cancel=None, on_progress=None) -> TermsResult:
    from ...analysis import torque_terms
    from ...analysis._common import resolve, torque_unit

    src = resolve(record.scene)
    model = src.model
    k, t, q, qd, qdd, tau = analysis_rows(record.table, model.n)
    terms = torque_terms(src, t, q, qd, qdd, method=record.method or DEFAULT_METHOD, should_cancel=should_cancel,
                         on_progress=on_progress)
    return TermsResult(t=t, tau=tau, terms=terms, names=tuple(model.link_names),
                       units=[torque_unit(model, j) for j in range(model.n)], stride=k)


class TorqueTermsView(RunView):
    """What each part of τ is for, per joint (see the module docstring)."""

    follows = "inverse-dynamics"

    polls_cancel = True
    placeholder_text = QT_TRANSLATE_NOOP("AnalysisViews", "Run inverse dynamics (F5) to see what the drive torques are "
                                         "for: inertia, velocity coupling, gravity, friction, loads and the motor rotors.")

    def __init__(self, parent=None):
        super().__init__("torqueTermsView", parent)
        self.mode = "overlaid"
        self.joint = 0
        self.curves: dict = {}  # term name -> PlotDataItem (overlaid: the term; stacked: the running sum)
        self.tau_curve = None
        self.joint_box = QComboBox()
        self.joint_box.setObjectName("termsJoint")
        self.joint_box.currentIndexChanged.connect(lambda i: self.set_joint(self.joint_box.currentData() or 0))
        self.mode_switch = Segmented([("overlaid", self.tr("Overlaid"), self.tr("Each term as its own curve, with τ")),
                                      ("stacked", self.tr("Stacked"),
                                       self.tr("The terms stacked on each other: the stack ends on τ"))], "termsMode")
        self.mode_switch.changed.connect(self.set_mode)
        self.export_button = export_button("termsExport", lambda: [self.plot], "torque_terms",
                                           self.tr("Write the torque-terms plot as a PNG image or an SVG drawing"))
        self.body.addLayout(hbox(self.header, self.joint_box, self.mode_switch, self.export_button, stretch_at=0))
        self.plot = make_plot("termsPlot", f"τ [{unit_text('N·m')}]")
        right = QWidget()
        rl = vbox(right, margins=(0, 0, 0, 0), spacing=3)
        rl.addWidget(caption(self.tr("Peak |term| per joint (largest in bold)")))
        self.peaks = make_table("termsPeaks", [self.tr("Joint"), "τ"] + [term_short(k) for k in TERM_NAMES])
        rl.addWidget(self.peaks, 1)
        self.note = caption("")
        rl.addWidget(self.note)
        self.body.addWidget(splitter(self.plot, right, stretch=(3, 2), sizes=(620, 480)), 1)

    def _job_args(self):
        return (_terms_job, self.record)

    def _apply(self, r: TermsResult):
        if r.stride > 1:
            self.header.setText(self.describe(self.record) + stride_note(r.stride))
        joint_items(self.joint_box, r.names)
        self.joint = min(self.joint, len(r.names) - 1)
        self._fill_peaks(r)
        self._draw()

    def set_joint(self, j: int) -> None:
        self.joint = int(j)
        if self.joint_box.currentData() != j:
            self.joint_box.setCurrentIndex(self.joint_box.findData(j))
        self._draw()

    def set_mode(self, mode: str) -> None:
        """"overlaid" or "stacked"."""
        self.mode = mode
        if self.mode_switch.value() != mode:
            self.mode_switch.set_value(mode)
        self._draw()

    def shown_terms(self) -> list[str]:
        """The terms drawn for the current joint: those not zero (or rounding noise) all along."""
        r = self.result
        if r is None:
            return []
        j = self.joint
        peaks = {k: float(np.max(np.abs(r.terms[k][:, j]), initial=0.0)) for k in TERM_NAMES}
        scale = max(max(peaks.values()), float(np.max(np.abs(r.tau[:, j]), initial=0.0)))
        return [k for k in TERM_NAMES if not is_noise(peaks[k], scale)]

    def _fill_peaks(self, r: TermsResult):
        n = len(r.names)
        self.peaks.setRowCount(n)
        unit_set = sorted(set(r.units))
        head = [self.tr("Joint"), f"τ [{unit_text(unit_set[0])}]" if len(unit_set) == 1 else "τ"]
        head += [term_short(k) for k in TERM_NAMES]
        self.peaks.setHorizontalHeaderLabels(head)
        for c, k in enumerate(TERM_NAMES):
            self.peaks.horizontalHeaderItem(c + 2).setToolTip(term_display(k))
            self.peaks.horizontalHeaderItem(c + 2).setForeground(QBrush(QColor(TERM_COLORS[k])))
        scale = float(np.max(np.abs(r.tau), initial=0.0))  # rounding noise beside it shows as 0
        for j in range(n):
            u = unit_text(r.units[j])
            self.peaks.setItem(j, 0, cell(f"{j + 1} · {r.names[j]}", align_left=True))
            tau = np.abs(r.tau[:, j])
            pk = float(tau.max()) if len(tau) else float("nan")
            self.peaks.setItem(j, 1, cell(num(pk, scale=scale),
                                          self.tr("max |τ%1| in %2").replace("%1", str(j + 1)).replace("%2", u),
                                          bold=True, value=pk))
            peaks = {k: float(np.max(np.abs(r.terms[k][:, j]))) if len(tau) else 0.0 for k in TERM_NAMES}
            peaks = {k: (0.0 if is_noise(v, scale) else v) for k, v in peaks.items()}
            top = max(peaks, key=peaks.get)
            for c, k in enumerate(TERM_NAMES):
                v = peaks[k]
                i = int(np.argmax(np.abs(r.terms[k][:, j]))) if len(tau) else 0
                tip = (self.tr("%1: max %2 %3 at t = %4 s").replace("%1", term_display(k)).replace("%2", num(v))
                       .replace("%3", u).replace("%4", f"{r.t[i]:.4g}") if v > 0
                       else self.tr("%1: zero").replace("%1", term_display(k)))
                it = cell(num(v), tip, bold=(k == top and v > 0))
                if v == 0:
                    it.setForeground(QBrush(QColor("#a0aab2")))
                elif k == top:
                    it.setBackground(tint(TERM_COLORS[k], 0.72))
                self.peaks.setItem(j, c + 2, it)
        zero = [term_short(k) for k in TERM_NAMES if not np.any(r.terms[k])]
        for c, k in enumerate(TERM_NAMES):  # a term the scene has no data for: no column
            self.peaks.setColumnHidden(c + 2, not np.any(r.terms[k]))
        self.note.setText(self.tr("Zero all along (the scene has no data for them): %1.").replace("%1", ", ".join(zero))
                          if zero else "")

    def _draw(self):
        pw = self.plot
        pw.clear()
        self.curves = {}
        self.tau_curve = None
        r = self.result
        if r is None:
            return
        j = self.joint
        pi = pw.getPlotItem()
        pi.setLabel("left", f"τ{j + 1} [{unit_text(r.units[j])}]")
        idx = sample_indices(len(r.t))
        x = r.t[idx]
        shown = self.shown_terms()
        set_legend_columns(pw, len(shown) + 1)
        if self.mode == "stacked":
            base = pg.PlotDataItem(x, np.zeros_like(x), pen=pg.mkPen(None))
            pi.addItem(base)
            below = base
            acc = np.zeros_like(x)
            for k in shown:
                acc = acc + r.terms[k][idx, j]
                c = QColor(TERM_COLORS[k])
                curve = pg.PlotDataItem(x, acc.copy(), pen=pg.mkPen(c.darker(115), width=1), name=term_display(k))
                pi.addItem(curve)
                fill = QColor(c)
                fill.setAlpha(90)
                pi.addItem(pg.FillBetweenItem(below, curve, brush=pg.mkBrush(fill)))
                self.curves[k] = curve
                below = curve
        else:
            for k in shown:
                self.curves[k] = pw.plot(x, r.terms[k][idx, j], pen=pg.mkPen(TERM_COLORS[k], width=1.5),
                                         name=term_display(k))
        self.tau_curve = pw.plot(x, r.tau[idx, j], pen=pg.mkPen((25, 30, 36), width=2.2,
                                 style=Qt.PenStyle.DashLine if self.mode == "stacked" else Qt.PenStyle.SolidLine),
                                 name=self.tr("τ%1 (drive)").replace("%1", str(j + 1)))
        pi.addItem(pg.InfiniteLine(0, angle=0, pen=pg.mkPen((150, 150, 150), width=0.8)), ignoreBounds=True)
        pi.enableAutoRange()


__all__ = ["TorqueTermsView", "TermsResult", "TERM_DISPLAY", "TERM_NAMES", "TERM_COLORS"]
