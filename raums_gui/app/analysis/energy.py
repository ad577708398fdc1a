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
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt, QTimer
from PySide6.QtWidgets import QComboBox, QPushButton

from ...dynamics import DEFAULT_METHOD
from .base import (
    CancellableJob, Page, RunView, banner, cell, color, export_button, header_label, hbox, joint_items,
    make_plot, make_table, num, pct, rich_label, sample_indices, set_banner, set_legend_columns, splitter, vbox,
)
from ..widgets.units import unit_text

VERDICTS = {"balanced": QT_TRANSLATE_NOOP("EnergyView", "balanced"),
            "gains energy": QT_TRANSLATE_NOOP("EnergyView", "gains energy"),
            "loses energy": QT_TRANSLATE_NOOP("EnergyView", "loses energy"),
            "failed": QT_TRANSLATE_NOOP("EnergyView", "failed"),
            "complete": QT_TRANSLATE_NOOP("EnergyView", "complete")}


def run_label(label: str) -> str:
    """An integrator run's label ("rk4, dt = 0.001 s") with the unit in the installed language."""
    return label[:-2] + " " + unit_text("s") if label.endswith(" s") else label


def verdict_text(verdict: str) -> str:
    """An energy verdict or a run's status ("gains energy", "failed") in the installed language."""
    return QCoreApplication.translate("EnergyView", VERDICTS[verdict]) if verdict in VERDICTS else verdict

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

    placeholder_text = QT_TRANSLATE_NOOP("AnalysisViews", "Run forward dynamics (F5) to see the energy of the "
                                         "simulation: kinetic, potential, total, and how well the integrator keeps "
                                         "the balance.")

    def __init__(self, parent=None):
        super().__init__("energyView", parent)
        self.comparison = None
        self.compare_error: Optional[str] = None
        self.compare_joint = 0
        self.compare = CancellableJob("compare-integrators", "compareCancelButton",
                                      self.tr("Stop the integrator comparison"), self)
        self.cancel_button = self.compare.button
        self.compare.finished.connect(self._on_comparison)
        self.compare.failed.connect(self._on_compare_failed)
        self.compare.cancelling.connect(
            lambda: self.compare_page.show_placeholder(self.tr("Cancelling the comparison…")))
        self.compare.cancelled.connect(self._on_compare_cancelled)
        self._progress_timer = QTimer(self)
        self._progress_timer.setInterval(100)
        self._progress_timer.timeout.connect(self._show_compare_progress)
        self.compare_button = QPushButton(self.tr("Compare integrators"))
        self.compare_button.setObjectName("compareIntegratorsButton")
        self.compare_button.setToolTip(self.tr("Rerun the simulation with euler, semi-implicit Euler and rk4, at dt and "
                                               "dt/2, against a fine rk4 reference (in the background)"))
        self.compare_button.clicked.connect(lambda: self.compare_integrators())
        self.export_button = export_button("energyExport", lambda: [self.energy_plot, self.residual_plot], "energy",
                                           self.tr("Write the energy and residual plots as a PNG image or an SVG drawing"))
        self.body.addLayout(hbox(self.header, self.export_button, self.compare_button, self.cancel_button, stretch_at=0))
        self.warning = banner("energyWarning")
        self.body.addWidget(self.warning)
        self.summary = rich_label("energySummary")
        self.body.addWidget(self.summary)
        j_unit = unit_text("J")
        self.energy_plot = make_plot("energyPlot", f"E [{j_unit}]", bottom="")
        self.residual_plot = make_plot("residualPlot", self.tr("residual [%1]").replace("%1", j_unit))
        self.residual_plot.setXLink(self.energy_plot)
        # the comparison
        self.compare_page = Page(self.tr("“Compare integrators” reruns this simulation with the other integrators and "
                                         "a halved step, against a fine rk4 reference, and overlays the motions here."))
        self.compare_page.placeholder.setObjectName("comparePlaceholder")
        cl = vbox(self.compare_page.content, margins=(0, 0, 0, 0), spacing=3)
        self.compare_status = header_label("compareStatus")
        self.compare_joint_box = QComboBox()
        self.compare_joint_box.setObjectName("compareJoint")
        self.compare_joint_box.currentIndexChanged.connect(
            lambda i: self.set_compare_joint(self.compare_joint_box.currentData() or 0))
        self.compare_export_button = export_button(
            "compareExport", lambda: [self.compare_q_plot, self.compare_residual_plot], "integrators",
            self.tr("Write the comparison's motion and residual plots as a PNG image or an SVG drawing"))
        cl.addLayout(hbox(self.compare_status, self.compare_joint_box, self.compare_export_button, stretch_at=0))
        self.compare_q_plot = make_plot("compareQPlot", f"q [{unit_text('rad')}]")
        self.compare_residual_plot = make_plot("compareResidualPlot", self.tr("residual [%1]").replace("%1", j_unit),
                                               legend=False)
        self.compare_residual_plot.setXLink(self.compare_q_plot)
        self.compare_table = make_table("integratorTable", [
            self.tr("Run"), self.tr("Status"), self.tr("Samples"), self.tr("max |Δq| vs ref."), self.tr("Joint"),
            self.tr("Final residual [%1]").replace("%1", j_unit), self.tr("Relative"), self.tr("Verdict"),
            self.tr("Time [%1]").replace("%1", unit_text("s"))])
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
            what = (self.tr("the %1 integrator").replace("%1", r.integrator) if r.integrator
                    else self.tr("the integrator"))
            step = self.tr(" at dt = %1 s").replace("%1", f"{r.dt:g}") if np.isfinite(r.dt) else ""
            size = (self.tr("%1 J by t = %2 s, %3 % of the energy scale %4 J").replace("%1", f"{b.residual[k]:+.4g}")
                    .replace("%2", f"{b.t[k]:.3g}").replace("%3", f"{100 * b.relative_residual:.3g}")
                    .replace("%4", f"{b.scale:.4g}"))
            if gain:
                text = (self.tr("<b>⚠ Energy gain: %1%2 creates energy</b> (%3). The motion is not to be trusted: use a "
                                "smaller step (halve dt and compare) or the <b>rk4</b> integrator — “Compare "
                                "integrators” shows both."))
            else:
                why = self.tr(" — the joint-limit stops take energy") if b.limit_samples else ""
                text = (self.tr("<b>⚠ Energy loss: %1%2 loses energy</b> (%3)%4. If unexpected, use a smaller step or "
                                "the <b>rk4</b> integrator.").replace("%4", why))
            text = text.replace("%1", what).replace("%2", step).replace("%3", size)
            set_banner(self.warning, text, "warning")
        else:
            set_banner(self.warning, "")
        k = int(np.argmax(np.abs(b.residual))) if len(b.residual) else 0
        colour = {"balanced": "#17692f", "gains energy": "#a31d1d", "loses energy": "#8a5a00"}[b.verdict]
        summary = (self.tr("max |residual| = <b>%1 J</b> at t = %2 s, %3 % of the energy scale %4 J (tolerance %5 %); "
                           "final residual %6 J").replace("%1", num(b.max_abs_residual)).replace("%2", f"{b.t[k]:.4g}")
                   .replace("%3", num(100 * b.relative_residual, 3)).replace("%4", num(b.scale))
                   .replace("%5", num(100 * b.tolerance, 2)).replace("%6", num(b.final_residual)))
        if b.limit_samples:
            summary += self.tr("; %n sample(s) at a joint limit", "", int(b.limit_samples))
        self.summary.setText(f"<span style='color:{colour}'><b>{verdict_text(b.verdict)}</b></span> &nbsp; {summary}")
        self._draw_energy(b)

    def _draw_energy(self, b):
        idx = sample_indices(len(b.t))
        x = b.t[idx]
        ep, rp = self.energy_plot, self.residual_plot
        ep.clear()
        rp.clear()
        set_legend_columns(ep, 4)
        ep.plot(x, b.kinetic[idx], pen=pg.mkPen(color(3), width=1.5), name=self.tr("kinetic"))
        ep.plot(x, b.potential[idx], pen=pg.mkPen(color(0), width=1.5), name=self.tr("potential"))
        ep.plot(x, b.total[idx], pen=pg.mkPen((30, 30, 30), width=2.2), name=self.tr("total E"))
        ep.plot(x, (b.total[0] + b.work)[idx], pen=pg.mkPen((30, 30, 30), width=1, style=Qt.PenStyle.DotLine),
                name=self.tr("E(0) + work in"))
        bad = b.verdict != "balanced"
        rp.plot(x, b.residual[idx], pen=pg.mkPen((163, 29, 29) if bad else (44, 130, 60), width=1.8),
                fillLevel=0.0, brush=pg.mkBrush((214, 39, 40, 40) if bad else (44, 160, 44, 35)),
                name=self.tr("E − E(0) − ∫(qd·τ − friction + loads) dt"))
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
            self.compare_page.show_placeholder(self.tr("Comparing integrators needs a scene with a simulation: run "
                                                       "forward dynamics first."))
            return False
        method = method or (rec.method if rec is not None else DEFAULT_METHOD)
        self.comparison = None
        self.compare_error = None
        self.compare_button.setEnabled(False)
        self.compare_page.show_placeholder(self.tr("Comparing integrators… (reruns of the simulation in the background)"))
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
            self.compare_page.show_placeholder(
                self.tr("Comparing integrators… %1 % — running %2 (in the background)")
                .replace("%1", f"{100 * token.fraction:.0f}").replace("%2", run_label(token.text)))

    def _compare_ended(self) -> None:
        self._progress_timer.stop()
        self.compare_button.setEnabled(True)

    def _on_compare_cancelled(self, _partial=None) -> None:
        self._compare_ended()
        self.compare_page.show_placeholder(self.tr("Comparison cancelled. “Compare integrators” starts it again."))

    def _on_comparison(self, comp):
        self.comparison = comp
        self._compare_ended()
        ok = [r for r in comp.runs if r.status == "complete"]
        failed = len(comp.runs) - len(ok)
        self.compare_status.setText(
            self.tr("<b>%n run(s)</b> against the reference <b>%1</b>", "", len(comp.runs)).replace("%1", run_label(comp.reference))
            + (" — <span style='color:#a31d1d'>" + self.tr("%n failed", "", failed) + "</span>" if failed else ""))
        rows = comp.summary()
        self.compare_table.setRowCount(len(rows))
        for k, r in enumerate(rows):
            ref = r["label"] == comp.reference
            label = self.tr("%1  (reference)").replace("%1", run_label(r["label"])) if ref else run_label(r["label"])
            self.compare_table.setItem(k, 0, cell(label, align_left=True, bold=ref))
            self.compare_table.setItem(k, 1, cell(verdict_text(r["status"]), r["message"], align_left=True))
            self.compare_table.setItem(k, 2, cell(str(r["samples"])))
            self.compare_table.setItem(k, 3, cell(num(r["max_dq"]), self.tr("%1 or %2").replace("%1", unit_text("rad"))
                                                  .replace("%2", unit_text("m")), value=r["max_dq"]))
            self.compare_table.setItem(k, 4, cell(str(r["max_dq_joint"] or "—")))
            self.compare_table.setItem(k, 5, cell(num(r["final_residual"]), value=r["final_residual"]))
            self.compare_table.setItem(k, 6, cell(pct(r["relative_residual"]) if r["relative_residual"] >= 0.01
                                                  else num(100 * r["relative_residual"], 2) + " %", value=r["relative_residual"]))
            verdict = r["verdict"]
            kind = "pass" if verdict == "balanced" else ("fail" if verdict in ("gains energy", "failed") else "none")
            self.compare_table.setItem(k, 7, cell(verdict_text(verdict), badge=kind))
            self.compare_table.setItem(k, 8, cell(num(r["seconds"], 2)))
        self.compare_page.show_content()
        self._draw_comparison()

    def _on_compare_failed(self, message):
        self.compare_error = message
        self._compare_ended()
        self.compare_page.show_placeholder(self.tr("The comparison failed:\n%1").replace("%1",
                                                                                         message.strip().splitlines()[0]))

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
            qp.plot(t[idx], r.table.column(name)[idx], pen=pen, name=run_label(r.label))
            if r.balance is not None:
                bi = sample_indices(len(r.balance.t))
                rp.plot(r.balance.t[bi], r.balance.residual[bi], pen=pen, name=run_label(r.label))
        qp.getPlotItem().setLabel("left", f"q{j + 1} [{unit_text(unit)}]")
        for pw in (qp, rp):
            pw.getPlotItem().enableAutoRange()


__all__ = ["EnergyView", "EnergyResult"]
