"""URDF import: a scene whose manipulator is one serial chain of a URDF tree.

What is read, and how
---------------------
- The chain runs from the URDF's root link to the link ``tip`` (default: the one leaf link that
  has a movable joint between it and the root; an error names the leaves when there are
  several). Each movable joint on it (``revolute``, ``continuous`` = revolute without position
  limits, ``prismatic``) becomes one scene link, named after the URDF child link, with a
  URDF-style joint (``origin`` = parent link frame -> joint frame, ``axis``): the scene link frame
  *is* the URDF link frame.
- ``fixed`` joints are merged into their parent: combined mass, centre of mass, and inertia by the
  parallel-axis theorem; shapes kept with their poses re-expressed in the receiving link frame.
- Joints off the chain (branches, anything past the tip) and ``mimic`` joints are locked at
  q = 0 and merged the same way, each with a warning. ``floating`` / ``planar`` joints on the
  chain are an error; off the chain they are locked like the others.
- The root link is fixed to the world: ``manipulator.base`` is the identity and the first scene
  joint's ``origin`` is the fixed transform from the root link frame to that joint. The root
  link and everything fixed to it (the "base group") carry no dynamics; their shapes become
  environment objects named after the URDF link (``base_link``, or ``base_link_1``,
  ``base_link_2``, ... when the link has several shapes), so that collision checks see the base.
- When the tip lies past the last movable joint (fixed joints), ``manipulator.tool`` is the
  last scene link frame -> tip link frame.
- ``<inertial>``: ``origin`` xyz is the centre of mass, its rpy rotates the tensor into the link
  frame (I_link = R I R^T). A link without one is massless, with a warning when it moves with a
  joint. Positive semi-definiteness is checked on the merged bodies: an indefinite tensor on a
  link merged into a body that stays semi-definite (a fixed dummy of a few milligrams), or into
  the base, is a warning. ``<limit>`` lower/upper/velocity/effort go to ``Joint.limits``;
  effort and velocity also to ``Drive.torque_limit`` / ``velocity_limit``; ``<dynamics>``
  damping / friction to ``Drive.viscous_friction`` / ``coulomb_friction``. A non-positive effort
  or velocity (URDF files write 0 for "unspecified") and bounds of magnitude >= 1e15 read as
  "no limit".
- Geometry: box, cylinder (along z, centred, as ours), sphere, mesh (with ``scale``) and the
  ``capsule`` extension. A URDF link's ``<collision>`` elements become the scene link's
  ``shapes`` (for collision checking); when a link has none, its ``<visual>`` ones are used.
  The visual shapes are also kept, merged like the others, in each link's ``visual_shapes``
  (drawn by the 3D view, saved with the scene, not used by collision checks).
  A visual's ``<material>`` colour (its own ``<color rgba>``, else that of the top-level
  ``<material>`` of that name) becomes the shape's ``color`` (textures are not read).
- Mesh files are referenced, never loaded nor copied. ``package://NAME/rest`` is looked up, in
  order, in each folder DIR of ``package_dirs`` as ``DIR/NAME/rest`` then ``DIR/rest`` (DIR is
  the package folder itself), then likewise in the folders of ``ROS_PACKAGE_PATH``, then in the
  URDF file's ancestor folders (an ancestor named NAME, or holding NAME). ``file://`` URIs and
  plain paths are taken relative to the URDF's folder. **Mesh paths are stored absolute**
  (normalised), so they resolve whatever folder the scene is saved to (``os.path.join(folder,
  absolute)`` is the absolute path); ``scene.source_path`` stays ``None`` because the scene has
  no file of its own until it is saved (:func:`rebase_mesh_paths` makes them relative to a
  scene file's folder before saving). A mesh that cannot be found is left out with a warning.
- Unsupported or ignored content is never dropped silently: ``<transmission>``, ``<gazebo>``,
  ``<safety_controller>``, ``<calibration>`` and unknown elements each give a warning.

:func:`urdf_chain_ends` lists the links a chain can end at (for a tip-link chooser).

Besides the warnings (``scene.scene_warnings``, also returned by :func:`import_urdf_with_report`),
the returned scene carries two more attributes that the scene file does not keep: ``urdf_path``
(the absolute path of the URDF read) and ``base_objects`` (the names of the environment objects
made from the base group: the first link touches them by design, so a collision check should
allow those pairs).

Errors are :class:`~raums_gui.model.validation.SceneError` with ``file`` = the URDF path and
``place`` like ``joint 'elbow'.origin.xyz`` or ``link 'base'.inertial``; the problem text ends
with the line number.
"""
from __future__ import annotations

import os
import xml.parsers.expat as expat
from collections import Counter
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from ..model.components import Inertia, Manipulator, Pose, Scene, Shape
from ..model.validation import Finding, SceneError, validate_scene
from .meshes import rebased_mesh_files
from .urdf_inertial import indefinite
from .urdf_merge import base_objects, link_owners, pose_of, scene_link
from .reading import read_input

MOVABLE = ("revolute", "continuous", "prismatic")
JOINT_KINDS = ("revolute", "continuous", "prismatic", "fixed", "floating", "planar")
NO_LIMIT = 1e15  # bounds at least this large read as "no limit" (export writes 1e16)


# --------------------------------------------------------------------------- XML with lines


class _Node:
    """A minimal XML element that remembers its line."""

    __slots__ = ("tag", "attrib", "children", "line")

    def __init__(self, tag, attrib, line):
        self.tag = tag
        self.attrib = attrib
        self.children = []
        self.line = line

    def get(self, key, default=None):
        return self.attrib.get(key, default)

    def find(self, tag):
        for c in self.children:
            if c.tag == tag:
                return c
        return None

    def findall(self, tag):
        return [c for c in self.children if c.tag == tag]


def _parse_xml(data: bytes, file: str) -> _Node:
    parser = expat.ParserCreate()
    stack: list[_Node] = []
    root: list[_Node] = []

    def start(tag, attrs):
        node = _Node(tag, attrs, parser.CurrentLineNumber)
        if stack:
            stack[-1].children.append(node)
        else:
            root.append(node)
        stack.append(node)

    def end(tag):
        stack.pop()

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    try:
        parser.Parse(data, True)
    except expat.ExpatError as e:
        raise SceneError(
            f"line {e.lineno}, column {e.offset + 1}", f"not well-formed XML: {expat.ErrorString(e.code)}", file
        ) from None
    return root[0]


# --------------------------------------------------------------------------- parsed URDF


@dataclass
class _Geom:
    shape: Shape
    place: str


@dataclass
class _ULink:
    name: str
    line: int
    mass: float = 0.0
    has_inertial: bool = False
    indefinite: Optional[list] = None  # the eigenvalues (kg·m²) of a tensor that is not semi-definite
    inertial_T: np.ndarray = field(default_factory=lambda: np.eye(4))  # link -> inertial frame
    inertia: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))  # in the inertial frame
    collisions: list = field(default_factory=list)  # [_Geom]
    visuals: list = field(default_factory=list)


@dataclass
class _UJoint:
    name: str
    type: str
    line: int
    parent: str
    child: str
    origin: Pose
    T: np.ndarray  # parent link frame -> joint frame (= child link frame at q = 0)
    axis: tuple = (1.0, 0.0, 0.0)
    lower: Optional[float] = None
    upper: Optional[float] = None
    effort: Optional[float] = None
    velocity: Optional[float] = None
    damping: float = 0.0
    friction: float = 0.0
    mimic: Optional[str] = None


class _Context:
    def __init__(self, file: str, package_dirs):
        self.file = file
        self.folder = os.path.dirname(os.path.abspath(file))
        if isinstance(package_dirs, (str, os.PathLike)):
            package_dirs = [package_dirs]
        self.package_dirs = [os.path.abspath(os.fspath(d)) for d in package_dirs or ()]
        self.ros_dirs = [d for d in os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep) if d]
        self.warnings: list[Finding] = []
        self.ignored: Counter = Counter()  # (what, where) -> count
        self.materials: dict = {}  # top-level <material> name -> rgba
        self._resolved: dict = {}

    def error(self, place, problem, line=None):
        suffix = f" (line {line})" if line else ""
        return SceneError(place, problem + suffix, self.file)

    def warn(self, place, code, *args):
        """A warning of ``code`` (model.validation_messages.READING) with ``args`` at ``place``."""
        self.warnings.append(Finding.coded("warning", place, code, *args))

    # ------------------------------------------------------------------ numbers

    def floats(self, node, attr, n, place, default=None):
        text = node.get(attr)
        if text is None:
            if default is None:
                raise self.error(place, f"missing attribute '{attr}'", node.line)
            return default
        parts = text.split()
        if len(parts) != n:
            raise self.error(place, f"expected {n} numbers, got {text!r}", node.line)
        out = []
        for p in parts:
            try:
                v = float(p)
            except ValueError:
                raise self.error(place, f"not a number: {p!r}", node.line) from None
            if not np.isfinite(v):
                raise self.error(place, f"must be finite, got {p!r}", node.line)
            out.append(v)
        return tuple(out)

    def number(self, node, attr, place, default=None, required=True):
        if node.get(attr) is None and not required:
            return default
        return self.floats(node, attr, 1, place)[0]

    def pose(self, parent, place) -> Pose:
        o = parent.find("origin")
        if o is None:
            return Pose()
        return Pose(
            self.floats(o, "xyz", 3, f"{place}.origin.xyz", (0.0, 0.0, 0.0)),
            self.floats(o, "rpy", 3, f"{place}.origin.rpy", (0.0, 0.0, 0.0)),
        )

    # ------------------------------------------------------------------ meshes

    def resolve(self, uri: str):
        """Absolute path of a mesh URI, or (None, where it was looked for)."""
        if uri in self._resolved:
            return self._resolved[uri]
        tried = []
        found = None
        if uri.startswith("package://"):
            rest = uri[len("package://"):]
            name, _, sub = rest.partition("/")
            dirs = self.package_dirs + self.ros_dirs
            for d in dirs:
                tried += [os.path.join(d, name, sub), os.path.join(d, sub)]
            a = self.folder
            while True:
                if os.path.basename(a) == name:
                    tried.append(os.path.join(a, sub))
                tried.append(os.path.join(a, name, sub))
                up = os.path.dirname(a)
                if up == a:
                    break
                a = up
        elif uri.startswith("file://"):
            p = uri[len("file://"):]
            tried.append(p if os.path.isabs(p) else os.path.join(self.folder, p))
        elif "://" in uri:
            tried = []
        else:
            tried.append(uri if os.path.isabs(uri) else os.path.join(self.folder, uri))
        for t in tried:
            if os.path.isfile(t):
                found = os.path.normpath(os.path.abspath(t))
                break
        self._resolved[uri] = (found, tried)
        return found, tried


# --------------------------------------------------------------------------- reading elements


def _geometry(ctx: _Context, el, place) -> Optional[Shape]:
    g = el.find("geometry")
    if g is None or not g.children:
        ctx.warn(place, "urdf-no-geometry", el.line)
        return None
    kind = g.children[0]
    gp = f"{place}.geometry.{kind.tag}"
    origin = ctx.pose(el, place)

    def positive(values, what):
        if any(v <= 0 for v in values):
            ctx.warn(gp, "urdf-not-positive", what, list(values), kind.line)
            return False
        return True

    if kind.tag == "box":
        size = ctx.floats(kind, "size", 3, f"{gp}.size")
        return Shape("box", size=size, origin=origin) if positive(size, "size") else None
    if kind.tag == "sphere":
        r = ctx.number(kind, "radius", f"{gp}.radius")
        return Shape("sphere", radius=r, origin=origin) if positive([r], "radius") else None
    if kind.tag in ("cylinder", "capsule"):
        r = ctx.number(kind, "radius", f"{gp}.radius")
        length = ctx.number(kind, "length", f"{gp}.length")
        if not positive([r], "radius") or not (length >= 0 if kind.tag == "capsule" else positive([length], "length")):
            return None
        return Shape(kind.tag, radius=r, length=length, origin=origin)
    if kind.tag == "mesh":
        uri = kind.get("filename")
        if not uri:
            raise ctx.error(f"{gp}.filename", "a mesh needs a filename", kind.line)
        text = kind.get("scale")
        if text is not None and len(text.split()) == 1:
            s = ctx.floats(kind, "scale", 1, f"{gp}.scale")[0]
            scale = (s, s, s)
        else:
            scale = ctx.floats(kind, "scale", 3, f"{gp}.scale", (1.0, 1.0, 1.0))
        if any(v == 0 for v in scale):
            ctx.warn(gp, "urdf-zero-scale", list(scale), kind.line)
            return None
        path, tried = ctx.resolve(uri)
        if path is None:
            kind_of = "-package" if uri.startswith("package://") else "-scheme" if "://" in uri else ""
            hint = (uri[len("package://"):].partition("/")[0],) if kind_of == "-package" else ()
            if tried:
                looked = f"{', '.join(repr(t) for t in tried[:4])}{', ...' if len(tried) > 4 else ''}"
                ctx.warn(gp, f"urdf-mesh-missing{kind_of}", repr(uri), looked, *hint, kind.line)
            else:
                ctx.warn(gp, f"urdf-mesh-unresolved{kind_of}", repr(uri), *hint, kind.line)
            return None
        return Shape("mesh", file=path, scale=tuple(float(v) for v in scale), origin=origin)
    ctx.warn(gp, "urdf-unsupported-geometry", kind.tag, kind.line)
    return None


LINK_CHILDREN = ("inertial", "visual", "collision")
IGNORED_CODES = {"in links": "urdf-ignored-in-links", "in joints": "urdf-ignored-in-joints",
                 "at the top level": "urdf-ignored-at-top"}  # where an element was ignored -> its warning


def _rgba(ctx: _Context, color_el, place) -> tuple:
    rgba = ctx.floats(color_el, "rgba", 4, f"{place}.color.rgba")
    if any(not 0.0 <= v <= 1.0 for v in rgba):
        ctx.warn(place, "urdf-colour-clipped", list(rgba), color_el.line)
    return tuple(min(max(float(v), 0.0), 1.0) for v in rgba)


def _material_color(ctx: _Context, visual_el, place) -> Optional[tuple]:
    """The rgba (0..1) of a ``<visual>``'s ``<material>``: its own ``<color>``, else the named
    top-level material's; None without either (a texture only, say)."""
    m = visual_el.find("material")
    if m is None:
        return None
    c = m.find("color")
    if c is not None:
        return _rgba(ctx, c, place)
    return ctx.materials.get(m.get("name"))


def _top_level_materials(ctx: _Context, root) -> dict:
    """name -> rgba of the robot's top-level ``<material>`` elements that give a colour."""
    out = {}
    for el in root.children:
        if el.tag == "material" and el.get("name") and el.find("color") is not None:
            out[el.get("name")] = _rgba(ctx, el.find("color"), f"material '{el.get('name')}'")
    return out


def _link(ctx: _Context, el) -> _ULink:
    name = el.get("name")
    if not name:
        raise ctx.error("link", "a <link> needs a name", el.line)
    place = f"link '{name}'"
    ul = _ULink(name, el.line)
    inertials = el.findall("inertial")
    if len(inertials) > 1:
        raise ctx.error(f"{place}.inertial", "more than one <inertial>", inertials[1].line)
    if inertials:
        ie = inertials[0]
        ip = f"{place}.inertial"
        pose = ctx.pose(ie, ip)
        me = ie.find("mass")
        if me is None:
            raise ctx.error(f"{ip}.mass", "missing <mass value=...>", ie.line)
        m = ctx.number(me, "value", f"{ip}.mass")
        if m < 0:
            raise ctx.error(f"{ip}.mass", f"must not be negative, got {m}", me.line)
        te = ie.find("inertia")
        if te is None:
            raise ctx.error(f"{ip}.inertia", "missing <inertia ixx=... iyy=... izz=... ixy=... ixz=... iyz=...>", ie.line)
        v = {k: ctx.number(te, k, f"{ip}.inertia.{k}") for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")}
        I = Inertia(**v).matrix()
        ul.indefinite = indefinite(I)
        ul.has_inertial = True
        ul.mass = m
        ul.inertial_T = pose.matrix()
        ul.inertia = I
    for kind in ("collision", "visual"):
        for k, ge in enumerate(el.findall(kind)):
            s = _geometry(ctx, ge, f"{place}.{kind}[{k}]")
            if s is not None and kind == "visual":
                s.color = _material_color(ctx, ge, f"{place}.visual[{k}].material")
            if s is not None:
                getattr(ul, kind + "s").append(_Geom(s, f"{place}.{kind}[{k}]"))
    for c in el.children:
        if c.tag not in LINK_CHILDREN:
            ctx.ignored[(f"<{c.tag}>", "in links")] += 1
    return ul


JOINT_CHILDREN = ("origin", "parent", "child", "axis", "limit", "dynamics", "mimic")


def _bound(v):
    return None if v is None or abs(v) >= NO_LIMIT else v


def _joint(ctx: _Context, el) -> _UJoint:
    name = el.get("name")
    if not name:
        raise ctx.error("joint", "a <joint> needs a name", el.line)
    place = f"joint '{name}'"
    jtype = el.get("type")
    if jtype is None:
        raise ctx.error(f"{place}.type", "missing joint type", el.line)
    if jtype not in JOINT_KINDS:
        raise ctx.error(f"{place}.type", f"unknown joint type {jtype!r} (URDF has {', '.join(JOINT_KINDS)})", el.line)
    ends = {}
    for end in ("parent", "child"):
        e = el.find(end)
        if e is None or not e.get("link"):
            raise ctx.error(f"{place}.{end}", f"missing <{end} link=...>", el.line)
        ends[end] = e.get("link")
    origin = ctx.pose(el, place)
    j = _UJoint(name, jtype, el.line, ends["parent"], ends["child"], origin, origin.matrix())
    if jtype in MOVABLE:
        ae = el.find("axis")
        if ae is not None:
            j.axis = ctx.floats(ae, "xyz", 3, f"{place}.axis.xyz", (1.0, 0.0, 0.0))
            if np.linalg.norm(j.axis) < 1e-12:
                raise ctx.error(f"{place}.axis", "the axis must not be the zero vector", ae.line)
        le = el.find("limit")
        if le is not None:
            lp = f"{place}.limit"
            if jtype != "continuous":
                j.lower = _bound(ctx.number(le, "lower", f"{lp}.lower", required=False))
                j.upper = _bound(ctx.number(le, "upper", f"{lp}.upper", required=False))
                missing = [k for k in ("lower", "upper") if le.get(k) is None]
                if len(missing) == 2:
                    ctx.warn(lp, "urdf-no-bounds", le.line)
                elif missing:
                    ctx.warn(lp, "urdf-no-bound", missing[0], le.line)
                if j.lower is not None and j.upper is not None and j.lower > j.upper:
                    raise ctx.error(lp, f"lower ({j.lower}) is above upper ({j.upper})", le.line)
            for k in ("effort", "velocity"):
                v = ctx.number(le, k, f"{lp}.{k}", required=False)
                if v is not None and v < 0:
                    ctx.warn(f"{lp}.{k}", "urdf-negative-limit", v, le.line)
                setattr(j, k, v if v is not None and v > 0 else None)
        elif jtype != "continuous":
            ctx.warn(place, "urdf-no-limit", jtype, el.line)
        de = el.find("dynamics")
        if de is not None:
            for k in ("damping", "friction"):
                v = ctx.number(de, k, f"{place}.dynamics.{k}", default=0.0, required=False)
                if v < 0:
                    raise ctx.error(f"{place}.dynamics.{k}", f"must not be negative, got {v}", de.line)
                setattr(j, k, v)
        me = el.find("mimic")
        if me is not None:
            j.mimic = me.get("joint") or "?"
    for c in el.children:
        if c.tag not in JOINT_CHILDREN:
            ctx.ignored[(f"<{c.tag}>", "in joints")] += 1
    return j


# --------------------------------------------------------------------------- building


def _read(path) -> tuple[str, _Node]:
    file = os.fspath(path)
    root = _parse_xml(read_input(file), file)
    return file, root


@dataclass
class _Tree:
    """A parsed URDF: its links and joints, and the tree they form."""

    ctx: "_Context"
    file: str
    root: _Node  # the <robot> element
    links: dict  # name -> _ULink
    joints: dict  # name -> _UJoint
    children: dict  # link name -> [_UJoint whose parent it is]
    parent_joint: dict  # link name -> its parent _UJoint
    order: list  # link names, root first, parents before children
    root_name: str

    def path_to(self, name) -> list:
        """The joints from the root link to link ``name``, root first."""
        path = []
        while name in self.parent_joint:
            j = self.parent_joint[name]
            path.append(j)
            name = j.parent
        return path[::-1]

    def movable_joints(self, name) -> list:
        return [j for j in self.path_to(name) if j.type in MOVABLE and j.mimic is None]


def _read_tree(path, package_dirs) -> _Tree:
    file, root = _read(path)
    ctx = _Context(file, package_dirs)
    if root.tag != "robot":
        raise ctx.error(f"line {root.line}", f"the top element is <{root.tag}>, expected <robot>")
    tags = set()

    stack = [root]  # a loop, not recursion: nesting depth is the file's to choose
    while stack:
        n = stack.pop()
        tags.add(n.tag)
        stack.extend(n.children)
    xacro = sorted(t for t in tags if t.startswith("xacro:"))
    if xacro:
        raise ctx.error(
            "robot", f"this is a xacro file (it has <{xacro[0]}>): expand it first, e.g. 'xacro FILE.xacro > FILE.urdf'"
        )

    ctx.materials = _top_level_materials(ctx, root)
    links: dict[str, _ULink] = {}
    joints: dict[str, _UJoint] = {}
    transmissions = []
    for el in root.children:
        if el.tag == "link":
            ul = _link(ctx, el)
            if ul.name in links:
                raise ctx.error(f"link '{ul.name}'", f"a second link with this name (the first is at line {links[ul.name].line})", el.line)
            links[ul.name] = ul
        elif el.tag == "joint":
            uj = _joint(ctx, el)
            if uj.name in joints:
                raise ctx.error(f"joint '{uj.name}'", f"a second joint with this name (the first is at line {joints[uj.name].line})", el.line)
            joints[uj.name] = uj
        elif el.tag == "transmission":
            transmissions.append(el.get("name") or f"line {el.line}")
        elif el.tag == "material":
            pass  # read first, into ctx.materials
        else:
            ctx.ignored[(f"<{el.tag}>", "at the top level")] += 1
    if transmissions:
        ctx.warn("robot", "urdf-transmissions", len(transmissions), ", ".join(transmissions))
    for (what, where), count in sorted(ctx.ignored.items()):
        ctx.warn("robot", IGNORED_CODES[where], count, what)
    if not links:
        raise ctx.error("robot", "the URDF has no links")

    # ------------------------------------------------------------------ the tree
    parent_joint: dict[str, _UJoint] = {}
    children: dict[str, list] = {name: [] for name in links}
    for j in joints.values():
        for end in ("parent", "child"):
            ln = getattr(j, end)
            if ln not in links:
                raise ctx.error(f"joint '{j.name}'.{end}", f"no link named {ln!r}", j.line)
        if j.child in parent_joint:
            raise ctx.error(
                f"joint '{j.name}'.child",
                f"link '{j.child}' already has a parent joint '{parent_joint[j.child].name}' (a URDF is a tree)",
                j.line,
            )
        parent_joint[j.child] = j
        children[j.parent].append(j)
    roots = [n for n in links if n not in parent_joint]
    if len(roots) != 1:
        raise ctx.error("robot", f"expected one root link, found {len(roots)}"
                        + (f": {', '.join(roots)} (the links must form one tree)" if roots else " (the joints form a loop)"))
    root_name = roots[0]
    order = [root_name]
    for name in order:
        order.extend(j.child for j in children[name])
    if len(order) != len(links):
        lost = [n for n in links if n not in set(order)]
        raise ctx.error("robot", f"links not connected to the root '{root_name}' (a loop of joints): {', '.join(lost)}")

    return _Tree(ctx, file, root, links, joints, children, parent_joint, order, root_name)


@dataclass(frozen=True)
class ChainEnd:
    """A link a chain can end at: its name, the movable joints from the root to it (their names,
    root first), and whether it is a leaf of the URDF tree."""

    link: str
    joints: tuple
    leaf: bool

    def describe(self) -> str:
        return f"{self.link} — {len(self.joints)} joint{'s' if len(self.joints) != 1 else ''}" + ("" if self.leaf else " (not a leaf)")


def urdf_chain_ends(path, package_dirs=()) -> list:
    """Every link of the URDF at ``path`` with at least one movable joint between the root and
    it, as :class:`ChainEnd`: the leaves first (longest chain first), then the inner links in
    tree order. The first is the leaf :func:`import_urdf` takes by default when it is the only
    one. Raises :class:`~raums_gui.model.validation.SceneError` for a file it cannot read."""
    tree = _read_tree(path, package_dirs)
    ends = []
    for name in tree.order:
        joints = tuple(j.name for j in tree.movable_joints(name))
        if joints:
            ends.append(ChainEnd(name, joints, not tree.children[name]))
    leaves = sorted((e for e in ends if e.leaf), key=lambda e: -len(e.joints))
    return leaves + [e for e in ends if not e.leaf]


def _some(names: list, shown: int = 10) -> str:
    """The first ``shown`` names, then how many more (a message stays one readable line)."""
    more = f" … and {len(names) - shown:,} more" if len(names) > shown else ""
    return ", ".join(names[:shown]) + more


def _chosen_tip(tree: _Tree, tip) -> str:
    """The chain's end link: ``tip`` checked, or the one leaf link with a movable joint above it."""
    ctx, order = tree.ctx, tree.order
    if tip is None:
        leaves = [n for n in order if not tree.children[n] and any(j.type != "fixed" for j in tree.path_to(n))]
        if not leaves:
            raise ctx.error("robot", f"the URDF has no movable joint (root link '{tree.root_name}')")
        if len(leaves) > 1:
            raise ctx.error(
                "tip", f"the URDF has {len(leaves)} leaf links: {_some(leaves)}; choose the chain's end with tip=LINK (--tip LINK)"
            )
        return leaves[0]
    if tip not in tree.links:
        raise ctx.error(f"link '{tip}'", f"no such link in the URDF (tip); its links are: {_some(order)}")
    return tip


def _body_joints(tree: _Tree, tip: str) -> list:
    """The movable joints from the root to ``tip`` (one scene link each); errors for an unsupported chain."""
    for j in tree.path_to(tip):
        if j.type in ("floating", "planar"):
            raise tree.ctx.error(
                f"joint '{j.name}'",
                f"a {j.type} joint on the chain from '{tree.root_name}' to '{tip}' is not supported (only revolute, "
                "continuous, prismatic and fixed); make it fixed or choose another tip",
                j.line,
            )
    body_joints = tree.movable_joints(tip)
    if not body_joints:
        raise tree.ctx.error(f"link '{tip}'", f"there is no movable joint between the root link '{tree.root_name}' and it")
    return body_joints


def _validated(ctx: _Context, scene: Scene) -> None:
    """Raise on the scene's validation errors; add its warnings to ``ctx.warnings``."""
    findings = validate_scene(scene)
    for f in findings:
        if f.severity == "error":
            raise SceneError(f"scene {f.place}", f"{f.problem} (after merging the URDF links)", ctx.file)
    ctx.warnings += [f for f in findings if f.severity == "warning"]


def import_urdf_with_report(path, tip=None, package_dirs=()):
    """Import a URDF (see the module docstring). Returns ``(scene, warnings)``, the warnings a
    list of :class:`~raums_gui.model.validation.Finding` (``str(w)`` reads "place: problem")."""
    tree = _read_tree(path, package_dirs)
    ctx = tree.ctx
    tip = _chosen_tip(tree, tip)
    body_joints = _body_joints(tree, tip)
    owner = link_owners(tree, tip, body_joints)
    parts: dict[int, list] = {}  # body index (-1: the base group) -> its (owner_T_link, exact, _ULink)
    for name in tree.order:
        k, T, exact = owner[name]
        parts.setdefault(k, []).append((T, exact, tree.links[name]))

    places = {}  # scene place of a collision shape -> the URDF element it came from
    scene_links = [scene_link(ctx, k, j, owner, parts.get(k, []), places) for k, j in enumerate(body_joints)]
    _, T_tip, exact_tip = owner[tip]
    tool = Pose() if exact_tip else pose_of(T_tip)
    environment = base_objects(ctx, parts.get(-1, []), set(l.name for l in scene_links), places)

    robot_name = tree.root.get("name") or os.path.splitext(os.path.basename(tree.file))[0]
    scene = Scene(
        name=robot_name,
        manipulator=Manipulator(name=robot_name, base=Pose(), links=scene_links, tool=tool,
                                # the first link sits on the base by design
                                allowed_collisions=[(scene_links[0].name, o.name) for o in environment] if scene_links else []),
        environment=environment,
    )
    _validated(ctx, scene)
    scene.source_path = None
    scene.scene_warnings = list(ctx.warnings)
    scene.urdf_path = os.path.abspath(tree.file)
    scene.base_objects = [o.name for o in environment]
    scene.urdf_places = places
    return scene, list(ctx.warnings)


def in_urdf_terms(scene: Scene, error: SceneError, file=None) -> SceneError:
    """``error`` about a shape of a scene imported from a URDF, placed at the URDF element that
    shape came from (the user never wrote the scene's place) in ``file`` (default: the URDF's
    absolute path); other errors as they are."""
    places = getattr(scene, "urdf_places", {})
    for place, urdf_place in places.items():
        if error.place == place or error.place.startswith(place + "."):
            return SceneError(urdf_place + error.place[len(place):], error.problem, file or scene.urdf_path)
    return error


def import_urdf(path, tip=None, package_dirs=()) -> Scene:
    """A scene whose manipulator is the URDF's chain from its root to ``tip`` (see the module
    docstring). The warnings are in ``scene.scene_warnings`` (a list of
    :class:`~raums_gui.model.validation.Finding`); errors raise
    :class:`~raums_gui.model.validation.SceneError`."""
    scene, _ = import_urdf_with_report(path, tip=tip, package_dirs=package_dirs)
    return scene


def rebase_mesh_paths(scene: Scene, scene_file) -> Scene:
    """Make the scene's mesh paths (absolute ones too) relative to the folder of ``scene_file``
    (where the scene is about to be saved) when they lie on the same drive; in place, returns
    the scene."""
    for shape, file in rebased_mesh_files(scene, scene.source_path, scene_file, absolute_too=True):
        shape.file = file
    return scene
