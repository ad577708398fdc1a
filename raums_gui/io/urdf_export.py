"""URDF export: a scene's manipulator as a URDF file.

Frames. The manipulator is compiled first (:func:`~raums_gui.model.robot.compile_manipulator`),
so DH (standard or modified) and URDF-style joints are treated alike. URDF requires each child
link frame to be its joint frame moved about (or along) a fixed axis through its origin. The
exported URDF link frame is the scene's link frame whenever that holds — URDF-style joints
(origin and axis written as given), modified-DH joints, prismatic joints, standard-DH joints with
a = 0 — and otherwise (standard DH with a != 0) the compiled body frame (the joint frame after
the motion, axis z). Centre of mass, inertia and shapes are re-expressed in the exported frames
(the inertia keeps its entries, its frame rotation going into the ``<inertial>`` origin rpy).

- A root link ``base_link`` (renamed if a scene link has that name) is the world frame; the
  manipulator's base pose goes into the first joint's origin. The tool point becomes a fixed
  joint to a link ``tool`` unless it is the last exported link frame itself (so a re-import,
  whose default tip is then that link, has the same tool).
- Revolute joints without position limits are written ``continuous``. URDF needs both bounds on
  revolute and prismatic joints: a missing one is written as +-1e16, which the importer reads back
  as "no limit". Effort and velocity come from ``limits`` or else the drive's torque/velocity
  limit; unknown ones are written 0 (URDF's "unspecified", read back as no limit).
  Drive viscous and Coulomb friction go to ``<dynamics damping friction>`` (an asymmetric Coulomb
  pair as its mean, with a warning: URDF has one friction value); gear ratio and rotor inertia have
  no URDF element (a warning says so).
- Shapes go to ``<collision>`` and, unless the links carry a ``visual_shapes`` list, to
  ``<visual>`` too. A capsule, which URDF lacks, is written as its exact union: a cylinder and
  two spheres. Mesh files are referenced relative to the output file's folder (absolute when on
  another drive), not copied. A visual shape's ``color`` becomes its ``<material>``.
- Environment objects, loads and the problems' inputs are not part of a URDF (a warning lists
  the objects left out).

The file is written atomically; :func:`export_urdf` returns the warnings (a list of
:class:`~raums_gui.model.validation.Finding`).
"""
from __future__ import annotations

import os
from xml.sax.saxutils import quoteattr

import numpy as np

from ..model.components import Drive, Manipulator, Pose, Scene, Shape
from ..model.robot import REVOLUTE, compile_manipulator
from ..model.validation import Finding, raise_on_errors, validate_scene
from ..spatial import inverse, matrix_to_rpy, trans_z
from .atomic import atomic_write_text

BIG = 1e16  # written for a missing bound (the importer reads |bound| >= 1e15 as none)


def _f(v) -> str:
    return repr(float(v))


def _vec(vs) -> str:
    return " ".join(_f(v) for v in vs)


def _origin_xml(T=None, pose: Pose | None = None) -> str:
    if pose is not None:
        xyz, rpy = pose.xyz, pose.rpy
    else:
        xyz, rpy = T[:3, 3], matrix_to_rpy(T[:3, :3])
    return f'<origin xyz="{_vec(xyz)}" rpy="{_vec(rpy)}"/>'


def _is_identity(T) -> bool:
    return bool(np.array_equal(T, np.eye(4)))


def _motion_keeps_frame(B, joint_type) -> bool:
    """Whether the link frame (``B`` = body_T_link) can be a URDF child frame: the motion
    conjugated by B must be about/along a fixed axis through the link frame's origin."""
    if joint_type != REVOLUTE:
        return True
    scale = 1.0 + float(np.abs(B[:3, 3]).max())
    return abs(B[0, 3]) <= 1e-15 * scale and abs(B[1, 3]) <= 1e-15 * scale


class _Writer:
    def __init__(self, out_dir, scene_dir):
        self.out_dir = out_dir
        self.scene_dir = scene_dir
        self.lines: list[str] = []

    def add(self, indent, text):
        self.lines.append("  " * indent + text)

    def mesh_path(self, file: str) -> str:
        p = file if os.path.isabs(file) else os.path.join(self.scene_dir, file)
        p = os.path.normpath(os.path.abspath(p))
        try:
            return os.path.relpath(p, self.out_dir).replace(os.sep, "/")
        except ValueError:
            return p

    def geometry(self, indent, kind, s: Shape, T_origin):
        """One <collision>/<visual> (several for a capsule); T_origin = F_T_shape or None (exact pose)."""
        pieces = []
        if s.type == "capsule":
            base = T_origin if T_origin is not None else s.origin.matrix()
            pieces.append((base, f'<cylinder radius="{_f(s.radius)}" length="{_f(s.length)}"/>'))
            for sign in (1.0, -1.0):
                pieces.append((base @ trans_z(sign * s.length / 2.0), f'<sphere radius="{_f(s.radius)}"/>'))
        else:
            if s.type == "box":
                g = f'<box size="{_vec(s.size)}"/>'
            elif s.type == "sphere":
                g = f'<sphere radius="{_f(s.radius)}"/>'
            elif s.type == "cylinder":
                g = f'<cylinder radius="{_f(s.radius)}" length="{_f(s.length)}"/>'
            else:
                scale = "" if tuple(s.scale) == (1.0, 1.0, 1.0) else f' scale="{_vec(s.scale)}"'
                g = f"<mesh filename={quoteattr(self.mesh_path(s.file))}{scale}/>"
            pieces.append((T_origin, g))
        for T, g in pieces:
            self.add(indent, f"<{kind}>")
            self.add(indent + 1, _origin_xml(T) if T is not None else _origin_xml(pose=s.origin))
            self.add(indent + 1, "<geometry>")
            self.add(indent + 2, g)
            self.add(indent + 1, "</geometry>")
            if kind == "visual" and s.color is not None:
                name = "#" + "".join(f"{round(255 * v):02x}" for v in s.color)
                self.add(indent + 1, f'<material name="{name}"><color rgba="{_vec(s.color)}"/></material>')
            self.add(indent, f"</{kind}>")


def _export_frames(model) -> tuple[list, list]:
    """Per link, body_T_F (F the exported URDF link frame) and whether F is the scene link frame."""
    E, same = [], []
    for i in range(model.n):
        B = model.body_T_link[i]
        keeps = _motion_keeps_frame(B, model.joint_type[i])
        E.append(B if keeps else np.eye(4))
        same.append(keeps)
    return E, same


def _joint_origin_axis(m: Manipulator, model, E: list, same: list, i: int) -> tuple[str, np.ndarray]:
    """Joint ``i``'s ``<origin>`` (previous exported frame -> joint frame) and unit axis in its frame F."""
    j = m.links[i].joint
    urdf_style = j.dh is None
    prev_same = (i == 0 and m.base.is_identity()) or (i > 0 and same[i - 1])
    if urdf_style and same[i] and prev_same and j.origin is not None:
        origin = _origin_xml(pose=j.origin)
    else:
        E_prev_inv = np.eye(4) if i == 0 else inverse(E[i - 1])
        origin = _origin_xml(E_prev_inv @ model.parent_T_joint[i] @ E[i])
    if urdf_style and same[i]:
        a = np.asarray(j.axis if j.axis is not None else (0.0, 0.0, 1.0), dtype=float)
        axis = a / np.linalg.norm(a)
    else:
        axis = E[i][:3, :3].T @ np.array([0.0, 0.0, 1.0])
    return origin, axis


def _write_link(w: _Writer, link, G: np.ndarray) -> None:
    """The ``<link>`` of a scene link: inertial data and shapes in the exported frame F (``G`` = F_T_link)."""
    w.add(1, f"<link name={quoteattr(link.name)}>")
    w.add(2, "<inertial>")
    if _is_identity(G):
        w.add(3, _origin_xml(pose=Pose(tuple(link.com), (0.0, 0.0, 0.0))))
    else:
        T_in = G.copy()
        T_in[:3, 3] = G[:3, :3] @ np.asarray(link.com, dtype=float) + G[:3, 3]
        w.add(3, _origin_xml(T_in))
    w.add(3, f'<mass value="{_f(link.mass)}"/>')
    I = link.inertia
    w.add(3, f'<inertia ixx="{_f(I.ixx)}" ixy="{_f(I.ixy)}" ixz="{_f(I.ixz)}" '
             f'iyy="{_f(I.iyy)}" iyz="{_f(I.iyz)}" izz="{_f(I.izz)}"/>')
    w.add(2, "</inertial>")
    visuals = getattr(link, "visual_shapes", None)
    for kind, shapes in (("visual", link.shapes if visuals is None else visuals), ("collision", link.shapes)):
        for s in shapes:
            w.geometry(2, kind, s, None if _is_identity(G) else G @ s.origin.matrix())
    w.add(1, "</link>")


def _write_dynamics(w: _Writer, i: int, d: Drive, warnings: list) -> None:
    """The ``<dynamics>`` of link ``i``'s drive ``d``; warnings for what URDF cannot hold."""
    c_pos, c_neg = d.coulomb_pair
    friction = 0.5 * (c_pos + c_neg)  # exactly c when both are c
    if c_pos != c_neg:
        warnings.append(Finding.coded("warning", f"manipulator.links[{i}].drive.coulomb_friction",
                                      "urdf-export-coulomb-mean", f"{c_pos:g}", f"{c_neg:g}", f"{friction:g}"))
    if d.viscous_friction or friction:
        w.add(2, f'<dynamics damping="{_f(d.viscous_friction)}" friction="{_f(friction)}"/>')
    default = Drive()
    lost = tuple(k for k in ("gear_ratio", "rotor_inertia") if getattr(d, k) != getattr(default, k))
    if lost:
        code = {("gear_ratio",): "urdf-export-gear-ratio", ("rotor_inertia",): "urdf-export-rotor-inertia"}.get(
            lost, "urdf-export-drive")
        warnings.append(Finding.coded("warning", f"manipulator.links[{i}].drive", code))


def _write_joint(w: _Writer, i: int, link, joint_type, parent: str, origin: str, axis, warnings: list) -> None:
    """The ``<joint>`` from link ``parent`` to scene link ``i`` (``joint_type`` its compiled type)."""
    lim = link.joint.limits
    if joint_type == REVOLUTE and lim.lower is None and lim.upper is None:
        jtype = "continuous"
    else:
        jtype = "revolute" if joint_type == REVOLUTE else "prismatic"
    w.add(1, f"<joint name={quoteattr(link.name + '_joint')} type=\"{jtype}\">")
    w.add(2, f"<parent link={quoteattr(parent)}/>")
    w.add(2, f"<child link={quoteattr(link.name)}/>")
    w.add(2, origin)
    w.add(2, f'<axis xyz="{_vec(axis)}"/>')
    effort = lim.effort if lim.effort is not None else link.drive.torque_limit
    velocity = lim.velocity if lim.velocity is not None else link.drive.velocity_limit
    attrs = ""
    if jtype != "continuous":
        if (lim.lower is None) != (lim.upper is None) and jtype == "revolute":
            warnings.append(Finding.coded("warning", f"manipulator.links[{i}].joint.limits", "urdf-export-one-sided",
                                          f"{BIG:g}"))
        lower = -BIG if lim.lower is None else lim.lower
        upper = BIG if lim.upper is None else lim.upper
        attrs = f'lower="{_f(lower)}" upper="{_f(upper)}" '
    w.add(2, f'<limit {attrs}effort="{_f(effort or 0.0)}" velocity="{_f(velocity or 0.0)}"/>')
    _write_dynamics(w, i, link.drive, warnings)
    w.add(1, "</joint>")


def _write_tool(w: _Writer, m: Manipulator, model, E: list, same: list, parent: str, unique) -> None:
    """A fixed joint from link ``parent`` to a link ``tool`` unless the tool point is the last
    exported link frame; ``unique(base)`` names the link."""
    n = model.n
    F_T_tool = None if (not n or same[n - 1]) else inverse(E[n - 1]) @ model.body_T_tool
    if n and (not m.tool.is_identity() if F_T_tool is None else not _is_identity(F_T_tool)):
        tool = unique("tool")
        origin = _origin_xml(pose=m.tool) if F_T_tool is None else _origin_xml(F_T_tool)
        w.add(1, f"<link name={quoteattr(tool)}/>")
        w.add(1, f"<joint name={quoteattr(tool + '_joint')} type=\"fixed\">")
        w.add(2, f"<parent link={quoteattr(parent)}/>")
        w.add(2, f"<child link={quoteattr(tool)}/>")
        w.add(2, origin)
        w.add(1, "</joint>")


def urdf_text(scene, out_path=None):
    """The URDF text of ``scene``'s manipulator and the warnings, ``(text, warnings)``; mesh
    paths relative to the folder of ``out_path`` (the current folder when None)."""
    if isinstance(scene, Manipulator):
        scene = Scene(name=scene.name, manipulator=scene)
    raise_on_errors(validate_scene(scene), scene.source_path)
    m = scene.manipulator
    model = compile_manipulator(m)
    warnings: list[Finding] = []
    out_dir = os.path.dirname(os.path.abspath(os.fspath(out_path))) if out_path is not None else os.getcwd()
    scene_dir = os.path.dirname(os.path.abspath(scene.source_path)) if scene.source_path else os.getcwd()
    w = _Writer(out_dir, scene_dir)

    names = {l.name for l in m.links}

    def unique(base):
        name, k = base, 0
        while name in names:
            k += 1
            name = f"{base}_{k}"
        names.add(name)
        return name

    root = unique("base_link")
    w.add(0, '<?xml version="1.0" encoding="utf-8"?>')
    w.add(0, f"<!-- written by raums_gui from the scene {scene.name!r}; SI units -->")
    w.add(0, f"<robot name={quoteattr(m.name)}>")
    w.add(1, f"<link name={quoteattr(root)}/>")

    E, same = _export_frames(model)
    parent = root
    for i, link in enumerate(m.links):
        G = np.eye(4) if same[i] else inverse(E[i]) @ model.body_T_link[i]  # F_T_link
        origin, axis = _joint_origin_axis(m, model, E, same, i)
        _write_link(w, link, G)
        _write_joint(w, i, link, model.joint_type[i], parent, origin, axis, warnings)
        parent = link.name
    _write_tool(w, m, model, E, same, parent, unique)
    w.add(0, "</robot>")
    if scene.environment:
        warnings.append(Finding.coded("warning", "environment", "urdf-export-environment", len(scene.environment),
                                      ", ".join(o.name for o in scene.environment)))
    return "\n".join(w.lines) + "\n", warnings


def export_urdf(scene, out_path):
    """Write ``scene``'s manipulator as URDF to ``out_path`` (atomically); returns the warnings.
    Raises :class:`~raums_gui.model.validation.SceneError` for an invalid scene (nothing written)."""
    text, warnings = urdf_text(scene, out_path)
    atomic_write_text(out_path, text)
    return warnings
