"""Small, dependency-free SVG charts for the reports (line charts and torque–speed scatter plots).

Each function returns one self-contained ``<svg>`` element as a string. Long series are decimated
(min/max per pixel column), so peaks survive and a report stays small.
"""
from __future__ import annotations

import itertools
import math
from html import escape

import numpy as np

PALETTE = ("#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22")
FONT = "font-family=\"Helvetica, Arial, sans-serif\""
_ids = itertools.count(1)


def nice_step(span: float, count: int = 5) -> float:
    if not span > 0 or not math.isfinite(span):
        return 1.0
    raw = span / max(count, 1)
    mag = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 2.5, 5, 10):
        if raw <= m * mag * (1 + 1e-9):
            return m * mag
    return 10 * mag


def nice_range(lo: float, hi: float, count: int = 5):
    """(lo, hi, step) widened to whole ticks."""
    if not (math.isfinite(lo) and math.isfinite(hi)):
        lo, hi = 0.0, 1.0
    if hi - lo <= 1e-12 * max(abs(lo), abs(hi), 1e-300):
        d = abs(lo) * 0.1 if lo else 1.0
        lo, hi = lo - d, hi + d
    step = nice_step(hi - lo, count)
    return math.floor(lo / step + 1e-9) * step, math.ceil(hi / step - 1e-9) * step, step


def fmt_tick(v: float, step: float) -> str:
    if v == 0 or abs(v) < step * 1e-9:
        return "0"
    a = max(abs(v), step)
    if a >= 1e5 or a < 1e-3:
        return f"{v:.3g}".replace("e+0", "e").replace("e-0", "e-").replace("e+", "e")
    decimals = max(0, -int(math.floor(math.log10(step) + 1e-9)))
    if step * 10**decimals % 1 > 1e-6:  # 2.5 steps
        decimals += 1
    return f"{v:.{decimals}f}"


def decimate(x, y, max_points: int = 1200):
    """Keep min and max of y per bucket (order preserved) when there are more than max_points:
    per bucket the first index of each as numpy's nanargmin / nanargmax give it (NaN read as
    +inf for the minimum and -inf for the maximum; a bucket of NaN only keeps its first sample)."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    if len(x) <= max_points:
        return x, y
    edges = np.unique(np.linspace(0, len(x), max_points // 2 + 1).astype(int))
    starts, sizes = edges[:-1], np.diff(edges)
    nan = np.isnan(y)
    where = np.arange(len(y))
    keep = [np.array([0, len(y) - 1])]
    for fill, extreme in ((np.inf, np.minimum), (-np.inf, np.maximum)):
        filled = np.where(nan, fill, y)
        value = np.repeat(extreme.reduceat(filled, starts), sizes)
        keep.append(np.minimum.reduceat(np.where(filled == value, where, len(y)), starts))
    idx = np.unique(np.concatenate(keep))
    return x[idx], y[idx]


def _svg_open(width, height, title) -> str:
    return (f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" '
            f'role="img" aria-label="{escape(title)}">')


class _Frame:
    """Plot-area geometry and data→pixel mapping."""

    def __init__(self, width, height, xr, yr, title, xlabel, ylabel, legend_rows):
        self.W, self.H = width, height
        self.left, self.right = 66, 14
        self.top = (26 if title else 10) + 16 * legend_rows
        self.bottom = 42 if xlabel else 26
        self.x0, self.x1, self.xs = nice_range(*xr)
        self.y0, self.y1, self.ys = nice_range(*yr)
        self.title, self.xlabel, self.ylabel = title, xlabel, ylabel

    @property
    def pw(self):
        return self.W - self.left - self.right

    @property
    def ph(self):
        return self.H - self.top - self.bottom

    def px(self, x):
        return self.left + (np.asarray(x, dtype=float) - self.x0) / (self.x1 - self.x0) * self.pw

    def py(self, y):
        return self.top + (self.y1 - np.asarray(y, dtype=float)) / (self.y1 - self.y0) * self.ph

    def begin(self) -> list[str]:
        """The chart's opening: the ``<svg>`` element, the axes, and a group clipped to the plot
        area (:meth:`end` closes it)."""
        cid = f"clip{next(_ids)}"
        return [_svg_open(self.W, self.H, self.title), *self.axes(),
                f'<clipPath id="{cid}"><rect x="{self.left}" y="{self.top}" width="{self.pw}" height="{self.ph}"/></clipPath>',
                f'<g clip-path="url(#{cid})">']

    def end(self, items, rows) -> list[str]:
        """Closes :meth:`begin`'s group, then the legend and the ``<svg>``."""
        return ["</g>", *_legend(self, items, rows), "</svg>"]

    def hline(self, y, color) -> str:
        """A dashed horizontal reference line (a limit) across the plot area."""
        Y = float(self.py(y))
        return (f'<line x1="{self.left}" y1="{Y:.1f}" x2="{self.left + self.pw}" y2="{Y:.1f}" stroke="{color}" '
                f'stroke-width="1.3" stroke-dasharray="5,3"/>')

    def axes(self, xticks: bool = True) -> list[str]:
        out = [f'<rect x="{self.left}" y="{self.top}" width="{self.pw}" height="{self.ph}" fill="#fff" stroke="#c8ccd2"/>']
        k = 0
        v = self.x0
        while xticks and v <= self.x1 + self.xs * 1e-9 and k < 40:
            X = float(self.px(v))
            out.append(f'<line x1="{X:.1f}" y1="{self.top}" x2="{X:.1f}" y2="{self.top + self.ph}" stroke="#eceef1"/>')
            out.append(f'<text x="{X:.1f}" y="{self.top + self.ph + 14}" font-size="10.5" fill="#4a4f57" '
                       f'text-anchor="middle" {FONT}>{escape(fmt_tick(v, self.xs))}</text>')
            v += self.xs
            k += 1
        k = 0
        v = self.y0
        while v <= self.y1 + self.ys * 1e-9 and k < 40:
            Y = float(self.py(v))
            color = "#b9bec6" if abs(v) < self.ys * 1e-9 else "#eceef1"
            out.append(f'<line x1="{self.left}" y1="{Y:.1f}" x2="{self.left + self.pw}" y2="{Y:.1f}" stroke="{color}"/>')
            out.append(f'<text x="{self.left - 6}" y="{Y + 3.5:.1f}" font-size="10.5" fill="#4a4f57" '
                       f'text-anchor="end" {FONT}>{escape(fmt_tick(v, self.ys))}</text>')
            v += self.ys
            k += 1
        if xticks and self.x0 < 0 < self.x1:
            X = float(self.px(0))
            out.append(f'<line x1="{X:.1f}" y1="{self.top}" x2="{X:.1f}" y2="{self.top + self.ph}" stroke="#b9bec6"/>')
        if self.title:
            out.append(f'<text x="{self.left}" y="17" font-size="12.5" font-weight="600" fill="#1d2430" {FONT}>'
                       f'{escape(self.title)}</text>')
        if self.xlabel:
            out.append(f'<text x="{self.left + self.pw / 2:.1f}" y="{self.H - 8}" font-size="11" fill="#4a4f57" '
                       f'text-anchor="middle" {FONT}>{escape(self.xlabel)}</text>')
        if self.ylabel:
            cy = self.top + self.ph / 2
            out.append(f'<text x="13" y="{cy:.1f}" font-size="11" fill="#4a4f57" text-anchor="middle" '
                       f'transform="rotate(-90 13 {cy:.1f})" {FONT}>{escape(self.ylabel)}</text>')
        return out


def _legend_layout(labels, width, left=66):
    """Rows of (label index, x offset) that fit the width."""
    rows, row, x = [], [], left
    for k, lab in enumerate(labels):
        w = 22 + 6.2 * len(lab) + 14
        if row and x + w > width - 10:
            rows.append(row)
            row, x = [], left
        row.append((k, x))
        x += w
    if row:
        rows.append(row)
    return rows


def _legend(frame, items, rows):
    out = []
    y0 = (26 if frame.title else 10) + 2
    for r, row in enumerate(rows):
        y = y0 + 16 * r
        for k, x in row:
            lab, color, dash, kind = items[k]
            if kind == "marker":
                out.append(f'<circle cx="{x + 8}" cy="{y + 5}" r="3" fill="{color}" fill-opacity="0.7"/>')
            elif kind == "area":
                out.append(f'<rect x="{x}" y="{y}" width="16" height="10" fill="{color}" fill-opacity="0.12" '
                           f'stroke="{color}" stroke-width="1.2"/>')
            else:
                d = f' stroke-dasharray="{dash}"' if dash else ""
                out.append(f'<line x1="{x}" y1="{y + 5}" x2="{x + 16}" y2="{y + 5}" stroke="{color}" stroke-width="2"{d}/>')
            out.append(f'<text x="{x + 21}" y="{y + 9}" font-size="10.5" fill="#30353d" {FONT}>{escape(lab)}</text>')
    return out


def _path(frame, x, y):
    """SVG path data, broken at NaNs."""
    X, Y = frame.px(x), frame.py(y)
    parts, pen = [], False
    for a, b in zip(X, Y):
        if not (np.isfinite(a) and np.isfinite(b)):
            pen = False
            continue
        parts.append(f"{'L' if pen else 'M'}{a:.1f},{b:.1f}")
        pen = True
    return "".join(parts)


def _finite_range(arrays, pad=0.04):
    vals = [np.asarray(a, dtype=float).ravel() for a in arrays if a is not None and np.size(a)]
    vals = [v[np.isfinite(v)] for v in vals]
    vals = [v for v in vals if v.size]
    if not vals:
        return 0.0, 1.0
    lo = min(float(v.min()) for v in vals)
    hi = max(float(v.max()) for v in vals)
    span = hi - lo
    a, b = lo - pad * span, hi + pad * span
    # keep one-signed data off the other side of zero
    return (0.0 if lo >= 0 > a else a), (0.0 if hi <= 0 < b else b)


def line_chart(series, *, title="", xlabel="", ylabel="", width=560, height=300, hlines=(), max_points=1200,
               legend=True, xrange=None, yrange=None) -> str:
    """Lines ``series``: dicts with ``label``, ``x``, ``y`` and optional ``color``, ``dash``,
    ``width``. ``hlines``: (y, label, color) horizontal reference lines (limits)."""
    items, data = [], []
    for k, s in enumerate(series):
        x, y = decimate(s["x"], s["y"], max_points)
        color = s.get("color") or PALETTE[k % len(PALETTE)]
        data.append((x, y, color, s.get("dash"), s.get("width", 1.6)))
        items.append((s.get("label", ""), color, s.get("dash"), "line"))
    for y, lab, color in hlines:
        items.append((lab, color, "5,3", "line"))
    labels = [i[0] for i in items] if legend else []
    rows = _legend_layout(labels, width) if labels else []
    xr = xrange or _finite_range([d[0] for d in data], pad=0.0)
    yr = yrange or _finite_range([d[1] for d in data] + [np.array([h[0] for h in hlines])])
    f = _Frame(width, height, xr, yr, title, xlabel, ylabel, len(rows))
    out = f.begin()
    out += [f.hline(y, color) for y, _lab, color in hlines]
    for x, y, color, dash, w in data:
        d = f' stroke-dasharray="{dash}"' if dash else ""
        out.append(f'<path d="{_path(f, x, y)}" fill="none" stroke="{color}" stroke-width="{w}" '
                   f'stroke-linejoin="round"{d}/>')
    out += f.end(items, rows)
    return "".join(out)


def torque_speed_chart(speed, torque, *, polygon=None, torque_limit=float("nan"), speed_limit=float("nan"),
                       title="", xlabel="speed", ylabel="torque", width=360, height=300, max_points=1500,
                       color=PALETTE[0], envelope_label="drive envelope", run_label="run") -> str:
    """The run's (speed, torque) samples as a trace with markers and the drive's envelope:
    ``polygon`` (k, 2) or, without one, dashed lines at ± the limits that exist."""
    x, y = decimate(speed, torque, max_points)
    extra = []
    if polygon is not None:
        extra += [polygon[:, 0], polygon[:, 1]]
    lim_x = [v for v in (speed_limit, -speed_limit) if np.isfinite(v)]
    lim_y = [v for v in (torque_limit, -torque_limit) if np.isfinite(v)]
    xr = _finite_range([x, np.array(lim_x)] + ([polygon[:, 0]] if polygon is not None else []), pad=0.08)
    yr = _finite_range([y, np.array(lim_y)] + ([polygon[:, 1]] if polygon is not None else []), pad=0.08)
    items = [(run_label, color, None, "marker")]
    if polygon is not None or lim_x or lim_y:
        items.append((envelope_label, "#2ca02c", None, "area" if polygon is not None else "line"))
    rows = _legend_layout([i[0] for i in items], width)
    f = _Frame(width, height, xr, yr, title, xlabel, ylabel, len(rows))
    out = f.begin()
    if polygon is not None:
        pts = " ".join(f"{a:.1f},{b:.1f}" for a, b in zip(f.px(polygon[:, 0]), f.py(polygon[:, 1])))
        out.append(f'<polygon points="{pts}" fill="#2ca02c" fill-opacity="0.08" stroke="#2ca02c" stroke-width="1.4"/>')
    else:
        out += [f.hline(v, "#2ca02c") for v in lim_y]
        for v in lim_x:
            X = float(f.px(v))
            out.append(f'<line x1="{X:.1f}" y1="{f.top}" x2="{X:.1f}" y2="{f.top + f.ph}" stroke="#2ca02c" '
                       f'stroke-width="1.3" stroke-dasharray="5,3"/>')
    out.append(f'<path d="{_path(f, x, y)}" fill="none" stroke="{color}" stroke-opacity="0.35" stroke-width="1"/>')
    step = max(1, len(x) // 300)
    X, Y = f.px(x[::step]), f.py(y[::step])
    out += [f'<circle cx="{a:.1f}" cy="{b:.1f}" r="1.8" fill="{color}" fill-opacity="0.6"/>'
            for a, b in zip(X, Y) if np.isfinite(a) and np.isfinite(b)]
    out += f.end(items, rows)
    return "".join(out)


def share_chart(categories, groups, *, title="", width=560, bar_height=18) -> str:
    """Horizontal 100 % stacked bars, one per category: ``groups`` list of (label, non-negative
    values per category, color or None); each bar shows the groups' shares of its total."""
    nc = len(categories)
    vals = np.array([np.asarray(g[1], dtype=float) for g in groups]).reshape(len(groups), nc)
    vals = np.where(np.isfinite(vals) & (vals > 0), vals, 0.0)
    items = [(g[0], g[2] or PALETTE[k % len(PALETTE)], None, "area") for k, g in enumerate(groups)]
    rows = _legend_layout([i[0] for i in items], width, left=110)
    top = (26 if title else 10) + 16 * len(rows) + 6
    left, right = 110, 14
    pw = width - left - right
    height = top + nc * (bar_height + 8) + 24
    out = [_svg_open(width, height, title)]
    if title:
        out.append(f'<text x="{left}" y="17" font-size="12.5" font-weight="600" fill="#1d2430" {FONT}>{escape(title)}</text>')
    for p in (0, 25, 50, 75, 100):
        X = left + pw * p / 100
        out.append(f'<line x1="{X:.1f}" y1="{top - 2}" x2="{X:.1f}" y2="{height - 20}" stroke="#eceef1"/>')
        out.append(f'<text x="{X:.1f}" y="{height - 7}" font-size="10.5" fill="#4a4f57" text-anchor="middle" {FONT}>{p} %</text>')
    for c in range(nc):
        y = top + c * (bar_height + 8)
        out.append(f'<text x="{left - 8}" y="{y + bar_height * 0.7:.1f}" font-size="11" fill="#30353d" text-anchor="end" '
                   f'{FONT}>{escape(str(categories[c]))}</text>')
        total = vals[:, c].sum()
        x = float(left)
        for g in range(len(groups)):
            w = pw * vals[g, c] / total if total > 0 else 0.0
            if w <= 0:
                continue
            out.append(f'<rect x="{x:.1f}" y="{y}" width="{w:.1f}" height="{bar_height}" fill="{items[g][1]}" fill-opacity="0.85">'
                       f'<title>{escape(items[g][0])}: {100 * vals[g, c] / total:.1f} %</title></rect>')
            if w > 34:
                out.append(f'<text x="{x + w / 2:.1f}" y="{y + bar_height * 0.7:.1f}" font-size="10" fill="#fff" '
                           f'text-anchor="middle" {FONT}>{100 * vals[g, c] / total:.0f} %</text>')
            x += w
    f = _Frame(width, height, (0, 1), (0, 1), title, "", "", len(rows))
    f.left = left
    out += _legend(f, items, rows)
    out.append("</svg>")
    return "".join(out)
