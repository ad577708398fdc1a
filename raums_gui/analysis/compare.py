"""Run comparison: the difference b − a of two result tables, column by column.

When both tables have the same time grid the rows are compared directly; otherwise both are
interpolated linearly onto a common grid — ``a``'s times inside the overlap of both runs (or a
grid given by the caller). Label columns (character of motion) are compared as the share of
samples whose labels differ.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from ..io.atomic import atomic_write_text


@dataclass(frozen=True)
class ColumnDifference:
    """Δ = b − a of one column: ``max_abs`` max |Δ| at time ``t_max``, ``rms`` √(mean Δ²) over the
    grid's samples, ``max_abs_a`` max |a| (for a relative reading), in the column's ``unit``;
    for a label column ``mismatch`` is the share of samples whose labels differ (else nan)."""

    name: str
    unit: str
    max_abs: float
    rms: float
    t_max: float
    max_abs_a: float
    mismatch: float = float("nan")

    @property
    def relative(self) -> float:
        return self.max_abs / self.max_abs_a if self.max_abs_a > 0 else (0.0 if self.max_abs == 0 else float("inf"))


@dataclass(frozen=True)
class RunDifference:
    """``t`` (S,) the common grid (s); ``names`` the numeric columns compared; ``delta`` (S, C)
    b − a on the grid; ``columns`` the per-column :class:`ColumnDifference` (numeric, then label
    columns); ``interpolated`` whether the grids differed; ``only_a``/``only_b`` column names
    missing from the other table; ``notes`` plain sentences."""

    t: np.ndarray
    names: list
    delta: np.ndarray
    columns: list
    interpolated: bool
    only_a: list = field(default_factory=list)
    only_b: list = field(default_factory=list)
    notes: list = field(default_factory=list)

    def column(self, name: str) -> ColumnDifference:
        return next(c for c in self.columns if c.name == name)

    def delta_of(self, name: str) -> np.ndarray:
        return self.delta[:, self.names.index(name)]

    def largest(self, k: int = 10, prefix: Optional[str] = None) -> list:
        """The ``k`` columns with the largest max |Δ| (optionally those starting with ``prefix``)."""
        cols = [c for c in self.columns if np.isnan(c.mismatch) and (prefix is None or c.name.startswith(prefix))]
        return sorted(cols, key=lambda c: -c.max_abs)[:k]

    def summary_csv(self) -> str:
        lines = ["column,unit,max_abs,rms,t_max,max_abs_a,relative,label_mismatch"]
        for c in self.columns:
            lines.append(f"{c.name},{c.unit},{c.max_abs!r},{c.rms!r},{c.t_max!r},{c.max_abs_a!r},{c.relative!r},"
                         + ("" if np.isnan(c.mismatch) else repr(c.mismatch)))
        return "\n".join(lines) + "\n"

    def write_summary_csv(self, path) -> None:
        atomic_write_text(path, self.summary_csv())

    def delta_csv(self) -> str:
        """The Δ table: ``t`` then one column per compared numeric column."""
        rows = [",".join(["t"] + [f"d_{n}" for n in self.names])]
        for k in range(len(self.t)):
            rows.append(",".join(repr(float(x)) for x in [self.t[k], *self.delta[k]]))
        return "\n".join(rows) + "\n"


def _interp(t_src, y_src, t):
    return np.interp(t, t_src, y_src)


def compare_runs(a, b, columns=None, grid=None, same_grid_tol: float = 1e-9) -> RunDifference:
    """b − a for two ResultTables. ``columns``: names to compare (default: all shared, except t);
    ``grid``: the common time grid (s) to use when the grids differ (default: a's times inside
    the overlap). Raises ValueError when the runs do not overlap in time or share no column."""
    ta, tb = a.column("t"), b.column("t")
    names_a, names_b = a.column_names, b.column_names
    shared = [c for c in names_a if c in names_b and c != "t"]
    if columns is not None:
        missing = [c for c in columns if c not in shared]
        if missing:
            raise ValueError(f"columns not in both tables: {', '.join(missing)}")
        shared = [c for c in shared if c in columns]
    if not shared:
        raise ValueError("the two tables share no column to compare")
    kind = {c.name: c for c in a.columns}
    numeric = [c for c in shared if kind[c].kind != "label"]
    labels = [c for c in shared if kind[c].kind == "label"]
    same = len(ta) == len(tb) and (len(ta) == 0 or np.allclose(ta, tb, rtol=0, atol=same_grid_tol))
    notes = []
    if same:
        t = ta.copy()
        A = np.stack([a.column(c) for c in numeric], axis=1) if numeric else np.zeros((len(t), 0))
        B = np.stack([b.column(c) for c in numeric], axis=1) if numeric else np.zeros((len(t), 0))
        La = [a.column(c) for c in labels]
        Lb = [b.column(c) for c in labels]
    else:
        if len(ta) == 0 or len(tb) == 0:
            raise ValueError("a table has no rows")
        lo, hi = max(ta[0], tb[0]), min(ta[-1], tb[-1])
        if hi < lo:
            raise ValueError(f"the runs do not overlap in time (a: {ta[0]:g}–{ta[-1]:g} s, b: {tb[0]:g}–{tb[-1]:g} s)")
        t = np.asarray(grid, dtype=float) if grid is not None else ta[(ta >= lo - 1e-12) & (ta <= hi + 1e-12)]
        t = t[(t >= lo - 1e-12) & (t <= hi + 1e-12)]
        A = np.stack([_interp(ta, a.column(c), t) for c in numeric], axis=1) if numeric else np.zeros((len(t), 0))
        B = np.stack([_interp(tb, b.column(c), t) for c in numeric], axis=1) if numeric else np.zeros((len(t), 0))
        # labels: the sample at or before each grid time
        ia = np.clip(np.searchsorted(ta, t + 1e-12, side="right") - 1, 0, len(ta) - 1)
        ib = np.clip(np.searchsorted(tb, t + 1e-12, side="right") - 1, 0, len(tb) - 1)
        La = [a.column(c)[ia] for c in labels]
        Lb = [b.column(c)[ib] for c in labels]
        notes.append(f"time grids differ ({len(ta)} and {len(tb)} samples): compared on {len(t)} samples "
                     f"in {t[0]:g}–{t[-1]:g} s by linear interpolation" if len(t) else "no common samples")
    D = B - A
    out = []
    for k, name in enumerate(numeric):
        d = D[:, k]
        ok = np.isfinite(d)
        if ok.any():
            ad = np.where(ok, np.abs(d), -1.0)
            i = int(np.argmax(ad))
            out.append(ColumnDifference(name, kind[name].unit, float(ad[i]), float(np.sqrt(np.mean(d[ok] ** 2))),
                                        float(t[i]), float(np.nanmax(np.abs(A[:, k]))) if len(t) else 0.0))
        else:
            out.append(ColumnDifference(name, kind[name].unit, float("nan"), float("nan"), float("nan"), float("nan")))
    for name, la, lb in zip(labels, La, Lb):
        diff = ~((la == lb) | (np.isnan(la) & np.isnan(lb)))
        out.append(ColumnDifference(name, "", float("nan"), float("nan"),
                                    float(t[np.argmax(diff)]) if diff.any() else float("nan"), float("nan"),
                                    mismatch=float(diff.mean()) if len(diff) else 0.0))
    only_a = [c for c in names_a if c not in names_b]
    only_b = [c for c in names_b if c not in names_a]
    if only_a or only_b:
        notes.append(f"columns only in a: {', '.join(only_a) or '—'}; only in b: {', '.join(only_b) or '—'}")
    return RunDifference(t=t, names=numeric, delta=D, columns=out, interpolated=not same,
                         only_a=only_a, only_b=only_b, notes=notes)
