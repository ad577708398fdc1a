"""Result-table export in formats other than CSV (chosen by the file's ending).

Excel opens at most :data:`EXCEL_MAX_ROWS` rows: a longer table is refused for .xlsx (write .csv).
openpyxl keeps each sheet in a temporary file ``openpyxl.*`` in the system's temporary folder
until the workbook is saved; those a killed write left (older than a day) are removed by the
next .xlsx write.
"""
from __future__ import annotations

import errno
import glob
import os
import tempfile
import time

from .atomic import STALE_AGE, atomic_path

FORMATS = (".csv", ".tsv", ".xlsx")
EXCEL_MAX_ROWS = 1_048_576  # rows of an Excel sheet, the header row included


def remove_stale_openpyxl_files(now=None) -> list[str]:
    """Remove openpyxl's temporary sheet files older than a day (left by killed writes; a live
    write is never that old) from the system's temporary folder; returns them."""
    now = time.time() if now is None else now
    removed = []
    for path in glob.glob(os.path.join(glob.escape(tempfile.gettempdir()), "openpyxl.*")):
        try:
            if os.path.isfile(path) and now - os.path.getmtime(path) > STALE_AGE:
                os.remove(path)
                removed.append(path)
        except OSError:
            continue  # gone meanwhile, or another user's
    return removed


def write_table(table, path) -> None:
    """Write a :class:`~raums_gui.problems.results.ResultTable` as .tsv or .xlsx, atomically."""
    ext = os.path.splitext(os.fspath(path))[1].lower()
    if ext == ".csv":
        table.write_csv(path)
    elif ext == ".tsv":
        with atomic_path(path) as tmp, open(tmp, "w", encoding="utf-8", newline="") as f:
            f.write("\t".join(table.column_names) + "\n")
            for line in table._csv_lines():
                f.write(line.replace(",", "\t"))
    elif ext == ".xlsx":
        from openpyxl import Workbook

        if table.n_rows + 1 > EXCEL_MAX_ROWS:
            raise OSError(errno.EFBIG, f"{table.n_rows:,} rows and a header are more than the {EXCEL_MAX_ROWS:,} rows "
                                       "Excel opens: write .csv or .tsv instead", os.fspath(path))
        remove_stale_openpyxl_files()

        wb = Workbook(write_only=True)
        ws = wb.create_sheet("results")
        ws.append(table.header(units=True))
        labels = {k: c.labels for k, c in enumerate(table.columns) if c.kind == "label"}
        for row in table.data[: table.n_rows].tolist():
            ws.append([(lab[int(v)] if (lab := labels.get(k)) is not None and v == v else (None if v != v else v))
                       for k, v in enumerate(row)])
        with atomic_path(path) as tmp:
            wb.save(tmp)
    else:
        raise ValueError(f"{path}: unknown table format {ext!r} (use one of {', '.join(FORMATS)})")
