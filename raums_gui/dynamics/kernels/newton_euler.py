"""Newton–Euler τ and mass matrix, compiled: the recursive algorithm in body frames (Luh, Walker
& Paul) and the mass matrix by composite rigid bodies in the world frame.

Frames as in :mod:`raums_gui.model.robot` (``T[i] = world_T_body[i]``, each joint about or along
its local z); gravity ``g`` is a world-frame vector (m/s²).
"""
from __future__ import annotations

from numba import njit

from ...kinematics.frames import body_transforms_into, joint_frame
from ...model.robot import REVOLUTE
from .work import JIT


@njit(**JIT)
def _cross(a, b, out):
    out[0] = a[1] * b[2] - a[2] * b[1]
    out[1] = a[2] * b[0] - a[0] * b[2]
    out[2] = a[0] * b[1] - a[1] * b[0]


@njit(**JIT)
def ne_tau(model, q, qd, qdd, g, fext, next_, tau, wk):
    """Rigid-body τ of a :class:`ModelArrays` ``model`` by the recursive Newton–Euler algorithm
    in body frames.

    ``fext``/``next_`` (n,3): external force and moment acting on each body, about the body
    origin, in body coordinates (subtracted from what the joints must supply). Only 3x3
    rotations and 3-vectors of the parent_T_body transforms: ``wk.world_T_body`` is not set.
    Leaves ``wk.parent_T_body`` set and the joint reactions — force and moment that link i-1
    exerts on link i about joint i's origin, body-i coordinates — in ``wk.force`` and ``wk.moment``."""
    n = q.shape[0]
    jtype, mass, com, inertia = model.joint_type, model.mass, model.com, model.inertia
    X, F, v, N = wk.parent_T_body, wk.force, wk.vec, wk.moment
    w, dw, a, t1, t2, t3, wn, dwn, an, f, m, p = v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11]
    w[:] = 0.0
    dw[:] = 0.0
    a[0] = -g[0]
    a[1] = -g[1]
    a[2] = -g[2]
    for i in range(n):
        A = X[i]  # parent_T_body: rotation parent_R_body, body origin p in the parent frame
        joint_frame(model.parent_T_joint[i], jtype[i], q[i], A)
        p[0] = A[0, 3]
        p[1] = A[1, 3]
        p[2] = A[2, 3]
        # a_parent + dw x p + w x (w x p), then rotate into the body frame
        _cross(dw, p, t1)
        _cross(w, p, t2)
        _cross(w, t2, t3)
        for r in range(3):
            t1[r] = a[r] + t1[r] + t3[r]
        for s in range(3):
            wn[s] = A[0, s] * w[0] + A[1, s] * w[1] + A[2, s] * w[2]
            dwn[s] = A[0, s] * dw[0] + A[1, s] * dw[1] + A[2, s] * dw[2]
            an[s] = A[0, s] * t1[0] + A[1, s] * t1[1] + A[2, s] * t1[2]
        if jtype[i] == REVOLUTE:
            # dw += (R^T w_parent) x (qd z) + qdd z ; w += qd z
            dwn[0] += wn[1] * qd[i]
            dwn[1] += -wn[0] * qd[i]
            dwn[2] += qdd[i]
            wn[2] += qd[i]
        else:
            # a += 2 w x (qd z) + qdd z
            an[0] += 2.0 * wn[1] * qd[i]
            an[1] += -2.0 * wn[0] * qd[i]
            an[2] += qdd[i]
        for r in range(3):
            w[r] = wn[r]
            dw[r] = dwn[r]
            a[r] = an[r]
        c = com[i]
        _cross(dw, c, t1)
        _cross(w, c, t2)
        _cross(w, t2, t3)
        I = inertia[i]
        for r in range(3):
            F[i, r] = mass[i] * (a[r] + t1[r] + t3[r])
            t2[r] = I[r, 0] * w[0] + I[r, 1] * w[1] + I[r, 2] * w[2]
        _cross(w, t2, t3)
        for r in range(3):
            N[i, r] = I[r, 0] * dw[0] + I[r, 1] * dw[1] + I[r, 2] * dw[2] + t3[r]
        # moment about the body origin: N_c + c x F
        _cross(c, F[i], t1)
        for r in range(3):
            N[i, r] += t1[r] - next_[i, r]
            F[i, r] -= fext[i, r]
    for i in range(n - 1, -1, -1):
        # f_i = F_i + R_{i+1} f_{i+1};  n_i = N_i + R_{i+1} n_{i+1} + p_{i+1} x (R_{i+1} f_{i+1})
        if i < n - 1:
            Xk = X[i + 1]
            for r in range(3):
                t1[r] = Xk[r, 0] * f[0] + Xk[r, 1] * f[1] + Xk[r, 2] * f[2]
                t2[r] = Xk[r, 0] * m[0] + Xk[r, 1] * m[1] + Xk[r, 2] * m[2]
            p[0] = Xk[0, 3]
            p[1] = Xk[1, 3]
            p[2] = Xk[2, 3]
            _cross(p, t1, t3)
            for r in range(3):
                f[r] = F[i, r] + t1[r]
                m[r] = N[i, r] + t2[r] + t3[r]
        else:
            for r in range(3):
                f[r] = F[i, r]
                m[r] = N[i, r]
        for r in range(3):  # keep the joint reaction (body i's frame, about its origin)
            F[i, r] = f[r]
            N[i, r] = m[r]
        tau[i] = m[2] if jtype[i] == REVOLUTE else f[2]


@njit(**JIT)
def ne_mass(model, q, M, wk):
    """Mass matrix by composite rigid bodies (world frame); leaves ``wk.world_T_body`` set."""
    n = q.shape[0]
    jtype, mass, com, inertia = model.joint_type, model.mass, model.com, model.inertia
    T, S, vec = wk.world_T_body, wk.mat, wk.vec
    body_transforms_into(jtype, model.parent_T_joint, q, T, S[0])
    cm = 0.0
    h, F, Nm, d, t1 = vec[0], vec[1], vec[2], vec[3], vec[4]  # h: Σ m c (world), first moment about the world origin
    h[:] = 0.0
    Io = S[1]  # [:3, :3]: inertia about the world origin (world axes)
    Io[:, :] = 0.0
    RI = S[2]  # [:3, :3] scratch
    for i in range(n - 1, -1, -1):
        Ti = T[i]
        # add body i: world com, inertia about com rotated, shifted to the world origin
        for r in range(3):
            d[r] = Ti[r, 0] * com[i, 0] + Ti[r, 1] * com[i, 1] + Ti[r, 2] * com[i, 2] + Ti[r, 3]
        for r in range(3):
            for s in range(3):
                RI[r, s] = Ti[r, 0] * inertia[i, 0, s] + Ti[r, 1] * inertia[i, 1, s] + Ti[r, 2] * inertia[i, 2, s]
        dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
        for r in range(3):
            for s in range(3):
                v = RI[r, 0] * Ti[s, 0] + RI[r, 1] * Ti[s, 1] + RI[r, 2] * Ti[s, 2]
                v -= mass[i] * d[r] * d[s]
                if r == s:
                    v += mass[i] * dd
                Io[r, s] += v
        cm += mass[i]
        for r in range(3):
            h[r] += mass[i] * d[r]
        # spatial force (about the world origin) of the composite body i under unit motion of joint i
        z0, z1, z2 = Ti[0, 2], Ti[1, 2], Ti[2, 2]
        o0, o1, o2 = Ti[0, 3], Ti[1, 3], Ti[2, 3]
        if jtype[i] == REVOLUTE:
            # unit angular acceleration z about the axis through o: the point at the world
            # origin accelerates by z x (0 - o)
            a0 = -(z1 * o2 - z2 * o1)
            a1 = -(z2 * o0 - z0 * o2)
            a2 = -(z0 * o1 - z1 * o0)
        else:
            a0, a1, a2 = z0, z1, z2
        # For a rigid body with spatial acceleration (alpha, a_O) at the world origin O:
        #   F = m a_O + alpha x h ;  N_O = Io alpha + h x a_O
        al0, al1, al2 = (z0, z1, z2) if jtype[i] == REVOLUTE else (0.0, 0.0, 0.0)
        F[0] = cm * a0 + (al1 * h[2] - al2 * h[1])
        F[1] = cm * a1 + (al2 * h[0] - al0 * h[2])
        F[2] = cm * a2 + (al0 * h[1] - al1 * h[0])
        for r in range(3):
            Nm[r] = Io[r, 0] * al0 + Io[r, 1] * al1 + Io[r, 2] * al2
        Nm[0] += h[1] * a2 - h[2] * a1
        Nm[1] += h[2] * a0 - h[0] * a2
        Nm[2] += h[0] * a1 - h[1] * a0
        for j in range(i + 1):
            Tj = T[j]
            zj0, zj1, zj2 = Tj[0, 2], Tj[1, 2], Tj[2, 2]
            if jtype[j] == REVOLUTE:
                # moment about o_j: N_O - o_j x F
                d[0] = Tj[0, 3]
                d[1] = Tj[1, 3]
                d[2] = Tj[2, 3]
                _cross(d, F, t1)
                v = zj0 * (Nm[0] - t1[0]) + zj1 * (Nm[1] - t1[1]) + zj2 * (Nm[2] - t1[2])
            else:
                v = zj0 * F[0] + zj1 * F[1] + zj2 * F[2]
            M[i, j] = v
            M[j, i] = v
