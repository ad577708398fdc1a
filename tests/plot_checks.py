"""Checks of exported plot files (PNG and SVG) shared by the analysis-view and results-plot tests."""
from __future__ import annotations

import numpy as np
from PySide6.QtCore import Qt

MIN_INK = 0.005  # share of an exported PNG's pixels that are not the white background (curves, axes, legend)


def _pixels(path):
    """(h, w, 3) uint8 of a PNG file, decoded by Qt."""
    from PySide6.QtGui import QImage

    img = QImage(str(path))
    assert not img.isNull(), f"{path} does not decode as an image"
    return image_pixels(img)


def image_pixels(img):
    """(h, w, 3) uint8 RGB of a QImage."""
    from PySide6.QtGui import QImage

    img = img.convertToFormat(QImage.Format.Format_RGB32)
    w, h = img.width(), img.height()
    a = np.frombuffer(img.constBits(), np.uint8).reshape(h, img.bytesPerLine())[:, :4 * w].reshape(h, w, 4)
    return a[:, :, [2, 1, 0]].copy()  # BGRA in memory on little-endian machines


def check_png(path, plots, colour=None, atol=12):
    """A real picture of ``plots`` (stacked): decodes, each plot as large as on the screen but at
    least EXPORT_MIN_SIZE, at EXPORT_SCALE; not one flat colour, some ink; with ``colour``
    (r, g, b), pixels of that curve colour in it."""
    from raums_gui.app.widgets.plot_export import EXPORT_MIN_SIZE, EXPORT_SCALE

    assert path.stat().st_size > 0
    px = _pixels(path)
    sizes = [p.ci.boundingRect() for p in plots]
    width = EXPORT_SCALE * max(max(r.width(), EXPORT_MIN_SIZE[0]) for r in sizes)
    height = EXPORT_SCALE * sum(max(r.height(), EXPORT_MIN_SIZE[1]) for r in sizes)
    np.testing.assert_allclose(px.shape[:2], (height, width), atol=len(plots))  # rounding: a pixel a plot
    flat = px.reshape(-1, 3)
    packed = (flat[:, 0].astype(np.uint32) << 16) | (flat[:, 1].astype(np.uint32) << 8) | flat[:, 2]
    assert len(np.unique(packed)) > 8
    ink = np.any(flat < 235, axis=1).mean()
    assert ink > MIN_INK
    if colour is not None:
        near = np.all(np.abs(flat.astype(int) - np.array(colour)) <= atol, axis=1).sum()
        assert near >= 50, f"{near} pixels of the colour {colour}"
    return px


def check_svg(path, min_lines=1):
    """A real drawing: parses as XML, an <svg> root, at least ``min_lines`` path/polyline
    elements, unique ids that every url(#…) reference finds, and Qt's SVG renderer draws it
    (not blank)."""
    import re
    import xml.etree.ElementTree as ET

    root = ET.parse(path).getroot()
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    lines = [e for e in root.iter() if e.tag.rsplit("}", 1)[-1] in ("path", "polyline")]
    assert len(lines) >= min_lines
    ids = [e.get("id") for e in root.iter() if e.get("id")]
    assert len(ids) == len(set(ids))
    assert set(re.findall(r"url\(#([^)]+)\)", path.read_text(encoding="utf-8"))) <= set(ids)
    px = rendered_svg(path).reshape(-1, 3)
    assert np.any(px < 235, axis=1).mean() > MIN_INK
    return root


def rendered_svg(path):
    """(h, w, 3) uint8: the SVG file drawn on white by Qt's SVG renderer (asserting it is valid)."""
    from PySide6.QtGui import QImage, QPainter
    from PySide6.QtSvg import QSvgRenderer

    r = QSvgRenderer(str(path))
    assert r.isValid()
    img = QImage(r.defaultSize(), QImage.Format.Format_RGB32)
    img.fill(Qt.GlobalColor.white)
    painter = QPainter(img)
    r.render(painter)
    painter.end()
    return image_pixels(img)
