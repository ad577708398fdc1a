"""QActions, menus and toolbars made from the actions table (:mod:`raums_gui.app.actions.specs`)."""
from __future__ import annotations

from operator import attrgetter

from PySide6.QtCore import QSize, Qt
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QMenu, QToolBar, QToolButton

from .. import icon
from .specs import Action, MenuButton, Submenu, Toolbar


def resolve(window, path: str):
    """The window's dotted attribute ``path`` ("files.open_file")."""
    return attrgetter(path)(window)


def _connect(window, action: QAction, spec: Action) -> None:
    """``spec.call`` on the action's signal; a dotted name is looked up when the action fires."""
    call = spec.call
    if spec.checkable:
        if isinstance(call, str):
            action.toggled.connect(lambda checked: resolve(window, call)(checked))
        else:
            action.toggled.connect(lambda checked: call(window, checked))
    elif isinstance(call, str):
        action.triggered.connect(lambda _checked=False: resolve(window, call)())
    else:
        action.triggered.connect(lambda _checked=False: call(window))


def make_action(window, spec: Action) -> QAction:
    """The QAction of ``spec``, a child of ``window`` (its shortcuts live as long as the window)."""
    a = spec.make(window, spec.text) if spec.make is not None else QAction(spec.text, window)
    a.setObjectName(spec.id)
    if spec.icon:
        a.setIcon(icon(spec.icon))
    if spec.shortcuts:
        a.setShortcuts([QKeySequence(k) for k in spec.shortcuts])
    if spec.tip:
        a.setStatusTip(spec.tip)
        keys = a.shortcut().toString(QKeySequence.SequenceFormat.NativeText)
        a.setToolTip(f"{spec.tip} ({keys})" if keys else spec.tip)
    if spec.role is not None:
        a.setMenuRole(spec.role)
    a.setCheckable(spec.checkable)
    if spec.call is not None:
        _connect(window, a, spec)
    a.setChecked(spec.checked)
    if not spec.enabled:
        a.setEnabled(False)
    window.addAction(a)
    return a


def build_actions(window, specs) -> dict:
    """Every action of ``specs``, each also set as the window's attribute of its id; {id: QAction}."""
    actions = {}
    for spec in specs:
        if spec.id in actions:
            raise ValueError(f"the action {spec.id} is declared twice")
        actions[spec.id] = make_action(window, spec)
        setattr(window, spec.id, actions[spec.id])
    return actions


def _entry(window, item, actions: dict):
    """What a menu or toolbar entry names: a QAction, a QMenu or a list of QActions."""
    return actions[item] if item in actions else resolve(window, item)


def _add_to_menu(window, menu: QMenu, item, actions: dict) -> None:
    if item is None:
        menu.addSeparator()
    elif isinstance(item, Submenu):
        sub = menu.addMenu(icon(item.icon), item.text)
        sub.setObjectName(item.id)
        fill = item.fill
        if isinstance(fill, str):
            sub.aboutToShow.connect(lambda: resolve(window, fill)(sub))
        else:
            sub.aboutToShow.connect(lambda: fill(window, sub))
        setattr(window, item.attr, sub)
    else:
        thing = _entry(window, item, actions)
        if isinstance(thing, QMenu):
            menu.addMenu(thing)
        elif isinstance(thing, QAction):
            menu.addAction(thing)
        else:
            menu.addActions(list(thing))


def build_menus(window, specs, actions: dict) -> dict:
    """The menu bar's menus of ``specs``, in order; {id: QMenu}."""
    menus = {}
    for spec in specs:
        menu = window.menuBar().addMenu(spec.text)
        menu.setObjectName(spec.id)
        for item in spec.items:
            _add_to_menu(window, menu, item, actions)
        menus[spec.id] = menu
    return menus


def build_toolbar(window, spec: Toolbar, actions: dict) -> QToolBar:
    """The toolbar of ``spec`` at the top of the window, also its attribute ``spec.attr``."""
    tb = QToolBar(spec.text, window)
    tb.setObjectName(spec.id)
    tb.setIconSize(QSize(22, 22))
    tb.setMovable(True)
    window.addToolBar(Qt.ToolBarArea.TopToolBarArea, tb)
    for item in spec.items:
        if item is None:
            tb.addSeparator()
        elif isinstance(item, MenuButton):
            b = QToolButton(tb)
            b.setIcon(icon(item.icon))
            b.setToolTip(item.tip)
            b.setMenu(resolve(window, item.menu))
            b.setPopupMode(QToolButton.ToolButtonPopupMode.InstantPopup)
            tb.addWidget(b)
        else:
            tb.addAction(_entry(window, item, actions))
    for name in spec.text_beside_icon:
        tb.widgetForAction(actions[name]).setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextBesideIcon)
    setattr(window, spec.attr, tb)
    return tb


def menu_shortcuts(menus) -> list:
    """(keys, text) of every action with a shortcut in ``menus`` and their submenus, in menu order."""
    rows = []
    for menu in menus:
        for a in menu.actions():
            if a.menu() is not None:
                rows += menu_shortcuts([a.menu()])
            elif not a.isSeparator() and a.shortcuts():
                keys = ", ".join(k.toString(QKeySequence.SequenceFormat.NativeText) for k in a.shortcuts())
                rows.append((keys, a.text().replace("&", "").rstrip("…")))
    return rows
