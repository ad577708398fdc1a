"""Forward kinematics: frames of bodies, links and the tool; Jacobians.

Frames as in :mod:`raums_gui.model.robot` and :mod:`raums_gui.spatial`: ``world_T_body[i]`` is
joint frame i after its motion, ``world_T_link[i] = world_T_body[i] @ body_T_link[i]`` the scene's
link frame i (the DH frame). ``q`` is (n,) or a batch (S, n); results gain the batch axis first.
"""
from __future__ import annotations

import numpy as np

from ..model.robot import REVOLUTE, RobotModel, as_model
from .frames import body_transforms as body_transforms_kernel


def body_transforms(robot, q) -> np.ndarray:
    """world_T_body, (n, 4, 4) or (S, n, 4, 4)."""
    model = as_model(robot)
    q = np.asarray(q, dtype=float)
    qs = np.ascontiguousarray(np.atleast_2d(q))
    out = np.empty((qs.shape[0], model.n, 4, 4))
    for k in range(qs.shape[0]):
        body_transforms_kernel(model.joint_type, model.parent_T_joint, qs[k], out[k])
    return out[0] if q.ndim == 1 else out


def link_transforms(robot, q) -> np.ndarray:
    """world_T_link (the scene's link frames), (n, 4, 4) or (S, n, 4, 4)."""
    model = as_model(robot)
    return body_transforms(model, q) @ model.body_T_link


def tool_transform(robot, q) -> np.ndarray:
    """world_T_tool, (4, 4) or (S, 4, 4)."""
    model = as_model(robot)
    return body_transforms(model, q)[..., -1, :, :] @ model.body_T_tool


def point_jacobian(robot, q, link: int, point_body=(0.0, 0.0, 0.0)) -> np.ndarray:
    """Geometric Jacobian (6, n) of a point fixed to body ``link`` (body-frame coordinates, m):
    rows 0–2 the point's linear velocity, rows 3–5 the body's angular velocity, world frame."""
    model = as_model(robot)
    return jacobian_at(model, body_transforms(model, np.asarray(q, dtype=float)), link, point_body)


def jacobian_at(model: RobotModel, T: np.ndarray, link: int, point_body=(0.0, 0.0, 0.0)) -> np.ndarray:
    """:func:`point_jacobian` from the body frames ``T`` = world_T_body (n, 4, 4) already computed."""
    p = T[link, :3, :3] @ np.asarray(point_body, dtype=float) + T[link, :3, 3]
    Jac = np.zeros((6, model.n))
    for i in range(link + 1):
        z, o = T[i, :3, 2], T[i, :3, 3]
        if model.joint_type[i] == REVOLUTE:
            Jac[:3, i] = np.cross(z, p - o)
            Jac[3:, i] = z
        else:
            Jac[:3, i] = z
    return Jac


def tool_jacobian(robot, q) -> np.ndarray:
    """Geometric Jacobian (6, n) of the tool point (world frame)."""
    model = as_model(robot)
    return point_jacobian(model, q, model.n - 1, model.body_T_tool[:3, 3])
