"""Every dialog the main window, the component tree and the property editor open.

They all go through the module-level :data:`dialogs` object, so that tests (and scripts) can
replace them: ``monkeypatch.setattr(dialogs, "ask_save_changes", lambda *a: "discard")``.
"""
from __future__ import annotations

import os
from typing import Optional

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QUrl
from PySide6.QtGui import QDesktopServices
from PySide6.QtWidgets import QDialog, QFileDialog, QMessageBox

from ..settings import settings

# file-dialog filters, marked for translation and translated where they are used (:func:`_text`)
SCENE_FILTER = QT_TRANSLATE_NOOP("Dialogs", "RAUMS scenes (*.json);;All files (*)")
URDF_SAVE_FILTER = QT_TRANSLATE_NOOP("Dialogs", "URDF robot descriptions (*.urdf);;All files (*)")
MESH_FILTER = QT_TRANSLATE_NOOP("Dialogs", "Meshes (*.stl *.obj *.ply *.dae *.glb *.gltf *.off);;All files (*)")
_JSON_FILTER = QT_TRANSLATE_NOOP("Dialogs", "JSON files (*.json);;All files (*)")  # studies (raums-study), drive catalogs (raums-drives)
RESULT_FILTERS = {  # filter -> the ending it adds
    QT_TRANSLATE_NOOP("Dialogs", "CSV table (*.csv)"): ".csv",
    QT_TRANSLATE_NOOP("Dialogs", "Excel workbook (*.xlsx)"): ".xlsx",
    QT_TRANSLATE_NOOP("Dialogs", "PNG image of the plot (*.png)"): ".png",
    QT_TRANSLATE_NOOP("Dialogs", "SVG image of the plot (*.svg)"): ".svg",
}
PLOT_FILTERS = (QT_TRANSLATE_NOOP("Dialogs", "PNG image (*.png)"), QT_TRANSLATE_NOOP("Dialogs", "SVG drawing (*.svg)"))


def _text(text: str) -> str:
    """A text of the dialogs in the installed language."""
    return QCoreApplication.translate("Dialogs", text)


def start_folder(parent) -> str:
    """The folder a file dialog opened over ``parent`` starts in: the folder of the scene of the
    window ``parent`` belongs to (the first widget up its parent chain with a ``document``), else
    the folder last used, else the home folder."""
    widget = parent
    while widget is not None:
        path = getattr(getattr(widget, "document", None), "path", None)
        if path:
            return os.path.dirname(os.path.abspath(path))
        widget = widget.parentWidget() if hasattr(widget, "parentWidget") else None
    last = settings().value("files/lastDir")
    return str(last) if last and os.path.isdir(str(last)) else os.path.expanduser("~")


class Dialogs:
    """The real dialogs (Qt file dialogs and message boxes)."""

    def __init__(self):
        self._export_folders: dict = {}  # scene folder -> the folder of the last export of that scene

    def start_path(self, parent, name: str) -> str:
        """``name`` in the folder an export dialog over ``parent`` starts in: the scene's folder
        (:func:`start_folder`), or where the scene's last export of this session went."""
        base = start_folder(parent)
        return os.path.join(self._export_folders.get(base, base), name)

    def remember_export(self, parent, path) -> None:
        """After an export to ``path`` over ``parent``: the scene's next export dialog starts in its folder."""
        self._export_folders[start_folder(parent)] = os.path.dirname(os.path.abspath(os.fspath(path)))

    def open_scene(self, parent, directory: str = "") -> Optional[str]:
        path, _ = QFileDialog.getOpenFileName(parent, QCoreApplication.translate("Dialogs", "Open scene"), directory,
                                              _text(SCENE_FILTER))
        return path or None

    def save_scene(self, parent, suggested: str = "") -> Optional[str]:
        path, _ = QFileDialog.getSaveFileName(parent, QCoreApplication.translate("Dialogs", "Save scene as"), suggested,
                                              _text(SCENE_FILTER))
        return path or None

    def open_mesh(self, parent, directory: str = "") -> Optional[str]:
        path, _ = QFileDialog.getOpenFileName(parent, QCoreApplication.translate("Dialogs", "Mesh file"), directory,
                                              _text(MESH_FILTER))
        return path or None

    def open_table(self, parent, directory: str = "") -> Optional[str]:
        """A CSV (or tab-separated) file of a motion's rows."""
        title = QCoreApplication.translate("Dialogs", "Import the motion's rows")
        filters = QCoreApplication.translate("Dialogs", "Tables (*.csv *.tsv *.txt);;All files (*)")
        path, _ = QFileDialog.getOpenFileName(parent, title, directory, filters)
        return path or None

    def export_results(self, parent, suggested: str = "") -> Optional[str]:
        endings = {_text(f): ext for f, ext in RESULT_FILTERS.items()}
        path, chosen = QFileDialog.getSaveFileName(parent, QCoreApplication.translate("Dialogs", "Export results"),
                                                   suggested, ";;".join(endings))
        if not path:
            return None
        ext = endings.get(chosen)
        if ext and not path.lower().endswith(tuple(RESULT_FILTERS.values())):
            path += ext
        return path

    def export_plot(self, parent, suggested: str = "") -> Optional[str]:
        """A .png or .svg file for a plot of an analysis view (the chosen filter's ending is added
        to a name without either)."""
        png, svg = (_text(f) for f in PLOT_FILTERS)
        start = svg if suggested.lower().endswith(".svg") else png
        path, chosen = QFileDialog.getSaveFileName(parent, QCoreApplication.translate("Dialogs", "Export plot"),
                                                   suggested, f"{png};;{svg}", start)
        if path and not path.lower().endswith((".png", ".svg")):
            path += ".svg" if chosen == svg else ".png"
        return path or None

    def choose_report_folder(self, parent, suggested: str = "") -> Optional[str]:
        """A folder for the engineering report (report.html and its CSV tables): a save-style
        dialog in the folder of ``suggested`` with its name proposed, so a folder that does not
        exist yet can be chosen (the caller creates it)."""
        dialog = QFileDialog(parent, QCoreApplication.translate("Dialogs", "Write the report into the folder"),
                             os.path.dirname(suggested))
        dialog.setObjectName("reportFolderDialog")
        dialog.setAcceptMode(QFileDialog.AcceptMode.AcceptSave)
        dialog.setFileMode(QFileDialog.FileMode.AnyFile)
        dialog.setOption(QFileDialog.Option.DontConfirmOverwrite)  # an existing folder is written into
        dialog.setLabelText(QFileDialog.DialogLabel.FileName, QCoreApplication.translate("Dialogs", "Report folder:"))
        dialog.setLabelText(QFileDialog.DialogLabel.Accept, QCoreApplication.translate("Dialogs", "Write Report"))
        dialog.selectFile(os.path.basename(suggested))
        chosen = dialog.selectedFiles() if dialog.exec() == QDialog.DialogCode.Accepted else []
        dialog.deleteLater()
        return chosen[0] if chosen else None

    def open_document(self, parent, path: str) -> None:
        """Show the file ``path`` in the desktop's application for it (a report in the browser)."""
        QDesktopServices.openUrl(QUrl.fromLocalFile(os.fspath(path)))

    def ask_save_changes(self, parent, name: str) -> str:
        """"save", "discard" or "cancel"."""
        box = QMessageBox(parent)
        box.setIcon(QMessageBox.Icon.Warning)
        box.setWindowTitle(QCoreApplication.translate("Dialogs", "Unsaved changes"))
        box.setText(QCoreApplication.translate("Dialogs", "Save the changes to %1?").replace("%1", name))
        box.setInformativeText(QCoreApplication.translate("Dialogs", "Your changes will be lost if you don't save them."))
        box.setStandardButtons(QMessageBox.StandardButton.Save | QMessageBox.StandardButton.Discard
                               | QMessageBox.StandardButton.Cancel)
        box.setDefaultButton(QMessageBox.StandardButton.Save)
        answer = box.exec()
        return {QMessageBox.StandardButton.Save: "save",
                QMessageBox.StandardButton.Discard: "discard"}.get(QMessageBox.StandardButton(answer), "cancel")

    def ask_recover(self, parent, info) -> bool:
        box = QMessageBox(parent)
        box.setIcon(QMessageBox.Icon.Question)
        box.setWindowTitle(QCoreApplication.translate("Dialogs", "Recover unsaved changes?"))
        box.setText(QCoreApplication.translate("Dialogs", "Recover unsaved changes?"))
        box.setInformativeText(info.describe() + "\n"
                               + QCoreApplication.translate("Dialogs", "Recover them, or discard them for good?"))
        recover = box.addButton(QCoreApplication.translate("Dialogs", "Recover"), QMessageBox.ButtonRole.AcceptRole)
        box.addButton(QCoreApplication.translate("Dialogs", "Discard"), QMessageBox.ButtonRole.DestructiveRole)
        box.setDefaultButton(recover)
        box.exec()
        return box.clickedButton() is recover

    def error(self, parent, title: str, text: str) -> None:
        QMessageBox.critical(parent, title, text)

    def info(self, parent, title: str, text: str) -> None:
        QMessageBox.information(parent, title, text)

    def import_urdf(self, parent, path: str = ""):
        """File → Import URDF: the URDF import dialog (file, package folders, chain end); an
        :class:`~raums_gui.app.dialogs.urdf_import.UrdfImport` with the imported scene, or None."""
        from .urdf_import import ask_urdf_import

        return ask_urdf_import(parent, path)

    def cartesian_goal(self, parent, document) -> bool:
        """The motion's goal from a Cartesian target of the tool (the dialog of
        :mod:`~raums_gui.app.dialogs.cartesian_goal`); True when the goal was set."""
        from .cartesian_goal import CartesianGoalDialog

        dialog = CartesianGoalDialog(document, parent)
        try:
            return dialog.exec() == QDialog.DialogCode.Accepted
        finally:
            dialog.deleteLater()

    def open_study_spec(self, parent, directory: str = "") -> Optional[str]:
        path, _ = QFileDialog.getOpenFileName(parent, QCoreApplication.translate("Dialogs", "Load study"), directory,
                                              _text(_JSON_FILTER))
        return path or None

    def save_study_spec(self, parent, suggested: str = "") -> Optional[str]:
        path, _ = QFileDialog.getSaveFileName(parent, QCoreApplication.translate("Dialogs", "Save study as"), suggested,
                                              _text(_JSON_FILTER))
        if path and not os.path.splitext(path)[1]:
            path += ".json"
        return path or None

    def open_catalog(self, parent, directory: str = "") -> Optional[str]:
        path, _ = QFileDialog.getOpenFileName(parent, QCoreApplication.translate("Dialogs", "Drive catalog"), directory,
                                              _text(_JSON_FILTER))
        return path or None

    def save_urdf(self, parent, suggested: str = "") -> Optional[str]:
        path, _ = QFileDialog.getSaveFileName(parent, QCoreApplication.translate("Dialogs", "Export the manipulator as URDF"),
                                              suggested, _text(URDF_SAVE_FILTER))
        if path and not os.path.splitext(path)[1]:
            path += ".urdf"
        return path or None


dialogs = Dialogs()
