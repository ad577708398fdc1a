"""The study section of the engineering report (``raums report SCENE --study DIR``): what was
varied, how many variants ran and failed, the envelope per joint (the worst case over the ok
variants and which variant gave it) and, when the study chose drives, the selection table."""
from __future__ import annotations

import json
from html import escape

from ..studies.engine import FIGURES
from ..studies.output import USED, read_study
from .report import _f, _pct, _table

FIGURE_TITLES = {"peak_tau": "peak |τ|", "rms_tau": "rms τ", "peak_qd": "peak |q̇|", "peak_qdd": "peak |q̈|",
                 "peak_power": "peak |τq̇|"}


def load_study_folder(path):
    """Read the study folder ``path`` (ValueError naming it when it is not a study folder)."""
    try:
        return read_study(path)
    except (OSError, ValueError, KeyError) as e:
        raise ValueError(f"{path}: not a study folder (raums study --out): {e}") from None


def _vary_rows(spec: dict) -> list:
    rows = []
    for e in spec.get("vary", []):
        kind = next(k for k in ("values", "range", "uniform", "normal") if k in e)
        rows.append([f'<span class="mono">{escape(e["path"])}</span>', kind, escape(json.dumps(e[kind]))])
    return rows


def _envelope_rows(envelope: dict, n: int) -> list:
    rows = []
    for j in range(1, n + 1):
        row = [str(j)]
        for f in FIGURES:
            cell = envelope.get(f"{f}{j}")
            row.append("—" if cell is None else f'{_f(cell["value"])} <span class="src">#{cell["variant"]}</span>')
        rows.append(row)
    return rows


def study_html(folder) -> str:
    """The ``<section>`` of a study folder (:class:`~raums_gui.studies.output.StudyFolder`)."""
    s = folder.study
    spec = s.get("spec", {})
    v = s.get("variants", {})
    n = sum(1 for key in s.get("envelope", {}) if key.startswith("peak_tau"))
    head = (f'<p class="note">{escape(str(folder.path))} · {v.get("total", 0)} variants ({v.get("ok", 0)} ok, '
            f'{v.get("failed", 0)} failed) · {escape(spec.get("mode", ""))} mode · {escape(spec.get("problem", ""))} · '
            f'ran on {escape(str(s.get("ran_on", "")))} in {_f(s.get("wall_time_s"))} s</p>')
    body = head + "<h3>Varied</h3>" + _table(["path", "as", "given"], _vary_rows(spec), left=(0, 1, 2))
    body += "<h3>Envelope (worst ok variant, its number after #)</h3>"
    body += _table(["joint", *(FIGURE_TITLES[f] for f in FIGURES)], _envelope_rows(s.get("envelope", {}), n))
    dist = s.get("envelope", {}).get("min_distance")
    if dist is not None:
        body += f'<p class="note">least clearance {_f(dist["value"])} m in variant #{dist["variant"]}</p>'
    if folder.selection is not None:
        rows = [[r["joint"], escape(r["motor"]), escape(r["gear"]), _f(r["ratio"] or None), _f(r["mass"] or None),
                 *(_pct(float(r[f"{u}_used"])) if r[f"{u}_used"] else "—" for u in USED), escape(r["reason"])]
                for r in folder.selection]
        body += "<h3>Drives chosen from the catalog (fraction of each limit the worst variant uses)</h3>"
        body += _table(["joint", "motor", "gear", "G", "mass kg", *(u.replace("_", " ") for u in USED), "reason"],
                       rows, left=(1, 2, 12))
        masses = s.get("drive_masses")
        if masses:
            body += (f'<p class="note">re-selected with the chosen drives\' masses on their links: '
                     f'{masses["rounds"]} rounds, {"settled" if masses["converged"] else "not settled"}</p>')
    return f'<section id="study"><h2>Study</h2>{body}</section>'
