"""Help → User Guide: ``docs/guide.<lang>.md`` rendered in a window of its own (a QTextBrowser;
images and links relative to the guide's folder).

The guide is looked for, in order, in ``$RAUMS_GUI_DOCS``, in the source tree's ``docs/`` (a checkout
or an editable install) and in ``<prefix>/share/raums-gui/docs`` (where an installed wheel puts the
documents: pyproject's data-files; found through the distribution's file record); the language is the application's (QLocale's), English when the guide
has no translation into it. Without a guide the window says where it looked.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Optional

from PySide6.QtCore import QCoreApplication, QLocale, Qt, QUrl
from PySide6.QtWidgets import QTextBrowser

from .. import REPO_ROOT, SHARE, icon, installed_share


def guide_folders() -> list:
    """The folders the guide is looked for in, in order (see the module docstring)."""
    folders = [Path(os.environ["RAUMS_GUI_DOCS"])] if os.environ.get("RAUMS_GUI_DOCS") else []
    share = installed_share()
    return folders + [REPO_ROOT / "docs", (share or Path(sys.prefix) / SHARE) / "docs"]


def guide_language() -> str:
    """The application's language as a two-letter code ("en", "ru")."""
    return QLocale().name().split("_")[0] or "en"


def guide_path(lang: Optional[str] = None, folders=None) -> Optional[Path]:
    """``guide.<lang>.md`` in the first of ``folders`` (default :func:`guide_folders`) that has it,
    else ``guide.en.md``; None without either."""
    names = [f"guide.{lang or guide_language()}.md", "guide.en.md"]
    folders = guide_folders() if folders is None else [Path(f) for f in folders]
    for name in dict.fromkeys(names):
        for folder in folders:
            if (folder / name).is_file():
                return folder / name
    return None


class UserGuideWindow(QTextBrowser):
    """The guide as a top-level window (objectName ``userGuide``): Markdown rendered by Qt; the
    guide of ``lang`` (default: the application's) looked for in ``folders`` (default: :func:`guide_folders`)."""

    def __init__(self, parent=None, lang: Optional[str] = None, folders=None):
        super().__init__(parent)
        self.setObjectName("userGuide")
        self.setWindowFlag(Qt.WindowType.Window)
        self.setWindowTitle(QCoreApplication.translate("UserGuide", "RAUMS User Guide"))
        self.setWindowIcon(icon("guide"))
        self.setOpenExternalLinks(True)
        self.resize(820, 720)
        self.path = guide_path(lang, folders)
        if self.path is None:
            places = "\n".join(f"- {f}" for f in (guide_folders() if folders is None else folders))
            text = QCoreApplication.translate("UserGuide", "# No user guide\n\nThe user guide (guide.%1.md) was "
                                              "not found. It was looked for in:\n\n%2")
            self.setMarkdown(text.replace("%1", lang or guide_language()).replace("%2", places))
            return
        self.document().setBaseUrl(QUrl.fromLocalFile(str(self.path.parent) + os.sep))
        self.setMarkdown(self.path.read_text(encoding="utf-8"))


def show_user_guide(window) -> UserGuideWindow:
    """Help → User Guide: the guide's window over ``window`` (one per main window, raised when open)."""
    guide = window.findChild(UserGuideWindow, "userGuide")
    if guide is None:
        guide = UserGuideWindow(window)
    guide.show()
    guide.raise_()
    guide.activateWindow()
    return guide


__all__ = ["UserGuideWindow", "guide_folders", "guide_path", "show_user_guide"]
