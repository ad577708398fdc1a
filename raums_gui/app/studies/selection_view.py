"""The drive choice of a study (one row per joint: motor, gear, ratio, mass, the fraction of each
catalog limit the worst variant uses, or why nothing fits), with **Apply** (the chosen drives
written into the scene as one undoable edit) and **Re-select with Drive Masses**.

:func:`drive_changes` is the edit: :func:`raums_gui.studies.apply_selection` computes the new
drives, and every drive attribute that differs becomes one change of the live scene.
"""
from __future__ import annotations

import csv
from dataclasses import fields

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Signal
from PySide6.QtWidgets import QHBoxLayout, QLabel, QPushButton, QVBoxLayout, QWidget

from ...model.edits import AttrChange
from ...studies.apply import apply_selection
from ...studies.output import SELECTION_COLUMNS, selection_csv
from ..analysis.base import cell, make_table
from ..widgets.units import unit_text


def drive_changes(scene, selection, catalog) -> list:
    """The changes that write the chosen drives of ``selection`` (from ``catalog``) into
    ``scene``'s drives (the live scene: the changes are applied to it, and undone)."""
    new = apply_selection(scene, selection, catalog)
    changes = []
    for link, new_link in zip(scene.manipulator.links, new.manipulator.links):
        for f in fields(link.drive):
            value = getattr(new_link.drive, f.name)
            if value != getattr(link.drive, f.name):
                changes.append(AttrChange(link.drive, f.name, value))
    return changes


class SelectionView(QWidget):
    """The selection table and its buttons; ``applyRequested`` / ``reselectRequested`` ask the dock."""

    applyRequested = Signal()
    reselectRequested = Signal()

    def __init__(self, parent=None):
        super().__init__(parent)
        self.selection = None
        self.table = make_table("studySelection", [
            QCoreApplication.translate("SelectionView", HEADERS[c]).replace("%1", unit_text("kg")) for c in SELECTION_COLUMNS])
        self.apply_button = QPushButton(self.tr("Apply"))
        self.apply_button.setObjectName("studyApply")
        self.apply_button.setToolTip(self.tr("Write the chosen motors and gears into the scene's drives "
                                             "(gear ratio, rotor inertia, torque and speed limits) as one undoable edit"))
        self.apply_button.clicked.connect(self.applyRequested)
        self.reselect_button = QPushButton(self.tr("Re-select with Drive Masses"))
        self.reselect_button.setObjectName("studyReselect")
        self.reselect_button.setToolTip(self.tr("Put each chosen drive's mass on the link that carries it, run the "
                                                "study again and choose again, until the choice holds"))
        self.reselect_button.clicked.connect(self.reselectRequested)
        self.note = QLabel()
        self.note.setObjectName("studySelectionNote")
        self.note.setWordWrap(True)
        buttons = QHBoxLayout()
        buttons.addWidget(self.apply_button)
        buttons.addWidget(self.reselect_button)
        buttons.addStretch(1)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.table, 1)
        layout.addWidget(self.note)
        layout.addLayout(buttons)
        self.show_selection(None)

    def show_selection(self, selection, note: str = "") -> None:
        """The rows of ``selection`` (catalog.JointChoice per joint; None: no catalog, or no study yet)."""
        self.selection = selection
        choices = selection or []
        self.table.setRowCount(len(choices))
        for r, choice in enumerate(choices):
            cells = _cells(choice)
            for c, text in enumerate(cells):
                self.table.setItem(r, c, cell(text, align_left=c in (1, 2, len(cells) - 1)))
        self.note.setText(note)
        self.set_enabled(True)

    def set_enabled(self, idle: bool) -> None:
        chosen = bool(self.selection) and any(c.chosen for c in self.selection)
        self.apply_button.setEnabled(idle and chosen)
        self.reselect_button.setEnabled(idle and chosen)


# the headers of the columns of selection.csv (which keeps its names)
HEADERS = {"joint": QT_TRANSLATE_NOOP("SelectionView", "Joint"), "motor": QT_TRANSLATE_NOOP("SelectionView", "Motor"),
           "gear": QT_TRANSLATE_NOOP("SelectionView", "Gear"), "ratio": "G",
           "mass": QT_TRANSLATE_NOOP("SelectionView", "Mass [%1]"),
           "motor_peak_used": QT_TRANSLATE_NOOP("SelectionView", "Motor: peak"),
           "motor_rms_used": QT_TRANSLATE_NOOP("SelectionView", "Motor: RMS"),
           "motor_speed_used": QT_TRANSLATE_NOOP("SelectionView", "Motor: speed"),
           "gear_peak_used": QT_TRANSLATE_NOOP("SelectionView", "Gear: peak"),
           "gear_rms_used": QT_TRANSLATE_NOOP("SelectionView", "Gear: RMS"),
           "gear_speed_used": QT_TRANSLATE_NOOP("SelectionView", "Gear: speed"),
           "reason": QT_TRANSLATE_NOOP("SelectionView", "Reason")}


def _cells(choice) -> list[str]:
    """The cells of one joint's row, as selection.csv writes them."""
    return next(csv.reader([selection_csv([choice]).splitlines()[1]]))


__all__ = ["SelectionView", "drive_changes"]
