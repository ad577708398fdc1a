"""Docks that fit a small screen's tab bar: a short title and an icon on each dock (what the tab
of docks tabbed together shows), the full title in the tab's tool tip and in the View menu.

Qt makes the tab bars of tabbed docks itself, as children of the main window; :class:`DockTabs`
watches the window for them and answers their tool-tip events with the dock's full title.
"""
from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QEvent, QObject
from PySide6.QtWidgets import QDockWidget, QTabBar, QToolTip

from .. import icon

FULL_TITLE = "fullTitle"  # the dock property holding the full title


# dock objectName: (short title, icon name); the full title stays the one the dock was made with
SHORT_TITLES = {
    "componentTreeDock": (QT_TRANSLATE_NOOP("DockTabs", "Components"), "scene"),
    "propertyEditorDock": (QT_TRANSLATE_NOOP("DockTabs", "Properties"), "info"),
    "dynamicsPanelDock": (QT_TRANSLATE_NOOP("DockTabs", "Dynamics"), "run"),
    "resultsTableDock": (QT_TRANSLATE_NOOP("DockTabs", "Table"), "table"),
    "resultsPlotDock": (QT_TRANSLATE_NOOP("DockTabs", "Plot"), "plot"),
    "torqueTermsDock": (QT_TRANSLATE_NOOP("DockTabs", "Terms"), "terms"),
    "jointReactionsDock": (QT_TRANSLATE_NOOP("DockTabs", "Reactions"), "reactions"),
    "driveSizingDock": (QT_TRANSLATE_NOOP("DockTabs", "Drives"), "drive"),
    "energyDock": (QT_TRANSLATE_NOOP("DockTabs", "Energy"), "energy"),
    "innerWorkingsDock": (QT_TRANSLATE_NOOP("DockTabs", "Inner"), "matrix"),
    "runHistoryDock": (QT_TRANSLATE_NOOP("DockTabs", "Runs"), "history"),
    "studyDock": (QT_TRANSLATE_NOOP("DockTabs", "Study"), "layout"),
}


def full_title(dock: QDockWidget) -> str:
    """The dock's full title (its window title when it has no short one)."""
    return dock.property(FULL_TITLE) or dock.windowTitle()


class DockTabs(QObject):
    """Short titles and icons on ``window``'s docks of :data:`SHORT_TITLES`; the full title in
    the tool tips of the window's dock tabs and as the text of each dock's show/hide action."""

    def __init__(self, window, docks):
        super().__init__(window)
        self.window = window
        self.docks = {}  # short title -> dock
        for d in docks:
            spec = SHORT_TITLES.get(d.objectName())
            if spec is None:
                continue
            full = d.windowTitle()
            short, icon_name = QCoreApplication.translate("DockTabs", spec[0]), spec[1]
            d.setProperty(FULL_TITLE, full)
            d.setWindowTitle(short)
            d.setWindowIcon(icon(icon_name))
            d.toggleViewAction().setText(full)
            self.docks[short] = d
        window.installEventFilter(self)
        for bar in window.findChildren(QTabBar):
            bar.installEventFilter(self)

    def tab_tip(self, bar: QTabBar, index: int) -> str:
        """The tool tip of tab ``index`` of ``bar``: its dock's full title ("" when it is no dock's)."""
        dock = self.docks.get(bar.tabText(index)) if index >= 0 else None
        return full_title(dock) if dock is not None else ""

    def eventFilter(self, obj, event):
        kind = event.type()
        if kind == QEvent.Type.ChildPolished and obj is self.window and isinstance(event.child(), QTabBar):
            event.child().installEventFilter(self)
        elif kind == QEvent.Type.ToolTip and isinstance(obj, QTabBar):
            tip = self.tab_tip(obj, obj.tabAt(event.pos()))
            if tip:
                QToolTip.showText(event.globalPos(), tip, obj)
                return True
        return False


__all__ = ["DockTabs", "SHORT_TITLES", "full_title"]
