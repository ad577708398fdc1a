"""A result table's columns as the interface shows them, in the installed language: the header
«τ₂ [Н·м]» (the quantity's symbol, the joint as a subscript, the unit in brackets — docs/glossary.md),
the named columns in words («кинетическая энергия [Дж]»), the character of motion of a link in
words («разгон»). The table itself, its files and its copies keep the core's names
(``tau2``, ``kinetic_energy``, ``accelerating``)."""
from __future__ import annotations

import re

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication

from ...analysis.numbers import subscript
from .units import unit_text

CONTEXT = "Columns"
SYMBOLS = {"q": "q", "qd": "q̇", "qdd": "q̈", "tau": "τ"}  # per-joint quantities: the same in every language
JOINT_WORDS = {"motion": QT_TRANSLATE_NOOP("Columns", "motion")}  # per-joint columns named by a word
NAMES = {
    "kinetic_energy": QT_TRANSLATE_NOOP("Columns", "kinetic energy"),
    "potential_energy": QT_TRANSLATE_NOOP("Columns", "potential energy"),
    "total_energy": QT_TRANSLATE_NOOP("Columns", "total energy"),
    "min_distance": QT_TRANSLATE_NOOP("Columns", "least distance"),
    "contact": QT_TRANSLATE_NOOP("Columns", "contact"),
    "contact_pair": QT_TRANSLATE_NOOP("Columns", "contact pair"),
}
MOTION_WORDS = {  # problems.results.MOTION_LABELS
    "rest": QT_TRANSLATE_NOOP("Columns", "rest"),
    "accelerating": QT_TRANSLATE_NOOP("Columns", "accelerating"),
    "decelerating": QT_TRANSLATE_NOOP("Columns", "decelerating"),
    "uniform": QT_TRANSLATE_NOOP("Columns", "uniform"),
    "at-limit": QT_TRANSLATE_NOOP("Columns", "at limit"),
    "blocked": QT_TRANSLATE_NOOP("Columns", "blocked"),
}
_PER_JOINT = re.compile(r"(qdd|qd|q|tau|motion)(\d+)")
def column_title(name: str) -> str:
    """The title of the column ``name`` of a result table: "τ₂" for ``tau2``, "q̇₃" for ``qd3``,
    the word for a named column; an unknown name as it is."""
    m = _PER_JOINT.fullmatch(name)
    if m:
        key, joint = m.groups()
        symbol = SYMBOLS.get(key) or QCoreApplication.translate(CONTEXT, JOINT_WORDS[key])
        return symbol + subscript(joint)
    return QCoreApplication.translate(CONTEXT, NAMES[name]) if name in NAMES else name


def column_header(column) -> str:
    """"τ₂ [Н·м]": the column's title and unit (a ``problems.results.Column``) in the installed language."""
    title = column_title(column.name)
    return f"{title} [{unit_text(column.unit)}]" if column.unit else title


def label_text(label: str) -> str:
    """A label of a label column in the installed language: the character of motion in words
    («разгон»); other labels (the names of a contact pair) as they are."""
    return QCoreApplication.translate(CONTEXT, MOTION_WORDS[label]) if label in MOTION_WORDS else label


__all__ = ["column_header", "column_title", "label_text", "SYMBOLS"]
