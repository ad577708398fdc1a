"""Docks that fit a small screen's tab bar: a short title and an icon on each dock (what the tab
of docks tabbed together shows), the full title in the tab's tool tip and in the View menu.

Qt makes the tab bars of tabbed docks itself, as children of the main window (each tab's data is
its dock's address); :class:`DockTabs` watches the window for them, answers their tool-tip events
with the dock's full title and, when a bar is too narrow for every short title (nine Russian
titles at 1366×768), shows the titles that fit, the raised dock's first, and icons only on the
other tabs (a dock's tab text is its window title, so those docks' titles are empty until there
is room again).
"""
from __future__ import annotations

import shiboken6
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QEvent, QObject, QTimer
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
    the tool tips of the window's dock tabs and as the text of each dock's show/hide action;
    icon-only tabs where a bar is too narrow for every short title (:meth:`titled_tabs`)."""

    def __init__(self, window, docks):
        super().__init__(window)
        self.window = window
        self.short = {}  # dock -> its short title
        self._by_address = {}  # the dock's C++ address (a dock tab's data) -> dock
        self._bars = set()  # the tab bars whose current tab is followed
        self._probe = QTabBar()  # measures tabs with their short titles, whatever the bar shows
        self._probe.hide()
        self._timer = QTimer(self, singleShot=True, interval=0)
        self._timer.timeout.connect(self.fit_titles)
        for d in docks:
            spec = SHORT_TITLES.get(d.objectName())
            if spec is None:
                continue
            full = d.windowTitle()
            d.setProperty(FULL_TITLE, full)
            d.setWindowIcon(icon(spec[1]))
            self.short[d] = QCoreApplication.translate("DockTabs", spec[0])
            self._by_address[shiboken6.getCppPointer(d)[0]] = d
            self._set_title(d, self.short[d])
            d.dockLocationChanged.connect(self.refresh)
            d.topLevelChanged.connect(self.refresh)
            d.visibilityChanged.connect(self.refresh)
        window.installEventFilter(self)
        for bar in window.findChildren(QTabBar):
            self._watch(bar)

    def _set_title(self, dock: QDockWidget, title: str) -> None:
        if dock.windowTitle() != title:
            dock.setWindowTitle(title)
        dock.toggleViewAction().setText(full_title(dock))  # a new title renames the action too

    def _watch(self, bar: QTabBar) -> None:
        bar.installEventFilter(self)
        if bar not in self._bars:
            self._bars.add(bar)
            bar.currentChanged.connect(self.refresh)
            bar.destroyed.connect(lambda *_: self._bars.discard(bar))

    def dock_at(self, bar: QTabBar, index: int):
        """The dock of tab ``index`` of ``bar`` (None when it is no dock of ours)."""
        if not 0 <= index < bar.count():
            return None
        data = bar.tabData(index)
        return self._by_address.get(data) if isinstance(data, int) else None

    def tab_tip(self, bar: QTabBar, index: int) -> str:
        """The tool tip of tab ``index`` of ``bar``: its dock's full title ("" when it is no dock's)."""
        dock = self.dock_at(bar, index)
        return full_title(dock) if dock is not None else ""

    def refresh(self, *_) -> None:
        """Fit the titles on the next event-loop turn (Qt lays the tabs out first)."""
        self._timer.start()

    def _widths(self, bar: QTabBar, docks, titled: bool) -> list:
        """The widths of tabs of ``bar`` for ``docks``, each with its icon and (``titled``) short title."""
        probe = self._probe
        while probe.count():
            probe.removeTab(0)
        probe.setFont(bar.font())
        probe.setIconSize(bar.iconSize())
        probe.setDocumentMode(bar.documentMode())
        probe.setShape(bar.shape())
        for d in docks:
            probe.addTab(d.windowIcon(), self.short[d] if titled else "")
        return [probe.tabSizeHint(i).width() for i in range(probe.count())]

    def titled_tabs(self, bar: QTabBar, docks) -> set:
        """The indices of the tabs of ``bar`` that show their titles: all that fit in its width,
        the current tab first, then from the left; the others show their icons only."""
        titled, bare = self._widths(bar, docks, True), self._widths(bar, docks, False)
        total, shown = sum(bare), set()
        current = bar.currentIndex()
        for i in [current] + [k for k in range(len(docks)) if k != current]:
            if i == current or total + titled[i] - bare[i] <= bar.width():
                total += titled[i] - bare[i]
                shown.add(i)
        return shown

    def fit_titles(self) -> None:
        """Short titles on the tabs where they fit (see :meth:`titled_tabs`), icons on the others."""
        bare, titled = set(), set()  # a dock in two bars (Qt's old one, while it rearranges): titled
        for bar in list(self._bars):
            if not shiboken6.isValid(bar) or not bar.isVisible():
                continue
            docks = [self.dock_at(bar, i) for i in range(bar.count())]
            if not docks or None in docks:
                continue
            shown = self.titled_tabs(bar, docks)
            for i, d in enumerate(docks):
                (titled if i in shown else bare).add(d)
        for d, short in self.short.items():
            self._set_title(d, "" if d in bare - titled else short)

    def eventFilter(self, obj, event):
        kind = event.type()
        if kind == QEvent.Type.ChildPolished and obj is self.window and isinstance(event.child(), QTabBar):
            self._watch(event.child())
            self.refresh()
        elif kind == QEvent.Type.LayoutRequest and obj is self.window:  # docks tabbed, moved or restored
            self.refresh()
        elif kind == QEvent.Type.ToolTip and isinstance(obj, QTabBar):
            tip = self.tab_tip(obj, obj.tabAt(event.pos()))
            if tip:
                QToolTip.showText(event.globalPos(), tip, obj)
                return True
        elif kind in (QEvent.Type.Resize, QEvent.Type.Show, QEvent.Type.Hide) and isinstance(obj, QTabBar):
            self.refresh()
        return False


__all__ = ["DockTabs", "SHORT_TITLES", "full_title"]
