"""Compiled inner loops (numba, ``nogil``, cached) of both dynamics methods.

Frames as in :mod:`raums_gui.model.robot`: ``T[i] = world_T_body[i]``; every joint moves about or
along the local z axis of its joint frame. Gravity ``g`` is a world-frame vector (m/s²).

Lagrange–Euler (Uicker/Kahn form of Fu, Gonzalez & Lee, the seed paper's eqs. (2)–(6)).
With the world-frame joint generator ``W_k = T_k Q_k T_k⁻¹`` the paper's derivatives become

    U_jk  = ∂T_j/∂q_k        = W_k T_j                  (k <= j)
    U_jkm = ∂²T_j/∂q_k∂q_m   = W_min(k,m) W_max(k,m) T_j (k, m <= j)

so that, with the world pseudo-inertias ``J̃_j = T_j J_j T_jᵀ`` and ``C_i = Σ_{j>=i} J̃_j``,

    D_ik = Σ_{j>=max(i,k)} Tr(U_jk J_j U_jiᵀ)  = Tr(W_k C_max(i,k) W_iᵀ)
    h_i  = Σ_k Σ_m h_ikm q̇_k q̇_m                = Tr(Σ_{j>=i} A_j J̃_j W_iᵀ),
           A_j = V_j² + Σ_{b<=j} q̇_b [V_{b-1}, W_b],  V_j = Σ_{k<=j} q̇_k W_k
    c_i  = Σ_{j>=i} −m_j g U_ji r̄_j              = Tr(Σ_{j>=i} G J̃_j W_iᵀ),  G = [[0, −g], [0, 0]]

(the same sums as the paper's, regrouped; the term-by-term O(n⁴) form is in
:mod:`raums_gui.dynamics.lagrange_euler` and the tests check both agree).

Newton–Euler: the recursive algorithm in body frames (Luh, Walker & Paul), and the mass matrix
by composite rigid bodies in the world frame.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ..kinematics.frames import affine_mul as _affine_mul
from ..kinematics.frames import body_transforms_into as _body_transforms
from ..kinematics.frames import joint_frame as _joint_frame

REVOLUTE = 0
PRISMATIC = 1

METHOD_LE = 0
METHOD_NE = 1

_jit = dict(cache=True, nogil=True)


@njit(**_jit)
def make_work(n):
    """Scratch arrays of one computation (reused across samples; never shared across threads):
    T world_T_body (n,4,4), W joint generators (n,4,4), F per-joint 4x4 (n,4,4),
    S 4x4 scratch (8,4,4), X parent_T_body (n,4,4), F and N body forces and moments (n,3) each,
    v vectors (12,3)."""
    return (np.empty((n, 4, 4)), np.empty((n, 4, 4)), np.empty((n, 4, 4)), np.empty((8, 4, 4)),
            np.empty((n, 4, 4)), np.empty((n, 3)), np.empty((12, 3)), np.empty((n, 3)))


@njit(**_jit)
def make_load_work(n):
    """Scratch of a batch that applies loads at each sample (:func:`loads_at`): a
    :func:`make_work` workspace, the bodies' external forces and moments (n,3) each, zero, and an
    (n,) vector."""
    return make_work(n), np.zeros((n, 3)), np.zeros((n, 3)), np.empty(n)


# --------------------------------------------------------------------------- small linear algebra


@njit(**_jit)
def _generator(jtype, Ti, W):
    """World-frame joint generator W = T Q T⁻¹ (4x4, last row zero)."""
    zx, zy, zz = Ti[0, 2], Ti[1, 2], Ti[2, 2]
    W[:, :] = 0.0
    if jtype == REVOLUTE:
        px, py, pz = Ti[0, 3], Ti[1, 3], Ti[2, 3]
        W[0, 1] = -zz
        W[0, 2] = zy
        W[1, 0] = zz
        W[1, 2] = -zx
        W[2, 0] = -zy
        W[2, 1] = zx
        # -skew(z) p = p x z
        W[0, 3] = py * zz - pz * zy
        W[1, 3] = pz * zx - px * zz
        W[2, 3] = px * zy - py * zx
    else:
        W[0, 3] = zx
        W[1, 3] = zy
        W[2, 3] = zz


@njit(**_jit)
def _gen_mul(A, B, C):
    """C = A @ B for a 4x4 A whose last row is zero (a generator or velocity); C's is too."""
    for r in range(3):
        for s in range(4):
            C[r, s] = A[r, 0] * B[0, s] + A[r, 1] * B[1, s] + A[r, 2] * B[2, s] + A[r, 3] * B[3, s]
    for s in range(4):
        C[3, s] = 0.0


@njit(**_jit)
def _world_pseudo_inertia(Ti, J, out, tmp):
    """out = T J Tᵀ (4x4 symmetric); ``tmp`` a 4x4 scratch."""
    for r in range(4):
        for s in range(4):
            tmp[r, s] = Ti[r, 0] * J[0, s] + Ti[r, 1] * J[1, s] + Ti[r, 2] * J[2, s] + Ti[r, 3] * J[3, s]
    for r in range(4):
        for s in range(r, 4):
            v = tmp[r, 0] * Ti[s, 0] + tmp[r, 1] * Ti[s, 1] + tmp[r, 2] * Ti[s, 2] + tmp[r, 3] * Ti[s, 3]
            out[r, s] = v
            out[s, r] = v


@njit(**_jit)
def _trace_ABt_gen(A, W):
    """Tr(A Wᵀ) = Σ A∘W for a generator W (last row zero)."""
    acc = 0.0
    for r in range(3):
        for s in range(4):
            acc += A[r, s] * W[r, s]
    return acc


# --------------------------------------------------------------------------- Lagrange–Euler


@njit(**_jit)
def le_tau(jtype, parent_T_joint, J, q, qd, qdd, g, tau, wk):
    """Rigid-body τ = D q̈ + h + c by the Lagrange–Euler sums (see module docstring).

    Leaves world_T_body in ``wk[0]`` and the joint generators in ``wk[1]``."""
    n = q.shape[0]
    T, W, F, S = wk[0], wk[1], wk[2], wk[3]
    V, Acc, VW, WV, A, Jt, E = S[0], S[1], S[2], S[3], S[4], S[5], S[6]
    _body_transforms(jtype, parent_T_joint, q, T, A)
    V[:, :] = 0.0
    Acc[:, :] = 0.0  # Σ q̈_k W_k + Σ q̇_b [V_{b-1}, W_b] + G (without V²)
    Acc[0, 3] = -g[0]
    Acc[1, 3] = -g[1]
    Acc[2, 3] = -g[2]
    for j in range(n):
        _generator(jtype[j], T[j], W[j])
        if qd[j] != 0.0:
            _gen_mul(V, W[j], VW)
            _gen_mul(W[j], V, WV)
            for r in range(3):
                for s in range(4):
                    Acc[r, s] += qd[j] * (VW[r, s] - WV[r, s])
        for r in range(3):
            for s in range(4):
                Acc[r, s] += qdd[j] * W[j, r, s]
                V[r, s] += qd[j] * W[j, r, s]
        _gen_mul(V, V, A)
        for r in range(3):
            for s in range(4):
                A[r, s] += Acc[r, s]
        _world_pseudo_inertia(T[j], J[j], Jt, VW)
        _gen_mul(A, Jt, F[j])
    E[:, :] = 0.0
    for i in range(n - 1, -1, -1):
        for r in range(3):
            for s in range(4):
                E[r, s] += F[i, r, s]
        tau[i] = _trace_ABt_gen(E, W[i])


@njit(**_jit)
def le_mass(jtype, parent_T_joint, J, q, D, wk):
    """Mass matrix D_ik = Tr(W_k C_max(i,k) W_iᵀ), C_i = Σ_{j>=i} T_j J_j T_jᵀ."""
    n = q.shape[0]
    T, W, C, S = wk[0], wk[1], wk[2], wk[3]
    Jt, acc, P, tmp = S[0], S[1], S[2], S[3]
    _body_transforms(jtype, parent_T_joint, q, T, tmp)
    for j in range(n):
        _generator(jtype[j], T[j], W[j])
    acc[:, :] = 0.0
    for j in range(n - 1, -1, -1):
        _world_pseudo_inertia(T[j], J[j], Jt, tmp)
        for r in range(4):
            for s in range(4):
                acc[r, s] += Jt[r, s]
        C[j, :, :] = acc
    for k in range(n):
        _gen_mul(W[k], C[k], P)
        for i in range(k + 1):
            v = _trace_ABt_gen(P, W[i])
            D[i, k] = v
            D[k, i] = v


# --------------------------------------------------------------------------- Newton–Euler


@njit(**_jit)
def _cross(a, b, out):
    out[0] = a[1] * b[2] - a[2] * b[1]
    out[1] = a[2] * b[0] - a[0] * b[2]
    out[2] = a[0] * b[1] - a[1] * b[0]


@njit(**_jit)
def ne_tau(jtype, parent_T_joint, mass, com, inertia, q, qd, qdd, g, fext, next_, tau, wk):
    """Rigid-body τ by the recursive Newton–Euler algorithm in body frames.

    ``fext``/``next_`` (n,3): external force and moment acting on each body, about the body
    origin, in body coordinates (subtracted from what the joints must supply). Leaves
    world_T_body in ``wk[0]`` and the joint reactions — force and moment that link i-1 exerts
    on link i about joint i's origin, body-i coordinates — in ``wk[5]`` and ``wk[7]`` (n,3)."""
    n = q.shape[0]
    T, X, F, v, N = wk[0], wk[4], wk[5], wk[6], wk[7]
    w, dw, a, t1, t2, t3, wn, dwn, an, f, m, p = v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11]
    w[:] = 0.0
    dw[:] = 0.0
    a[0] = -g[0]
    a[1] = -g[1]
    a[2] = -g[2]
    for i in range(n):
        A = X[i]  # parent_T_body: rotation parent_R_body, body origin p in the parent frame
        _joint_frame(parent_T_joint[i], jtype[i], q[i], A)
        if i == 0:
            T[0, :, :] = A
        else:
            _affine_mul(T[i - 1], A, T[i])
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


@njit(**_jit)
def ne_mass(jtype, parent_T_joint, mass, com, inertia, q, M, wk):
    """Mass matrix by composite rigid bodies (world frame). Leaves world_T_body in ``wk[0]``."""
    n = q.shape[0]
    T, S, vec = wk[0], wk[3], wk[6]
    _body_transforms(jtype, parent_T_joint, q, T, S[0])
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


# --------------------------------------------------------------------------- loads and drives


@njit(**_jit)
def load_wrenches(T, load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1, t, fext, next_):
    """External force/moment on each body (body origin, body coordinates) at time ``t``.

    A load k acts on body ``load_link[k]``; ``load_kind`` 0 force at ``load_point`` (body frame),
    1 moment; ``load_frame`` 0 world, 1 body coordinates of ``load_vec``; active t0 <= t <= t1."""
    fext[:, :] = 0.0
    next_[:, :] = 0.0
    v = np.empty(3)
    for k in range(load_link.shape[0]):
        if t < load_t0[k] or t > load_t1[k]:
            continue
        b = load_link[k]
        if load_frame[k] == 0:
            for s in range(3):
                v[s] = T[b, 0, s] * load_vec[k, 0] + T[b, 1, s] * load_vec[k, 1] + T[b, 2, s] * load_vec[k, 2]
        else:
            for s in range(3):
                v[s] = load_vec[k, s]
        if load_kind[k] == 0:
            pnt = load_point[k]
            for s in range(3):
                fext[b, s] += v[s]
            next_[b, 0] += pnt[1] * v[2] - pnt[2] * v[1]
            next_[b, 1] += pnt[2] * v[0] - pnt[0] * v[2]
            next_[b, 2] += pnt[0] * v[1] - pnt[1] * v[0]
        else:
            for s in range(3):
                next_[b, s] += v[s]


@njit(**_jit)
def loads_at(jtype, P, q, t, load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1, wk, fext, next_):
    """The loads' body wrenches (``fext``, ``next_``) at configuration q and time t; leaves
    world_T_body in ``wk[0]`` when there are loads (nothing to do otherwise)."""
    if load_link.shape[0] > 0:
        _body_transforms(jtype, P, q, wk[0], wk[3][7])
        load_wrenches(wk[0], load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1, t, fext, next_)


@njit(**_jit)
def wrench_generalized_forces(jtype, T, fext, next_, Q):
    """Q = Jᵀ F: generalized forces (n,) of body wrenches (body origin, body coordinates)."""
    n = T.shape[0]
    fw = np.empty(3)
    mw = np.empty(3)
    t1 = np.empty(3)
    Q[:] = 0.0
    for b in range(n):
        nz = 0.0
        for s in range(3):
            nz += abs(fext[b, s]) + abs(next_[b, s])
        if nz == 0.0:
            continue
        for r in range(3):
            fw[r] = T[b, r, 0] * fext[b, 0] + T[b, r, 1] * fext[b, 1] + T[b, r, 2] * fext[b, 2]
            mw[r] = T[b, r, 0] * next_[b, 0] + T[b, r, 1] * next_[b, 1] + T[b, r, 2] * next_[b, 2]
        ob = T[b, :3, 3]
        for i in range(b + 1):
            z = T[i, :3, 2]
            if jtype[i] == REVOLUTE:
                # moment about o_i: m + (o_b - o_i) x f
                for r in range(3):
                    t1[r] = ob[r] - T[i, r, 3]
                Q[i] += z[0] * (mw[0] + t1[1] * fw[2] - t1[2] * fw[1])
                Q[i] += z[1] * (mw[1] + t1[2] * fw[0] - t1[0] * fw[2])
                Q[i] += z[2] * (mw[2] + t1[0] * fw[1] - t1[1] * fw[0])
            else:
                Q[i] += z[0] * fw[0] + z[1] * fw[1] + z[2] * fw[2]


@njit(**_jit)
def drive_tau(qd, qdd, reflected, viscous, coulomb_pos, coulomb_neg, out):
    """out += G²Jm q̈ + b q̇ + f_c(q̇) (joint side), the Coulomb friction f_c = +coulomb_pos for
    q̇ > 0, −coulomb_neg for q̇ < 0 and 0 at q̇ = 0 (both magnitudes >= 0; equal: symmetric)."""
    for i in range(qd.shape[0]):
        fc = 0.0
        if qd[i] > 0.0:
            fc = coulomb_pos[i]
        elif qd[i] < 0.0:
            fc = -coulomb_neg[i]
        out[i] += reflected[i] * qdd[i] + viscous[i] * qd[i] + fc


# --------------------------------------------------------------------------- batched entry points


@njit(**_jit)
def _rigid_tau(method, jtype, P, J, mass, com, inertia, q, qd, qdd, g, fext, next_, tau, wk, Q):
    """Rigid-body τ minus the external loads' generalized forces, by either method."""
    if method == METHOD_LE:
        le_tau(jtype, P, J, q, qd, qdd, g, tau, wk)
        wrench_generalized_forces(jtype, wk[0], fext, next_, Q)
        for i in range(q.shape[0]):
            tau[i] -= Q[i]
    else:
        ne_tau(jtype, P, mass, com, inertia, q, qd, qdd, g, fext, next_, tau, wk)


@njit(**_jit)
def _mass(method, jtype, P, J, mass, com, inertia, q, M, wk):
    if method == METHOD_LE:
        le_mass(jtype, P, J, q, M, wk)
    else:
        ne_mass(jtype, P, mass, com, inertia, q, M, wk)


@njit(**_jit)
def batch_tau(method, jtype, P, J, mass, com, inertia, q, qd, qdd, g, out):
    """Rigid-body inverse dynamics for a batch (S, n) of samples, no loads."""
    S, n = q.shape
    wk = make_work(n)
    fz = np.zeros((n, 3))
    Q = np.empty(n)
    for k in range(S):
        _rigid_tau(method, jtype, P, J, mass, com, inertia, q[k], qd[k], qdd[k], g, fz, fz, out[k], wk, Q)


@njit(**_jit)
def batch_mass(method, jtype, P, J, mass, com, inertia, q, out):
    S, n = q.shape
    wk = make_work(n)
    for k in range(S):
        _mass(method, jtype, P, J, mass, com, inertia, q[k], out[k], wk)


@njit(**_jit)
def cholesky_solve(M, b, x):
    """Solve M x = b for symmetric positive definite M (n small). Returns False if not SPD."""
    n = b.shape[0]
    L = np.zeros((n, n))
    scale = 0.0
    for i in range(n):
        scale = max(scale, abs(M[i, i]))
    for j in range(n):
        s = M[j, j]
        for k in range(j):
            s -= L[j, k] * L[j, k]
        if not s > 1e-14 * max(scale, 1e-300):
            return False
        L[j, j] = np.sqrt(s)
        for i in range(j + 1, n):
            s = M[i, j]
            for k in range(j):
                s -= L[i, k] * L[j, k]
            L[i, j] = s / L[j, j]
    y = np.empty(n)
    for i in range(n):
        s = b[i]
        for k in range(i):
            s -= L[i, k] * y[k]
        y[i] = s / L[i, i]
    for i in range(n - 1, -1, -1):
        s = y[i]
        for k in range(i + 1, n):
            s -= L[k, i] * x[k]
        x[i] = s / L[i, i]
    return True


@njit(**_jit)
def batch_forward(method, jtype, P, J, mass, com, inertia, q, qd, tau, g, out):
    """Rigid-body forward dynamics q̈ = D⁻¹ (τ − h − c) for a batch. Returns the index of the
    first sample with a singular mass matrix, or -1."""
    S, n = q.shape
    wk = make_work(n)
    M = np.empty((n, n))
    b = np.empty(n)
    zero = np.zeros(n)
    fz = np.zeros((n, 3))
    Q = np.empty(n)
    for k in range(S):
        _rigid_tau(method, jtype, P, J, mass, com, inertia, q[k], qd[k], zero, g, fz, fz, b, wk, Q)
        for i in range(n):
            b[i] = tau[k, i] - b[i]
        _mass(method, jtype, P, J, mass, com, inertia, q[k], M, wk)
        if not cholesky_solve(M, b, out[k]):
            return k
    return -1


@njit(**_jit)
def batch_drive_torque(method, jtype, P, J, mass, com, inertia, t, q, qd, qdd, g,
                       load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1,
                       reflected, viscous, coulomb_pos, coulomb_neg, out):
    """Drive torques along a motion: rigid body + rotor inertia + friction − external loads
    (the drive arrays as :func:`drive_tau` takes them; ``RobotModel`` gives them by
    ``rigid.drive_args``)."""
    S, n = q.shape
    wk, fext, next_, Q = make_load_work(n)
    for k in range(S):
        loads_at(jtype, P, q[k], t[k], load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1,
                 wk, fext, next_)
        _rigid_tau(method, jtype, P, J, mass, com, inertia, q[k], qd[k], qdd[k], g, fext, next_, out[k], wk, Q)
        drive_tau(qd[k], qdd[k], reflected, viscous, coulomb_pos, coulomb_neg, out[k])


@njit(**_jit)
def batch_tau_full(method, jtype, P, J, mass, com, inertia, t, q, qd, qdd, g,
                   load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1,
                   reflected, viscous, coulomb, out):
    """:func:`batch_drive_torque` with symmetric Coulomb friction ``coulomb`` (n,)."""
    batch_drive_torque(method, jtype, P, J, mass, com, inertia, t, q, qd, qdd, g,
                       load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1,
                       reflected, viscous, coulomb, coulomb, out)


# --------------------------------------------------------------------------- forward simulation

SIM_OK = 0
SIM_SINGULAR = 1
SIM_NONFINITE = 2
BLOW_UP = 1e9  # |q| or |q̇| beyond this: the integration has diverged

SRC_TABLE = 0  # linear interpolation in (src_t, src_tau), held outside
SRC_PD = 1  # kp (target - q) - kd qd [+ c(q)], saturated at the drives' torque limits


@njit(**_jit)
def _source_tau(src_kind, src_t, src_tau, kp, kd, target, gravcomp, tau_limit,
                method, jtype, P, J, mass, com, inertia, g, t, q, qd, out, wk, Q, fz, zero):
    """The drive torque commanded at time t in state (q, qd)."""
    n = q.shape[0]
    if src_kind == SRC_TABLE:
        m = src_t.shape[0]
        if m == 1 or t <= src_t[0]:
            out[:] = src_tau[0]
        elif t >= src_t[m - 1]:
            out[:] = src_tau[m - 1]
        else:
            k = np.searchsorted(src_t, t, side="right") - 1
            u = (t - src_t[k]) / (src_t[k + 1] - src_t[k])
            for i in range(n):
                out[i] = (1.0 - u) * src_tau[k, i] + u * src_tau[k + 1, i]
    else:
        if gravcomp:
            _rigid_tau(method, jtype, P, J, mass, com, inertia, q, zero, zero, g, fz, fz, out, wk, Q)
        else:
            out[:] = 0.0
        for i in range(n):
            out[i] += kp[i] * (target[i] - q[i]) - kd[i] * qd[i]
            if tau_limit[i] == tau_limit[i]:
                out[i] = min(max(out[i], -tau_limit[i]), tau_limit[i])


@njit(**_jit)
def _accel(method, jtype, P, J, mass, com, inertia, g, t, q, qd, tau,
           load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1,
           reflected, viscous, coulomb_pos, coulomb_neg, locked, qdd, wk, M, b, fext, next_, Q, zero):
    """q̈ from (D + G²Jm) q̈ = τ − h − c − friction + Jᵀ F_loads, locked joints held (q̈ = 0)."""
    n = q.shape[0]
    loads_at(jtype, P, q, t, load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1, wk, fext, next_)
    _rigid_tau(method, jtype, P, J, mass, com, inertia, q, qd, zero, g, fext, next_, b, wk, Q)
    drive_tau(qd, zero, reflected, viscous, coulomb_pos, coulomb_neg, b)
    for i in range(n):
        b[i] = tau[i] - b[i]
    _mass(method, jtype, P, J, mass, com, inertia, q, M, wk)
    for i in range(n):
        M[i, i] += reflected[i]
    for i in range(n):
        if locked[i]:
            for k in range(n):
                M[i, k] = 0.0
                M[k, i] = 0.0
            M[i, i] = 1.0
            b[i] = 0.0
    return cholesky_solve(M, b, qdd)


@njit(**_jit)
def _energy(method, jtype, P, J, mass, com, inertia, reflected, g, q, qd, M, wk):
    """Kinetic (incl. rotor) and potential energy (J) at (q, qd)."""
    n = q.shape[0]
    _mass(method, jtype, P, J, mass, com, inertia, q, M, wk)
    ke = 0.0
    for i in range(n):
        ke += 0.5 * reflected[i] * qd[i] * qd[i]
        for k in range(n):
            ke += 0.5 * qd[i] * M[i, k] * qd[k]
    pe = 0.0
    T = wk[0]
    for i in range(n):
        for r in range(3):
            pc = T[i, r, 0] * com[i, 0] + T[i, r, 1] * com[i, 1] + T[i, r, 2] * com[i, 2] + T[i, r, 3]
            pe -= mass[i] * g[r] * pc
    return ke, pe


@njit(**_jit)
def _lock_mask(method, jtype, P, J, mass, com, inertia, g, t, q, qd, tau, lower, upper,
               load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1,
               reflected, viscous, coulomb_pos, coulomb_neg, locked, qdd, wk, M, b, fext, next_, Q, zero):
    """Which joints rest against a limit and are pushed into it (so are held there)."""
    n = q.shape[0]
    for i in range(n):
        locked[i] = False
    for _ in range(n + 1):
        ok = _accel(method, jtype, P, J, mass, com, inertia, g, t, q, qd, tau,
                    load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1,
                    reflected, viscous, coulomb_pos, coulomb_neg, locked, qdd, wk, M, b, fext, next_, Q, zero)
        if not ok:
            return False
        changed = False
        for i in range(n):
            if locked[i]:
                continue
            if (q[i] >= upper[i] and qd[i] >= 0.0 and qdd[i] > 0.0) or (q[i] <= lower[i] and qd[i] <= 0.0 and qdd[i] < 0.0):
                locked[i] = True
                changed = True
        if not changed:
            return True
    return True


@njit(**_jit)
def simulate(method, integrator, jtype, P, J, mass, com, inertia, g,
             load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1,
             reflected, viscous, coulomb_pos, coulomb_neg, lower, upper,
             src_kind, src_t, src_tau, kp, kd, target, gravcomp, tau_limit,
             k0, dt, q0, qd0,
             out_t, out_q, out_qd, out_qdd, out_tau, out_ke, out_pe, out_limit):
    """Integrate forward dynamics for ``out_t.shape[0]`` samples from (q0, qd0) at step k0.

    Row k holds the state at t = (k0 + k)·dt (times as ``sample_times`` makes them), the drive torque applied then and the acceleration
    it gives. integrator 0 = explicit Euler exactly as the seed paper's eqs. (8)–(9)
    (q̇ ← q̇ + q̈Δt, q ← q + q̇_old Δt), 1 = semi-implicit Euler (q ← q + q̇_new Δt), 2 = RK4.
    After each step a joint beyond a limit is set on it with its outward velocity removed.
    ``q0``/``qd0`` are overwritten with the state after the last row (the next chunk's start).
    Returns (status, rows written)."""
    S = out_t.shape[0]
    n = q0.shape[0]
    wk = make_work(n)
    M = np.empty((n, n))
    b = np.empty(n)
    fext = np.zeros((n, 3))
    next_ = np.zeros((n, 3))
    fz = np.zeros((n, 3))
    Q = np.empty(n)
    zero = np.zeros(n)
    locked = np.zeros(n, dtype=np.bool_)
    q = q0.copy()
    qd = qd0.copy()
    tau = np.empty(n)
    qdd = np.empty(n)
    kq = np.empty((4, n))
    kv = np.empty((4, n))
    qs = np.empty(n)
    qds = np.empty(n)
    taus = np.empty(n)
    acc = np.empty(n)
    for k in range(S):
        t = (k0 + k) * dt
        _source_tau(src_kind, src_t, src_tau, kp, kd, target, gravcomp, tau_limit,
                    method, jtype, P, J, mass, com, inertia, g, t, q, qd, tau, wk, Q, fz, zero)
        ok = _lock_mask(method, jtype, P, J, mass, com, inertia, g, t, q, qd, tau, lower, upper,
                        load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1,
                        reflected, viscous, coulomb_pos, coulomb_neg, locked, qdd, wk, M, b, fext, next_, Q, zero)
        if not ok:
            return SIM_SINGULAR, k
        ke, pe = _energy(method, jtype, P, J, mass, com, inertia, reflected, g, q, qd, M, wk)
        out_t[k] = t
        for i in range(n):
            out_q[k, i] = q[i]
            out_qd[k, i] = qd[i]
            out_qdd[k, i] = qdd[i]
            out_tau[k, i] = tau[i]
            out_limit[k, i] = locked[i] or q[i] >= upper[i] or q[i] <= lower[i]
        out_ke[k] = ke
        out_pe[k] = pe
        if integrator == 0:
            for i in range(n):
                q[i] += qd[i] * dt
                qd[i] += qdd[i] * dt
        elif integrator == 1:
            for i in range(n):
                qd[i] += qdd[i] * dt
                q[i] += qd[i] * dt
        else:
            for i in range(n):
                kq[0, i] = qd[i]
                kv[0, i] = qdd[i]
            for st in range(1, 4):
                h = 0.5 * dt if st < 3 else dt
                for i in range(n):
                    qs[i] = q[i] + h * kq[st - 1, i]
                    qds[i] = qd[i] + h * kv[st - 1, i]
                ts = (k0 + k + 0.5) * dt if st < 3 else (k0 + k + 1) * dt
                _source_tau(src_kind, src_t, src_tau, kp, kd, target, gravcomp, tau_limit,
                            method, jtype, P, J, mass, com, inertia, g, ts, qs, qds, taus, wk, Q, fz, zero)
                ok = _accel(method, jtype, P, J, mass, com, inertia, g, ts, qs, qds, taus,
                            load_link, load_kind, load_frame, load_vec, load_point, load_t0, load_t1,
                            reflected, viscous, coulomb_pos, coulomb_neg, locked, acc, wk, M, b, fext, next_, Q, zero)
                if not ok:
                    return SIM_SINGULAR, k + 1
                for i in range(n):
                    kq[st, i] = qds[i]
                    kv[st, i] = acc[i]
            for i in range(n):
                q[i] += dt / 6.0 * (kq[0, i] + 2.0 * kq[1, i] + 2.0 * kq[2, i] + kq[3, i])
                qd[i] += dt / 6.0 * (kv[0, i] + 2.0 * kv[1, i] + 2.0 * kv[2, i] + kv[3, i])
        for i in range(n):
            if q[i] > upper[i]:
                q[i] = upper[i]
                if qd[i] > 0.0:
                    qd[i] = 0.0
            elif q[i] < lower[i]:
                q[i] = lower[i]
                if qd[i] < 0.0:
                    qd[i] = 0.0
            if not (abs(q[i]) < BLOW_UP and abs(qd[i]) < BLOW_UP):  # also catches NaN
                return SIM_NONFINITE, k + 1
    for i in range(n):
        q0[i] = q[i]
        qd0[i] = qd[i]
    return SIM_OK, S


@njit(**_jit)
def batch_energy(method, jtype, P, J, mass, com, inertia, reflected, g, q, qd, ke, pe):
    """Kinetic (incl. reflected rotor inertia) and potential energy (J) for a batch."""
    S, n = q.shape
    wk = make_work(n)
    M = np.empty((n, n))
    for k in range(S):
        ke[k], pe[k] = _energy(method, jtype, P, J, mass, com, inertia, reflected, g, q[k], qd[k], M, wk)
