"""File → Export Results… of a table from the main window: written off the GUI thread (a job),
its progress in the status bar, the file complete when the job ends; a failure in a dialog, one
line, no traceback, and no part file left. Real window, real run, real files (openpyxl)."""
from __future__ import annotations

import pytest


def _run(window, qtbot):
    panel = window.dynamics_panel
    panel.set_problem("inverse-dynamics")
    with qtbot.waitSignal(panel.runFinished, timeout=120000):
        panel.run()
    return panel.last_table


def test_xlsx_export_runs_as_a_job_and_writes_the_whole_table(window, qtbot, tmp_path, fake_dialogs):
    openpyxl = pytest.importorskip("openpyxl")
    table = _run(window, qtbot)
    path = tmp_path / "out" / "results.xlsx"
    path.parent.mkdir()
    job = window.files.table_export
    messages = []
    window.files.message.connect(lambda text, ms: messages.append(text))
    assert window.files.export_results(str(path))
    assert job.state in ("running", "finished")  # started off the GUI thread; the call did not write it
    assert messages and messages[0].startswith("Exporting the results to")
    qtbot.waitUntil(lambda: job.state == "finished", timeout=120000)
    assert messages[-1] == f"Exported {path}"
    rows = list(openpyxl.load_workbook(path, read_only=True)["results"].iter_rows(values_only=True))
    assert rows[0][0] == "t [s]" and len(rows) == table.n_rows + 1
    assert rows[-1][0] == pytest.approx(float(table.column("t")[-1]))
    assert fake_dialogs.errors == []


def test_a_failed_export_is_a_dialog_of_one_line(window, qtbot, tmp_path, fake_dialogs):
    _run(window, qtbot)
    path = tmp_path / "missing-folder" / "results.xlsx"
    job = window.files.table_export
    assert window.files.export_results(str(path))
    qtbot.waitUntil(lambda: job.state == "failed", timeout=120000)
    title, text = fake_dialogs.errors[-1]
    assert title == "Cannot export the results"
    assert text.startswith(str(path)) and "Traceback" not in text and "\n" not in text
    assert not path.parent.exists()


def test_csv_export_through_the_job_round_trips(window, qtbot, tmp_path):
    table = _run(window, qtbot)
    path = tmp_path / "results.csv"
    assert window.files.export_results(str(path))
    qtbot.waitUntil(lambda: window.files.table_export.state == "finished", timeout=120000)
    lines = path.read_text(encoding="utf-8").splitlines()
    assert len(lines) == table.n_rows + 1
    assert [float(v) for v in lines[-1].split(",")[:7]] == [float(v) for v in table.data[table.n_rows - 1, :7]]
