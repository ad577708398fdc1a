"""Workarounds of pyqtgraph internals, in one place. Each is installed only up to the newest
pyqtgraph release it was found in (:data:`WORKAROUNDS`; a newer release is checked before a guard
is widened); :func:`apply` installs them once, from :func:`raums_gui.app.application.application`."""
from __future__ import annotations

import importlib

import pyqtgraph

_INSTALLED: dict = {"workarounds": None}
_GL_PENDING: list = []  # workarounds installed with the first GL view (gl_ready)


def _version() -> tuple:
    """pyqtgraph's (major, minor)."""
    return tuple(int(part) for part in pyqtgraph.__version__.split(".")[:2])


def per_context_shader_programs() -> None:
    """One compiled shader program per OpenGL context for the line and scatter items: pyqtgraph
    keeps one per item class, valid only in the context that compiled it, so a second 3D view
    (or a view whose context was made again) fails with GL_INVALID_VALUE. Installed with the
    first GL view (:func:`gl_ready`): importing pyqtgraph's OpenGL side takes a good part of a
    second, which a window without a 3D view (offscreen) never needs."""
    _GL_PENDING.append(_shader_programs_per_context)


def gl_ready() -> None:
    """Install the OpenGL workarounds :func:`apply` left for the first GL view (its maker calls this)."""
    while _GL_PENDING:
        _GL_PENDING.pop(0)()


def _shader_programs_per_context() -> None:
    from pyqtgraph.opengl.items.GLLinePlotItem import GLLinePlotItem
    from pyqtgraph.opengl.items.GLScatterPlotItem import GLScatterPlotItem
    from PySide6.QtGui import QOpenGLContext

    for klass in (GLLinePlotItem, GLScatterPlotItem):
        original = klass.__dict__["getShaderProgram"].__func__
        cache: dict = {}

        def get(klass=klass, original=original, cache=cache):
            ctx = QOpenGLContext.currentContext()
            key = id(ctx)
            program = cache.get(key)
            if program is None:
                klass._shaderProgram = None  # the class-wide one belongs to another context
                program = original()
                cache[key] = program
                ctx.aboutToBeDestroyed.connect(lambda key=key, cache=cache: cache.pop(key, None))
            return program

        klass.getShaderProgram = staticmethod(get)


def svg_closed_paths() -> None:
    """SVG export of closed paths: pyqtgraph's SVGExporter reads path data as "x,y" pairs only,
    and Qt 6.12 closes a subpath with "Z" (a ValueError). Each "Z" becomes a line back to the
    subpath's start, which draws the same."""
    module = importlib.import_module("pyqtgraph.exporters.SVGExporter")  # the module, not its class
    original = module.correctCoordinates

    def corrected(node, defs, item, options):
        for path in node.getElementsByTagName("path"):
            d = path.getAttribute("d").strip()
            if "Z" not in d and "z" not in d:
                continue
            out, start = [], None
            for token in d.replace("Z", " Z ").replace("z", " Z ").split():
                if token == "Z":
                    if start is not None:
                        out.append("L" + start)
                    continue
                if token[0] == "M":
                    start = token[1:]
                out.append(token)
            path.setAttribute("d", " ".join(out))
        return original(node, defs, item, options)

    module.correctCoordinates = corrected


# (workaround, the newest pyqtgraph (major, minor) found to need it)
WORKAROUNDS = ((per_context_shader_programs, (0, 14)), (svg_closed_paths, (0, 14)))


def apply() -> list:
    """Install the workarounds the running pyqtgraph needs (once); returns them."""
    if _INSTALLED["workarounds"] is None:
        version = _version()
        _INSTALLED["workarounds"] = [w for w, newest in WORKAROUNDS if version <= newest]
        for workaround in _INSTALLED["workarounds"]:
            workaround()
    return list(_INSTALLED["workarounds"])
