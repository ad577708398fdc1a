"""A pyqtgraph axis whose tick labels take the installed locale's decimal point (0,5 in Russian)."""
from __future__ import annotations

import pyqtgraph as pg
from PySide6.QtCore import QLocale


class LocaleAxis(pg.AxisItem):
    """pyqtgraph's own tick labels, with the decimal point of the installed locale."""

    def tickStrings(self, values, scale, spacing):  # noqa: N802 - pyqtgraph's name
        strings = super().tickStrings(values, scale, spacing)
        point = QLocale().decimalPoint()
        return strings if point == "." else [s.replace(".", point) for s in strings]


def locale_axes() -> dict:
    """The ``axisItems`` of a PlotWidget whose left and bottom axes are :class:`LocaleAxis`."""
    return {"left": LocaleAxis("left"), "bottom": LocaleAxis("bottom")}


__all__ = ["LocaleAxis", "locale_axes"]
