"""The application's set-up, made once: names, style, palette, the process-wide switches, the
pyqtgraph workarounds; a second call changes nothing."""
from __future__ import annotations

import gc
import sys

import pyqtgraph
from PySide6.QtGui import QPalette
from PySide6.QtWidgets import QApplication

from raums_gui.app import ORGANIZATION, RESOURCES, compat
from raums_gui.app.application import SWITCH_INTERVAL, application, light_palette


def test_application_is_set_up_once():
    app = application()
    assert app is QApplication.instance()
    assert app.organizationName() == ORGANIZATION
    assert app.applicationDisplayName() == "RAUMS"
    if (RESOURCES / "style.qss").exists():
        assert app.styleSheet() == (RESOURCES / "style.qss").read_text(encoding="utf-8")
    assert app.palette().color(QPalette.ColorRole.Window) == light_palette().color(QPalette.ColorRole.Window)
    assert sys.getswitchinterval() == SWITCH_INTERVAL
    assert not gc.isenabled()  # collections run on the GUI thread's timer
    sys.setswitchinterval(0.005)
    try:
        assert application() is app
        assert sys.getswitchinterval() == 0.005  # not set again
    finally:
        sys.setswitchinterval(SWITCH_INTERVAL)


def test_workarounds_follow_the_pyqtgraph_version():
    installed = compat.apply()
    assert compat.apply() == installed  # once
    version = tuple(int(p) for p in pyqtgraph.__version__.split(".")[:2])
    assert installed == [w for w, newest in compat.WORKAROUNDS if version <= newest]


def test_svg_export_of_closed_paths(qtbot):
    """A filled curve and a rectangle: paths Qt closes with "Z", which pyqtgraph 0.14's SVG
    exporter cannot read without the workaround (ValueError)."""
    import pyqtgraph as pg
    from pyqtgraph import exporters
    from PySide6.QtWidgets import QGraphicsRectItem

    plot = pg.PlotWidget()
    qtbot.addWidget(plot)
    plot.resize(400, 300)
    plot.plot([0, 1, 2], [0, 1, 0], fillLevel=0, brush=(50, 50, 200, 100))
    plot.addItem(QGraphicsRectItem(0, 0, 1, 0.5))
    data = exporters.SVGExporter(plot.getPlotItem()).export(toBytes=True)
    assert data.count(b"<path") >= 2
