"""Unit symbols for display: the scene's (SI, Latin letters) in the installed language — Cyrillic
in Russian per GOST 8.417 (Н·м, рад/с, кг·м²). Files and places keep the scene's symbols."""
from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication

CONTEXT = "Units"
UNITS = frozenset((  # the symbols that have a translation
    QT_TRANSLATE_NOOP("Units", "m"), QT_TRANSLATE_NOOP("Units", "kg"), QT_TRANSLATE_NOOP("Units", "s"),
    QT_TRANSLATE_NOOP("Units", "N"), QT_TRANSLATE_NOOP("Units", "N·m"), QT_TRANSLATE_NOOP("Units", "kg·m²"),
    QT_TRANSLATE_NOOP("Units", "m/s"), QT_TRANSLATE_NOOP("Units", "m/s²"), QT_TRANSLATE_NOOP("Units", "rad"),
    QT_TRANSLATE_NOOP("Units", "rad/s"), QT_TRANSLATE_NOOP("Units", "rad/s²"),
    QT_TRANSLATE_NOOP("Units", "/s"), QT_TRANSLATE_NOOP("Units", "°/s"),
    QT_TRANSLATE_NOOP("Units", "N·m·s/rad"), QT_TRANSLATE_NOOP("Units", "N·s/m"), QT_TRANSLATE_NOOP("Units", "W"),
    QT_TRANSLATE_NOOP("Units", "J"),
))


def unit_text(unit: str) -> str:
    """``unit`` (as the scene writes it: "N·m", "rad/s") in the installed language; a symbol
    without a translation (°, an empty unit) as it is."""
    return QCoreApplication.translate(CONTEXT, unit) if unit in UNITS else unit


__all__ = ["unit_text", "UNITS"]
