"""Scenes built in code for the collision tests."""
from __future__ import annotations

import numpy as np

from raums_gui.model import DH, EnvironmentObject, Inertia, Joint, Link, Manipulator, Pose, Scene, Shape


def link(name, a=0.0, d=0.0, alpha=0.0, theta=0.0, shapes=(), kind="revolute"):
    return Link(name=name, joint=Joint(type=kind, dh=DH(a=a, alpha=alpha, d=d, theta=theta)), mass=1.0,
                inertia=Inertia(0.01, 0.01, 0.01), shapes=list(shapes))


def capsule_along_x(length, radius):
    """A capsule whose core runs from x = -length to x = 0 (a standard-DH link of a = length)."""
    return Shape("capsule", radius=radius, length=length, origin=Pose((-length / 2, 0.0, 0.0), (0.0, np.pi / 2, 0.0)))


def obj(name, shape, xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0)):
    return EnvironmentObject(name=name, shape=shape, pose=Pose(tuple(xyz), tuple(rpy)))


def scene(links, env=(), convention="standard", base=None, source_path=None):
    m = Manipulator(name="arm", links=list(links), dh_convention=convention, base=base or Pose())
    s = Scene(name="test", manipulator=m, environment=list(env))
    s.source_path = source_path
    return s


def planar_arm(lengths, radius=0.05, explicit=True):
    """A planar arm turning about z: link i is a capsule of ``radius`` along its a = lengths[i]."""
    return [link(f"l{i + 1}", a=L, shapes=[capsule_along_x(L, radius)] if explicit else []) for i, L in enumerate(lengths)]


def first_contact_within_one_step(res, t_star, pair):
    """The first contact sample of ``pair`` is the first sample at or after t_star (within a step)."""
    p = res.pair_index(*pair)
    hits = np.flatnonzero(res.pair_contact[:, p])
    assert hits.size, f"{pair} never touches"
    t = res.t
    dt = t[1] - t[0]
    t_hit = t[hits[0]]
    assert t_star - 1e-9 <= t_hit <= t_star + dt + 1e-9, (t_hit, t_star)
    return t_hit
