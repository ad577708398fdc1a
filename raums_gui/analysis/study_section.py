"""The study section of the engineering report (``raums report SCENE --study DIR``): what was
varied, how many variants ran and failed, the envelope per joint (the worst case over the ok
variants and which variant gave it) and, when the study chose drives, the selection table."""
from __future__ import annotations

import json
from html import escape

from ..studies.engine import FIGURES
from ..studies.output import USED, read_study
from .report import _f, _pct, _table
from .report_text import Words

FIGURE_TITLES = {"peak_tau": "peak |τ|", "rms_tau": "rms τ", "peak_qd": "peak |q̇|", "peak_qdd": "peak |q̈|",
                 "peak_power": "peak |τq̇|"}


def load_study_folder(path):
    """Read the study folder ``path`` (ValueError naming it when it is not a study folder)."""
    try:
        return read_study(path)
    except (OSError, ValueError, KeyError) as e:
        raise ValueError(f"{path}: not a study folder (raums study --out): {e}") from None


def _vary_rows(spec: dict, t: Words) -> list:
    rows = []
    for e in spec.get("vary", []):
        kind = next(k for k in ("values", "range", "uniform", "normal") if k in e)
        rows.append([f'<span class="mono">{escape(e["path"])}</span>', t(kind, context="vary"), escape(json.dumps(e[kind]))])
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


def study_html(folder, t: Words = None) -> str:
    """The ``<section>`` of a study folder (:class:`~raums_gui.studies.output.StudyFolder`), in
    ``t``'s language (English by default)."""
    t = t or Words()
    s = folder.study
    spec = s.get("spec", {})
    v = s.get("variants", {})
    n = sum(1 for key in s.get("envelope", {}) if key.startswith("peak_tau"))
    head = ('<p class="note">' + t("%1 · %2 (%3 ok, %4 failed) · %5 mode · %6 · ran on %7 in %8 s",
                                   escape(str(folder.path)), t.count(v.get("total", 0), "%n variant(s)"),
                                   v.get("ok", 0), v.get("failed", 0), escape(t(spec.get("mode", ""))),
                                   escape(t(spec.get("problem", ""))), escape(t(str(s.get("ran_on", "")))),
                                   _f(s.get("wall_time_s"))) + "</p>")
    body = head + f"<h3>{t('Varied')}</h3>" + _table([t("path"), t("as"), t("given")], _vary_rows(spec, t),
                                                     left=(0, 1, 2))
    body += f"<h3>{t('Envelope (worst ok variant, its number after #)')}</h3>"
    body += _table([t("joint"), *(t(FIGURE_TITLES[f]) for f in FIGURES)], _envelope_rows(s.get("envelope", {}), n))
    dist = s.get("envelope", {}).get("min_distance")
    if dist is not None:
        body += f'<p class="note">{t("least clearance %1 m in variant #%2", _f(dist["value"]), dist["variant"])}</p>'
    if folder.selection is not None:
        rows = [[r["joint"], escape(r["motor"]), escape(r["gear"]), _f(r["ratio"] or None), _f(r["mass"] or None),
                 *(_pct(float(r[f"{u}_used"])) if r[f"{u}_used"] else "—" for u in USED), escape(r["reason"])]
                for r in folder.selection]
        body += f"<h3>{t('Drives chosen from the catalog (fraction of each limit the worst variant uses)')}</h3>"
        body += _table([t("joint"), t("motor"), t("gear"), "G", t("mass %1", t.unit("kg")),
                        *(t(u.replace("_", " ")) for u in USED), t("reason")], rows, left=(1, 2, 12))
        masses = s.get("drive_masses")
        if masses:
            body += ('<p class="note">' + t("re-selected with the chosen drives' masses on their links: %1, %2",
                                            t.count(masses["rounds"], "%n round(s)"),
                                            t("settled") if masses["converged"] else t("not settled")) + "</p>")
    return f'<section id="study"><h2>{t("Study")}</h2>{body}</section>'
