"""The records the actions table (:mod:`raums_gui.app.actions.table`) is written in.

An entry of a menu or a toolbar is one of: the id of an :class:`Action` of the table; a dotted
attribute of the window naming a QAction, a QMenu or a list of QActions made elsewhere (e.g.
``"tree_panel.actionAddLink"``, ``"view_toggles"``); a :class:`Submenu`; a :class:`MenuButton`
(toolbars only); or ``None``, a separator.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Optional, Union

from PySide6.QtGui import QAction

# "files.open_file": a dotted attribute of the window, called (with the checked state, for a
# checkable action) when the action fires; or f(window) / f(window, checked)
Callback = Union[str, Callable]


@dataclass(frozen=True)
class Action:
    """One QAction of the window; ``id`` is its objectName and the window's attribute."""

    id: str
    text: str
    call: Optional[Callback] = None
    shortcuts: tuple = ()  # key sequences ("Ctrl+S"), the first one the primary
    icon: str = ""  # resources/icons/<icon>.svg
    tip: str = ""  # status tip; the tool tip adds the primary shortcut
    checkable: bool = False
    checked: bool = False
    enabled: bool = True
    role: Optional[QAction.MenuRole] = None
    make: Optional[Callable] = None  # f(window, text) -> QAction: an action Qt makes (the undo stack's)


@dataclass(frozen=True)
class Submenu:
    """A submenu the window owns (objectName ``id``, the window's attribute ``attr``), filled by
    ``fill`` (a dotted attribute of the window, called with the menu, or f(window, menu)) each
    time it opens."""

    id: str
    attr: str
    text: str
    fill: Union[str, Callable]
    icon: str = ""


@dataclass(frozen=True)
class Menu:
    """A menu of the menu bar (objectName ``id``) and its entries (module docstring)."""

    id: str
    text: str
    items: tuple


@dataclass(frozen=True)
class MenuButton:
    """A toolbar button that pops up ``menu`` (a dotted attribute of the window)."""

    menu: str
    icon: str
    tip: str


@dataclass(frozen=True)
class Toolbar:
    """A toolbar (objectName ``id``, the window's attribute ``attr``); the actions of
    ``text_beside_icon`` show their text as well."""

    id: str
    attr: str
    text: str
    items: tuple
    text_beside_icon: tuple = ()
