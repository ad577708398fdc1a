"""The property editor: the fields of the selected component.

Every edit becomes one command on the document's undo stack (consecutive edits of the same
field merge). Before that, the edit is applied to a copy of the scene and validated
(:meth:`SceneDocument.apply_edit`); a value that makes a new error appear is refused on the
spot: the field turns red, the validator's message is shown under it and in the status bar,
and the scene stays unchanged (Esc puts the field back to the scene's value).

The fields are those of :mod:`raums_gui.app.widgets.fields` (numbers read as expressions:
``pi/2``, ``2*pi``, ``30deg``). Angles are shown in degrees (or radians,
:meth:`PropertyEditor.set_degrees`); the scene always holds radians.
"""
from __future__ import annotations

import os
from typing import Optional

from PySide6.QtCore import QSize, Qt, Signal
from PySide6.QtGui import QFont
from PySide6.QtWidgets import (
    QFormLayout, QFrame, QHBoxLayout, QLabel, QPushButton, QScrollArea, QSizePolicy, QToolButton,
    QVBoxLayout, QWidget,
)

from ...model.components import (
    DH, JOINT_TYPES, LOAD_TYPES, SHAPE_TYPES, Drive, EnvironmentObject, Joint,
    Link, Load, Manipulator, Pose, Scene, Shape,
)
from ...spatial import dh_modified, matrix_to_rpy
from ...model.edits import SHAPE_DEFAULTS, AttrChange, Binding, rename_link_changes
from .. import icon
from ..dialogs.service import dialogs
from ..i18n import finding_text, number, problem_text, severity_text
from ..widgets.elided import SectionBox
from ..widgets.units import unit_text
from .component_tree import kind_name, shape_summary
from ..widgets.fields import ChoiceEdit, FieldForm, FieldRow, NumberEdit, TextEdit, add_row


# --------------------------------------------------------------------------- editor


class ElidedLabel(QLabel):
    """A one-line label that elides its text instead of widening its parent."""

    def __init__(self, text: str = "", parent=None):
        super().__init__(parent)
        self._full = ""
        self.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Preferred)
        self.setMinimumWidth(20)
        self.set_full_text(text)

    def set_full_text(self, text: str) -> None:
        self._full = text or ""
        self.setToolTip(self._full)
        self._elide()

    def full_text(self) -> str:
        return self._full

    def resizeEvent(self, event):
        super().resizeEvent(event)
        self._elide()

    def _elide(self) -> None:
        width = max(self.width(), 20)
        super().setText(self.fontMetrics().elidedText(self._full, Qt.TextElideMode.ElideRight, width))


def _short(place: str, base: str) -> str:
    rel = place[len(base):].lstrip(".") if base and place.startswith(base) else place
    return "prop_" + (rel.replace("[", "_").replace("]", "").replace(".", "_") or "value")


class PropertyEditor(QWidget, FieldForm):
    """Edits the document's selected component (objectName ``propertyEditor``)."""

    statusMessage = Signal(str)
    refused = Signal(str)  # the message of a refused edit

    def __init__(self, document, parent=None):
        super().__init__(parent)
        self.setObjectName("propertyEditor")
        self.document = document
        self.degrees = True
        self.group_actions: dict = {}
        self.component = None
        self._signature = None
        self.rows: list[FieldRow] = []
        self.fields: dict = {}

        self.header_icon = QLabel()
        self.header_icon.setFixedSize(28, 28)
        self.title = ElidedLabel()
        self.title.setObjectName("propertyTitle")
        f = QFont(self.font())
        f.setPointSizeF(f.pointSizeF() * 1.2)
        f.setBold(True)
        self.title.setFont(f)
        self.subtitle = ElidedLabel()
        self.subtitle.setObjectName("propertySubtitle")
        self.subtitle.setStyleSheet("color: #6b7780;")
        head = QHBoxLayout()
        head.setContentsMargins(10, 8, 10, 6)
        head.setSpacing(8)
        head.addWidget(self.header_icon, 0, Qt.AlignmentFlag.AlignTop)
        titles = QVBoxLayout()
        titles.setSpacing(0)
        titles.addWidget(self.title)
        titles.addWidget(self.subtitle)
        head.addLayout(titles, 1)
        self.findings_label = QLabel()
        self.findings_label.setObjectName("propertyFindings")
        self.findings_label.setWordWrap(True)
        self.findings_label.setTextFormat(Qt.TextFormat.RichText)
        self.findings_label.hide()

        self.scroll = QScrollArea()
        self.scroll.setWidgetResizable(True)
        self.scroll.setFrameShape(QFrame.Shape.NoFrame)
        self.scroll.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
        self.content = QWidget()
        self.content.setObjectName("propertyContent")
        self.scroll.setWidget(self.content)

        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.setSpacing(0)
        layout.addLayout(head)
        fl = QHBoxLayout()
        fl.setContentsMargins(10, 0, 10, 6)
        fl.addWidget(self.findings_label)
        layout.addLayout(fl)
        line = QFrame()
        line.setFrameShape(QFrame.Shape.HLine)
        line.setObjectName("propertySeparator")
        layout.addWidget(line)
        layout.addWidget(self.scroll, 1)

        document.selectionChanged.connect(self._on_selection)
        document.contentChanged.connect(self._on_content)
        self.rebuild()

    # ------------------------------------------------------------------ settings
    def set_degrees(self, on: bool) -> None:
        if bool(on) != self.degrees:
            self.degrees = bool(on)
            self.rebuild()

    def set_group_actions(self, actions: dict) -> None:
        """``{"environment": [QAction...], "loads": [...], "scene": [...]}``: buttons shown for groups."""
        self.group_actions = actions
        self.rebuild()

    # ------------------------------------------------------------------ commit (FieldForm)
    def edit_text(self, field) -> str:
        label = field.label_text or field.objectName().removeprefix("prop_")
        return self.tr("Set %1 of %2").replace("%1", label).replace("%2", self._component_name())

    def edit_component(self, field):
        return self.component

    def _component_name(self) -> str:
        c = self.component
        name = getattr(c, "name", None)
        if name:
            return self.tr("'%1'").replace("%1", name)
        kinds = {Joint: self.tr("joint"), Drive: self.tr("drive"), Shape: self.tr("shape"), Scene: self.tr("scene"),
                 Manipulator: self.tr("manipulator")}
        return kinds.get(type(c), type(c).__name__.lower())

    # ------------------------------------------------------------------ building
    def _compute_signature(self):
        c = self.component
        sig = [id(c), self.degrees, self.document.place_of(c)]
        if isinstance(c, (Link, Joint)):
            j = c.joint if isinstance(c, Link) else c
            sig += [j.type, j.dh is None, self.document.scene.manipulator.dh_convention]
        if isinstance(c, (Shape, EnvironmentObject)):
            sig.append((c.shape if isinstance(c, EnvironmentObject) else c).type)
        if isinstance(c, Load):
            sig += [c.type, tuple(l.name for l in self.document.scene.manipulator.links)]
        if isinstance(c, Drive):
            link = self._link_of(c)
            sig.append(link.joint.type if link else None)
        if isinstance(c, (Link, Drive)):
            sig.append((c.drive if isinstance(c, Link) else c).coulomb_asymmetric)
        if isinstance(c, list):
            sig.append(len(c))
        return tuple(sig)

    def _on_selection(self, _component=None) -> None:
        self.rebuild()

    def _on_content(self) -> None:
        doc = self.document
        if self.component is not None and not doc.contains(self.component):
            if doc.selection is self.component:
                doc.select(None)
            self.rebuild()
            return
        if self._compute_signature() != self._signature:
            self.rebuild()
        else:
            self.refresh()

    def refresh(self) -> None:
        for r in self.rows:
            r.load()
        self._update_header()

    def field(self, name: str):
        """The field widget named ``prop_<name>`` (e.g. ``mass``, ``com_1``, ``joint_dh_alpha``)."""
        return self.fields.get(name if name.startswith("prop_") else f"prop_{name}")

    def rebuild(self) -> None:
        focused = self.focusWidget()
        focus_name = focused.objectName() if focused is not None and self.isAncestorOf(focused) else None
        doc = self.document
        comp = doc.selection if doc.contains(doc.selection) else None
        self.component = comp
        old = self.scroll.takeWidget()
        if old is not None:
            old.deleteLater()
        self.rows = []
        self.fields = {}
        self.content = QWidget()
        self.content.setObjectName("propertyContent")
        self._layout = QVBoxLayout(self.content)
        self._layout.setContentsMargins(8, 8, 8, 8)
        self._layout.setSpacing(8)
        self.field_base = doc.place_of(comp) if comp is not None else ""
        self._build_for(comp)
        self._layout.addStretch(1)
        self.scroll.setWidget(self.content)
        self._signature = self._compute_signature()
        self._update_header()
        if focus_name and focus_name in self.fields:
            self.fields[focus_name].setFocus()

    def _update_header(self) -> None:
        c = self.component
        doc = self.document
        title, kind, icon_name = self._describe(c)
        self.title.set_full_text(title)
        place = doc.place_of(c) if c is not None else None
        self.subtitle.set_full_text(kind + (f"  ·  {place}" if place else ""))
        self.header_icon.setPixmap(icon(icon_name).pixmap(QSize(28, 28)))
        if c is None or place is None:
            self.findings_label.hide()
            return
        mine = self._own_findings(c, place)
        if not mine:
            self.findings_label.hide()
            return
        lines = []
        for f in mine[:4]:
            color = "#c62828" if f.severity == "error" else "#9a5b00"
            rel = f.place[len(place):].lstrip(".") or self.tr("this component")
            problem = problem_text(f)
            problem = problem if len(problem) <= 110 else problem[:107] + "…"
            lines.append(f'<span style="color:{color}"><b>{_capital(severity_text(f.severity))}</b> · '
                         f'{_html(rel)}: {_html(problem)}</span>')
        if len(mine) > 4:
            lines.append(self.tr("… and %n more", "", len(mine) - 4))
        self.findings_label.setText("<br>".join(lines))
        self.findings_label.setToolTip("\n".join(f"{severity_text(f.severity)}: {finding_text(f)}" for f in mine))
        self.findings_label.show()

    def _own_findings(self, c, place: str) -> list:
        """Findings about the component itself; those of its child components (links of the
        manipulator, the environment and loads of the scene) are shown with the children."""
        out = []
        for f in self.document.findings():
            p = f.place
            if place == "":
                if p.startswith(("manipulator", "environment", "loads")):
                    continue
            elif not (p == place or p.startswith(place + ".") or p.startswith(place + "[")):
                continue
            if isinstance(c, Manipulator) and p.startswith("manipulator.links["):
                continue
            out.append(f)
        return out

    def _describe(self, c):
        doc = self.document
        if c is None:
            return (self.tr("No selection"), self.tr("Select a component in the tree"), "info")
        if isinstance(c, Scene):
            return (c.name or self.tr("Scene"), self.tr("Scene"), "scene")
        if isinstance(c, Manipulator):
            return (c.name or self.tr("Manipulator"), self.tr("Manipulator"), "manipulator")
        if isinstance(c, Link):
            i = next((k for k, l in enumerate(doc.scene.manipulator.links) if l is c), 0)
            return (c.name, self.tr("Link %1 (joint %1)").replace("%1", str(i + 1)), "link")
        if isinstance(c, Joint):
            link = self._link_of(c)
            kind = self.tr("Revolute joint") if c.type == "revolute" else self.tr("Prismatic joint")
            return (self.tr("Joint of %1").replace("%1", link.name) if link else self.tr("Joint"), kind, "joint")
        if isinstance(c, Drive):
            link = self._link_of(c)
            return (self.tr("Drive of %1").replace("%1", link.name) if link else self.tr("Drive"), self.tr("Drive"),
                    "drive")
        if isinstance(c, Shape):
            link = self._link_of(c)
            visual = link and any(c is v for v in link.visual_shapes)
            kind = self.tr("Visual shape (display only)") if visual else self.tr("Link shape")
            name = _capital(kind_name(c.type))
            return (self.tr("%1 of %2").replace("%1", name).replace("%2", link.name) if link else name, kind, c.type)
        if isinstance(c, EnvironmentObject):
            return (c.name, self.tr("Environment object"), c.shape.type if c.shape.type in SHAPE_TYPES else "box")
        if isinstance(c, Load):
            return (c.name, self.tr("Load (%1)").replace("%1", kind_name(c.type)),
                    "moment" if c.type == "moment" else "force")
        if c is doc.scene.environment:
            return (self.tr("Environment"), self.tr("%n fixed object(s)", "", len(c)), "environment")
        if c is doc.scene.loads:
            return (self.tr("Loads"), self.tr("%n external load(s)", "", len(c)), "loads")
        return (type(c).__name__, "", "info")

    def _link_of(self, comp) -> Optional[Link]:
        for l in self.document.scene.manipulator.links:
            if comp is l.joint or comp is l.drive or any(comp is s for s in list(l.shapes) + list(l.visual_shapes)):
                return l
        return None

    # ------------------------------------------------------------------ form helpers
    def _section(self, title: str) -> QFormLayout:
        box = SectionBox(title)
        box.setObjectName("propertySection")
        form = QFormLayout(box)
        form.setContentsMargins(8, 12, 8, 8)
        form.setHorizontalSpacing(8)
        form.setVerticalSpacing(6)
        form.setLabelAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
        form.setFieldGrowthPolicy(QFormLayout.FieldGrowthPolicy.AllNonFixedFieldsGrow)
        form.setRowWrapPolicy(QFormLayout.RowWrapPolicy.WrapLongRows)  # narrow: a row's fields under its label
        self._layout.addWidget(box)
        return form

    def _name(self, binding: Binding) -> str:
        return _short(self.document.place_of_attr(binding.owner, binding.attr, binding.index), self.field_base)

    def _register(self, form: QFormLayout, label: str, row: FieldRow, tip: str = "") -> FieldRow:
        add_row(form, label, row, tip)
        self.rows.append(row)
        for f in row.fields:
            self.fields[f.objectName()] = f
        return row

    def number(self, form, label, owner, attr, unit="", *, angle=False, optional=False, placeholder="", tip=""):
        b = Binding(owner, attr)
        e = NumberEdit(self, b, angle=angle, optional=optional, placeholder=placeholder, name=self._name(b))
        return self._register(form, label, FieldRow([e], self._unit(unit, angle)), tip)

    def numbers(self, form, label, specs, unit="", *, angle=False, labels=None, tip=""):
        """Several numbers on one row: ``specs`` = [(owner, attr, index or None), ...]."""
        edits = []
        for owner, attr, index in specs:
            b = Binding(owner, attr, index)
            e = NumberEdit(self, b, angle=angle, name=self._name(b))
            e.setAlignment(Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignVCenter)
            edits.append(e)
        return self._register(form, label, FieldRow(edits, self._unit(unit, angle), axis_labels=labels), tip)

    def vector(self, form, label, owner, attr, unit="", *, angle=False, tip="", labels=("x", "y", "z")):
        return self.numbers(form, label, [(owner, attr, k) for k in range(3)], unit, angle=angle, labels=labels, tip=tip)

    def text(self, form, label, owner, attr, *, changes_fn=None, tip=""):
        b = Binding(owner, attr)
        e = TextEdit(self, b, changes_fn=changes_fn, name=self._name(b))
        return self._register(form, label, FieldRow([e]), tip)

    def choice(self, form, label, owner, attr, choices, *, changes_fn=None, getter=None, name=None, tip="", tag=None):
        b = Binding(owner, attr, tag=tag)
        e = ChoiceEdit(self, b, choices, changes_fn=changes_fn, name=name or self._name(b), getter=getter)
        return self._register(form, label, FieldRow([e]), tip)

    def _unit(self, unit: str, angle: bool) -> str:
        """The unit shown after a field, in the installed language (``unit`` as the scene's: "m", "/s")."""
        if angle:
            return unit_text(("°" if self.degrees else "rad") + unit)
        return unit_text(unit)

    def _pose(self, title: str, pose: Pose, tip: str = "") -> QFormLayout:
        form = self._section(title)
        self.vector(form, self.tr("Position"), pose, "xyz", "m", tip=tip or self.tr("Translation (m)"))
        self.vector(form, self.tr("Rotation"), pose, "rpy", angle=True, labels=("r", "p", "y"),
                    tip=self.tr("Roll, pitch, yaw: R = Rz(yaw)·Ry(pitch)·Rx(roll)"))
        return form

    # ------------------------------------------------------------------ per component
    def _build_for(self, c) -> None:
        doc = self.document
        if c is None:
            hint = QLabel(self.tr("Select a component in the tree to edit its properties.\n\n"
                                  "Every edit can be undone (Ctrl+Z); values the scene cannot take are refused "
                                  "with the reason."))
            hint.setWordWrap(True)
            hint.setStyleSheet("color: #6b7780; padding: 8px;")
            self._layout.addWidget(hint)
        elif isinstance(c, Scene):
            self._build_scene(c)
        elif isinstance(c, Manipulator):
            self._build_manipulator(c)
        elif isinstance(c, Link):
            self._build_link(c)
        elif isinstance(c, Joint):
            self._build_joint(c, self._link_of(c))
        elif isinstance(c, Drive):
            self._build_drive(c, self._link_of(c))
        elif isinstance(c, Shape):
            self._build_shape(c, self.tr("Shape"))
            self._pose(self.tr("Placement in the link frame"), c.origin)
        elif isinstance(c, EnvironmentObject):
            form = self._section(self.tr("Object"))
            self.text(form, self.tr("Name"), c, "name")
            self._pose(self.tr("Pose in the world"), c.pose)
            self._build_shape(c.shape, self.tr("Shape"))
            self._pose(self.tr("Shape origin in the object frame"), c.shape.origin)
        elif isinstance(c, Load):
            self._build_load(c)
        elif c is doc.scene.environment or c is doc.scene.loads:
            self._build_group(c)

    def _build_scene(self, s: Scene) -> None:
        form = self._section(self.tr("Scene"))
        self.text(form, self.tr("Name"), s, "name")
        self.vector(form, self.tr("Gravity"), s, "gravity", "m/s²", tip=self.tr("Gravity vector in the world frame"))
        m = s.manipulator
        info = self._section(self.tr("Contents"))
        none = self.tr("none")
        for label, value in ((self.tr("Manipulator"), self.tr("%1 · %n joint(s)", "", m.n).replace("%1", m.name)),
                             (self.tr("Environment"), self.tr("%n object(s)", "", len(s.environment))),
                             (self.tr("Loads"), f"{len(s.loads)}"),
                             (self.tr("Motion"), s.motion.type if s.motion else none),
                             (self.tr("Simulation"), self.tr("%1, %2 s").replace("%1", s.simulation.integrator).replace(
                                 "%2", number(s.simulation.duration)) if s.simulation else none)):
            lab = QLabel(value)
            lab.setWordWrap(True)
            lab.setStyleSheet("color: #455a64;")
            info.addRow(QLabel(label), lab)

    def _build_manipulator(self, m: Manipulator) -> None:
        form = self._section(self.tr("Manipulator"))
        self.text(form, self.tr("Name"), m, "name")
        self.choice(form, self.tr("DH convention"), m, "dh_convention",
                    [("standard", self.tr("Standard (Fu–Gonzalez–Lee, Corke)")),
                     ("modified", self.tr("Modified (Craig)"))],
                    tip=self.tr("How the DH parameters of the joints are read"))
        self._pose(self.tr("Base frame (in the world)"), m.base)
        self._pose(self.tr("Tool point (in the last link frame)"), m.tool)

    def _build_link(self, link: Link) -> None:
        form = self._section(self.tr("Link"))
        self.text(form, self.tr("Name"), link, "name",
                  changes_fn=lambda name: rename_link_changes(self.document.scene, link, name),
                  tip=self.tr("Loads acting on the link follow a rename"))
        self.number(form, self.tr("Mass"), link, "mass", "kg")
        self.vector(form, self.tr("Centre of mass"), link, "com", "m", tip=self.tr("In the link frame"))
        form = self._section(self.tr("Inertia about the centre of mass"))
        I = link.inertia
        self.numbers(form, self.tr("Moments"), [(I, "ixx", None), (I, "iyy", None), (I, "izz", None)], "kg·m²",
                     labels=("xx", "yy", "zz"), tip=self.tr("Principal entries of the inertia tensor, link frame axes"))
        self.numbers(form, self.tr("Products"), [(I, "ixy", None), (I, "ixz", None), (I, "iyz", None)], "kg·m²",
                     labels=("xy", "xz", "yz"), tip=self.tr("Off-diagonal entries of the inertia tensor"))
        self._build_joint(link.joint, link)
        self._build_drive(link.drive, link)

    def _build_joint(self, j: Joint, link: Optional[Link]) -> None:
        rev = j.type == "revolute"
        form = self._section(self.tr("Joint"))
        self.choice(form, self.tr("Type"), j, "type", [(t, _capital(kind_name(t))) for t in JOINT_TYPES])
        self.choice(form, self.tr("Given by"), j, "dh",
                    [("dh", self.tr("DH parameters")), ("origin", self.tr("Origin and axis (URDF)"))],
                    getter=lambda: "dh" if j.dh is not None else "origin",
                    changes_fn=lambda rep: self._representation_changes(j, rep), name=self._name(Binding(j, "kind")))
        conv = self.document.scene.manipulator.dh_convention
        if j.dh is not None:
            form = self._section(self.tr("DH parameters (standard)") if conv == "standard" else
                                 self.tr("DH parameters (modified)"))
            dh = j.dh
            self.number(form, "a", dh, "a", "m", tip=self.tr("Link length"))
            self.number(form, "α", dh, "alpha", angle=True, tip=self.tr("Link twist"))
            self.number(form, "d" if rev else "d (+ q)", dh, "d", "m",
                        tip=self.tr("Link offset") if rev else self.tr("Link offset; the joint variable adds to it"))
            self.number(form, "θ (+ q)" if rev else "θ", dh, "theta", angle=True,
                        tip=self.tr("Joint angle offset; the joint variable adds to it") if rev else
                        self.tr("Joint angle offset"))
        else:
            form = self._section(self.tr("Joint frame"))
            if j.origin is not None:
                self.vector(form, self.tr("Origin"), j.origin, "xyz", "m",
                            tip=self.tr("Parent link frame → joint frame"))
                self.vector(form, self.tr("Origin rpy"), j.origin, "rpy", angle=True, labels=("r", "p", "y"))
            self.vector(form, self.tr("Axis"), j, "axis", tip=self.tr("Unit vector in the joint frame"))
        form = self._section(self.tr("Limits"))
        pos_unit = "" if rev else "m"
        self.number(form, self.tr("Lower"), j.limits, "lower", pos_unit, angle=rev, optional=True,
                    placeholder=self.tr("none"))
        self.number(form, self.tr("Upper"), j.limits, "upper", pos_unit, angle=rev, optional=True,
                    placeholder=self.tr("none"))
        self.number(form, self.tr("Velocity"), j.limits, "velocity", "/s" if rev else "m/s", angle=rev, optional=True,
                    placeholder=self.tr("unlimited"))
        self.number(form, self.tr("Effort"), j.limits, "effort", "N·m" if rev else "N", optional=True,
                    placeholder=self.tr("unlimited"))

    def _representation_changes(self, j: Joint, rep: str):
        if rep == "dh":
            return [AttrChange(j, "dh", DH()), AttrChange(j, "origin", None), AttrChange(j, "axis", None)]
        conv = self.document.scene.manipulator.dh_convention
        origin, axis = Pose(), (0.0, 0.0, 1.0)
        if j.dh is not None and conv == "modified":  # exact: Rx(α)Tx(a)Rz(θ)Tz(d), then the motion about/along z
            T = dh_modified(j.dh.a, j.dh.alpha, j.dh.d, j.dh.theta)
            origin = Pose(tuple(float(v) for v in T[:3, 3]), tuple(float(v) for v in matrix_to_rpy(T[:3, :3])))
        else:
            self.statusMessage.emit(self.tr("The joint frame starts at the parent frame: set its origin and axis"))
        return [AttrChange(j, "dh", None), AttrChange(j, "origin", origin), AttrChange(j, "axis", axis)]

    def _build_drive(self, d: Drive, link: Optional[Link]) -> None:
        rev = link is None or link.joint.type == "revolute"
        form = self._section(self.tr("Drive"))
        self.number(form, self.tr("Gear ratio"), d, "gear_ratio", "", tip=self.tr("Motor turns per joint turn"))
        self.number(form, self.tr("Rotor inertia"), d, "rotor_inertia", "kg·m²",
                    tip=self.tr("Motor side; reflected as G²·Jm"))
        self.number(form, self.tr("Viscous friction"), d, "viscous_friction", "N·m·s/rad" if rev else "N·s/m",
                    tip=self.tr("Joint side"))
        self._coulomb(form, d, "N·m" if rev else "N")
        self.number(form, self.tr("Torque limit"), d, "torque_limit", "N·m" if rev else "N", optional=True,
                    placeholder=self.tr("unlimited"), tip=self.tr("Joint side"))
        self.number(form, self.tr("Velocity limit"), d, "velocity_limit", "/s" if rev else "m/s", angle=rev,
                    optional=True,
                    placeholder=self.tr("unlimited"), tip=self.tr("Joint side"))

    def _coulomb(self, form, d: Drive, unit: str) -> None:
        """Coulomb friction: one magnitude for both directions, or one per direction of the
        joint velocity (the scene's number or pair [c_pos, c_neg]); the choice converts."""
        self.choice(form, self.tr("Coulomb friction"), d, "coulomb_friction",
                    [("symmetric", self.tr("The same both ways")), ("asymmetric", self.tr("Per direction of motion"))],
                    getter=lambda: "asymmetric" if d.coulomb_asymmetric else "symmetric",
                    changes_fn=lambda kind: self._coulomb_kind_changes(d, kind),
                    name=self._name(Binding(d, "coulomb_kind")), tag="kind",
                    tip=self.tr("Asymmetric friction (as in Corke's PUMA 560 data) has one magnitude for each "
                                "direction"))
        if d.coulomb_asymmetric:
            row = self.numbers(form, "", [(d, "coulomb_friction", 0), (d, "coulomb_friction", 1)], unit,
                               labels=("+q̇", "−q̇"),
                               tip=self.tr("Joint side, magnitudes ≥ 0: the drive adds +c while the "
                                                           "joint moves forwards, −c while it moves backwards"))
            for f, side in zip(row.fields, ("q̇ > 0", "q̇ < 0")):
                f.label_text = self.tr("coulomb friction (%1)").replace("%1", side)
        else:
            row = self.number(form, "", d, "coulomb_friction", unit,
                              tip=self.tr("Joint side: +c while q̇ > 0, −c while q̇ < 0"))
            row.fields[0].label_text = self.tr("coulomb friction")

    def _coulomb_kind_changes(self, d: Drive, kind: str):
        c_pos, c_neg = d.coulomb_pair
        if kind == "asymmetric":
            return [AttrChange(d, "coulomb_friction", (c_pos, c_neg))]
        if c_pos != c_neg:
            self.statusMessage.emit(self.tr("Coulomb friction: the mean of the two directions"))
        return [AttrChange(d, "coulomb_friction", 0.5 * (c_pos + c_neg))]

    def _build_shape(self, s: Shape, title: str) -> None:
        form = self._section(title)
        self.choice(form, self.tr("Type"), s, "type", [(t, _capital(kind_name(t))) for t in SHAPE_TYPES],
                    changes_fn=lambda t: self._shape_type_changes(s, t))
        if s.type == "box":
            self.vector(form, self.tr("Size"), s, "size", "m", labels=("x", "y", "z"),
                        tip=self.tr("Edge lengths, centred"))
        elif s.type == "sphere":
            self.number(form, self.tr("Radius"), s, "radius", "m")
        elif s.type in ("cylinder", "capsule"):
            self.number(form, self.tr("Radius"), s, "radius", "m")
            self.number(form, self.tr("Length"), s, "length", "m",
                        tip=self.tr("Along z, centred; without the end caps") if s.type == "capsule" else
                        self.tr("Along z, centred"))
        elif s.type == "mesh":
            b = Binding(s, "file")
            e = TextEdit(self, b, name=self._name(b))
            browse = QToolButton()
            browse.setIcon(icon("browse"))
            browse.setToolTip(self.tr("Choose the mesh file"))
            browse.setObjectName("browseMesh")
            browse.clicked.connect(lambda: self._browse_mesh(s, e))
            row = FieldRow([e], extra=browse)
            self._register(form, self.tr("File"), row, self.tr("Relative to the scene file's folder"))
            self.vector(form, self.tr("Scale"), s, "scale", "", labels=("x", "y", "z"))

    def _mesh_path(self) -> Optional[str]:
        from .component_tree import mesh_reference

        doc = self.document
        base = doc.path or doc.scene.source_path
        path = dialogs.open_mesh(self.window(), os.path.dirname(base) if base else "")
        return mesh_reference(path, base) if path else None

    def _browse_mesh(self, s: Shape, edit) -> None:
        path = self._mesh_path()
        if path:
            self.commit(edit, [AttrChange(s, "file", path)])

    def _shape_type_changes(self, s: Shape, t: str):
        defaults = SHAPE_DEFAULTS[t]
        radius = s.radius if s.radius is not None else defaults.get("radius")
        new = dict(size=None, radius=None, length=None, file=None, scale=(1.0, 1.0, 1.0))
        if t == "box":
            new["size"] = tuple(s.size) if s.size else ((2 * radius,) * 3 if radius else defaults["size"])
        elif t == "sphere":
            new["radius"] = radius
        elif t in ("cylinder", "capsule"):
            new["radius"] = radius
            new["length"] = s.length if s.length is not None else defaults["length"]
        elif t == "mesh":
            path = self._mesh_path()
            if not path:
                return None
            new["file"] = path
            new["scale"] = s.scale
        changes = [AttrChange(s, "type", t)]
        changes += [AttrChange(s, k, v) for k, v in new.items()]
        return changes

    def _build_load(self, l: Load) -> None:
        form = self._section(self.tr("Load"))
        self.text(form, self.tr("Name"), l, "name")
        self.choice(form, self.tr("Type"), l, "type", [(t, _capital(kind_name(t))) for t in LOAD_TYPES])
        names = [k.name for k in self.document.scene.manipulator.links]
        self.choice(form, self.tr("Acts on link"), l, "link", [(n, n) for n in names])
        force = l.type == "force"
        self.vector(form, self.tr("Force") if force else self.tr("Moment"), l, "vector", "N" if force else "N·m")
        if force:
            self.vector(form, self.tr("Point"), l, "point", "m", tip=self.tr("Application point, in the link frame"))
        self.choice(form, self.tr("Vector frame"), l, "frame", [("world", self.tr("World")), ("link", self.tr("Link"))],
                    tip=self.tr("The frame the vector is given in"))
        form = self._section(self.tr("Active"))
        self.number(form, self.tr("From"), l, "start", "s", optional=True, placeholder=self.tr("the start"))
        self.number(form, self.tr("Until"), l, "end", "s", optional=True, placeholder=self.tr("the end"))

    def _build_group(self, lst) -> None:
        doc = self.document
        key = "environment" if lst is doc.scene.environment else "loads"
        form = self._section(self.tr("Add"))
        box = QWidget()
        grid = QVBoxLayout(box)
        grid.setContentsMargins(0, 0, 0, 0)
        grid.setSpacing(4)
        for a in self.group_actions.get(key, []):
            b = QPushButton(a.icon(), a.text().replace("&", ""))
            b.setStyleSheet("text-align: left; padding: 4px 8px;")
            b.setEnabled(a.isEnabled())
            b.clicked.connect(a.trigger)
            grid.addWidget(b)
        form.addRow(box)
        items = self._section(self.tr("Contents"))
        if not lst:
            items.addRow(QLabel(self.tr("(none)")))
        for item in lst:
            if isinstance(item, EnvironmentObject):
                items.addRow(QLabel(item.name), ElidedLabel(shape_summary(item.shape)))
            else:
                items.addRow(QLabel(item.name), ElidedLabel(self.tr("%1 on %2").replace(
                    "%1", kind_name(item.type)).replace("%2", item.link)))


def _capital(s: str) -> str:
    """``s`` with its first letter in upper case (the rest as it is)."""
    return s[:1].upper() + s[1:]


def _html(s: str) -> str:
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
