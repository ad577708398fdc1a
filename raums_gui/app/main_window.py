"""The main window's layout: a 3D viewport in the middle, dock widgets around it (component tree,
property editor, dynamics panel, results table and plot, the analysis views), the menus and the
toolbar of :mod:`raums_gui.app.actions`, a status bar; and the wiring between them.

File operations are the window's :class:`~raums_gui.app.document.files.FileController`
(``window.files``). Window layout and preferences live in the application's settings
(:mod:`raums_gui.app.settings`).
"""
from __future__ import annotations

import os
from typing import Optional

from PySide6.QtCore import QByteArray, QEvent, QObject, Qt
from PySide6.QtGui import QAction, QGuiApplication
from PySide6.QtWidgets import QAbstractButton, QDockWidget, QLabel, QMainWindow, QTabWidget, QToolButton, QWidget

from . import icon, plural
from .actions import ACTIONS, MENUS, TOOLBAR, build_actions, build_menus, build_toolbar
from .analysis.controller import AnalysisController
from .application import application
from .dialogs import dialogs
from .document.autosave import Autosave
from .document.commands import new_scene
from .document.files import FileController, dropped_file
from .document.scene_document import SceneDocument
from .panels.component_tree import ComponentTreePanel
from .panels.dynamics_panel import DynamicsPanel
from .panels.property_editor import PropertyEditor
from .panels.results_view import ResultsPlot, ResultsTableView
from .settings import as_bool, settings
from .viewport.view3d import Viewport3D

STATE_VERSION = 2  # 2: the analysis docks
DOCK_FEATURES = (QDockWidget.DockWidgetFeature.DockWidgetMovable | QDockWidget.DockWidgetFeature.DockWidgetFloatable
                 | QDockWidget.DockWidgetFeature.DockWidgetClosable)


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


class MainWindow(QMainWindow):
    """The main window on ``document`` (a new scene when None); see the module docstring."""

    def __init__(self, document: Optional[SceneDocument] = None, parent=None):
        super().__init__(parent)
        self.setObjectName("mainWindow")
        self.setWindowIcon(icon("raums"))
        self.setDockNestingEnabled(True)
        self.setAcceptDrops(True)
        self.document = document if document is not None else SceneDocument(new_scene())
        self.document.setParent(self)
        self._run_failed: Optional[str] = None
        self._problems: list = []

        self._make_widgets()
        self.autosave = Autosave(self.document, parent=self)
        self.autosave.failed.connect(self._show_long_message)
        self.files = FileController(self, self.document, self.autosave, self.dynamics_panel)
        self.files.message.connect(self.statusBar().showMessage)
        self._make_docks()
        self.declared_actions = build_actions(self, ACTIONS)
        build_toolbar(self, TOOLBAR, self.declared_actions)
        self.view_toggles = [self._toggle(d, d.objectName()) for d in self.docks]
        self.view_toggles.append(self._toggle(self.toolbar, "mainToolbar"))
        self.menus = build_menus(self, MENUS, self.declared_actions)
        self._make_status_bar()
        self._connect_dynamics()

        doc = self.document
        doc.dirtyChanged.connect(self.setWindowModified)
        doc.pathChanged.connect(self._update_title)
        doc.sceneReset.connect(self._update_title)
        doc.changed.connect(self._update_title)
        doc.contentChanged.connect(self._update_problems)
        self._update_title()
        self._update_problems()
        self._restore_settings()

    # ------------------------------------------------------------------ widgets and docks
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
        self.viewport = Viewport3D(doc, self)
        self.setCentralWidget(self.viewport)
        self.results_table = ResultsTableView()
        self.results_plot = ResultsPlot()
        self.dynamics_panel = DynamicsPanel(doc, self)
        self.analysis = AnalysisController(self, self.dynamics_panel, doc)

    def _dock(self, name: str, title: str, widget: QWidget) -> QDockWidget:
        d = QDockWidget(title, self)
        d.setObjectName(name)
        d.setWidget(widget)
        d.setFeatures(DOCK_FEATURES)
        return d

    def _make_docks(self) -> None:
        for corner, area in ((Qt.Corner.TopLeftCorner, Qt.DockWidgetArea.LeftDockWidgetArea),
                             (Qt.Corner.BottomLeftCorner, Qt.DockWidgetArea.LeftDockWidgetArea),
                             (Qt.Corner.TopRightCorner, Qt.DockWidgetArea.RightDockWidgetArea),
                             (Qt.Corner.BottomRightCorner, Qt.DockWidgetArea.RightDockWidgetArea)):
            self.setCorner(corner, area)
        self.tree_dock = self._dock("componentTreeDock", "Components", self.tree_panel)
        self.property_dock = self._dock("propertyEditorDock", "Properties", self.property_editor)
        self.dynamics_dock = self._dock("dynamicsPanelDock", "Dynamics", self.dynamics_panel)
        self.table_dock = self._dock("resultsTableDock", "Results Table", self.results_table)
        self.plot_dock = self._dock("resultsPlotDock", "Results Plot", self.results_plot)
        self.analysis_docks = self.analysis.make_docks(self._dock)
        self.docks = [self.tree_dock, self.property_dock, self.dynamics_dock, self.table_dock, self.plot_dock]
        self.docks += self.analysis_docks
        self.setTabPosition(Qt.DockWidgetArea.BottomDockWidgetArea, QTabWidget.TabPosition.North)
        self.apply_default_layout()

    @staticmethod
    def _toggle(widget, name: str) -> QAction:
        """The show/hide action of a dock or toolbar (objectName ``actionShow_<name>``), for View."""
        a = widget.toggleViewAction()
        a.setObjectName(f"actionShow_{name}")
        return a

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

    # ------------------------------------------------------------------ runs
    def _connect_dynamics(self) -> None:
        panel = self.dynamics_panel
        panel.attach_results(self.results_table, self.results_plot)
        panel.attach_viewport(self.viewport)
        panel.runStarted.connect(lambda: self.statusBar().showMessage("Running…"))
        panel.runFinished.connect(self._on_run_finished)
        panel.runFailed.connect(self._on_run_failed)
        self._run_mirror = _EnabledMirror(panel.runButton, self.actionRun)
        self._cancel_mirror = _EnabledMirror(panel.cancelButton, self.actionCancel)

    def _on_run_failed(self, message: str = "") -> None:
        first = message.strip().splitlines()[0] if message.strip() else "the run failed"
        self._run_failed = first
        self.statusBar().showMessage(f"Run failed: {first}", 15000)

    def _on_run_finished(self, table=None) -> None:
        failed, self._run_failed = self._run_failed, None
        if table is not None:
            self.actionExportResults.setEnabled(True)
        if failed:
            return  # the failure message stays
        if table is None:
            self.statusBar().showMessage("Run ended without results", 8000)
            return
        self.statusBar().showMessage(f"Run {table.status or 'finished'}: {table.n_rows} samples", 8000)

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
            b.setText(plural(len(errors), "error") + (f", {plural(len(warnings), 'warning')}" if warnings else ""))
        elif warnings:
            b.setIcon(icon("warning"))
            b.setText(plural(len(warnings), "warning"))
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
        """Run → Check Scene: the scene's errors and warnings in a dialog; returns them."""
        findings = self.document.findings()
        if not findings:
            text = "The scene is valid: no errors, no warnings."
        else:
            text = "\n".join(f"{f.severity.upper()}: {f}" for f in findings)
        dialogs.info(self, "Scene check", text)
        return findings

    # ------------------------------------------------------------------ drag and drop
    def dragEnterEvent(self, event) -> None:
        if dropped_file(event.mimeData()):
            event.acceptProposedAction()
        else:
            super().dragEnterEvent(event)

    def dropEvent(self, event) -> None:
        path = dropped_file(event.mimeData())
        if path:
            event.acceptProposedAction()
            self.files.open_any(path)
        else:
            super().dropEvent(event)

    # ------------------------------------------------------------------ settings, closing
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
        if not self.files.maybe_save():
            event.ignore()
            return
        self.save_settings()
        self.autosave.stop()
        self.analysis.shutdown()
        self.dynamics_panel.shutdown()
        event.accept()


def create_main_window(scene_path=None) -> MainWindow:
    """The main window on ``scene_path``; without one, on the bundled example (an unsaved copy
    of ``scenes/puma560.json``), else on a new scene. A scene that cannot be read is reported
    in a dialog and the window starts on a new scene."""
    application()
    window = MainWindow()
    window.files.open_initial(scene_path)
    return window


__all__ = ["MainWindow", "create_main_window", "STATE_VERSION"]
