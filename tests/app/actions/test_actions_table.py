"""The actions table and what the main window built from it agree: every declared action exists
once, under its objectName, with its text, shortcuts and callback, in the menu the table puts it
in (in the table's order); the toolbar holds the table's entries; no two actions share a key."""
from __future__ import annotations

from operator import attrgetter

from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QMenu

from raums_gui.app.actions import ACTIONS, MENUS, TOOLBAR
from raums_gui.app.actions.specs import Action, MenuButton, Submenu


def _expected_entries(window, items) -> list:
    """What each entry of a declared menu should show up as: ("action", objectName), ("menu",
    the QMenu) or ("separator",); a dotted attribute naming a list stands for its actions."""
    declared = {spec.id for spec in ACTIONS}
    out = []
    for item in items:
        if item is None:
            out.append(("separator",))
        elif isinstance(item, Submenu):
            out.append(("menu", item.id))
        elif item in declared:
            out.append(("action", item))
        else:
            thing = attrgetter(item)(window)
            if isinstance(thing, QMenu):
                out.append(("menu", thing.objectName() or thing.title()))
            elif isinstance(thing, QAction):
                out.append(("action", thing.objectName()))
            else:
                out += [("action", a.objectName()) for a in thing]
    return out


def _shown_entries(menu: QMenu) -> list:
    out = []
    for a in menu.actions():
        if a.isSeparator():
            out.append(("separator",))
        elif a.menu() is not None:
            out.append(("menu", a.menu().objectName() or a.menu().title()))
        else:
            out.append(("action", a.objectName()))
    return out


def test_every_declared_action_exists_once_with_its_text_and_shortcuts(window):
    ids = [spec.id for spec in ACTIONS]
    assert len(ids) == len(set(ids))
    for spec in ACTIONS:
        found = [a for a in window.findChildren(QAction) if a.objectName() == spec.id]
        assert len(found) == 1, spec.id
        a = found[0]
        assert getattr(window, spec.id) is a
        assert a.text() == spec.text, spec.id
        assert a.shortcuts() == [QKeySequence(k) for k in spec.shortcuts], spec.id
        assert a.isCheckable() == spec.checkable, spec.id
        if spec.icon:
            assert not a.icon().isNull(), spec.id
        if isinstance(spec.call, str):
            assert callable(attrgetter(spec.call)(window)), spec.call


def test_no_two_actions_share_a_key(window):
    keys = [k.toString() for spec in ACTIONS for k in getattr(window, spec.id).shortcuts()]
    assert len(keys) == len(set(keys)), sorted(k for k in keys if keys.count(k) > 1)


def test_each_menu_holds_the_declared_entries_in_order(window):
    bar_menus = [a.menu() for a in window.menuBar().actions()]
    assert [m.objectName() for m in bar_menus] == [spec.id for spec in MENUS]
    for spec, menu in zip(MENUS, bar_menus):
        assert menu.title() == spec.text
        assert window.menus[spec.id] is menu
        assert _shown_entries(menu) == _expected_entries(window, spec.items), spec.id


def test_every_declared_action_is_in_exactly_one_menu(window):
    placed = [entry[1] for menu in window.menus.values() for entry in _shown_entries(menu) if entry[0] == "action"]
    for spec in ACTIONS:
        assert placed.count(spec.id) == 1, spec.id


def test_the_toolbar_holds_the_declared_entries(window):
    shown = [a for a in window.toolbar.actions()]
    assert window.toolbar.objectName() == TOOLBAR.id
    expected = [item for item in TOOLBAR.items if item is not None]
    widgets = [window.toolbar.widgetForAction(a) for a in shown if not a.isSeparator()]
    assert len(widgets) == len(expected)
    for item, action, widget in zip(expected, [a for a in shown if not a.isSeparator()], widgets):
        if isinstance(item, MenuButton):
            assert widget.menu() is attrgetter(item.menu)(window)
        elif item in {spec.id for spec in ACTIONS}:
            assert action.objectName() == item
        else:
            assert action is attrgetter(item)(window)
    assert sum(a.isSeparator() for a in shown) == TOOLBAR.items.count(None)


def test_a_declared_action_runs_its_callback(window, fake_dialogs):
    spec = next(s for s in ACTIONS if s.id == "actionCheckScene")
    assert isinstance(spec, Action) and callable(spec.call)
    window.actionCheckScene.trigger()
    assert fake_dialogs.infos[-1][0] == "Scene check"
    window.actionShortcuts.trigger()
    listed = fake_dialogs.infos[-1][1]
    for spec in ACTIONS:
        for keys in spec.shortcuts:
            assert QKeySequence(keys).toString(QKeySequence.SequenceFormat.NativeText) in listed, spec.id
