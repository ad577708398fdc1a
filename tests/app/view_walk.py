"""Walking a view of the Russian interface for English left: :func:`walk` gives the texts of
:func:`untranslated.widget_texts` and of the analysis plots (axes, legends, their Export entry);
:func:`english_left` reads rich text as plain and drops what stays in Latin letters in Russian too
(the test scenes' names, symbols, the integrators' and columns' names, file formats, commands).
Shared by the analysis views' and the Study dock's tests."""
from __future__ import annotations

import html
import re

from raums_gui.app.analysis.base import AnalysisPlot

from untranslated import english_words, widget_texts

# Latin letters that stay in a Russian view: the scenes' names (dropped whole), their links' names,
# symbols (qd, qdd: the plain-letter derivatives; Jm: the rotor inertia; LE / NE: the methods'
# subscripts; Fx…Mz; dt, dm; max, tr: the notation), the integrators' names in the scene file (euler,
# semi-implicit-euler, rk4), the result columns' names (tau2, contact), LaTeX's bmatrix and Dask
SCENE_NAMES = ("Planar 2-link arm (uniform thin rods, vertical plane)", "Test arm")
LINK_NAMES = {"upper", "fore", "hand", "link"}
SYMBOLS = {"qd", "qdd", "Jm", "LE", "NE", "Fx", "Fy", "Fz", "Mx", "My", "Mz", "dt", "max", "rk", "euler", "semi",
           "implicit", "tau", "contact", "dm", "tr", "LaTeX", "bmatrix", "Dask"}
ALLOWED = LINK_NAMES | SYMBOLS
_TAG = re.compile(r"<[^>]+>")
# the files' formats (raums-study, raums-drives) and the commands (raums study --spec)
_FORMAT = re.compile(r"\braums[- ][\w-]+(?: --[\w-]+)*")


def plot_texts(root) -> list:
    """(where, text) of the analysis plots' axis labels and legend entries under ``root``."""
    out = []
    for p in root.findChildren(AnalysisPlot):
        pi = p.getPlotItem()
        for side in ("left", "bottom"):
            label = pi.getAxis(side).labelText
            if label:
                out.append((f"{p.objectName()}.{side}", label))
        if p.legend is not None:
            out += [(f"{p.objectName()}.legend", label.text) for _, label in p.legend.items]
        out.append((f"{p.objectName()}.export", p.export_action.text()))
        out.append((f"{p.objectName()}.exportTip", p.export_action.statusTip()))
    return out


def english_left(items) -> list:
    """The (where, text) of ``items`` with an English word left, rich text read as plain."""
    out = []
    for where, text in items:
        plain = _FORMAT.sub(" ", html.unescape(_TAG.sub(" ", text)))
        for name in SCENE_NAMES:
            plain = plain.replace(name, " ")
        if english_words(plain, ALLOWED):
            out.append((where, text, english_words(plain, ALLOWED)))
    return out


def walk(widget) -> list:
    return widget_texts(widget) + plot_texts(widget)
