"""The scene as editable, Qt-free components.

These mirror the scene file (docs/scene-format.md, version 1) one to one. They are plain mutable
dataclasses: the GUI edits them through undo commands, the algorithms never read them directly
but a :class:`~raums_gui.model.robot.RobotModel` compiled from them.

Units: SI throughout (m, kg, kg·m², s, rad, N, N·m). Poses are URDF-style (xyz, rpy).
"""
from __future__ import annotations

import copy
import itertools
from dataclasses import dataclass, field
from typing import Optional

import numpy as np

from ..spatial import pose_matrix

Vec3 = tuple  # (x, y, z)

_edit_counter = itertools.count(1)
_edit_stamp = 0


def edit_stamp() -> int:
    """A number renewed by every attribute assignment on a component a robot model is compiled
    from (a manipulator and its poses, links, joints, DH, limits, inertias, drives)."""
    return _edit_stamp


class _Stamped:
    """Base of those components: assigning an attribute renews :func:`edit_stamp`, so that a
    :class:`~raums_gui.model.robot.RobotModel` compiled earlier is known to be stale."""

    __slots__ = ()

    def __setattr__(self, name, value):
        global _edit_stamp
        object.__setattr__(self, name, value)
        _edit_stamp = next(_edit_counter)  # next() is atomic: a concurrent edit never restores an old stamp


@dataclass
class Pose(_Stamped):
    """A frame: translation ``xyz`` (m), then rotation ``rpy`` (rad, URDF order)."""

    xyz: tuple = (0.0, 0.0, 0.0)
    rpy: tuple = (0.0, 0.0, 0.0)

    def matrix(self) -> np.ndarray:
        """``parent_T_frame`` as a 4x4 array."""
        return pose_matrix(self.xyz, self.rpy)

    def is_identity(self) -> bool:
        return not any(self.xyz) and not any(self.rpy)


@dataclass
class Inertia(_Stamped):
    """Inertia tensor entries (kg·m²) about the centre of mass, in the link frame's axes."""

    ixx: float = 0.0
    iyy: float = 0.0
    izz: float = 0.0
    ixy: float = 0.0
    ixz: float = 0.0
    iyz: float = 0.0

    def matrix(self) -> np.ndarray:
        return np.array(
            [
                [self.ixx, self.ixy, self.ixz],
                [self.ixy, self.iyy, self.iyz],
                [self.ixz, self.iyz, self.izz],
            ],
            dtype=float,
        )

    @classmethod
    def from_matrix(cls, I) -> "Inertia":
        I = np.asarray(I, dtype=float)
        return cls(I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2])


SHAPE_TYPES = ("box", "sphere", "cylinder", "capsule", "mesh")


@dataclass
class Shape:
    """A solid: box (``size``), sphere (``radius``), cylinder/capsule (``radius``, ``length``,
    along z, centred) or mesh (``file`` relative to the scene file, ``scale``).
    ``origin`` places it in its link or object frame; ``color`` (r, g, b, a in 0..1) is how the
    3D view draws it (None: the view's own colour for links or objects)."""

    type: str = "box"
    size: Optional[tuple] = None
    radius: Optional[float] = None
    length: Optional[float] = None
    file: Optional[str] = None
    scale: tuple = (1.0, 1.0, 1.0)
    origin: Pose = field(default_factory=Pose)
    color: Optional[tuple] = None


@dataclass
class DH(_Stamped):
    """Denavit–Hartenberg parameters (m, rad). The joint variable adds to ``theta`` (revolute)
    or to ``d`` (prismatic); the convention is the manipulator's ``dh_convention``."""

    a: float = 0.0
    alpha: float = 0.0
    d: float = 0.0
    theta: float = 0.0


@dataclass
class Limits(_Stamped):
    """Joint limits: position (rad or m), velocity (rad/s or m/s), effort (N·m or N)."""

    lower: Optional[float] = None
    upper: Optional[float] = None
    velocity: Optional[float] = None
    effort: Optional[float] = None


JOINT_TYPES = ("revolute", "prismatic")


@dataclass
class Joint(_Stamped):
    """A joint, given either by ``dh`` or URDF-style by ``origin`` (parent link frame -> joint
    frame) and ``axis`` (unit vector in the joint frame)."""

    type: str = "revolute"
    dh: Optional[DH] = field(default_factory=DH)
    origin: Optional[Pose] = None
    axis: Optional[tuple] = None
    limits: Limits = field(default_factory=Limits)


@dataclass
class Drive(_Stamped):
    """Drive data of a joint.

    ``gear_ratio`` G (motor turns per joint turn); ``rotor_inertia`` Jm (kg·m², motor side,
    reflected to the joint as G²·Jm); ``viscous_friction`` (N·m·s/rad, joint side);
    ``coulomb_friction`` (N·m, joint side); ``torque_limit`` (N·m, joint side) and
    ``velocity_limit`` (rad/s, joint side), ``None`` when unlimited.

    ``coulomb_friction`` is a number c ≥ 0 (symmetric: +c while q̇ > 0, −c while q̇ < 0) or a pair
    ``(c_pos, c_neg)`` of magnitudes, both ≥ 0 (asymmetric: +c_pos while q̇ > 0, −c_neg while
    q̇ < 0). Either way the friction torque is 0 at q̇ = 0 (no stiction) and acts against the
    motion: it is added to the torque the drive must deliver. Corke's ``Tc = [Tc⁺, Tc⁻]``
    (motor side, Tc⁻ < 0) is ``(|G|·Tc⁺, |G|·|Tc⁻|)`` here.
    """

    gear_ratio: float = 1.0
    rotor_inertia: float = 0.0
    viscous_friction: float = 0.0
    coulomb_friction: float | tuple = 0.0  # c, or (c_pos, c_neg)
    torque_limit: Optional[float] = None
    velocity_limit: Optional[float] = None

    @property
    def coulomb_asymmetric(self) -> bool:
        """Whether ``coulomb_friction`` is given as a pair (even a pair of equal values)."""
        return isinstance(self.coulomb_friction, (tuple, list))

    @property
    def coulomb_pair(self) -> tuple:
        """``(c_pos, c_neg)`` as floats: the friction magnitudes while q̇ > 0 and while q̇ < 0
        (``(c, c)`` for a number c)."""
        return coulomb_pair(self.coulomb_friction)


def coulomb_pair(value) -> tuple:
    """``(c_pos, c_neg)`` of a ``Drive.coulomb_friction`` value: a number c gives ``(c, c)``, a
    pair ``(c_pos, c_neg)`` itself (as floats). Validation checks the shape and signs first."""
    if isinstance(value, (tuple, list)):
        c_pos, c_neg = value
        return float(c_pos), float(c_neg)
    return float(value), float(value)


@dataclass
class Link(_Stamped):
    """A link of the serial chain with the joint that moves it (joint i moves link i)."""

    name: str = "link"
    joint: Joint = field(default_factory=Joint)
    mass: float = 0.0
    com: tuple = (0.0, 0.0, 0.0)
    inertia: Inertia = field(default_factory=Inertia)
    shapes: list = field(default_factory=list)  # collision geometry (and display, if no visual)
    drive: Drive = field(default_factory=Drive)
    visual_shapes: list = field(default_factory=list)  # display-only geometry (e.g. CAD meshes)


DH_CONVENTIONS = ("standard", "modified")


@dataclass
class Manipulator(_Stamped):
    """A serial manipulator: ``base`` (world -> base frame), links base to tip, ``tool``
    (last link frame -> tool point)."""

    name: str = "manipulator"
    base: Pose = field(default_factory=Pose)
    dh_convention: str = "standard"
    links: list = field(default_factory=list)
    tool: Pose = field(default_factory=Pose)
    # pairs of names (link–link or link–environment object) that touch by design: not reported
    allowed_collisions: list = field(default_factory=list)

    @property
    def n(self) -> int:
        """Number of joints."""
        return len(self.links)

    def link_index(self, name: str) -> int:
        for i, link in enumerate(self.links):
            if link.name == name:
                return i
        raise KeyError(name)


@dataclass
class EnvironmentObject:
    """A fixed object of the working environment: ``shape`` placed at ``pose`` in the world."""

    name: str = "object"
    shape: Shape = field(default_factory=Shape)
    pose: Pose = field(default_factory=Pose)


LOAD_TYPES = ("force", "moment")
LOAD_FRAMES = ("world", "link")


@dataclass
class Load:
    """An external force (N) at ``point`` (m, link frame) or a moment (N·m) acting ON a link,
    its ``vector`` given in the ``world`` or ``link`` frame, active for start <= t <= end."""

    name: str = "load"
    type: str = "force"
    link: str = ""
    vector: tuple = (0.0, 0.0, 0.0)
    point: tuple = (0.0, 0.0, 0.0)
    frame: str = "world"
    start: Optional[float] = None
    end: Optional[float] = None


MOTION_TYPES = ("quintic", "trapezoidal", "via-points", "table")


@dataclass
class Motion:
    """Input of the inverse-dynamics problem (the paper's "direct problem").

    quintic / trapezoidal: ``duration``, ``dt``, ``start``, ``goal``;
    via-points: ``dt``, ``points`` = [(t, q), ...]; table: ``t``, ``q`` rows.
    """

    type: str = "quintic"
    duration: Optional[float] = None
    dt: Optional[float] = None
    start: Optional[list] = None
    goal: Optional[list] = None
    points: Optional[list] = None  # list of (t, [q...])
    t: Optional[list] = None
    q: Optional[list] = None


TORQUE_TYPES = ("zero", "constant", "table", "from-motion", "pd")


@dataclass
class TorqueInput:
    """Drive torques of a forward simulation (``simulation.torques`` of docs/scene-format.md)."""

    type: str = "zero"
    tau: Optional[list] = None  # constant: [n]; table: rows [T][n]
    t: Optional[list] = None  # table times
    kp: Optional[list] = None
    kd: Optional[list] = None
    target: Optional[list] = None
    gravity_compensation: bool = True


INTEGRATORS = ("euler", "semi-implicit-euler", "rk4")
PROBLEM_NAMES = ("inverse-dynamics", "forward-dynamics")  # the problems a scene can choose (``problem``)
METHOD_NAMES = ("lagrange-euler", "newton-euler")  # the methods of the dynamics (``method``)
ON_CONTACT = ("stop", "continue")


@dataclass
class Simulation:
    """Input of the forward-dynamics problem (the paper's "inverse problem")."""

    duration: float = 1.0
    dt: float = 1e-3
    integrator: str = "rk4"
    initial_q: Optional[list] = None
    initial_qd: Optional[list] = None
    torques: TorqueInput = field(default_factory=TorqueInput)
    on_contact: str = "continue"


@dataclass
class Scene:
    """A whole scene: the manipulator, its environment, loads and the two problems' inputs."""

    name: str = "scene"
    gravity: tuple = (0.0, 0.0, -9.81)
    manipulator: Manipulator = field(default_factory=Manipulator)
    environment: list = field(default_factory=list)
    loads: list = field(default_factory=list)
    motion: Optional[Motion] = None
    simulation: Optional[Simulation] = None
    problem: str = "inverse-dynamics"  # the problem chosen to run (the GUI's, `raums solve` without --problem)
    method: str = "lagrange-euler"  # the method chosen for it
    source_path: Optional[str] = field(default=None, compare=False)

    def copy(self) -> "Scene":
        """A deep copy (a snapshot for a worker thread)."""
        return copy.deepcopy(self)
