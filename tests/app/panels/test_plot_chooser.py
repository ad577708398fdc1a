"""The results plot's chooser row (q, qd, qdd, τ, energies, other, Joints, Export): at narrow
widths it wraps onto more rows instead of squeezing the boxes until their labels overlap."""
from __future__ import annotations

import pytest

pytest.importorskip("pytestqt")

from PySide6.QtWidgets import QWidget  # noqa: E402

from raums_gui.app.panels.results_plot import ResultsPlot  # noqa: E402


def _chooser_widgets(plot):
    chooser = plot.findChild(QWidget, "plotChooser")
    widgets = list(plot.quantity_boxes.values()) + [plot.joints_button, plot.export_button]
    return chooser, widgets


@pytest.mark.parametrize("width", [240, 330, 480, 900])
def test_chooser_boxes_never_overlap(qtbot, width):
    plot = ResultsPlot()
    qtbot.addWidget(plot)
    plot.resize(width, 400)
    plot.show()
    qtbot.waitExposed(plot)
    qtbot.wait(20)
    chooser, widgets = _chooser_widgets(plot)
    rects = [w.geometry() for w in widgets]
    for k, a in enumerate(rects):
        assert a.width() >= widgets[k].sizeHint().width()  # never squeezed
        assert a.right() <= chooser.width()  # inside the row
        for b in rects[k + 1:]:
            assert not a.intersects(b)
    # the plain labels (the combining dots of q̇ do not show in every font)
    assert plot.quantity_boxes["qd"].text() == "qd" and plot.quantity_boxes["qdd"].text() == "qdd"


def test_chooser_wraps_when_narrow(qtbot):
    plot = ResultsPlot()
    qtbot.addWidget(plot)
    plot.resize(900, 400)
    plot.show()
    qtbot.waitExposed(plot)
    chooser, _ = _chooser_widgets(plot)
    one_row = chooser.height()
    plot.resize(260, 400)
    qtbot.waitUntil(lambda: chooser.height() > one_row)
    assert plot.minimumSizeHint().width() < 300  # the plot no longer forces its dock wide
