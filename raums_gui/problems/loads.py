"""External loads (force and moment components) compiled for the kernels.

A load acts ON its link. Its ``point`` is given in the link frame; its ``vector`` in the world or
the link frame. The kernels want both in body frames (see :mod:`raums_gui.model.robot`), and
the time window as numbers (±inf when open).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.robot import RobotModel


@dataclass(frozen=True)
class LoadArrays:
    link: np.ndarray  # (m,) body index
    kind: np.ndarray  # (m,) 0 force, 1 moment
    frame: np.ndarray  # (m,) 0 world, 1 body
    vector: np.ndarray  # (m, 3) N or N·m; body coordinates when frame == 1
    point: np.ndarray  # (m, 3) application point, body frame (m)
    t0: np.ndarray  # (m,) s
    t1: np.ndarray  # (m,) s

    def args(self):
        return (self.link, self.kind, self.frame, self.vector, self.point, self.t0, self.t1)


def compile_loads(loads, model: RobotModel) -> LoadArrays:
    """Body-frame arrays of the scene's loads (links named by the loads must exist)."""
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
        kind[k] = 0 if load.type == "force" else 1
        frame[k] = 0 if load.frame == "world" else 1
        R, p = model.body_T_link[b][:3, :3], model.body_T_link[b][:3, 3]
        v = np.asarray(load.vector, dtype=float)
        vector[k] = v if load.frame == "world" else R @ v
        point[k] = R @ np.asarray(load.point, dtype=float) + p
        if load.start is not None:
            t0[k] = float(load.start)
        if load.end is not None:
            t1[k] = float(load.end)
    return LoadArrays(link, kind, frame, vector, point, t0, t1)
