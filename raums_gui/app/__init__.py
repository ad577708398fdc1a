"""The desktop application (the only Qt code of raums_gui).

``create_main_window(scene_path=None)`` builds the main window; ``run(scene_path=None)`` starts
the application and returns its exit status; :func:`raums_gui.app.application.application` is the
QApplication, set up once.
"""
from __future__ import annotations

from pathlib import Path
from typing import Optional

ORGANIZATION = "RAUMS"
APPLICATION = "RAUMS GUI"
REPO_ROOT = Path(__file__).resolve().parents[2]
SHARE = "share/raums-gui"  # where an installed wheel puts resources/, scenes/ and docs/ (pyproject's data-files)


def installed_share() -> Optional[Path]:
    """``<prefix>/share/raums-gui`` of the installed distribution (wherever its scheme put the data
    files: a venv, the system, ``--user``), found through its file record; None without one."""
    from importlib import metadata

    try:
        files = metadata.distribution("raums-gui").files or ()
    except metadata.PackageNotFoundError:
        return None
    for f in files:
        if f.as_posix().endswith(f"{SHARE}/resources/style.qss"):
            return Path(f.locate()).resolve().parents[1]
    return None


def data_root() -> Path:
    """The folder holding ``resources/``, ``scenes/`` and ``docs/``: the source tree (a checkout or an
    editable install), else the installed wheel's :func:`installed_share` (the source tree's path
    when neither has them, so that messages name a place)."""
    if (REPO_ROOT / "resources").is_dir():
        return REPO_ROOT
    return installed_share() or REPO_ROOT


DATA_ROOT = data_root()
RESOURCES = DATA_ROOT / "resources"
SCENES = DATA_ROOT / "scenes"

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
