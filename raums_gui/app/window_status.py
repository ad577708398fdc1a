"""What the main window's title and status bar say: the scene's name and file, the scene's
errors and warnings (:class:`ProblemsIndicator`), and how the last run went (:class:`RunStatus`)."""
from __future__ import annotations

import os
from typing import Optional

from PySide6.QtCore import QObject, Qt
from PySide6.QtWidgets import QLabel, QStatusBar, QToolButton

from . import icon, plural


def window_title(document) -> str:
    """"arm.json[*] — Scene name — RAUMS" (the scene's name left out when the file says it)."""
    name = document.display_name
    scene_name = document.scene.name or ""
    parts = [f"{name}[*]"]
    if scene_name and scene_name != os.path.splitext(name)[0]:
        parts.append(scene_name)
    parts.append("RAUMS")
    return " — ".join(parts)


def path_text(document) -> str:
    """The status bar's line about the scene's file."""
    if document.path:
        return document.path
    source = document.scene.source_path
    return f"from {os.path.basename(source)} (unsaved copy)" if source else "not saved yet"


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
    status_bar.showMessage("Ready", 3000)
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
        if errors:
            self.setIcon(icon("error"))
            self.setText(plural(len(errors), "error") + (f", {plural(len(warnings), 'warning')}" if warnings else ""))
        elif warnings:
            self.setIcon(icon("warning"))
            self.setText(plural(len(warnings), "warning"))
        else:
            self.setIcon(icon("ok"))
            self.setText("Scene valid")
        tip = "\n".join(f"{f.severity}: {f}" for f in self.problems[:20]) or "No errors or warnings"
        self.setToolTip(tip + ("\n\nClick to select the first one" if self.problems else ""))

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
        self.status_bar.showMessage(f"{f.severity}: {f}", 10000)


class RunStatus(QObject):
    """The status bar's lines about the dynamics panel's runs; the first result of a run enables
    ``export_action``, results cleared (a different scene) disable it."""

    def __init__(self, panel, status_bar: QStatusBar, export_action):
        super().__init__(status_bar)
        self.status_bar = status_bar
        self.export_action = export_action
        self.failed: Optional[str] = None  # the first line of the running run's failure
        panel.runStarted.connect(lambda: status_bar.showMessage("Running…"))
        panel.runFailed.connect(self.on_failed)
        panel.runFinished.connect(self.on_finished)
        panel.resultsCleared.connect(self.on_cleared)

    def on_cleared(self) -> None:
        self.failed = None
        self.export_action.setEnabled(False)

    def on_failed(self, message: str = "") -> None:
        self.failed = message.strip().splitlines()[0] if message.strip() else "the run failed"
        self.status_bar.showMessage(f"Run failed: {self.failed}", 15000)

    def on_finished(self, table=None) -> None:
        failed, self.failed = self.failed, None
        if table is not None:
            self.export_action.setEnabled(True)
        if failed:
            return  # the failure message stays
        if table is None:
            self.status_bar.showMessage("Run ended without results", 8000)
            return
        self.status_bar.showMessage(f"Run {table.status or 'finished'}: {table.n_rows} samples", 8000)
