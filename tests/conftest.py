"""Shared test setup: make tests/ importable (helpers such as ``arms``), and end Qt cleanly."""
import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(__file__))


@pytest.hookimpl(tryfirst=True)
def pytest_unconfigure(config):
    """Delete the widgets the tests left (closed, not deleted) while the display still exists:
    otherwise the QApplication destroys them at interpreter exit, after Python has already
    freed the 3D view's OpenGL window, and a window container dereferences it (segfault)."""
    widgets = sys.modules.get("PySide6.QtWidgets")
    app = widgets.QApplication.instance() if widgets else None
    if app is None:
        return
    from PySide6.QtCore import QCoreApplication, QEvent

    for w in app.topLevelWidgets():
        w.deleteLater()
    QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)
    app.processEvents()
