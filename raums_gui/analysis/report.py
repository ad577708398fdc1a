"""The engineering report of a scene: drive sizing, torque terms, joint reactions, energy and
integrator quality, method cross-checks — as one self-contained HTML file (inline SVG charts)
and CSV tables.

:func:`build_report` computes everything (a :class:`Report`); :meth:`Report.write` writes
``report.html``, ``drive_sizing.csv``, ``results.csv`` (the sized run with the torque-term and
joint-reaction columns) and, when the scene has both a motion and a simulation,
``simulation.csv`` (the simulation with its energy-balance columns), each atomically. The page is
in English or Russian (``build_report(..., language="ru")``, :mod:`.report_text`); the CSV files
are always English.
"""
from __future__ import annotations

import datetime as _dt
import os
from dataclasses import dataclass, field
from html import escape
from typing import Optional

import numpy as np

from .. import __version__
from ..io.atomic import atomic_write_text
from ..model.validation import SceneError
from . import svg
from ._common import resolve, speed_unit, torque_unit
from .drives import DriveSizing, drive_sizing
from .energy import EnergyBalance, IntegratorComparison, add_energy_columns, compare_integrators, energy_balance
from .inner import CrossCheck, InnerWorkings, RoundTrip, inner_workings_at, method_cross_check_of, round_trip
from .reactions import JointReactions, add_reaction_columns
from .report_text import Words
from .terms import TERM_LABELS, TERM_NAMES, add_torque_term_columns
from ..problems.results import MOTION_LABELS

TERM_COLORS = {"inertial": "#1f77b4", "coupling": "#ff7f0e", "gravity": "#2ca02c", "friction": "#8c564b",
               "loads": "#9467bd", "rotor": "#17becf"}


#: the files a report writes into its folder
REPORT_FILES = ("results.csv", "drive_sizing.csv", "simulation.csv", "report.html")


@dataclass
class Report:
    """Everything the report shows (GUI views can show the same objects)."""

    scene_name: str
    scene_path: Optional[str]
    method: str
    n: int
    joint_names: tuple
    sized_problem: str  # the run the drives are sized on: "inverse-dynamics" or "forward-dynamics"
    results: object  # ResultTable of that run, with term and reaction columns
    terms: dict
    reactions: JointReactions
    sizing: DriveSizing
    cross_check: CrossCheck
    inner: Optional[InnerWorkings]
    inner_row: int
    round_trip: Optional[RoundTrip] = None
    round_trip_smooth: Optional[RoundTrip] = None  # without Coulomb friction (when the drives have some)
    simulation: object = None  # forward ResultTable (when the scene has a simulation)
    balance: Optional[EnergyBalance] = None
    comparison: Optional[IntegratorComparison] = None
    integrator: str = ""
    sim_dt: float = float("nan")
    warnings: list = field(default_factory=list)
    units: list = field(default_factory=list)  # (torque unit, speed unit) per joint
    created: str = ""
    study: object = None  # a studies.output.StudyFolder shown as the study section, or None
    language: str = "en"  # of the HTML page: "en" or "ru" (the CSV files stay English)

    @property
    def words(self) -> Words:
        """The page's messages in :attr:`language`."""
        return Words(self.language)

    def html(self) -> str:
        return render_html(self)

    def write(self, out_dir) -> list[str]:
        """Write the report's files into ``out_dir`` (created if missing); returns their paths."""
        os.makedirs(out_dir, exist_ok=True)
        results, sizing, simulation, html = (os.path.join(out_dir, name) for name in REPORT_FILES)
        paths = [results, sizing]
        self.results.write_csv(results)
        self.sizing.write_csv(sizing)
        if self.simulation is not None and self.simulation is not self.results:
            self.simulation.write_csv(simulation)
            paths.append(simulation)
        atomic_write_text(html, self.html())
        paths.append(html)
        return paths


def build_report(scene, method="lagrange-euler", compare=True, envelope="rectangle", on_progress=None,
                 should_cancel=None, language="en") -> Report:
    """Run the analyses on ``scene``: inverse dynamics along its motion (drive sizing, terms,
    reactions, cross-check, round trip) and, with a simulation, the forward run (energy balance,
    integrator comparison when ``compare``). Without a motion the drives are sized on the
    simulation. Raises SceneError when the scene has neither. ``should_cancel()`` is polled
    between the stages and inside the long ones (:class:`~raums_gui.problems.runner.Cancelled`).
    ``language``: of the HTML page, "en" or "ru" (a ValueError for another)."""
    from ..problems.runner import Cancelled, RunError, forward_dynamics_run, inverse_dynamics_run

    Words(language)  # a ValueError before any work

    def progress(msg):
        if should_cancel is not None and should_cancel():
            raise Cancelled(None)
        if on_progress is not None:
            on_progress(msg)

    if scene.motion is None and scene.simulation is None:
        raise SceneError("motion", "the report needs a motion (inverse dynamics) or a simulation (forward dynamics)",
                         scene.source_path)
    src = resolve(scene)
    model = src.model
    warnings: list[str] = []
    inverse = forward = None
    if scene.motion is not None:
        progress("inverse dynamics")
        inverse = inverse_dynamics_run(scene, method=method, should_cancel=should_cancel)
        warnings += [f"inverse dynamics: {w}" for w in inverse.warnings]
    balance = comparison = None
    if scene.simulation is not None:
        progress("forward dynamics")
        try:
            forward = forward_dynamics_run(scene, method=method, should_cancel=should_cancel)
        except RunError as e:
            forward = e.table
            warnings.append(f"forward dynamics: {e}")
        warnings += [f"forward dynamics: {w}" for w in forward.warnings]
        if forward is not None and forward.n_rows > 1:
            balance = energy_balance(forward, src)
            add_energy_columns(forward, balance)
            warnings += balance.warnings(scene.simulation.integrator, float(scene.simulation.dt))
        if compare:
            progress("integrator comparison")
            comparison = compare_integrators(scene, method=method, should_cancel=should_cancel)
    sized = inverse if inverse is not None else forward
    if sized is None or sized.n_rows == 0:
        raise SceneError("simulation", "the simulation produced no samples", scene.source_path)
    progress("torque terms and reactions")
    terms = add_torque_term_columns(sized, src, method=method, should_cancel=should_cancel)
    reactions = add_reaction_columns(sized, src, should_cancel=should_cancel)
    sizing = drive_sizing(src, sized, envelope=envelope)
    warnings += [f"drive sizing: {f}" for f in sizing.failures()]
    progress("cross-check")
    cross = method_cross_check_of(sized, src, should_cancel=should_cancel)
    rt = rt_smooth = None
    if inverse is not None:
        progress("round trip")
        rt = round_trip(scene, method=method, should_cancel=should_cancel)
        if rt.status != "complete":
            warnings.append(f"round trip: {rt.message}")
        if np.any(model.coulomb_friction != 0):
            rt_smooth = round_trip(scene, method=method, coulomb=False, should_cancel=should_cancel)
    tau = np.abs(sized.block("tau", model.n))
    peak = tau.max(axis=0)
    # the most loaded instant: largest Σᵢ |τᵢ| / max|τᵢ| (each drive against its own peak)
    row = int(np.argmax((tau / np.where(peak > 0, peak, 1.0)).sum(axis=1)))
    inner = inner_workings_at(sized, row, src)
    return Report(
        scene_name=scene.name, scene_path=scene.source_path, method=method, n=model.n, joint_names=model.link_names,
        sized_problem=sized.problem, results=sized, terms=terms, reactions=reactions, sizing=sizing, cross_check=cross,
        inner=inner, inner_row=row, round_trip=rt, round_trip_smooth=rt_smooth, simulation=forward, balance=balance, comparison=comparison,
        integrator=scene.simulation.integrator if scene.simulation else "",
        sim_dt=float(scene.simulation.dt) if scene.simulation else float("nan"), warnings=warnings,
        units=[(torque_unit(model, j), speed_unit(model, j)) for j in range(model.n)],
        created=_dt.datetime.now().strftime("%Y-%m-%d %H:%M"), language=language)


# --------------------------------------------------------------------------- HTML


def _f(v, digits=4) -> str:
    if v is None:
        return "—"
    try:
        v = float(v)
    except (TypeError, ValueError):
        return escape(str(v))
    if not np.isfinite(v):
        return "—"
    if v == 0:
        return "0"
    a = abs(v)
    if a >= 1e6 or a < 1e-3:
        m, e = f"{v:.{digits - 1}e}".split("e")
        return f"{m}·10<sup>{int(e)}</sup>"
    return f"{v:.{digits}g}" if a < 10 ** digits else f"{v:.0f}"


def _clean(v: float, scale: float) -> float:
    """0 for a value that is rounding noise beside ``scale``."""
    return 0.0 if abs(v) <= 1e-12 * scale else v


def _dn(a, scale: float):
    """``a`` with rounding noise (|a| ≤ 1e-12·scale) set to 0, for display."""
    a = np.asarray(a, dtype=float)
    return np.where(np.abs(a) <= 1e-12 * scale, 0.0, a)


def _vec(v) -> str:
    return escape("[" + ", ".join(f"{x:.4g}" for x in np.round(np.asarray(v, dtype=float), 12) + 0.0) + "]")


def _source(src: str, t) -> str:
    short = {"drive torque_limit": t("drive"), "drive velocity_limit": t("drive"), "joint limits.effort": "URDF",
             "joint limits.velocity": "URDF"}
    if not src:
        return ""
    txt = " = ".join(short.get(x, x) for x in src.split(" & "))
    return f' <span class="src">{escape(txt)}</span>'


def _pct(v) -> str:
    if v is None or not np.isfinite(v):
        return "—"
    return f"{100 * v:.1f} %"


def _badge(ok, t) -> str:
    if ok is None:
        return f'<span class="badge na">{t("no limit")}</span>'
    return f'<span class="badge pass">{t("pass")}</span>' if ok else f'<span class="badge fail">{t("fail")}</span>'


def _table(head, rows, cls="", left=(0,)) -> str:
    """An HTML table; the columns ``left`` are left-aligned (numbers right-aligned)."""
    def cell(tag, k, c):
        return f'<{tag} class="l">{c}</{tag}>' if k in left else f"<{tag}>{c}</{tag}>"

    h = "".join(cell("th", k, c) for k, c in enumerate(head))
    body = "".join("<tr>" + "".join(cell("td", k, c) for k, c in enumerate(r)) + "</tr>" for r in rows)
    return f'<table class="{cls}"><thead><tr>{h}</tr></thead><tbody>{body}</tbody></table>'


_CSS = """
*{box-sizing:border-box}
body{margin:0;background:#f3f4f6;color:#1d2430;font:14px/1.45 Helvetica,Arial,sans-serif}
header{background:#1d2a3a;color:#fff;padding:22px 0 18px}
.wrap{max-width:1160px;margin:0 auto;padding:0 24px}
header h1{margin:0 0 4px;font-size:23px;font-weight:600;letter-spacing:.2px}
header .sub{color:#b9c4d2;font-size:13px}
nav{background:#fff;border-bottom:1px solid #dde1e6}
nav a{display:inline-block;padding:9px 12px;color:#33506f;text-decoration:none;font-size:13px}
nav a:hover{background:#eef2f7}
section{background:#fff;border:1px solid #dde1e6;border-radius:6px;margin:18px 0;padding:16px 20px}
h2{font-size:17px;margin:0 0 10px;color:#1d2a3a;border-bottom:2px solid #e6e9ee;padding-bottom:6px}
h3{font-size:14px;margin:16px 0 6px;color:#33404f}
p.note{color:#5a6472;font-size:12.5px;margin:6px 0}
.cards{display:grid;grid-template-columns:repeat(auto-fit,minmax(200px,1fr));gap:12px;margin:18px 0 0}
.card{background:#fff;border:1px solid #dde1e6;border-radius:6px;padding:12px 14px}
.card .k{font-size:11.5px;text-transform:uppercase;letter-spacing:.5px;color:#6b7685}
.card .v{font-size:20px;font-weight:600;margin-top:3px}
.card .d{font-size:12px;color:#5a6472}
.card.good{border-left:4px solid #2e9d57}.card.bad{border-left:4px solid #d03b3b}.card.neutral{border-left:4px solid #8a94a3}
.card.warn{border-left:4px solid #e0a100}
table{border-collapse:collapse;width:100%;font-size:12.5px;margin:6px 0 4px}
th{background:#f0f2f5;text-align:right;padding:6px 7px;border-bottom:1px solid #d5dae0;font-weight:600;color:#33404f;white-space:nowrap}
td{text-align:right;padding:5px 7px;border-bottom:1px solid #eceef1;white-space:nowrap}
th:first-child,td:first-child,th.l,td.l{text-align:left}
tbody tr:nth-child(even){background:#fafbfc}
table.compact td,table.compact th{padding:4px 6px}
.badge{display:inline-block;padding:1px 8px;border-radius:10px;font-size:11.5px;font-weight:600}
.badge.pass{background:#dff3e6;color:#1c7a41}.badge.fail{background:#fbe1e1;color:#b42323}.badge.na{background:#eceef1;color:#6b7685}
.warnings{background:#fff8e5;border:1px solid #f0d48a;border-radius:6px;padding:10px 16px;margin:18px 0}
.warnings h2{border:none;margin:0 0 4px;padding:0;font-size:15px;color:#7a5a00}
.warnings li{margin:2px 0}
.grid2{display:grid;grid-template-columns:repeat(2,1fr);gap:10px}
.grid3{display:grid;grid-template-columns:repeat(3,1fr);gap:8px}
.grid2 svg,.grid3 svg{width:100%;height:auto}
.full svg{width:100%;height:auto}
pre{background:#f6f7f9;border:1px solid #e1e4e8;border-radius:4px;padding:10px;font-size:12px;overflow:auto;line-height:1.35}
details summary{cursor:pointer;color:#33506f;font-size:13px;margin:8px 0}
footer{color:#7a8492;font-size:12px;padding:8px 0 30px}
.src{color:#7a8492;font-size:11px}
.mono{font-family:Menlo,Consolas,monospace}
@media print{nav{display:none}section{break-inside:avoid}}
"""


def _summary_cards(r: Report) -> str:
    t, u = r.words, r.words.unit
    cards = []
    ok = r.sizing.ok
    fails = sum(1 for j in r.sizing.joints if j.ok is False)
    limited = sum(1 for j in r.sizing.joints if j.ok is not None)
    if ok is None:
        cards.append(("neutral", t("Drive check"), t("no limits"), t("no torque or speed limits are given")))
    else:
        cards.append(("good" if ok else "bad", t("Drive check"), t("all pass") if ok else t("%1 of %2 fail", fails, limited),
                      t("%1 of %2 joints have limits", limited, r.n)))
    limited_t = [x for x in r.sizing.joints if np.isfinite(x.torque_margin)]
    j = min(limited_t, key=lambda x: x.torque_margin) if limited_t else None
    if j is not None:
        cards.append(("bad" if j.torque_margin < 0 else "warn" if j.torque_margin < 0.2 else "good",
                      t("Least torque margin"), _pct(j.torque_margin),
                      t("joint %1 (%2): %3 of %4 %5", j.joint, escape(j.name), _f(j.peak_torque), _f(j.torque_limit),
                        u(j.torque_unit))))
    else:
        jm = max(r.sizing.joints, key=lambda x: x.peak_torque)
        cards.append(("neutral", t("Largest peak torque"), f"{_f(jm.peak_torque)} {u(jm.torque_unit)}",
                      t("joint %1 (%2)", jm.joint, escape(jm.name))))
    cards.append(("neutral", t("Peak total power"), f"{_f(r.sizing.peak_total_power)} {u('W')}",
                  t("energy ∫|p|dt %1 J over %2 s", _f(r.sizing.energy_total_abs), _f(r.sizing.duration))))
    c = r.cross_check
    cards.append(("good" if c.max_rel < 1e-9 else "bad", t("Lagrange–Euler vs Newton–Euler"), f"{_f(c.max_abs, 2)}",
                  t("max |Δτ| (relative %1)", _f(c.max_rel, 2))))
    if r.round_trip is not None:
        rt = r.round_trip
        detail = t("max |q_sim − q_motion|, joint %1, dt = %2 s", rt.joint, f"{rt.dt:g}")
        if r.round_trip_smooth is not None:
            detail += t("; %1 without Coulomb friction", _f(r.round_trip_smooth.max_error, 2))
        cards.append(("good" if rt.status == "complete" and rt.max_error < 1e-3 else "warn", t("Round trip (RK4)"),
                      f"{_f(rt.max_error, 3)}", detail))
    if r.balance is not None:
        b = r.balance
        cards.append(("good" if b.verdict == "balanced" else "bad", t("Energy balance"), t(b.verdict),
                      t("%1, dt = %2 s: relative residual %3", escape(r.integrator), f"{r.sim_dt:g}",
                        _f(b.relative_residual, 2))))
    return '<div class="cards">' + "".join(
        f'<div class="card {k}"><div class="k">{title}</div><div class="v">{v}</div><div class="d">{d}</div></div>'
        for k, title, v, d in cards) + "</div>"


def _sizing_section(r: Report) -> str:
    t, u = r.words, r.words.unit
    s = r.sizing
    T = max((j.peak_torque for j in s.joints), default=0.0)
    W = max((j.peak_speed for j in s.joints), default=0.0)
    P = T * W
    E = P * s.duration

    def ft(v):
        return _f(_clean(v, T))

    rows = []
    for j in s.joints:
        rows.append([
            f"{j.joint}", f'{escape(j.name)}', ft(j.peak_torque), ft(j.rms_torque),
            _f(j.torque_limit) + _source(j.torque_limit_source, t), _pct(j.torque_margin), _badge(j.torque_ok, t),
            _f(_clean(j.peak_speed, W)), _f(j.speed_limit) + _source(j.speed_limit_source, t), _pct(j.speed_margin),
            _badge(j.speed_ok, t), u(j.torque_unit) + ", " + u(j.speed_unit)])
    head = [t("Joint"), t("Link"), t("Peak |τ|"), t("RMS τ"), t("Limit"), t("Margin"), t("Torque"), t("Peak |q̇|"),
            t("Limit"), t("Margin"), t("Speed"), t("Units")]
    t1 = _table(head, rows, left=(0, 1))
    rows2 = []
    for j in s.joints:
        aG = abs(j.gear_ratio) or 1.0
        wm = _clean(j.motor_peak_speed, W * aG)
        rows2.append([f"{j.joint}", _f(j.gear_ratio), _f(_clean(j.motor_peak_torque, T / aG)),
                      _f(_clean(j.motor_rms_torque, T / aG)), _f(j.motor_torque_limit), _f(wm),
                      _f(wm * 60 / (2 * np.pi)), _f(j.motor_speed_limit), _f(_clean(j.peak_power, P)),
                      _f(_clean(j.peak_regen_power, P)), _f(_clean(j.mean_power, P)),
                      _f(_clean(j.energy_abs, E)), _f(_clean(j.energy_net, E)),
                      _f(j.envelope_utilization, 3), _badge(j.envelope_ok, t)])
    head2 = [t("Joint"), t("Gear G"), t("Peak |τ<sub>m</sub>|"), t("RMS τ<sub>m</sub>"), t("Limit τ<sub>m</sub>"),
             t("Peak |ω<sub>m</sub>|"), t("(rpm)"), t("Limit ω<sub>m</sub>"), t("Peak power %1", u("W")),
             t("Peak regen %1", u("W")), t("Mean power %1", u("W")), f"∫|p|dt {u('J')}", f"∫p dt {u('J')}",
             t("Envelope use"), t("Envelope")]
    t2 = _table(head2, rows2, "compact")
    run = t("inverse dynamics along the motion") if r.sized_problem == "inverse-dynamics" else t("the forward simulation")
    use = "max(|τ|/τ_max, |q̇|/q̇_max)" if s.envelope == "rectangle" else "|τ|/τ_max + |q̇|/q̇_max"
    return (f'<section id="sizing"><h2>{t("Drive sizing")}</h2><p class="note">'
            + t("Sized on %1 (%2, %3 s, method %4). Link side = at the joint. Limits: the drive's torque/velocity "
                "limits and the joint's URDF effort/velocity limits, the smaller where both are given. "
                "Margin = 1 − peak / limit.", run, t.count(r.results.n_rows, "%n sample(s)"), _f(s.duration),
                escape(t(r.method)))
            + f'</p>{t1}<h3>{t("Motor side and power")}</h3><p class="note">'
            + t("Motor torque τ<sub>m</sub> = τ / G and speed ω<sub>m</sub> = G·q̇ through an ideal gear (rotor inertia "
                "already in τ; N·m and rad/s). Power p = τ·q̇: peak motoring, peak braking (regenerative), mean of the "
                "positive part over the run. Envelope use: largest %1 (%2); ≤ 1 fits.", use,
                t("%1 envelope", t(s.envelope)))
            + f'</p>{t2}</section>')


def _motion_section(r: Report) -> str:
    """The share of the run's samples in each character of motion, per joint (the result table's
    ``motion1..motionn``)."""
    t = r.words
    rows = []
    for j in range(r.n):
        name = f"motion{j + 1}"
        if name not in r.results.column_names:
            return ""
        codes = r.results.column(name)
        shares = [float(np.mean(codes == k)) if len(codes) else float("nan") for k in range(len(MOTION_LABELS))]
        rows.append([f"{j + 1}", escape(r.joint_names[j])] + [_pct(v) if v > 0 else "—" for v in shares])
    tab = _table([t("Joint"), t("Link")] + [t(label) for label in MOTION_LABELS], rows, "compact", left=(0, 1))
    return (f'<section id="motion"><h2>{t("Character of motion")}</h2><p class="note">'
            + t("The share of the run's samples in which each link is at rest, accelerates (q̇·q̈ &gt; 0), "
                "decelerates, moves uniformly, stands at a joint limit or is blocked by a contact (the columns "
                "motion1…motion%1 of results.csv).", r.n)
            + f"</p>{tab}</section>")


def _torque_speed_section(r: Report) -> str:
    t, u = r.words, r.words.unit
    charts = []
    T = max((j.peak_torque for j in r.sizing.joints), default=0.0)
    W = max((j.peak_speed for j in r.sizing.joints), default=0.0)
    for ts, j in zip(r.sizing.torque_speed, r.sizing.joints):
        charts.append(svg.torque_speed_chart(
            _dn(ts.speed, W), _dn(ts.torque, T), polygon=ts.polygon, torque_limit=ts.torque_limit, speed_limit=ts.speed_limit,
            title=t("Joint %1 — %2", j.joint, j.name), xlabel=f"q̇ [{u(j.speed_unit)}]", ylabel=f"τ [{u(j.torque_unit)}]",
            envelope_label=t("%1 envelope", t(r.sizing.envelope)), run_label=t("run")))
    return (f'<section id="torque-speed"><h2>{t("Torque–speed operating points")}</h2><p class="note">'
            + t("Every sample of the run (link side) and the drive's limit envelope; all four quadrants "
                "(τ·q̇ &lt; 0: the drive brakes).")
            + f'</p><div class="grid3">{"".join(charts)}</div></section>')


def _terms_section(r: Report) -> str:
    t, u = r.words, r.words.unit
    time = r.results.column("t")
    tau = r.results.block("tau", r.n)
    T = float(np.max(np.abs(tau), initial=0.0))
    terms = {k: _dn(v, T) for k, v in r.terms.items()}
    tau = _dn(tau, T)
    charts = []
    for j in range(r.n):
        series = [{"label": t(k), "x": time, "y": terms[k][:, j], "color": TERM_COLORS[k], "width": 1.3}
                  for k in TERM_NAMES if np.any(terms[k][:, j] != 0)]
        series.append({"label": t("τ total"), "x": time, "y": tau[:, j], "color": "#1d2430", "width": 2.2})
        charts.append(svg.line_chart(series, title=t("Joint %1 — %2", j + 1, r.joint_names[j]), xlabel=t.time_axis(),
                                     ylabel=f"τ [{u(r.units[j][0])}]", width=540, height=270))
    rms = {k: np.sqrt(np.mean(v**2, axis=0)) if len(v) else np.zeros(r.n) for k, v in terms.items()}
    share = svg.share_chart([t("joint %1", j + 1) for j in range(r.n)],
                            [(t(TERM_LABELS[k]), rms[k], TERM_COLORS[k]) for k in TERM_NAMES],
                            title=t("Share of each term (RMS over the run)"), width=1080)
    peak_rows = []
    for j in range(r.n):
        peak_rows.append([f"{j + 1}", f'{escape(r.joint_names[j])}']
                         + [_f(np.max(np.abs(terms[k][:, j]))) for k in TERM_NAMES]
                         + [_f(np.max(np.abs(tau[:, j]))), u(r.units[j][0])])
    tab = _table([t("Joint"), t("Link")] + [t(TERM_LABELS[k]) for k in TERM_NAMES] + ["τ", t("Unit")],
                 peak_rows, "compact", left=(0, 1))
    return (f'<section id="terms"><h2>{t("Torque terms")}</h2><p class="note">'
            + t("τ = D·q̈ + h + c + friction − JᵀF + G²J<sub>m</sub>q̈ (the paper's eq. (2) plus the drive and the loads); "
                "the terms sum to τ exactly. Peak |term| per joint:")
            + f'</p>{tab}<div class="full">{share}</div><div class="grid2">{"".join(charts)}</div></section>')


def _reactions_section(r: Report) -> str:
    t, u = r.words, r.words.unit
    rx = r.reactions
    b = rx.bearing_loads()
    time = rx.t
    Fs = float(np.max(b["force_magnitude"], initial=0.0))
    Ms = float(np.max(b["moment_magnitude"], initial=0.0))
    b = {k: _dn(v, Ms if ("moment" in k or k == "torsion") else Fs) for k, v in b.items()}
    rows = []
    for p, jt in zip(rx.peaks(), rx.joint_type):
        j = p["joint"]

        def ff(k, scale):
            return _f(_clean(p[k], scale))

        rows.append([f"{j}", f'{escape(r.joint_names[j - 1])}',
                     ff("force_magnitude", Fs), ff("axial_force", Fs) if jt == 0 else "—", ff("radial_force", Fs),
                     ff("moment_magnitude", Ms), ff("bending_moment", Ms), ff("torsion", Ms) if jt != 0 else "—"])
    n, nm = u("N"), u("N·m")
    tab = _table([t("Joint"), t("Link"), t("Peak |F| %1", n), t("Axial |F<sub>z</sub>| %1", n), t("Radial %1", n),
                  t("Peak |M| %1", nm), t("Bending %1", nm), t("Torsion %1", nm)], rows, "compact", left=(0, 1))

    def chart(series, title, ylabel):
        return svg.line_chart(series, title=title, xlabel=t.time_axis(), ylabel=ylabel, width=540, height=270)

    force = chart([{"label": t("joint %1", j + 1), "x": time, "y": b["radial_force"][:, j]} for j in range(r.n)],
                  t("Radial (bearing) force"), n)
    bend = chart([{"label": t("joint %1", j + 1), "x": time, "y": b["bending_moment"][:, j]} for j in range(r.n)],
                 t("Bending moment on the bearing"), nm)
    w = rx.wrench_world()[:, 0, :]
    w = np.concatenate([_dn(w[:, :3], Fs), _dn(w[:, 3:], Ms)], axis=1)
    base_f = chart([{"label": c, "x": time, "y": w[:, k]} for k, c in enumerate(("Fx", "Fy", "Fz"))],
                   t("Base reaction force (joint 1, world axes)"), n)
    base_m = chart([{"label": c, "x": time, "y": w[:, k + 3]} for k, c in enumerate(("Mx", "My", "Mz"))],
                   t("Base reaction moment (about the joint-1 origin)"), nm)
    return (f'<section id="reactions"><h2>{t("Joint reactions")}</h2><p class="note">'
            + t("The wrench link i−1 exerts on link i at the joint-i origin (rigid links, gravity and loads included; "
                "drive friction and rotor inertia stay inside the drive). In the joint frame z is the joint axis: for a "
                "revolute joint M<sub>z</sub> is the drive's share, F<sub>z</sub> the axial and F<sub>x,y</sub> the "
                "radial bearing load, M<sub>x,y</sub> the bending moment. Columns Fx1…Mz%1 (joint frames) and "
                "Fx1_world… in results.csv.", r.n)
            + f'</p>{tab}<div class="grid2">{force}{bend}{base_f}{base_m}</div></section>')


def _energy_charts(r: Report) -> list:
    """The energy section's charts: along the motion, the forward run's balance, its residual and the
    residual by integrator (those the report has the runs for)."""
    t, J = r.words, r.words.unit("J")
    out = []

    def chart(series, title):
        return svg.line_chart(series, title=title, xlabel=t.time_axis(), ylabel=J, width=540, height=270)

    inv = r.results if r.sized_problem == "inverse-dynamics" else None
    if inv is not None:
        time = inv.column("t")
        out.append(chart([{"label": t("kinetic"), "x": time, "y": inv.column("kinetic_energy")},
                          {"label": t("potential"), "x": time, "y": inv.column("potential_energy")},
                          {"label": t("total"), "x": time, "y": inv.column("total_energy"), "color": "#1d2430",
                           "width": 2}], t("Energy along the motion (inverse dynamics)")))
    b = r.balance
    if b is None:
        return out
    out.append(chart(
        [{"label": "E − E(0)", "x": b.t, "y": b.total - b.total[0], "color": "#1d2430", "width": 2},
         {"label": t("∫(q̇·τ − friction + loads) dt"), "x": b.t, "y": b.work, "color": "#2ca02c", "dash": "6,3",
          "width": 2},
         {"label": t("kinetic"), "x": b.t, "y": b.kinetic, "color": "#1f77b4", "width": 1.2}],
        t("Forward simulation (%1, dt = %2 s)", r.integrator, f"{r.sim_dt:g}")))
    out.append(chart([{"label": t("residual"), "x": b.t, "y": b.residual, "color": "#d62728", "width": 1.8}],
                     t("Energy residual E − E(0) − ∫(q̇·τ − P_friction + P_loads) dt")))
    c = r.comparison
    if c is not None:
        ok = [x for x in c.runs if x.table is not None and x.table.n_rows > 1 and x.balance is not None]
        out.append(chart([{"label": t.run_label(x.label), "x": x.balance.t, "y": x.balance.residual} for x in ok],
                         t("Energy residual by integrator and step")))
    return out


def _energy_section(r: Report) -> str:
    t, J = r.words, r.words.unit("J")
    parts = [f'<section id="energy"><h2>{t("Energy and integrator quality")}</h2>',
             '<div class="grid2">' + "".join(_energy_charts(r)) + "</div>"]
    b = r.balance
    if b is None:
        parts.append(f'<p class="note">{t("The scene has no simulation: no forward run to check.")}</p></section>')
        return "".join(parts)
    c = r.comparison
    parts.append('<p class="note">' + t(
        "Residual = E(t) − E(0) − ∫₀ᵗ(q̇·τ − P<sub>friction</sub> + P<sub>loads</sub>)dt (trapezoid rule); zero for "
        "exact dynamics. Largest |residual| %1 J = %2 of the energy scale %3 J: <b>%4</b>.",
        _f(b.max_abs_residual), _f(b.relative_residual, 2), _f(b.scale), escape(t(b.verdict))) + "</p>")
    if c is not None:
        rows = []
        for s in c.summary():
            rows.append([escape(t.run_label(s["label"])) + (t(" (reference)") if s["label"] == c.reference else ""),
                         escape(t(s["status"])), str(s["samples"]), _f(s["max_dq"], 3),
                         str(s["max_dq_joint"] or "—"), _f(s["final_residual"], 3), _f(s["max_abs_residual"], 3),
                         _f(s["relative_residual"], 2), escape(t(s["verdict"])), f'{s["seconds"] * 1e3:.0f}'])
        parts.append(f"<h3>{t('Integrator comparison')}</h3>" + _table(
            [t("Run"), t("Status"), t("Samples"), t("max |Δq| vs reference"), t("at joint"), t("Final residual %1", J),
             t("Max |residual| %1", J), t("Relative"), t("Verdict"), t("Time %1", t.unit("ms"))], rows, "compact",
            left=(0, 1, 8)))
        parts.append('<p class="note">' + t("Δq: rad (m for prismatic joints), the reference interpolated onto each "
                                            "run's samples. \"euler\" is the seed paper's explicit scheme (8)–(9).")
                     + "</p>")
    parts.append("</section>")
    return "".join(parts)


def _verification_section(r: Report) -> str:
    t = r.words
    c = r.cross_check
    rows = [[t("Lagrange–Euler vs Newton–Euler, max |Δτ|"), f"{_f(c.max_abs, 3)}",
             t("joint %1 at t = %2 s; relative %3", c.joint, _f(c.t), _f(c.max_rel, 2))],
            [t("Lagrange–Euler vs Newton–Euler, max |ΔD|"), f"{_f(c.max_abs_mass, 3)} {t.unit('kg·m²')}",
             t("mass matrices")]]
    if r.round_trip is not None:
        rt = r.round_trip
        rows.append([t("Round trip: motion → τ → RK4 simulation, max |Δq|"), _f(rt.max_error, 3),
                     t("joint %1 at t = %2 s, dt = %3 s (%4)", rt.joint, _f(rt.t_max), f"{rt.dt:g}",
                       escape(t(rt.status)))])
        rs = r.round_trip_smooth
        if rs is not None:
            rows.append([t("Round trip without Coulomb friction, max |Δq|"), _f(rs.max_error, 3),
                         t("joint %1: the rest of the error is friction switching at q̇ = 0 (open-loop replay)",
                           rs.joint)])
    tab = _table([t("Check"), t("Value"), t("Where")], rows, left=(0, 2))
    inner = ""
    if r.inner is not None:
        iw = r.inner
        inner = (f'<h3>{t("Lagrange–Euler matrices at the most loaded sample (row %1, t = %2 s)", r.inner_row, _f(iw.t))}'
                 f'</h3><p class="note">q = {_vec(iw.q)}, q̇ = {_vec(iw.qd)}, q̈ = {_vec(iw.qdd)} '
                 + t("(the sample with the largest Σᵢ |τᵢ| / max|τᵢ|)") + '</p><p class="note">'
                 + t("τ here is the rigid-body τ of the paper's eq. (2); the drive terms and the loads come on top of "
                     "it in the result table.")
                 + f'</p><pre>{escape(iw.text(["D", "h", "c", "tau"], precision=5))}</pre>'
                 f'<details><summary>{t("All matrices (⁰Aᵢ, Uᵢⱼ, Jⱼ) as text")}</summary><pre>'
                 f'{escape(iw.text(["A0", "U", "J"], precision=5))}</pre></details>'
                 f'<details><summary>{t("LaTeX (bmatrix) for copying")}</summary><pre class="mono">'
                 f'{escape(iw.latex(["D", "h", "c", "tau"], precision=5))}</pre></details>')
    return f'<section id="verification"><h2>{t("Verification and inner workings")}</h2>{tab}{inner}</section>'


def _conventions(t) -> str:
    return (f'<section id="conventions"><h2>{t("Conventions")}</h2><p class="note">'
            + t("SI units: N·m and rad/s for revolute joints, N and m/s for prismatic joints; power W, energy J. τ is the "
                "generalized force the drive delivers at the joint (rigid body + rotor inertia G²J<sub>m</sub>q̈ + "
                "viscous and Coulomb friction − the loads' JᵀF). Motor side through an ideal gear: τ<sub>m</sub> = τ/G, "
                "ω<sub>m</sub> = G·q̇. RMS and energies by the trapezoid rule over the samples; mean power is the time "
                "average of the positive (motoring) part of τ·q̇. Joint reactions: the wrench of link i−1 on link i "
                "about the joint-i origin, in the joint frame (z = axis) and in world axes. The paper's \"direct "
                "problem\" is inverse dynamics, its \"inverse problem\" forward dynamics.")
            + "</p></section>")


def _study_section(r: Report) -> str:
    if r.study is None:
        return ""
    from .study_section import study_html

    return study_html(r.study, r.words)


def render_html(r: Report) -> str:
    """The self-contained HTML page of a report (in ``r.language``)."""
    t = r.words
    title = t("Engineering analysis — %1", r.scene_name)
    sized = (t("inverse dynamics (RAUMS: direct problem)") if r.sized_problem == "inverse-dynamics"
             else t("forward dynamics (RAUMS: inverse problem)"))
    sub = t("%1 · %2 · method %3 · sized on %4", escape(r.scene_path or ""), t.count(r.n, "%n joint(s)"),
            escape(t(r.method)), sized)
    warn = ""
    if r.warnings:
        warn = (f'<div class="warnings"><h2>{t("Warnings")}</h2><ul>'
                + "".join(f"<li>{escape(w)}</li>" for w in r.warnings) + "</ul></div>")
    nav = "".join(f'<a href="#{a}">{t(b)}</a>' for a, b in (
        ("sizing", "Drive sizing"), ("motion", "Motion"), ("torque-speed", "Torque–speed"), ("terms", "Torque terms"),
        ("reactions", "Joint reactions"), ("energy", "Energy"), ("verification", "Verification"),
        ("conventions", "Conventions"), *((("study", "Study"),) if r.study is not None else ())))
    body = (_summary_cards(r) + warn + _sizing_section(r) + _motion_section(r) + _torque_speed_section(r)
            + _terms_section(r)
            + _reactions_section(r) + _energy_section(r) + _verification_section(r) + _study_section(r)
            + _conventions(t))
    files = "report.html, drive_sizing.csv, results.csv" + (
        ", simulation.csv" if r.simulation is not None and r.simulation is not r.results else "")
    footer = t("RAUMS (raums_gui %1) · generated %2 · files: %3", escape(__version__), escape(r.created), files)
    return (f'<!DOCTYPE html><html lang="{r.language}"><head><meta charset="utf-8"><title>{escape(title)}</title>'
            f'<meta name="viewport" content="width=device-width, initial-scale=1"><style>{_CSS}</style></head><body>'
            f'<header><div class="wrap"><h1>{escape(title)}</h1><div class="sub">{sub}</div></div></header>'
            f'<nav><div class="wrap">{nav}</div></nav><div class="wrap">{body}'
            f'<footer>{footer}</footer></div></body></html>')
