"""A via-point or table motion as a grid of numbers, and grids read from text (no Qt).

The motion editor shows a motion's rows as a grid: one row per via point (table: per time), the
columns t (s), q1 … qn (rad or m). This module converts between a motion and its grid
(:func:`motion_grid`, :func:`grid_changes`), reads a grid's cells (:func:`parse_grid`, each
cell as :func:`~raums_gui.model.expressions.parse_number` reads it: ``pi/2``, ``30deg``,
``0,5``), reads the text of a spreadsheet or a CSV file (:func:`split_cells`,
:func:`table_from_text`) and tells which cell a validator's place names (:func:`cell_of_place`).

Rows and columns are counted from 0; column 0 is t, column j the value of joint j.
"""
from __future__ import annotations

import re
from typing import Optional

from .components import Motion
from .edits import AttrChange
from .expressions import parse_number

GRID_MOTIONS = ("via-points", "table")  # the motion types edited as a grid

# "motion.points[2].t", "motion.points[2].q[1]", "motion.t[3]", "motion.q[3][0]"
_PLACE = re.compile(r"^motion\.(?:points\[(\d+)\]\.(t|q)|(t|q)\[(\d+)\])(?:\[(\d+)\])?$")
_SEPARATORS = ("\t", ";", ",")


class GridError(ValueError):
    """A grid or a text that cannot be read: at ``row`` (None: the whole grid) and ``column``
    (None: the whole row). ``kind`` is ``"number"`` (the cell's ``text`` is not a number) or
    ``"columns"`` (the row has ``got`` cells, ``expected`` were needed)."""

    def __init__(self, row: Optional[int], column: Optional[int], kind: str, *, text: str = "",
                 expected: int = 0, got: int = 0):
        self.row, self.column, self.kind = row, column, kind
        self.text, self.expected, self.got = text, expected, got
        if kind == "number":
            message = f"row {row}, column {column}: expected a number, got {text!r}"
        else:
            message = f"row {row}: expected {expected} columns, got {got}"
        super().__init__(message)


def motion_grid(m: Motion) -> list[list[float]]:
    """The rows [t, q1 … qn] of a via-point or table motion (t in s, q in rad or m)."""
    if m.type == "via-points":
        return [[t, *q] for t, q in m.points or []]
    if m.type == "table":
        return [[t, *q] for t, q in zip(m.t or [], m.q or [])]
    raise ValueError(f"a {m.type!r} motion has no grid (only {' and '.join(GRID_MOTIONS)})")


def grid_changes(m: Motion, rows) -> list:
    """The changes that give the via-point or table motion ``m`` the grid ``rows``."""
    t = [float(r[0]) for r in rows]
    q = [[float(v) for v in r[1:]] for r in rows]
    if m.type == "via-points":
        return [AttrChange(m, "points", list(zip(t, q)))]
    if m.type == "table":
        return [AttrChange(m, "t", t), AttrChange(m, "q", q)]
    raise ValueError(f"a {m.type!r} motion has no grid (only {' and '.join(GRID_MOTIONS)})")


def parse_grid(cells, n: int) -> list[list[float]]:
    """The numbers of a grid of cell texts (rows of n + 1 cells: t, q1 … qn); GridError for the
    first row of another length or the first cell that is not a number (NaN is none)."""
    rows = []
    for i, row in enumerate(cells):
        if len(row) != n + 1:
            raise GridError(i, None, "columns", expected=n + 1, got=len(row))
        values = []
        for j, text in enumerate(row):
            try:
                values.append(parse_number(text))
            except ValueError:
                raise GridError(i, j, "number", text=text.strip()) from None
        rows.append(values)
    return rows


def split_cells(text: str) -> list[list[str]]:
    """The cells of a spreadsheet's or a CSV file's text: one row per non-blank line, cells
    separated by tabs, else by ``;`` (a decimal comma then stays in its cell: ``0,5;1,5``),
    else by ``,``, else by spaces."""
    lines = [line for line in text.splitlines() if line.strip()]
    sep = next((s for s in _SEPARATORS if s in text), None)
    return [[c.strip() for c in line.split(sep)] if sep else line.split() for line in lines]


def is_header(row) -> bool:
    """True when no cell of ``row`` reads as a number (a line of column names)."""
    for text in row:
        try:
            parse_number(text)
            return False
        except ValueError:
            pass
    return True


def table_from_text(text: str, n: int) -> list[list[str]]:
    """The cell texts (rows of t, q1 … qn) of a CSV file or a spreadsheet's text. A first line
    without numbers is a header: when it names the columns ``t`` and ``q1`` … ``qn`` (as a
    results export does), those columns are taken, in that order; other columns are left out.
    GridError (its row counted in the text's non-blank lines) for a row without the columns."""
    cells = split_cells(text)
    start = 1 if cells and is_header(cells[0]) else 0
    columns, expected = list(range(n + 1)), n + 1
    if start:
        names = [c.strip().lower() for c in cells[0]]
        wanted = ["t"] + [f"q{j + 1}" for j in range(n)]
        if all(w in names for w in wanted):
            columns, expected = [names.index(w) for w in wanted], len(names)
    out = []
    for i in range(start, len(cells)):
        row = cells[i]
        if len(row) <= max(columns) or expected == n + 1 and len(row) != expected:
            raise GridError(i, None, "columns", expected=expected, got=len(row))
        out.append([row[c] for c in columns])
    return out


def cell_of_place(place: str) -> Optional[tuple[Optional[int], Optional[int]]]:
    """The (row, column) of a grid motion's value that a validator's ``place`` names
    (``"motion.points[2].t"`` -> (2, 0), ``"motion.q[3][1]"`` -> (3, 2), ``"motion.q[3]"`` ->
    (3, None)); (None, None) for the motion's points or times as a whole; None for a place
    outside the grid."""
    if place in ("motion.points", "motion.t", "motion.q"):
        return None, None
    match = _PLACE.match(place)
    if match is None:
        return None
    row = int(match.group(1) or match.group(4))
    key = match.group(2) or match.group(3)
    index = match.group(5)
    if key == "t":
        return row, 0
    return row, None if index is None else int(index) + 1


__all__ = ["GRID_MOTIONS", "GridError", "motion_grid", "grid_changes", "parse_grid", "split_cells", "is_header",
           "table_from_text", "cell_of_place"]
