"""The interface language: which one (``raums gui --lang``, ``$RAUMS_LANG``, the saved choice of
View → Language, the system locale), its translators (RAUMS's catalogue
``resources/translations/raums_<lang>.qm`` and Qt's own ``qtbase_<lang>.qm``, so that standard
dialogs and buttons speak it too), the locale numbers are shown in (a decimal comma in Russian;
files stay locale-independent) and the validator's findings in that language.

English is the source language: its catalogue holds only the plural forms. A change of language takes effect at the
next start (docs/i18n.md says why).
"""
from __future__ import annotations

import os
import sys
from typing import Optional

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QLibraryInfo, QLocale, QTranslator

from ..analysis.numbers import format_number
from ..model.validation import SceneError
from ..model.validation_messages import CONTEXT as VALIDATION, KIND_ARGS, KINDS, TEMPLATES, fill
from . import RESOURCES
from .settings import settings

LANGUAGES = {"en": "English", "ru": "Русский"}  # code -> the language's name in itself
ENV = "RAUMS_LANG"
SETTING = "ui/language"
TRANSLATIONS = RESOURCES / "translations"

_LOCALES = {"en": (QLocale.Language.English, QLocale.Country.UnitedStates),
            "ru": (QLocale.Language.Russian, QLocale.Country.Russia)}
_state: dict = {"language": "en", "translators": []}


def _known(language: str) -> str:
    """``language`` when RAUMS has it; a ValueError otherwise."""
    if language not in LANGUAGES:
        raise ValueError(f"unknown language {language!r} (known: {', '.join(LANGUAGES)})")
    return language


def system_language() -> str:
    """"ru" when the system locale is Russian, else "en"."""
    return "ru" if QLocale.system().language() == QLocale.Language.Russian else "en"


def saved_language() -> Optional[str]:
    """The language chosen in View → Language (None when none was chosen)."""
    value = settings().value(SETTING)
    return value if value in LANGUAGES else None


def save_language(language: str) -> None:
    """Keep ``language`` for the next start."""
    _known(language)
    s = settings()
    s.setValue(SETTING, language)
    s.sync()


def override() -> Optional[str]:
    """The language ``$RAUMS_LANG`` asks for (None when unset; an unknown value is ignored)."""
    value = os.environ.get(ENV, "").strip().lower()
    return value if value in LANGUAGES else None


def choose_language(option: Optional[str] = None) -> str:
    """The language to start in: ``option`` (``--lang``), else ``$RAUMS_LANG``, else the saved
    choice, else the system locale's (English when it is neither Russian nor English)."""
    if option is not None:
        return _known(option)
    return override() or saved_language() or system_language()


def install(language: str) -> None:
    """Make ``language`` the application's: its translators replace the previous ones and
    QLocale's default becomes its locale (no group separators, so shown numbers copy back into
    fields). Widgets made afterwards speak it."""
    app = QCoreApplication.instance()
    _known(language)
    for t in _state["translators"]:
        app.removeTranslator(t)
        t.deleteLater()
    _state["translators"] = []
    ours = QTranslator(app)  # English: the plural forms only ("1 sample", "2 samples")
    if not ours.load(f"raums_{language}.qm", str(TRANSLATIONS)):
        raise FileNotFoundError(f"{TRANSLATIONS / f'raums_{language}.qm'}: the translation cannot be loaded")
    if language != "en":
        qt = QTranslator(app)
        qt_folder = QLibraryInfo.path(QLibraryInfo.LibraryPath.TranslationsPath)
        if qt.load(f"qtbase_{language}.qm", qt_folder):
            app.installTranslator(qt)
            _state["translators"].append(qt)
        else:  # Qt without its catalogues (a stripped install): only its own dialogs stay English
            print(f"raums: Qt's qtbase_{language}.qm is not in {qt_folder}", file=sys.stderr)
    app.installTranslator(ours)
    _state["translators"].append(ours)
    loc = QLocale(*_LOCALES[language])
    loc.setNumberOptions(QLocale.NumberOption.OmitGroupSeparator)
    QLocale.setDefault(loc)
    _state["language"] = language


def language() -> str:
    """The installed language ("en" until :func:`install` is called)."""
    return _state["language"]


def number(value, digits: int = 6, scale: float = 0.0) -> str:
    """``value`` for display, in the installed language's locale ("0,25" in Russian): the one
    formatting of shown numbers, :func:`raums_gui.analysis.numbers.format_number` (``digits``
    significant digits, rounding noise beside ``scale`` as 0, typographic minus, "—" for nan)."""
    return format_number(value, digits, scale, QLocale().decimalPoint())


SEVERITIES = {"error": QT_TRANSLATE_NOOP("Validation", "error"),
              "warning": QT_TRANSLATE_NOOP("Validation", "warning")}


def severity_text(severity: str) -> str:
    """"error" or "warning" in the installed language."""
    return QCoreApplication.translate(VALIDATION, SEVERITIES[severity]) if severity in SEVERITIES else severity


def coded_text(code: str, args, english: str) -> str:
    """The message ``code`` with ``args`` in the installed language (a JSON value's kind among
    the arguments translated too); ``english`` when ``code`` is not one of the messages."""
    if code not in TEMPLATES:
        return english
    args = list(args)
    k = KIND_ARGS.get(code)
    if k is not None and k < len(args) and args[k] in KINDS:
        args[k] = QCoreApplication.translate(VALIDATION, KINDS[args[k]])
    return fill(QCoreApplication.translate(VALIDATION, TEMPLATES[code]), args)


def note_text(note) -> str:
    """A core note (a run's warning: :class:`~raums_gui.model.validation_messages.Note`) in the
    installed language; a plain string as it is."""
    code = getattr(note, "code", None)
    return str(note) if code is None else coded_text(code, note.params, str(note))


def problem_text(finding) -> str:
    """A finding's problem in the installed language (its English text when it has no code)."""
    return coded_text(finding.code, finding.args, finding.problem)


def finding_text(finding) -> str:
    """"place: problem" of a finding in the installed language (the place as in the file)."""
    return f"{finding.place}: {problem_text(finding)}"


def scene_error_text(error) -> str:
    """A :class:`~raums_gui.model.validation.SceneError`'s message ("file: place: problem") in the
    installed language (its English problem when it has no code)."""
    problem = coded_text(error.code, error.params, error.problem)
    where = ": ".join(p for p in (error.file, error.place) if p)
    return f"{where}: {problem}" if where else problem


def error_text(error: Exception) -> str:
    """What a ValueError says, in the installed language when it has a code (a
    :class:`~raums_gui.model.validation.SceneError`, a
    :class:`~raums_gui.model.validation_messages.CodedValueError`), else as it is."""
    if isinstance(error, SceneError):
        return scene_error_text(error)
    return coded_text(getattr(error, "code", ""), getattr(error, "params", ()), str(error))


__all__ = ["coded_text", "error_text", "scene_error_text", "LANGUAGES", "choose_language", "install", "language", "save_language", "saved_language",
           "system_language", "override", "number", "finding_text", "problem_text", "severity_text"]
