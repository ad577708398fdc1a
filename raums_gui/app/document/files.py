"""The file operations of the main window: new scene, open, save, save as, recent files, the
offer of a recovery file, URDF import and export, results export.

:class:`FileController` talks to the user only through :data:`raums_gui.app.dialogs.dialogs`
and every operation takes an optional path, so that tests and scripts never need a dialog:
``window.files.open_file(path)``, ``window.files.save_file(path)``. Status lines go out through
:attr:`FileController.message`. Recent files and the last folder live in the application's
settings (``files/recent``, ``files/lastDir``).
"""
from __future__ import annotations

import copy
import os
from typing import Optional

from PySide6.QtCore import QObject, Qt, QTimer, Signal
from PySide6.QtWidgets import QApplication

from ...io.meshes import rebased_mesh_files
from ...io.scene_json import load_scene, save_scene
from ...model.validation import SceneError
from .. import SCENES
from ..dialogs import dialogs
from ..dialogs.service import start_folder
from ..i18n import finding_text, scene_error_text
from ..settings import as_list, settings
from ..threads.table_export import TableExport, is_table_file
from ...model.edits import AttrChange, file_scene_name, new_scene

MAX_RECENT = 10
DEFAULT_SCENE = SCENES / "puma560.json"  # the scene a window starts on (an unsaved copy of it)
DROPPED_ENDINGS = (".json", ".urdf")  # the files a window opens when they are dropped on it


def dropped_file(mime) -> Optional[str]:
    """The first local scene (.json) or URDF (.urdf) file of a drop's data, or None."""
    if mime is None or not mime.hasUrls():
        return None
    for url in mime.urls():
        if url.isLocalFile() and url.toLocalFile().lower().endswith(DROPPED_ENDINGS):
            return url.toLocalFile()
    return None


def _prepare_imported(scene) -> tuple:
    """An imported arm made ready to run: the pairs touching at q = 0 allowed and, when it has
    neither, a starter motion and simulation within its limits. Returns (the allowed pairs'
    warnings, whether the starter problems were added)."""
    from ...problems.contacts import allow_pairs_touching_at_zero
    from ...problems.starter import starter_problems

    try:
        allowed = allow_pairs_touching_at_zero(scene)
    except SceneError:  # geometry the checker refuses: the scene check will name it
        allowed = []
    scene.scene_warnings = list(getattr(scene, "scene_warnings", [])) + allowed
    started = scene.motion is None and scene.simulation is None
    if started:
        scene.motion, scene.simulation = starter_problems(scene.manipulator, scene)
    return allowed, started


EXPORT_TICK_MS = 200  # how often a table export's progress is shown


class FileController(QObject):
    """The file operations on ``document`` (see the module docstring). ``window`` is the
    dialogs' parent, ``autosave`` the document's :class:`~raums_gui.app.document.autosave.Autosave`,
    ``panel`` the dynamics panel whose results :meth:`export_results` writes."""

    message = Signal(str, int)  # a status line, how long it shows (ms)

    def __init__(self, window, document, autosave, panel):
        super().__init__(window)
        self.window = window
        self.document = document
        self.autosave = autosave
        self.panel = panel
        self.table_export = TableExport(self)  # a table written off the GUI thread
        self.table_export.finished.connect(self._on_exported)
        self.table_export.failed.connect(self._on_export_failed)
        self._export_timer = QTimer(self)
        self._export_timer.setInterval(EXPORT_TICK_MS)
        self._export_timer.timeout.connect(self._show_export_progress)

    # ------------------------------------------------------------------ folders, recent files
    def last_dir(self) -> str:
        """The folder a file dialog starts in: the scene's, else the last one used, else home."""
        return start_folder(self.window)

    def recent_files(self) -> list:
        return as_list(settings().value("files/recent"))

    def _add_recent(self, path: str) -> None:
        path = os.path.abspath(path)
        s = settings()
        files = [p for p in as_list(s.value("files/recent")) if os.path.abspath(p) != path]
        s.setValue("files/recent", ([path] + files)[:MAX_RECENT])
        s.setValue("files/lastDir", os.path.dirname(path))

    def fill_recent_menu(self, menu) -> None:
        """``menu`` (File → Open Recent) made again from the recent files."""
        menu.clear()
        files = self.recent_files()
        for k, p in enumerate(files):
            a = menu.addAction(f"&{k + 1}  {os.path.basename(p)}" if k < 9 else os.path.basename(p))
            a.setToolTip(p)
            a.setStatusTip(p)
            a.setEnabled(os.path.exists(p))
            a.triggered.connect(lambda _c=False, p=p: self.open_file(p))
        if not files:
            menu.addAction(self.tr("(no recent files)")).setEnabled(False)
        menu.addSeparator()
        clear = menu.addAction(self.tr("Clear Recent Files"))
        clear.setEnabled(bool(files))
        clear.triggered.connect(lambda: settings().setValue("files/recent", []))

    # ------------------------------------------------------------------ replacing the scene
    def maybe_save(self) -> bool:
        """Before unsaved work is replaced: ask Save / Discard / Cancel. True: go on."""
        if not self.document.dirty:
            return True
        answer = dialogs.ask_save_changes(self.window, self.document.display_name)
        if answer == "save":
            return self.save_file()
        return answer == "discard"

    def _replace(self, scene, path: Optional[str]) -> None:
        """The document on ``scene`` (its file ``path``), the manipulator selected."""
        self.autosave.discard()
        self.document.reset(scene, path)
        self.document.select(scene.manipulator)

    def new_file(self) -> bool:
        if not self.maybe_save():
            return False
        self._replace(new_scene(), None)
        self.message.emit(self.tr("New scene"), 4000)
        return True

    def open_file(self, path: Optional[str] = None, *, ask: bool = True) -> bool:
        """Open ``path`` (asking for one when None). Errors are shown in a dialog; False then."""
        if path is None:
            path = dialogs.open_scene(self.window, self.last_dir())
            if not path:
                return False
        path = os.path.abspath(os.fspath(path))
        try:
            scene = load_scene(path)
        except SceneError as e:
            dialogs.error(self.window, self.tr("Cannot open the scene"), scene_error_text(e))
            return False
        except Exception as e:  # anything else the loader did not foresee: say so, do not crash
            dialogs.error(self.window, self.tr("Cannot open the scene"), f"{path}: {type(e).__name__}: {e}")
            return False
        if ask and not self.maybe_save():
            return False
        self._replace(scene, path)
        self._add_recent(path)
        self.message.emit(self.tr("Opened %1").replace("%1", path), 6000)
        self.check_recovery()
        return True

    def open_template(self, path) -> bool:
        """Open a bundled scene as an unsaved copy (saving asks for a new name)."""
        try:
            scene = load_scene(path)
        except SceneError as e:
            self.message.emit(self.tr("Cannot open the example scene: %1").replace("%1", scene_error_text(e)), 10000)
            return False
        self.document.reset(scene, None)
        self.document.select(scene.manipulator)
        return True

    def open_any(self, path, *, ask: bool = True) -> bool:
        """A scene file, or a URDF (through the import dialog, the file filled in)."""
        if os.fspath(path).lower().endswith(".urdf"):
            return self.import_urdf(path)
        return self.open_file(path, ask=ask)

    def open_initial(self, scene_path=None) -> None:
        """What a new window shows: ``scene_path``; without one, the bundled example (an unsaved
        copy of :data:`DEFAULT_SCENE`) and the offer of an earlier session's recovery file. A
        scene that cannot be read is reported in a dialog and the window stays on a new scene."""
        if scene_path:
            opened = self.open_any(os.fspath(scene_path), ask=False)
        else:
            opened = DEFAULT_SCENE.exists() and self.open_template(DEFAULT_SCENE)
        if not opened:
            self.document.select(self.document.scene.manipulator)
        if not scene_path:
            self.check_recovery()

    # ------------------------------------------------------------------ saving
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
        name = file_scene_name(doc.scene, path)  # a new scene is named after its first file
        if rebase or name:
            memo: dict = {}
            scene = copy.deepcopy(doc.scene, memo)
            for shape, file in rebase:
                memo[id(shape)].file = file
            scene.name = name or scene.name
        if not self._written(self.tr("Cannot save the scene"), path, lambda: save_scene(scene, path)):
            return False
        for shape, file in rebase:
            shape.file = file
        if name:
            doc.apply_edit([AttrChange(doc.scene, "name", name)], self.tr("Name the scene after its file"))
        doc.mark_saved(path)
        self.autosave.discard()
        self._add_recent(path)
        self.message.emit(self.tr("Saved %1").replace("%1", path), 6000)
        return True

    def save_file_as(self, path: Optional[str] = None) -> bool:
        if path is None:
            doc = self.document
            stem = "".join(ch if ch.isalnum() or ch in "-_." else "_" for ch in (doc.scene.name or "scene")).strip("_")
            suggested = doc.path or os.path.join(self.last_dir(), (stem.lower() or "scene") + ".json")
            path = dialogs.save_scene(self.window, suggested)
            if not path:
                return False
        path = os.fspath(path)
        if not os.path.splitext(path)[1]:
            path += ".json"
        return self.save_file(path)

    def _written(self, title: str, path: str, write):
        """``write()``'s result (True for None), or None after its error was shown in a dialog
        titled ``title`` (a scene it cannot write, or the file system's refusal at ``path``)."""
        try:
            result = write()
        except SceneError as e:
            dialogs.error(self.window, title, scene_error_text(e))
            return None
        except OSError as e:
            dialogs.error(self.window, title, f"{path}: {e.strerror or e}")
            return None
        return True if result is None else result

    # ------------------------------------------------------------------ URDF
    def import_urdf(self, path: Optional[str] = None) -> bool:
        """File → Import URDF: the import dialog (``path`` filled in, if given); the chain it
        imports replaces the scene (after Save / Discard / Cancel for unsaved changes) as a new,
        unsaved scene whose meshes are drawn as they are read. False when nothing was imported."""
        request = dialogs.import_urdf(self.window, os.fspath(path) if path else "")
        if request is None or request.scene is None:
            return False
        if not self.maybe_save():
            return False
        scene = request.scene
        QApplication.setOverrideCursor(Qt.CursorShape.WaitCursor)
        try:
            allowed, started = _prepare_imported(scene)
        finally:
            QApplication.restoreOverrideCursor()
        self._replace(scene, None)
        notes = []
        if request.warnings:
            notes.append(self.tr("%n warning(s) (File → Import URDF lists them)", "", len(request.warnings)))
        if allowed:
            notes.append(self.tr("%n pair(s) touching at q = 0 allowed", "", len(allowed)))
        if started:
            notes.append(self.tr("a starter motion and simulation added (Dynamics panel)"))
        text = self.tr("Imported %1: %n joint(s) up to %2", "", len(scene.manipulator.links)).replace(
            "%1", os.path.basename(request.path)).replace("%2", request.tip or scene.manipulator.links[-1].name)
        self.message.emit("; ".join([text] + notes), 15000)
        return True

    def export_urdf(self, path: Optional[str] = None) -> bool:
        """Write the manipulator as URDF (meshes referenced relative to it); the export's
        warnings (what URDF cannot hold) are shown. False when nothing was written."""
        from ...io.urdf import export_urdf

        doc = self.document
        if path is None:
            stem = os.path.splitext(os.path.basename(doc.path))[0] if doc.path else (doc.scene.name or "robot")
            path = dialogs.save_urdf(self.window, os.path.join(self.last_dir(), stem + ".urdf"))
            if not path:
                return False
        path = os.path.abspath(os.fspath(path))
        warnings = self._written(self.tr("Cannot export URDF"), path, lambda: export_urdf(doc.scene, path) or [])
        if warnings is None:
            return False
        if warnings:
            dialogs.info(self.window, self.tr("URDF written, with warnings"),
                         self.tr("Wrote %1.").replace("%1", path) + "\n\n"
                         + "\n".join(f"• {finding_text(w)}" for w in warnings))
        self.message.emit(self.tr("Exported the manipulator to %1").replace("%1", path), 8000)
        return True

    # ------------------------------------------------------------------ results
    def export_results(self, path: Optional[str] = None) -> bool:
        """Export the results to ``path`` (.csv, .tsv, .xlsx: the table; .png, .svg: the plot),
        asked for when None. A table is written off the GUI thread (``table_export``: its progress
        in the status bar, a failure in a dialog): True when it started. False when nothing was
        written (the error shown in a dialog)."""
        if path is None:
            stem = os.path.splitext(os.path.basename(self.document.path or "results"))[0]
            path = dialogs.export_results(self.window, dialogs.start_path(self.window, stem + "_results.csv"))
            if not path:
                return False
        path = os.fspath(path)
        table = getattr(self.panel, "last_table", None)
        if table is not None and is_table_file(path):
            return self._export_table(table, path)
        try:
            self.panel.export_results(path)
        except (ValueError, OSError) as e:
            dialogs.error(self.window, self.tr("Cannot export the results"), f"{path}: {e}")
            return False
        dialogs.remember_export(self.window, path)
        self.message.emit(self.tr("Exported %1").replace("%1", path), 6000)
        return True

    def _export_table(self, table, path: str) -> bool:
        """The last run's table written to ``path`` off the GUI thread (its progress in the status
        bar, a dialog if it fails); True when the export started."""
        if self.table_export.is_busy():
            self.message.emit(self.tr("A table is being exported already: wait for it to end"), 6000)
            return False
        self.table_export.start_export(table, path)
        self._show_export_progress()
        self._export_timer.start()
        return True

    def _show_export_progress(self) -> None:
        token = self.table_export.token
        percent = int(round(100 * token.fraction)) if token is not None else 0
        self.message.emit(self.tr("Exporting the results to %1… %2 %").replace("%1", self.table_export.path or "")
                          .replace("%2", str(percent)), 0)

    def _on_exported(self, path: str) -> None:
        self._export_timer.stop()
        dialogs.remember_export(self.window, path)
        self.message.emit(self.tr("Exported %1").replace("%1", path), 6000)

    def _on_export_failed(self, message: str) -> None:
        self._export_timer.stop()
        path = self.table_export.path or ""
        self.message.emit(self.tr("The export failed: %1").replace("%1", path), 10000)
        dialogs.error(self.window, self.tr("Cannot export the results"), f"{path}: {message}")

    # ------------------------------------------------------------------ recovery
    def check_recovery(self) -> bool:
        """Offer the recovery file of the current scene, if an earlier session left one that is
        newer than the file. True when the recovered scene was taken."""
        info = self.autosave.find(self.document.path)
        if info is None:
            return False
        if not dialogs.ask_recover(self.window, info):
            self.autosave.remove(info)
            self.message.emit(self.tr("Discarded the recovered changes"), 5000)
            return False
        try:
            scene = self.autosave.load(info)
        except SceneError as e:
            dialogs.error(self.window, self.tr("Cannot recover the changes"), scene_error_text(e))
            return False
        path = self.document.path
        self.document.reset(scene, path)
        self.document.mark_unsaved()
        self.document.select(scene.manipulator)
        self.autosave.remove(info)
        self.autosave.write_now()
        self.message.emit(self.tr("Recovered the unsaved changes — save them to keep them"), 10000)
        return True


__all__ = ["FileController", "DEFAULT_SCENE", "MAX_RECENT", "dropped_file"]
