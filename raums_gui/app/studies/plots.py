"""The Study dock's plots, drawn from the variants shown so far (:class:`~.variants_model.VariantsModel`):

- ``studyScatter``: each joint's peak drive torque max|τⱼ| (N·m, N for a prismatic joint) of
  every ok variant against one varied parameter (chosen in ``studyScatterParameter``);
- ``studyEnvelope``: the envelope, max over the ok variants of max|τⱼ|, per joint as bars, with
  the torque limit of each joint's drive in the scene the study ran on as a dash (none where the
  drive gives no limit).

Redrawn at most every :data:`REDRAW_MS` while rows stream in, and at once by :meth:`StudyPlots.redraw`.
"""
from __future__ import annotations

import math

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QTimer
from PySide6.QtWidgets import QComboBox, QHBoxLayout, QLabel, QVBoxLayout, QWidget

from ...studies.engine import FIGURES
from ..analysis.base import color, make_plot

REDRAW_MS = 150
PEAK = FIGURES.index("peak_tau")
LIMIT_PEN = pg.mkPen((163, 29, 29), width=2.5)


class StudyPlots(QWidget):
    def __init__(self, model, parent=None):
        super().__init__(parent)
        self.model = model
        self.paths: list[str] = []
        self.limits: list = []  # the drives' torque limits (None: no limit), per joint
        self.scatter_items: list = []  # per joint: a ScatterPlotItem
        self.envelope = np.zeros(0)  # per joint, NaN while no variant is ok
        self.parameter = QComboBox()
        self.parameter.setObjectName("studyScatterParameter")
        self.parameter.currentIndexChanged.connect(lambda _i: self.redraw())
        self.scatter = make_plot("studyScatter", self.tr("peak |τ| [N·m]"), self.tr("varied value"))
        self.bars = make_plot("studyEnvelope", self.tr("envelope of peak |τ| [N·m]"), self.tr("joint"), legend=True)
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.setInterval(REDRAW_MS)
        self._timer.timeout.connect(self.redraw)
        model.rowsInserted.connect(lambda *_: self._timer.start() if not self._timer.isActive() else None)
        model.modelReset.connect(self.redraw)
        head = QHBoxLayout()
        head.addWidget(QLabel(self.tr("Peak torque against")))
        head.addWidget(self.parameter, 1)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addLayout(head)
        layout.addWidget(self.scatter, 3)
        layout.addWidget(self.bars, 2)

    def start(self, paths, limits) -> None:
        """A new study of the varied ``paths``, on a scene whose drives have torque ``limits``."""
        self.paths, self.limits = list(paths), list(limits)
        self.parameter.blockSignals(True)
        self.parameter.clear()
        self.parameter.addItems(self.paths)
        self.parameter.blockSignals(False)
        self.redraw()

    def _ok_figures(self):
        """(rows, figures) of the ok variants shown: their row indices and their (V, F, n) figures."""
        rows = [k for k, r in enumerate(self.model.results) if r.ok]
        n = len(self.limits)
        figures = np.array([self.model.results[k].figures for k in rows]) if rows else np.zeros((0, len(FIGURES), n))
        return rows, figures

    def redraw(self) -> None:
        self._timer.stop()
        rows, figures = self._ok_figures()
        n = len(self.limits)
        entry = max(self.parameter.currentIndex(), 0)
        x = np.array([float(self.model.variants[k][entry]) for k in rows]) if self.paths else np.zeros(0)
        self.scatter.clear()
        self.scatter_items = []
        for j in range(n):
            item = pg.ScatterPlotItem(x, figures[:, PEAK, j], size=7, pen=None, brush=pg.mkBrush(*color(j), 190),
                                      name=self.tr("joint %1").replace("%1", str(j + 1)))
            self.scatter.getPlotItem().addItem(item)
            self.scatter_items.append(item)
        if self.paths:
            self.scatter.getPlotItem().setLabel("bottom", self.paths[entry])
        self.envelope = figures[:, PEAK, :].max(axis=0) if rows else np.full(n, np.nan)
        self._draw_bars(n)

    def _draw_bars(self, n: int) -> None:
        self.bars.clear()
        joints = np.arange(1, n + 1, dtype=float)
        heights = np.nan_to_num(self.envelope, nan=0.0)
        brushes = [pg.mkBrush(*color(j), 200) for j in range(n)]
        self.bars.getPlotItem().addItem(pg.BarGraphItem(x=joints, height=heights, width=0.6, brushes=brushes,
                                                        name=self.tr("envelope")))
        xs, ys = [], []
        for j, limit in enumerate(self.limits):
            if limit is not None and math.isfinite(limit):
                xs += [j + 0.6, j + 1.4]
                ys += [float(limit), float(limit)]
        if xs:
            self.bars.getPlotItem().addItem(pg.PlotDataItem(xs, ys, pen=LIMIT_PEN, connect="pairs",
                                                            name=self.tr("drive torque limit")))
        self.bars.getPlotItem().getAxis("bottom").setTicks([[(j + 1, str(j + 1)) for j in range(n)]])


__all__ = ["StudyPlots"]
