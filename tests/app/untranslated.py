"""Finding text left in English in a Russian interface: a walker over menus, toolbars and widgets
that collects every visible text (titles, labels, tool and status tips, items, column headers),
and a rule for what may stay in Latin letters (units, symbols, acronyms, shortcuts, file, robot
and component names, places in the scene file).

Use: ``leftovers(menu_texts(window.menuBar()) + widget_texts(window), allowed={"arm"})`` is the
list of (where, text) still in English; extend :data:`ALLOWED` only with words that stay
untranslated in Russian too.
"""
from __future__ import annotations

import re

from PySide6.QtCore import Qt
from PySide6.QtWidgets import (
    QAbstractButton, QAbstractItemView, QComboBox, QDockWidget, QGroupBox, QLabel, QLineEdit, QMenu, QTableView,
    QTabBar, QTabWidget, QToolButton, QTreeView, QWidget,
)

# words that stay as they are in a Russian interface
ALLOWED = {
    # acronyms, formats, programs
    "RAUMS", "URDF", "CSV", "TSV", "XLSX", "PNG", "SVG", "HTML", "JSON", "ROS", "MuJoCo", "Pinocchio", "FCL",
    "DH", "RK4", "RK45", "GOST", "OpenGL", "Qt",
    # keys
    "Ctrl", "Shift", "Alt", "Esc", "Del", "Delete", "Enter", "Tab", "Home", "End", "PgUp", "PgDown",
    # units and symbols written in Latin letters (SI symbols per GOST 8.417 are Cyrillic in Russian: Н·м, рад/с)
    "rad", "deg",
    # keys of the scene file that messages name (inertia components)
    "ixx", "iyy", "izz", "ixy", "ixz", "iyz",
    # the language's own name in View → Language
    "English",
    # robot names of the bundled examples (Help → Examples)
    "PUMA", "SCARA", "Adept", "Cobra", "UR",
}

_WORD = re.compile(r"[A-Za-z][A-Za-z]+")
# spans that are not words of the language: places in a scene file (manipulator.links[2].mass), file
# names (arm.json), paths, quoted keys ('dh'), identifiers with underscores (c_pos), shortcuts (Ctrl+Shift+S)
_NOT_WORDS = re.compile(
    r"[\w.]*\[[^\]]*\][\w.\[\]]*"  # a place with an index
    r"|\b\w+(?:\.\w+)+\b"  # dotted names, files
    r"|\S*[/\\]\S*"  # paths
    r"|'[^']*'"  # quoted keys and names
    r"|\b\w*_\w*\b"  # identifiers
    r"|\b(?:Ctrl|Shift|Alt|Meta)\+\S+"  # shortcuts
)


def english_words(text: str, allowed=()) -> list:
    """The Latin-letter words of ``text`` that are neither in :data:`ALLOWED` nor in ``allowed``
    (after dropping places, file names, paths, quoted keys, identifiers and shortcuts)."""
    keep = ALLOWED | set(allowed)
    stripped = _NOT_WORDS.sub(" ", text.replace("&", ""))
    return [w for w in _WORD.findall(stripped) if w not in keep]


def leftovers(items, allowed=()) -> list:
    """The (where, text) of ``items`` that hold an English word (see :func:`english_words`)."""
    return [(where, text) for where, text in items if english_words(text, allowed)]


def _action_texts(where: str, action) -> list:
    out = []
    for kind, text in (("text", action.text()), ("toolTip", action.toolTip()), ("statusTip", action.statusTip())):
        if text:
            out.append((f"{where}/{action.objectName() or action.text()}.{kind}", text))
    return out


def menu_texts(menu_bar_or_menu, where: str = "") -> list:
    """(where, text) of every menu title, action text, tool tip and status tip under a menu bar or a
    menu, submenus included; each menu's ``aboutToShow`` is emitted first, so menus filled when
    they open (recent files, languages) are filled."""
    out = []
    menu = menu_bar_or_menu
    if isinstance(menu, QMenu):
        menu.aboutToShow.emit()
        where = f"{where}/{menu.objectName() or menu.title()}"
        out.append((where + ".title", menu.title()))
    for action in menu.actions():
        if action.isSeparator():
            continue
        if action.menu() is not None:
            out += menu_texts(action.menu(), where)
        else:
            out += _action_texts(where, action)
    return out


def _model_headers(view: QAbstractItemView) -> list:
    model = view.model()
    if model is None:
        return []
    heads = [model.headerData(c, Qt.Orientation.Horizontal, Qt.ItemDataRole.DisplayRole)
             for c in range(model.columnCount())]
    return [str(h) for h in heads if h]


def widget_texts(root: QWidget, skip=None) -> list:
    """(where, text) of the visible texts of ``root`` and its child widgets: window and dock titles,
    labels, buttons, group boxes, tabs (of tab widgets and of tabbed docks), combo-box items, placeholders, column headers, tool tips,
    and the texts of the toolbars' and widgets' own actions; the widgets for which ``skip(widget)``
    is true are left out."""
    out = []
    for w in [root, *root.findChildren(QWidget)]:
        if skip is not None and skip(w):
            continue
        action = w.defaultAction() if isinstance(w, QToolButton) else None
        where = w.objectName() or (action.objectName() if action is not None else "") or type(w).__name__
        if isinstance(w, QMenu):
            continue  # walked by menu_texts
        texts = [("toolTip", w.toolTip())]
        if w.isWindow() or isinstance(w, QDockWidget):
            texts.append(("windowTitle", w.windowTitle()))
        if isinstance(w, (QLabel, QAbstractButton)):
            texts.append(("text", w.text()))
        if isinstance(w, QGroupBox):
            texts.append(("title", w.title()))
        if isinstance(w, QLineEdit):
            texts.append(("placeholder", w.placeholderText()))
        if isinstance(w, QTabWidget):
            texts += [(f"tab{k}", w.tabText(k)) for k in range(w.count())]
        if isinstance(w, QTabBar):  # the tabs of docks tabbed together
            texts += [(f"tab{k}", w.tabText(k)) for k in range(w.count())]
            texts += [(f"tabTip{k}", w.tabToolTip(k)) for k in range(w.count())]
        if isinstance(w, QComboBox):
            texts += [(f"item{k}", w.itemText(k)) for k in range(w.count())]
        if isinstance(w, (QTableView, QTreeView)):  # the views with column headers
            texts += [("header", h) for h in _model_headers(w)]
        out += [(f"{where}.{kind}", t) for kind, t in texts if t]
        for action in w.actions():
            if action.menu() is None and not action.isSeparator() and w is not root:
                out += _action_texts(where, action)
    return out
