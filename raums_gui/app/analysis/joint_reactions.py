"""The joint-reactions view (``jointReactionsView``): the force and moment each joint carries
(joint or world axes), per joint or the base, and the bearing-load peaks (``reactionsPeaks``);
"Export…" (``reactionsExport``) writes the plots. Computed off the GUI thread
(:func:`raums_gui.analysis.joint_reactions`).
"""
from __future__ import annotations

from typing import Optional

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TRANSLATE_NOOP, Qt
from PySide6.QtWidgets import QComboBox, QWidget

from .base import (
    RunView, Segmented, analysis_rows, caption, cell, color, export_button, hbox, joint_items, make_plot,
    make_table, num, rich_label, sample_indices, set_legend_columns, splitter, stride_note, vbox,
)
from ..widgets.units import unit_text
from ...model.robot import REVOLUTE

# --------------------------------------------------------------------------------------------
# joint reactions


def _reactions_job(record, should_cancel=None, on_progress=None):
    from ...analysis import joint_reactions
    from ...analysis._common import resolve

    src = resolve(record.scene)
    k, t, q, qd, qdd, _ = analysis_rows(record.table, src.model.n)
    r = joint_reactions(src, t, q, qd, qdd, should_cancel=should_cancel, on_progress=on_progress)
    return r, tuple(src.model.link_names), r.peaks(), k


BASE = -1  # the selector's entry for the base


class JointReactionsView(RunView):
    """Force and moment through each joint (see the module docstring)."""

    follows = "inverse-dynamics"

    polls_cancel = True
    placeholder_text = QT_TRANSLATE_NOOP("AnalysisViews",
                                         "Run a problem (F5) to see the forces and moments the joints and the base carry.")

    def __init__(self, parent=None):
        super().__init__("jointReactionsView", parent)
        self.joint = 0
        self.frame = "joint"
        self.curves: dict = {}
        self.joint_box = QComboBox()
        self.joint_box.setObjectName("reactionsJoint")
        self.joint_box.currentIndexChanged.connect(lambda i: self.set_joint(self.joint_box.currentData()))
        self.frame_switch = Segmented([("joint", self.tr("Joint frame"),
                                        self.tr("Components in the joint's own frame (z = joint axis)")),
                                       ("world", self.tr("World frame"), self.tr("Components in world axes"))],
                                      "reactionsFrame")
        self.frame_switch.changed.connect(self.set_frame)
        self.export_button = export_button("reactionsExport", lambda: [self.force_plot, self.moment_plot],
                                           "joint_reactions",
                                           self.tr("Write the force and moment plots as a PNG image or an SVG drawing"))
        self.body.addLayout(hbox(self.header, self.joint_box, self.frame_switch, self.export_button, stretch_at=0))
        left = QWidget()
        ll = vbox(left, margins=(0, 0, 0, 0), spacing=2)
        self.what = caption("")
        ll.addWidget(self.what)
        self.force_plot = make_plot("reactionsForcePlot", f"F [{unit_text('N')}]", bottom="")
        self.moment_plot = make_plot("reactionsMomentPlot", f"M [{unit_text('N·m')}]")
        self.moment_plot.setXLink(self.force_plot)
        ll.addWidget(splitter(self.force_plot, self.moment_plot, vertical=True), 1)
        right = QWidget()
        rl = vbox(right, margins=(0, 0, 0, 0), spacing=3)
        self.base_label = rich_label("baseReaction", panel=True)
        rl.addWidget(self.base_label)
        rl.addWidget(caption(self.tr("Peak bearing loads per joint (joint frame)")))
        n, nm = unit_text("N"), unit_text("N·m")
        self.peaks = make_table("reactionsPeaks", [
            self.tr("Joint"), self.tr("axial F [%1]").replace("%1", n), self.tr("radial F [%1]").replace("%1", n),
            self.tr("bending M [%1]").replace("%1", nm), f"|F| [{n}]", f"|M| [{nm}]"])
        rl.addWidget(self.peaks, 1)
        self.body.addWidget(splitter(left, right, stretch=(3, 2), sizes=(640, 460)), 1)

    def _job_args(self):
        return (_reactions_job, self.record)

    def _apply(self, result):
        r, names, peaks, stride = result
        if stride > 1:
            self.header.setText(self.describe(self.record) + stride_note(stride))
        joint_items(self.joint_box, names, extra=[(self.tr("Base (what it exerts on link 1, world axes)"), BASE)])
        if self.joint != BASE:
            self.joint = min(self.joint, len(names) - 1)
        self.peaks.setRowCount(len(names))
        keys = ("axial_force", "radial_force", "bending_moment", "force_magnitude", "moment_magnitude")
        scale = max([p[k] for p in peaks for k in keys if np.isfinite(p[k])], default=0.0)
        for j, p in enumerate(peaks):
            self.peaks.setItem(j, 0, cell(f"{j + 1} · {names[j]}", align_left=True))
            for c, key in enumerate(keys):
                v = p[key] if p[key] > 1e-12 * scale else 0.0  # rounding noise: 0
                tip = self.tr("at t = %1 s").replace("%1", f"{p['t_' + key]:.4g}") if v else self.tr("zero")
                self.peaks.setItem(j, c + 1, cell(num(v), tip, value=p[key]))
        Fw, Mw = r.force_world[:, 0, :], r.moment_world[:, 0, :]
        fm, mm = np.linalg.norm(Fw, axis=1), np.linalg.norm(Mw, axis=1)
        if len(r.t):
            i, k = int(np.argmax(fm)), int(np.argmax(mm))
            f0 = ", ".join(num(v if abs(v) > 1e-12 * fm.max() else 0.0, 3) for v in Fw[0])
            self.base_label.setText(
                self.tr("<b>Base reaction</b> (base → link 1, world axes, about joint 1's origin; the mount carries the "
                        "opposite): peak |F| = <b>%1 N</b> at t = %2 s, peak |M| = <b>%3 N·m</b> at t = %4 s; "
                        "F at t = 0: [%5] N")
                .replace("%1", num(fm[i])).replace("%2", f"{r.t[i]:.3g}").replace("%3", num(mm[k]))
                .replace("%4", f"{r.t[k]:.3g}").replace("%5", f0))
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
            name = self.tr("%1 (joint axis: the drive)").replace("%1", comp) if c == axial else comp
            pen = pg.mkPen(color((0, 2, 3)[c % 3]), width=2.2 if c == axial else 1.4,
                           style=Qt.PenStyle.DashLine if c == axial else Qt.PenStyle.SolidLine)
            self.curves[comp] = pw.plot(x, w[idx, c], pen=pen, name=name)
        if self.joint == BASE:
            what = self.tr("Force and moment through base → link 1, in world axes (moments about the joint's origin)")
        elif world:
            what = self.tr("Force and moment through joint %1, in world axes (moments about the joint's origin)")
        else:
            what = self.tr("Force and moment through joint %1, in joint %1's frame (moments about the joint's origin)")
        self.what.setText(what.replace("%1", str(j + 1)))
        for pw in (self.force_plot, self.moment_plot):
            set_legend_columns(pw, 3)
            pw.getPlotItem().enableAutoRange()


__all__ = ["JointReactionsView", "BASE"]
