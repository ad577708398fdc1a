"""Widgets whose long text gives way in a narrow dock instead of widening it: a combo box that
shows a short form of its current text when closed (the full text in its list and tool tip) and
a group box whose title is elided (the full title in its tool tip)."""
from __future__ import annotations

from PySide6.QtCore import QEvent, QSize, Qt
from PySide6.QtGui import QFontMetrics
from PySide6.QtWidgets import QComboBox, QGroupBox, QStyle, QStyleOptionComboBox, QStylePainter, QToolTip, QWidget

HEAD_SEPARATORS = (" — ", " (")  # "Inverse dynamics — direct problem (RAUMS)": the name before them
TITLE_MARGIN = 28  # px of a group box's width beside its title


def short_text(text: str, metrics: QFontMetrics, width: int) -> str:
    """``text`` if it fits ``width`` pixels, else its head (the part before " — " or " (") if that
    fits, else the head elided at the right."""
    if metrics.horizontalAdvance(text) <= width:
        return text
    head = text
    for sep in HEAD_SEPARATORS:
        head = head.split(sep, 1)[0]
    if metrics.horizontalAdvance(head) <= width:
        return head
    return metrics.elidedText(head, Qt.TextElideMode.ElideRight, max(width, 0))


class ElidedComboBox(QComboBox):
    """A combo box that can be narrower than its items: closed, it shows :func:`short_text` of
    the current item; its list is as wide as the widest item; while shortened, its tool tip
    starts with the full text. It shrinks to a few characters (see ``setMinimumContentsLength``)."""

    def __init__(self, parent=None):
        super().__init__(parent)
        self.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.setMinimumContentsLength(8)

    def _option(self) -> QStyleOptionComboBox:
        opt = QStyleOptionComboBox()
        self.initStyleOption(opt)
        return opt

    def shown_text(self) -> str:
        """The text the closed combo shows."""
        opt = self._option()
        field = self.style().subControlRect(QStyle.ComplexControl.CC_ComboBox, opt,
                                            QStyle.SubControl.SC_ComboBoxEditField, self)
        room = field.width() - 4 - (opt.iconSize.width() + 4 if not opt.currentIcon.isNull() else 0)
        return short_text(opt.currentText, self.fontMetrics(), room)

    def paintEvent(self, event):
        if self.isEditable():
            return super().paintEvent(event)
        painter = QStylePainter(self)
        opt = self._option()
        painter.drawComplexControl(QStyle.ComplexControl.CC_ComboBox, opt)
        opt.currentText = self.shown_text()
        painter.drawControl(QStyle.ControlElement.CE_ComboBoxLabel, opt)

    def showPopup(self):
        view = self.view()
        view.setMinimumWidth(view.sizeHintForColumn(0) + 2 * view.frameWidth() + 24)
        super().showPopup()

    def event(self, event):
        if event.type() == QEvent.Type.ToolTip and self.shown_text() != self.currentText():
            QToolTip.showText(event.globalPos(), "\n".join(t for t in (self.currentText(), self.toolTip()) if t), self)
            return True
        return super().event(event)


class SectionBox(QGroupBox):
    """A group box as narrow as its fields allow: a title that does not fit is elided (the full
    title in the tool tip)."""

    def __init__(self, title: str, parent=None):
        super().__init__(title, parent)
        self.full_title = title

    def minimumSizeHint(self) -> QSize:
        return QSize(QWidget.minimumSizeHint(self).width(), super().minimumSizeHint().height())

    def set_full_title(self, title: str) -> None:
        """A new title (elided at once when it does not fit)."""
        self.full_title = title
        self._elide()

    def resizeEvent(self, event):
        super().resizeEvent(event)
        self._elide()

    def _elide(self) -> None:
        room = self.width() - TITLE_MARGIN  # the title's indent and padding (style.qss)
        shown = self.fontMetrics().elidedText(self.full_title, Qt.TextElideMode.ElideRight, room)
        if shown != self.title():
            self.setTitle(shown)
        self.setToolTip(self.full_title if shown != self.full_title else "")


__all__ = ["ElidedComboBox", "SectionBox", "short_text"]
