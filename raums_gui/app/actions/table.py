"""The main window's actions, menus and toolbar, declared as data (records of
:mod:`raums_gui.app.actions.specs`, made by :mod:`raums_gui.app.actions.builder`).

The component tree's actions and submenus (``tree_panel.…``), the docks' show/hide actions
(``view_toggles``), the Open Recent and the Language submenus are made by their owners; the
table says where they go. Texts are English, marked for translation (``QT_TRANSLATE_NOOP``)
and translated by the builder.
"""
from __future__ import annotations

import shiboken6
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QObject, Slot
from PySide6.QtGui import QAction

from ..analysis.controller import VIEWS
from ..dialogs import dialogs
from ..dialogs.examples import fill_examples_menu
from ..dialogs.user_guide import show_user_guide
from ..i18n import finding_text, severity_text
from .builder import menu_shortcuts, translated
from .language import fill_language_menu
from .specs import Action, Menu, MenuButton, Submenu, Toolbar

ABOUT = QT_TRANSLATE_NOOP("Actions", "RAUMS — modelling of robot manipulators and their working environment.\n\n"
                                    "Build a manipulator from links (DH or URDF-style joints), place it among "
                                    "obstacles, apply loads, and solve its inverse and forward dynamics.")


def show_shortcuts(window) -> None:
    """Help → Keyboard Shortcuts: every shortcut of the menus, in menu order."""
    rows = menu_shortcuts(a.menu() for a in window.menuBar().actions())
    dialogs.info(window, QCoreApplication.translate("Actions", "Keyboard shortcuts"),
                 "\n".join(f"{keys:<18} {text}" for keys, text in rows))


def check_scene(window) -> list:
    """Run → Check Scene: the scene's errors and warnings in a dialog; returns them."""
    findings = window.document.findings()
    text = ("\n".join(f"{severity_text(f.severity).upper()}: {finding_text(f)}" for f in findings) if findings
            else QCoreApplication.translate("Actions", "The scene is valid: no errors, no warnings."))
    dialogs.info(window, QCoreApplication.translate("Actions", "Scene check"), text)
    return findings


def show_about(window) -> None:
    dialogs.info(window, QCoreApplication.translate("Actions", "About RAUMS"), translated(ABOUT))


def _show_view(attr: str):
    return lambda window: window.analysis.show_view(attr)


UNDO_TEXTS = {"undo": QT_TRANSLATE_NOOP("Actions", "&Undo %1"), "redo": QT_TRANSLATE_NOOP("Actions", "&Redo %1")}


class _StackText(QObject):
    """Keeps an undo stack's Undo or Redo action reading ``text`` ("&Undo") alone, or "&Undo %1"
    with the command's text, both in the installed language (Qt's own prefix would put the
    command's text right after the verb, which Russian does not read)."""

    def __init__(self, action: QAction, text: str, template: str):
        super().__init__(action)  # goes with the action, and its connection with it
        self.action, self.text, self.template = action, text, template

    @Slot(str)
    def show(self, command: str) -> None:
        if not shiboken6.isValid(self.action):  # a window being deleted: its stack may outlive the action
            return
        self.action.setText(self.template.replace("%1", command) if command else self.text)


def stack_action(window, text: str, kind: str) -> QAction:
    """The undo stack's Undo (``kind`` "undo") or Redo action, its text kept by :class:`_StackText`."""
    stack = window.document.undo_stack
    undo = kind == "undo"
    action = (stack.createUndoAction if undo else stack.createRedoAction)(window, text)
    keeper = _StackText(action, text, translated(UNDO_TEXTS[kind]))
    (stack.undoTextChanged if undo else stack.redoTextChanged).connect(keeper.show)
    keeper.show(stack.undoText() if undo else stack.redoText())
    return action


FILE_ACTIONS = (
    Action("actionNew", QT_TRANSLATE_NOOP("Actions", "&New"), "files.new_file", ("Ctrl+N",), "new",
           QT_TRANSLATE_NOOP("Actions", "Start a new scene")),
    Action("actionOpen", QT_TRANSLATE_NOOP("Actions", "&Open…"), "files.open_file", ("Ctrl+O",), "open",
           QT_TRANSLATE_NOOP("Actions", "Open a scene file")),
    Action("actionSave", QT_TRANSLATE_NOOP("Actions", "&Save"), "files.save_file", ("Ctrl+S",), "save",
           QT_TRANSLATE_NOOP("Actions", "Save the scene")),
    Action("actionSaveAs", QT_TRANSLATE_NOOP("Actions", "Save &As…"), "files.save_file_as", ("Ctrl+Shift+S",),
           "save-as", QT_TRANSLATE_NOOP("Actions", "Save the scene under a new name")),
    Action("actionImportUrdf", QT_TRANSLATE_NOOP("Actions", "&Import URDF…"), "files.import_urdf", ("Ctrl+I",), "open",
           QT_TRANSLATE_NOOP("Actions", "Import a robot description (URDF): its chain becomes the manipulator")),
    Action("actionExportUrdf", QT_TRANSLATE_NOOP("Actions", "Export &URDF…"), "files.export_urdf", (), "export",
           QT_TRANSLATE_NOOP("Actions", "Write the manipulator as URDF (for ROS, MuJoCo, Pinocchio)")),
    Action("actionExportResults", QT_TRANSLATE_NOOP("Actions", "&Export Results…"), "files.export_results",
           ("Ctrl+E",), "export",
           QT_TRANSLATE_NOOP("Actions", "Export the results: table (CSV, XLSX) or plot (PNG, SVG)"), enabled=False),
    Action("actionQuit", QT_TRANSLATE_NOOP("Actions", "&Quit"), "close", ("Ctrl+Q",),
           tip=QT_TRANSLATE_NOOP("Actions", "Quit RAUMS"), role=QAction.MenuRole.QuitRole),
)

EDIT_ACTIONS = (
    Action("actionUndo", QT_TRANSLATE_NOOP("Actions", "&Undo"), shortcuts=("Ctrl+Z",), icon="undo",
           make=lambda window, text: stack_action(window, text, "undo")),
    Action("actionRedo", QT_TRANSLATE_NOOP("Actions", "&Redo"), shortcuts=("Ctrl+Shift+Z", "Ctrl+Y"), icon="redo",
           make=lambda window, text: stack_action(window, text, "redo")),
)

VIEW_ACTIONS = (
    Action("actionDegrees", QT_TRANSLATE_NOOP("Actions", "Angles in &Degrees"), "property_editor.set_degrees",
           tip=QT_TRANSLATE_NOOP("Actions", "Show angles in degrees (else radians)"), checkable=True, checked=True),
    Action("actionResetLayout", QT_TRANSLATE_NOOP("Actions", "&Reset Layout"), "apply_default_layout", icon="layout",
           tip=QT_TRANSLATE_NOOP("Actions", "Put the panels back where they started")),
)

RUN_ACTIONS = (
    Action("actionRun", QT_TRANSLATE_NOOP("Actions", "&Run"), "dynamics_panel.run", ("F5",), "run",
           QT_TRANSLATE_NOOP("Actions", "Run the selected problem on the scene")),
    Action("actionCancel", QT_TRANSLATE_NOOP("Actions", "&Cancel Run"), "dynamics_panel.cancel", ("Esc",), "cancel",
           QT_TRANSLATE_NOOP("Actions", "Cancel the running problem"), enabled=False),
    Action("actionCheckScene", QT_TRANSLATE_NOOP("Actions", "C&heck Scene"), check_scene, ("F7",), "check",
           QT_TRANSLATE_NOOP("Actions", "Validate the scene and list its errors and warnings")),
)

ANALYSIS_ACTIONS = tuple(
    Action(action_name, text, _show_view(attr), (shortcut,), tip=tip)
    for attr, _dock, _title, action_name, text, shortcut, tip in VIEWS
) + (
    Action("actionCompareIntegrators", QT_TRANSLATE_NOOP("Actions", "&Compare Integrators"),
           "analysis.compare_integrators", tip=QT_TRANSLATE_NOOP(
               "Actions", "Rerun the simulation with other integrators and steps, and compare (in the background)")),
    Action("actionRoundTrip", QT_TRANSLATE_NOOP("Actions", "Compute Round &Trip"), "analysis.compute_round_trip",
           tip=QT_TRANSLATE_NOOP(
               "Actions", "Recover the motion from its own computed torques by a forward simulation, and show the error")),
    Action("actionWriteReport", QT_TRANSLATE_NOOP("Actions", "Write &Report…"), "analysis.write_report",
           tip=QT_TRANSLATE_NOOP(
               "Actions", "Write the engineering report of the scene (HTML with charts, and CSV tables) into a folder")),
)

HELP_ACTIONS = (
    Action("actionUserGuide", QT_TRANSLATE_NOOP("Actions", "User &Guide"), show_user_guide, icon="guide",
           tip=QT_TRANSLATE_NOOP("Actions", "Open the user guide in a window of its own")),
    Action("actionShortcuts", QT_TRANSLATE_NOOP("Actions", "&Keyboard Shortcuts"), show_shortcuts, ("F1",),
           tip=QT_TRANSLATE_NOOP("Actions", "The keyboard shortcuts")),
    Action("actionAbout", QT_TRANSLATE_NOOP("Actions", "&About RAUMS"), show_about, icon="raums",
           role=QAction.MenuRole.AboutRole),
)

ACTIONS = FILE_ACTIONS + EDIT_ACTIONS + VIEW_ACTIONS + RUN_ACTIONS + ANALYSIS_ACTIONS + HELP_ACTIONS

MENUS = (
    Menu("fileMenu", QT_TRANSLATE_NOOP("Actions", "&File"), (
        "actionNew", "actionOpen",
        Submenu("recentMenu", "recent_menu", QT_TRANSLATE_NOOP("Actions", "Open &Recent"), "files.fill_recent_menu",
                "folder-recent"),
        None, "actionSave", "actionSaveAs", None, "actionImportUrdf", "actionExportUrdf", None,
        "actionExportResults", None, "actionQuit")),
    Menu("editMenu", QT_TRANSLATE_NOOP("Actions", "&Edit"), (
        "actionUndo", "actionRedo", None, "tree_panel.actionAddLink", "tree_panel.shape_menu",
        "tree_panel.object_menu", "tree_panel.load_menu", None, "tree_panel.actionDuplicate",
        "tree_panel.actionRemove", "tree_panel.actionMoveUp", "tree_panel.actionMoveDown")),
    Menu("viewMenu", QT_TRANSLATE_NOOP("Actions", "&View"), (
        "view_toggles", None, "actionDegrees", None, "actionResetLayout", None,
        Submenu("languageMenu", "language_menu", QT_TRANSLATE_NOOP("Actions", "&Language"), fill_language_menu))),
    Menu("runMenu", QT_TRANSLATE_NOOP("Actions", "&Run"), ("actionRun", "actionCancel", None, "actionCheckScene")),
    Menu("analysisMenu", QT_TRANSLATE_NOOP("Actions", "&Analysis"),
         tuple(a.id for a in ANALYSIS_ACTIONS[:len(VIEWS)]) + (None, "actionCompareIntegrators", "actionRoundTrip", None, "actionWriteReport")),
    Menu("helpMenu", QT_TRANSLATE_NOOP("Actions", "&Help"), (
        "actionUserGuide",
        Submenu("examplesMenu", "examples_menu", QT_TRANSLATE_NOOP("Actions", "&Examples"), fill_examples_menu, "examples"),
        None, "actionShortcuts", "actionAbout")),
)

TOOLBAR = Toolbar("mainToolbar", "toolbar", QT_TRANSLATE_NOOP("Actions", "Main Toolbar"), (
    "actionNew", "actionOpen", "actionSave", None, "actionUndo", "actionRedo", None, "tree_panel.actionAddLink",
    MenuButton("tree_panel.object_menu", "environment", QT_TRANSLATE_NOOP("Actions", "Add an environment object")),
    MenuButton("tree_panel.load_menu", "loads", QT_TRANSLATE_NOOP("Actions", "Add a load")),
    None, "actionRun", "actionCancel", None, "actionCheckScene", "actionExportResults",
), text_beside_icon=("actionRun",))
