"""The OpenGL side of the 3D view: the GL view itself, its shader, and pyqtgraph items.

:func:`make_gl_view` makes pyqtgraph's GL view as a QOpenGLWindow in a window container
(``RAUMS_GL_BACKEND=window``, the default) or as a QOpenGLWidget (``widget``); the other
helpers wrap what the view needs from pyqtgraph (mesh items with the view's lit shader,
transforms, the camera's matrix as numpy). pyqtgraph and OpenGL are imported on first use,
so a view on a platform without OpenGL never loads them.
"""
from __future__ import annotations

import atexit
import os
import weakref

import numpy as np
from PySide6.QtCore import QEventLoop, Qt, QTimer
from PySide6.QtGui import QGuiApplication, QWindow
from PySide6.QtWidgets import QWidget

NO_GL_PLATFORMS = ("offscreen", "minimal", "minimalegl")
# "window": a QOpenGLWindow in a window container (default); "widget": pyqtgraph's GLViewWidget
GL_BACKEND = os.environ.get("RAUMS_GL_BACKEND", "window").strip().lower()

_FRAGMENT = """
#ifdef GL_ES
precision mediump float;
#endif
varying vec4 v_color;
varying vec3 v_normal;
void main() {
    vec3 n = normalize(v_normal);
    float key = abs(dot(n, normalize(vec3(0.35, 0.55, 1.0))));
    float fill = abs(dot(n, normalize(vec3(-0.7, -0.3, 0.35))));
    vec3 rgb = v_color.rgb * (0.30 + 0.60 * key + 0.15 * fill);
    gl_FragColor = vec4(min(rgb, vec3(1.0)), v_color.a);
}
"""
_VERTEX = """
uniform mat4 u_mvp;
uniform mat3 u_normal;
attribute vec4 a_position;
attribute vec3 a_normal;
attribute vec4 a_color;
varying vec4 v_color;
varying vec3 v_normal;
void main() {
    v_normal = normalize(u_normal * a_normal);
    v_color = a_color;
    gl_Position = u_mvp * a_position;
}
"""

_OVERLAY = None
_GL_CONTAINERS: "weakref.WeakSet" = weakref.WeakSet()  # the window containers of the live 3D views


def gl_available() -> bool:
    """False on platforms without OpenGL widgets (offscreen, minimal)."""
    return QGuiApplication.platformName().lower() not in NO_GL_PLATFORMS


def overlay_options() -> dict:
    """pyqtgraph glOptions for lines drawn over the solids (no depth test): joint axes and
    frames stay visible inside links."""
    global _OVERLAY
    if _OVERLAY is None:
        from OpenGL import GL

        _OVERLAY = {GL.GL_DEPTH_TEST: False, GL.GL_BLEND: True, GL.GL_CULL_FACE: False,
                    "glBlendFunc": (GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)}
    return _OVERLAY


@atexit.register
def _delete_gl_windows() -> None:
    """Delete the 3D views' window containers (and with them their OpenGL windows) before the
    interpreter shuts down. Left to Qt, a container still alive at QApplication's exit would
    reach for its QOpenGLWindow after Python has freed the window's wrapper (a crash on exit)."""
    import shiboken6

    for container in list(_GL_CONTAINERS):
        try:
            if shiboken6.isValid(container):
                shiboken6.delete(container)
        except RuntimeError:
            pass


def make_gl_view(parent: QWidget, background):
    """(view, widget, shader): the GL view (pyqtgraph's GLViewMixin API, 45° field of view,
    ``background`` (r, g, b) 0..255), the widget that shows it in ``parent``'s layout, and the
    lit shader program for its meshes.

    By default a QOpenGLWindow in a window container (GL_BACKEND "window"). A QOpenGLWidget
    ("widget") switches its whole top-level window to OpenGL compositing, so that with software
    GL (Mesa llvmpipe, Xvfb) every repaint of any widget of the main window (a table, a plot)
    costs a full-window texture upload: 50-70 ms a frame at 1600x1000. The native child window
    keeps the rest of the window on the raster path."""
    from .. import compat

    compat.gl_ready()
    import pyqtgraph.opengl as gl
    from pyqtgraph.opengl import shaders
    from pyqtgraph.opengl.GLViewWidget import GLViewMixin
    from PySide6.QtOpenGL import QOpenGLWindow

    shader = shaders.ShaderProgram(f"raums-lit-{id(parent)}", [
        shaders.VertexShader(_VERTEX), shaders.FragmentShader(_FRAGMENT)])

    if GL_BACKEND == "widget":
        class _View(gl.GLViewWidget):
            def initializeGL(self):
                # a new GL context (first show, or re-parenting): programs must be made again
                shader.prog = None
                super().initializeGL()

        view = widget = _View(parent)
    else:
        class _Window(GLViewMixin, QOpenGLWindow):
            def __init__(self):
                super().__init__(QOpenGLWindow.UpdateBehavior.PartialUpdateBlit)

            def devicePixelRatioF(self):
                return float(self.devicePixelRatio())

            def initializeGL(self):
                shader.prog = None
                super().initializeGL()

        view = _Window()
        widget = QWidget.createWindowContainer(view, parent)
        _GL_CONTAINERS.add(widget)
        widget.setFocusPolicy(Qt.FocusPolicy.ClickFocus)
    widget.setMinimumSize(160, 120)
    widget.setObjectName("viewport3dGL")
    view.setObjectName("viewport3dGLView")
    view.setBackgroundColor(background)
    view.opts["fov"] = 45
    return view, widget, shader


def mesh_item(geometry, color, shader, smooth: bool = True):
    """A GLMeshItem of (vertices, faces) in ``color`` (r, g, b, a in 0..1; translucent when
    a < 1), remembering that colour as its base colour."""
    import pyqtgraph.opengl as gl

    v, f = geometry
    item = gl.GLMeshItem(meshdata=gl.MeshData(vertexes=v, faces=f), color=color, smooth=smooth,
                         shader=shader, glOptions="opaque" if color[3] >= 1 else "translucent")
    item._raums_base_color = color
    return item


def container_item():
    """An empty item that only carries a transform for its children."""
    from pyqtgraph.opengl import GLGraphicsItem

    return GLGraphicsItem.GLGraphicsItem()


def qt_transform(T: np.ndarray):
    """pyqtgraph's Transform3D of a 4 x 4 numpy transform."""
    from pyqtgraph import Transform3D

    return Transform3D(np.asarray(T, dtype=float))


def item_T_world(item) -> np.ndarray:
    """The inverse (4 x 4) of an item's world transform (its parents' transforms and its own)."""
    return np.linalg.inv(np.asarray(item.viewTransform().matrix(), dtype=float).reshape(4, 4))


def clip_T_world(view) -> np.ndarray:
    """The view's projection @ view matrix (4 x 4): world coordinates to clip coordinates."""
    w, h = max(view.width(), 1), max(view.height(), 1)
    m = view.projectionMatrix((0, 0, w, h), (0, 0, w, h)) * view.viewMatrix()
    return np.array(m.copyDataTo(), dtype=float).reshape(4, 4)


def grab_framebuffer(view):
    """The view's current picture (QImage). A QOpenGLWindow draws on its own schedule: when it
    is exposed, one frame of the current state is drawn first (waiting at most 2 s); a
    QOpenGLWidget draws the frame it is asked for."""
    if isinstance(view, QWindow) and view.isExposed():
        loop = QEventLoop()
        view.frameSwapped.connect(loop.quit)
        QTimer.singleShot(2000, loop.quit)
        view.update()
        loop.exec()
        view.frameSwapped.disconnect(loop.quit)
    return view.grabFramebuffer()
