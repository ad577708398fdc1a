"""Plots to files: one PNG image or one SVG drawing of one or several pyqtgraph plots stacked top
to bottom — the results plot's graphs and the analysis views' plots alike.

A plot is a ``pg.PlotWidget`` (the results plot) or a ``pg.GraphicsLayoutWidget`` with a
``getPlotItem()`` (:class:`~raums_gui.app.analysis.base.AnalysisPlot`, legend in a row of its
own). Each is laid out for the file as on the screen but at least :data:`EXPORT_MIN_SIZE`, legend
scaled with the rest, and put back as it was afterwards.

SVG: pyqtgraph writes one ``<svg>`` document per plot with ids numbered from 1. Stacked as nested
``<svg>`` elements, the ids clash (the second plot is clipped by the first plot's clip path) and
Qt's SVG renderer (SVG Tiny 1.2) skips nested ``<svg>``. So each plot's content goes into a
``<g>`` moved below the one before, every id prefixed per plot.
"""
from __future__ import annotations

import contextlib
import os
import re
from typing import Optional

import pyqtgraph as pg
from PySide6.QtCore import QCoreApplication, QRectF, Qt
from PySide6.QtGui import QImage, QPainter
from PySide6.QtWidgets import QGraphicsItem

from ...io.atomic import atomic_path, atomic_write_text
from ..dialogs.service import dialogs

EXPORT_MIN_SIZE = (900, 380)  # logical px: a plot smaller on the screen is laid out this large for a file
EXPORT_SCALE = 2  # device pixels of an exported PNG per logical pixel (as on a high-density screen)


def _root(plot):
    """The graphics item a plot's file shows: the whole layout of a GraphicsLayoutWidget (legend
    row included), the plot item of a PlotWidget."""
    return plot.ci if isinstance(plot, pg.GraphicsLayoutWidget) else plot.getPlotItem()


def _export_size(plot) -> tuple[float, float]:
    """(width, height), logical px, of a plot in a file: as on the screen, at least :data:`EXPORT_MIN_SIZE`."""
    r = _root(plot).geometry()
    return max(r.width(), EXPORT_MIN_SIZE[0]), max(r.height(), EXPORT_MIN_SIZE[1])


@contextlib.contextmanager
def _laid_out_for_export(plot):
    """The plot's layout (legend and graph) at :func:`_export_size` for the time of an export,
    its legend scaling with the rest (it ignores transformations on the screen); yields
    (width, height). The plot is as before afterwards."""
    root = _root(plot)
    legend, vb = plot.getPlotItem().legend, plot.getPlotItem().getViewBox()
    fit_legend = getattr(plot, "fit_legend", None)  # an AnalysisPlot's legend columns follow its width
    old = root.geometry()
    w, h = _export_size(plot)
    flag = QGraphicsItem.GraphicsItemFlag.ItemIgnoresTransformations
    links = (vb.linkedView(0), vb.linkedView(1))
    try:
        vb.setXLink(None)  # a linked view maps its range onto ours by pixels: resized, ours would stretch
        vb.setYLink(None)
        if legend is not None:
            legend.setFlag(flag, False)
            if fit_legend is not None:
                fit_legend(w)
        root.setGeometry(QRectF(0, 0, w, h))
        root.layout.activate()
        plot.scene().prepareForPaint()  # auto-ranges for the new size (their padding depends on it)
        yield w, h
    finally:
        if legend is not None:
            legend.setFlag(flag, True)
            if fit_legend is not None:
                fit_legend()
        root.setGeometry(old)
        root.layout.activate()
        vb.setXLink(links[0])
        vb.setYLink(links[1])
        plot.scene().prepareForPaint()


def _png_of(plots, scale: float) -> QImage:
    """One image of ``plots``, each drawn into its band, top to bottom."""
    sizes = [_export_size(p) for p in plots]
    img = QImage(int(round(scale * max([w for w, _ in sizes] + [1.0]))),
                 int(round(scale * max(sum(h for _, h in sizes), 1.0))), QImage.Format.Format_RGB32)
    img.fill(Qt.GlobalColor.white)
    painter = QPainter(img)
    painter.setRenderHints(QPainter.RenderHint.Antialiasing | QPainter.RenderHint.TextAntialiasing)
    top = 0.0
    try:
        for p in plots:
            with _laid_out_for_export(p) as (w, h):
                p.scene().render(painter, QRectF(0, top * scale, w * scale, h * scale), QRectF(0, 0, w, h))
            top += h
    finally:
        painter.end()
    return img


def _svg_of(plot, prefix: str) -> tuple[str, float, float]:
    """(the content of one plot's SVG drawing, width, height): what is inside its ``<svg>``
    element, every id prefixed with ``prefix`` (several plots in one file: pyqtgraph numbers
    the ids of each plot from 1, and a clip path found by the wrong id clips the wrong plot)."""
    from pyqtgraph import exporters

    with _laid_out_for_export(plot) as (w, h):
        data = exporters.SVGExporter(_root(plot)).export(toBytes=True)
    text = data.decode("utf-8") if isinstance(data, (bytes, bytearray)) else str(data)
    body = text[text.index(">", text.index("<svg")) + 1:text.rindex("</svg>")]
    body = re.sub(r'\bid="([^"]+)"', rf'id="{prefix}\1"', body)
    body = re.sub(r'(url\(#|href="#)([^)"]+)', rf"\1{prefix}\2", body)
    body = body.replace('width="100%" height="100%"', f'width="{w:g}" height="{h:g}"')  # the background
    return body.strip(), w, h


def export_plots(plots, path, scale: float = EXPORT_SCALE) -> str:
    """Write ``plots`` (legends included; several stacked top to bottom) to ``path``: a ``.png``
    image (``scale`` device pixels per logical pixel) or an ``.svg`` drawing, each plot laid out
    as on the screen but at least :data:`EXPORT_MIN_SIZE`. Atomic: written to a temporary file
    in the same folder, then renamed over ``path``. Returns the path; raises ValueError (another
    ending) or OSError (cannot write)."""
    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower()
    plots = list(plots)
    if ext not in (".png", ".svg"):
        raise ValueError(f"plots export as .png or .svg, not {ext or 'a file without an ending'}")
    if not os.path.isdir(os.path.dirname(os.path.abspath(path))):
        raise OSError(f"the folder {os.path.dirname(os.path.abspath(path))} does not exist")
    if ext == ".png":
        image = _png_of(plots, scale)
        with atomic_path(path) as tmp:
            if not image.save(tmp, "PNG"):
                raise OSError("the image could not be written")
        return path
    parts, top, wide = [], 0.0, 0.0
    for k, p in enumerate(plots):  # each plot in a group below the one before (SVG Tiny has no nested <svg>)
        body, w, h = _svg_of(p, f"plot{k + 1}_")
        parts.append(f'<g transform="translate(0,{top:g})">\n{body}\n</g>')
        top, wide = top + h, max(wide, w)
    head = ('<?xml version="1.0" encoding="UTF-8" standalone="no"?>\n'
            '<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" version="1.2" '
            f'baseProfile="tiny" width="{wide:g}" height="{top:g}" viewBox="0 0 {wide:g} {top:g}">')
    atomic_write_text(path, "\n".join([head, *parts, "</svg>"]) + "\n")
    return path


def export_plots_as(parent, plots, stem: str, path=None, ext: str = "png") -> Optional[str]:
    """Write ``plots`` (a list, or a callable giving one) to ``path``, asked for with
    :meth:`~raums_gui.app.dialogs.service.Dialogs.export_plot` when None (suggested name ``stem``.``ext``);
    a failure is shown with ``dialogs.error``. The path written, or None."""
    plots = plots() if callable(plots) else plots
    if path is None:
        path = dialogs.export_plot(parent, dialogs.start_path(parent, f"{stem}.{ext}"))
        if not path:
            return None
    path = os.fspath(path)
    try:
        export_plots(plots, path)
    except (OSError, ValueError) as e:
        dialogs.error(parent, QCoreApplication.translate("PlotExport", "Cannot export the plot"), f"{path}: {e}")
        return None
    dialogs.remember_export(parent, path)
    return path


__all__ = ["EXPORT_MIN_SIZE", "EXPORT_SCALE", "export_plots", "export_plots_as"]
