"""The compiled, immutable robot model that the algorithms read.

Every joint, whatever way the scene gives it (standard DH, modified DH, URDF origin + axis), is
compiled to one form:

    world_T_body[i] = world_T_body[i-1] @ parent_T_joint[i] @ M_z(q[i])

where ``M_z`` is a rotation about (revolute) or a translation along (prismatic) the local z axis
of the joint frame; ``world_T_body[-1]`` is the identity (the world), and ``parent_T_joint[0]``
includes the manipulator's base pose. The *body frame* i is the joint frame after the motion.
The scene's *link frame* i (where centre of mass, inertia and shapes are given — the DH frame for
DH joints) is ``world_T_link[i] = world_T_body[i] @ body_T_link[i]``.

Inertial data are stored in body frames: ``mass[i]``, ``com[i]`` (m), ``inertia[i]`` (3x3 about
the centre of mass, kg·m²) and ``pseudo_inertia[i]`` (4x4 ``J = ∫ r r^T dm`` about the body origin,
the ``J_j`` of the Lagrange–Euler equations).

Drive data are joint side except the rotor inertia (motor side, reflected as G²·Jm). Coulomb
friction is kept as two magnitudes per joint, ``coulomb_pos`` (while q̇ > 0) and ``coulomb_neg``
(while q̇ < 0), equal for a symmetric drive.
"""
from __future__ import annotations

import dataclasses
import weakref
from dataclasses import dataclass

import numpy as np

from ..spatial import dh_modified, dh_standard, rot_x_h, rot_z_h, rotation_z_to, trans_x, trans_z, transform
from .components import Manipulator, edit_stamp

REVOLUTE = 0
PRISMATIC = 1


def pseudo_inertia(mass: float, com, inertia_com) -> np.ndarray:
    """4x4 pseudo-inertia ``J = ∫ r̄ r̄ᵀ dm`` about the frame origin from the mass, the centre of
    mass (m) and the inertia tensor about the centre of mass (kg·m²), all in one frame.

    With I_o the inertia tensor about the origin (parallel axis), ∫ r rᵀ dm = ½ tr(I_o)·1 − I_o:
    diagonal (−Ixx+Iyy+Izz)/2 …, off-diagonal ∫xy dm = −I_o,xy; last column m·r_c; corner m.
    """
    c = np.asarray(com, dtype=float)
    I_o = np.asarray(inertia_com, dtype=float) + mass * (float(c @ c) * np.eye(3) - np.outer(c, c))
    J = np.zeros((4, 4))
    J[:3, :3] = 0.5 * np.trace(I_o) * np.eye(3) - I_o
    J[:3, 3] = mass * c
    J[3, :3] = mass * c
    J[3, 3] = mass
    return J


def _nan_if_none(v) -> float:
    return np.nan if v is None else float(v)


@dataclass(frozen=True, eq=False)
class RobotModel:
    """Immutable arrays of a serial manipulator (see the module docstring for the frames)."""

    name: str
    link_names: tuple
    joint_type: np.ndarray  # (n,) int64: REVOLUTE or PRISMATIC
    parent_T_joint: np.ndarray  # (n, 4, 4)
    body_T_link: np.ndarray  # (n, 4, 4)
    body_T_tool: np.ndarray  # (4, 4), in the last body frame
    mass: np.ndarray  # (n,)
    com: np.ndarray  # (n, 3), body frame
    inertia: np.ndarray  # (n, 3, 3), about the centre of mass, body axes
    pseudo_inertia: np.ndarray  # (n, 4, 4), body frame
    q_lower: np.ndarray  # (n,), -inf when none
    q_upper: np.ndarray  # (n,), +inf when none
    gear_ratio: np.ndarray  # (n,)
    rotor_inertia: np.ndarray  # (n,), motor side
    viscous_friction: np.ndarray  # (n,), joint side
    coulomb_pos: np.ndarray  # (n,) >= 0, joint side: the Coulomb friction torque while q̇ > 0 is +coulomb_pos
    coulomb_neg: np.ndarray  # (n,) >= 0, joint side: ... and while q̇ < 0 it is −coulomb_neg (0 at q̇ = 0)
    torque_limit: np.ndarray  # (n,), nan when none
    velocity_limit: np.ndarray  # (n,), nan when none

    @property
    def n(self) -> int:
        return len(self.link_names)

    @property
    def reflected_inertia(self) -> np.ndarray:
        """Rotor inertia reflected to the joints, G²·Jm (kg·m² or kg)."""
        return self.gear_ratio**2 * self.rotor_inertia

    @property
    def coulomb_friction(self) -> np.ndarray:
        """The mean Coulomb friction magnitude (c_pos + c_neg)/2 per joint (n,): exactly c for a
        symmetric drive. Where the two directions differ use :meth:`coulomb_torque`."""
        return 0.5 * (self.coulomb_pos + self.coulomb_neg)

    @property
    def coulomb_asymmetric(self) -> bool:
        return bool(np.any(self.coulomb_pos != self.coulomb_neg))

    def coulomb_torque(self, qd) -> np.ndarray:
        """The Coulomb friction torque at joint velocities ``qd`` ((n,) or (S, n)): +c_pos where
        q̇ > 0, −c_neg where q̇ < 0, 0 at q̇ = 0 — what the kernels add (``kernels.drive_tau``)."""
        qd = np.asarray(qd, dtype=float)
        return np.where(qd > 0.0, self.coulomb_pos, np.where(qd < 0.0, -self.coulomb_neg, 0.0))

    def friction_torque(self, qd) -> np.ndarray:
        """Viscous and Coulomb friction torque at ``qd``: b q̇ + :meth:`coulomb_torque` (joint side)."""
        return self.viscous_friction * np.asarray(qd, dtype=float) + self.coulomb_torque(qd)

    @property
    def has_drive_terms(self) -> bool:
        return bool(
            np.any(self.reflected_inertia) or np.any(self.viscous_friction)
            or np.any(self.coulomb_pos) or np.any(self.coulomb_neg)
        )


def _joint_pre_post(link, convention: str):
    """The joint's ``A = pre @ M_z(q) @ post`` split (parent link frame -> link frame)."""
    j = link.joint
    if j.dh is not None:
        a, alpha, d, theta = j.dh.a, j.dh.alpha, j.dh.d, j.dh.theta
        # Rz(theta) and Tz(d) commute with M_z(q), so the motion can be put first (standard)
        # or right after Rx(alpha) Tx(a) (modified) for both joint types.
        if convention == "standard":
            return np.eye(4), dh_standard(a, alpha, d, theta)
        return rot_x_h(alpha) @ trans_x(a), rot_z_h(theta) @ trans_z(d)
    R_axis = rotation_z_to(j.axis if j.axis is not None else (0.0, 0.0, 1.0))
    origin = j.origin.matrix() if j.origin is not None else np.eye(4)
    return origin @ transform(R_axis), transform(R_axis.T)


def _inertials(link, body_T_link: np.ndarray) -> tuple:
    """(mass, com, inertia, pseudo-inertia) of one link in its body frame."""
    mass = float(link.mass)
    R, p = body_T_link[:3, :3], body_T_link[:3, 3]
    com = R @ np.asarray(link.com, dtype=float) + p
    inertia = R @ link.inertia.matrix() @ R.T
    return mass, com, inertia, pseudo_inertia(mass, com, inertia)


def _joint_values(link) -> dict:
    """The per-joint numbers of the model that are not frames or inertials (limits, drive)."""
    lim, d = link.joint.limits, link.drive
    return dict(
        q_lower=-np.inf if lim.lower is None else float(lim.lower),
        q_upper=np.inf if lim.upper is None else float(lim.upper),
        gear_ratio=float(d.gear_ratio),
        rotor_inertia=float(d.rotor_inertia),
        viscous_friction=float(d.viscous_friction),
        coulomb_pos=float(d.coulomb_pair[0]),
        coulomb_neg=float(d.coulomb_pair[1]),
        torque_limit=_nan_if_none(d.torque_limit),
        velocity_limit=_nan_if_none(d.velocity_limit),
    )


_INERTIALS = ("mass", "com", "inertia", "pseudo_inertia")
_JOINT_VALUES = ("q_lower", "q_upper", "gear_ratio", "rotor_inertia", "viscous_friction", "coulomb_pos", "coulomb_neg",
                 "torque_limit", "velocity_limit")


def _set_link(arrays: dict, i: int, link, body_T_link: np.ndarray) -> None:
    for key, value in zip(_INERTIALS, _inertials(link, body_T_link)):
        arrays[key][i] = value
    for key, value in _joint_values(link).items():
        arrays[key][i] = value


def compile_manipulator(manipulator: Manipulator) -> RobotModel:
    """Compile the (validated) manipulator components into a :class:`RobotModel`."""
    links = manipulator.links
    n = len(links)
    parent_T_joint = np.zeros((n, 4, 4))
    body_T_link = np.zeros((n, 4, 4))
    link_T_prev = manipulator.base.matrix()  # previous link frame (world -> base for joint 1)
    for i, link in enumerate(links):
        pre, post = _joint_pre_post(link, manipulator.dh_convention)
        parent_T_joint[i] = link_T_prev @ pre
        body_T_link[i] = post
        link_T_prev = post
    tool = body_T_link[n - 1] @ manipulator.tool.matrix() if n else manipulator.tool.matrix()
    arrays = dict(
        joint_type=np.array([REVOLUTE if l.joint.type == "revolute" else PRISMATIC for l in links], dtype=np.int64),
        parent_T_joint=parent_T_joint,
        body_T_link=body_T_link,
        body_T_tool=tool,
        mass=np.zeros(n), com=np.zeros((n, 3)), inertia=np.zeros((n, 3, 3)), pseudo_inertia=np.zeros((n, 4, 4)),
        **{key: np.zeros(n) for key in _JOINT_VALUES},
    )
    for i, link in enumerate(links):
        _set_link(arrays, i, link, body_T_link[i])
    for a in arrays.values():
        a.setflags(write=False)
    return RobotModel(name=manipulator.name, link_names=tuple(l.name for l in links), **arrays)


def recompile_links(model: RobotModel, manipulator: Manipulator, changed) -> RobotModel:
    """``compile_manipulator(manipulator)`` for a manipulator that differs from the one ``model``
    was compiled from only in the masses, centres of mass, inertias, joint limits and drives of
    the links numbered in ``changed`` (its joints, frames, base and tool the same): those links
    compiled again, the rest of ``model`` copied — the same numbers to the last digit."""
    if not changed:
        return model
    changed_arrays = {key: getattr(model, key).copy() for key in (*_INERTIALS, *_JOINT_VALUES)}
    for i in changed:
        _set_link(changed_arrays, i, manipulator.links[i], model.body_T_link[i])
    for a in changed_arrays.values():
        a.setflags(write=False)
    return dataclasses.replace(model, name=manipulator.name, **changed_arrays)


# id(manipulator) -> (weak reference to it, edit stamp before compiling, its links, their ids, model)
_compiled: dict = {}


def _holds_mutable_values(manipulator: Manipulator) -> bool:
    """True when a value the model is compiled from could change without an attribute
    assignment: a list or an array held where a tuple or a number is expected (a com given as a
    list, then edited in place). Such a manipulator is compiled at every call."""
    parts = [manipulator.base, manipulator.tool]
    for link in manipulator.links:
        j = link.joint
        parts += [link, link.inertia, link.drive, j, j.dh, j.origin, j.limits]
    mutable = (list, dict, set, np.ndarray)
    for part in parts:
        for name, v in (vars(part).items() if part is not None else ()):
            if name not in ("shapes", "visual_shapes") and (
                    isinstance(v, mutable) or isinstance(v, tuple) and any(isinstance(x, mutable) for x in v)):
                return True
    return False


def as_model(robot) -> RobotModel:
    """A :class:`RobotModel` from a model or a :class:`Manipulator`. A manipulator is compiled
    once and its model reused while it is unchanged: no attribute of its components assigned
    since (:func:`~raums_gui.model.components.edit_stamp`) and the same link objects in its list."""
    if isinstance(robot, RobotModel):
        return robot
    if not isinstance(robot, Manipulator):
        raise TypeError(f"expected a Manipulator or RobotModel, got {type(robot).__name__}")
    key = id(robot)
    entry = _compiled.get(key)
    if (entry is not None and entry[1] == edit_stamp() and entry[0]() is robot
            and entry[3] == list(map(id, robot.links))):
        return entry[4]
    stamp = edit_stamp()  # taken first: an edit made while compiling renews it
    links = tuple(robot.links)
    model = compile_manipulator(robot)
    if not _holds_mutable_values(robot):
        ref = weakref.ref(robot, lambda _, key=key: _compiled.pop(key, None))
        _compiled[key] = (ref, stamp, links, [id(link) for link in links], model)
    return model
