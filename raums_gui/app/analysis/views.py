"""Engineering-analysis views of a run, each fed a :class:`RunRecord` and computing
with :mod:`raums_gui.analysis` in a worker thread (:class:`TaskRunner`), the result applied
on the GUI thread:

- :class:`TorqueTermsView` (``torqueTermsView``): per joint, the parts of τ — inertial D·qdd,
  velocity coupling h, gravity c, friction, external loads, rotor inertia — overlaid or stacked
  (their stack ends on τ), and a table of each term's peak per joint (``termsPeaks``);
- :class:`JointReactionsView` (``jointReactionsView``): the force and moment each joint carries
  (joint or world axes), per joint or the base, and the bearing-load peaks (``reactionsPeaks``);
- :class:`DriveSizingView` (``driveSizingView``): per joint, link or motor side, peak and RMS
  torque, peak speed, peak and mean power, energy, and pass/fail badges against the limits
  (``drivesTable``); the run over the drive's torque–speed envelope (``drivesScatter``);
  "Report…" (``drivesReportButton``: the signal ``reportRequested``);
- :class:`EnergyView` (``energyView``): kinetic, potential and total energy and the balance
  residual of a forward run, a warning banner (``energyWarning``) when the integrator gains (or
  loses) energy, and "Compare integrators" (``compareIntegratorsButton``): the scene's simulation
  rerun with other integrators and steps, overlaid, with a summary table (``integratorTable``);
  "Cancel" (``compareCancelButton``) stops it within a chunk of the simulation going, and the
  view says "cancelled" (``compare.state``).

Every plot has "Export…" in its context menu (that plot, as PNG or SVG); each view's "Export…"
button (``termsExport``, ``reactionsExport``, ``drivesExport``, ``energyExport``,
``compareExport``) writes the plots it shows, stacked — the file asked for with
:meth:`raums_gui.app.dialogs.service.Dialogs.export_plot`, written atomically
(:func:`raums_gui.app.analysis.base.export_plots`).

The views never change the table they are given (the analysis functions that add columns are
not used here: the results table shows the same object).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt, QTimer, Signal
from PySide6.QtGui import QBrush, QColor
from PySide6.QtWidgets import QComboBox, QPushButton, QWidget

from .base import (
    FAIL_FG, MUTED, VIEW_SIZE_HINT, CancellableJob, Page, Segmented, analysis_rows, banner, caption, cell,
    color, export_button, header_label, hbox, make_plot, make_table, num, pct, rich_label, sample_indices, set_banner,
    set_legend_columns, splitter, tint, vbox,
)
from ...dynamics import DEFAULT_METHOD
from ...model.robot import REVOLUTE
from ..threads.tasks import TaskRunner

TERM_NAMES = ("inertial", "coupling", "gravity", "friction", "loads", "rotor")
# plain "qdd" rather than q̈: the combining dots do not render in every font
TERM_DISPLAY = {"inertial": "inertial D·qdd", "coupling": "velocity coupling h", "gravity": "gravity c",
                "friction": "friction", "loads": "external loads −JᵀF", "rotor": "rotor inertia G²Jm·qdd"}
TERM_SHORT = {"inertial": "inertial", "coupling": "coupling", "gravity": "gravity", "friction": "friction",
              "loads": "loads", "rotor": "rotor"}
TERM_COLORS = {"inertial": "#1f77b4", "coupling": "#ff7f0e", "gravity": "#2ca02c", "friction": "#8c564b",
               "loads": "#9467bd", "rotor": "#17becf"}


def _joint_items(combo: QComboBox, names, extra=()) -> None:
    """Fill a joint selector ("1 · waist", …), keeping the chosen index where it still exists."""
    old = combo.currentIndex()
    combo.blockSignals(True)
    combo.clear()
    for j, name in enumerate(names):
        combo.addItem(f"Joint {j + 1} · {name}", j)
    for text, data in extra:
        combo.addItem(text, data)
    combo.setCurrentIndex(old if 0 <= old < combo.count() else 0)
    combo.blockSignals(False)


class _RunView(QWidget):
    """A view of one run: ``set_record`` starts the computation (``_job``, in the runner's
    thread), ``_apply`` shows its result. ``result`` is the last result applied."""

    placeholder_text = "Run a problem (F5) to see this analysis."
    computed = Signal()

    def __init__(self, name: str, parent=None):
        super().__init__(parent)
        self.setObjectName(name)
        self.record = None
        self.result = None
        self.error: Optional[str] = None
        self.runner = TaskRunner(name, self)
        self.runner.finished.connect(self._on_result)
        self.runner.failed.connect(self._on_failed)
        outer = vbox(self, margins=(4, 4, 4, 4), spacing=4)
        self.page = Page(self.placeholder_text)
        outer.addWidget(self.page, 1)
        self.body = vbox(self.page.content, margins=(0, 0, 0, 0), spacing=4)
        self.header = header_label(f"{name}Header")

    def sizeHint(self):
        return VIEW_SIZE_HINT

    def set_record(self, record) -> None:
        """Show the analysis of ``record`` (None: the placeholder)."""
        self.record = record
        if record is None or record.rows == 0 or record.scene is None:
            self.result = None
            self.runner.forget()
            self.page.show_placeholder(self.placeholder_text)
            return
        self.header.setText(record.describe() + f" <span style='color:{MUTED}'>— computing…</span>")
        self._submit()

    def _submit(self):
        self.runner.submit(*self._job_args())

    def _job_args(self) -> tuple:
        raise NotImplementedError

    def is_busy(self) -> bool:
        return self.runner.is_busy()

    def _on_result(self, result):
        self.result = result
        self.error = None
        if self.record is not None:
            self.header.setText(self.record.describe())
        self._apply(result)
        self.page.show_content()
        self.computed.emit()

    def _on_failed(self, message):
        self.error = message
        self.result = None
        self.page.show_placeholder(f"The analysis failed:\n{message.strip().splitlines()[0]}")
        self.computed.emit()

    def _apply(self, result) -> None:
        raise NotImplementedError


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


def _terms_job(record) -> TermsResult:
    from ...analysis import torque_terms
    from ...analysis._common import resolve, torque_unit

    src = resolve(record.scene)
    model = src.model
    k, t, q, qd, qdd, tau = analysis_rows(record.table, model.n)
    terms = torque_terms(src, t, q, qd, qdd, method=record.method or DEFAULT_METHOD)
    return TermsResult(t=t, tau=tau, terms=terms, names=tuple(model.link_names),
                       units=[torque_unit(model, j) for j in range(model.n)], stride=k)


class TorqueTermsView(_RunView):
    """What each part of τ is for, per joint (see the module docstring)."""

    placeholder_text = ("Run inverse dynamics (F5) to see what the drive torques are for: inertia, velocity "
                        "coupling, gravity, friction, loads and the motor rotors.")

    def __init__(self, parent=None):
        super().__init__("torqueTermsView", parent)
        self.mode = "overlaid"
        self.joint = 0
        self.curves: dict = {}  # term name -> PlotDataItem (overlaid: the term; stacked: the running sum)
        self.tau_curve = None
        self.joint_box = QComboBox()
        self.joint_box.setObjectName("termsJoint")
        self.joint_box.currentIndexChanged.connect(lambda i: self.set_joint(self.joint_box.currentData() or 0))
        self.mode_switch = Segmented([("overlaid", "Overlaid", "Each term as its own curve, with τ"),
                                      ("stacked", "Stacked", "The terms stacked on each other: the stack ends on τ")],
                                     "termsMode")
        self.mode_switch.changed.connect(self.set_mode)
        self.export_button = export_button("termsExport", lambda: [self.plot], "torque_terms")
        self.body.addLayout(hbox(self.header, self.joint_box, self.mode_switch, self.export_button, stretch_at=0))
        self.plot = make_plot("termsPlot", "τ [N·m]")
        right = QWidget()
        rl = vbox(right, margins=(0, 0, 0, 0), spacing=3)
        rl.addWidget(caption("Peak |term| per joint (largest in bold)"))
        self.peaks = make_table("termsPeaks", ["Joint", "τ"] + [TERM_SHORT[k] for k in TERM_NAMES])
        rl.addWidget(self.peaks, 1)
        self.note = caption("")
        rl.addWidget(self.note)
        self.body.addWidget(splitter(self.plot, right, stretch=(3, 2), sizes=(620, 480)), 1)

    def _job_args(self):
        return (_terms_job, self.record)

    def _apply(self, r: TermsResult):
        if r.stride > 1:
            self.header.setText(self.record.describe() + f" <span style='color:{MUTED}'>(1 sample in {r.stride})</span>")
        _joint_items(self.joint_box, r.names)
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
        noise = 1e-12 * max(max(peaks.values()), float(np.max(np.abs(r.tau[:, j]), initial=0.0)))
        return [k for k in TERM_NAMES if peaks[k] > noise]

    def _fill_peaks(self, r: TermsResult):
        n = len(r.names)
        self.peaks.setRowCount(n)
        unit_set = sorted(set(r.units))
        head = ["Joint", f"τ [{unit_set[0]}]" if len(unit_set) == 1 else "τ"]
        head += [TERM_SHORT[k] for k in TERM_NAMES]
        self.peaks.setHorizontalHeaderLabels(head)
        for c, k in enumerate(TERM_NAMES):
            self.peaks.horizontalHeaderItem(c + 2).setToolTip(TERM_DISPLAY[k])
            self.peaks.horizontalHeaderItem(c + 2).setForeground(QBrush(QColor(TERM_COLORS[k])))
        noise = 1e-12 * max(float(np.max(np.abs(r.tau), initial=0.0)), 1e-300)  # rounding noise shows as 0
        for j in range(n):
            u = r.units[j]
            self.peaks.setItem(j, 0, cell(f"{j + 1} · {r.names[j]}", align_left=True))
            tau = np.abs(r.tau[:, j])
            pk = float(tau.max()) if len(tau) else float("nan")
            self.peaks.setItem(j, 1, cell(num(pk if not pk <= noise else 0.0), f"max |τ{j + 1}| in {u}", bold=True,
                                          value=pk))
            peaks = {k: float(np.max(np.abs(r.terms[k][:, j]))) if len(tau) else 0.0 for k in TERM_NAMES}
            peaks = {k: (v if v > noise else 0.0) for k, v in peaks.items()}
            top = max(peaks, key=peaks.get)
            for c, k in enumerate(TERM_NAMES):
                v = peaks[k]
                i = int(np.argmax(np.abs(r.terms[k][:, j]))) if len(tau) else 0
                tip = f"{TERM_DISPLAY[k]}: max {num(v)} {u} at t = {r.t[i]:.4g} s" if v > 0 else f"{TERM_DISPLAY[k]}: zero"
                it = cell(num(v), tip, bold=(k == top and v > 0))
                if v == 0:
                    it.setForeground(QBrush(QColor("#a0aab2")))
                elif k == top:
                    it.setBackground(tint(TERM_COLORS[k], 0.72))
                self.peaks.setItem(j, c + 2, it)
        zero = [TERM_SHORT[k] for k in TERM_NAMES if not np.any(r.terms[k])]
        for c, k in enumerate(TERM_NAMES):  # a term the scene has no data for: no column
            self.peaks.setColumnHidden(c + 2, not np.any(r.terms[k]))
        self.note.setText(("Zero all along (the scene has no data for them): " + ", ".join(zero) + ".") if zero else "")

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
        pi.setLabel("left", f"τ{j + 1} [{r.units[j]}]")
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
                curve = pg.PlotDataItem(x, acc.copy(), pen=pg.mkPen(c.darker(115), width=1), name=TERM_DISPLAY[k])
                pi.addItem(curve)
                fill = QColor(c)
                fill.setAlpha(90)
                pi.addItem(pg.FillBetweenItem(below, curve, brush=pg.mkBrush(fill)))
                self.curves[k] = curve
                below = curve
        else:
            for k in shown:
                self.curves[k] = pw.plot(x, r.terms[k][idx, j], pen=pg.mkPen(TERM_COLORS[k], width=1.5), name=TERM_DISPLAY[k])
        self.tau_curve = pw.plot(x, r.tau[idx, j], pen=pg.mkPen((25, 30, 36), width=2.2,
                                 style=Qt.PenStyle.DashLine if self.mode == "stacked" else Qt.PenStyle.SolidLine),
                                 name=f"τ{j + 1} (drive)")
        pi.addItem(pg.InfiniteLine(0, angle=0, pen=pg.mkPen((150, 150, 150), width=0.8)), ignoreBounds=True)
        pi.enableAutoRange()


# --------------------------------------------------------------------------------------------
# joint reactions


def _reactions_job(record):
    from ...analysis import joint_reactions
    from ...analysis._common import resolve

    src = resolve(record.scene)
    k, t, q, qd, qdd, _ = analysis_rows(record.table, src.model.n)
    r = joint_reactions(src, t, q, qd, qdd)
    return r, tuple(src.model.link_names), r.peaks(), k


BASE = -1  # the selector's entry for the base


class JointReactionsView(_RunView):
    """Force and moment through each joint (see the module docstring)."""

    placeholder_text = "Run a problem (F5) to see the forces and moments the joints and the base carry."

    def __init__(self, parent=None):
        super().__init__("jointReactionsView", parent)
        self.joint = 0
        self.frame = "joint"
        self.curves: dict = {}
        self.joint_box = QComboBox()
        self.joint_box.setObjectName("reactionsJoint")
        self.joint_box.currentIndexChanged.connect(lambda i: self.set_joint(self.joint_box.currentData()))
        self.frame_switch = Segmented([("joint", "Joint frame", "Components in the joint's own frame (z = joint axis)"),
                                       ("world", "World frame", "Components in world axes")], "reactionsFrame")
        self.frame_switch.changed.connect(self.set_frame)
        self.export_button = export_button("reactionsExport", lambda: [self.force_plot, self.moment_plot],
                                           "joint_reactions")
        self.body.addLayout(hbox(self.header, self.joint_box, self.frame_switch, self.export_button, stretch_at=0))
        left = QWidget()
        ll = vbox(left, margins=(0, 0, 0, 0), spacing=2)
        self.what = caption("")
        ll.addWidget(self.what)
        self.force_plot = make_plot("reactionsForcePlot", "F [N]", bottom="")
        self.moment_plot = make_plot("reactionsMomentPlot", "M [N·m]")
        self.moment_plot.setXLink(self.force_plot)
        ll.addWidget(splitter(self.force_plot, self.moment_plot, vertical=True), 1)
        right = QWidget()
        rl = vbox(right, margins=(0, 0, 0, 0), spacing=3)
        self.base_label = rich_label("baseReaction", panel=True)
        rl.addWidget(self.base_label)
        rl.addWidget(caption("Peak bearing loads per joint (joint frame)"))
        self.peaks = make_table("reactionsPeaks", ["Joint", "axial F [N]", "radial F [N]", "bending M [N·m]",
                                                   "|F| [N]", "|M| [N·m]"])
        rl.addWidget(self.peaks, 1)
        self.body.addWidget(splitter(left, right, stretch=(3, 2), sizes=(640, 460)), 1)

    def _job_args(self):
        return (_reactions_job, self.record)

    def _apply(self, result):
        r, names, peaks, stride = result
        if stride > 1:
            self.header.setText(self.record.describe() + f" <span style='color:{MUTED}'>(1 sample in {stride})</span>")
        _joint_items(self.joint_box, names, extra=[("Base (what it exerts on link 1, world axes)", BASE)])
        if self.joint != BASE:
            self.joint = min(self.joint, len(names) - 1)
        self.peaks.setRowCount(len(names))
        keys = ("axial_force", "radial_force", "bending_moment", "force_magnitude", "moment_magnitude")
        scale = max([p[k] for p in peaks for k in keys if np.isfinite(p[k])], default=0.0)
        for j, p in enumerate(peaks):
            self.peaks.setItem(j, 0, cell(f"{j + 1} · {names[j]}", align_left=True))
            for c, key in enumerate(keys):
                v = p[key] if p[key] > 1e-12 * scale else 0.0  # rounding noise: 0
                self.peaks.setItem(j, c + 1, cell(num(v), f"at t = {p['t_' + key]:.4g} s" if v else "zero",
                                                  value=p[key]))
        Fw, Mw = r.force_world[:, 0, :], r.moment_world[:, 0, :]
        fm, mm = np.linalg.norm(Fw, axis=1), np.linalg.norm(Mw, axis=1)
        if len(r.t):
            i, k = int(np.argmax(fm)), int(np.argmax(mm))
            self.base_label.setText(
                f"<b>Base reaction</b> (base → link 1, world axes, about joint 1's origin; the mount carries the "
                f"opposite): peak |F| = <b>{num(fm[i])} N</b> at t = {r.t[i]:.3g} s, "
                f"peak |M| = <b>{num(mm[k])} N·m</b> at t = {r.t[k]:.3g} s; "
                f"F at t = 0: [{', '.join(num(v if abs(v) > 1e-12 * fm.max() else 0.0, 3) for v in Fw[0])}] N")
        self._draw()

    def set_joint(self, j) -> None:
        """A joint index (from 0) or :data:`BASE`."""
        self.joint = int(j) if j is not None else 0
        i = self.joint_box.findData(self.joint)
        if i >= 0 and self.joint_box.currentIndex() != i:
            self.joint_box.setCurrentIndex(i)
        self.frame_switch.setEnabled(self.joint != BASE)
        self._draw()

    def set_frame(self, frame: str) -> None:
        """"joint" or "world"."""
        self.frame = frame
        if self.frame_switch.value() != frame:
            self.frame_switch.set_value(frame)
        self._draw()

    def wrench(self) -> Optional[np.ndarray]:
        """(S, 6) Fx..Mz of the selection as drawn."""
        if self.result is None:
            return None
        r = self.result[0]
        j = 0 if self.joint == BASE else self.joint
        world = self.joint == BASE or self.frame == "world"
        w = r.wrench_world() if world else r.wrench_joint()
        return w[:, j, :]

    def _draw(self):
        self.force_plot.clear()
        self.moment_plot.clear()
        self.curves = {}
        if self.result is None:
            return
        r = self.result[0]
        w = self.wrench()
        idx = sample_indices(len(r.t))
        x = r.t[idx]
        world = self.joint == BASE or self.frame == "world"
        j = 0 if self.joint == BASE else self.joint
        axial = None if world else (5 if r.joint_type[j] == REVOLUTE else 2)
        for c, comp in enumerate(("Fx", "Fy", "Fz", "Mx", "My", "Mz")):
            pw = self.force_plot if c < 3 else self.moment_plot
            name = comp + (" (joint axis: the drive)" if c == axial else "")
            pen = pg.mkPen(color((0, 2, 3)[c % 3]), width=2.2 if c == axial else 1.4,
                           style=Qt.PenStyle.DashLine if c == axial else Qt.PenStyle.SolidLine)
            self.curves[comp] = pw.plot(x, w[idx, c], pen=pen, name=name)
        where = "world axes" if world else f"joint {j + 1}'s frame"
        who = "base → link 1" if self.joint == BASE else f"joint {j + 1}"
        self.what.setText(f"Force and moment through {who}, in {where} (moments about the joint's origin)")
        for pw in (self.force_plot, self.moment_plot):
            set_legend_columns(pw, 3)
            pw.getPlotItem().enableAutoRange()


# --------------------------------------------------------------------------------------------
# drive sizing


def _sizing_job(record, envelope):
    from ...analysis import drive_sizing
    from ...analysis._common import resolve

    return drive_sizing(resolve(record.scene), record.table, envelope=envelope)


def _badge(ok, margin, util=None) -> tuple[str, str]:
    """(text, kind) of a check."""
    if ok is None:
        return "no limit", "none"
    if util is not None:
        return (f"pass  {util:.2f}" if ok else f"fail  {util:.2f}"), ("pass" if ok else "fail")
    return (f"pass  {pct(margin)}" if ok else f"fail  {pct(margin)}"), ("pass" if ok else "fail")


class DriveSizingView(_RunView):
    """What each drive must deliver, against its limits (see the module docstring)."""

    placeholder_text = ("Run inverse dynamics (F5) to size the drives: peak and RMS torque, speed, power and "
                        "energy per joint, checked against the torque and speed limits.")
    reportRequested = Signal()

    # (key, header); the checks first, so that they show in a narrow dock too
    COLUMNS = (("joint", "Joint"), ("torque_ok", "Torque"), ("speed_ok", "Speed"), ("envelope_ok", "Envelope"),
               ("peak", "Peak τ"), ("rms", "RMS τ"), ("tlim", "τ limit"), ("speed", "Peak speed"),
               ("slim", "Speed limit"), ("power", "Peak power [W]"), ("mean", "Mean power [W]"),
               ("energy", "Energy [J]"), ("gear", "Gear G"))
    COL = {key: k for k, (key, _) in enumerate(COLUMNS)}
    MAX_TABLE_ROWS = 8  # more joints scroll

    def __init__(self, parent=None):
        super().__init__("driveSizingView", parent)
        self.side = "link"
        self.envelope = "rectangle"
        self.joint = 0
        self.side_switch = Segmented([("link", "Link side", "At the joint: τ and the joint speed (rad/s or m/s)"),
                                      ("motor", "Motor side", "At the motor, through the gear G: τ/G and G·speed")],
                                     "drivesSide")
        self.side_switch.changed.connect(self.set_side)
        self.envelope_box = QComboBox()
        self.envelope_box.setObjectName("drivesEnvelope")
        self.envelope_box.addItem("Rectangle", "rectangle")
        self.envelope_box.addItem("Motor line", "linear")
        self.envelope_box.setToolTip("The torque–speed envelope of the drives:\n"
                                     "Rectangle: |τ| ≤ τmax and |speed| ≤ speed max (the limits as given)\n"
                                     "Motor line: |τ| ≤ τmax·(1 − |speed|/speed max), a DC motor at constant voltage")
        self.envelope_box.currentIndexChanged.connect(lambda i: self.set_envelope(self.envelope_box.currentData()))
        self.report_button = QPushButton("Report…")
        self.report_button.setObjectName("drivesReportButton")
        self.report_button.setToolTip("Write the engineering report of the scene (HTML and CSV) into a folder")
        self.report_button.clicked.connect(self.reportRequested.emit)
        self.body.addLayout(hbox(self.header, self.side_switch, self.envelope_box, self.report_button, stretch_at=0))
        self.verdict = rich_label("drivesVerdict")
        self.body.addWidget(self.verdict)
        left = QWidget()
        ll = vbox(left, margins=(0, 0, 0, 0), spacing=4)
        self.table = make_table("drivesTable", [h for _, h in self.COLUMNS], min_height=50)
        self.table.itemSelectionChanged.connect(self._on_table_pick)
        ll.addWidget(self.table)
        self.details = rich_label("drivesDetails", panel=True)
        self.details.setAlignment(Qt.AlignmentFlag.AlignTop | Qt.AlignmentFlag.AlignLeft)
        ll.addWidget(self.details)
        ll.addStretch(1)
        right = QWidget()
        rl = vbox(right, margins=(0, 0, 0, 0), spacing=3)
        self.joint_box = QComboBox()
        self.joint_box.setObjectName("drivesJoint")
        self.joint_box.currentIndexChanged.connect(lambda i: self.set_joint(self.joint_box.currentData() or 0))
        self.scatter_caption = caption("Torque–speed points of the run over the drive's envelope")
        self.export_button = export_button("drivesExport", lambda: [self.scatter], "drive_sizing_torque_speed",
                                           "Write the torque–speed plot as a PNG image or an SVG drawing")
        rl.addLayout(hbox(self.scatter_caption, self.joint_box, self.export_button, stretch_at=0))
        self.scatter = make_plot("drivesScatter", "τ [N·m]", bottom="speed [rad/s]", legend_columns=3)
        rl.addWidget(self.scatter, 1)
        self.body.addWidget(splitter(left, right, stretch=(3, 2), sizes=(840, 560)), 1)
        self.report_label = rich_label("reportStatus")
        self.report_label.setOpenExternalLinks(True)
        self.report_label.setVisible(False)
        self.body.addWidget(self.report_label)

    @property
    def sizing(self):
        return self.result

    def _job_args(self):
        return (_sizing_job, self.record, self.envelope)

    def set_side(self, side: str) -> None:
        """"link" or "motor"."""
        self.side = side
        if self.side_switch.value() != side:
            self.side_switch.set_value(side)
        if self.result is not None:
            self._fill_table(self.result)
            self._draw()

    def set_envelope(self, kind: str) -> None:
        """"rectangle" or "linear" (recomputes)."""
        self.envelope = kind
        i = self.envelope_box.findData(kind)
        if self.envelope_box.currentIndex() != i:
            self.envelope_box.setCurrentIndex(i)
        if self.record is not None and self.record.rows:
            self._submit()

    def set_joint(self, j: int) -> None:
        self.joint = int(j)
        i = self.joint_box.findData(self.joint)
        if i >= 0 and self.joint_box.currentIndex() != i:
            self.joint_box.setCurrentIndex(i)
        self._show_details()
        self._draw()

    def set_report_status(self, html: str, kind: str = "ok") -> None:
        set_banner(self.report_label, html, kind)

    def _on_table_pick(self):
        rows = {i.row() for i in self.table.selectedItems()}
        if len(rows) == 1:
            self.set_joint(rows.pop())

    def _apply(self, s):
        _joint_items(self.joint_box, [j.name for j in s.joints])
        self.joint = min(self.joint, len(s.joints) - 1)
        self._fill_table(s)
        fails = s.failures()
        short = []
        for j in s.joints:
            if j.torque_ok is False:
                short.append(f"joint {j.joint} torque {num(j.peak_torque)} &gt; {num(j.torque_limit)} {j.torque_unit}")
            if j.speed_ok is False:
                short.append(f"joint {j.joint} speed {num(j.peak_speed)} &gt; {num(j.speed_limit)} {j.speed_unit}")
            if j.envelope_ok is False and j.torque_ok is not False and j.speed_ok is not False:
                short.append(f"joint {j.joint} leaves the envelope")
        if s.ok is None:
            text = "<span style='color:#6b7780'>No torque or speed limits in the scene's drives or joints: nothing to check.</span>"
        elif s.ok:
            text = "<span style='color:#17692f'><b>✓ Every drive is within its limits</b></span>"
        else:
            text = (f"<span style='color:#a31d1d'><b>✗ {len(fails)} check{'s' if len(fails) != 1 else ''} "
                    f"fail{'' if len(fails) != 1 else 's'}:</b> {'; '.join(short[:4])}{' …' if len(short) > 4 else ''}"
                    "</span>")
        text += (f" &nbsp; <span style='color:{MUTED}'>Whole arm: peak supply power {num(s.peak_total_power)} W, "
                 f"energy ∫|p| {num(s.energy_total_abs)} J in {num(s.duration)} s.</span>")
        self.verdict.setText(text)
        self.verdict.setToolTip("\n".join(fails + s.notes))
        self._show_details()
        self._draw()

    def _fit_table(self):
        """The table as tall as its rows (up to :data:`MAX_TABLE_ROWS`, and a scroll bar's room)."""
        t = self.table
        rows = min(t.rowCount(), self.MAX_TABLE_ROWS)
        h = (t.horizontalHeader().sizeHint().height() + rows * t.verticalHeader().defaultSectionSize()
             + 2 * t.frameWidth() + t.horizontalScrollBar().sizeHint().height() + 2)
        t.setFixedHeight(h)

    def _show_details(self):
        """Limits, their sources and the peaks' times of the selected joint, under the table."""
        s = self.result
        if s is None or not s.joints:
            self.details.setText("")
            return
        j = s.joints[self.joint]
        motor = self.side == "motor"

        def lim(v, unit, src):
            return f"{num(v)} {unit} <span style='color:{MUTED}'>({src})</span>" if np.isfinite(v) else "none given"

        rows = [f"<b>Joint {j.joint} · {j.name}</b> &nbsp; gear ratio G = {num(j.gear_ratio)}",
                f"torque limit: {lim(j.torque_limit, j.torque_unit, j.torque_limit_source)}"
                + (f" &nbsp;·&nbsp; at the motor {num(j.motor_torque_limit)} N·m" if motor and np.isfinite(j.torque_limit) else ""),
                f"speed limit: {lim(j.speed_limit, j.speed_unit, j.speed_limit_source)}"
                + (f" &nbsp;·&nbsp; at the motor {num(j.motor_speed_limit)} rad/s" if motor and np.isfinite(j.speed_limit) else ""),
                f"peak |τ| {num(j.peak_torque)} {j.torque_unit} at t = {j.t_peak_torque:.4g} s; "
                f"peak |speed| {num(j.peak_speed)} {j.speed_unit} at t = {j.t_peak_speed:.4g} s",
                f"power: peak motoring {num(j.peak_power)} W, peak braking {num(j.peak_regen_power)} W, "
                f"mean motoring {num(j.mean_power)} W; energy ∫|p| {num(j.energy_abs)} J, net {num(j.energy_net)} J"]
        self.details.setText("<br>".join(rows))

    def _fill_table(self, s):
        motor = self.side == "motor"
        joints = s.joints
        tu = ["N·m"] if motor else sorted({j.torque_unit for j in joints})
        su = ["rad/s"] if motor else sorted({j.speed_unit for j in joints})
        same_t, same_s = len(tu) == 1, len(su) == 1
        tsym, ssym, slabel = ("τm", "ωm", "ωm") if motor else ("τ", "speed", "Speed")
        C = self.COL
        head = [h for _, h in self.COLUMNS]
        head[C["peak"]] = f"Peak {tsym}" + (f" [{tu[0]}]" if same_t else "")
        head[C["rms"]] = f"RMS {tsym}" + (f" [{tu[0]}]" if same_t else "")
        head[C["tlim"]] = f"{tsym} limit" + (f" [{tu[0]}]" if same_t else "")
        head[C["speed"]] = f"Peak {ssym}" + (f" [{su[0]}]" if same_s else "")
        head[C["slim"]] = f"{slabel} limit" + (f" [{su[0]}]" if same_s else "")
        self.table.setHorizontalHeaderLabels(head)
        self.table.setRowCount(len(joints))
        for r, j in enumerate(joints):
            t_u = "" if same_t else f" {'N·m' if motor else j.torque_unit}"
            s_u = "" if same_s else f" {'rad/s' if motor else j.speed_unit}"
            if motor:
                pk, rms, spd = j.motor_peak_torque, j.motor_rms_torque, j.motor_peak_speed
                tlim, slim = j.motor_torque_limit, j.motor_speed_limit
            else:
                pk, rms, spd = j.peak_torque, j.rms_torque, j.peak_speed
                tlim, slim = j.torque_limit, j.speed_limit

            def put(key, item):
                self.table.setItem(r, C[key], item)

            put("joint", cell(f"{j.joint} · {j.name}", align_left=True))
            text, kind = _badge(j.torque_ok, j.torque_margin)
            put("torque_ok", cell(text, f"peak |τ| against the limit: {pct(j.torque_margin)} of the limit left"
                                  if j.torque_ok is not None else "no torque limit", badge=kind))
            text, kind = _badge(j.speed_ok, j.speed_margin)
            put("speed_ok", cell(text, f"peak |speed| against the limit: {pct(j.speed_margin)} of the limit left"
                                 if j.speed_ok is not None else "no speed limit", badge=kind))
            text, kind = _badge(j.envelope_ok, None, j.envelope_utilization if j.envelope_ok is not None else None)
            put("envelope_ok", cell(text, f"{s.envelope} envelope: largest utilization {num(j.envelope_utilization)} "
                                    "(fits when ≤ 1)", badge=kind))
            put("peak", cell(num(pk) + t_u, f"at t = {j.t_peak_torque:.4g} s", value=pk))
            put("rms", cell(num(rms) + t_u, value=rms))
            put("tlim", cell(num(tlim) + (t_u if np.isfinite(tlim) else ""), j.torque_limit_source or "no limit given",
                             value=tlim))
            put("speed", cell(num(spd) + s_u, f"at t = {j.t_peak_speed:.4g} s", value=spd))
            put("slim", cell(num(slim) + (s_u if np.isfinite(slim) else ""), j.speed_limit_source or "no limit given",
                             value=slim))
            put("power", cell(num(j.peak_power), f"peak braking (regenerative) power: {num(j.peak_regen_power)} W",
                              value=j.peak_power))
            put("mean", cell(num(j.mean_power), "time average of the motoring power max(p, 0)", value=j.mean_power))
            put("energy", cell(num(j.energy_abs), f"∫|p| dt; net ∫p dt = {num(j.energy_net)} J", value=j.energy_abs))
            put("gear", cell(num(j.gear_ratio), "gear ratio G (motor turns per joint turn)", value=j.gear_ratio))
        self._fit_table()

    def badges(self, column: str = "Torque") -> list:
        """The "pass"/"fail"/"none" of one badge column ("Torque", "Speed", "Envelope"), per joint."""
        c = self.COL[{"Torque": "torque_ok", "Speed": "speed_ok", "Envelope": "envelope_ok"}[column]]
        return [self.table.item(r, c).data(Qt.ItemDataRole.UserRole) for r in range(self.table.rowCount())]

    def value(self, row: int, key: str) -> float:
        """The number behind a cell ("peak", "rms", "speed", "tlim", …)."""
        return self.table.item(row, self.COL[key]).data(Qt.ItemDataRole.UserRole)

    def _draw(self):
        pw = self.scatter
        pw.clear()
        s = self.result
        if s is None or not s.torque_speed:
            return
        ts = s.torque_speed[self.joint]
        jd = s.joints[self.joint]
        if self.side == "motor" and ts.gear_ratio:
            ts = ts.motor()
            tu, su = "N·m", "rad/s"
        else:
            tu, su = jd.torque_unit, jd.speed_unit
        pi = pw.getPlotItem()
        pi.setLabel("left", f"{'τm' if self.side == 'motor' else 'τ'}{self.joint + 1} [{tu}]")
        pi.setLabel("bottom", f"{'ωm' if self.side == 'motor' else 'speed'}{self.joint + 1} [{su}]")
        tm, wm = ts.torque_limit, ts.speed_limit
        env_pen = pg.mkPen((163, 29, 29), width=1.6, style=Qt.PenStyle.DashLine)
        if np.isfinite(tm) and np.isfinite(wm):
            if s.envelope == "linear":
                xs = np.array([-wm, 0.0, wm])
                top, bottom = np.array([0.0, tm, 0.0]), np.array([0.0, -tm, 0.0])
            else:
                xs = np.array([-wm, wm])
                top, bottom = np.array([tm, tm]), np.array([-tm, -tm])
            c_top = pg.PlotDataItem(xs, top, pen=env_pen, name=f"{s.envelope} envelope")
            c_bot = pg.PlotDataItem(xs, bottom, pen=env_pen)
            pi.addItem(c_top)
            pi.addItem(c_bot)
            pi.addItem(pg.FillBetweenItem(c_top, c_bot, brush=pg.mkBrush(44, 160, 44, 28)))
            if s.envelope == "rectangle":
                for x in (-wm, wm):
                    pi.addItem(pg.PlotDataItem([x, x], [-tm, tm], pen=env_pen))
        else:
            for v in (tm,) if np.isfinite(tm) else ():
                for sign in (1, -1):
                    pi.addItem(pg.InfiniteLine(sign * v, angle=0, pen=env_pen))
            for v in (wm,) if np.isfinite(wm) else ():
                for sign in (1, -1):
                    pi.addItem(pg.InfiniteLine(sign * v, angle=90, pen=env_pen))
        idx = sample_indices(len(ts.speed))
        x, y = ts.speed[idx], ts.torque[idx]
        pw.plot(x, y, pen=pg.mkPen((31, 119, 180, 110), width=1))
        ax, ay = np.abs(x), np.abs(y)
        ut = ay / tm if np.isfinite(tm) else np.zeros_like(ay)
        uw = ax / wm if np.isfinite(wm) else np.zeros_like(ax)
        util = ut + uw if (s.envelope == "linear" and np.isfinite(tm) and np.isfinite(wm)) else np.maximum(ut, uw)
        out = util > 1.0 + 1e-12
        pw.plot(x[~out], y[~out], pen=None, symbol="o", symbolSize=4, symbolPen=None,
                symbolBrush=pg.mkBrush(31, 119, 180, 200), name="run (within)")
        if out.any():
            pw.plot(x[out], y[out], pen=None, symbol="o", symbolSize=5, symbolPen=None,
                    symbolBrush=pg.mkBrush(FAIL_FG), name="run (outside)")
        set_legend_columns(pw, 3)
        pi.enableAutoRange()


# --------------------------------------------------------------------------------------------
# energy and integrators


@dataclass
class EnergyResult:
    balance: object  # EnergyBalance
    warnings: list
    integrator: str
    dt: float
    names: tuple


def _energy_job(record) -> EnergyResult:
    from ...analysis import energy_balance
    from ...analysis._common import resolve

    src = resolve(record.scene)
    b = energy_balance(record.table, src)
    return EnergyResult(b, b.warnings(record.integrator, record.dt), record.integrator, record.dt,
                        tuple(src.model.link_names))


def _compare_job(scene, method, should_cancel=None, on_progress=None):
    from ...analysis import compare_integrators

    return compare_integrators(scene, method=method, should_cancel=should_cancel, on_progress=on_progress)


class EnergyView(_RunView):
    """Energy balance and integrator quality of a forward run (see the module docstring)."""

    placeholder_text = ("Run forward dynamics (F5) to see the energy of the simulation: kinetic, potential, "
                        "total, and how well the integrator keeps the balance.")

    def __init__(self, parent=None):
        super().__init__("energyView", parent)
        self.comparison = None
        self.compare_error: Optional[str] = None
        self.compare_joint = 0
        self.compare = CancellableJob("compare-integrators", "compareCancelButton", "Stop the integrator comparison", self)
        self.compare_runner, self.cancel_button = self.compare.runner, self.compare.button
        self.compare.finished.connect(self._on_comparison)
        self.compare.failed.connect(self._on_compare_failed)
        self.compare.cancelling.connect(lambda: self.compare_page.show_placeholder("Cancelling the comparison…"))
        self.compare.cancelled.connect(self._on_compare_cancelled)
        self._progress_timer = QTimer(self)
        self._progress_timer.setInterval(100)
        self._progress_timer.timeout.connect(self._show_compare_progress)
        self.compare_button = QPushButton("Compare integrators")
        self.compare_button.setObjectName("compareIntegratorsButton")
        self.compare_button.setToolTip("Rerun the simulation with euler, semi-implicit Euler and rk4, at dt and dt/2, "
                                       "against a fine rk4 reference (in the background)")
        self.compare_button.clicked.connect(lambda: self.compare_integrators())
        self.export_button = export_button("energyExport", lambda: [self.energy_plot, self.residual_plot], "energy",
                                           "Write the energy and residual plots as a PNG image or an SVG drawing")
        self.body.addLayout(hbox(self.header, self.export_button, self.compare_button, self.cancel_button, stretch_at=0))
        self.warning = banner("energyWarning")
        self.body.addWidget(self.warning)
        self.summary = rich_label("energySummary")
        self.body.addWidget(self.summary)
        self.energy_plot = make_plot("energyPlot", "E [J]", bottom="")
        self.residual_plot = make_plot("residualPlot", "residual [J]")
        self.residual_plot.setXLink(self.energy_plot)
        # the comparison
        self.compare_page = Page("“Compare integrators” reruns this simulation with the other integrators and a "
                                 "halved step, against a fine rk4 reference, and overlays the motions here.")
        self.compare_page.placeholder.setObjectName("comparePlaceholder")
        cl = vbox(self.compare_page.content, margins=(0, 0, 0, 0), spacing=3)
        self.compare_status = header_label("compareStatus")
        self.compare_joint_box = QComboBox()
        self.compare_joint_box.setObjectName("compareJoint")
        self.compare_joint_box.currentIndexChanged.connect(
            lambda i: self.set_compare_joint(self.compare_joint_box.currentData() or 0))
        self.compare_export_button = export_button(
            "compareExport", lambda: [self.compare_q_plot, self.compare_residual_plot], "integrators",
            "Write the comparison's motion and residual plots as a PNG image or an SVG drawing")
        cl.addLayout(hbox(self.compare_status, self.compare_joint_box, self.compare_export_button, stretch_at=0))
        self.compare_q_plot = make_plot("compareQPlot", "q [rad]")
        self.compare_residual_plot = make_plot("compareResidualPlot", "residual [J]", legend=False)
        self.compare_residual_plot.setXLink(self.compare_q_plot)
        self.compare_table = make_table("integratorTable", ["Run", "Status", "Samples", "max |Δq| vs ref.", "Joint",
                                                            "Final residual [J]", "Relative", "Verdict", "Time [s]"])
        cl.addWidget(splitter(splitter(self.compare_q_plot, self.compare_residual_plot), self.compare_table,
                              vertical=True, sizes=(3, 2)), 1)
        left = splitter(self.energy_plot, self.residual_plot, vertical=True)
        self.body.addWidget(splitter(left, self.compare_page, stretch=(2, 3), sizes=(420, 780)), 1)

    @property
    def balance(self):
        return None if self.result is None else self.result.balance

    def warning_shown(self) -> bool:
        return not self.warning.isHidden()

    def _job_args(self):
        return (_energy_job, self.record)

    def set_record(self, record) -> None:
        if record is not self.record:
            self.comparison = None
            self.compare.drop()
            self._progress_timer.stop()
            self.compare_page.show_placeholder()
            self.compare_button.setEnabled(record is not None)
        super().set_record(record)

    def _apply(self, r: EnergyResult):
        b = r.balance
        _joint_items(self.compare_joint_box, r.names)
        if r.warnings:
            gain = b.verdict == "gains energy"
            k = int(np.argmax(np.abs(b.residual)))
            what = f"the {r.integrator} integrator" if r.integrator else "the integrator"
            step = f" at dt = {r.dt:g} s" if np.isfinite(r.dt) else ""
            size = (f"{b.residual[k]:+.4g} J by t = {b.t[k]:.3g} s, {100 * b.relative_residual:.3g} % of the energy "
                    f"scale {b.scale:.4g} J")
            if gain:
                text = (f"<b>⚠ Energy gain: {what}{step} creates energy</b> ({size}). The motion is not to be "
                        f"trusted: use a smaller step (halve dt and compare) or the <b>rk4</b> integrator — "
                        f"“Compare integrators” shows both.")
            else:
                why = " — the joint-limit stops take energy" if b.limit_samples else ""
                text = (f"<b>⚠ Energy loss: {what}{step} loses energy</b> ({size}){why}. If unexpected, use a "
                        f"smaller step or the <b>rk4</b> integrator.")
            set_banner(self.warning, text, "warning")
        else:
            set_banner(self.warning, "")
        k = int(np.argmax(np.abs(b.residual))) if len(b.residual) else 0
        colour = {"balanced": "#17692f", "gains energy": "#a31d1d", "loses energy": "#8a5a00"}[b.verdict]
        self.summary.setText(
            f"<span style='color:{colour}'><b>{b.verdict}</b></span> &nbsp; max |residual| = <b>{num(b.max_abs_residual)} J</b>"
            f" at t = {b.t[k]:.4g} s, {num(100 * b.relative_residual, 3)} % of the energy scale {num(b.scale)} J "
            f"(tolerance {num(100 * b.tolerance, 2)} %); final residual {num(b.final_residual)} J"
            + (f"; {b.limit_samples} samples at a joint limit" if b.limit_samples else ""))
        self._draw_energy(b)

    def _draw_energy(self, b):
        idx = sample_indices(len(b.t))
        x = b.t[idx]
        ep, rp = self.energy_plot, self.residual_plot
        ep.clear()
        rp.clear()
        set_legend_columns(ep, 4)
        ep.plot(x, b.kinetic[idx], pen=pg.mkPen(color(3), width=1.5), name="kinetic")
        ep.plot(x, b.potential[idx], pen=pg.mkPen(color(0), width=1.5), name="potential")
        ep.plot(x, b.total[idx], pen=pg.mkPen((30, 30, 30), width=2.2), name="total E")
        ep.plot(x, (b.total[0] + b.work)[idx], pen=pg.mkPen((30, 30, 30), width=1, style=Qt.PenStyle.DotLine),
                name="E(0) + work in")
        bad = b.verdict != "balanced"
        rp.plot(x, b.residual[idx], pen=pg.mkPen((163, 29, 29) if bad else (44, 130, 60), width=1.8),
                fillLevel=0.0, brush=pg.mkBrush((214, 39, 40, 40) if bad else (44, 160, 44, 35)),
                name="E − E(0) − ∫(q̇·τ − friction + loads) dt".replace("q̇", "qd"))
        rp.getPlotItem().addItem(pg.InfiniteLine(0, angle=0, pen=pg.mkPen((150, 150, 150), width=0.8)), ignoreBounds=True)
        for pw in (ep, rp):
            pw.getPlotItem().enableAutoRange()

    # ---------------------------------------------------------------- comparison
    def compare_integrators(self, scene=None, method: Optional[str] = None) -> bool:
        """Rerun the record's simulation (or ``scene``'s) with other integrators, in the background
        (:meth:`cancel_comparison` stops it)."""
        rec = self.record
        scene = scene if scene is not None else (rec.scene if rec is not None else None)
        if scene is None or getattr(scene, "simulation", None) is None:
            self.compare_page.show_placeholder("Comparing integrators needs a scene with a simulation: run forward "
                                               "dynamics first.")
            return False
        method = method or (rec.method if rec is not None else DEFAULT_METHOD)
        self.comparison = None
        self.compare_error = None
        self.compare_button.setEnabled(False)
        self.compare_page.show_placeholder("Comparing integrators… (reruns of the simulation in the background)")
        self.compare.start(_compare_job, scene, method)  # one still going is cancelled
        self._progress_timer.start()
        return True

    def comparing(self) -> bool:
        return self.compare.is_busy()

    def cancel_comparison(self) -> bool:
        """Stop the comparison going (within a chunk of the simulation running, ~1/30 s); the view
        then says "cancelled". False when none is going."""
        return self.compare.cancel()

    def _show_compare_progress(self) -> None:
        token = self.compare.token
        if self.compare.state == "running" and token is not None and token.text:
            self.compare_page.show_placeholder(f"Comparing integrators… {100 * token.fraction:.0f} % — running "
                                               f"{token.text} (in the background)")

    def _compare_ended(self) -> None:
        self._progress_timer.stop()
        self.compare_button.setEnabled(True)

    def _on_compare_cancelled(self) -> None:
        self._compare_ended()
        self.compare_page.show_placeholder("Comparison cancelled. “Compare integrators” starts it again.")

    def _on_comparison(self, comp):
        self.comparison = comp
        self._compare_ended()
        ok = [r for r in comp.runs if r.status == "complete"]
        self.compare_status.setText(f"<b>{len(comp.runs)} runs</b> against the reference <b>{comp.reference}</b>"
                                    + (f" — <span style='color:#a31d1d'>{len(comp.runs) - len(ok)} failed</span>"
                                       if len(ok) < len(comp.runs) else ""))
        rows = comp.summary()
        self.compare_table.setRowCount(len(rows))
        for k, r in enumerate(rows):
            ref = r["label"] == comp.reference
            self.compare_table.setItem(k, 0, cell(r["label"] + ("  (reference)" if ref else ""), align_left=True, bold=ref))
            self.compare_table.setItem(k, 1, cell(r["status"], r["message"], align_left=True))
            self.compare_table.setItem(k, 2, cell(str(r["samples"])))
            self.compare_table.setItem(k, 3, cell(num(r["max_dq"]), "rad or m", value=r["max_dq"]))
            self.compare_table.setItem(k, 4, cell(str(r["max_dq_joint"] or "—")))
            self.compare_table.setItem(k, 5, cell(num(r["final_residual"]), value=r["final_residual"]))
            self.compare_table.setItem(k, 6, cell(pct(r["relative_residual"]) if r["relative_residual"] >= 0.01
                                                  else num(100 * r["relative_residual"], 2) + " %", value=r["relative_residual"]))
            verdict = r["verdict"]
            kind = "pass" if verdict == "balanced" else ("fail" if verdict in ("gains energy", "failed") else "none")
            self.compare_table.setItem(k, 7, cell(verdict, badge=kind))
            self.compare_table.setItem(k, 8, cell(num(r["seconds"], 2)))
        self.compare_page.show_content()
        self._draw_comparison()

    def _on_compare_failed(self, message):
        self.compare_error = message
        self._compare_ended()
        self.compare_page.show_placeholder(f"The comparison failed:\n{message.strip().splitlines()[0]}")

    def set_compare_joint(self, j: int) -> None:
        self.compare_joint = int(j)
        i = self.compare_joint_box.findData(self.compare_joint)
        if i >= 0 and self.compare_joint_box.currentIndex() != i:
            self.compare_joint_box.setCurrentIndex(i)
        self._draw_comparison()

    def _draw_comparison(self):
        qp, rp = self.compare_q_plot, self.compare_residual_plot
        qp.clear()
        rp.clear()
        comp = self.comparison
        if comp is None:
            return
        j = self.compare_joint
        set_legend_columns(qp, 3)  # the residual plot uses the same colours
        unit = "rad"
        for k, r in enumerate(comp.runs):
            if r.table is None or r.table.n_rows == 0:
                continue
            ref = r.label == comp.reference
            pen = pg.mkPen((20, 20, 20), width=2.4, style=Qt.PenStyle.DashLine) if ref else pg.mkPen(color(k), width=1.4)
            t = r.table.column("t")
            idx = sample_indices(len(t))
            name = f"q{j + 1}"
            unit = r.table.columns[r.table.index(name)].unit or unit
            qp.plot(t[idx], r.table.column(name)[idx], pen=pen, name=r.label)
            if r.balance is not None:
                bi = sample_indices(len(r.balance.t))
                rp.plot(r.balance.t[bi], r.balance.residual[bi], pen=pen, name=r.label)
        qp.getPlotItem().setLabel("left", f"q{j + 1} [{unit}]")
        for pw in (qp, rp):
            pw.getPlotItem().enableAutoRange()


__all__ = ["TorqueTermsView", "JointReactionsView", "DriveSizingView", "EnergyView", "TERM_DISPLAY", "TERM_NAMES"]
