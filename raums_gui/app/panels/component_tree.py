"""The component tree: Scene, Manipulator (links with joint, shapes — collision and, for imported
URDF links, display-only visual ones — and drive), Environment (objects), Loads — a
:class:`QAbstractItemModel` over the Qt-free scene, a view, and the structural edits (add,
remove, duplicate, reorder) as undoable commands."""
from __future__ import annotations

import itertools
import os
from typing import Optional

from PySide6.QtCore import (
    QT_TRANSLATE_NOOP, QAbstractItemModel, QCoreApplication, QItemSelectionModel, QModelIndex, QSize, Qt, Signal,
)
from PySide6.QtGui import QAction, QBrush, QColor, QFont, QKeySequence
from PySide6.QtWidgets import (
    QAbstractItemView, QHeaderView, QMenu, QToolBar, QToolButton, QTreeView, QVBoxLayout, QWidget,
)

from ...model.components import SHAPE_TYPES, Drive, EnvironmentObject, Link, Load, Scene, Shape
from ...model import edits
from .. import icon
from ..i18n import finding_text, number, severity_text
from ..dialogs.service import dialogs

ComponentRole = Qt.ItemDataRole.UserRole + 1
KindRole = Qt.ItemDataRole.UserRole + 2
PlaceRole = Qt.ItemDataRole.UserRole + 3

SHAPE_LABELS = {"box": QT_TRANSLATE_NOOP("ComponentTree", "Box"),
                "sphere": QT_TRANSLATE_NOOP("ComponentTree", "Sphere"),
                "cylinder": QT_TRANSLATE_NOOP("ComponentTree", "Cylinder"),
                "capsule": QT_TRANSLATE_NOOP("ComponentTree", "Capsule"),
                "mesh": QT_TRANSLATE_NOOP("ComponentTree", "Mesh…")}
# the kinds' names in running text ("Add a sphere to the environment"), translated where shown
SHAPE_NAMES = {"box": QT_TRANSLATE_NOOP("ComponentTree", "box"),
               "sphere": QT_TRANSLATE_NOOP("ComponentTree", "sphere"),
               "cylinder": QT_TRANSLATE_NOOP("ComponentTree", "cylinder"),
               "capsule": QT_TRANSLATE_NOOP("ComponentTree", "capsule"),
               "mesh": QT_TRANSLATE_NOOP("ComponentTree", "mesh")}
KIND_NAMES = {"revolute": QT_TRANSLATE_NOOP("ComponentTree", "revolute"),
              "prismatic": QT_TRANSLATE_NOOP("ComponentTree", "prismatic"),
              "force": QT_TRANSLATE_NOOP("ComponentTree", "force"),
              "moment": QT_TRANSLATE_NOOP("ComponentTree", "moment"),
              "object": QT_TRANSLATE_NOOP("ComponentTree", "object"),
              "load": QT_TRANSLATE_NOOP("ComponentTree", "load")}
_ids = itertools.count(1)


def _fmt(v) -> str:
    return number(v, 4)


def kind_name(kind: str) -> str:
    """A shape, joint or load kind's name in running text, in the installed language (an unknown
    kind as it is)."""
    table = SHAPE_NAMES if kind in SHAPE_NAMES else KIND_NAMES
    return QCoreApplication.translate("ComponentTree", table[kind]) if kind in table else kind


def shape_summary(s: Shape) -> str:
    """The shape's kind and size for reading ("box 0,1 × 0,2 × 0,3 m" in the installed language)."""
    name = kind_name(s.type)
    if s.type == "box" and s.size:
        return QCoreApplication.translate("ComponentTree", "%1 %2 m").replace("%1", name).replace(
            "%2", " × ".join(_fmt(v) for v in s.size))
    if s.type == "sphere" and s.radius is not None:
        return QCoreApplication.translate("ComponentTree", "%1 r %2 m").replace("%1", name).replace(
            "%2", _fmt(s.radius))
    if s.type in ("cylinder", "capsule") and s.radius is not None:
        return QCoreApplication.translate("ComponentTree", "%1 r %2, l %3 m").replace("%1", name).replace(
            "%2", _fmt(s.radius)).replace("%3", _fmt(s.length or 0))
    if s.type == "mesh":
        return QCoreApplication.translate("ComponentTree", "%1 %2").replace("%1", name).replace(
            "%2", os.path.basename(s.file or "") or QCoreApplication.translate("ComponentTree", "(no file)"))
    return name


def joints_summary(m) -> str:
    """How the manipulator's joints are given: "<convention> DH" when all are DH (or there are
    none), "URDF-style joints" when all are origin + axis, "mixed joints" otherwise."""
    dh = [l.joint.dh is not None for l in m.links]
    if all(dh):
        return (QCoreApplication.translate("ComponentTree", "standard DH") if m.dh_convention == "standard" else
                QCoreApplication.translate("ComponentTree", "modified DH"))
    if not any(dh):
        return QCoreApplication.translate("ComponentTree", "URDF-style joints")
    return QCoreApplication.translate("ComponentTree", "mixed joints")


def is_visual(node) -> bool:
    """Whether a shape node is one of its link's display-only ``visual_shapes``."""
    return node.kind == "shape" and node.owner_list is node.parent.obj.visual_shapes


class _Node:
    __slots__ = ("id", "kind", "obj", "parent", "children", "row", "place", "owner_list", "severity", "messages")

    def __init__(self, kind, obj, parent, place, owner_list=None):
        self.id = next(_ids)
        self.kind = kind
        self.obj = obj
        self.parent = parent
        self.children: list = []
        self.row = 0
        self.place = place
        self.owner_list = owner_list
        self.severity = None
        self.messages: list = []
        if parent is not None:
            self.row = len(parent.children)
            parent.children.append(self)


class ComponentTreeModel(QAbstractItemModel):
    """Two columns: the component, and a summary. ``ComponentRole`` gives the component."""

    HEADERS = (QT_TRANSLATE_NOOP("ComponentTree", "Component"), QT_TRANSLATE_NOOP("ComponentTree", "Details"))

    def __init__(self, document, parent=None):
        super().__init__(parent)
        self.document = document
        self._root = _Node("root", None, None, None)
        self._by_id: dict = {}
        self._by_obj: dict = {}
        self._build()
        document.sceneReset.connect(self.rebuild)
        document.structureChanged.connect(self.rebuild)
        document.changed.connect(self.refresh)

    # ------------------------------------------------------------------ building
    def _build(self) -> None:
        scene: Scene = self.document.scene
        root = _Node("root", None, None, None)
        add = _Node
        add("scene", scene, root, "")
        m = scene.manipulator
        mn = add("manipulator", m, root, "manipulator")
        for i, link in enumerate(m.links):
            lp = f"manipulator.links[{i}]"
            ln = add("link", link, mn, lp, m.links)
            add("joint", link.joint, ln, f"{lp}.joint")
            for k, s in enumerate(link.shapes):
                add("shape", s, ln, f"{lp}.shapes[{k}]", link.shapes)
            for k, s in enumerate(link.visual_shapes):  # display-only geometry (imported URDF visuals)
                add("shape", s, ln, f"{lp}.visual_shapes[{k}]", link.visual_shapes)
            add("drive", link.drive, ln, f"{lp}.drive")
        en = add("environment", scene.environment, root, "environment")
        for k, o in enumerate(scene.environment):
            add("object", o, en, f"environment[{k}]", scene.environment)
        lo = add("loads", scene.loads, root, "loads")
        for k, l in enumerate(scene.loads):
            add("load", l, lo, f"loads[{k}]", scene.loads)
        self._root = root
        self._by_id = {}
        self._by_obj = {}
        for n in self._walk(root):
            self._by_id[n.id] = n
            if n.obj is not None:
                self._by_obj[id(n.obj)] = n
        self._attach_findings()

    def _walk(self, node):
        for c in node.children:
            yield c
            yield from self._walk(c)

    def _attach_findings(self) -> None:
        nodes = list(self._walk(self._root))
        for n in nodes:
            n.severity, n.messages = None, []
        by_place = sorted((n for n in nodes if n.place is not None), key=lambda n: -len(n.place))
        for f in self.document.findings():
            for n in by_place:
                p = n.place
                if p == "" or f.place == p or f.place.startswith(p + ".") or f.place.startswith(p + "["):
                    if p == "" and f.place.startswith(("manipulator", "environment", "loads")):
                        continue
                    n.messages.append(f"{severity_text(f.severity)}: {finding_text(f)}")
                    if f.severity == "error" or n.severity is None:
                        n.severity = f.severity
                    break

    def rebuild(self) -> None:
        self.beginResetModel()
        self._build()
        self.endResetModel()

    def refresh(self, *_):
        """Names and summaries changed: emit dataChanged for every row."""
        self._attach_findings()
        for node in itertools.chain([self._root], self._walk(self._root)):
            if node.children:
                parent = self._index_of_node(node)
                self.dataChanged.emit(self.index(0, 0, parent), self.index(len(node.children) - 1, 1, parent))

    # ------------------------------------------------------------------ lookup
    def node(self, index: QModelIndex) -> Optional[_Node]:
        if not index.isValid():
            return None
        return self._by_id.get(index.internalId())

    def component(self, index: QModelIndex):
        n = self.node(index)
        return None if n is None else n.obj

    def kind(self, index: QModelIndex) -> Optional[str]:
        n = self.node(index)
        return None if n is None else n.kind

    def node_of(self, component) -> Optional[_Node]:
        return self._by_obj.get(id(component)) if component is not None else None

    def index_of(self, component, column: int = 0) -> QModelIndex:
        n = self.node_of(component)
        return QModelIndex() if n is None else self.createIndex(n.row, column, n.id)

    def _index_of_node(self, node, column=0) -> QModelIndex:
        if node is None or node is self._root:
            return QModelIndex()
        return self.createIndex(node.row, column, node.id)

    # ------------------------------------------------------------------ Qt model API
    def index(self, row, column, parent=QModelIndex()):
        if column < 0 or column >= len(self.HEADERS) or row < 0:
            return QModelIndex()
        if parent.isValid():
            if parent.column() != 0:
                return QModelIndex()
            pnode = self.node(parent)
        else:
            pnode = self._root
        if pnode is None or row >= len(pnode.children):
            return QModelIndex()
        return self.createIndex(row, column, pnode.children[row].id)

    def parent(self, index=QModelIndex()):
        n = self.node(index)
        if n is None or n.parent is None or n.parent is self._root:
            return QModelIndex()
        return self.createIndex(n.parent.row, 0, n.parent.id)

    def rowCount(self, parent=QModelIndex()):
        if parent.isValid():
            if parent.column() != 0:
                return 0
            n = self.node(parent)
            return 0 if n is None else len(n.children)
        return len(self._root.children)

    def columnCount(self, parent=QModelIndex()):
        return len(self.HEADERS)

    def hasChildren(self, parent=QModelIndex()):
        return self.rowCount(parent) > 0

    def flags(self, index):
        if not index.isValid():
            return Qt.ItemFlag.NoItemFlags
        return Qt.ItemFlag.ItemIsEnabled | Qt.ItemFlag.ItemIsSelectable

    def headerData(self, section, orientation, role=Qt.ItemDataRole.DisplayRole):
        if orientation == Qt.Orientation.Horizontal and role == Qt.ItemDataRole.DisplayRole and 0 <= section < len(self.HEADERS):
            return QCoreApplication.translate("ComponentTree", self.HEADERS[section])
        return None

    def data(self, index, role=Qt.ItemDataRole.DisplayRole):
        n = self.node(index)
        if n is None:
            return None
        col = index.column()
        if role == Qt.ItemDataRole.DisplayRole:
            return self._label(n)[col]
        if role == Qt.ItemDataRole.DecorationRole:
            if col == 0:
                return icon(self._icon_name(n))
            if n.severity:
                return icon("error" if n.severity == "error" else "warning")
            return None
        if role == Qt.ItemDataRole.ToolTipRole:
            lines = [n.place or self.tr("scene")] if n.place is not None else []
            return "\n".join(lines + n.messages)
        if role == Qt.ItemDataRole.ForegroundRole:
            if n.severity == "error":
                return QBrush(QColor("#c62828"))
            if col == 1:
                return QBrush(QColor("#6b7780"))
            return None
        if role == Qt.ItemDataRole.FontRole and n.kind in ("scene", "manipulator", "environment", "loads") and col == 0:
            f = QFont()
            f.setBold(True)
            return f
        if role == ComponentRole:
            return n.obj
        if role == KindRole:
            return n.kind
        if role == PlaceRole:
            return n.place
        return None

    def _label(self, n: _Node) -> tuple:
        o = n.obj
        k = n.kind
        if k == "scene":
            g = sum(float(v) ** 2 for v in o.gravity) ** 0.5 if all(isinstance(v, (int, float)) for v in o.gravity) else 0
            return (o.name or self.tr("Scene"), self.tr("scene · g %1 m/s²").replace("%1", number(g, 3)))
        if k == "manipulator":
            return (o.name or self.tr("Manipulator"),
                    self.tr("%n joint(s) · %1", "", o.n).replace("%1", joints_summary(o)))
        if k == "link":
            return (o.name, self.tr("J%1 · %2 · %3 kg").replace("%1", str(n.row + 1)).replace(
                "%2", kind_name(o.joint.type)).replace("%3", _fmt(o.mass)))
        if k == "joint":
            rep = self.tr("DH") if o.dh is not None else self.tr("origin/axis")
            return (self.tr("joint"), self.tr("%1 · %2").replace("%1", kind_name(o.type)).replace("%2", rep))
        if k == "shape":
            details = shape_summary(o)[len(kind_name(o.type)):].strip()
            link = n.parent.obj
            if link.visual_shapes:  # the link's shapes split into collision and visual (display-only) ones
                role = self.tr("visual") if is_visual(n) else self.tr("collision")
                details = self.tr("%1 · %2").replace("%1", role).replace("%2", details) if details else role
            return (kind_name(o.type), details)
        if k == "drive":
            default = Drive()
            if o == default:
                return (self.tr("drive"), self.tr("ideal"))
            return (self.tr("drive"), self.tr("gear %1").replace("%1", _fmt(o.gear_ratio)))
        if k == "environment":
            return (self.tr("Environment"), self.tr("%n object(s)", "", len(o)))
        if k == "object":
            return (o.name, shape_summary(o.shape))
        if k == "loads":
            return (self.tr("Loads"), self.tr("%n load(s)", "", len(o)))
        if k == "load":
            mag = sum(float(v) ** 2 for v in o.vector) ** 0.5
            text = self.tr("force %1 N on %2") if o.type == "force" else self.tr("moment %1 N·m on %2")
            return (o.name, text.replace("%1", number(mag, 3)).replace("%2", o.link or "?"))
        return ("", "")

    @staticmethod
    def _icon_name(n: _Node) -> str:
        if n.kind == "shape":
            return n.obj.type if n.obj.type in SHAPE_TYPES else "box"
        if n.kind == "object":
            t = n.obj.shape.type
            return t if t in SHAPE_TYPES else "box"
        if n.kind == "load":
            return "moment" if n.obj.type == "moment" else "force"
        return n.kind


class ComponentTreeView(QTreeView):
    """The tree (objectName ``componentTree``); its selection is the document's selection."""

    def __init__(self, document, parent=None):
        super().__init__(parent)
        self.setObjectName("componentTree")
        self.document = document
        self.tree_model = ComponentTreeModel(document, self)
        self.setModel(self.tree_model)
        self.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        self.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.setUniformRowHeights(True)
        self.setAlternatingRowColors(False)
        self.setAnimated(True)
        self.setIconSize(QSize(18, 18))
        self.setIndentation(16)
        self.setExpandsOnDoubleClick(True)
        self.setContextMenuPolicy(Qt.ContextMenuPolicy.CustomContextMenu)
        header = self.header()
        header.setStretchLastSection(True)
        header.setSectionResizeMode(0, QHeaderView.ResizeMode.Interactive)
        header.resizeSection(0, 170)
        self._expanded: set = set()
        self._syncing = False
        self.tree_model.modelAboutToBeReset.connect(self._remember_expanded)
        self.tree_model.modelReset.connect(self._restore_after_reset)
        self.selectionModel().selectionChanged.connect(self._on_view_selection)
        document.selectionChanged.connect(self._on_document_selection)
        document.sceneReset.connect(self.expand_defaults)
        self.expand_defaults()

    # ------------------------------------------------------------------ expansion
    def expand_defaults(self) -> None:
        s = self.document.scene
        for comp in (s.manipulator, s.environment, s.loads):
            self.expand(self.tree_model.index_of(comp))

    def _remember_expanded(self) -> None:
        self._expanded = set()
        m = self.tree_model
        for n in m._walk(m._root):
            if n.children and self.isExpanded(m._index_of_node(n)):
                self._expanded.add(id(n.obj))

    def _restore_after_reset(self) -> None:
        m = self.tree_model
        for n in m._walk(m._root):
            if id(n.obj) in self._expanded:
                self.expand(m._index_of_node(n))
        self._on_document_selection(self.document.selection)

    # ------------------------------------------------------------------ selection
    def current_component(self):
        idx = self.currentIndex()
        return self.tree_model.component(idx) if idx.isValid() else None

    def current_node(self):
        idx = self.currentIndex()
        return self.tree_model.node(idx) if idx.isValid() else None

    def select_component(self, component) -> None:
        idx = self.tree_model.index_of(component)
        self._syncing = True
        try:
            if idx.isValid():
                parent = idx.parent()
                while parent.isValid():
                    self.expand(parent)
                    parent = parent.parent()
                self.selectionModel().setCurrentIndex(
                    idx, QItemSelectionModel.SelectionFlag.ClearAndSelect | QItemSelectionModel.SelectionFlag.Rows)
                self.scrollTo(idx)
            else:
                self.selectionModel().clearSelection()
                self.selectionModel().setCurrentIndex(QModelIndex(), QItemSelectionModel.SelectionFlag.Clear)
        finally:
            self._syncing = False

    def _on_view_selection(self, *_):
        if self._syncing:
            return
        rows = self.selectionModel().selectedRows(0)
        comp = self.tree_model.component(rows[0]) if rows else None
        self.document.select(comp)

    def _on_document_selection(self, component) -> None:
        if self.current_component() is component and (component is None or self.selectionModel().hasSelection()):
            return
        self.select_component(component)


class ComponentTreePanel(QWidget):
    """The dock's content: a small toolbar over the tree. Holds the structural actions."""

    statusMessage = Signal(str)

    def __init__(self, document, parent=None):
        super().__init__(parent)
        self.setObjectName("componentTreePanel")
        self.document = document
        self.view = ComponentTreeView(document, self)
        self._make_actions()
        bar = QToolBar(self)
        bar.setObjectName("componentToolbar")
        bar.setIconSize(QSize(18, 18))
        bar.setToolButtonStyle(Qt.ToolButtonStyle.ToolButtonIconOnly)
        add_button = QToolButton(bar)
        add_button.setIcon(icon("add"))
        add_button.setText(self.tr("Add"))
        add_button.setToolTip(self.tr("Add a link, a shape, an environment object or a load"))
        add_button.setPopupMode(QToolButton.ToolButtonPopupMode.InstantPopup)
        add_button.setMenu(self.add_menu)
        add_button.setObjectName("addComponentButton")
        bar.addWidget(add_button)
        for a in (self.actionRemove, self.actionDuplicate, None, self.actionMoveUp, self.actionMoveDown):
            if a is None:
                bar.addSeparator()
            else:
                bar.addAction(a)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.setSpacing(0)
        layout.addWidget(bar)
        layout.addWidget(self.view)
        self.view.customContextMenuRequested.connect(self._context_menu)
        document.selectionChanged.connect(self._update_actions)
        document.contentChanged.connect(self._update_actions)
        self._update_actions()

    # ------------------------------------------------------------------ actions
    def _action(self, name, text, icon_name=None, shortcut=None, slot=None, tip=None) -> QAction:
        a = QAction(text, self)
        a.setObjectName(name)
        if icon_name:
            a.setIcon(icon(icon_name))
        if shortcut:
            a.setShortcut(QKeySequence(shortcut))
            a.setShortcutContext(Qt.ShortcutContext.WidgetWithChildrenShortcut)
        if tip:
            a.setToolTip(tip)
            a.setStatusTip(tip)
        if slot:
            a.triggered.connect(lambda _checked=False: slot())
        self.addAction(a)
        return a

    def _shape_menu(self, title: str, icon_name: str, prefix: str, add, tip: str):
        """A menu with one action per shape kind (``<prefix>_<kind>``, calling ``add(kind)``; ``tip``
        with %1 for the kind); returns (menu, {kind: action})."""
        menu = QMenu(title, self)
        menu.setIcon(icon(icon_name))
        actions = {}
        for kind in SHAPE_TYPES:
            a = self._action(f"{prefix}_{kind}", QCoreApplication.translate("ComponentTree", SHAPE_LABELS[kind]), kind,
                             slot=lambda k=kind: add(k), tip=tip.replace("%1", kind_name(kind)))
            menu.addAction(a)
            actions[kind] = a
        return menu, actions

    def _make_actions(self) -> None:
        self.actionAddLink = self._action("actionAddLink", self.tr("Add &Link"), "link", "Ctrl+L", self.add_link,
                                          self.tr("Add a link after the selected one (or at the tip)"))
        self.actionRemove = self._action("actionRemove", self.tr("&Remove"), "remove", QKeySequence.StandardKey.Delete,
                                         self.remove_selected, self.tr("Remove the selected component"))
        self.actionDuplicate = self._action("actionDuplicate", self.tr("D&uplicate"), "duplicate", "Ctrl+D",
                                            self.duplicate_selected, self.tr("Duplicate the selected component"))
        self.actionMoveUp = self._action("actionMoveUp", self.tr("Move &Up"), "up", "Alt+Up",
                                         lambda: self.move_selected(-1),
                                         self.tr("Move the selected component up (towards the base)"))
        self.actionMoveDown = self._action("actionMoveDown", self.tr("Move &Down"), "down", "Alt+Down",
                                           lambda: self.move_selected(1),
                                           self.tr("Move the selected component down (towards the tip)"))
        self.object_menu, self.object_actions = self._shape_menu(
            self.tr("Add Environment &Object"), "environment", "actionAddObject", lambda k: self.add_object(k),
            self.tr("Add a %1 to the environment"))
        self.shape_menu, self.shape_actions = self._shape_menu(
            self.tr("Add &Shape to Link"), "box", "actionAddShape", lambda k: self.add_shape(k),
            self.tr("Add a %1 to the selected link"))
        self.load_menu = QMenu(self.tr("Add Loa&d"), self)
        self.load_menu.setIcon(icon("loads"))
        self.actionAddForce = self._action("actionAddForce", self.tr("Force"), "force",
                                           slot=lambda: self.add_load("force"),
                                           tip=self.tr("Add a force acting on the selected link"))
        self.actionAddMoment = self._action("actionAddMoment", self.tr("Moment"), "moment",
                                            slot=lambda: self.add_load("moment"),
                                            tip=self.tr("Add a moment acting on the selected link"))
        self.load_menu.addActions([self.actionAddForce, self.actionAddMoment])
        self.add_menu = QMenu(self.tr("&Add"), self)
        self.add_menu.addAction(self.actionAddLink)
        self.add_menu.addMenu(self.shape_menu)
        self.add_menu.addSeparator()
        self.add_menu.addMenu(self.object_menu)
        self.add_menu.addMenu(self.load_menu)

    def structure_actions(self) -> list:
        return [self.actionRemove, self.actionDuplicate, self.actionMoveUp, self.actionMoveDown]

    def _update_actions(self, *_):
        node = self._selected_node()
        kind = node.kind if node else None
        movable = kind in ("link", "shape", "object", "load")
        self.actionRemove.setEnabled(movable)
        self.actionDuplicate.setEnabled(movable)
        if movable and node.owner_list is not None:
            lst = node.owner_list
            i = next((k for k, x in enumerate(lst) if x is node.obj), -1)
            self.actionMoveUp.setEnabled(i > 0)
            self.actionMoveDown.setEnabled(0 <= i < len(lst) - 1)
        else:
            self.actionMoveUp.setEnabled(False)
            self.actionMoveDown.setEnabled(False)
        has_link = self._target_link() is not None
        self.shape_menu.setEnabled(has_link)
        for a in self.shape_actions.values():
            a.setEnabled(has_link)
        has_links = bool(self.document.scene.manipulator.links)
        self.load_menu.setEnabled(has_links)
        self.actionAddForce.setEnabled(has_links)
        self.actionAddMoment.setEnabled(has_links)

    def _selected_node(self):
        return self.view.tree_model.node_of(self.document.selection)

    def _target_link(self) -> Optional[Link]:
        """The selected link, or the link of the selected joint / shape / drive."""
        node = self._selected_node()
        while node is not None and node.kind not in ("link",):
            node = node.parent if node.kind in ("joint", "shape", "drive") else None
        return node.obj if node is not None else None

    # ------------------------------------------------------------------ edits
    def _apply(self, edit: Optional[edits.Edit], text: str):
        """Make a structural edit (``text``: its undo text in the installed language); the component
        it selects."""
        if edit is None:
            return None
        edit.text = text
        self.document.apply_structural(edit)
        return edit.select

    def add_link(self) -> Link:
        links = self.document.scene.manipulator.links
        target = self._target_link()
        index = next((k + 1 for k, l in enumerate(links) if l is target), None)
        edit = edits.add_link(self.document.scene, index)
        link = self._apply(edit, self.tr("Add link '%1'").replace("%1", edit.select.name))
        self.statusMessage.emit(self.tr("Added link '%1'").replace("%1", link.name))
        return link

    def _mesh_file(self) -> Optional[str]:
        src = self.document.scene.source_path or self.document.path
        start = os.path.dirname(src) if src else ""
        path = dialogs.open_mesh(self.window(), start)
        if not path:
            return None
        return mesh_reference(path, self.document.path or self.document.scene.source_path)

    def add_object(self, kind: str, file: Optional[str] = None) -> Optional[EnvironmentObject]:
        if kind == "mesh" and file is None:
            file = self._mesh_file()
            if not file:
                return None
        scene = self.document.scene
        obj = edits.default_object(scene, kind, file)
        text = self.tr("Add %1 '%2'").replace("%1", kind_name(kind)).replace("%2", obj.name)
        self._apply(edits.add_item(scene.environment, obj, text), text)
        self.statusMessage.emit(self.tr("Added environment object '%1'").replace("%1", obj.name))
        return obj

    def add_shape(self, kind: str, file: Optional[str] = None) -> Optional[Shape]:
        link = self._target_link()
        if link is None:
            return None
        if kind == "mesh" and file is None:
            file = self._mesh_file()
            if not file:
                return None
        shape = edits.default_shape(kind, file)
        if kind != "mesh":
            for attr in ("size", "radius", "length"):
                v = getattr(shape, attr)
                if v is not None:
                    setattr(shape, attr, tuple(x * 0.25 for x in v) if isinstance(v, tuple) else v * 0.25)
        text = self.tr("Add %1 to link '%2'").replace("%1", kind_name(kind)).replace("%2", link.name)
        self._apply(edits.add_item(link.shapes, shape, text), text)
        return shape

    def add_load(self, kind: str) -> Optional[Load]:
        scene = self.document.scene
        if not scene.manipulator.links:
            return None
        load = edits.default_load(scene, kind, self._target_link())
        text = self.tr("Add %1 '%2'").replace("%1", kind_name(kind)).replace("%2", load.name)
        self._apply(edits.add_item(scene.loads, load, text), text)
        self.statusMessage.emit(self.tr("Added %1 '%2' on link '%3'").replace("%1", kind_name(kind)).replace(
            "%2", load.name).replace("%3", load.link))
        return load

    def remove_selected(self) -> bool:
        node = self._selected_node()
        if node is None:
            return False
        doc, obj = self.document, node.obj
        if node.kind == "link":
            gone = sum(1 for l in doc.scene.loads if l.link == obj.name)
            text = (self.tr("Remove link '%1' and %n load(s) on it", "", gone) if gone else
                    self.tr("Remove link '%1'")).replace("%1", obj.name)
            self._apply(edits.remove_link(doc.scene, obj), text)
        elif node.kind == "shape":
            link = node.parent.obj
            text = self.tr("Remove visual %1 of link '%2'") if is_visual(node) else self.tr("Remove %1 of link '%2'")
            text = text.replace("%1", kind_name(obj.type)).replace("%2", link.name)
            self._apply(edits.remove_item(node.owner_list, obj, text), text)
            if not doc.contains(doc.selection):
                doc.select(link)
        elif node.kind in ("object", "load"):
            text = self.tr("Remove %1 '%2'").replace("%1", kind_name(node.kind)).replace("%2", obj.name)
            self._apply(edits.remove_item(node.owner_list, obj, text), text)
            if not doc.contains(doc.selection):
                doc.select(node.owner_list)
        else:
            return False
        self.statusMessage.emit(self.document.undo_stack.undoText())
        return True

    def duplicate_selected(self):
        node = self._selected_node()
        if node is None:
            return None
        doc, obj = self.document, node.obj
        if node.kind == "link":
            text = self.tr("Duplicate link '%1'").replace("%1", obj.name)
            return self._apply(edits.duplicate_link(doc.scene, obj), text)
        if node.kind == "shape":
            text = (self.tr("Duplicate visual %1 of link '%2'") if is_visual(node) else
                    self.tr("Duplicate %1 of link '%2'"))
            text = text.replace("%1", kind_name(obj.type)).replace("%2", node.parent.obj.name)
            return self._apply(edits.duplicate_item(node.owner_list, obj, text), text)
        if node.kind in ("object", "load"):
            text = self.tr("Duplicate %1 '%2'").replace("%1", kind_name(node.kind)).replace("%2", obj.name)
            return self._apply(edits.duplicate_item(node.owner_list, obj, text,
                                                    names=[o.name for o in node.owner_list]), text)
        return None

    def move_selected(self, delta: int) -> bool:
        node = self._selected_node()
        if node is None:
            return False
        doc, obj = self.document, node.obj
        if node.kind not in ("link", "shape", "object", "load"):
            return False
        name = getattr(obj, "name", None) or kind_name(obj.type)
        text = (self.tr("Move %1 '%2' up") if delta < 0 else self.tr("Move %1 '%2' down")).replace(
            "%1", self._kind_word(node.kind)).replace("%2", name)
        edit = (edits.move_link(doc.scene, obj, delta) if node.kind == "link" else
                edits.move_item(node.owner_list, obj, delta, text))
        return self._apply(edit, text) is not None

    def _kind_word(self, kind: str) -> str:
        """"link", "shape", "object", "load" in the installed language."""
        return {"link": self.tr("link"), "shape": self.tr("shape")}.get(kind) or kind_name(kind)

    # ------------------------------------------------------------------ context menu
    def context_menu_for(self, node) -> QMenu:
        menu = QMenu(self)
        kind = node.kind if node else None
        if kind in (None, "scene", "manipulator", "link", "joint", "drive", "shape"):
            menu.addAction(self.actionAddLink)
        if kind in ("link", "joint", "drive", "shape"):
            menu.addMenu(self.shape_menu)
        if kind in (None, "scene", "environment", "object"):
            menu.addMenu(self.object_menu)
        if kind in (None, "scene", "loads", "load", "link"):
            menu.addMenu(self.load_menu)
        if kind in ("link", "shape", "object", "load"):
            menu.addSeparator()
            menu.addActions([self.actionDuplicate, self.actionRemove])
            menu.addSeparator()
            menu.addActions([self.actionMoveUp, self.actionMoveDown])
        return menu

    def _context_menu(self, pos) -> None:
        idx = self.view.indexAt(pos)
        if idx.isValid():
            self.view.select_component(self.view.tree_model.component(idx))
            self.document.select(self.view.tree_model.component(idx))
        node = self.view.tree_model.node(idx) if idx.isValid() else None
        self.context_menu_for(node).exec(self.view.viewport().mapToGlobal(pos))


def mesh_reference(path: str, scene_path: Optional[str]) -> str:
    """How a mesh file is written in the scene: relative to the scene file's folder when it has
    one (and the mesh is on the same drive), else absolute."""
    path = os.path.abspath(path)
    if scene_path:
        try:
            return os.path.relpath(path, os.path.dirname(os.path.abspath(scene_path))).replace(os.sep, "/")
        except ValueError:
            pass
    return path
