"""Writing a result table to a file (.csv, .tsv, .xlsx) off the GUI thread: a
:class:`~raums_gui.app.threads.jobs.Job`.

A workbook of a few hundred rows takes openpyxl a second and more, a CSV of a long run as long:
done on the GUI thread it froze the window. The table is the finished run's (a run never writes
into a table once it has ended, so the worker reads it as it is); the file is written atomically
(:func:`raums_gui.io.tables.write_table`), so a failed or abandoned write leaves no part file.
``token.fraction`` says how far a workbook is; ``finished(path)`` or ``failed(message)`` follow.
"""
from __future__ import annotations

import os
from typing import Optional

from .jobs import Job

TABLE_EXTENSIONS = (".csv", ".tsv", ".xlsx")


def is_table_file(path) -> bool:
    """Whether ``path`` names a table format (not a plot's)."""
    return os.path.splitext(os.fspath(path))[1].lower() in TABLE_EXTENSIONS


class TableExport(Job):
    """One table written at a time (see the module docstring)."""

    def __init__(self, parent=None):
        super().__init__("table-export", parent)
        self.path: Optional[str] = None

    def start_export(self, table, path) -> None:
        """Write ``table`` to ``path`` (by its ending) in the job's thread."""
        self.path = path = os.fspath(path)

        def compute(token):
            try:
                table.write(path, on_progress=lambda fraction: token.on_progress(fraction))
            except OSError as e:  # a full disk, a folder that is gone, a sheet too long: one line
                raise ValueError(e.strerror or str(e)) from e
            return path

        self.start(compute)


__all__ = ["TableExport", "is_table_file", "TABLE_EXTENSIONS"]
