"""The drive-sizing view (``driveSizingView``): per joint, link or motor side, peak and RMS
torque, peak speed, peak and mean power, energy, and pass/fail badges against the limits
(``drivesTable``); the run over the drive's torque–speed envelope (``drivesScatter``);
"Report…" (``drivesReportButton``: the signal ``reportRequested``); "Export…" (``drivesExport``).
Computed off the GUI thread (:func:`raums_gui.analysis.drive_sizing`).
"""
from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt, Signal
from PySide6.QtWidgets import QComboBox, QPushButton, QWidget

from ...analysis.numbers import column_scale
from .base import (
    FAIL_FG, MUTED, RunView, Segmented, caption, cell, export_button, hbox, joint_items, make_plot,
    make_table, num, pct, rich_label, sample_indices, set_banner, set_legend_columns, splitter, vbox,
)
from ..widgets.units import unit_text

# --------------------------------------------------------------------------------------------
# drive sizing


def _sizing_job(record, envelope):
    from ...analysis import drive_sizing
    from ...analysis._common import resolve

    return drive_sizing(resolve(record.scene), record.table, envelope=envelope)


def _badge(ok, margin, util=None) -> tuple[str, str]:
    """(text, kind) of a check."""
    if ok is None:
        return QCoreApplication.translate("DriveSizingView", "no limit"), "none"
    value = f"{util:.2f}" if util is not None else pct(margin)
    text = (QCoreApplication.translate("DriveSizingView", "pass  %1") if ok
            else QCoreApplication.translate("DriveSizingView", "fail  %1"))
    return text.replace("%1", value), ("pass" if ok else "fail")


ENVELOPES = {"rectangle": QT_TRANSLATE_NOOP("DriveSizingView", "rectangle envelope"),
             "linear": QT_TRANSLATE_NOOP("DriveSizingView", "linear envelope")}


def source_text(source: str) -> str:
    """Where a limit comes from ("drive torque_limit & joint limits.effort") in the installed
    language (the scene's keys stay as they are)."""
    parts = []
    for p in source.split(" & "):
        if p.startswith("drive "):
            p = QCoreApplication.translate("DriveSizingView", "drive %1").replace("%1", p[6:])
        elif p.startswith("joint "):
            p = QCoreApplication.translate("DriveSizingView", "joint %1").replace("%1", p[6:])
        parts.append(p)
    return " & ".join(parts)


NOTES = {"linear envelope: torque_limit read as stall torque, velocity_limit as no-load speed":
         QT_TRANSLATE_NOOP("DriveSizingView",
                           "linear envelope: torque_limit read as stall torque, velocity_limit as no-load speed")}


def envelope_name(kind: str) -> str:
    """"rectangle envelope" / "linear envelope" in the installed language."""
    return QCoreApplication.translate("DriveSizingView", ENVELOPES[kind]) if kind in ENVELOPES else kind


class DriveSizingView(RunView):
    """What each drive must deliver, against its limits (see the module docstring)."""

    follows = "inverse-dynamics"

    placeholder_text = QT_TRANSLATE_NOOP("AnalysisViews", "Run inverse dynamics (F5) to size the drives: peak and RMS "
                                         "torque, speed, power and energy per joint, checked against the torque and "
                                         "speed limits.")
    reportRequested = Signal()

    # (key, header); the checks first, so that they show in a narrow dock too
    COLUMNS = (("joint", QT_TRANSLATE_NOOP("DriveSizingView", "Joint")),
               ("torque_ok", QT_TRANSLATE_NOOP("DriveSizingView", "Torque")),
               ("speed_ok", QT_TRANSLATE_NOOP("DriveSizingView", "Speed")),
               ("envelope_ok", QT_TRANSLATE_NOOP("DriveSizingView", "Envelope")),
               ("peak", ""), ("rms", ""), ("tlim", ""), ("speed", ""), ("slim", ""),  # with the units: _fill_table
               ("power", QT_TRANSLATE_NOOP("DriveSizingView", "Peak power [%1]")),
               ("mean", QT_TRANSLATE_NOOP("DriveSizingView", "Mean power [%1]")),
               ("energy", QT_TRANSLATE_NOOP("DriveSizingView", "Energy [%1]")),
               ("gear", QT_TRANSLATE_NOOP("DriveSizingView", "Gear G")))
    COL = {key: k for k, (key, _) in enumerate(COLUMNS)}
    MAX_TABLE_ROWS = 8  # more joints scroll

    def __init__(self, parent=None):
        super().__init__("driveSizingView", parent)
        self.side = "link"
        self.envelope = "rectangle"
        self.joint = 0
        self.side_switch = Segmented([("link", self.tr("Link side"),
                                       self.tr("At the joint: τ and the joint speed (rad/s or m/s)")),
                                      ("motor", self.tr("Motor side"),
                                       self.tr("At the motor, through the gear G: τ/G and G·speed"))], "drivesSide")
        self.side_switch.changed.connect(self.set_side)
        self.envelope_box = QComboBox()
        self.envelope_box.setObjectName("drivesEnvelope")
        self.envelope_box.addItem(self.tr("Rectangle"), "rectangle")
        self.envelope_box.addItem(self.tr("Motor line"), "linear")
        self.envelope_box.setToolTip(self.tr("The torque–speed envelope of the drives:\n"
                                             "Rectangle: |τ| ≤ τmax and |speed| ≤ speed max (the limits as given)\n"
                                             "Motor line: |τ| ≤ τmax·(1 − |speed|/speed max), a DC motor at constant "
                                             "voltage"))
        self.envelope_box.currentIndexChanged.connect(lambda i: self.set_envelope(self.envelope_box.currentData()))
        self.report_button = QPushButton(self.tr("Report…"))
        self.report_button.setObjectName("drivesReportButton")
        self.report_button.setToolTip(self.tr("Write the engineering report of the scene (HTML and CSV) into a folder"))
        self.report_button.clicked.connect(self.reportRequested.emit)
        self.body.addLayout(hbox(self.header, self.side_switch, self.envelope_box, self.report_button, stretch_at=0))
        self.verdict = rich_label("drivesVerdict")
        self.body.addWidget(self.verdict)
        left = QWidget()
        ll = vbox(left, margins=(0, 0, 0, 0), spacing=4)
        self.table = make_table("drivesTable", self._headers(), min_height=50)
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
        self.scatter_caption = caption(self.tr("Torque–speed points of the run over the drive's envelope"))
        self.export_button = export_button("drivesExport", lambda: [self.scatter], "drive_sizing_torque_speed",
                                           self.tr("Write the torque–speed plot as a PNG image or an SVG drawing"))
        rl.addWidget(self.scatter_caption)  # on a row of its own: beside the box it wrapped a word a line
        rl.addLayout(hbox(self.joint_box, None, self.export_button))
        self.scatter = make_plot("drivesScatter", f"τ [{unit_text('N·m')}]",
                                 bottom=self.tr("speed [%1]").replace("%1", unit_text("rad/s")), legend_columns=3)
        rl.addWidget(self.scatter, 1)
        self.body.addWidget(splitter(left, right, stretch=(3, 2), sizes=(840, 560)), 1)
        self.report_label = rich_label("reportStatus")
        self.report_label.setOpenExternalLinks(True)
        self.report_label.setVisible(False)
        self.body.addWidget(self.report_label)

    def _headers(self) -> list:
        """The table's headers (the torque and speed ones without units, as when they differ by joint)."""
        units = {"power": unit_text("W"), "mean": unit_text("W"), "energy": unit_text("J")}
        return [self.tr(h).replace("%1", units.get(key, "")) if h else "" for key, h in self.COLUMNS]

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
        joint_items(self.joint_box, [j.name for j in s.joints])
        self.joint = min(self.joint, len(s.joints) - 1)
        self._fill_table(s)
        fails = s.failures()
        text, short = self._verdict(s, fails)
        self.verdict.setText(text)
        notes = [QCoreApplication.translate("DriveSizingView", NOTES[n]) if n in NOTES else n for n in s.notes]
        self.verdict.setToolTip("\n".join([x.replace("&gt;", ">") for x in short] + notes))
        self._show_details()
        self._draw()

    def _verdict(self, s, fails) -> tuple:
        """The line over the table (every drive within its limits, or the checks that fail) and
        the failed checks, one short line each."""
        short = []
        for j in s.joints:
            if j.torque_ok is False:
                short.append(self.tr("joint %1 torque %2 &gt; %3 %4").replace("%1", str(j.joint))
                             .replace("%2", num(j.peak_torque)).replace("%3", num(j.torque_limit))
                             .replace("%4", unit_text(j.torque_unit)))
            if j.speed_ok is False:
                short.append(self.tr("joint %1 speed %2 &gt; %3 %4").replace("%1", str(j.joint))
                             .replace("%2", num(j.peak_speed)).replace("%3", num(j.speed_limit))
                             .replace("%4", unit_text(j.speed_unit)))
            if j.envelope_ok is False and j.torque_ok is not False and j.speed_ok is not False:
                short.append(self.tr("joint %1 leaves the envelope").replace("%1", str(j.joint)))
        if s.ok is None:
            text = ("<span style='color:#6b7780'>"
                    + self.tr("No torque or speed limits in the scene's drives or joints: nothing to check.") + "</span>")
        elif s.ok:
            text = "<span style='color:#17692f'><b>" + self.tr("✓ Every drive is within its limits") + "</b></span>"
        else:
            text = ("<span style='color:#a31d1d'><b>" + self.tr("✗ %n check(s) fail:", "", len(fails)) + "</b> "
                    + "; ".join(short[:4]) + (" …" if len(short) > 4 else "") + "</span>")
        whole = (self.tr("Whole arm: peak supply power %1 W, energy ∫|p| %2 J in %3 s.")
                 .replace("%1", num(s.peak_total_power)).replace("%2", num(s.energy_total_abs))
                 .replace("%3", num(s.duration)))
        return text + f" &nbsp; <span style='color:{MUTED}'>{whole}</span>", short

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
            if not np.isfinite(v):
                return self.tr("none given")
            return f"{num(v)} {unit_text(unit)} <span style='color:{MUTED}'>({source_text(src)})</span>"

        def at_motor(v, unit, limit):
            if not (motor and np.isfinite(limit)):
                return ""
            return " &nbsp;·&nbsp; " + self.tr("at the motor %1 %2").replace("%1", num(v)).replace("%2", unit_text(unit))

        tu, su = unit_text(j.torque_unit), unit_text(j.speed_unit)
        rows = [self.tr("<b>Joint %1 · %2</b> &nbsp; gear ratio G = %3").replace("%1", str(j.joint))
                .replace("%2", j.name).replace("%3", num(j.gear_ratio)),
                self.tr("torque limit: %1").replace("%1", lim(j.torque_limit, j.torque_unit, j.torque_limit_source))
                + at_motor(j.motor_torque_limit, "N·m", j.torque_limit),
                self.tr("speed limit: %1").replace("%1", lim(j.speed_limit, j.speed_unit, j.speed_limit_source))
                + at_motor(j.motor_speed_limit, "rad/s", j.speed_limit),
                self.tr("peak |τ| %1 %2 at t = %3 s; peak |speed| %4 %5 at t = %6 s")
                .replace("%1", num(j.peak_torque)).replace("%2", tu).replace("%3", f"{j.t_peak_torque:.4g}")
                .replace("%4", num(j.peak_speed)).replace("%5", su).replace("%6", f"{j.t_peak_speed:.4g}"),
                self.tr("power: peak motoring %1 W, peak braking %2 W, mean motoring %3 W; energy ∫|p| %4 J, net %5 J")
                .replace("%1", num(j.peak_power)).replace("%2", num(j.peak_regen_power)).replace("%3", num(j.mean_power))
                .replace("%4", num(j.energy_abs)).replace("%5", num(j.energy_net))]
        self.details.setText("<br>".join(rows))

    def _fill_table(self, s):
        motor = self.side == "motor"
        joints = s.joints
        tu = ["N·m"] if motor else sorted({j.torque_unit for j in joints})
        su = ["rad/s"] if motor else sorted({j.speed_unit for j in joints})
        same_t, same_s = len(tu) == 1, len(su) == 1
        tsym = "τm" if motor else "τ"
        C = self.COL
        head = self._headers()
        t_unit = f" [{unit_text(tu[0])}]" if same_t else ""
        s_unit = f" [{unit_text(su[0])}]" if same_s else ""
        head[C["peak"]] = self.tr("Peak %1").replace("%1", tsym) + t_unit
        head[C["rms"]] = self.tr("RMS %1").replace("%1", tsym) + t_unit
        head[C["tlim"]] = self.tr("%1 limit").replace("%1", tsym) + t_unit
        head[C["speed"]] = (self.tr("Peak %1").replace("%1", "ωm") if motor else self.tr("Peak speed")) + s_unit
        head[C["slim"]] = (self.tr("%1 limit").replace("%1", "ωm") if motor else self.tr("Speed limit")) + s_unit
        self.table.setHorizontalHeaderLabels(head)
        self.table.setRowCount(len(joints))
        side = ((lambda j: (j.motor_peak_torque, j.motor_rms_torque, j.motor_peak_speed)) if motor
                else (lambda j: (j.peak_torque, j.rms_torque, j.peak_speed)))
        ts = column_scale(v for j in joints for v in side(j)[:2])  # per column: noise beside it shows as 0
        ss = column_scale(side(j)[2] for j in joints)
        ps = column_scale(v for j in joints for v in (j.peak_power, j.mean_power, j.peak_regen_power))
        es = column_scale(v for j in joints for v in (j.energy_abs, j.energy_net))
        for r, j in enumerate(joints):
            t_u = "" if same_t else f" {unit_text('N·m' if motor else j.torque_unit)}"
            s_u = "" if same_s else f" {unit_text('rad/s' if motor else j.speed_unit)}"
            pk, rms, spd = side(j)
            tlim, slim = (j.motor_torque_limit, j.motor_speed_limit) if motor else (j.torque_limit, j.speed_limit)

            def put(key, item):
                self.table.setItem(r, C[key], item)

            put("joint", cell(f"{j.joint} · {j.name}", align_left=True))
            text, kind = _badge(j.torque_ok, j.torque_margin)
            put("torque_ok", cell(text, self.tr("peak |τ| against the limit: %1 of the limit left")
                                  .replace("%1", pct(j.torque_margin))
                                  if j.torque_ok is not None else self.tr("no torque limit"), badge=kind))
            text, kind = _badge(j.speed_ok, j.speed_margin)
            put("speed_ok", cell(text, self.tr("peak |speed| against the limit: %1 of the limit left")
                                 .replace("%1", pct(j.speed_margin))
                                 if j.speed_ok is not None else self.tr("no speed limit"), badge=kind))
            text, kind = _badge(j.envelope_ok, None, j.envelope_utilization if j.envelope_ok is not None else None)
            put("envelope_ok", cell(text, self.tr("%1: largest utilization %2 (fits when ≤ 1)")
                                    .replace("%1", envelope_name(s.envelope)).replace("%2", num(j.envelope_utilization)),
                                    badge=kind))
            at_t = self.tr("at t = %1 s")
            no_limit = self.tr("no limit given")
            put("peak", cell(num(pk, scale=ts) + t_u, at_t.replace("%1", f"{j.t_peak_torque:.4g}"), value=pk))
            put("rms", cell(num(rms, scale=ts) + t_u, value=rms))
            put("tlim", cell(num(tlim) + (t_u if np.isfinite(tlim) else ""),
                             source_text(j.torque_limit_source) or no_limit, value=tlim))
            put("speed", cell(num(spd, scale=ss) + s_u, at_t.replace("%1", f"{j.t_peak_speed:.4g}"), value=spd))
            put("slim", cell(num(slim) + (s_u if np.isfinite(slim) else ""),
                             source_text(j.speed_limit_source) or no_limit, value=slim))
            put("power", cell(num(j.peak_power, scale=ps), self.tr("peak braking (regenerative) power: %1 W")
                              .replace("%1", num(j.peak_regen_power, scale=ps)), value=j.peak_power))
            put("mean", cell(num(j.mean_power, scale=ps), self.tr("time average of the motoring power max(p, 0)"),
                             value=j.mean_power))
            put("energy", cell(num(j.energy_abs, scale=es), self.tr("∫|p| dt; net ∫p dt = %1 J")
                               .replace("%1", num(j.energy_net, scale=es)), value=j.energy_abs))
            put("gear", cell(num(j.gear_ratio), self.tr("gear ratio G (motor turns per joint turn)"), value=j.gear_ratio))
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
        pi.setLabel("left", f"{'τm' if self.side == 'motor' else 'τ'}{self.joint + 1} [{unit_text(tu)}]")
        speed = f"ωm{self.joint + 1}" if self.side == "motor" else self.tr("speed%1").replace("%1", str(self.joint + 1))
        pi.setLabel("bottom", f"{speed} [{unit_text(su)}]")
        tm, wm = ts.torque_limit, ts.speed_limit
        env_pen = pg.mkPen((163, 29, 29), width=1.6, style=Qt.PenStyle.DashLine)
        if np.isfinite(tm) and np.isfinite(wm):
            if s.envelope == "linear":
                xs = np.array([-wm, 0.0, wm])
                top, bottom = np.array([0.0, tm, 0.0]), np.array([0.0, -tm, 0.0])
            else:
                xs = np.array([-wm, wm])
                top, bottom = np.array([tm, tm]), np.array([-tm, -tm])
            c_top = pg.PlotDataItem(xs, top, pen=env_pen, name=envelope_name(s.envelope))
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
                symbolBrush=pg.mkBrush(31, 119, 180, 200), name=self.tr("run (within)"))
        if out.any():
            pw.plot(x[out], y[out], pen=None, symbol="o", symbolSize=5, symbolPen=None,
                    symbolBrush=pg.mkBrush(FAIL_FG), name=self.tr("run (outside)"))
        set_legend_columns(pw, 3)
        pi.enableAutoRange()


__all__ = ["DriveSizingView"]
