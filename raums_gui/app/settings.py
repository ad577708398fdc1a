"""The application's settings (QSettings, INI) and readers for the values INI files give back
(a one-element list comes back as a string, a bool as "true")."""
from __future__ import annotations

import os

from PySide6.QtCore import QSettings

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
