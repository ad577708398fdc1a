"""The result table of a run: columns, units, streaming growth, export.

Columns (joints numbered from 1, docs/architecture.md): ``t, q1..qn, qd1..qdn, qdd1..qddn, tau1..taun``,
then ``kinetic_energy, potential_energy, total_energy`` (J) and, per joint, ``motion1..motionn``:
the character of motion of the link moved by that joint (:data:`MOTION_LABELS`). Further
numeric or label columns may be added by later stages (collision clearance, for instance).

The table grows in place as a run streams its samples in (``append``); readers see
``n_rows`` rows.
"""
from __future__ import annotations

import os
import re
from dataclasses import dataclass, field

import numpy as np

from ..model.robot import REVOLUTE, RobotModel
from ..io.atomic import atomic_path
from ..io.tables import table_text

#: the columns every run fills: a non-finite value there is an overflow, not a result
_FILLED = re.compile(r"t|(q|qd|qdd|tau)\d+|kinetic_energy|potential_energy|total_energy")

REST, ACCELERATING, DECELERATING, UNIFORM, AT_LIMIT, BLOCKED = range(6)
MOTION_LABELS = ("rest", "accelerating", "decelerating", "uniform", "at-limit", "blocked")


def classify_motion(qd, qdd, at_limit=None, blocked=None, velocity_tol=1e-6, acceleration_tol=1e-6) -> np.ndarray:
    """Character of motion per sample and joint (int8 codes into :data:`MOTION_LABELS`).

    rest: |q̇| <= velocity_tol and |q̈| <= acceleration_tol; uniform: moving with |q̈| <= tol;
    accelerating / decelerating: q̇·q̈ > 0 / < 0 (a joint starting from rest accelerates);
    ``at_limit`` (bool, same shape) and ``blocked`` (bool per sample, or per sample and joint)
    override, blocked first."""
    qd = np.asarray(qd)
    qdd = np.asarray(qdd)
    moving = np.abs(qd) > velocity_tol
    pushing = np.abs(qdd) > acceleration_tol
    code = np.full(qd.shape, REST, dtype=np.int8)
    code[moving & ~pushing] = UNIFORM
    code[pushing & (qd * qdd >= 0)] = ACCELERATING
    code[pushing & moving & (qd * qdd < 0)] = DECELERATING
    if at_limit is not None:
        code[np.asarray(at_limit, dtype=bool)] = AT_LIMIT
    if blocked is not None:
        b = np.asarray(blocked, dtype=bool)
        if b.ndim == 1:
            b = np.broadcast_to(b[:, None], code.shape)
        code[b] = BLOCKED
    return code


@dataclass(frozen=True)
class Column:
    name: str
    unit: str
    kind: str = "number"  # "number" or "label"
    labels: tuple = ()  # for label columns: code -> text


def joint_units(model: RobotModel):
    """Units of (q, q̇, q̈, τ) per joint."""
    out = []
    for jt in model.joint_type:
        if jt == REVOLUTE:
            out.append(("rad", "rad/s", "rad/s²", "N·m"))
        else:
            out.append(("m", "m/s", "m/s²", "N"))
    return out


def standard_columns(model: RobotModel) -> list[Column]:
    n = model.n
    units = joint_units(model)
    cols = [Column("t", "s")]
    for k, key in enumerate(("q", "qd", "qdd", "tau")):
        cols += [Column(f"{key}{j + 1}", units[j][k]) for j in range(n)]
    cols += [Column("kinetic_energy", "J"), Column("potential_energy", "J"), Column("total_energy", "J")]
    cols += [Column(f"motion{j + 1}", "", "label", MOTION_LABELS) for j in range(n)]
    return cols


@dataclass
class ResultTable:
    """A growing table of samples. ``data`` is (capacity, C) float; label columns hold codes.

    Rows are NaN from the start up to the last one written (a column no chunk fills stays NaN);
    the rows beyond are allocated but neither read nor touched — a long run's table of a million
    rows costs nothing until its rows come (the system maps the memory as it is written), where
    filling all of it with NaN at the start took a quarter of a second of a 600 s run's start."""

    columns: list
    capacity: int
    problem: str = ""
    method: str = ""
    scene_name: str = ""
    status: str = "running"  # running, complete, cancelled, stopped on contact, failed
    warnings: list = field(default_factory=list)
    n_rows: int = 0
    data: np.ndarray = None

    def __post_init__(self):
        if self.data is None:
            self.data = np.empty((max(self.capacity, 1), len(self.columns)))
            self._filled = 0  # rows [0, _filled) are initialised (NaN, or written)
        else:
            self._filled = self.data.shape[0]
        self._index = {c.name: k for k, c in enumerate(self.columns)}

    def _initialise(self, end: int) -> None:
        """Rows up to ``end`` NaN where nothing was written yet (within the allocation)."""
        end = min(end, self.data.shape[0])
        if end > self._filled:
            self.data[self._filled : end] = np.nan
            self._filled = end

    @classmethod
    def for_model(cls, model: RobotModel, capacity: int, extra=(), **meta) -> "ResultTable":
        return cls(columns=standard_columns(model) + list(extra), capacity=capacity, **meta)

    @property
    def column_names(self) -> list[str]:
        return [c.name for c in self.columns]

    def index(self, name: str) -> int:
        return self._index[name]

    def column(self, name: str) -> np.ndarray:
        """The filled part of one column (a view)."""
        return self.data[: self.n_rows, self._index[name]]

    def block(self, prefix: str, n: int) -> np.ndarray:
        """(rows, n) of ``prefix1..prefixn`` (e.g. ``block("tau", n)``)."""
        k = self._index[f"{prefix}1"]
        return self.data[: self.n_rows, k : k + n]

    def add_column(self, column: Column, values=None) -> None:
        """Add a column, or overwrite it when the table has it (``values`` for the first rows,
        else NaN)."""
        self.set_columns([column], None if values is None else np.asarray(values, dtype=float)[:, None])

    def set_columns(self, columns, values=None) -> None:
        """Add (or overwrite) several columns at once; ``values`` (rows, len(columns)) or None
        (NaN). New columns are appended in one block (one copy of the table, not one each)."""
        values = None if values is None else np.asarray(values, dtype=float)
        if values is not None:
            self._initialise(len(values))
        new = [k for k, c in enumerate(columns) if c.name not in self._index]
        for k, c in enumerate(columns):
            if c.name in self._index:
                j = self._index[c.name]
                self.columns[j] = c
                if values is not None:
                    self.data[: len(values), j] = values[:, k]
        if not new:
            return
        old, filled = self.data, self._filled
        self.data = np.empty((old.shape[0], old.shape[1] + len(new)))  # only the initialised rows copied
        self.data[:filled, : old.shape[1]] = old[:filled]
        self.data[:filled, old.shape[1] :] = np.nan
        if values is not None:
            self.data[: len(values), old.shape[1] :] = values[:, new]
        for k in new:
            self.columns.append(columns[k])
            self._index[columns[k].name] = len(self.columns) - 1

    def append(self, rows: dict) -> None:
        """Append a chunk: ``rows`` maps a column name, or a joint block prefix ("q", "tau",
        "motion", …), to its values (chunk length first)."""
        m = len(next(iter(rows.values())))
        start = self.n_rows
        end = start + m
        if end > self.data.shape[0]:
            old = self.data
            self.data = np.empty((max(end, 2 * old.shape[0]), old.shape[1]))
            self.data[: self._filled] = old[: self._filled]
        self._initialise(end)
        for name, values in rows.items():
            values = np.asarray(values)
            if values.ndim == 2:
                k = self._index[f"{name}1"]
                self.data[start:end, k : k + values.shape[1]] = values
            else:
                self.data[start:end, self._index[name]] = values
        self.n_rows = end

    def first_non_finite(self):
        """(row, column name) of the first NaN or infinite value in the columns every run fills
        (t, q, q̇, q̈, τ, the energies), row-major; None when all are finite."""
        first = None  # (row, column index), one column view at a time: no copy of the table
        for k, c in enumerate(self.columns):
            if _FILLED.fullmatch(c.name):
                bad = ~np.isfinite(self.data[: self.n_rows, k])
                if bad.any() and (first is None or int(bad.argmax()) < first[0]):
                    first = (int(bad.argmax()), k)
        return None if first is None else (first[0], self.columns[first[1]].name)

    def truncate(self, rows: int) -> None:
        self.n_rows = min(self.n_rows, rows)

    def cell_text(self, row: int, col: int) -> str:
        c = self.columns[col]
        v = self.data[row, col]
        if c.kind == "label":
            return "" if np.isnan(v) else c.labels[int(v)]
        return repr(float(v))

    def header(self, units=False) -> list[str]:
        if not units:
            return self.column_names
        return [f"{c.name} [{c.unit}]" if c.unit else c.name for c in self.columns]

    def label_columns(self) -> dict:
        """Column index -> texts by code, of the label columns."""
        return {k: c.labels for k, c in enumerate(self.columns) if c.kind == "label"}

    def write_csv(self, path) -> None:
        """Write the filled rows as CSV (header row of column names; full precision), atomically."""
        with atomic_path(path) as tmp:
            with open(tmp, "w", encoding="utf-8", newline="") as f:
                f.write(",".join(self.column_names) + "\n")
                f.writelines(table_text(self.data[: self.n_rows], self.label_columns()))

    def write(self, path, on_progress=None) -> None:
        """Write by the file's ending: ``.csv`` (others as the io.tables module supports;
        ``on_progress(fraction)`` hears how far a workbook is)."""
        ext = os.path.splitext(os.fspath(path))[1].lower()
        if ext == ".csv":
            self.write_csv(path)
            return
        from ..io.tables import write_table

        write_table(self, path, on_progress)
