"""The main window's layout: a 3D viewport in the middle, dock widgets around it (component tree,
property editor, dynamics panel, results table and plot, the analysis views), the menus and the
toolbar of :mod:`raums_gui.app.actions`, a status bar; and the wiring between them.

File operations are the window's :class:`~raums_gui.app.document.files.FileController`
(``window.files``). Window layout and preferences live in the application's settings
(:mod:`raums_gui.app.settings`).
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Optional

from PySide6.QtCore import QEvent, QObject, Qt
from PySide6.QtGui import QAction, QGuiApplication
from PySide6.QtWidgets import QAbstractButton, QDockWidget, QMainWindow, QTabWidget, QWidget

from . import icon, threads
from .actions import ACTIONS, MENUS, TOOLBAR, build_actions, build_menus, build_toolbar
from .analysis.controller import AnalysisController
from .application import after_first_paint, application
from .document.autosave import Autosave
from ..model.edits import new_scene
from .document.files import FileController, dropped_file
from .document.scene_document import SceneDocument
from .panels.component_tree import ComponentTreePanel
from .panels.dynamics_panel import DynamicsPanel
from .panels.property_editor import PropertyEditor
from .panels.results_plot import ResultsPlot
from .panels.results_table import ResultsTableView
from .settings import as_bool, restore_window, save_window, settings
from .studies.vary_menu import VaryEntries
from .viewport.view3d import Viewport3D
from .widgets.dock_tabs import DockTabs
from .threads import kernel_preload
from .threads.imports import import_once
from .window_status import KernelStatus, RunStatus, fill_status_bar, path_text, window_title

if TYPE_CHECKING:  # the Study dock's imports load compiled kernels: made after the first paint
    from .studies.dock import StudyPanel

STATE_VERSION = 2  # 2: the analysis docks
DOCK_FEATURES = (QDockWidget.DockWidgetFeature.DockWidgetMovable | QDockWidget.DockWidgetFeature.DockWidgetFloatable
                 | QDockWidget.DockWidgetFeature.DockWidgetClosable)
SMALL_SCREEN_HEIGHT = 900  # px of screen height below which the Results Table joins the bottom tabs
CORNERS = ((Qt.Corner.TopLeftCorner, Qt.DockWidgetArea.LeftDockWidgetArea),  # the side docks take the corners
           (Qt.Corner.BottomLeftCorner, Qt.DockWidgetArea.LeftDockWidgetArea),
           (Qt.Corner.TopRightCorner, Qt.DockWidgetArea.RightDockWidgetArea),
           (Qt.Corner.BottomRightCorner, Qt.DockWidgetArea.RightDockWidgetArea))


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


def _small_screen() -> bool:
    screen = QGuiApplication.primaryScreen()
    return screen is not None and screen.availableGeometry().height() < SMALL_SCREEN_HEIGHT


def _dock(window, name: str, title: str, widget: QWidget) -> QDockWidget:
    d = QDockWidget(title, window)
    d.setObjectName(name)
    d.setWidget(widget)
    d.setFeatures(DOCK_FEATURES)
    return d


def _toggle(widget, name: str) -> QAction:
    """The show/hide action of a dock or toolbar (objectName ``actionShow_<name>``), for View."""
    a = widget.toggleViewAction()
    a.setObjectName(f"actionShow_{name}")
    return a


class MainWindow(QMainWindow):
    """The main window on ``document`` (a new scene when None); see the module docstring."""

    def __init__(self, document: Optional[SceneDocument] = None, parent=None, deferred: bool = False):
        super().__init__(parent)
        self.deferred = deferred  # the analysis views and the Study dock are made after the first paint
        self.setObjectName("mainWindow")
        self.setWindowIcon(icon("raums"))
        self.setDockNestingEnabled(True)
        self.setAcceptDrops(True)
        self.document = doc = document if document is not None else SceneDocument(new_scene())
        doc.setParent(self)

        self._make_widgets()
        self.autosave = Autosave(doc, parent=self)
        self.autosave.failed.connect(lambda text: self._show_message(text, 10000))
        self.files = FileController(self, doc, self.autosave, self.dynamics_panel)
        self.files.message.connect(self.statusBar().showMessage)
        self._make_docks()
        self.declared_actions = build_actions(self, ACTIONS)
        build_toolbar(self, TOOLBAR, self.declared_actions)
        self.view_toggles = [_toggle(d, d.objectName()) for d in self.docks] + [_toggle(self.toolbar, "mainToolbar")]
        self.menus = build_menus(self, MENUS, self.declared_actions)
        self.path_label, self.problems_button = fill_status_bar(self.statusBar(), doc, self.component_tree.tree_model)
        preload = kernel_preload.preload()
        self.kernel_status = KernelStatus(preload, self.statusBar()) if preload is not None else None
        self._connect_dynamics()
        doc.dirtyChanged.connect(self.setWindowModified)
        for signal in (doc.pathChanged, doc.sceneReset, doc.changed):
            signal.connect(self._update_title)
        self._update_title()
        restore_window(self, STATE_VERSION)
        self.actionDegrees.setChecked(as_bool(settings().value("view/degrees"), True))
        if deferred:
            after_first_paint(self, self._load_the_rest)

    def _load_the_rest(self) -> None:
        """After the first paint, once the kernels' modules are imported (by the preload's thread
        when there is a preload: the GUI thread does not wait for them), the analysis views and
        the Study dock."""
        kernel_preload.when_ready(kernel_preload.IMPORTS, self._make_the_rest, self)

    def _make_the_rest(self) -> None:
        import_once()  # done already after the preload's import; here when there is no preload
        self.analysis.make_views_later(then=self.ensure_study_panel)

    # ------------------------------------------------------------------ widgets and docks
    def _make_widgets(self) -> None:
        doc = self.document
        self.tree_panel = ComponentTreePanel(doc, self)
        self.component_tree = self.tree_panel.view
        self.tree_panel.statusMessage.connect(self._show_message)
        self.property_editor = PropertyEditor(doc, self)
        self.property_editor.statusMessage.connect(lambda text: self._show_message(text, 10000))
        self.property_editor.set_group_actions({
            "environment": list(self.tree_panel.object_actions.values()),
            "loads": [self.tree_panel.actionAddForce, self.tree_panel.actionAddMoment],
        })
        self.viewport = Viewport3D(doc, self)
        self.setCentralWidget(self.viewport)
        self.results_table = ResultsTableView()
        self.results_plot = ResultsPlot()
        self.dynamics_panel = DynamicsPanel(doc, self)
        self.analysis = AnalysisController(self, self.dynamics_panel, doc, deferred=self.deferred)
        self.study_panel = None if self.deferred else self._new_study_panel()
        self.vary_entries = VaryEntries(doc, [self.property_editor, self.dynamics_panel], self)
        self.vary_entries.requested.connect(lambda path, value: self.ensure_study_panel().add_path(path, value))

    def _new_study_panel(self) -> StudyPanel:
        from .studies.dock import StudyPanel

        return StudyPanel(self.document, self)

    def ensure_study_panel(self) -> StudyPanel:
        """The Study dock's panel (made now if the window deferred it)."""
        if self.study_panel is None:
            self.study_panel = self._new_study_panel()
            self.study_dock.setWidget(self.study_panel)
        return self.study_panel

    def _make_docks(self) -> None:
        for corner, area in CORNERS:
            self.setCorner(corner, area)
        self.tree_dock = _dock(self, "componentTreeDock", self.tr("Components"), self.tree_panel)
        self.property_dock = _dock(self, "propertyEditorDock", self.tr("Properties"), self.property_editor)
        self.dynamics_dock = _dock(self, "dynamicsPanelDock", self.tr("Dynamics"), self.dynamics_panel)
        self.table_dock = _dock(self, "resultsTableDock", self.tr("Results Table"), self.results_table)
        self.plot_dock = _dock(self, "resultsPlotDock", self.tr("Results Plot"), self.results_plot)
        self.analysis_docks = self.analysis.make_docks(lambda name, title, widget: _dock(self, name, title, widget))
        self.study_dock = _dock(self, "studyDock", self.tr("Study"), self.study_panel or QWidget())
        for d in self.analysis_docks:  # a deferred view the user turns to is made at once
            d.visibilityChanged.connect(lambda visible: visible and self.analysis.ensure_views())
        self.study_dock.visibilityChanged.connect(lambda visible: visible and self.ensure_study_panel())
        self.docks = [self.tree_dock, self.property_dock, self.dynamics_dock, self.table_dock, self.plot_dock]
        self.docks += self.analysis_docks + [self.study_dock]
        self.dock_tabs = DockTabs(self, self.docks)
        self.setTabPosition(Qt.DockWidgetArea.BottomDockWidgetArea, QTabWidget.TabPosition.North)
        self.apply_default_layout()

    def apply_default_layout(self, small: Optional[bool] = None) -> None:
        """Components over Properties on the left, Dynamics over the Results Table on the right, the
        Results Plot under the 3D view, the analysis views tabbed with it. On a screen under
        :data:`SMALL_SCREEN_HEIGHT` px (or with ``small``) the Results Table is a tab beside the
        Results Plot, so that Dynamics has the right side's height for its inputs."""
        for d in self.docks:
            d.setFloating(False)
            if self.dockWidgetArea(d) != Qt.DockWidgetArea.NoDockWidgetArea:  # a clean slate: a dock left
                self.removeDockWidget(d)  # in a tab group would keep its old place there
        self.addDockWidget(Qt.DockWidgetArea.LeftDockWidgetArea, self.tree_dock)
        self.addDockWidget(Qt.DockWidgetArea.RightDockWidgetArea, self.dynamics_dock)
        self.addDockWidget(Qt.DockWidgetArea.BottomDockWidgetArea, self.plot_dock)
        self.splitDockWidget(self.tree_dock, self.property_dock, Qt.Orientation.Vertical)
        if _small_screen() if small is None else small:
            self.tabifyDockWidget(self.plot_dock, self.table_dock)
        else:
            self.splitDockWidget(self.dynamics_dock, self.table_dock, Qt.Orientation.Vertical)
        for d in self.analysis_docks + [self.study_dock]:
            self.tabifyDockWidget(self.plot_dock, d)
        for d in self.docks:
            d.show()
        self.plot_dock.raise_()
        self.resizeDocks([self.tree_dock, self.dynamics_dock], [370, 400], Qt.Orientation.Horizontal)
        self.resizeDocks([self.tree_dock, self.property_dock], [380, 520], Qt.Orientation.Vertical)
        self.resizeDocks([self.dynamics_dock, self.table_dock], [540, 360], Qt.Orientation.Vertical)
        self.resizeDocks([self.plot_dock], [380], Qt.Orientation.Vertical)

    def _connect_dynamics(self) -> None:
        panel = self.dynamics_panel
        panel.attach_results(self.results_table, self.results_plot)
        panel.attach_viewport(self.viewport)
        self.run_status = RunStatus(panel, self.statusBar(), self.actionExportResults)
        self._run_mirror = _EnabledMirror(panel.runButton, self.actionRun)
        self._cancel_mirror = _EnabledMirror(panel.cancelButton, self.actionCancel)

    def _show_message(self, text: str, ms: int = 6000) -> None:
        self.statusBar().showMessage(text, ms)

    def _update_title(self, *_) -> None:
        self.setWindowTitle(window_title(self.document))
        self.setWindowModified(self.document.dirty)
        self.path_label.setText(path_text(self.document))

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

    # ------------------------------------------------------------------ closing
    def closeEvent(self, event) -> None:
        if not self.files.maybe_save():
            event.ignore()
            return
        settings().setValue("view/degrees", self.actionDegrees.isChecked())
        save_window(self, STATE_VERSION)  # and the settings written out
        self.autosave.stop()
        self.hide()  # the window goes at once; a job still inside a step ends before the process
        threads.shutdown(drop_outcomes=True)  # every job off the GUI thread cancelled (its outcome dropped), waited for
        event.accept()


def create_main_window(scene_path=None, deferred: bool = False) -> MainWindow:
    """The main window on ``scene_path``; without one, on the bundled example (an unsaved copy
    of ``scenes/puma560.json``), else on a new scene. A scene that cannot be read is reported
    in a dialog and the window starts on a new scene. ``deferred``: the analysis views and the
    Study dock are made after the window's first paint (the desktop application's way)."""
    application()
    window = MainWindow(deferred=deferred)
    window.files.open_initial(scene_path)
    return window


__all__ = ["MainWindow", "create_main_window", "STATE_VERSION"]
