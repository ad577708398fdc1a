"""Result-table text (CSV, TSV) and export in other formats (chosen by the file's ending).

The text of a number is the shortest one that reads back as the same double (Python's ``repr``:
``0.1``, ``1e-05``, ``1e+16``, ``-0.0``, ``nan``, ``inf``). orjson writes that same shortest text
several times faster than ``repr``, but in its own notation for ``1e-10 <= |x| < 1e-4``
(``0.00001``, ``1.5e-7``) and ``null`` for NaN and infinities: those cells are written by ``repr``.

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

import numpy as np
import orjson

from .atomic import STALE_AGE, atomic_path

FORMATS = (".csv", ".tsv", ".xlsx")
EXCEL_MAX_ROWS = 1_048_576  # rows of an Excel sheet, the header row included
_CHUNK_CELLS = 1 << 20  # cells formatted at once (bounds the memory of the texts of a long table)


def _number_texts(block: np.ndarray) -> list[str]:
    """The shortest round-trip texts of a C-contiguous 2-D float block, row-major (``repr``'s)."""
    flat = block.ravel()
    text = orjson.dumps(block, option=orjson.OPT_SERIALIZE_NUMPY).decode()
    cells = text[2:-2].replace("],[", ",").split(",")
    size = np.abs(flat)
    own = np.flatnonzero(~np.isfinite(flat) | ((size >= 1e-10) & (size < 1e-4)))
    for k, v in zip(own.tolist(), flat[own].tolist()):
        cells[k] = repr(v)
    return cells


def table_text(data: np.ndarray, labels: dict, sep: str = ","):
    """The lines of a table, in blocks of text: each row's cells joined by ``sep``, each line
    ending in a newline. ``data`` (rows, columns) float; ``labels`` maps a column index to its
    texts by code (a label column holds codes; NaN: an empty cell)."""
    rows, columns = data.shape
    if rows == 0 or columns == 0:
        return
    step = max(1, _CHUNK_CELLS // columns)
    line = sep.join(["%s"] * columns) + "\n"
    for start in range(0, rows, step):
        block = np.ascontiguousarray(data[start : start + step], dtype=float)
        cells = _number_texts(block)
        for k, texts in labels.items():
            cells[k::columns] = ["" if v != v else texts[int(v)] for v in block[:, k].tolist()]
        yield (line * len(block)) % tuple(cells)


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


XLSX_PROGRESS_ROWS = 2000  # rows of a workbook between two progress reports


def write_table(table, path, on_progress=None) -> None:
    """Write a :class:`~raums_gui.problems.results.ResultTable` as .tsv or .xlsx, atomically;
    ``on_progress(fraction)``, when given, hears how far a workbook's rows are (0..1)."""
    ext = os.path.splitext(os.fspath(path))[1].lower()
    if ext == ".csv":
        table.write_csv(path)
    elif ext == ".tsv":
        with atomic_path(path) as tmp, open(tmp, "w", encoding="utf-8", newline="") as f:
            f.write("\t".join(table.column_names) + "\n")
            f.writelines(table_text(table.data[: table.n_rows], table.label_columns(), sep="\t"))
    elif ext == ".xlsx":
        from openpyxl import Workbook

        if table.n_rows + 1 > EXCEL_MAX_ROWS:
            raise OSError(errno.EFBIG, f"{table.n_rows:,} rows and a header are more than the {EXCEL_MAX_ROWS:,} rows "
                                       "Excel opens: write .csv or .tsv instead", os.fspath(path))
        remove_stale_openpyxl_files()

        with atomic_path(path) as tmp:  # first: a folder that cannot take the file fails before the work
            wb = Workbook(write_only=True)
            ws = wb.create_sheet("results")
            ws.append(table.header(units=True))
            labels = {k: c.labels for k, c in enumerate(table.columns) if c.kind == "label"}
            for r, row in enumerate(table.data[: table.n_rows].tolist()):
                ws.append([(lab[int(v)] if (lab := labels.get(k)) is not None and v == v else (None if v != v else v))
                           for k, v in enumerate(row)])
                if on_progress is not None and r % XLSX_PROGRESS_ROWS == 0:
                    on_progress(0.9 * r / max(table.n_rows, 1))  # the rest: the workbook saved
            wb.save(tmp)
    else:
        raise ValueError(f"{path}: unknown table format {ext!r} (use one of {', '.join(FORMATS)})")
