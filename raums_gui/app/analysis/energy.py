"""The energy view (``energyView``): kinetic, potential and total energy and the balance
residual of a forward run, a warning banner (``energyWarning``) when the integrator gains (or
loses) energy, and "Compare integrators" (``compareIntegratorsButton``): the scene's simulation
rerun with other integrators and steps, overlaid, with a summary table (``integratorTable``);
"Cancel" (``compareCancelButton``) stops it within a chunk of the simulation going, and the
view says "cancelled" (``compare.state``). "Export…" (``energyExport``, ``compareExport``)
writes the plots. Computed off the GUI thread (:mod:`raums_gui.analysis.energy`).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt, QTimer
from PySide6.QtWidgets import QComboBox, QPushButton

from ...dynamics import DEFAULT_METHOD
from .base import (
    CancellableJob, Page, RunView, banner, cell, color, export_button, header_label, hbox, joint_items,
    make_plot, make_table, num, pct, rich_label, sample_indices, set_banner, set_legend_columns, splitter, vbox,
)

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


class EnergyView(RunView):
    """Energy balance and integrator quality of a forward run (see the module docstring)."""

    follows = "forward-dynamics"

    placeholder_text = ("Run forward dynamics (F5) to see the energy of the simulation: kinetic, potential, "
                        "total, and how well the integrator keeps the balance.")

    def __init__(self, parent=None):
        super().__init__("energyView", parent)
        self.comparison = None
        self.compare_error: Optional[str] = None
        self.compare_joint = 0
        self.compare = CancellableJob("compare-integrators", "compareCancelButton", "Stop the integrator comparison", self)
        self.cancel_button = self.compare.button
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
        # side by side, not stacked: a bottom dock of a 1366×768 screen leaves each plot ~200 px of height
        self.body.addWidget(splitter(self.energy_plot, self.residual_plot, self.compare_page, stretch=(1, 1, 1),
                                     sizes=(450, 450, 450)), 1)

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
            self.compare.forget()
            self._progress_timer.stop()
            self.compare_page.show_placeholder()
            self.compare_button.setEnabled(record is not None)
        super().set_record(record)

    def _apply(self, r: EnergyResult):
        b = r.balance
        joint_items(self.compare_joint_box, r.names)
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
        self.compare.submit_cancellable(_compare_job, scene, method)  # one still going is cancelled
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

    def _on_compare_cancelled(self, _partial=None) -> None:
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


__all__ = ["EnergyView", "EnergyResult"]
