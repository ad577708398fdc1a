"""The main window's actions, menus and toolbar, declared as data (records of
:mod:`raums_gui.app.actions.specs`, made by :mod:`raums_gui.app.actions.builder`).

The component tree's actions and submenus (``tree_panel.…``), the docks' show/hide actions
(``view_toggles``) and the Open Recent submenu are made by their owners; the table says where
they go.
"""
from __future__ import annotations

from PySide6.QtGui import QAction

from ..analysis.controller import VIEWS
from ..dialogs import dialogs
from ..dialogs.examples import fill_examples_menu
from ..dialogs.user_guide import show_user_guide
from .builder import menu_shortcuts
from .specs import Action, Menu, MenuButton, Submenu, Toolbar

ABOUT = ("RAUMS — modelling of robot manipulators and their working environment.\n\n"
         "Build a manipulator from links (DH or URDF-style joints), place it among "
         "obstacles, apply loads, and solve its inverse and forward dynamics.")


def show_shortcuts(window) -> None:
    """Help → Keyboard Shortcuts: every shortcut of the menus, in menu order."""
    rows = menu_shortcuts(a.menu() for a in window.menuBar().actions())
    dialogs.info(window, "Keyboard shortcuts", "\n".join(f"{keys:<18} {text}" for keys, text in rows))


def check_scene(window) -> list:
    """Run → Check Scene: the scene's errors and warnings in a dialog; returns them."""
    findings = window.document.findings()
    text = ("\n".join(f"{f.severity.upper()}: {f}" for f in findings) if findings
            else "The scene is valid: no errors, no warnings.")
    dialogs.info(window, "Scene check", text)
    return findings


def show_about(window) -> None:
    dialogs.info(window, "About RAUMS", ABOUT)


def _show_view(attr: str):
    return lambda window: window.analysis.show_view(attr)


FILE_ACTIONS = (
    Action("actionNew", "&New", "files.new_file", ("Ctrl+N",), "new", "Start a new scene"),
    Action("actionOpen", "&Open…", "files.open_file", ("Ctrl+O",), "open", "Open a scene file"),
    Action("actionSave", "&Save", "files.save_file", ("Ctrl+S",), "save", "Save the scene"),
    Action("actionSaveAs", "Save &As…", "files.save_file_as", ("Ctrl+Shift+S",), "save-as",
           "Save the scene under a new name"),
    Action("actionImportUrdf", "&Import URDF…", "files.import_urdf", ("Ctrl+I",), "open",
           "Import a robot description (URDF): its chain becomes the manipulator"),
    Action("actionExportUrdf", "Export &URDF…", "files.export_urdf", (), "export",
           "Write the manipulator as URDF (for ROS, MuJoCo, Pinocchio)"),
    Action("actionExportResults", "&Export Results…", "files.export_results", ("Ctrl+E",), "export",
           "Export the results: table (CSV, XLSX) or plot (PNG, SVG)", enabled=False),
    Action("actionQuit", "&Quit", "close", ("Ctrl+Q",), tip="Quit RAUMS", role=QAction.MenuRole.QuitRole),
)

EDIT_ACTIONS = (
    Action("actionUndo", "&Undo", shortcuts=("Ctrl+Z",), icon="undo",
           make=lambda window, text: window.document.undo_stack.createUndoAction(window, text)),
    Action("actionRedo", "&Redo", shortcuts=("Ctrl+Shift+Z", "Ctrl+Y"), icon="redo",
           make=lambda window, text: window.document.undo_stack.createRedoAction(window, text)),
)

VIEW_ACTIONS = (
    Action("actionDegrees", "Angles in &Degrees", "property_editor.set_degrees",
           tip="Show angles in degrees (else radians)", checkable=True, checked=True),
    Action("actionResetLayout", "&Reset Layout", "apply_default_layout", icon="layout",
           tip="Put the panels back where they started"),
)

RUN_ACTIONS = (
    Action("actionRun", "&Run", "dynamics_panel.run", ("F5",), "run", "Run the selected problem on the scene"),
    Action("actionCancel", "&Cancel Run", "dynamics_panel.cancel", ("Esc",), "cancel", "Cancel the running problem",
           enabled=False),
    Action("actionCheckScene", "C&heck Scene", check_scene, ("F7",), "check",
           "Validate the scene and list its errors and warnings"),
)

ANALYSIS_ACTIONS = tuple(
    Action(action_name, text, _show_view(attr), (shortcut,), tip=f"Show the {title} view")
    for attr, _dock, title, action_name, text, shortcut in VIEWS
) + (
    Action("actionCompareIntegrators", "&Compare Integrators", "analysis.compare_integrators",
           tip="Rerun the simulation with other integrators and steps, and compare (in the background)"),
    Action("actionRoundTrip", "Compute Round &Trip", "analysis.compute_round_trip",
           tip="Recover the motion from its own computed torques by a forward simulation, and show the error"),
    Action("actionWriteReport", "Write &Report…", "analysis.write_report",
           tip="Write the engineering report of the scene (HTML with charts, and CSV tables) into a folder"),
)

HELP_ACTIONS = (
    Action("actionUserGuide", "User &Guide", show_user_guide, icon="guide",
           tip="Open the user guide in a window of its own"),
    Action("actionShortcuts", "&Keyboard Shortcuts", show_shortcuts, ("F1",), tip="The keyboard shortcuts"),
    Action("actionAbout", "&About RAUMS", show_about, icon="raums", role=QAction.MenuRole.AboutRole),
)

ACTIONS = FILE_ACTIONS + EDIT_ACTIONS + VIEW_ACTIONS + RUN_ACTIONS + ANALYSIS_ACTIONS + HELP_ACTIONS

MENUS = (
    Menu("fileMenu", "&File", (
        "actionNew", "actionOpen",
        Submenu("recentMenu", "recent_menu", "Open &Recent", "files.fill_recent_menu", "folder-recent"),
        None, "actionSave", "actionSaveAs", None, "actionImportUrdf", "actionExportUrdf", None,
        "actionExportResults", None, "actionQuit")),
    Menu("editMenu", "&Edit", (
        "actionUndo", "actionRedo", None, "tree_panel.actionAddLink", "tree_panel.shape_menu",
        "tree_panel.object_menu", "tree_panel.load_menu", None, "tree_panel.actionDuplicate",
        "tree_panel.actionRemove", "tree_panel.actionMoveUp", "tree_panel.actionMoveDown")),
    Menu("viewMenu", "&View", ("view_toggles", None, "actionDegrees", None, "actionResetLayout")),
    Menu("runMenu", "&Run", ("actionRun", "actionCancel", None, "actionCheckScene")),
    Menu("analysisMenu", "&Analysis", tuple(a.id for a in ANALYSIS_ACTIONS[:len(VIEWS)]) + (
        None, "actionCompareIntegrators", "actionRoundTrip", None, "actionWriteReport")),
    Menu("helpMenu", "&Help", (
        "actionUserGuide", Submenu("examplesMenu", "examples_menu", "&Examples", fill_examples_menu, "examples"),
        None, "actionShortcuts", "actionAbout")),
)

TOOLBAR = Toolbar("mainToolbar", "toolbar", "Main Toolbar", (
    "actionNew", "actionOpen", "actionSave", None, "actionUndo", "actionRedo", None, "tree_panel.actionAddLink",
    MenuButton("tree_panel.object_menu", "environment", "Add an environment object"),
    MenuButton("tree_panel.load_menu", "loads", "Add a load"),
    None, "actionRun", "actionCancel", None, "actionCheckScene", "actionExportResults",
), text_beside_icon=("actionRun",))
