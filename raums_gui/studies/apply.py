"""Writing a drive choice into a scene, and the chosen drives' masses onto the links that carry them.

:func:`apply_selection` returns a new scene (the given one is left unchanged) whose drives of the
chosen joints read, from the catalog's motor m and gear g: ``gear_ratio`` G (with the sign the
scene's ratio had), ``rotor_inertia`` m.rotor_inertia + g.inertia (motor side, kg·m²; the model
reflects it as G²J), ``torque_limit`` min(g.peak_torque, G·η·m.peak_torque) and
``velocity_limit`` min(m.max_speed, g.max_input_speed)/G (joint side). The friction figures stay
as they were (catalogs give none). Joints with nothing chosen keep their drives.

:func:`with_drive_masses` adds the mass of joint j's motor and gear to link j−1, which carries
them (the base carries joint 1's), as a point mass on joint j's axis: at the origin of link frame
j−1 (standard DH), at (a, 0, 0) in it (modified DH), or at the joint's ``origin.xyz`` (URDF style).
The link's mass, centre of mass and inertia about the new centre (parallel-axis theorem) change.
"""
from __future__ import annotations

import copy

import numpy as np

from ..model.components import Inertia
from .catalog import Catalog

INERTIA_KEYS = ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")


def _parts(catalog: Catalog, choice):
    motor = next(m for m in catalog.motors if m["name"] == choice.motor)
    gear = next(g for g in catalog.gears if g["name"] == choice.gear)
    return motor, gear


def apply_selection(scene, selection, catalog: Catalog):
    """A copy of ``scene`` with the chosen drives written in (see the module docstring)."""
    out = scene.copy()
    for choice in selection:
        if not choice.chosen:
            continue
        motor, gear = _parts(catalog, choice)
        drive = out.manipulator.links[choice.joint - 1].drive
        G = gear["ratio"]
        drive.gear_ratio = -G if drive.gear_ratio < 0 else G
        drive.rotor_inertia = motor["rotor_inertia"] + gear["inertia"]
        drive.torque_limit = min(gear["peak_torque"], G * gear["efficiency"] * motor["peak_torque"])
        drive.velocity_limit = min(motor["max_speed"], gear["max_input_speed"]) / G
    return out


def _axis_point(manipulator, i: int) -> np.ndarray:
    """A point of joint i's axis in link frame i−1 (i ≥ 1, indices from 0)."""
    joint = manipulator.links[i].joint
    if joint.dh is None:
        return np.asarray(joint.origin.xyz, dtype=float)
    if manipulator.dh_convention == "modified":
        return np.array([joint.dh.a, 0.0, 0.0])
    return np.zeros(3)


def _skew_square(r) -> np.ndarray:
    """|r|²·I − r rᵀ: the inertia of a unit point mass at r about the origin."""
    return float(r @ r) * np.eye(3) - np.outer(r, r)


def with_drive_masses(scene, selection):
    """A copy of ``scene`` with each chosen drive's mass on the link that carries it."""
    out = scene.copy()
    links = out.manipulator.links
    for choice in selection:
        i = choice.joint - 1
        if not choice.chosen or i == 0:
            continue
        parent = links[i - 1]
        M = choice.mass
        p = _axis_point(out.manipulator, i)
        c = np.asarray(parent.com, dtype=float)
        m = float(parent.mass)
        total = m + M
        c_new = (m * c + M * p) / total
        I = parent.inertia.matrix() + m * _skew_square(c - c_new) + M * _skew_square(p - c_new)
        parent.mass, parent.com, parent.inertia = total, tuple(float(x) for x in c_new), Inertia.from_matrix(I)
    return out


def drive_mass_document(document: dict, scene, selection) -> dict:
    """The scene document with the link masses, centres and inertias of :func:`with_drive_masses`."""
    heavy = with_drive_masses(scene, selection)
    out = copy.deepcopy(document)
    for k, new in enumerate(heavy.manipulator.links):
        if new.mass == scene.manipulator.links[k].mass:
            continue
        doc_link = out["manipulator"]["links"][k]
        doc_link["mass"] = new.mass
        doc_link["com"] = list(new.com)
        doc_link["inertia"] = {key: float(getattr(new.inertia, key)) for key in INERTIA_KEYS}
    return out
