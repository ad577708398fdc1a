"""Newton–Euler τ and mass matrix, compiled: the recursive algorithm in body frames (Luh, Walker
& Paul) and the mass matrix by composite rigid bodies in the world frame.

Frames as in :mod:`raums_gui.model.robot` (``T[i] = world_T_body[i]``, each joint about or along
its local z); gravity ``g`` is a world-frame vector (m/s²).
"""
from __future__ import annotations

from numba import njit

from ...kinematics.frames import body_transforms_into, joint_frame
from ...model.robot import REVOLUTE
from .vec3 import cross3, mat3, mat3_t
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
    X, F, N = wk.parent_T_body, wk.force, wk.moment
    # angular velocity w, angular acceleration dw, linear acceleration a (gravity as -g) of the
    # body origin, in the current body's frame, as scalars
    w0 = w1 = w2 = dw0 = dw1 = dw2 = 0.0
    a0, a1, a2 = -g[0], -g[1], -g[2]
    for i in range(n):
        A = X[i]  # parent_T_body: rotation parent_R_body, body origin p in the parent frame
        joint_frame(model.parent_T_joint[i], jtype[i], q[i], A)
        px, py, pz = A[0, 3], A[1, 3], A[2, 3]
        # t = a_parent + dw x p + w x (w x p), then rotated into the body frame
        e0, e1, e2 = cross3(dw0, dw1, dw2, px, py, pz)
        c0, c1, c2 = cross3(w0, w1, w2, px, py, pz)
        h0, h1, h2 = cross3(w0, w1, w2, c0, c1, c2)
        a0, a1, a2 = mat3_t(A, a0 + e0 + h0, a1 + e1 + h1, a2 + e2 + h2)
        nw0, nw1, nw2 = mat3_t(A, w0, w1, w2)
        dw0, dw1, dw2 = mat3_t(A, dw0, dw1, dw2)
        if jtype[i] == REVOLUTE:
            # dw += (R^T w_parent) x (qd z) + qdd z ; w += qd z
            dw0 = dw0 + nw1 * qd[i]
            dw1 = dw1 - nw0 * qd[i]
            dw2 = dw2 + qdd[i]
            w0, w1, w2 = nw0, nw1, nw2 + qd[i]
        else:
            # a += 2 w x (qd z) + qdd z
            a0 += 2.0 * nw1 * qd[i]
            a1 += -2.0 * nw0 * qd[i]
            a2 += qdd[i]
            w0, w1, w2 = nw0, nw1, nw2
        # body force m (a + dw x c + w x (w x c)); moment about the com I dw + w x I w, then
        # about the body origin: + c x F
        cx, cy, cz = com[i, 0], com[i, 1], com[i, 2]
        e0, e1, e2 = cross3(dw0, dw1, dw2, cx, cy, cz)
        c0, c1, c2 = cross3(w0, w1, w2, cx, cy, cz)
        h0, h1, h2 = cross3(w0, w1, w2, c0, c1, c2)
        m = mass[i]
        f0, f1, f2 = m * (a0 + e0 + h0), m * (a1 + e1 + h1), m * (a2 + e2 + h2)
        I = inertia[i]
        i0, i1, i2 = mat3(I, w0, w1, w2)
        h0, h1, h2 = cross3(w0, w1, w2, i0, i1, i2)
        i0, i1, i2 = mat3(I, dw0, dw1, dw2)
        e0, e1, e2 = cross3(cx, cy, cz, f0, f1, f2)
        N[i, 0] = (i0 + h0) + (e0 - next_[i, 0])
        N[i, 1] = (i1 + h1) + (e1 - next_[i, 1])
        N[i, 2] = (i2 + h2) + (e2 - next_[i, 2])
        F[i, 0] = f0 - fext[i, 0]
        F[i, 1] = f1 - fext[i, 1]
        F[i, 2] = f2 - fext[i, 2]
    f0 = f1 = f2 = m0 = m1 = m2 = 0.0
    for i in range(n - 1, -1, -1):
        # f_i = F_i + R_{i+1} f_{i+1};  n_i = N_i + R_{i+1} n_{i+1} + p_{i+1} x (R_{i+1} f_{i+1})
        if i < n - 1:
            Xk = X[i + 1]
            r0, r1, r2 = mat3(Xk, f0, f1, f2)
            s0, s1, s2 = mat3(Xk, m0, m1, m2)
            e0, e1, e2 = cross3(Xk[0, 3], Xk[1, 3], Xk[2, 3], r0, r1, r2)
            f0, f1, f2 = F[i, 0] + r0, F[i, 1] + r1, F[i, 2] + r2
            m0, m1, m2 = N[i, 0] + s0 + e0, N[i, 1] + s1 + e1, N[i, 2] + s2 + e2
        else:
            f0, f1, f2 = F[i, 0], F[i, 1], F[i, 2]
            m0, m1, m2 = N[i, 0], N[i, 1], N[i, 2]
        # keep the joint reaction (body i's frame, about its origin)
        F[i, 0], F[i, 1], F[i, 2] = f0, f1, f2
        N[i, 0], N[i, 1], N[i, 2] = m0, m1, m2
        tau[i] = m2 if jtype[i] == REVOLUTE else f2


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
