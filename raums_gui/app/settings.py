"""The application's settings (QSettings, INI), readers for the values INI files give back
(a one-element list comes back as a string, a bool as "true"), and a window's saved geometry and
layout (``window/geometry``, ``window/state``)."""
from __future__ import annotations

import os

from PySide6.QtCore import QByteArray, QSettings
from PySide6.QtGui import QGuiApplication

from . import APPLICATION, ORGANIZATION


def settings() -> QSettings:
    """The application's settings (INI); ``$RAUMS_GUI_CONFIG_DIR`` redirects them (tests)."""
    folder = os.environ.get("RAUMS_GUI_CONFIG_DIR")
    if folder:
        return QSettings(os.path.join(folder, "raums-gui.ini"), QSettings.Format.IniFormat)
    return QSettings(QSettings.Format.IniFormat, QSettings.Scope.UserScope, ORGANIZATION, APPLICATION)


def as_list(value) -> list:
    """A stored list of strings (None or "" -> [])."""
    if value is None:
        return []
    if isinstance(value, str):
        return [value] if value else []
    return [str(v) for v in value]


def as_bool(value, default: bool) -> bool:
    """A stored bool (None -> ``default``)."""
    if value is None:
        return default
    if isinstance(value, str):
        return value.lower() in ("1", "true", "yes")
    return bool(value)


def as_int(value, default: int) -> int:
    """A stored whole number (None or not one -> ``default``)."""
    try:
        return int(value)
    except (TypeError, ValueError):
        return default


def restore_window(window, state_version: int) -> None:
    """``window``'s geometry and dock layout as last saved (layouts of another
    ``state_version`` are ignored); without a saved geometry, 1600×1000 px centred on the screen."""
    s = settings()
    geometry = s.value("window/geometry")
    if isinstance(geometry, (QByteArray, bytes)) and geometry:
        window.restoreGeometry(QByteArray(geometry))
    else:
        screen = QGuiApplication.primaryScreen()
        avail = screen.availableGeometry() if screen else None
        w, h = 1600, 1000
        if avail is not None and avail.width() > 200:
            w, h = min(w, avail.width() - 40), min(h, avail.height() - 40)
        window.resize(w, h)
        if avail is not None:
            window.move(avail.center() - window.rect().center())
    state = s.value("window/state")
    if isinstance(state, (QByteArray, bytes)) and state:
        window.restoreState(QByteArray(state), state_version)


def save_window(window, state_version: int) -> None:
    """Keep ``window``'s geometry and dock layout for the next start (the settings written out)."""
    s = settings()
    s.setValue("window/geometry", window.saveGeometry())
    s.setValue("window/state", window.saveState(state_version))
    s.sync()
