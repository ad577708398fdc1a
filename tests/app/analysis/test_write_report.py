"""Analysis → Write Report…: the folder proposed (``<scene>_report`` next to the scene, which
need not exist) can be chosen and is created; the report is written as a job with its stage
shown, and report.html is opened when done (through the dialog service's ``open_document``).

Runs offscreen. ``test_the_folder_dialog_takes_a_folder_that_does_not_exist`` drives the real
dialog; the others fake it (conftest)."""
from __future__ import annotations

import os

import pytest

pytest.importorskip("pytestqt")

from PySide6.QtCore import QTimer  # noqa: E402
from PySide6.QtWidgets import QApplication, QFileDialog  # noqa: E402

from raums_gui.app.dialogs.service import Dialogs  # noqa: E402

TIMEOUT = 180000  # ms: the report runs every analysis (a kernel's first use may compile it)


def test_write_report_proposes_a_new_folder_creates_it_and_opens_the_report(window, qtbot, fake_dialogs,
                                                                            scene_file):
    proposed = os.path.join(str(scene_file.parent), "arm_report")
    assert not os.path.exists(proposed)
    fake_dialogs.report_folder = proposed  # the user accepts what is proposed
    a = window.analysis
    window.actionWriteReport.trigger()
    assert ("choose_report_folder", proposed) in fake_dialogs.calls
    assert os.path.isdir(proposed)  # created on accept
    assert a.report_busy()  # written in the background: the window is free meanwhile
    assert "Writing the report into" in a.drives.report_label.text()
    assert "Writing the report into" in window.statusBar().currentMessage()
    assert not window.actionWriteReport.isEnabled()
    with qtbot.waitSignal(a.reportWritten, timeout=TIMEOUT) as written:
        pass
    html = os.path.join(proposed, "report.html")
    assert html in written.args[0] and os.path.isfile(html)
    assert fake_dialogs.calls[-1] == ("open_document", html)
    assert window.actionWriteReport.isEnabled() and a.report_error is None


def test_a_folder_that_cannot_be_made_is_refused_before_any_work(window, fake_dialogs, tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    fake_dialogs.report_folder = str(blocker / "report")
    assert not window.analysis.write_report()
    assert fake_dialogs.errors and fake_dialogs.errors[-1][0] == "Cannot write the report"
    assert not window.analysis.report_busy()


def test_the_folder_dialog_takes_a_folder_that_does_not_exist(qtbot, tmp_path):
    proposed = str(tmp_path / "puma560_report")
    seen = {}

    def answer():
        dialog = QApplication.activeModalWidget()
        if not isinstance(dialog, QFileDialog):
            QTimer.singleShot(20, answer)
            return
        seen["folder"] = dialog.directory().absolutePath()
        seen["name"] = dialog.selectedFiles()
        dialog.accept()

    QTimer.singleShot(0, answer)
    chosen = Dialogs().choose_report_folder(None, proposed)
    assert seen["folder"] == str(tmp_path) and seen["name"] == [proposed]
    assert chosen == proposed  # accepted although it does not exist yet
