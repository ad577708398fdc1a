"""The 3D view of the scene: the manipulator, its environment, loads, selection, collisions.

Built on :class:`pyqtgraph.opengl.GLViewWidget` (orbit with the left button, pan with the middle
button or Ctrl+left, zoom with the wheel). Items form a tree that mirrors the serial chain: each
link's item is the child of the previous link's item and carries only its *local* transform,
``inv(world_T_link[i-1]) @ world_T_link[i]`` (link 0: ``world_T_link[0]``), so
:meth:`Viewport3D.set_configuration` changes n small transforms and nothing else. A link's
shapes (box, sphere, cylinder, capsule, mesh) hang under its item at their ``origin``; a link
without shapes is drawn as capsules along its segment (joint origin -> link frame origin, and on
to the next joint). Joint axes and link frames can be shown; loads are arrows (a force: one
head, a moment: two heads) at their point; environment objects stand in the world; the selected
component is highlighted and colliding links/objects are red (:meth:`Viewport3D.set_colliding`).
A click (no drag) on a link, an object, a load or the base selects it (:meth:`Viewport3D.pick`).

Without OpenGL (``QT_QPA_PLATFORM=offscreen``) the widget shows an explanatory label instead.
What is drawn where (shapes, stick figures, arrows, bounds, the camera's and the picking ray's
arithmetic) is computed in :mod:`.geometry` (numpy only); the GL view, its shader and the
pyqtgraph items are made in :mod:`.gl_view`.
"""
from __future__ import annotations

from typing import Optional

import numpy as np
from PySide6.QtCore import QEvent, Qt, QTimer, Signal
from PySide6.QtGui import QAction, QGuiApplication, QVector3D
from PySide6.QtWidgets import QLabel, QSizePolicy, QToolBar, QVBoxLayout, QWidget

from ...model.components import Manipulator, Motion, Simulation
from ...spatial import transform
from ..threads import kernel_preload
from . import geometry as geo
from .gl_view import (
    clip_T_world, container_item, gl_available, grab_framebuffer, item_T_world, make_gl_view, mesh_item,
    overlay_options, qt_transform,
)
from .mesh_loader import MeshLoader
from .primitives import primitive

# colours (r, g, b, a) in 0..1
LINK_COLORS = ((0.93, 0.56, 0.16, 1.0), (0.85, 0.47, 0.10, 1.0))
BASE_COLOR = (0.45, 0.47, 0.52, 1.0)
OBJECT_COLOR = (0.55, 0.63, 0.72, 1.0)
SELECTED_COLOR = (0.35, 0.80, 1.00, 1.0)
COLLIDING_COLOR = (0.92, 0.10, 0.10, 1.0)
FORCE_COLOR = (0.85, 0.20, 0.85, 1.0)
MOMENT_COLOR = (0.55, 0.35, 0.95, 1.0)
JOINT_AXIS_COLOR = (1.0, 0.92, 0.25, 1.0)
PRISMATIC_AXIS_COLOR = (0.25, 0.95, 0.95, 1.0)
BACKGROUND = (42, 45, 52)
CLICK_SLOP = 4  # px: a press and release this close select; farther, the camera was dragged

VIEWS = {  # name: (elevation, azimuth) in degrees
    "front": (0.0, -90.0),  # from -y: x to the right, z up
    "side": (0.0, 0.0),  # from +x: y to the right, z up
    "top": (90.0, -90.0),  # from +z: x to the right, y up
    "iso": (28.0, -50.0),
}


# --------------------------------------------------------------------------------------------
# the widget


class Viewport3D(QWidget):
    """The 3D view (objectName ``viewport3d``). See the module docstring."""

    configurationChanged = Signal(object)
    meshesLoaded = Signal()  # every mesh file of the current picture has been read (or failed)

    def __init__(self, document, parent=None):
        super().__init__(parent)
        self.setObjectName("viewport3d")
        self.document = document
        self._q: Optional[np.ndarray] = None
        self._model = None
        self._colliding_links: set = set()
        self._colliding_objects: set = set()
        self.show_joint_axes = True
        self.show_link_frames = False
        self.show_loads = True
        self.show_grid = True
        self.show_collision = False  # draw the collision shapes instead of the visual ones
        self.warnings: list[str] = []
        self.mesh_loader = MeshLoader(self)
        self.mesh_loader.loaded.connect(self._on_mesh_loaded)
        self.view = None  # the GL view (pyqtgraph's GLViewMixin API)
        self.gl_widget = None  # the widget that shows it in the layout
        self.placeholder = None
        self._reach = 1.0
        self._radius = 0.04
        self._deferred = False  # the picture waits for the background load of the link-frame kernels
        self._clear_items()

        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.setSpacing(0)
        self.toolbar = QToolBar(self.tr("3D view"), self)
        self.toolbar.setObjectName("viewportToolbar")
        self.toolbar.setIconSize(self.toolbar.iconSize() * 0.75)
        lay.addWidget(self.toolbar)
        self._make_actions()
        self.gl = gl_available()
        self._camera_touched = False
        self._press = None  # where the left button went down in the GL view
        self._gl_pending = self.gl  # the GL view is made with the first picture (after the window shows)
        if self.gl:
            lay.addStretch(1)
        else:
            text = self.tr("The 3D view needs OpenGL, which this display does not provide\n"
                           "(Qt platform “%1”).\n\n"
                           "Run the application on a desktop, or under Xvfb with Mesa\n"
                           "(QT_QPA_PLATFORM=xcb xvfb-run …), to see the scene.")
            self.placeholder = QLabel(text.replace("%1", QGuiApplication.platformName()), self)
            self.placeholder.setObjectName("viewport3dPlaceholder")
            self.placeholder.setAlignment(Qt.AlignmentFlag.AlignCenter)
            self.placeholder.setWordWrap(True)
            self.placeholder.setStyleSheet("QLabel { color: #555; background: #e8e8ec; padding: 12px; }")
            self.placeholder.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Expanding)
            lay.addWidget(self.placeholder, 1)
            self.toolbar.setEnabled(False)
        self.loading = QLabel("", self)
        self.loading.setObjectName("viewportLoading")
        self.loading.setVisible(False)
        self.loading.setStyleSheet("QLabel { color: #456; padding: 2px 6px; }")
        lay.addWidget(self.loading)
        self.status = QLabel("", self)
        self.status.setObjectName("viewportStatus")
        self.status.setVisible(False)
        self.status.setStyleSheet("QLabel { color: #a33; padding: 2px 6px; }")
        lay.addWidget(self.status)

        self._changed_timer = QTimer(self)
        self._changed_timer.setSingleShot(True)
        self._changed_timer.setInterval(0)
        self._changed_timer.timeout.connect(self._after_edit)
        document.sceneReset.connect(self._on_scene_reset)
        document.structureChanged.connect(self._after_edit)
        document.changed.connect(self._on_changed)
        document.selectionChanged.connect(self._on_selection)
        self.rebuild()
        self.fit_to_scene()

    # ---------------------------------------------------------------- construction
    def _make_actions(self):
        tb = self.toolbar

        def act(text, tip, slot, name, checkable=False, checked=False):
            a = QAction(text, self)
            a.setObjectName(name)
            a.setToolTip(tip)
            a.setCheckable(checkable)
            if checkable:
                a.setChecked(checked)
                a.toggled.connect(slot)
            else:
                a.triggered.connect(slot)
            tb.addAction(a)
            return a

        self.action_fit = act(self.tr("Fit"), self.tr("Fit the scene in the view"), lambda: self.fit_to_scene(),
                              "viewFit")
        tb.addSeparator()
        self.action_front = act(self.tr("Front"), self.tr("View from the front (−y)"), lambda: self.set_view("front"),
                                "viewFront")
        self.action_side = act(self.tr("Side"), self.tr("View from the side (+x)"), lambda: self.set_view("side"),
                               "viewSide")
        self.action_top = act(self.tr("Top"), self.tr("View from above"), lambda: self.set_view("top"), "viewTop")
        self.action_iso = act(self.tr("Iso"), self.tr("Isometric view"), lambda: self.set_view("iso"), "viewIso")
        tb.addSeparator()
        self.action_axes = act(self.tr("Axes"), self.tr("Show the joint axes"), self.set_show_joint_axes,
                               "viewJointAxes",
                                True, True)
        self.action_frames = act(self.tr("Frames"), self.tr("Show the link frames (x red, y green, z blue)"),
                                 self.set_show_link_frames, "viewLinkFrames", True, False)
        self.action_loads = act(self.tr("Loads"), self.tr("Show the loads (forces and moments)"), self.set_show_loads,
                                "viewLoads", True, True)
        self.action_grid = act(self.tr("Grid"), self.tr("Show the ground grid"), self.set_show_grid, "viewGrid",
                               True, True)
        self.action_collision = act(self.tr("Collision"),
                                    self.tr("Draw the collision shapes (what the collision checks see) "
                                            "instead of the links' visual shapes"),
                                    self.set_show_collision, "viewCollisionShapes", True, False)

    def _clear_items(self):
        self.link_items: list = []  # one container item per link (tree: parent = previous link)
        self.link_meshes: list[list] = []  # mesh items per link
        self.joint_axis_items: list = []
        self.link_frame_items: list = []
        self.object_items: dict = {}  # object name -> container item
        self.object_meshes: dict = {}  # object name -> [mesh items]
        self.load_items: list = []  # (load, item, link index)
        self.base_item = None
        self.grid_item = None
        self._by_component: dict = {}  # id(component) -> [mesh items]
        self._all_gl: list = []
        self._waiting: dict = {}  # mesh key -> [(shape, colour, parent item, owner)] still being read
        self._stand_ins: dict = {}  # link index -> stick-figure items shown until its meshes arrive

    # ---------------------------------------------------------------- document events
    def _on_scene_reset(self):
        self._q = None
        self._camera_touched = False
        self.rebuild()
        self.fit_to_scene()

    def _on_changed(self, component):
        if isinstance(component, (Motion, Simulation)):
            return
        self._changed_timer.start()

    def _after_edit(self):
        """The picture made again after an edit and, unless the user has moved the camera, the
        scene fitted in the view again (an arm that grows, link by link or by its DH lengths,
        stays in the picture)."""
        self.rebuild()
        self._auto_fit()

    def flush(self):
        """Apply a pending rebuild now (edits are applied on the next event-loop turn)."""
        if self._changed_timer.isActive():
            self._changed_timer.stop()
            self._after_edit()

    # ---------------------------------------------------------------- state
    def home_configuration(self, n: int) -> np.ndarray:
        """The (n,) joint values a new scene is shown in (see :func:`geometry.home_configuration`)."""
        return geo.home_configuration(self.document.scene, n)

    def configuration(self) -> Optional[np.ndarray]:
        return None if self._q is None else self._q.copy()

    @property
    def robot_model(self):
        return self._model

    # ---------------------------------------------------------------- building
    def rebuild(self) -> None:
        """Make all items again from the document's scene (once the link-frame kernels are
        loaded: while the application loads them in the background, the picture waits)."""
        self._changed_timer.stop()
        if self._wait_for_kernels():
            return
        if self._gl_pending:
            self._make_gl_view()
        model = self._compile()
        self._model = model
        scene = self.document.scene
        n = model.n if model is not None else 0
        if self._q is None or len(self._q) != n:
            self._q = self.home_configuration(n)
        if model is None and scene.manipulator.links:
            self.status.setText(self.tr("The scene has errors: the manipulator is not drawn "
                                        "(see the property editor)."))
            self.status.setVisible(True)
        else:
            self.status.setVisible(False)
        self._measure(model)
        if self.view is None:
            return
        self._remove_all()
        self.warnings = []
        self._build_grid()
        if model is not None:
            self._build_robot(model, scene)
        self._build_objects(scene)
        self._build_loads(scene)
        self.set_configuration(self._q)
        self._apply_colors()
        self._apply_visibility()
        self._show_loading()

    def _wait_for_kernels(self) -> bool:
        """True while the link-frame kernels are still being loaded in the background (the
        picture is made when they are: :meth:`_kernels_loaded`)."""
        if kernel_preload.is_ready(kernel_preload.FRAMES):
            return False
        if not self._deferred:
            self._deferred = True
            self.loading.setText(self.tr("Preparing the 3D view…"))
            self.loading.setVisible(True)
            kernel_preload.when_ready(kernel_preload.FRAMES, self._kernels_loaded, self)
        return True

    def _kernels_loaded(self) -> None:
        self._deferred = False
        self.loading.setVisible(False)
        self.rebuild()
        self._auto_fit()

    def _make_gl_view(self) -> None:
        """The GL view, in place of the stretch it was waiting behind (OpenGL and pyqtgraph's GL
        items load here: after the window shows, when the application preloads the kernels)."""
        self._gl_pending = False
        try:
            self.view, self.gl_widget, self._shader = make_gl_view(self, BACKGROUND)
        except Exception as exc:  # no usable OpenGL after all
            self.gl = False
            self.view = self.gl_widget = None
            self.warnings.append(self.tr("OpenGL view unavailable: %1").replace("%1", str(exc)))
            return
        self.view.installEventFilter(self)
        lay = self.layout()
        lay.removeItem(lay.itemAt(1))  # the stretch
        lay.insertWidget(1, self.gl_widget, 1)

    def _compile(self):
        """The robot model: the document's, or — when only other parts of the scene (its motion,
        say) have errors — compiled from the manipulator alone, so the arm is still drawn."""
        try:
            model = self.document.robot_model()
        except Exception:
            model = None
        if model is not None:
            return model
        from ...model.robot import compile_manipulator
        from ...model.validation import validate_scene

        try:
            bad = [f for f in validate_scene(self.document.scene)
                   if f.severity == "error" and str(f.place).startswith("manipulator")]
            if bad or not self.document.scene.manipulator.links:
                return None
            return compile_manipulator(self.document.scene.manipulator)
        except Exception:
            return None

    def _measure(self, model):
        """Reach (for sizes of default capsules, axes, arrows and the grid)."""
        self._reach = geo.reach(model, self.document.scene.manipulator)
        self._radius = float(np.clip(0.035 * self._reach, 0.008, 0.12))

    def _add(self, item, parent=None):
        """Put ``item`` in the tree under ``parent`` (None: top level) and in the view."""
        if parent is not None:
            item.setParentItem(parent)  # before addItem: setParentItem drops a top-level item from the view
        self.view.addItem(item)
        self._all_gl.append(item)
        return item

    def _remove_all(self):
        if self.view is not None:
            for item in self._all_gl:
                try:
                    self.view.removeItem(item)
                except ValueError:
                    pass
            for item in self._all_gl:
                if item.parentItem() is not None:
                    item.setParentItem(None)
        self._clear_items()

    def _mesh(self, geometry, color, smooth=True):
        return mesh_item(geometry, color, self._shader, smooth)

    def _build_grid(self):
        import pyqtgraph.opengl as gl

        size, step = geo.grid_spacing(self._reach)
        g = gl.GLGridItem(color=(200, 205, 215, 70))
        g.setSize(x=size, y=size)
        g.setSpacing(x=step, y=step)
        self.grid_item = self._add(g)

    def _shape_item(self, shape, color, parent, owner):
        """The item of ``shape`` under ``parent``, registered for ``owner`` (("link", i, link) or
        ("object", obj)); None for a mesh still being read (it is added when it arrives)."""
        scene_path = self.document.scene.source_path
        geometry = None
        if shape.type == "mesh":
            try:
                key = geo.mesh_key(shape, scene_path)
            except Exception as exc:
                geometry = str(exc)
            else:
                geometry = self.mesh_loader.request(key)
                if geometry is None:
                    self._waiting.setdefault(key, []).append((shape, color, parent, owner))
                    self._show_loading()
                    return None
        else:
            try:
                geometry = geo.shape_geometry(shape, scene_path)
            except Exception as exc:
                geometry = str(exc)
        return self._place_shape(shape, geometry, color, parent, owner)

    def _place_shape(self, shape, geometry, color, parent, owner):
        """Add the item of ``shape`` with ``geometry`` ((V, F), or an error message: a magenta
        box then) under ``parent`` and register it for ``owner``."""
        if isinstance(geometry, str):
            self.warnings.append(self.tr("shape %1 (%2): %3").replace("%1", shape.type).replace(
                "%2", getattr(shape, "file", "") or "").replace("%3", geometry))
            r = self._radius
            geometry = primitive("box", 2 * r, 2 * r, 2 * r)
            color = (0.9, 0.2, 0.6, 1.0)
        elif shape.color is not None:  # the scene's own colour (a URDF material, say)
            color = tuple(shape.color)
        item = self._mesh(geometry, color, smooth=shape.type in ("sphere", "cylinder", "capsule"))
        self._add(item, parent)
        if shape.origin is not None and not shape.origin.is_identity():
            item.setTransform(qt_transform(shape.origin.matrix()))
        self._by_component[id(shape)] = [item]
        if owner[0] == "link":
            _, i, link = owner
            for stand_in in self._stand_ins.pop(i, []):  # the link's first real shape replaces its stick figure
                self._drop(stand_in)
            self.link_meshes[i].append(item)
            for component in (link, link.joint, self.document.scene.manipulator):
                self._by_component.setdefault(id(component), []).append(item)
        else:
            obj = owner[1]
            self.object_meshes.setdefault(obj.name, []).append(item)
            self._by_component.setdefault(id(obj), []).append(item)
        return item

    def _drop(self, item):
        """Take one item out of the picture and of every list."""
        try:
            self.view.removeItem(item)
        except ValueError:
            pass
        if item.parentItem() is not None:
            item.setParentItem(None)
        self._all_gl = [it for it in self._all_gl if it is not item]
        for meshes in self.link_meshes:
            if item in meshes:
                meshes.remove(item)
        for items in self._by_component.values():
            if item in items:
                items.remove(item)

    def _on_mesh_loaded(self, key, geometry):
        """A mesh file arrived from the reader thread: draw the shapes that wait for it."""
        waiting = self._waiting.pop(key, [])
        if self.view is None:
            return
        for shape, color, parent, owner in waiting:
            self._place_shape(shape, geometry, color, parent, owner)
        if waiting:
            self._apply_colors()
        self._show_loading()
        if not self._waiting:
            if not self._camera_touched:
                self.fit_to_scene()
            self.meshesLoaded.emit()

    @property
    def meshes_pending(self) -> int:
        """How many mesh files the picture still waits for."""
        return len(self._waiting)

    def _show_loading(self):
        n = len(self._waiting)
        self.loading.setText(self.tr("Reading %n mesh file(s)…", "", n) if n else "")
        self.loading.setVisible(bool(n))

    def _build_robot(self, model, scene):
        import pyqtgraph.opengl as gl

        man = scene.manipulator
        r = self._radius
        # base plate
        base = self._mesh(primitive("cylinder", 2.2 * r, 0.6 * r), BASE_COLOR)
        self.base_item = self._add(base)
        self.base_item.setTransform(qt_transform(man.base.matrix() @ transform(p=(0.0, 0.0, -0.3 * r))))
        self._by_component.setdefault(id(man), [])
        parent = None
        for i, link in enumerate(man.links):
            color = LINK_COLORS[i % 2]
            node = self._add(container_item(), parent)
            self.link_items.append(node)
            self.link_meshes.append([])
            shapes = geo.drawn_shapes(link, self.show_collision)
            owner = ("link", i, link)
            drawn = [self._shape_item(shape, color, node, owner) for shape in shapes]
            if all(it is None for it in drawn):  # no shapes, or all still being read: a stick figure
                stick = self._stick_figure(model, man, i, node, color)
                for it in stick:
                    self.link_meshes[i].append(it)
                    for component in (link, link.joint, man):
                        self._by_component.setdefault(id(component), []).append(it)
                if shapes:
                    self._stand_ins[i] = stick
            # joint axis (through joint i's origin along its z; fixed in link i)
            h = max(3.0 * r, 0.1 * self._reach)
            axis_color = JOINT_AXIS_COLOR if model.joint_type[i] == 0 else PRISMATIC_AXIS_COLOR
            ax = gl.GLLinePlotItem(pos=geo.joint_axis_segment(model, i, h), color=axis_color,
                                   width=3.0, mode="lines", antialias=True, glOptions=overlay_options())
            self._add(ax, node)
            ax.setDepthValue(10)
            self.joint_axis_items.append(ax)
            # link frame
            s = max(3.0 * r, 0.08 * self._reach)
            pos = np.array([[0, 0, 0], [s, 0, 0], [0, 0, 0], [0, s, 0], [0, 0, 0], [0, 0, s]], dtype=np.float32)
            col = np.array([[1, 0.2, 0.2, 1]] * 2 + [[0.2, 1, 0.2, 1]] * 2 + [[0.3, 0.5, 1, 1]] * 2, dtype=np.float32)
            fr = gl.GLLinePlotItem(pos=pos, color=col, width=2.0, mode="lines", antialias=True,
                                  glOptions=overlay_options())
            self._add(fr, node)
            fr.setDepthValue(10)
            self.link_frame_items.append(fr)
            parent = node

    def _stick_figure(self, model, man, i, node, color) -> list:
        """Link i's stick figure (:func:`geometry.stick_figure`) as items under ``node``."""
        items = []
        for part, node_T_part in geo.stick_figure(model, man, i, self._radius):
            it = self._add(self._mesh(part, color), node)
            it.setTransform(qt_transform(node_T_part))
            items.append(it)
        return items

    def _build_objects(self, scene):
        for obj in scene.environment:
            node = self._add(container_item())
            node.setTransform(qt_transform(obj.pose.matrix()))
            self.object_items[obj.name] = node
            self.object_meshes[obj.name] = []
            self._shape_item(obj.shape, OBJECT_COLOR, node, ("object", obj))

    def _build_loads(self, scene):
        model = self._model
        if model is None:
            return
        names = list(model.link_names)
        length = 0.3 * self._reach
        for load in scene.loads:
            if load.link not in names:
                continue
            i = names.index(load.link)
            v = np.asarray(load.vector, dtype=float)
            if not np.all(np.isfinite(v)) or np.linalg.norm(v) < 1e-12:
                continue
            kind = "moment" if load.type == "moment" else "force"
            color = MOMENT_COLOR if kind == "moment" else FORCE_COLOR
            it = self._mesh(geo.arrow_geometry(kind, length, self._radius), color)
            self._add(it, self.link_items[i])
            self.load_items.append((load, it, i))
            self._by_component[id(load)] = [it]

    # ---------------------------------------------------------------- configuration
    def local_transforms(self, q):
        """(local, world) link transforms at ``q`` (see :func:`geometry.local_transforms`)."""
        return geo.local_transforms(self._model, q)

    def set_configuration(self, q) -> None:
        """Put the manipulator in configuration ``q`` (rad or m per joint)."""
        model = self._model
        if model is None:
            self._q = None if q is None else np.asarray(q, dtype=float).copy()
            return
        q = np.asarray(q, dtype=float).reshape(-1)
        if len(q) != model.n:
            raise ValueError(f"a configuration of {model.n} joints was expected, got {len(q)}")
        self._q = q.copy()
        if self.view is not None and self.link_items:
            L, W = self.local_transforms(q)
            for item, T in zip(self.link_items, L):
                item.setTransform(qt_transform(T))
            self._place_loads(W)
        self.configurationChanged.emit(self._q.copy())

    def _place_loads(self, W):
        for load, item, i in self.load_items:
            item.setTransform(qt_transform(geo.load_transform(load, W[i])))

    # ---------------------------------------------------------------- colours
    def set_colliding(self, link_names=(), object_names=()) -> None:
        """Draw these links and environment objects in red (an empty call clears it)."""
        self._colliding_links = set(link_names or ())
        self._colliding_objects = set(object_names or ())
        self._apply_colors()

    def colliding(self) -> tuple[set, set]:
        return set(self._colliding_links), set(self._colliding_objects)

    def _on_selection(self, component):
        self._apply_colors()

    def _apply_colors(self):
        if self.view is None:
            return
        selected = self.document.selection
        sel_items = set(map(id, self._by_component.get(id(selected), []))) if selected is not None else set()
        whole = isinstance(selected, Manipulator)  # the whole arm: a light tint, its parts stay readable
        names = list(self._model.link_names) if self._model is not None else []
        red = set()
        for i, meshes in enumerate(self.link_meshes):
            if i < len(names) and names[i] in self._colliding_links:
                red.update(map(id, meshes))
        for name, meshes in self.object_meshes.items():
            if name in self._colliding_objects:
                red.update(map(id, meshes))
        for item in self._all_gl:
            base = getattr(item, "_raums_base_color", None)
            if base is None:
                continue
            if id(item) in red:
                c = COLLIDING_COLOR
            elif id(item) in sel_items:
                c = geo.mix(base, SELECTED_COLOR, 0.4) if whole else SELECTED_COLOR
            else:
                c = base
            if item.opts.get("color") != c:
                item.setColor(c)

    def item_color(self, item):
        return item.opts.get("color")

    # ---------------------------------------------------------------- visibility
    def set_show_joint_axes(self, on: bool) -> None:
        self.show_joint_axes = bool(on)
        self._sync_action(self.action_axes, on)
        self._apply_visibility()

    def set_show_link_frames(self, on: bool) -> None:
        self.show_link_frames = bool(on)
        self._sync_action(self.action_frames, on)
        self._apply_visibility()

    def set_show_loads(self, on: bool) -> None:
        self.show_loads = bool(on)
        self._sync_action(self.action_loads, on)
        self._apply_visibility()

    def set_show_grid(self, on: bool) -> None:
        self.show_grid = bool(on)
        self._sync_action(self.action_grid, on)
        self._apply_visibility()

    def set_show_collision(self, on: bool) -> None:
        """Draw the links' collision shapes (on) or their visual shapes (off; the default)."""
        on = bool(on)
        self._sync_action(self.action_collision, on)
        if on != self.show_collision:
            self.show_collision = on
            self.rebuild()

    @staticmethod
    def _sync_action(action, on):
        if action.isChecked() != bool(on):
            action.blockSignals(True)
            action.setChecked(bool(on))
            action.blockSignals(False)

    def _apply_visibility(self):
        for it in self.joint_axis_items:
            it.setVisible(self.show_joint_axes)
        for it in self.link_frame_items:
            it.setVisible(self.show_link_frames)
        for _, it, _ in self.load_items:
            it.setVisible(self.show_loads)
        if self.grid_item is not None:
            self.grid_item.setVisible(self.show_grid)

    # ---------------------------------------------------------------- camera
    def scene_bounds(self, configurations=None) -> tuple[np.ndarray, np.ndarray]:
        """World bounding box (lo, hi) of the manipulator (as posed, or in each of
        ``configurations``, (k, n)) and the environment (see :func:`geometry.scene_bounds`)."""
        qs = [self._q] if configurations is None else list(np.asarray(configurations, dtype=float))
        return geo.scene_bounds(self.document.scene, self._model, qs, self._radius, self.show_collision)

    def fit_to_scene(self, bounds=None) -> None:
        """Centre the scene (or the box ``bounds`` = (lo, hi)) and pick the distance at which all
        of it shows and fills the picture (the viewing direction stays; :func:`geometry.fit_distance`)."""
        if self._deferred or self.view is None:
            return  # fitted once the picture is made
        lo, hi = self.scene_bounds() if bounds is None else bounds
        center = 0.5 * (lo + hi)
        o = self.view.opts
        dist = geo.fit_distance(lo, hi, o["elevation"], o["azimuth"], o.get("fov", 45), self.view.width(),
                                self.view.height())
        self.view.setCameraPosition(pos=QVector3D(*map(float, center)), distance=dist)

    def in_view(self, lo, hi, margin: float = 0.02) -> bool:
        """Whether the corners of the box (lo, hi) project inside the picture (and in front)."""
        return self.view is None or geo.box_in_view(clip_T_world(self.view), lo, hi, margin)

    def ensure_motion_visible(self, configurations) -> bool:
        """After a run: when the arm, moving through ``configurations`` ((k, n) joint values),
        leaves the picture, fit the camera to the scene and the whole motion (same viewing
        direction). Returns whether the camera moved."""
        Q = np.asarray(configurations, dtype=float)
        if self.view is None or Q.ndim != 2 or not len(Q):
            return False
        if len(Q) > 60:
            Q = Q[np.unique(np.linspace(0, len(Q) - 1, 60).round().astype(int))]
        lo, hi = self.scene_bounds(Q)
        lo0, hi0 = self.scene_bounds()
        lo, hi = np.minimum(lo, lo0), np.maximum(hi, hi0)
        if self.in_view(lo, hi):
            return False
        self.fit_to_scene((lo, hi))
        return True

    def set_view(self, name: str) -> None:
        """"front", "side", "top" or "iso"."""
        elevation, azimuth = VIEWS[name]
        if self.view is not None:
            self.view.setCameraPosition(elevation=elevation, azimuth=azimuth)

    def view_front(self):
        self.set_view("front")

    def view_top(self):
        self.set_view("top")

    def view_side(self):
        self.set_view("side")

    def view_iso(self):
        self.set_view("iso")

    def grab_image(self):
        """The rendered picture (QImage), or None without OpenGL."""
        if self.view is None:
            return None
        return grab_framebuffer(self.view)

    def resizeEvent(self, event):
        super().resizeEvent(event)
        if not self._camera_touched and self.view is not None:
            QTimer.singleShot(0, self._auto_fit)

    def _auto_fit(self):
        if not self._camera_touched:
            self.fit_to_scene()

    def eventFilter(self, obj, event):
        if obj is self.view:
            kind = event.type()
            # the user moved the camera: resizing the window no longer re-fits the scene
            if kind in (QEvent.Type.MouseButtonPress, QEvent.Type.Wheel, QEvent.Type.KeyPress):
                self._camera_touched = True
            # a click (press and release without dragging) selects what is under the pointer
            if kind == QEvent.Type.MouseButtonPress and event.button() == Qt.MouseButton.LeftButton:
                self._press = event.position()
            elif kind == QEvent.Type.MouseButtonRelease and event.button() == Qt.MouseButton.LeftButton:
                press, self._press = self._press, None
                pos = event.position()
                if press is not None and (pos - press).manhattanLength() <= CLICK_SLOP:
                    self.select_at(pos.x(), pos.y())
        return super().eventFilter(obj, event)

    # ---------------------------------------------------------------- picking
    def _pickable(self):
        """(component, [mesh items]) for everything a click can select."""
        scene = self.document.scene
        for link, meshes in zip(scene.manipulator.links, self.link_meshes):
            yield link, meshes
        if self.base_item is not None:
            yield scene.manipulator, [self.base_item]
        objects = {o.name: o for o in scene.environment}
        for name, meshes in self.object_meshes.items():
            if name in objects:
                yield objects[name], meshes
        for load, item, _ in self.load_items:
            yield load, [item]

    def pick(self, x: float, y: float):
        """The component drawn nearest the eye at point (x, y) of the GL view (pixels from its
        top left): a link, an environment object, a load, the manipulator (its base), or None.
        The pointer's ray is cut with every visible mesh's triangles (Möller–Trumbore)."""
        if self.view is None:
            return None
        ray = geo.pixel_ray(clip_T_world(self.view), x, y, self.view.width(), self.view.height())
        if ray is None:
            return None
        near, far = ray
        best, chosen = np.inf, None
        for component, items in self._pickable():
            for item in items:
                if not item.visible() or "meshdata" not in item.opts:
                    continue
                T = item_T_world(item)
                o, e = T @ near, T @ far
                md = item.opts["meshdata"]
                s = geo.ray_hit(md.vertexes(), md.faces(), o[:3], e[:3] - o[:3])
                if s < best:  # the same parameter along near -> far in every frame
                    best, chosen = s, component
        return chosen

    def select_at(self, x: float, y: float):
        """Select what :meth:`pick` finds at (x, y); returns it (None: nothing there, the
        selection is kept)."""
        component = self.pick(x, y)
        if component is not None:
            self.document.select(component)
        return component


def grab_with_gl(widget):
    """``widget.grab()`` as a QImage with the pictures of the 3D views inside it painted in:
    the GL view is a native child window, which QWidget.grab() does not see."""
    from PySide6.QtCore import QPoint
    from PySide6.QtGui import QPainter

    img = widget.grab().toImage()
    views = [widget] if isinstance(widget, Viewport3D) else []
    views += widget.findChildren(Viewport3D)
    painter = None
    for v in views:
        if v.gl_widget is None or not v.gl_widget.isVisible():
            continue
        frame = v.grab_image()
        if frame is None:
            continue
        if painter is None:
            painter = QPainter(img)
        pos = v.gl_widget.mapTo(widget, QPoint(0, 0)) if v.gl_widget is not widget else QPoint(0, 0)
        painter.drawImage(pos, frame)
    if painter is not None:
        painter.end()
    return img


__all__ = ["Viewport3D", "gl_available", "grab_with_gl", "VIEWS"]
