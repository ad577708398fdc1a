"""Shared test setup: make tests/ importable (helpers such as ``arms``), and end Qt cleanly."""
import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(__file__))


@pytest.hookimpl(tryfirst=True)
def pytest_unconfigure(config):
    """Under X, delete the closed 3D views the GL tests left before the interpreter exits:
    otherwise the QApplication destroys them at exit, after Python has already freed their
    OpenGL window, and the window container dereferences it (a segfault after all tests
    passed). Only those widgets, only under X: nothing else needs it."""
    widgets = sys.modules.get("PySide6.QtWidgets")
    app = widgets.QApplication.instance() if widgets else None
    if app is None or app.platformName() != "xcb":
        return
    from PySide6.QtCore import QCoreApplication, QEvent

    for w in app.topLevelWidgets():
        if any(type(c).__name__ == "QWidget" and c.metaObject().className() == "QWindowContainer"
               for c in w.findChildren(widgets.QWidget)):
            w.deleteLater()
    QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)
