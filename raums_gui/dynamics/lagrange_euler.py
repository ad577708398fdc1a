"""The Lagrange–Euler equations term by term, as the seed paper writes them (corrected).

This is the transparent O(n⁴) form of Fu, Gonzalez & Lee: the matrices ⁰Aᵢ, Uᵢⱼ, Uᵢⱼₖ, Jᵢ and
the coefficients D, hᵢₖₘ, c of eqs. (2)–(6). It serves the "inner workings" views and is the
independent reference the fast kernels (:mod:`raums_gui.dynamics.kernels`) are tested against.

All matrices use the scene's *link frames* (the DH frames for DH joints):
``A0[i] = ⁰Aᵢ = world_T_link[i]``; ``J[i]`` the pseudo-inertia of link i about its frame origin;
``U[i, j] = ∂⁰Aᵢ/∂qⱼ`` (zero for j > i); ``U2[i, j, k] = ∂Uᵢⱼ/∂qₖ``; ``Q[j]`` is the joint's derivative
operator in the frame it acts in (the paper's Qⱼ: revolute Q[0,1] = −1, Q[1,0] = 1; prismatic
Q[2,3] = 1), generalised here to any joint frame.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.robot import REVOLUTE, RobotModel, as_model, pseudo_inertia
from ..spatial import inverse
from ..kinematics import body_transforms

Q_REVOLUTE = np.array([[0.0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]])
Q_PRISMATIC = np.array([[0.0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1], [0, 0, 0, 0]])


@dataclass(frozen=True)
class LagrangeEulerTerms:
    """Every intermediate of the Lagrange–Euler equations at one sample (link frames)."""

    A0: np.ndarray  # (n, 4, 4)  ⁰Aᵢ
    U: np.ndarray  # (n, n, 4, 4)  Uᵢⱼ
    U2: np.ndarray  # (n, n, n, 4, 4)  Uᵢⱼₖ
    J: np.ndarray  # (n, 4, 4)  Jᵢ
    D: np.ndarray  # (n, n)
    h_ikm: np.ndarray  # (n, n, n)
    h: np.ndarray  # (n,)  Σ hᵢₖₘ q̇ₖ q̇ₘ
    c: np.ndarray  # (n,)

    def tau(self, qdd) -> np.ndarray:
        """τ = D q̈ + h + c (eq. (2))."""
        return self.D @ np.asarray(qdd, dtype=float) + self.h + self.c


def link_pseudo_inertias(model: RobotModel) -> np.ndarray:
    """Jᵢ about the scene's link frames (the paper's), from the body-frame data of the model."""
    J = np.empty((model.n, 4, 4))
    for i in range(model.n):
        link_T_body = inverse(model.body_T_link[i])
        R, p = link_T_body[:3, :3], link_T_body[:3, 3]
        J[i] = pseudo_inertia(model.mass[i], R @ model.com[i] + p, R @ model.inertia[i] @ R.T)
    return J


def terms(robot, q, qd, gravity=(0.0, 0.0, -9.81)) -> LagrangeEulerTerms:
    """D, hᵢₖₘ, h and c at (q, q̇) by the paper's sums (3), (4), (6), with every Uᵢⱼ and Uᵢⱼₖ."""
    model = as_model(robot)
    n = model.n
    q = np.asarray(q, dtype=float)
    qd = np.asarray(qd, dtype=float)
    T = body_transforms(model, q)  # world_T_body (joint frame after the motion)
    A0 = T @ model.body_T_link
    Qs = [Q_REVOLUTE if model.joint_type[j] == REVOLUTE else Q_PRISMATIC for j in range(n)]
    # Uᵢⱼ = ⁰T_j Qⱼ ʲT_i ; in body j the joint acts about its own z, so Qⱼ is the paper's operator
    T_inv = inverse(T)
    U = np.zeros((n, n, 4, 4))
    for i in range(n):
        for j in range(i + 1):
            U[i, j] = T[j] @ Qs[j] @ T_inv[j] @ A0[i]
    U2 = np.zeros((n, n, n, 4, 4))
    for i in range(n):
        for j in range(i + 1):
            for k in range(i + 1):
                a, b = min(j, k), max(j, k)
                U2[i, j, k] = T[a] @ Qs[a] @ T_inv[a] @ T[b] @ Qs[b] @ T_inv[b] @ A0[i]
    J = link_pseudo_inertias(model)
    D = np.zeros((n, n))
    for i in range(n):
        for k in range(n):
            D[i, k] = sum(np.trace(U[j, k] @ J[j] @ U[j, i].T) for j in range(max(i, k), n))
    h_ikm = np.zeros((n, n, n))
    for i in range(n):
        for k in range(n):
            for m in range(n):
                h_ikm[i, k, m] = sum(np.trace(U2[j, k, m] @ J[j] @ U[j, i].T) for j in range(max(i, k, m), n))
    g = np.append(np.asarray(gravity, dtype=float), 0.0)
    r = np.array([[*model.com[j], 1.0] for j in range(n)])  # centre of mass, body frame
    r_link = np.einsum("jab,jb->ja", inverse(model.body_T_link), r)
    c = np.array([sum(-model.mass[j] * g @ U[j, i] @ r_link[j] for j in range(i, n)) for i in range(n)])
    h = np.einsum("ikm,k,m->i", h_ikm, qd, qd)
    return LagrangeEulerTerms(A0=A0, U=U, U2=U2, J=J, D=D, h_ikm=h_ikm, h=h, c=c)
