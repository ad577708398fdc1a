"""The drive-sizing view (``driveSizingView``): per joint, link or motor side, peak and RMS
torque, peak speed, peak and mean power, energy, and pass/fail badges against the limits
(``drivesTable``); the run over the drive's torque–speed envelope (``drivesScatter``);
"Report…" (``drivesReportButton``: the signal ``reportRequested``); "Export…" (``drivesExport``).
Computed off the GUI thread (:func:`raums_gui.analysis.drive_sizing`).
"""
from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import QComboBox, QPushButton, QWidget

from ...analysis.numbers import column_scale
from .base import (
    FAIL_FG, MUTED, RunView, Segmented, caption, cell, export_button, hbox, joint_items, make_plot,
    make_table, num, pct, rich_label, sample_indices, set_banner, set_legend_columns, splitter, vbox,
)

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


class DriveSizingView(RunView):
    """What each drive must deliver, against its limits (see the module docstring)."""

    follows = "inverse-dynamics"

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
        rl.addWidget(self.scatter_caption)  # on a row of its own: beside the box it wrapped a word a line
        rl.addLayout(hbox(self.joint_box, None, self.export_button))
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
        joint_items(self.joint_box, [j.name for j in s.joints])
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
        side = ((lambda j: (j.motor_peak_torque, j.motor_rms_torque, j.motor_peak_speed)) if motor
                else (lambda j: (j.peak_torque, j.rms_torque, j.peak_speed)))
        ts = column_scale(v for j in joints for v in side(j)[:2])  # per column: noise beside it shows as 0
        ss = column_scale(side(j)[2] for j in joints)
        ps = column_scale(v for j in joints for v in (j.peak_power, j.mean_power, j.peak_regen_power))
        es = column_scale(v for j in joints for v in (j.energy_abs, j.energy_net))
        for r, j in enumerate(joints):
            t_u = "" if same_t else f" {'N·m' if motor else j.torque_unit}"
            s_u = "" if same_s else f" {'rad/s' if motor else j.speed_unit}"
            pk, rms, spd = side(j)
            tlim, slim = (j.motor_torque_limit, j.motor_speed_limit) if motor else (j.torque_limit, j.speed_limit)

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
            put("peak", cell(num(pk, scale=ts) + t_u, f"at t = {j.t_peak_torque:.4g} s", value=pk))
            put("rms", cell(num(rms, scale=ts) + t_u, value=rms))
            put("tlim", cell(num(tlim) + (t_u if np.isfinite(tlim) else ""), j.torque_limit_source or "no limit given",
                             value=tlim))
            put("speed", cell(num(spd, scale=ss) + s_u, f"at t = {j.t_peak_speed:.4g} s", value=spd))
            put("slim", cell(num(slim) + (s_u if np.isfinite(slim) else ""), j.speed_limit_source or "no limit given",
                             value=slim))
            put("power", cell(num(j.peak_power, scale=ps), f"peak braking (regenerative) power: {num(j.peak_regen_power, scale=ps)} W",
                              value=j.peak_power))
            put("mean", cell(num(j.mean_power, scale=ps), "time average of the motoring power max(p, 0)", value=j.mean_power))
            put("energy", cell(num(j.energy_abs, scale=es), f"∫|p| dt; net ∫p dt = {num(j.energy_net, scale=es)} J", value=j.energy_abs))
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


__all__ = ["DriveSizingView"]
