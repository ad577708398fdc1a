"""Frames, transforms and their conventions — written once, here.

Conventions used throughout raums_gui
-------------------------------------
- A homogeneous transform ``a_T_b`` is a 4x4 array that maps coordinates of a point given in
  frame b into frame a:  ``p_a = a_T_b @ p_b`` (``p`` homogeneous, last entry 1).
  Chains compose left to right: ``a_T_c = a_T_b @ b_T_c``.
- Rotations are 3x3 arrays with the same reading (``a_R_b``).
- Roll–pitch–yaw as in URDF: ``R = Rz(yaw) @ Ry(pitch) @ Rx(roll)``.
- Denavit–Hartenberg (standard, Fu–Gonzalez–Lee / Corke):
  ``(i-1)_T_i = Rz(theta) Tz(d) Tx(a) Rx(alpha)``; link frame i at the distal end of link i.
  Modified (Craig): ``(i-1)_T_i = Rx(alpha) Tx(a) Rz(theta) Tz(d)``; link frame i at joint i.
- All lengths in metres, angles in radians.
"""
from __future__ import annotations

import numpy as np


def rot_x(angle: float) -> np.ndarray:
    """3x3 rotation about x by ``angle`` (rad)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(angle: float) -> np.ndarray:
    """3x3 rotation about y by ``angle`` (rad)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(angle: float) -> np.ndarray:
    """3x3 rotation about z by ``angle`` (rad)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rpy_to_matrix(rpy) -> np.ndarray:
    """URDF roll–pitch–yaw (rad) to a rotation: Rz(yaw) @ Ry(pitch) @ Rx(roll)."""
    roll, pitch, yaw = (float(v) for v in rpy)
    return rot_z(yaw) @ rot_y(pitch) @ rot_x(roll)


def matrix_to_rpy(R: np.ndarray) -> np.ndarray:
    """Inverse of :func:`rpy_to_matrix` (pitch in [-pi/2, pi/2]; roll = 0 at the singularity)."""
    R = np.asarray(R, dtype=float)
    pitch = np.arctan2(-R[2, 0], np.hypot(R[0, 0], R[1, 0]))
    if np.hypot(R[0, 0], R[1, 0]) < 1e-12:
        roll = 0.0
        yaw = np.arctan2(-R[0, 1], R[1, 1])
    else:
        roll = np.arctan2(R[2, 1], R[2, 2])
        yaw = np.arctan2(R[1, 0], R[0, 0])
    return np.array([roll, pitch, yaw])


def transform(R=None, p=None) -> np.ndarray:
    """4x4 homogeneous transform from a rotation ``R`` (3x3) and a translation ``p`` (3,)."""
    T = np.eye(4)
    if R is not None:
        T[:3, :3] = R
    if p is not None:
        T[:3, 3] = p
    return T


def pose_matrix(xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0)) -> np.ndarray:
    """4x4 transform of a URDF-style pose (translation ``xyz`` then rotation ``rpy``)."""
    return transform(rpy_to_matrix(rpy), np.asarray(xyz, dtype=float))


def inverse(T: np.ndarray) -> np.ndarray:
    """Inverse of a rigid transform (or a batch ``(..., 4, 4)`` of them)."""
    T = np.asarray(T, dtype=float)
    R = T[..., :3, :3]
    p = T[..., :3, 3]
    Ti = np.zeros_like(T)
    Rt = np.swapaxes(R, -1, -2)
    Ti[..., :3, :3] = Rt
    Ti[..., :3, 3] = -np.einsum("...ij,...j->...i", Rt, p)
    Ti[..., 3, 3] = 1.0
    return Ti


def trans_x(a: float) -> np.ndarray:
    return transform(p=(a, 0.0, 0.0))


def trans_z(d: float) -> np.ndarray:
    return transform(p=(0.0, 0.0, d))


def rot_x_h(angle: float) -> np.ndarray:
    return transform(rot_x(angle))


def rot_z_h(angle: float) -> np.ndarray:
    return transform(rot_z(angle))


def dh_standard(a: float, alpha: float, d: float, theta: float) -> np.ndarray:
    """Standard DH link transform ``(i-1)_T_i = Rz(theta) Tz(d) Tx(a) Rx(alpha)``."""
    return rot_z_h(theta) @ trans_z(d) @ trans_x(a) @ rot_x_h(alpha)


def dh_modified(a: float, alpha: float, d: float, theta: float) -> np.ndarray:
    """Modified (Craig) DH link transform ``(i-1)_T_i = Rx(alpha) Tx(a) Rz(theta) Tz(d)``."""
    return rot_x_h(alpha) @ trans_x(a) @ rot_z_h(theta) @ trans_z(d)


def rotation_z_to(axis) -> np.ndarray:
    """A rotation ``R`` with ``R @ [0, 0, 1] == axis`` (axis normalised; chosen minimal)."""
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    z = np.array([0.0, 0.0, 1.0])
    c = float(z @ a)
    v = np.cross(z, a)
    s = np.linalg.norm(v)
    if s < 1e-12:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    k = v / s
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + s * K + (1 - c) * (K @ K)


def skew(v) -> np.ndarray:
    """3x3 cross-product matrix: ``skew(v) @ w == cross(v, w)``."""
    x, y, z = (float(c) for c in v)
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
