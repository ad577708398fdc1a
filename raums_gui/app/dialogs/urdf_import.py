"""File → Import URDF: the dialog that picks the file, the package folders and the chain's end.

The dialog reads the URDF as soon as a file is chosen (a few milliseconds for a vendor arm) and
imports it again whenever the chain end or the package folders change, so the user sees, before
pressing Import, how many joints the chain has, which meshes were found, and every warning (a
locked branch, a mimic joint, a mesh not found). The imported scene travels with the result,
so the main window does not read the file again.

Remembered in QSettings: the package folders (``urdf/packageDirs``), the last folder
(``urdf/lastDir``) and the chain end chosen for each file (``urdf/tips``).
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Optional

from PySide6.QtCore import QSignalBlocker, Qt
from PySide6.QtWidgets import (
    QComboBox, QDialog, QDialogButtonBox, QFileDialog, QFormLayout, QHBoxLayout, QLabel, QLineEdit,
    QListWidget, QPlainTextEdit, QPushButton, QVBoxLayout, QWidget,
)

from ...io.meshes import mesh_shapes
from ...io.urdf import import_urdf_with_report, urdf_chain_ends
from ...model.validation import SceneError
from ..i18n import finding_text, scene_error_text
from ..settings import as_list, settings

URDF_FILTER = "URDF robot descriptions (*.urdf *.xml);;All files (*)"
END_WORDS = ("tcp", "tool", "flange", "grasp", "end_effector", "endeffector", "eef")  # surest first


@dataclass
class UrdfImport:
    """What the dialog hands back: the file, the chosen chain end, the package folders, and the
    scene imported from them with its warnings."""

    path: str
    tip: Optional[str]
    package_dirs: list
    scene: object = None
    warnings: list = field(default_factory=list)


def _tool_rank(name: str) -> Optional[int]:
    """How surely a link name means the tool (0 surest), or None: ``..._tcp``, ``tool0``,
    ``flange``, ``grasptarget``, ``end_effector`` / ``eef`` / ``ee_link``."""
    low = name.lower()
    for rank, word in enumerate(END_WORDS):
        if word in low:
            return rank
    if "ee" in low.replace("-", "_").split("_"):
        return len(END_WORDS)
    return None


def preferred_chain_end(ends) -> Optional[str]:
    """The chain end to offer first: among the leaves, those named like a tool (a gripper's
    finger is rarely meant), the longest chain, then the surest name; without such a leaf, the
    leaf with the longest chain."""
    leaves = [e for e in ends if e.leaf] or list(ends)
    if not leaves:
        return None
    named = [e for e in leaves if _tool_rank(e.link) is not None]
    if named:
        return min(named, key=lambda e: (-len(e.joints), _tool_rank(e.link))).link
    return max(leaves, key=lambda e: len(e.joints)).link


def remembered_package_dirs() -> list:
    return [d for d in as_list(settings().value("urdf/packageDirs")) if d]


class UrdfImportDialog(QDialog):
    """Choose a URDF, its package folders and the link the chain ends at; see the module doc."""

    def __init__(self, parent=None, path: str = "", package_dirs=None, directory: str = ""):
        super().__init__(parent)
        self.setObjectName("urdfImportDialog")
        self.setWindowTitle(self.tr("Import URDF"))
        self.setMinimumWidth(620)
        self._directory = directory
        self._ends: list = []
        self.result_import: Optional[UrdfImport] = None

        self.path_edit = QLineEdit(self)
        self.path_edit.setObjectName("urdfPath")
        self.path_edit.setPlaceholderText("robot.urdf")
        browse = QPushButton(self.tr("Browse…"), self)
        browse.setObjectName("urdfBrowse")
        browse.clicked.connect(self._browse)
        file_row = QHBoxLayout()
        file_row.addWidget(self.path_edit, 1)
        file_row.addWidget(browse)

        self.package_list = QListWidget(self)
        self.package_list.setObjectName("urdfPackageDirs")
        self.package_list.setToolTip(self.tr("Folders where package://NAME/… mesh paths are looked up, as "
                                             "FOLDER/NAME/… or FOLDER/… (remembered). The folders beside the URDF "
                                             "are searched anyway."))
        self.package_list.setMaximumHeight(90)
        add = QPushButton(self.tr("Add…"), self)
        add.setObjectName("urdfAddPackageDir")
        add.clicked.connect(self._add_package_dir)
        self.remove_button = QPushButton(self.tr("Remove"), self)
        self.remove_button.setObjectName("urdfRemovePackageDir")
        self.remove_button.clicked.connect(self._remove_package_dir)
        buttons = QVBoxLayout()
        buttons.addWidget(add)
        buttons.addWidget(self.remove_button)
        buttons.addStretch(1)
        package_row = QHBoxLayout()
        package_row.addWidget(self.package_list, 1)
        package_row.addLayout(buttons)

        self.tip_combo = QComboBox(self)
        self.tip_combo.setObjectName("urdfTip")
        self.tip_combo.setToolTip(self.tr("The link the manipulator's chain ends at. Branches off the chain "
                                          "(fingers, sensors) are locked and merged into the link they hang on."))
        self.tip_combo.currentIndexChanged.connect(self._refresh)
        self.chain_label = QLabel("", self)
        self.chain_label.setObjectName("urdfChain")
        self.chain_label.setWordWrap(True)
        self.chain_label.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)

        self.summary = QLabel(self.tr("Choose a URDF file."), self)
        self.summary.setObjectName("urdfSummary")
        self.summary.setWordWrap(True)
        self.warnings_view = QPlainTextEdit(self)
        self.warnings_view.setObjectName("urdfWarnings")
        self.warnings_view.setReadOnly(True)
        self.warnings_view.setPlaceholderText(self.tr("No warnings."))
        self.warnings_view.setMinimumHeight(110)

        form = QFormLayout()
        form.addRow(self.tr("URDF file"), file_row)
        form.addRow(self.tr("Package folders"), package_row)
        form.addRow(self.tr("Chain ends at"), self.tip_combo)
        form.addRow("", self.chain_label)

        self.button_box = QDialogButtonBox(QDialogButtonBox.StandardButton.Cancel, self)
        self.import_button = self.button_box.addButton(self.tr("Import"), QDialogButtonBox.ButtonRole.AcceptRole)
        self.import_button.setObjectName("urdfImportButton")
        self.import_button.setDefault(True)
        self.button_box.accepted.connect(self.accept)
        self.button_box.rejected.connect(self.reject)

        lay = QVBoxLayout(self)
        lay.addLayout(form)
        lay.addWidget(self.summary)
        lay.addWidget(self.warnings_view, 1)
        lay.addWidget(self.button_box)

        for d in remembered_package_dirs() if package_dirs is None else package_dirs:
            self.package_list.addItem(os.fspath(d))
        self._typed = False  # the path field was typed in since the last Enter (or set_path)
        self.path_edit.textEdited.connect(self._on_typed)
        self.path_edit.editingFinished.connect(self._read_file)
        self.set_path(path)

    # ------------------------------------------------------------------ state
    def package_dirs(self) -> list:
        return [self.package_list.item(k).text() for k in range(self.package_list.count())]

    def tip(self) -> Optional[str]:
        return self.tip_combo.currentData()

    def set_path(self, path: str) -> None:
        """Show ``path`` and read it (its chain ends and a first import)."""
        self._typed = False
        self.path_edit.setText(os.fspath(path) if path else "")
        self._read_file()

    def set_tip(self, link: str) -> bool:
        k = self.tip_combo.findData(link)
        if k >= 0:
            self.tip_combo.setCurrentIndex(k)
        return k >= 0

    def add_package_dir(self, folder: str) -> None:
        folder = os.path.abspath(os.fspath(folder))
        if folder not in self.package_dirs():
            self.package_list.addItem(folder)
            self._read_file()

    # ------------------------------------------------------------------ slots
    def _on_typed(self, _text):
        self._typed = True

    def keyPressEvent(self, event):
        """Enter in the path field after typing a path reads it and shows its preview (the chain,
        the warnings) instead of importing at once; the next Enter imports."""
        enter = event.key() in (Qt.Key.Key_Return, Qt.Key.Key_Enter)
        if enter and self._typed and self.focusWidget() is self.path_edit:
            self._typed = False
            event.accept()
            return
        super().keyPressEvent(event)

    def _browse(self):
        start = os.path.dirname(self.path_edit.text()) or self._directory
        path, _ = QFileDialog.getOpenFileName(self, self.tr("URDF file"), start, URDF_FILTER)
        if path:
            self.set_path(path)

    def _add_package_dir(self):
        folder = QFileDialog.getExistingDirectory(self, self.tr("Package folder"), self._directory)
        if folder:
            self.add_package_dir(folder)

    def _remove_package_dir(self):
        for item in self.package_list.selectedItems():
            self.package_list.takeItem(self.package_list.row(item))
        self._read_file()

    def _read_file(self):
        """Read the chain ends of the file named in the path field, then import it."""
        path = self.path_edit.text().strip()
        keep = self.tip()
        self._ends = []
        self.result_import = None
        with QSignalBlocker(self.tip_combo):
            self.tip_combo.clear()
            if not path:
                self._show(None, self.tr("Choose a URDF file."), [])
                return
            ends, ok = self._attempt(self.tr("Cannot read the URDF"), path,
                                     lambda: urdf_chain_ends(path, self.package_dirs()))
            if not ok:
                return
            self._ends = ends
            for end in ends:
                self.tip_combo.addItem(self._describe(end), end.link)
            remembered = settings().value("urdf/tips") or {}
            wanted = [keep, remembered.get(os.path.abspath(path)) if isinstance(remembered, dict) else None,
                      preferred_chain_end(ends)]
            for link in wanted:
                if link and self.set_tip(link):
                    break
            self.tip_combo.setEnabled(len(ends) > 1)
        self._refresh()

    def _attempt(self, what: str, path: str, read):
        """``(read(), True)``, or ``(None, False)`` after showing why it failed: a located
        SceneError as it is, anything the reader did not foresee with its kind — never a crash."""
        try:
            return read(), True
        except SceneError as e:
            message = self.tr("%1: %2").replace("%1", what).replace("%2", scene_error_text(e))
        except Exception as e:
            message = self.tr("%1: %2: %3: %4").replace("%1", what).replace("%2", path).replace(
                "%3", type(e).__name__).replace("%4", str(e))
        self._show(None, message, [], error=True)
        return None, False

    def _refresh(self, *_):
        """Import with the current chain end and package folders; show what came of it."""
        path = self.path_edit.text().strip()
        tip = self.tip()
        end = next((e for e in self._ends if e.link == tip), None)
        self.chain_label.setText(" → ".join(end.joints) if end else "")
        self.result_import = None
        if not path or end is None:
            if path and not self._ends:
                self._show(None, self.tr("The URDF has no movable joint: there is no chain to import."), [], error=True)
            return
        report, ok = self._attempt(self.tr("Cannot import"), path,
                                   lambda: import_urdf_with_report(path, tip=tip, package_dirs=self.package_dirs()))
        if not ok:
            return
        scene, warnings = report
        self.result_import = UrdfImport(os.path.abspath(path), tip, self.package_dirs(), scene, list(warnings))
        meshes = mesh_shapes(scene)
        missing = sum(1 for w in warnings if "not found" in w.problem or "cannot find" in w.problem)
        n = len(scene.manipulator.links)
        text = self.tr("“%1”: %2, %3, %4; %5").replace("%1", scene.name).replace(
            "%2", self.tr("%n joint(s)", "", n)).replace(
            "%3", self.tr("%n base object(s)", "", len(scene.environment))).replace(
            "%4", self.tr("%n mesh shape(s)", "", len(meshes))).replace(
            "%5", self.tr("%n warning(s)", "", len(warnings)))
        if missing:
            text = self.tr("%1 — %n mesh file(s) not found: add the package folder", "", missing).replace("%1", text)
        self._show(self.result_import, text, warnings, error=False, attention=bool(missing))

    def _show(self, result, text: str, warnings, error: bool = False, attention: bool = False):
        colour = "#b00020" if error else ("#8a5a00" if attention else "#1f4d2b")
        self.summary.setStyleSheet(f"QLabel {{ color: {colour}; }}")
        self.summary.setText(text)
        self.warnings_view.setPlainText("\n".join(f"• {finding_text(w)}" for w in warnings))
        self.import_button.setEnabled(result is not None)

    def _describe(self, end) -> str:
        """A chain end in the list: its link and the number of movable joints up to it."""
        text = self.tr("%1 — %n joint(s)", "", len(end.joints)) if end.leaf else \
            self.tr("%1 — %n joint(s) (not a leaf)", "", len(end.joints))
        return text.replace("%1", end.link)

    def accept(self):
        if self.result_import is None:
            return
        s = settings()
        s.setValue("urdf/packageDirs", self.package_dirs())
        s.setValue("urdf/lastDir", os.path.dirname(self.result_import.path))
        tips = s.value("urdf/tips")
        tips = dict(tips) if isinstance(tips, dict) else {}
        tips[self.result_import.path] = self.result_import.tip
        s.setValue("urdf/tips", tips)
        super().accept()


def ask_urdf_import(parent: Optional[QWidget], path: str = "", directory: str = "") -> Optional[UrdfImport]:
    """Show the dialog (modal); the import, or None when cancelled."""
    if not directory:
        directory = str(settings().value("urdf/lastDir") or "")
    dialog = UrdfImportDialog(parent, path=path, directory=directory)
    try:
        return dialog.result_import if dialog.exec() == QDialog.DialogCode.Accepted else None
    finally:
        dialog.deleteLater()
