"""A layout that lays its widgets out in a row and wraps onto further rows when the row is too
narrow — so that no widget is ever squeezed below its size hint (a QHBoxLayout squeezes, and
checkbox labels then overlap). One widget may be a *filler* (``add_widget(w, fill=True)``): it
takes what is left of its row (at least its minimum width; else it goes to the next row)."""
from __future__ import annotations

from PySide6.QtCore import QPoint, QRect, QSize, Qt
from PySide6.QtWidgets import QLayout, QSizePolicy, QWidgetItem


class FlowLayout(QLayout):
    def __init__(self, parent=None, spacing: int = 6, margins=(4, 2, 4, 2)):
        super().__init__(parent)
        self._items: list = []
        self._fill: set = set()
        self._spacing = spacing
        self.setContentsMargins(*margins)

    # ---------------------------------------------------------------- QLayout
    def addItem(self, item):
        self._items.append(item)

    def add_widget(self, widget, fill: bool = False) -> None:
        self.addChildWidget(widget)
        item = QWidgetItem(widget)
        self.addItem(item)
        if fill:
            self._fill.add(id(item))
        self.invalidate()

    def count(self):
        return len(self._items)

    def itemAt(self, index):
        return self._items[index] if 0 <= index < len(self._items) else None

    def takeAt(self, index):
        if 0 <= index < len(self._items):
            item = self._items.pop(index)
            self._fill.discard(id(item))
            return item
        return None

    def expandingDirections(self):
        return Qt.Orientation(0)

    def hasHeightForWidth(self):
        return True

    def heightForWidth(self, width):
        return self._layout(QRect(0, 0, width, 0), apply=False)

    def setGeometry(self, rect):
        super().setGeometry(rect)
        self._layout(rect, apply=True)

    def sizeHint(self):
        m = self.contentsMargins()
        w = sum(self._hint(it).width() for it in self._visible()) + self._spacing * max(len(self._visible()) - 1, 0)
        h = max((self._hint(it).height() for it in self._visible()), default=0)
        return QSize(w + m.left() + m.right(), h + m.top() + m.bottom())

    def minimumSize(self):
        size = QSize()
        for it in self._visible():
            size = size.expandedTo(it.minimumSize() if id(it) in self._fill else self._hint(it))
        m = self.contentsMargins()
        return size + QSize(m.left() + m.right(), m.top() + m.bottom())

    # ---------------------------------------------------------------- placing
    def _visible(self):
        return [it for it in self._items if not (it.widget() is not None and it.widget().isHidden())]

    def _hint(self, item) -> QSize:
        if id(item) in self._fill:
            return QSize(max(item.minimumSize().width(), 120), item.sizeHint().height())
        return item.sizeHint()

    def _layout(self, rect: QRect, apply: bool) -> int:
        m = self.contentsMargins()
        r = rect.adjusted(m.left(), m.top(), -m.right(), -m.bottom())
        items = self._visible()
        rows, row, x = [], [], 0
        for it in items:
            w = self._hint(it).width()
            if row and x + w > r.width():
                rows.append(row)
                row, x = [], 0
            row.append(it)
            x += w + self._spacing
        if row:
            rows.append(row)
        y = r.y()
        for row in rows:
            h = max(self._hint(it).height() for it in row)
            if apply:
                used = sum(self._hint(it).width() for it in row) + self._spacing * (len(row) - 1)
                spare = max(r.width() - used, 0)
                x = r.x()
                has_fill = any(id(it) in self._fill for it in row)
                for it in row:
                    w = self._hint(it).width()
                    if id(it) in self._fill:
                        w, spare = w + spare, 0
                    elif not has_fill and spare and it.widget() is not None and it.widget().property("flowRight"):
                        x, spare = x + spare, 0  # a widget that keeps to the right edge (Export…)
                    hh = self._hint(it).height()
                    it.setGeometry(QRect(QPoint(x, y + (h - hh) // 2), QSize(w, hh)))
                    x += w + self._spacing
            y += h + self._spacing
        return y - self._spacing - rect.y() + m.bottom() if rows else m.top() + m.bottom()


def ignored_width(widget) -> None:
    """A label that may be as narrow as the layout wants (its text elides or clips)."""
    widget.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Preferred)
    widget.setMinimumWidth(0)


__all__ = ["FlowLayout", "ignored_width"]
