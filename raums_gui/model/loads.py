"""External loads (force and moment components) compiled to the arrays the kernels read.

A load acts ON its link. Its ``point`` is given in the link frame; its ``vector`` in the world or
the link frame. The arrays hold both in body frames (see :mod:`raums_gui.model.robot`) and the
time window as numbers (±inf when open).
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .robot import RobotModel

FORCE = 0
MOMENT = 1
IN_WORLD = 0
IN_BODY = 1


class LoadArrays(NamedTuple):
    """m loads as arrays (a named tuple: the compiled kernels take it as it is)."""

    link: np.ndarray  # (m,) int64 body index
    kind: np.ndarray  # (m,) int64 FORCE or MOMENT
    frame: np.ndarray  # (m,) int64 IN_WORLD or IN_BODY: the coordinates of ``vector``
    vector: np.ndarray  # (m, 3) N or N·m
    point: np.ndarray  # (m, 3) application point of a force, body frame (m)
    t0: np.ndarray  # (m,) s, active from
    t1: np.ndarray  # (m,) s, active until


def compile_loads(loads, model: RobotModel) -> LoadArrays:
    """Body-frame arrays of the scene's loads (links named by the loads must exist); ``[]``
    gives the empty arrays of a run without loads."""
    m = len(loads)
    link = np.zeros(m, dtype=np.int64)
    kind = np.zeros(m, dtype=np.int64)
    frame = np.zeros(m, dtype=np.int64)
    vector = np.zeros((m, 3))
    point = np.zeros((m, 3))
    t0 = np.full(m, -np.inf)
    t1 = np.full(m, np.inf)
    names = list(model.link_names)
    for k, load in enumerate(loads):
        b = names.index(load.link)
        link[k] = b
        kind[k] = FORCE if load.type == "force" else MOMENT
        frame[k] = IN_WORLD if load.frame == "world" else IN_BODY
        R, p = model.body_T_link[b][:3, :3], model.body_T_link[b][:3, 3]
        v = np.asarray(load.vector, dtype=float)
        vector[k] = v if load.frame == "world" else R @ v
        point[k] = R @ np.asarray(load.point, dtype=float) + p
        if load.start is not None:
            t0[k] = float(load.start)
        if load.end is not None:
            t1[k] = float(load.end)
    return LoadArrays(link, kind, frame, vector, point, t0, t1)
