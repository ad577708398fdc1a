"""The Study panel (the main window's ``studyDock``): many variants of the open scene, run on this
machine or on a Dask cluster, their figures live in a table and plots, and the choice of drives
from a catalog, applied to the scene as one undoable edit.

- The spec: :class:`~.spec_editor.SpecEditor` (the varied paths — added from the fields'
  "Vary in Study…", :mod:`.vary_menu` — mode, samples, seed); Save… / Load… as a
  ``raums-study`` JSON file (the file of ``raums study --spec``).
- Where it runs (this machine with N workers, or a scheduler ``tcp://HOST:PORT``) and the drive
  catalog (by default the bundled example) are remembered in the settings (``study/…``).
- Run: the scene is snapshot and the study prepared on the GUI thread (a bad entry is named
  inline at once), the variants run as a job (:class:`~.worker.StudyWorker`), rows and plots
  fill as batches come back; Cancel stops it within a second and leaves the rows that came back.
"""
from __future__ import annotations

import json
import os

from PySide6.QtWidgets import (
    QComboBox, QDockWidget, QFormLayout, QFrame, QHBoxLayout, QLabel, QLineEdit, QProgressBar, QPushButton,
    QScrollArea, QSpinBox, QSplitter, QTableView, QTabWidget, QVBoxLayout, QWidget,
)
from PySide6.QtCore import Qt

from ...io import scene_to_dict
from ...io.atomic import atomic_write_text
from ...model.validation import SceneError
from ...studies.catalog import load_catalog
from ...studies.runners import default_workers
from ...studies.spec import SpecError, load_spec, parse_spec
from ...studies.study import prepare_document
from .. import RESOURCES
from ..dialogs.service import dialogs
from ..settings import as_int, settings
from .plots import StudyPlots
from .selection_view import SelectionView, drive_changes
from .spec_editor import SpecEditor
from .variants_model import VariantsModel
from .worker import StudyWorker

DEFAULT_CATALOG = str(RESOURCES / "catalogs" / "example_drives.json")
MAX_WORKERS = 256
SETUP_WIDTH = 440  # px: the spec and run settings, left of the results


class StudyPanel(QWidget):
    """The Study dock's widget (objectName ``studyPanel``); see the module docstring."""

    def __init__(self, document, parent=None):
        super().__init__(parent)
        self.setObjectName("studyPanel")
        self.document = document
        self.study = None  # the running or last study (studies.Study)
        self.result = None  # the last finished StudyResult
        self.worker = StudyWorker(self)
        self.worker.progress.connect(self._on_progress)
        self.worker.batch.connect(self._on_batch)
        self.worker.finished.connect(self._on_finished)
        self.worker.cancelled.connect(self._on_cancelled)
        self.worker.failed.connect(self._on_failed)
        self._round = 0
        self.editor = SpecEditor()
        self.model = VariantsModel(self)
        self.plots = StudyPlots(self.model)
        self.selection = SelectionView()
        self.selection.applyRequested.connect(self.apply_selection)
        self.selection.reselectRequested.connect(lambda: self.run(drive_masses=True))
        self.editor.edited.connect(lambda: self.editor.show_error(None))

        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        setup = QScrollArea()  # the dock shares the bottom area with the plots: it asks for little height
        setup.setWidgetResizable(True)
        setup.setFrameShape(QFrame.Shape.NoFrame)
        setup.setWidget(self._build_setup())
        split = QSplitter(Qt.Orientation.Horizontal)
        split.addWidget(setup)
        split.addWidget(self._build_results())
        split.setStretchFactor(1, 1)
        split.setSizes([SETUP_WIDTH, 2 * SETUP_WIDTH])
        layout.addWidget(split, 1)
        self._load_settings()
        self._set_running(False)

    # ================================================================ building
    def _build_setup(self) -> QWidget:
        box = QWidget()
        lay = QVBoxLayout(box)
        lay.setContentsMargins(0, 0, 0, 0)
        files = QHBoxLayout()
        self.load_button = QPushButton(self.tr("Load…"))
        self.load_button.setObjectName("studyLoad")
        self.load_button.setToolTip(self.tr("Load a study (raums-study JSON)"))
        self.load_button.clicked.connect(self.load_spec)
        self.save_button = QPushButton(self.tr("Save…"))
        self.save_button.setObjectName("studySave")
        self.save_button.setToolTip(self.tr("Save the study as raums-study JSON (for raums study --spec)"))
        self.save_button.clicked.connect(self.save_spec)
        files.addWidget(self.load_button)
        files.addWidget(self.save_button)
        files.addStretch(1)
        lay.addLayout(files)
        lay.addWidget(self.editor, 1)
        form = QFormLayout()
        self.where = QComboBox()
        self.where.setObjectName("studyWhere")
        self.where.addItem(self.tr("This machine"), "local")
        self.where.addItem(self.tr("Dask scheduler"), "scheduler")
        self.workers = QSpinBox()
        self.workers.setObjectName("studyWorkers")
        self.workers.setRange(1, MAX_WORKERS)
        self.workers.setToolTip(self.tr("Worker processes on this machine (1: in this process)"))
        self.scheduler = QLineEdit()
        self.scheduler.setObjectName("studyScheduler")
        self.scheduler.setPlaceholderText("tcp://HOST:PORT")
        self.catalog = QLineEdit()
        self.catalog.setObjectName("studyCatalog")
        self.catalog.setToolTip(self.tr("Drive catalog (raums-drives JSON); empty: no drive choice"))
        browse = QPushButton(self.tr("Browse…"))
        browse.setObjectName("studyCatalogBrowse")
        browse.clicked.connect(self._browse_catalog)
        catalog_row = QHBoxLayout()
        catalog_row.addWidget(self.catalog, 1)
        catalog_row.addWidget(browse)
        form.addRow(self.tr("Run on"), self.where)
        form.addRow(self.tr("Workers"), self.workers)
        form.addRow(self.tr("Scheduler"), self.scheduler)
        form.addRow(self.tr("Catalog"), catalog_row)
        lay.addLayout(form)
        run_row = QHBoxLayout()
        self.run_button = QPushButton(self.tr("Run Study"))
        self.run_button.setObjectName("studyRun")
        self.run_button.clicked.connect(lambda: self.run())
        self.cancel_button = QPushButton(self.tr("Cancel"))
        self.cancel_button.setObjectName("studyCancel")
        self.cancel_button.clicked.connect(self.cancel)
        self.progress = QProgressBar()
        self.progress.setObjectName("studyProgress")
        self.progress.setFormat("%v / %m")
        run_row.addWidget(self.run_button)
        run_row.addWidget(self.cancel_button)
        run_row.addWidget(self.progress, 1)
        lay.addLayout(run_row)
        self.status = QLabel()
        self.status.setObjectName("studyStatus")
        self.status.setWordWrap(True)
        self.status.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        lay.addWidget(self.status)
        return box

    def _build_results(self) -> QTabWidget:
        tabs = QTabWidget()
        tabs.setObjectName("studyTabs")
        self.table = QTableView()
        self.table.setObjectName("studyVariants")
        self.table.setModel(self.model)
        self.table.verticalHeader().setVisible(False)
        tabs.addTab(self.table, self.tr("Variants"))
        tabs.addTab(self.plots, self.tr("Plots"))
        tabs.addTab(self.selection, self.tr("Drive Choice"))
        return tabs

    # ================================================================ settings
    def _load_settings(self) -> None:
        """Where to run and the catalog as last chosen (``study/…``); from then on every change is kept."""
        s = settings()
        self.where.setCurrentIndex(max(0, self.where.findData(s.value("study/where", "local"))))
        self.workers.setValue(as_int(s.value("study/workers"), default_workers()))
        self.scheduler.setText(str(s.value("study/scheduler", "") or ""))
        self.catalog.setText(str(s.value("study/catalog", DEFAULT_CATALOG) or ""))
        self._on_where()
        self.where.currentIndexChanged.connect(self._on_where)
        self.where.currentIndexChanged.connect(lambda _i: self._save_settings())
        for w in (self.scheduler, self.catalog):
            w.editingFinished.connect(self._save_settings)
        self.workers.valueChanged.connect(lambda _v: self._save_settings())

    def _save_settings(self) -> None:
        s = settings()
        s.setValue("study/where", self.where.currentData())
        s.setValue("study/workers", self.workers.value())
        s.setValue("study/scheduler", self.scheduler.text().strip())
        s.setValue("study/catalog", self.catalog.text().strip())

    def _on_where(self, *_) -> None:
        local = self.where.currentData() == "local"
        self.workers.setEnabled(local)
        self.scheduler.setEnabled(not local)

    def _browse_catalog(self) -> None:
        path = dialogs.open_catalog(self, os.path.dirname(self.catalog.text()))
        if path:
            self.catalog.setText(path)
            self._save_settings()

    # ================================================================ the spec
    def add_path(self, path: str, value: float) -> None:
        """Vary ``path`` (now at ``value``) in the study; shows the dock."""
        self.editor.add_entry(path, value)
        dock = self.parentWidget()
        if isinstance(dock, QDockWidget):
            dock.show()
            dock.raise_()

    def save_spec(self) -> bool:
        """Save the spec as a raums-study JSON file (refused, inline, when it is not a valid spec)."""
        try:
            doc = self.editor.spec_document()
            parse_spec(doc)
        except SpecError as e:
            self.editor.show_error(str(e))
            return False
        path = dialogs.save_study_spec(self, "study.json")
        if not path:
            return False
        atomic_write_text(path, json.dumps(doc, indent=1) + "\n")
        self.status.setText(self.tr("Saved the study to %1").replace("%1", path))
        return True

    def load_spec(self) -> bool:
        path = dialogs.open_study_spec(self)
        if not path:
            return False
        try:
            spec = load_spec(path)
        except SpecError as e:
            self.editor.show_error(str(e))
            return False
        self.editor.set_document(spec.document)
        self.status.setText(self.tr("Loaded the study from %1").replace("%1", path))
        return True

    def address(self):
        """The scheduler's address, or None for this machine (SpecError when it is not an address)."""
        if self.where.currentData() != "scheduler":
            return None
        text = self.scheduler.text().strip()
        if "://" not in text:
            raise SpecError(None, self.tr("Scheduler"),
                            self.tr("expected an address such as tcp://HOST:PORT, got %1").replace("%1", repr(text)))
        return text

    def prepare(self):
        """The study of the spec on a snapshot of the scene, or None (the problem shown inline)."""
        try:
            spec = parse_spec(self.editor.spec_document())
            path = self.catalog.text().strip()
            catalog = load_catalog(path) if path else None
            self.address()
            study = prepare_document(scene_to_dict(self.document.snapshot()), self.document.path, spec, None, catalog)
        except (SpecError, SceneError) as e:
            self.editor.show_error(str(e).splitlines()[0])
            return None
        self.editor.show_error(None)
        return study

    # ================================================================ running
    def is_running(self) -> bool:
        return self.worker.is_running()

    def run(self, drive_masses: bool = False) -> bool:
        """Start the study (False when the spec or the scene is refused, or one runs)."""
        if self.is_running():
            return False
        study = self.prepare()
        if study is None:
            return False
        self.study, self.result, self._round = study, None, 0
        n = study.scene.manipulator.n
        self.model.start(study.spec.paths, n, study.spec.variants())
        self.plots.start(study.spec.paths, [link.drive.torque_limit for link in study.scene.manipulator.links])
        self.selection.show_selection(None)
        self.progress.setRange(0, study.spec.total)
        self.progress.setValue(0)
        address = self.address()
        where = address or self.tr("this machine")
        self.status.setText(self.tr("Running %n variants on %1…", "", study.spec.total).replace("%1", where))
        self.worker.start_study(study, address, self.workers.value(), drive_masses)
        self._set_running(True)
        return True

    def cancel(self) -> bool:
        return self.worker.cancel()

    def _set_running(self, running: bool) -> None:
        self.run_button.setEnabled(not running)
        self.cancel_button.setEnabled(running)
        self.load_button.setEnabled(not running)
        self.selection.set_enabled(not running)

    def _on_progress(self, done: int, total: int) -> None:
        self.progress.setRange(0, total)
        self.progress.setValue(done)

    def _on_batch(self, round_: int, start: int, results) -> None:
        if round_ != self._round:  # the drive-mass re-selection runs the variants again
            self._round = round_
            self.model.start(self.study.spec.paths, self.study.scene.manipulator.n, self.study.spec.variants())
            self.status.setText(self.tr("Re-selecting with the drives' masses: round %1…").replace("%1", str(round_ + 1)))
        self.model.add(start, results)

    def _on_finished(self, result) -> None:
        self.result = result
        self._set_running(False)
        self.plots.redraw()
        total = len(result.results)
        text = self.tr("Done: %n variants (%1 ok, %2 failed) in %3 s", "", total).replace(
            "%1", str(result.ok_count)).replace("%2", str(total - result.ok_count)).replace("%3", f"{result.wall_time_s:.3g}")
        note = ""
        if result.rounds:
            note = (self.tr("The choice settled after %n rounds.", "", len(result.rounds)) if result.converged
                    else self.tr("The choice did not settle in %n rounds.", "", len(result.rounds)))
        elif result.selection is None:
            note = self.tr("No drive catalog: no drive choice.")
        self.selection.show_selection(result.selection, note)
        self.progress.setValue(self.progress.maximum())
        self.status.setText(text)

    def _on_cancelled(self, _partial) -> None:
        self._set_running(False)
        self.plots.redraw()
        self.status.setText(self.tr("Cancelled: %1 of %2 variants came back (shown); no drive choice.")
                            .replace("%1", str(self.model.rowCount())).replace("%2", str(len(self.model.variants))))

    def _on_failed(self, message: str) -> None:
        self._set_running(False)
        self.plots.redraw()
        self.status.setText(self.tr("The study failed: %1").replace("%1", message.split("\n\nTraceback")[0].strip()))

    # ================================================================ apply
    def apply_selection(self) -> bool:
        """Write the chosen drives into the scene as one undoable edit; False when refused."""
        result = self.result
        if result is None or not result.selection:
            return False
        scene = self.document.scene
        if scene.manipulator.n != result.n:
            self.status.setText(self.tr("Not applied: the arm has %1 joints now, the study had %2; run it again.")
                                .replace("%1", str(scene.manipulator.n)).replace("%2", str(result.n)))
            return False
        changes = drive_changes(scene, result.selection, result.study.catalog)
        refused = self.document.apply_edit(changes, self.tr("Apply the study's drive choice"))
        if refused:
            self.status.setText(self.tr("Not applied: %1").replace("%1", "; ".join(str(f) for f in refused)))
            return False
        self.status.setText(self.tr("Applied the drive choice (%n changes; Undo takes it back).", "", len(changes)))
        return True


__all__ = ["StudyPanel", "DEFAULT_CATALOG"]
