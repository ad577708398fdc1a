"""What the main window's title and status bar say: the scene's name and file, the scene's
errors and warnings (:class:`ProblemsIndicator`), how the last run went (:class:`RunStatus`),
and that the compiled kernels are being prepared on a first start (:class:`KernelStatus`)."""
from __future__ import annotations

import os
from typing import Optional

from PySide6.QtCore import QCoreApplication, QObject, Qt
from PySide6.QtWidgets import QHBoxLayout, QLabel, QProgressBar, QStatusBar, QToolButton, QWidget

from ..model.edits import UNTITLED
from . import icon
from .i18n import finding_text, severity_text


def window_title(document) -> str:
    """"arm.json[*] — Scene name — RAUMS" (the scene's name left out when the file says it, and
    a new scene's "Untitled" when the window says it in its language)."""
    name = document.display_name
    scene_name = document.scene.name or ""
    parts = [f"{name}[*]"]
    if scene_name == UNTITLED and not document.path:
        scene_name = ""
    if scene_name and scene_name != os.path.splitext(name)[0]:
        parts.append(scene_name)
    parts.append("RAUMS")
    return " — ".join(parts)


def path_text(document) -> str:
    """The status bar's line about the scene's file."""
    if document.path:
        return document.path
    source = document.scene.source_path
    if source:
        return QCoreApplication.translate("StatusBar", "from %1 (unsaved copy)").replace("%1", os.path.basename(source))
    return QCoreApplication.translate("StatusBar", "not saved yet")


def fill_status_bar(status_bar: QStatusBar, document, tree_model) -> tuple:
    """The status bar's lasting parts: the line about the scene's file (objectName ``pathLabel``,
    :func:`path_text`) and the :class:`ProblemsIndicator`; returns (label, indicator)."""
    status_bar.setObjectName("statusBar")
    label = QLabel()
    label.setObjectName("pathLabel")
    label.setStyleSheet("color: #6b7780; padding: 0 6px;")
    indicator = ProblemsIndicator(document, tree_model, status_bar)
    status_bar.addPermanentWidget(label)
    status_bar.addPermanentWidget(indicator)
    status_bar.showMessage(QCoreApplication.translate("StatusBar", "Ready"), 3000)
    return label, indicator


class ProblemsIndicator(QToolButton):
    """The status bar's count of the scene's errors and warnings (objectName ``problemsIndicator``);
    clicked, it selects the component of the first one in the component tree."""

    def __init__(self, document, tree_model, status_bar: QStatusBar):
        super().__init__(status_bar)
        self.setObjectName("problemsIndicator")
        self.setAutoRaise(True)
        self.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonTextBesideIcon)
        self.document = document
        self.tree_model = tree_model
        self.status_bar = status_bar
        self.problems: list = []
        self.clicked.connect(self.select_first)
        document.contentChanged.connect(self.update_problems)
        self.update_problems()

    def update_problems(self) -> None:
        findings = self.document.findings()
        errors = [f for f in findings if f.severity == "error"]
        warnings = [f for f in findings if f.severity == "warning"]
        self.problems = errors + warnings
        errors_text = QCoreApplication.translate("StatusBar", "%n error(s)", None, len(errors))
        warnings_text = QCoreApplication.translate("StatusBar", "%n warning(s)", None, len(warnings))
        if errors:
            self.setIcon(icon("error"))
            self.setText(errors_text + (", " + warnings_text if warnings else ""))
        elif warnings:
            self.setIcon(icon("warning"))
            self.setText(warnings_text)
        else:
            self.setIcon(icon("ok"))
            self.setText(QCoreApplication.translate("StatusBar", "Scene valid"))
        tip = "\n".join(problem_line(f) for f in self.problems[:20])
        if self.problems:
            tip += "\n\n" + QCoreApplication.translate("StatusBar", "Click to select the first one")
        self.setToolTip(tip or QCoreApplication.translate("StatusBar", "No errors or warnings"))

    def select_first(self) -> None:
        """Select the innermost component whose place holds the first problem."""
        if not self.problems:
            return
        f = self.problems[0]
        model = self.tree_model
        best = None
        for n in model._walk(model._root):
            p = n.place
            if p and (f.place == p or f.place.startswith(p + ".") or f.place.startswith(p + "[")):
                if best is None or len(p) > len(best.place):
                    best = n
        self.document.select(best.obj if best else self.document.scene)
        self.status_bar.showMessage(problem_line(f), 10000)


class RunStatus(QObject):
    """The status bar's lines about the dynamics panel's runs; the first result of a run enables
    ``export_action``, results cleared (a different scene) disable it."""

    def __init__(self, panel, status_bar: QStatusBar, export_action):
        super().__init__(status_bar)
        self.status_bar = status_bar
        self.export_action = export_action
        self.failed: Optional[str] = None  # the first line of the running run's failure
        panel.runStarted.connect(lambda: status_bar.showMessage(QCoreApplication.translate("StatusBar", "Running…")))
        panel.runFailed.connect(self.on_failed)
        panel.runFinished.connect(self.on_finished)
        panel.resultsCleared.connect(self.on_cleared)

    def on_cleared(self) -> None:
        self.failed = None
        self.export_action.setEnabled(False)

    def on_failed(self, message: str = "") -> None:
        self.failed = (message.strip().splitlines()[0] if message.strip()
                       else QCoreApplication.translate("StatusBar", "the run failed"))
        self.status_bar.showMessage(QCoreApplication.translate("StatusBar", "Run failed: %1").replace("%1", self.failed),
                                    15000)

    def on_finished(self, table=None) -> None:
        failed, self.failed = self.failed, None
        if table is not None:
            self.export_action.setEnabled(True)
        if failed:
            return  # the failure message stays
        if table is None:
            self.status_bar.showMessage(QCoreApplication.translate("StatusBar", "Run ended without results"), 8000)
            return
        self.status_bar.showMessage(run_end_text(table.status, table.n_rows), 8000)


class KernelStatus(QWidget):
    """In the status bar while numba compiles the kernels the background preload needs (the
    cache missed: a first start, or a numba upgrade): "Preparing compiled kernels — first start
    only" (objectName ``kernelStatus``) and a progress bar of the preload's steps
    (``kernelProgress``, busy until the first step is done). Hidden otherwise; "Compiled kernels
    ready" for a while once the preload ends after compiling."""

    def __init__(self, preload, status_bar: QStatusBar):
        super().__init__(status_bar)
        self.setObjectName("kernelStatusBox")
        self.status_bar = status_bar
        lay = QHBoxLayout(self)
        lay.setContentsMargins(0, 0, 6, 0)
        self.label = QLabel(self.tr("Preparing compiled kernels — first start only"), self)
        self.label.setObjectName("kernelStatus")
        self.label.setToolTip(self.tr("The numerical kernels are compiled once for this installation "
                                      "(a minute or more) and then kept; the window stays usable meanwhile."))
        self.progress = QProgressBar(self)
        self.progress.setObjectName("kernelProgress")
        self.progress.setRange(0, 0)  # busy until the first step is done
        self.progress.setMaximumWidth(140)
        self.progress.setFormat("%v / %m")
        lay.addWidget(self.label)
        lay.addWidget(self.progress)
        self.setVisible(False)
        status_bar.addPermanentWidget(self)
        preload.compiling.connect(self.on_compiling)
        preload.stepDone.connect(self.on_step)
        preload.ready.connect(self.on_ready)
        if preload.is_compiling:
            self.on_compiling()

    def on_compiling(self) -> None:
        self.setVisible(True)

    def on_step(self, _name: str, done: int, total: int) -> None:
        self.progress.setRange(0, total)
        self.progress.setValue(done)

    def on_ready(self) -> None:
        if self.isVisible():
            self.setVisible(False)
            self.status_bar.showMessage(self.tr("Compiled kernels ready"), 6000)


def run_end_text(status: str, n_rows: int) -> str:
    """"Run complete: 101 samples" in the installed language (``status`` a ResultTable's)."""
    if status == "complete":
        return QCoreApplication.translate("StatusBar", "Run complete: %n sample(s)", None, n_rows)
    if status == "cancelled":
        return QCoreApplication.translate("StatusBar", "Run cancelled: %n sample(s)", None, n_rows)
    if status == "stopped on contact":
        return QCoreApplication.translate("StatusBar", "Run stopped on contact: %n sample(s)", None, n_rows)
    if status == "failed":
        return QCoreApplication.translate("StatusBar", "Run failed: %n sample(s)", None, n_rows)
    if not status:
        return QCoreApplication.translate("StatusBar", "Run finished: %n sample(s)", None, n_rows)
    return QCoreApplication.translate("StatusBar", "Run %1: %n sample(s)", None, n_rows).replace("%1", status)


def problem_line(finding) -> str:
    """"error: place: problem" in the installed language."""
    return f"{severity_text(finding.severity)}: {finding_text(finding)}"
