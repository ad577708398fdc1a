"""The application object and the process-wide settings of the GUI, made once:
:func:`application` (the QApplication with names, language, style, palette, icon, the pyqtgraph
workarounds of :mod:`raums_gui.app.compat`, garbage collection on the GUI thread and the
interpreter's switch interval) and :func:`run` (the desktop application)."""
from __future__ import annotations

import gc
import sys
import time
import traceback
from typing import Optional

from PySide6.QtCore import QCoreApplication, QEvent, QObject, QTimer
from PySide6.QtGui import QColor, QPalette
from PySide6.QtWidgets import QApplication

from . import APPLICATION, ORGANIZATION, RESOURCES, compat, i18n, icon
from .threads import kernel_preload, running

# The interpreter hands its lock to a waiting thread every SWITCH_INTERVAL s (Python's default:
# 5 ms). While a run or an analysis job computes in a worker thread, the GUI thread enters Python
# hundreds of times a repaint (model data, paint hooks) and each entry may wait that long for the
# worker's Python parts (between the nogil kernels). With no other thread waiting it costs nothing.
SWITCH_INTERVAL = 0.0005

_PALETTE = {
    QPalette.ColorRole.Window: "#eef1f4", QPalette.ColorRole.WindowText: "#1f2a33",
    QPalette.ColorRole.Base: "#ffffff", QPalette.ColorRole.AlternateBase: "#f6f8fa",
    QPalette.ColorRole.Text: "#1f2a33", QPalette.ColorRole.Button: "#f4f6f8",
    QPalette.ColorRole.ButtonText: "#1f2a33", QPalette.ColorRole.Highlight: "#2f7fd8",
    QPalette.ColorRole.HighlightedText: "#ffffff", QPalette.ColorRole.ToolTipBase: "#fffef0",
    QPalette.ColorRole.ToolTipText: "#1f2a33", QPalette.ColorRole.PlaceholderText: "#98a4ad",
    QPalette.ColorRole.Link: "#1e88e5", QPalette.ColorRole.Mid: "#c9d1d8", QPalette.ColorRole.Dark: "#9aa6b0",
    QPalette.ColorRole.Light: "#ffffff", QPalette.ColorRole.Midlight: "#e3e8ec",
}
_DISABLED_TEXT = "#a0aab2"
_COLLECTOR: dict = {"collector": None}  # the GuiThreadCollector (it lives as long as the application)


class GuiThreadCollector(QObject):
    """Python's cyclic garbage collector on the GUI thread only: automatic collection off, a
    timer every :attr:`INTERVAL_MS` collects as the interpreter would (young generations past
    their thresholds), full collections at most every :attr:`FULL_EVERY_S` and not while a
    worker thread runs (they pause the GUI; the automatic ones took up to a second in the tests).

    Why: the solver and the analysis jobs run Python in worker threads; an automatic collection
    that starts there deletes the Qt objects of unreachable cycles (closed windows, cleared plot
    items) in that thread. When the GUI thread deletes Qt objects at the same time, each waits
    for the other for good — the worker in ~QObject for the interpreter lock, the GUI thread in
    ~QAction for Qt's lock the worker holds (seen in the offscreen tests). pyqtgraph's
    ``GarbageCollector`` does the same with a 0.5 s timer, whose young collections grow to 50 ms
    and more here."""

    INTERVAL_MS = 50
    FULL_EVERY_S = 30.0

    def __init__(self, parent=None):
        super().__init__(parent)
        self.threshold = gc.get_threshold()
        self.last_full = time.monotonic()
        gc.disable()
        self.timer = QTimer(self)
        self.timer.setInterval(self.INTERVAL_MS)
        self.timer.timeout.connect(self.check)
        self.timer.start()

    def check(self) -> None:
        (c0, c1, c2), (t0, t1, t2) = gc.get_count(), self.threshold
        if c0 <= t0:
            return
        generation = 0
        if c1 >= t1:
            generation = 1
            if c2 >= t2 and time.monotonic() - self.last_full >= self.FULL_EVERY_S and not running():
                generation = 2
        gc.collect(generation)
        if generation == 2:
            self.last_full = time.monotonic()


def light_palette() -> QPalette:
    """The application's light palette (disabled text greyed)."""
    p = QPalette()
    for role, color in _PALETTE.items():
        p.setColor(role, QColor(color))
    for role in (QPalette.ColorRole.WindowText, QPalette.ColorRole.Text, QPalette.ColorRole.ButtonText):
        p.setColor(QPalette.ColorGroup.Disabled, role, QColor(_DISABLED_TEXT))
    return p


def _configure(app: QApplication, language: Optional[str]) -> None:
    """What the whole process shares, set on the first call of :func:`application`."""
    app.setOrganizationName(ORGANIZATION)
    if app.applicationName() == "" or app.applicationName().startswith("python"):
        app.setApplicationName(APPLICATION)
    i18n.install(i18n.choose_language(language))
    app.setApplicationDisplayName("RAUMS")
    app.setWindowIcon(icon("raums"))
    app.setStyle("Fusion")
    app.setPalette(light_palette())
    style = RESOURCES / "style.qss"
    if style.exists():
        app.setStyleSheet(style.read_text(encoding="utf-8"))
    compat.apply()
    # the GUI thread stays responsive while workers run Python (see SWITCH_INTERVAL)
    sys.setswitchinterval(SWITCH_INTERVAL)
    # collections only on the GUI thread, never in a worker (see GuiThreadCollector)
    _COLLECTOR["collector"] = GuiThreadCollector(app)
    app.setProperty("raumsConfigured", True)


def application(language: Optional[str] = None) -> QApplication:
    """The QApplication (made when there is none), set up once (:func:`_configure`), in
    ``language`` ("en", "ru") or the one :func:`raums_gui.app.i18n.choose_language` picks."""
    app = QApplication.instance()
    if app is None:
        app = QApplication(sys.argv[:1])
    if not app.property("raumsConfigured"):
        _configure(app, language)
    elif language is not None:
        i18n.install(language)
    return app


class _FirstPaint(QObject):
    """Calls ``fn()`` on the event loop's next turn after ``widget``'s first paint, once
    (:func:`after_first_paint`)."""

    def __init__(self, widget, fn):
        super().__init__(widget)
        self.fn = fn
        widget.installEventFilter(self)

    def eventFilter(self, obj, event):
        if event.type() == QEvent.Type.Paint and self.fn is not None:
            fn, self.fn = self.fn, None
            obj.removeEventFilter(self)
            QTimer.singleShot(0, fn)
        return False


def after_first_paint(widget, fn) -> None:
    """Call ``fn()`` once ``widget`` has painted for the first time (on the next turn of the
    event loop): the window is on the screen, the rest can load."""
    _FirstPaint(widget, fn)


def run(scene_path=None, language: Optional[str] = None, preload=None) -> int:
    """Run the desktop application on ``scene_path`` (see :func:`create_main_window`) in
    ``language`` (None: :func:`raums_gui.app.i18n.choose_language`); returns the exit status. An
    unexpected error is printed, the work autosaved, the status bar told. The window shows first;
    its analysis views and Study dock are made after (``deferred``). ``preload``: a callable
    giving the kernels' warm-up steps, loaded off the GUI thread once the window has painted
    (:mod:`raums_gui.app.threads.kernel_preload`; the 3D view draws the arm when its step is done)."""
    from .main_window import create_main_window

    app = application(language)
    if preload is not None:
        kernel_preload.announce(app)
    window = create_main_window(scene_path, deferred=True)
    if preload is not None:
        from .viewport.gl_view import gl_available

        imports = ("pyqtgraph.opengl",) if gl_available() else ()  # the 3D view's, off the GUI thread
        after_first_paint(window, lambda: kernel_preload.start(preload, imports))
    window.show()

    def excepthook(kind, value, tb):
        print("".join(traceback.format_exception(kind, value, tb)), file=sys.stderr)
        window.autosave.write_now()
        text = QCoreApplication.translate("Application", "Internal error: %1 (details on the console)")
        window.statusBar().showMessage(text.replace("%1", str(value)), 15000)

    sys.excepthook = excepthook
    return app.exec()


__all__ = ["application", "run", "after_first_paint", "light_palette", "GuiThreadCollector", "SWITCH_INTERVAL"]
