"""Numerical inverse kinematics of the tool point: damped least squares on the tool Jacobian.

:func:`solve_ik` looks for joint values q (rad or m) whose tool frame ``world_T_tool(q)`` (see
:func:`raums_gui.kinematics.tool_transform`) matches a target ``world_T_target``: its position
(m, world frame) and, unless ``orientation=False``, its rotation. Each iteration solves
``(J Jᵀ + λ² 1) y = e``, ``Δq = Jᵀ y`` with the geometric Jacobian J (world frame) and the error
e = (p_target − p, log(R_target Rᵀ)) (m, rad; the rotation error as an axis times its angle in
world axes); the damping λ adapts (Levenberg–Marquardt: smaller after a step that lowers the
error, larger after one that does not, which is then refused). Every q stays inside the joints'
position limits (a step is clipped to them). The result says honestly whether the target was
reached: a target out of reach, or one the solver cannot find from ``q0``, ends with
``converged=False`` and the remaining error.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.robot import as_model
from . import body_transforms, jacobian_at

TOL_POSITION = 1e-6  # m
TOL_ROTATION = 1e-6  # rad
MAX_ITERATIONS = 300
DAMPING = 1e-2  # the initial λ (m or rad)


@dataclass(frozen=True)
class IKResult:
    """The outcome of :func:`solve_ik`: joint values ``q`` (rad or m, inside the limits), whether
    both errors fell below their tolerances, the errors left (m; rad) and the iterations used."""

    q: np.ndarray
    converged: bool
    position_error: float
    rotation_error: float
    iterations: int

    @property
    def residual(self) -> float:
        """The larger of the two errors (m or rad)."""
        return max(self.position_error, self.rotation_error)


def rotation_log(R: np.ndarray) -> np.ndarray:
    """The rotation vector (axis · angle, rad) of a rotation matrix R, the angle in [0, π]."""
    w = 0.5 * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])  # axis · sin(angle)
    angle = float(np.arctan2(np.linalg.norm(w), 0.5 * (np.trace(R) - 1.0)))
    if angle < 1e-9:
        return w
    if np.pi - angle > 1e-6:
        return w * (angle / np.sin(angle))
    # near π: the axis from the symmetric part, R + 1 = 2 a aᵀ (+ its small skew part)
    B = 0.5 * (R + np.eye(3))
    k = int(np.argmax(np.diag(B)))
    axis = B[:, k] / np.sqrt(max(B[k, k], 1e-300))
    if axis @ w < 0.0:
        axis = -axis
    return axis * angle


def pose_error(world_T_tool: np.ndarray, world_T_target: np.ndarray, orientation: bool = True) -> np.ndarray:
    """The 6-vector (m, rad; world frame) from the tool frame to the target: position, then
    rotation vector (zero when ``orientation`` is False)."""
    e = np.zeros(6)
    e[:3] = world_T_target[:3, 3] - world_T_tool[:3, 3]
    if orientation:
        e[3:] = rotation_log(world_T_target[:3, :3] @ world_T_tool[:3, :3].T)
    return e


def solve_ik(robot, world_T_target, q0, *, orientation: bool = True, tol_position: float = TOL_POSITION,
             tol_rotation: float = TOL_ROTATION, max_iterations: int = MAX_ITERATIONS,
             damping: float = DAMPING) -> IKResult:
    """Joint values (rad or m) that put the tool frame at ``world_T_target`` (4 x 4), from ``q0``.

    ``robot`` is a Manipulator or RobotModel; ``orientation=False`` matches the position only.
    ``q0`` is clipped into the limits first. See the module docstring for the method.
    """
    model = as_model(robot)
    target = np.asarray(world_T_target, dtype=float)
    lower, upper = model.q_lower, model.q_upper
    q = np.clip(np.asarray(q0, dtype=float).copy(), lower, upper)
    rows = slice(0, 6) if orientation else slice(0, 3)
    T = body_transforms(model, q)
    e = pose_error(T[-1] @ model.body_T_tool, target, orientation)
    cost = float(e @ e)
    lam = float(damping)
    iterations = 0
    while iterations < max_iterations and not _within(e, tol_position, tol_rotation):
        iterations += 1
        J = jacobian_at(model, T, model.n - 1, model.body_T_tool[:3, 3])[rows]
        y = np.linalg.solve(J @ J.T + lam * lam * np.eye(J.shape[0]), e[rows])
        q_new = np.clip(q + J.T @ y, lower, upper)
        T_new = body_transforms(model, q_new)
        e_new = pose_error(T_new[-1] @ model.body_T_tool, target, orientation)
        cost_new = float(e_new @ e_new)
        if cost_new < cost:
            q, T, e, cost = q_new, T_new, e_new, cost_new
            lam = max(lam * 0.5, 1e-9)
        else:
            lam *= 4.0
            if lam > 1e6:
                break
    return IKResult(q=q, converged=_within(e, tol_position, tol_rotation),
                    position_error=float(np.linalg.norm(e[:3])), rotation_error=float(np.linalg.norm(e[3:])),
                    iterations=iterations)


def _within(e: np.ndarray, tol_position: float, tol_rotation: float) -> bool:
    return bool(np.linalg.norm(e[:3]) <= tol_position and np.linalg.norm(e[3:]) <= tol_rotation)
