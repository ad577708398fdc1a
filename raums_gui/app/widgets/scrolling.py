"""A widget in a vertical scroll area that is never narrower than the widget's own minimum, so
that a short dock scrolls its contents instead of clipping them, and a narrow one never cuts a
button."""
from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtWidgets import QScrollArea, QStyle, QWidget


def vertical_scroll(widget: QWidget) -> QScrollArea:
    """``widget`` in a frameless scroll area that scrolls up and down only; its minimum width is the
    widget's minimum plus the scroll bar's."""
    scroll = QScrollArea()
    scroll.setWidgetResizable(True)
    scroll.setFrameShape(QScrollArea.Shape.NoFrame)
    scroll.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
    scroll.setWidget(widget)
    bar = scroll.style().pixelMetric(QStyle.PixelMetric.PM_ScrollBarExtent)
    scroll.setMinimumWidth(widget.minimumSizeHint().width() + bar + 2)
    return scroll


__all__ = ["vertical_scroll"]
