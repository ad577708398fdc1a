"""The files of a study folder: ``variants.csv``, ``study.json``, with a catalog ``selection.csv``,
and with ``--keep-tables`` one result table per variant (``tables/variant_00000.csv``).

Floats are written as Python's ``repr`` (the shortest text that reads back as the same double), so
the same study gives the same bytes wherever it ran (``wall_time_s`` and ``ran_on`` aside).
:func:`read_study` reads a folder back (for ``raums report``).
"""
from __future__ import annotations

import csv
import io
import json
import math
import os
from dataclasses import dataclass

from ..io.atomic import atomic_write_text
from .engine import FIGURES

USED = ("motor_peak", "motor_rms", "motor_speed", "gear_peak", "gear_rms", "gear_speed")  # catalog.CHECKS names
SELECTION_COLUMNS = ["joint", "motor", "gear", "ratio", "mass", *(f"{u}_used" for u in USED), "reason"]


def _num(v) -> str:
    return "" if v is None or (isinstance(v, float) and math.isnan(v)) else repr(float(v))


def _csv(header, rows) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    w.writerows(rows)
    return buf.getvalue()


def variant_header(paths, n: int) -> list[str]:
    """The columns of ``variants.csv`` for the varied ``paths`` of an arm of ``n`` joints."""
    return ["variant", *paths, *(f"{f}{j + 1}" for j in range(n) for f in FIGURES), "min_distance", "contact",
            "status"]


def variant_row(k: int, values, r, n: int) -> list[str]:
    """The cells of variant ``k`` (its varied ``values``, its engine.VariantResult ``r``) in ``variants.csv``."""
    row = [str(k), *(repr(float(v)) for v in values)]
    if r.ok:
        row += [repr(float(r.figures[f, j])) for j in range(n) for f in range(len(FIGURES))]
        row += [_num(r.min_distance), str(r.contact)]
    else:
        row += [""] * (n * len(FIGURES) + 2)
    return row + [r.status]


def variants_csv(result) -> str:
    n = result.n
    rows = [variant_row(k, values, r, n) for k, (values, r) in enumerate(zip(result.variants, result.results))]
    return _csv(variant_header(result.study.spec.paths, n), rows)


def table_writer(folder):
    """An ``on_results`` for :func:`~.study.run_study` (with ``keep_tables``) that writes each
    variant's result table to ``folder/variant_00000.csv`` (the text of ``raums solve``); a
    variant without a table (it failed) has no file. The folder is made at the first batch."""

    def write(_round: int, start: int, results: list) -> None:
        os.makedirs(folder, exist_ok=True)
        for i, r in enumerate(results):
            path = os.path.join(folder, f"variant_{start + i:05d}.csv")
            if r.table is not None:
                r.table.write_csv(path)
            elif os.path.exists(path):  # written in an earlier round of the drive-mass re-selection
                os.remove(path)

    return write


def selection_csv(selection) -> str:
    rows = []
    for c in selection:
        used = [_num(c.used[u]) if c.chosen else "" for u in USED]
        rows.append([str(c.joint), c.motor, c.gear, _num(c.ratio) if c.chosen else "",
                     _num(c.mass) if c.chosen else "", *used, c.reason])
    return _csv(SELECTION_COLUMNS, rows)


def _choice_names(selection) -> list:
    return [{"joint": c.joint, "motor": c.motor, "gear": c.gear, "reason": c.reason} for c in selection]


def study_document(result) -> dict:
    study = result.study
    ok = result.ok_count
    doc = {"spec": study.spec.document, "scene": study.scene.name, "scene_file": study.scene_file,
           "variants": {"total": len(result.results), "ok": ok, "failed": len(result.results) - ok},
           "wall_time_s": result.wall_time_s, "ran_on": result.ran_on, "envelope": result.envelope()}
    if result.rounds:
        doc["drive_masses"] = {"rounds": len(result.rounds), "converged": result.converged,
                               "choices": [_choice_names(s) for s in result.rounds if s is not None]}
    return doc


def write_study(result, out_dir) -> list[str]:
    """Write the study's files into ``out_dir`` (created if missing), each atomically; their paths."""
    os.makedirs(out_dir, exist_ok=True)
    files = {"variants.csv": variants_csv(result),
             "study.json": json.dumps(study_document(result), indent=1, allow_nan=False) + "\n"}
    if result.selection is not None:
        files["selection.csv"] = selection_csv(result.selection)
    paths = []
    for name, text in files.items():
        path = os.path.join(out_dir, name)
        atomic_write_text(path, text)
        paths.append(path)
    return paths


@dataclass
class StudyFolder:
    """A study folder read back: ``study`` (study.json), ``variants`` and ``selection`` (CSV rows
    as dicts of text; ``selection`` None without selection.csv)."""

    path: str
    study: dict
    variants: list
    selection: list | None


def read_study(path) -> StudyFolder:
    """Read a study folder written by :func:`write_study` (OSError / ValueError when it is not one)."""
    with open(os.path.join(path, "study.json"), encoding="utf-8") as f:
        study = json.load(f)
    with open(os.path.join(path, "variants.csv"), encoding="utf-8", newline="") as f:
        variants = list(csv.DictReader(f))
    selection = None
    sel = os.path.join(path, "selection.csv")
    if os.path.exists(sel):
        with open(sel, encoding="utf-8", newline="") as f:
            selection = list(csv.DictReader(f))
    return StudyFolder(path, study, variants, selection)
