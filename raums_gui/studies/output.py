"""The files of a study folder: ``variants.csv``, ``study.json`` and, with a catalog, ``selection.csv``.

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


def variants_csv(result) -> str:
    n = result.n
    header = ["variant", *result.study.spec.paths]
    header += [f"{f}{j + 1}" for j in range(n) for f in FIGURES]
    header += ["min_distance", "contact", "status"]
    rows = []
    for k, (values, r) in enumerate(zip(result.variants, result.results)):
        row = [str(k), *(repr(float(v)) for v in values)]
        if r.ok:
            row += [repr(float(r.figures[f, j])) for j in range(n) for f in range(len(FIGURES))]
            row += [_num(r.min_distance), str(r.contact)]
        else:
            row += [""] * (n * len(FIGURES) + 2)
        rows.append(row + [r.status])
    return _csv(header, rows)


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
