"""The main window: a 3D viewport in the middle, dock widgets around it (component tree,
property editor, dynamics panel, results table and plot), menus, a toolbar, a status bar.

Files: open / save / save as with the loader's messages in a dialog, recent files, autosave to
a recovery file and its recovery after a crash. All dialogs go through
:data:`raums_gui.app.dialogs.service.dialogs` and every file operation takes an optional path, so that
tests and scripts never need a dialog: ``window.open_file(path)``, ``window.save_file(path)``.

Window layout and preferences live in QSettings (organization "RAUMS", application
"RAUMS GUI", INI format; ``$RAUMS_GUI_CONFIG_DIR/raums-gui.ini`` when that is set).
"""
from __future__ import annotations

import copy
import os
import sys
import traceback
from typing import Optional

from PySide6.QtCore import QByteArray, QEvent, QObject, QSize, Qt
from PySide6.QtGui import QAction, QColor, QGuiApplication, QKeySequence, QPalette
from PySide6.QtWidgets import (
    QAbstractButton, QApplication, QDockWidget, QFrame, QLabel, QMainWindow, QTabWidget, QTableView, QToolBar,
    QToolButton, QVBoxLayout, QWidget,
)

from ..io.meshes import rebased_mesh_files
from ..io.scene_json import load_scene, save_scene
from ..model.validation import SceneError
from . import APPLICATION, ORGANIZATION, RESOURCES, SCENES, icon, threads
from .document.autosave import Autosave
from .document.commands import new_scene
from .panels.component_tree import ComponentTreePanel
from .dialogs.service import RESULT_FILTERS, dialogs
from .document.scene_document import SceneDocument
from .panels.property_editor import PropertyEditor
from .settings import as_bool, as_list, settings

STATE_VERSION = 2  # 2: the analysis docks
MAX_RECENT = 10
DEFAULT_SCENE = SCENES / "puma560.json"


class _EnabledMirror(QObject):
    """Keeps an action's enabled state equal to a button's (runButton → Run, cancelButton → Cancel)."""

    def __init__(self, button: QAbstractButton, action: QAction):
        super().__init__(button)
        self.button = button
        self.action = action
        button.installEventFilter(self)
        action.setEnabled(button.isEnabled())

    def eventFilter(self, obj, event):
        if event.type() == QEvent.Type.EnabledChange:
            self.action.setEnabled(self.button.isEnabled())
        return False


def _placeholder(name: str, text: str) -> QWidget:
    w = QFrame()
    w.setObjectName(name)
    w.setProperty("placeholder", True)
    lay = QVBoxLayout(w)
    lab = QLabel(text)
    lab.setAlignment(Qt.AlignmentFlag.AlignCenter)
    lab.setWordWrap(True)
    lab.setStyleSheet("color: #78909c;")
    lay.addWidget(lab)
    return w


def _make_with_document(factory, document, parent):
    """``factory(document, parent)``, or ``factory(parent)`` then ``set_document(document)``."""
    import inspect

    try:
        params = list(inspect.signature(factory).parameters)
    except (TypeError, ValueError):
        params = []
    if params and params[0] in ("document", "doc"):
        widget, why = _make(factory, document, parent)
    else:
        widget, why = _make(factory, parent)
    if widget is not None and getattr(widget, "document", None) is not document:
        setter = getattr(widget, "set_document", None)
        if callable(setter):
            try:
                setter(document)
            except Exception as e:
                return widget, f"set_document: {e}"
    return widget, why


def _make(factory, *args):
    """Instantiate a widget of the dynamics side; None (and the reason) when it fails."""
    try:
        return factory(*args), None
    except Exception as e:  # a broken module must not take the window down
        return None, f"{type(e).__name__}: {e}"


class MainWindow(QMainWindow):
    def __init__(self, document: Optional[SceneDocument] = None, parent=None):
        super().__init__(parent)
        self.setObjectName("mainWindow")
        self.setWindowIcon(icon("raums"))
        self.setDockNestingEnabled(True)
        self.setAcceptDrops(True)
        self.setDocumentMode(False)
        self.document = document if document is not None else SceneDocument(new_scene())
        self.document.setParent(self)
        self._last_result = None
        self._run_failed = None
        self._problems: list = []
        style = RESOURCES / "style.qss"
        if style.exists():
            self.setStyleSheet(style.read_text(encoding="utf-8"))

        self._make_widgets()
        self._make_docks()
        self._make_actions()
        self._make_menus()
        self._make_toolbar()
        self._make_status_bar()
        self._connect_dynamics()

        self.autosave = Autosave(self.document, parent=self)
        self.autosave.failed.connect(self._show_long_message)

        doc = self.document
        doc.dirtyChanged.connect(self.setWindowModified)
        doc.pathChanged.connect(self._update_title)
        doc.sceneReset.connect(self._update_title)
        doc.changed.connect(self._update_title)
        doc.contentChanged.connect(self._update_problems)
        self._update_title()
        self._update_problems()
        self._restore_settings()

    # ------------------------------------------------------------------ widgets
    def _make_widgets(self) -> None:
        doc = self.document
        self.tree_panel = ComponentTreePanel(doc, self)
        self.component_tree = self.tree_panel.view
        self.tree_panel.statusMessage.connect(self._show_message)
        self.property_editor = PropertyEditor(doc, self)
        self.property_editor.statusMessage.connect(self._show_long_message)
        self.property_editor.set_group_actions({
            "environment": list(self.tree_panel.object_actions.values()),
            "loads": [self.tree_panel.actionAddForce, self.tree_panel.actionAddMoment],
        })
        self.missing: dict = {}  # widgets of the dynamics side that could not be made: name -> reason

        try:
            from .viewport.view3d import Viewport3D
        except Exception as e:
            Viewport3D, self.missing["viewport3d"] = None, f"{type(e).__name__}: {e}"
        view = None
        if Viewport3D is not None:
            view, why = _make_with_document(Viewport3D, doc, self)
            if view is None:
                self.missing["viewport3d"] = why
        self.viewport = view or _placeholder("viewport3d", "3D view\n(not available: "
                                             + self.missing.get("viewport3d", "?") + ")")
        self.viewport.setObjectName("viewport3d")
        self.setCentralWidget(self.viewport)

        try:
            from .panels.results_view import ResultsPlot, ResultsTableView
        except Exception as e:
            ResultsPlot = ResultsTableView = None
            self.missing["resultsTable"] = self.missing["resultsPlot"] = f"{type(e).__name__}: {e}"
        table = plot = None
        if ResultsTableView is not None:
            table, why = _make(ResultsTableView, None)
            if table is None:
                self.missing["resultsTable"] = why
            plot, why = _make(ResultsPlot, None)
            if plot is None:
                self.missing["resultsPlot"] = why
        if table is None:
            table = QTableView()
            table.setObjectName("resultsTable")
        if plot is None:
            plot = _placeholder("resultsPlot", "Plots of the results appear here after a run.")
        self.results_table, self.results_plot = table, plot

        try:
            from .panels.dynamics_panel import DynamicsPanel
        except Exception as e:
            DynamicsPanel, self.missing["dynamicsPanel"] = None, f"{type(e).__name__}: {e}"
        panel = None
        if DynamicsPanel is not None:
            panel, why = _make(DynamicsPanel, doc, self)
            if panel is None:
                self.missing["dynamicsPanel"] = why
        self.dynamics_panel = panel or _placeholder("dynamicsPanel", "Dynamics panel not available:\n"
                                                    + self.missing.get("dynamicsPanel", "?"))
        self.dynamics_panel.setObjectName("dynamicsPanel")
        self.analysis = None  # the analysis views (raums_gui.app.analysis.controller)
        try:
            from .analysis.controller import AnalysisController

            self.analysis = AnalysisController(self, self.dynamics_panel, doc)
        except Exception as e:  # the analysis side must not take the window down
            self.missing["analysis"] = f"{type(e).__name__}: {e}"
        for name, why in self.missing.items():
            print(f"raums gui: {name} not available ({why})", file=sys.stderr)

    def _dock(self, name: str, title: str, widget: QWidget) -> QDockWidget:
        d = QDockWidget(title, self)
        d.setObjectName(name)
        d.setWidget(widget)
        d.setFeatures(QDockWidget.DockWidgetFeature.DockWidgetMovable | QDockWidget.DockWidgetFeature.DockWidgetFloatable
                      | QDockWidget.DockWidgetFeature.DockWidgetClosable)
        return d

    def _make_docks(self) -> None:
        self.setCorner(Qt.Corner.TopLeftCorner, Qt.DockWidgetArea.LeftDockWidgetArea)
        self.setCorner(Qt.Corner.BottomLeftCorner, Qt.DockWidgetArea.LeftDockWidgetArea)
        self.setCorner(Qt.Corner.TopRightCorner, Qt.DockWidgetArea.RightDockWidgetArea)
        self.setCorner(Qt.Corner.BottomRightCorner, Qt.DockWidgetArea.RightDockWidgetArea)
        self.tree_dock = self._dock("componentTreeDock", "Components", self.tree_panel)
        self.property_dock = self._dock("propertyEditorDock", "Properties", self.property_editor)
        self.dynamics_dock = self._dock("dynamicsPanelDock", "Dynamics", self.dynamics_panel)
        self.table_dock = self._dock("resultsTableDock", "Results Table", self.results_table)
        self.plot_dock = self._dock("resultsPlotDock", "Results Plot", self.results_plot)
        self.docks = [self.tree_dock, self.property_dock, self.dynamics_dock, self.table_dock, self.plot_dock]
        self.analysis_docks = self.analysis.make_docks(self._dock) if self.analysis is not None else []
        self.docks += self.analysis_docks
        self.setTabPosition(Qt.DockWidgetArea.BottomDockWidgetArea, QTabWidget.TabPosition.North)
        self.apply_default_layout()

    def apply_default_layout(self) -> None:
        """Components over Properties on the left, Dynamics over the Results Table on the right,
        the Results Plot under the 3D view, the analysis views tabbed with it."""
        for d in self.docks:
            d.setFloating(False)
        self.addDockWidget(Qt.DockWidgetArea.LeftDockWidgetArea, self.tree_dock)
        self.addDockWidget(Qt.DockWidgetArea.RightDockWidgetArea, self.dynamics_dock)
        self.addDockWidget(Qt.DockWidgetArea.BottomDockWidgetArea, self.plot_dock)
        self.splitDockWidget(self.tree_dock, self.property_dock, Qt.Orientation.Vertical)
        self.splitDockWidget(self.dynamics_dock, self.table_dock, Qt.Orientation.Vertical)
        for d in self.analysis_docks:
            self.tabifyDockWidget(self.plot_dock, d)
        for d in self.docks:
            d.show()
        self.plot_dock.raise_()
        self.resizeDocks([self.tree_dock, self.dynamics_dock], [370, 400], Qt.Orientation.Horizontal)
        self.resizeDocks([self.tree_dock, self.property_dock], [380, 520], Qt.Orientation.Vertical)
        self.resizeDocks([self.dynamics_dock, self.table_dock], [540, 360], Qt.Orientation.Vertical)
        self.resizeDocks([self.plot_dock], [380], Qt.Orientation.Vertical)

    # ------------------------------------------------------------------ actions
    def _action(self, name, text, icon_name=None, shortcut=None, slot=None, tip=None, checkable=False) -> QAction:
        a = QAction(text, self)
        a.setObjectName(name)
        if icon_name:
            a.setIcon(icon(icon_name))
        if shortcut is not None:
            if isinstance(shortcut, (list, tuple)):
                a.setShortcuts([QKeySequence(s) for s in shortcut])
            else:
                a.setShortcut(QKeySequence(shortcut))
        if tip:
            a.setStatusTip(tip)
            a.setToolTip(f"{tip} ({a.shortcut().toString(QKeySequence.SequenceFormat.NativeText)})"
                         if not a.shortcut().isEmpty() else tip)
        a.setCheckable(checkable)
        if slot is not None:
            if checkable:
                a.toggled.connect(slot)
            else:
                a.triggered.connect(lambda _checked=False: slot())
        self.addAction(a)
        return a

    def _make_actions(self) -> None:
        self.actionNew = self._action("actionNew", "&New", "new", "Ctrl+N", self.new_file, "Start a new scene")
        self.actionOpen = self._action("actionOpen", "&Open…", "open", "Ctrl+O", self.open_file, "Open a scene file")
        self.actionSave = self._action("actionSave", "&Save", "save", "Ctrl+S", self.save_file, "Save the scene")
        self.actionSaveAs = self._action("actionSaveAs", "Save &As…", "save-as", "Ctrl+Shift+S", self.save_file_as,
                                         "Save the scene under a new name")
        self.actionExportResults = self._action("actionExportResults", "&Export Results…", "export", "Ctrl+E",
                                                self.export_results,
                                                "Export the results: table (CSV, XLSX) or plot (PNG, SVG)")
        self.actionExportResults.setEnabled(False)
        self.actionImportUrdf = self._action("actionImportUrdf", "&Import URDF…", "open", "Ctrl+I", self.import_urdf,
                                             "Import a robot description (URDF): its chain becomes the manipulator")
        self.actionExportUrdf = self._action("actionExportUrdf", "Export &URDF…", "export", None, self.export_urdf,
                                             "Write the manipulator as URDF (for ROS, MuJoCo, Pinocchio)")
        self.actionQuit = self._action("actionQuit", "&Quit", None, "Ctrl+Q", self.close, "Quit RAUMS")
        self.actionQuit.setMenuRole(QAction.MenuRole.QuitRole)

        stack = self.document.undo_stack
        self.actionUndo = stack.createUndoAction(self, "&Undo")
        self.actionUndo.setObjectName("actionUndo")
        self.actionUndo.setIcon(icon("undo"))
        self.actionUndo.setShortcut(QKeySequence("Ctrl+Z"))
        self.actionRedo = stack.createRedoAction(self, "&Redo")
        self.actionRedo.setObjectName("actionRedo")
        self.actionRedo.setIcon(icon("redo"))
        self.actionRedo.setShortcuts([QKeySequence("Ctrl+Shift+Z"), QKeySequence("Ctrl+Y")])
        for a in (self.actionUndo, self.actionRedo):
            self.addAction(a)

        self.actionRun = self._action("actionRun", "&Run", "run", "F5", self.run_problem,
                                      "Run the selected problem on the scene")
        self.actionCancel = self._action("actionCancel", "&Cancel Run", "cancel", "Esc", self.cancel_run,
                                         "Cancel the running problem")
        self.actionCancel.setEnabled(False)
        self.actionCheck = self._action("actionCheckScene", "C&heck Scene", "check", "F7", self.check_scene,
                                        "Validate the scene and list its errors and warnings")
        self.actionDegrees = self._action("actionDegrees", "Angles in &Degrees", None, None,
                                          self.property_editor.set_degrees, "Show angles in degrees (else radians)",
                                          checkable=True)
        self.actionDegrees.setChecked(True)
        self.actionResetLayout = self._action("actionResetLayout", "&Reset Layout", "layout", None,
                                              self.apply_default_layout, "Put the panels back where they started")
        self.actionShortcuts = self._action("actionShortcuts", "&Keyboard Shortcuts", None, "F1",
                                            self.show_shortcuts, "The keyboard shortcuts")
        self.actionAbout = self._action("actionAbout", "&About RAUMS", "raums", None, self.show_about)
        if self.analysis is not None:
            self.analysis.make_actions()
        self.actionAbout.setMenuRole(QAction.MenuRole.AboutRole)

    def _make_menus(self) -> None:
        mb = self.menuBar()
        m = mb.addMenu("&File")
        m.addActions([self.actionNew, self.actionOpen])
        self.recent_menu = m.addMenu(icon("folder-recent"), "Open &Recent")
        self.recent_menu.setObjectName("recentMenu")
        self.recent_menu.aboutToShow.connect(self._fill_recent_menu)
        m.addSeparator()
        m.addActions([self.actionSave, self.actionSaveAs])
        m.addSeparator()
        m.addActions([self.actionImportUrdf, self.actionExportUrdf])
        m.addSeparator()
        m.addAction(self.actionExportResults)
        m.addSeparator()
        m.addAction(self.actionQuit)

        t = self.tree_panel
        m = mb.addMenu("&Edit")
        m.addActions([self.actionUndo, self.actionRedo])
        m.addSeparator()
        m.addAction(t.actionAddLink)
        m.addMenu(t.shape_menu)
        m.addMenu(t.object_menu)
        m.addMenu(t.load_menu)
        m.addSeparator()
        m.addActions([t.actionDuplicate, t.actionRemove, t.actionMoveUp, t.actionMoveDown])

        m = mb.addMenu("&View")
        self.view_menu = m
        for d in self.docks:
            a = d.toggleViewAction()
            a.setObjectName(f"actionShow_{d.objectName()}")
            m.addAction(a)
        self._toolbar_toggle_slot = m.addSeparator()
        m.addAction(self.actionDegrees)
        m.addSeparator()
        m.addAction(self.actionResetLayout)

        m = mb.addMenu("&Run")
        m.addActions([self.actionRun, self.actionCancel])
        m.addSeparator()
        m.addAction(self.actionCheck)

        if self.analysis is not None:
            m = mb.addMenu("&Analysis")
            m.setObjectName("analysisMenu")
            self.analysis_menu = m
            self.analysis.fill_menu(m)

        m = mb.addMenu("&Help")
        m.addActions([self.actionShortcuts, self.actionAbout])

    def _make_toolbar(self) -> None:
        tb = QToolBar("Main Toolbar", self)
        tb.setObjectName("mainToolbar")
        tb.setIconSize(QSize(22, 22))
        tb.setMovable(True)
        self.addToolBar(Qt.ToolBarArea.TopToolBarArea, tb)
        tb.addActions([self.actionNew, self.actionOpen, self.actionSave])
        tb.addSeparator()
        tb.addActions([self.actionUndo, self.actionRedo])
        tb.addSeparator()
        t = self.tree_panel
        tb.addAction(t.actionAddLink)
        for menu, icon_name, tip in ((t.object_menu, "environment", "Add an environment object"),
                                     (t.load_menu, "loads", "Add a load")):
            b = QToolButton(tb)
            b.setIcon(icon(icon_name))
            b.setToolTip(tip)
            b.setMenu(menu)
            b.setPopupMode(QToolButton.ToolButtonPopupMode.InstantPopup)
            tb.addWidget(b)
        tb.addSeparator()
        tb.addAction(self.actionRun)
        run_button = tb.widgetForAction(self.actionRun)
        if isinstance(run_button, QToolButton):
            run_button.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextBesideIcon)
        tb.addAction(self.actionCancel)
        tb.addSeparator()
        tb.addActions([self.actionCheck, self.actionExportResults])
        self.toolbar = tb
        a = tb.toggleViewAction()
        a.setObjectName("actionShow_mainToolbar")
        self.view_menu.insertAction(self._toolbar_toggle_slot, a)

    def _make_status_bar(self) -> None:
        sb = self.statusBar()
        sb.setObjectName("statusBar")
        self.problems_button = QToolButton(sb)
        self.problems_button.setObjectName("problemsIndicator")
        self.problems_button.setAutoRaise(True)
        self.problems_button.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextBesideIcon)
        self.problems_button.clicked.connect(self._goto_first_problem)
        self.path_label = QLabel()
        self.path_label.setObjectName("pathLabel")
        self.path_label.setStyleSheet("color: #6b7780; padding: 0 6px;")
        sb.addPermanentWidget(self.path_label)
        sb.addPermanentWidget(self.problems_button)
        sb.showMessage("Ready", 3000)

    # ------------------------------------------------------------------ dynamics side
    def _connect_dynamics(self) -> None:
        panel = self.dynamics_panel
        for method, args in (("attach_results", (self.results_table, self.results_plot)),
                             ("attach_viewport", (self.viewport,))):
            f = getattr(panel, method, None)
            if callable(f):
                try:
                    f(*args)
                except Exception as e:
                    print(f"raums gui: dynamicsPanel.{method} failed: {e}", file=sys.stderr)
        for signal, slot in (("runStarted", self._on_run_started), ("runFinished", self._on_run_finished),
                             ("partialResult", self._on_partial_result), ("runFailed", self._on_run_failed)):
            sig = getattr(panel, signal, None)
            if sig is not None and hasattr(sig, "connect"):
                sig.connect(slot)
        run_button = panel.findChild(QAbstractButton, "runButton")
        cancel_button = panel.findChild(QAbstractButton, "cancelButton")
        if run_button is not None:
            self._run_mirror = _EnabledMirror(run_button, self.actionRun)
        else:
            self.actionRun.setEnabled(callable(getattr(panel, "run", None)))
        if cancel_button is not None:
            self._cancel_mirror = _EnabledMirror(cancel_button, self.actionCancel)

    def run_problem(self) -> None:
        panel = self.dynamics_panel
        f = getattr(panel, "run", None)
        if callable(f):
            f()
            return
        b = panel.findChild(QAbstractButton, "runButton")
        if b is not None and b.isEnabled():
            b.click()

    def cancel_run(self) -> None:
        panel = self.dynamics_panel
        f = getattr(panel, "cancel", None)
        if callable(f):
            f()
            return
        b = panel.findChild(QAbstractButton, "cancelButton")
        if b is not None and b.isEnabled():
            b.click()

    def _on_run_started(self, *_):
        self.statusBar().showMessage("Running…")

    def _on_partial_result(self, table=None):
        if table is not None:
            self._last_result = table

    def _on_run_failed(self, message=""):
        first = str(message).strip().splitlines()[0] if str(message).strip() else "the run failed"
        self._run_failed = first
        self.statusBar().showMessage(f"Run failed: {first}", 15000)

    def _on_run_finished(self, table=None):
        failed = getattr(self, "_run_failed", None)
        self._run_failed = None
        if table is not None:
            self._last_result = table
            self.actionExportResults.setEnabled(True)
        if failed:
            return  # the failure message stays
        if table is None:
            self.statusBar().showMessage("Run ended without results", 8000)
            return
        status = getattr(table, "status", "") or "finished"
        rows = getattr(table, "n_rows", None)
        self.statusBar().showMessage(f"Run {status}" + (f": {rows} samples" if rows is not None else ""), 8000)

    def export_results(self, path: Optional[str] = None) -> bool:
        """Export the results to ``path`` (.csv, .xlsx: the table; .png, .svg: the plot)."""
        if path is None:
            base = self.document.path or os.path.join(self._last_dir(), "results")
            path = dialogs.export_results(self, os.path.splitext(base)[0] + "_results.csv")
            if not path:
                return False
        path = os.fspath(path)
        try:
            f = getattr(self.dynamics_panel, "export_results", None)
            if callable(f):
                f(path)
            else:
                self._export_fallback(path)
        except Exception as e:
            dialogs.error(self, "Cannot export the results", f"{path}: {e}")
            return False
        self.statusBar().showMessage(f"Exported {path}", 6000)
        return True

    def _export_fallback(self, path: str) -> None:
        ext = os.path.splitext(path)[1].lower()
        plot = self.results_plot
        if ext in (".png", ".svg"):
            f = getattr(plot, "export_image", None)
            if callable(f):
                f(path)
            elif ext == ".png":
                if not plot.grab().save(path):
                    raise OSError("the image could not be written")
            else:
                raise ValueError("SVG export needs the results plot")
            return
        table = self._last_result
        if table is None:
            raise ValueError("there are no results yet: run a problem first (F5)")
        if ext not in tuple(RESULT_FILTERS.values()) + (".tsv",):
            raise ValueError(f"unknown format {ext or '(none)'}: use .csv, .xlsx, .png or .svg")
        table.write(path)

    # ------------------------------------------------------------------ title, problems
    def _show_message(self, text: str) -> None:
        self.statusBar().showMessage(text, 6000)

    def _show_long_message(self, text: str) -> None:
        self.statusBar().showMessage(text, 10000)

    def _update_title(self, *_) -> None:
        doc = self.document
        name = doc.display_name
        scene_name = doc.scene.name or ""
        parts = [f"{name}[*]"]
        if scene_name and scene_name != os.path.splitext(name)[0]:
            parts.append(scene_name)
        parts.append("RAUMS")
        self.setWindowTitle(" — ".join(parts))
        self.setWindowModified(doc.dirty)
        self.path_label.setText(doc.path or (f"from {os.path.basename(doc.scene.source_path)} (unsaved copy)"
                                             if doc.scene.source_path else "not saved yet"))

    def _update_problems(self) -> None:
        findings = self.document.findings()
        errors = [f for f in findings if f.severity == "error"]
        warnings = [f for f in findings if f.severity == "warning"]
        self._problems = errors + warnings
        b = self.problems_button
        if errors:
            b.setIcon(icon("error"))
            b.setText(f"{len(errors)} error{'s' if len(errors) != 1 else ''}"
                      + (f", {len(warnings)} warning{'s' if len(warnings) != 1 else ''}" if warnings else ""))
        elif warnings:
            b.setIcon(icon("warning"))
            b.setText(f"{len(warnings)} warning{'s' if len(warnings) != 1 else ''}")
        else:
            b.setIcon(icon("ok"))
            b.setText("Scene valid")
        tip = "\n".join(f"{f.severity}: {f}" for f in self._problems[:20]) or "No errors or warnings"
        b.setToolTip(tip + ("\n\nClick to select the first one" if self._problems else ""))

    def _goto_first_problem(self) -> None:
        if not self._problems:
            return
        f = self._problems[0]
        model = self.component_tree.tree_model
        best = None
        for n in model._walk(model._root):
            p = n.place
            if p and (f.place == p or f.place.startswith(p + ".") or f.place.startswith(p + "[")):
                if best is None or len(p) > len(best.place):
                    best = n
        self.document.select(best.obj if best else self.document.scene)
        self.statusBar().showMessage(f"{f.severity}: {f}", 10000)

    def check_scene(self) -> list:
        findings = self.document.findings()
        if not findings:
            text = "The scene is valid: no errors, no warnings."
        else:
            text = "\n".join(f"{f.severity.upper()}: {f}" for f in findings)
        dialogs.info(self, "Scene check", text)
        return findings

    # ------------------------------------------------------------------ files
    def _last_dir(self) -> str:
        if self.document.path:
            return os.path.dirname(self.document.path)
        d = settings().value("files/lastDir")
        return str(d) if d else os.path.expanduser("~")

    def recent_files(self) -> list:
        return as_list(settings().value("files/recent"))

    def _add_recent(self, path: str) -> None:
        path = os.path.abspath(path)
        s = settings()
        files = [p for p in as_list(s.value("files/recent")) if os.path.abspath(p) != path]
        s.setValue("files/recent", ([path] + files)[:MAX_RECENT])
        s.setValue("files/lastDir", os.path.dirname(path))

    def _fill_recent_menu(self) -> None:
        m = self.recent_menu
        m.clear()
        files = self.recent_files()
        for k, p in enumerate(files):
            a = m.addAction(f"&{k + 1}  {os.path.basename(p)}" if k < 9 else os.path.basename(p))
            a.setToolTip(p)
            a.setStatusTip(p)
            a.setEnabled(os.path.exists(p))
            a.triggered.connect(lambda _c=False, p=p: self.open_file(p))
        if not files:
            m.addAction("(no recent files)").setEnabled(False)
        m.addSeparator()
        clear = m.addAction("Clear Recent Files")
        clear.setEnabled(bool(files))
        clear.triggered.connect(lambda: settings().setValue("files/recent", []))

    def maybe_save(self) -> bool:
        """Before unsaved work is replaced: ask Save / Discard / Cancel. True: go on."""
        if not self.document.dirty:
            return True
        answer = dialogs.ask_save_changes(self, self.document.display_name)
        if answer == "save":
            return self.save_file()
        return answer == "discard"

    def new_file(self) -> bool:
        if not self.maybe_save():
            return False
        self.autosave.discard()
        self.document.reset(new_scene(), None)
        self.document.select(self.document.scene.manipulator)
        self.statusBar().showMessage("New scene", 4000)
        return True

    def open_file(self, path: Optional[str] = None, *, ask: bool = True) -> bool:
        """Open ``path`` (asking for one when None). Errors are shown in a dialog; False then."""
        if path is None:
            path = dialogs.open_scene(self, self._last_dir())
            if not path:
                return False
        path = os.path.abspath(os.fspath(path))
        try:
            scene = load_scene(path)
        except SceneError as e:
            dialogs.error(self, "Cannot open the scene", str(e))
            return False
        except Exception as e:  # anything else the loader did not foresee: say so, do not crash
            dialogs.error(self, "Cannot open the scene", f"{path}: {type(e).__name__}: {e}")
            return False
        if ask and not self.maybe_save():
            return False
        self.autosave.discard()
        self.document.reset(scene, path)
        self.document.select(scene.manipulator)
        self._add_recent(path)
        self.statusBar().showMessage(f"Opened {path}", 6000)
        self.check_recovery()
        return True

    def open_template(self, path) -> bool:
        """Open a bundled scene as an unsaved copy (saving asks for a new name)."""
        try:
            scene = load_scene(path)
        except Exception as e:
            self.statusBar().showMessage(f"Cannot open the example scene: {e}", 10000)
            return False
        self.document.reset(scene, None)
        self.document.select(scene.manipulator)
        return True

    def save_file(self, path: Optional[str] = None) -> bool:
        """Save to ``path`` (default: the scene's file; none yet: ask, as Save As). Atomic."""
        doc = self.document
        if path is None:
            if not doc.path:
                return self.save_file_as()
            path = doc.path
        path = os.path.abspath(os.fspath(path))
        # meshes referenced relative to the old file (or, for an imported URDF not saved yet, by
        # absolute paths) are written relative to the new one: they keep naming the same files
        imported = doc.path is None and getattr(doc.scene, "urdf_path", None) is not None
        rebase = rebased_mesh_files(doc.scene, doc.path or doc.scene.source_path, path, absolute_too=imported)
        scene = doc.scene
        if rebase:
            memo: dict = {}
            scene = copy.deepcopy(doc.scene, memo)
            for shape, file in rebase:
                memo[id(shape)].file = file
        if not self._written("Cannot save the scene", path, lambda: save_scene(scene, path)):
            return False
        for shape, file in rebase:
            shape.file = file
        doc.mark_saved(path)
        self.autosave.discard()
        self._add_recent(path)
        self.statusBar().showMessage(f"Saved {path}", 6000)
        return True

    def _written(self, title: str, path: str, write):
        """``write()``'s result (True for None), or None after its error was shown in a dialog
        titled ``title`` (a scene it cannot write, or the file system's refusal at ``path``)."""
        try:
            result = write()
        except SceneError as e:
            dialogs.error(self, title, str(e))
            return None
        except OSError as e:
            dialogs.error(self, title, f"{path}: {e.strerror or e}")
            return None
        return True if result is None else result

    def save_file_as(self, path: Optional[str] = None) -> bool:
        if path is None:
            doc = self.document
            stem = "".join(ch if ch.isalnum() or ch in "-_." else "_" for ch in (doc.scene.name or "scene")).strip("_")
            suggested = doc.path or os.path.join(self._last_dir(), (stem.lower() or "scene") + ".json")
            path = dialogs.save_scene(self, suggested)
            if not path:
                return False
        path = os.fspath(path)
        if not os.path.splitext(path)[1]:
            path += ".json"
        return self.save_file(path)

    # ------------------------------------------------------------------ drag and drop
    @staticmethod
    def _dropped_file(mime) -> Optional[str]:
        """The first local scene (.json) or URDF (.urdf) file of a drop."""
        if mime is None or not mime.hasUrls():
            return None
        for url in mime.urls():
            if url.isLocalFile() and url.toLocalFile().lower().endswith((".json", ".urdf")):
                return url.toLocalFile()
        return None

    def dragEnterEvent(self, event) -> None:
        if self._dropped_file(event.mimeData()):
            event.acceptProposedAction()
        else:
            super().dragEnterEvent(event)

    def dropEvent(self, event) -> None:
        path = self._dropped_file(event.mimeData())
        if path:
            event.acceptProposedAction()
            self.open_any(path)
        else:
            super().dropEvent(event)

    def open_any(self, path, *, ask: bool = True) -> bool:
        """A scene file, or a URDF (through the import dialog, the file filled in)."""
        if os.fspath(path).lower().endswith(".urdf"):
            return self.import_urdf(path)
        return self.open_file(path, ask=ask)

    # ------------------------------------------------------------------ URDF
    def import_urdf(self, path: Optional[str] = None) -> bool:
        """File → Import URDF: the import dialog (``path`` filled in, if given); the chain it
        imports replaces the scene (after Save / Discard / Cancel for unsaved changes) as a new,
        unsaved scene whose meshes are drawn as they are read. False when nothing was imported."""
        request = dialogs.import_urdf(self, os.fspath(path) if path else "")
        if request is None or request.scene is None:
            return False
        if not self.maybe_save():
            return False
        scene = request.scene
        QApplication.setOverrideCursor(Qt.CursorShape.WaitCursor)
        try:
            allowed, started = self._prepare_imported(scene)
        finally:
            QApplication.restoreOverrideCursor()
        self.autosave.discard()
        self.document.reset(scene, None)
        self.document.select(scene.manipulator)
        n = len(scene.manipulator.links)
        notes = []
        if request.warnings:
            notes.append(f"{len(request.warnings)} warning{'s' if len(request.warnings) != 1 else ''} "
                         "(File → Import URDF lists them)")
        if allowed:
            notes.append(f"{len(allowed)} pair{'s' if len(allowed) != 1 else ''} touching at q = 0 allowed")
        if started:
            notes.append("a starter motion and simulation added (Dynamics panel)")
        self.statusBar().showMessage(f"Imported {os.path.basename(request.path)}: {n} joints up to "
                                     f"{request.tip or scene.manipulator.links[-1].name}; " + "; ".join(notes), 15000)
        return True

    @staticmethod
    def _prepare_imported(scene) -> tuple:
        """An imported arm made ready to run: the pairs touching at q = 0 allowed and, when it
        has none, a starter motion and simulation within its limits. Returns (the allowed
        pairs' warnings, whether the starter problems were added)."""
        from ..problems.contacts import allow_pairs_touching_at_zero
        from ..problems.starter import starter_problems

        try:
            allowed = allow_pairs_touching_at_zero(scene)
        except SceneError:  # geometry the checker refuses: the scene check will name it
            allowed = []
        scene.scene_warnings = list(getattr(scene, "scene_warnings", [])) + allowed
        started = scene.motion is None and scene.simulation is None
        if started:
            scene.motion, scene.simulation = starter_problems(scene.manipulator)
        return allowed, started

    def export_urdf(self, path: Optional[str] = None) -> bool:
        """Write the manipulator as URDF (meshes referenced relative to it); the export's
        warnings (what URDF cannot hold) are shown. False when nothing was written."""
        from ..io.urdf import export_urdf

        doc = self.document
        if path is None:
            stem = os.path.splitext(os.path.basename(doc.path))[0] if doc.path else (doc.scene.name or "robot")
            path = dialogs.save_urdf(self, os.path.join(self._last_dir(), stem + ".urdf"))
            if not path:
                return False
        path = os.path.abspath(os.fspath(path))
        warnings = self._written("Cannot export URDF", path, lambda: export_urdf(doc.scene, path) or [])
        if warnings is None:
            return False
        if warnings:
            dialogs.info(self, "URDF written, with warnings",
                         f"Wrote {path}.\n\n" + "\n".join(f"• {w}" for w in warnings))
        self.statusBar().showMessage(f"Exported the manipulator to {path}", 8000)
        return True

    # ------------------------------------------------------------------ recovery
    def check_recovery(self) -> bool:
        """Offer the recovery file of the current scene, if an earlier session left one that is
        newer than the file. True when the recovered scene was taken."""
        info = self.autosave.find(self.document.path)
        if info is None:
            return False
        if not dialogs.ask_recover(self, info):
            self.autosave.remove(info)
            self.statusBar().showMessage("Discarded the recovered changes", 5000)
            return False
        try:
            scene = self.autosave.load(info)
        except SceneError as e:
            dialogs.error(self, "Cannot recover the changes", str(e))
            return False
        path = self.document.path
        self.document.reset(scene, path)
        self.document.mark_unsaved()
        self.document.select(scene.manipulator)
        self.autosave.remove(info)
        self.autosave.write_now()
        self.statusBar().showMessage("Recovered the unsaved changes — save them to keep them", 10000)
        return True

    # ------------------------------------------------------------------ settings
    def _restore_settings(self) -> None:
        s = settings()
        geometry = s.value("window/geometry")
        if isinstance(geometry, (QByteArray, bytes)) and geometry:
            self.restoreGeometry(QByteArray(geometry))
        else:
            screen = QGuiApplication.primaryScreen()
            avail = screen.availableGeometry() if screen else None
            w, h = 1600, 1000
            if avail is not None and avail.width() > 200:
                w, h = min(w, avail.width() - 40), min(h, avail.height() - 40)
            self.resize(w, h)
            if avail is not None:
                self.move(avail.center() - self.rect().center())
        state = s.value("window/state")
        if isinstance(state, (QByteArray, bytes)) and state:
            self.restoreState(QByteArray(state), STATE_VERSION)
        self.actionDegrees.setChecked(as_bool(s.value("view/degrees"), True))

    def save_settings(self) -> None:
        s = settings()
        s.setValue("window/geometry", self.saveGeometry())
        s.setValue("window/state", self.saveState(STATE_VERSION))
        s.setValue("view/degrees", self.actionDegrees.isChecked())
        s.sync()

    def closeEvent(self, event) -> None:
        if not self.maybe_save():
            event.ignore()
            return
        self.save_settings()
        self.autosave.stop()
        threads.shutdown()  # every job off the GUI thread is cancelled and waited for
        event.accept()

    # ------------------------------------------------------------------ help
    def show_shortcuts(self) -> None:
        rows = []
        for a in (self.actionNew, self.actionOpen, self.actionSave, self.actionSaveAs, self.actionExportResults,
                  self.actionUndo, self.actionRedo, self.tree_panel.actionAddLink, self.tree_panel.actionDuplicate,
                  self.tree_panel.actionRemove, self.tree_panel.actionMoveUp, self.tree_panel.actionMoveDown,
                  self.actionRun, self.actionCancel, self.actionCheck, self.actionShortcuts):
            keys = ", ".join(k.toString(QKeySequence.SequenceFormat.NativeText) for k in a.shortcuts())
            rows.append(f"{keys:<18} {a.text().replace('&', '').rstrip('…')}")
        dialogs.info(self, "Keyboard shortcuts", "\n".join(rows))

    def show_about(self) -> None:
        dialogs.info(self, "About RAUMS",
                     "RAUMS — modelling of robot manipulators and their working environment.\n\n"
                     "Build a manipulator from links (DH or URDF-style joints), place it among "
                     "obstacles, apply loads, and solve its inverse and forward dynamics.")


# --------------------------------------------------------------------------- application


def _light_palette() -> QPalette:
    p = QPalette()
    c = {
        QPalette.ColorRole.Window: "#eef1f4", QPalette.ColorRole.WindowText: "#1f2a33",
        QPalette.ColorRole.Base: "#ffffff", QPalette.ColorRole.AlternateBase: "#f6f8fa",
        QPalette.ColorRole.Text: "#1f2a33", QPalette.ColorRole.Button: "#f4f6f8",
        QPalette.ColorRole.ButtonText: "#1f2a33", QPalette.ColorRole.Highlight: "#2f7fd8",
        QPalette.ColorRole.HighlightedText: "#ffffff", QPalette.ColorRole.ToolTipBase: "#fffef0",
        QPalette.ColorRole.ToolTipText: "#1f2a33", QPalette.ColorRole.PlaceholderText: "#98a4ad",
        QPalette.ColorRole.Link: "#1e88e5", QPalette.ColorRole.Mid: "#c9d1d8", QPalette.ColorRole.Dark: "#9aa6b0",
        QPalette.ColorRole.Light: "#ffffff", QPalette.ColorRole.Midlight: "#e3e8ec",
    }
    for role, color in c.items():
        p.setColor(role, QColor(color))
    for role in (QPalette.ColorRole.WindowText, QPalette.ColorRole.Text, QPalette.ColorRole.ButtonText):
        p.setColor(QPalette.ColorGroup.Disabled, role, QColor("#a0aab2"))
    return p


def application() -> QApplication:
    """The QApplication (made when there is none), with names, style and icon set."""
    app = QApplication.instance()
    if app is None:
        app = QApplication(sys.argv[:1])
    if not app.property("raumsConfigured"):
        app.setOrganizationName(ORGANIZATION)
        if app.applicationName() in ("", "python", "python3") or app.applicationName().startswith("python"):
            app.setApplicationName(APPLICATION)
        app.setApplicationDisplayName("RAUMS")
        app.setWindowIcon(icon("raums"))
        app.setStyle("Fusion")
        app.setPalette(_light_palette())
        app.setProperty("raumsConfigured", True)
    return app


def create_main_window(scene_path=None) -> MainWindow:
    """The main window on ``scene_path``; without one, on the bundled example (an unsaved copy
    of ``scenes/puma560.json``), else on a new scene. A scene that cannot be read is reported
    in a dialog and the window starts on a new scene."""
    application()
    w = MainWindow()
    if scene_path:
        if not w.open_any(os.fspath(scene_path), ask=False):
            w.document.select(w.document.scene.manipulator)
    else:
        if not (DEFAULT_SCENE.exists() and w.open_template(DEFAULT_SCENE)):
            w.document.select(w.document.scene.manipulator)
        w.check_recovery()
    return w


def run(scene_path=None) -> int:
    app = application()
    w = create_main_window(scene_path)
    w.show()

    def excepthook(kind, value, tb):  # an unexpected error: report it, keep the work
        text = "".join(traceback.format_exception(kind, value, tb))
        print(text, file=sys.stderr)
        try:
            w.autosave.write_now()
            w.statusBar().showMessage(f"Internal error: {value} (details on the console)", 15000)
        except Exception:
            pass

    sys.excepthook = excepthook
    return app.exec()
