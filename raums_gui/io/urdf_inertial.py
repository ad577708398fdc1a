"""Inertia of URDF links merged into one body (the parallel-axis theorem), and the checks on it.

Inertia in kg·m² about the centre of mass, masses in kg, positions in m; ``B_T_L`` maps URDF
link-frame coordinates into the body frame B.
"""
from __future__ import annotations

from typing import Optional

import numpy as np


def indefinite(I: np.ndarray) -> Optional[list]:
    """The eigenvalues (kg·m²) of an inertia tensor that is not positive semi-definite, else None."""
    eig = np.linalg.eigvalsh(I)
    return np.round(eig, 12).tolist() if eig[0] < -1e-12 * max(1.0, float(np.abs(I).max())) else None


def check_merged(ctx, link: Optional[str], part_links: list, I: np.ndarray) -> None:
    """Refuse a merged body (URDF link ``link``'s, the base's for None) whose inertia is not
    positive semi-definite, naming its URDF links; warn about indefinite links merged into a
    semi-definite body, and about links without ``<inertial>`` (massless) that move with a joint."""
    body = f"link '{link}'" if link is not None else "the base"
    bad = [ul for ul in part_links if ul.indefinite is not None]
    eig = indefinite(I)
    if eig is not None:
        culprit = bad[0] if bad else part_links[0]
        merged = f", nor is that of {body} it is merged into (eigenvalues {eig})" if len(part_links) > 1 else ""
        raise ctx.error(f"link '{culprit.name}'.inertial.inertia", "the inertia tensor is not positive semi-definite "
                        f"(eigenvalues {culprit.indefinite or eig}){merged}", culprit.line)
    for ul in bad:
        if link is not None:
            ctx.warn(f"link '{ul.name}'.inertial.inertia", "urdf-indefinite-into-link", ul.indefinite, link)
        else:
            ctx.warn(f"link '{ul.name}'.inertial.inertia", "urdf-indefinite-into-base", ul.indefinite)
    for ul in part_links:
        if not ul.has_inertial and link is not None:
            ctx.warn(f"link '{ul.name}'", "urdf-massless", link)


def merge_inertial(parts):
    """Mass, centre of mass and inertia (about it) in a body frame B of URDF links given as
    [(B_T_L, _ULink)], by the parallel-axis theorem."""
    items = []
    for T, ul in parts:
        if ul.mass == 0 and not np.any(ul.inertia):
            continue
        R = T[:3, :3] @ ul.inertial_T[:3, :3]
        c = T[:3, :3] @ ul.inertial_T[:3, 3] + T[:3, 3]
        items.append((ul.mass, c, R @ ul.inertia @ R.T))
    if not items:
        return 0.0, np.zeros(3), np.zeros((3, 3))
    M = float(sum(m for m, _, _ in items))
    massive = [it for it in items if it[0] > 0]
    if len(massive) == 1:
        C = massive[0][1]
    elif M > 0:
        C = sum(m * c for m, c, _ in items) / M
    else:
        C = np.zeros(3)
    I = np.zeros((3, 3))
    for m, c, Ic in items:
        I = I + Ic
        if m > 0 and (len(massive) > 1):
            d = c - C
            I = I + m * (float(d @ d) * np.eye(3) - np.outer(d, d))
    if len(items) > 1:
        I = 0.5 * (I + I.T)
    return M, np.array(C, dtype=float), I
