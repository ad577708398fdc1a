"""View → Language: the interface languages, the one chosen checked; a choice is saved and
takes effect at the next start (docs/i18n.md says why)."""
from __future__ import annotations

from PySide6.QtCore import QCoreApplication
from PySide6.QtGui import QActionGroup
from PySide6.QtWidgets import QMenu

from .. import i18n
from ..dialogs import dialogs


def fill_language_menu(window, menu: QMenu) -> None:
    """One checkable action per language (objectName ``actionLanguage_<code>``, the text the
    language's name in itself); the saved choice, else the running language, is checked."""
    menu.clear()
    group = QActionGroup(menu)
    group.setExclusive(True)
    chosen = i18n.saved_language() or i18n.language()
    for code, name in i18n.LANGUAGES.items():
        action = menu.addAction(name)
        action.setObjectName(f"actionLanguage_{code}")
        action.setCheckable(True)
        action.setChecked(code == chosen)
        group.addAction(action)
        action.triggered.connect(lambda _checked=False, code=code: choose_language(window, code))


def choose_language(window, language: str) -> None:
    """Save ``language`` for the next start and say so (and when ``--lang`` or ``$RAUMS_LANG``
    decides instead)."""
    i18n.save_language(language)
    if language == i18n.language() and i18n.override() in (None, language):
        return
    text = QCoreApplication.translate("Language", "The interface will be in %1 from the next start of RAUMS.").replace(
        "%1", i18n.LANGUAGES[language])
    forced = i18n.override()
    if forced not in (None, language):
        text += "\n\n" + QCoreApplication.translate(
            "Language", "The environment variable RAUMS_LANG=%1 takes precedence over this choice; "
                        "remove it to use the choice.").replace("%1", forced)
    dialogs.info(window, QCoreApplication.translate("Language", "Language"), text)
