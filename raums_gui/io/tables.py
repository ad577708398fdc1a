"""Result-table export in formats other than CSV (chosen by the file's ending)."""
from __future__ import annotations

import os

from .atomic import atomic_path

FORMATS = (".csv", ".tsv", ".xlsx")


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
