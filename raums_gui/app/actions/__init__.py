"""The main window's actions, menus and toolbar: declared as data in :mod:`.table` (records of
:mod:`.specs`), made into QActions, QMenus and a QToolBar by :mod:`.builder`."""
from .builder import build_actions, build_menus, build_toolbar, menu_shortcuts
from .table import ACTIONS, MENUS, TOOLBAR

__all__ = ["ACTIONS", "MENUS", "TOOLBAR", "build_actions", "build_menus", "build_toolbar", "menu_shortcuts"]
