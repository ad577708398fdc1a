"""The desktop application (the only Qt code of raums_gui).

``create_main_window(scene_path=None)`` builds the main window; ``run(scene_path=None)`` starts
the application and returns its exit status; :func:`raums_gui.app.application.application` is the
QApplication, set up once.
"""
from __future__ import annotations

from pathlib import Path

ORGANIZATION = "RAUMS"
APPLICATION = "RAUMS GUI"
REPO_ROOT = Path(__file__).resolve().parents[2]
RESOURCES = REPO_ROOT / "resources"
SCENES = REPO_ROOT / "scenes"

_icons: dict = {}


def icon(name: str):
    """The icon ``resources/icons/<name>.svg`` (an empty icon when it is missing)."""
    from PySide6.QtGui import QIcon

    if name not in _icons:
        path = RESOURCES / "icons" / f"{name}.svg"
        _icons[name] = QIcon(str(path)) if path.exists() else QIcon()
    return _icons[name]


def plural(count: int, word: str) -> str:
    """"1 warning", "2 warnings"."""
    return f"{count} {word}{'s' if count != 1 else ''}"


def create_main_window(scene_path=None, deferred: bool = False):
    """The main window on ``scene_path`` (or on the bundled example scene, else a new one);
    ``deferred``: its analysis views and Study dock made after it shows."""
    from .main_window import create_main_window as _create

    return _create(scene_path, deferred)


def run(scene_path=None, language=None, preload=None) -> int:
    """Run the desktop application (in ``language``, "en" or "ru"; None: the chosen or the
    system's); returns the exit status. ``preload``: a callable giving the kernels' warm-up steps,
    loaded in the background once the window shows (see :mod:`raums_gui.app.threads.kernel_preload`)."""
    from .application import run as _run

    return _run(scene_path, language, preload)


__all__ = ["create_main_window", "run", "icon", "plural", "ORGANIZATION", "APPLICATION"]
