"""Lagrange–Euler τ and mass matrix (Uicker/Kahn form of Fu, Gonzalez & Lee, the seed paper's
eqs. (2)–(6)), compiled.

With the world-frame joint generator ``W_k = T_k Q_k T_k⁻¹`` (``T = world_T_body``) the paper's
derivatives become

    U_jk  = ∂T_j/∂q_k        = W_k T_j                  (k <= j)
    U_jkm = ∂²T_j/∂q_k∂q_m   = W_min(k,m) W_max(k,m) T_j (k, m <= j)

so that, with the world pseudo-inertias ``J̃_j = T_j J_j T_jᵀ`` and ``C_i = Σ_{j>=i} J̃_j``,

    D_ik = Σ_{j>=max(i,k)} Tr(U_jk J_j U_jiᵀ)  = Tr(W_k C_max(i,k) W_iᵀ)
    h_i  = Σ_k Σ_m h_ikm q̇_k q̇_m                = Tr(Σ_{j>=i} A_j J̃_j W_iᵀ),
           A_j = V_j² + Σ_{b<=j} q̇_b [V_{b-1}, W_b],  V_j = Σ_{k<=j} q̇_k W_k
    c_i  = Σ_{j>=i} −m_j g U_ji r̄_j              = Tr(Σ_{j>=i} G J̃_j W_iᵀ),  G = [[0, −g], [0, 0]]

(the same sums as the paper's, regrouped; the term-by-term O(n⁴) form is in
:mod:`raums_gui.dynamics.lagrange_euler` and the tests check both agree). Gravity ``g`` is a
world-frame vector (m/s²).
"""
from __future__ import annotations

from numba import njit

from ...kinematics.frames import body_transforms_into
from ...model.robot import REVOLUTE
from .vec3 import axpy3, cross3
from .work import JIT


@njit(**JIT)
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


@njit(**JIT)
def _gen_mul(A, B, C):
    """C = A @ B for a 4x4 A whose last row is zero (a generator or velocity); C's is too."""
    for r in range(3):
        for s in range(4):
            C[r, s] = A[r, 0] * B[0, s] + A[r, 1] * B[1, s] + A[r, 2] * B[2, s] + A[r, 3] * B[3, s]
    for s in range(4):
        C[3, s] = 0.0


@njit(**JIT)
def _world_pseudo_inertia(Ti, J, out, tmp):
    """out = T J Tᵀ (4x4 symmetric) for a rigid transform T (last row [0, 0, 0, 1]) and a
    symmetric J; ``tmp`` a 4x4 scratch (its first three rows are T J)."""
    for r in range(3):
        for s in range(4):
            tmp[r, s] = Ti[r, 0] * J[0, s] + Ti[r, 1] * J[1, s] + Ti[r, 2] * J[2, s] + Ti[r, 3] * J[3, s]
    for r in range(3):
        for s in range(r, 3):
            v = tmp[r, 0] * Ti[s, 0] + tmp[r, 1] * Ti[s, 1] + tmp[r, 2] * Ti[s, 2] + tmp[r, 3] * Ti[s, 3]
            out[r, s] = v
            out[s, r] = v
        out[r, 3] = tmp[r, 3]
        out[3, r] = tmp[r, 3]
    out[3, 3] = J[3, 3]


@njit(**JIT)
def _trace_ABt_gen(A, W):
    """Tr(A Wᵀ) = Σ A∘W for a generator W (last row zero)."""
    acc = 0.0
    for r in range(3):
        for s in range(4):
            acc += A[r, s] * W[r, s]
    return acc


@njit(**JIT)
def le_tau(model, q, qd, qdd, g, tau, wk):
    """Rigid-body τ = D q̈ + h + c by the Lagrange–Euler sums (see the module docstring) of a
    :class:`ModelArrays` ``model``; leaves ``wk.world_T_body`` and ``wk.generator`` set.

    V_j and Σ q̈_k W_k + Σ q̇_b [V_{b-1}, W_b] + G are kept as twists (ω, v), the matrices
    [[skew(ω), v], [0, 0]]: the bracket of two is (ω₁ × ω₂, ω₁ × v₂ − ω₂ × v₁) and
    V² = [[ω ωᵀ − |ω|² 1, ω × v], [0, 0]]."""
    n = q.shape[0]
    jtype, T, W, F, S = model.joint_type, wk.world_T_body, wk.generator, wk.per_joint, wk.mat
    tmp, A, Jt, E = S[2], S[4], S[5], S[6]
    body_transforms_into(jtype, model.parent_T_joint, q, T, A)
    w0 = w1 = w2 = v0 = v1 = v2 = 0.0  # V
    al0 = al1 = al2 = 0.0  # the sum without V² (G: the translation -g)
    be0, be1, be2 = -g[0], -g[1], -g[2]
    for j in range(n):
        Wj = W[j]
        _generator(jtype[j], T[j], Wj)
        z0, z1, z2 = Wj[2, 1], Wj[0, 2], Wj[1, 0]
        u0, u1, u2 = Wj[0, 3], Wj[1, 3], Wj[2, 3]
        d = qd[j]
        if d != 0.0:
            c0, c1, c2 = cross3(w0, w1, w2, z0, z1, z2)
            al0, al1, al2 = axpy3(d, c0, c1, c2, al0, al1, al2)
            c0, c1, c2 = cross3(w0, w1, w2, u0, u1, u2)
            e0, e1, e2 = cross3(z0, z1, z2, v0, v1, v2)
            be0, be1, be2 = axpy3(d, c0 - e0, c1 - e1, c2 - e2, be0, be1, be2)
        al0, al1, al2 = axpy3(qdd[j], z0, z1, z2, al0, al1, al2)
        be0, be1, be2 = axpy3(qdd[j], u0, u1, u2, be0, be1, be2)
        w0, w1, w2 = axpy3(d, z0, z1, z2, w0, w1, w2)
        v0, v1, v2 = axpy3(d, u0, u1, u2, v0, v1, v2)
        ww = w0 * w0 + w1 * w1 + w2 * w2
        A[0, 0] = w0 * w0 - ww
        A[0, 1] = w0 * w1 - al2
        A[0, 2] = w0 * w2 + al1
        A[1, 0] = w1 * w0 + al2
        A[1, 1] = w1 * w1 - ww
        A[1, 2] = w1 * w2 - al0
        A[2, 0] = w2 * w0 - al1
        A[2, 1] = w2 * w1 + al0
        A[2, 2] = w2 * w2 - ww
        c0, c1, c2 = cross3(w0, w1, w2, v0, v1, v2)
        A[0, 3] = c0 + be0
        A[1, 3] = c1 + be1
        A[2, 3] = c2 + be2
        _world_pseudo_inertia(T[j], model.pseudo_inertia[j], Jt, tmp)
        _gen_mul(A, Jt, F[j])
    E[:, :] = 0.0
    for i in range(n - 1, -1, -1):
        for r in range(3):
            for s in range(4):
                E[r, s] += F[i, r, s]
        tau[i] = _trace_ABt_gen(E, W[i])


@njit(**JIT)
def le_mass(model, q, D, wk):
    """Mass matrix D_ik = Tr(W_k C_max(i,k) W_iᵀ), C_i = Σ_{j>=i} T_j J_j T_jᵀ; leaves
    ``wk.world_T_body`` set."""
    n = q.shape[0]
    T, W, C, S = wk.world_T_body, wk.generator, wk.per_joint, wk.mat
    Jt, acc, P, tmp = S[0], S[1], S[2], S[3]
    body_transforms_into(model.joint_type, model.parent_T_joint, q, T, tmp)
    for j in range(n):
        _generator(model.joint_type[j], T[j], W[j])
    acc[:, :] = 0.0
    for j in range(n - 1, -1, -1):
        _world_pseudo_inertia(T[j], model.pseudo_inertia[j], Jt, tmp)
        for r in range(4):
            for s in range(4):
                acc[r, s] += Jt[r, s]
                C[j, r, s] = acc[r, s]
    for k in range(n):
        _gen_mul(W[k], C[k], P)
        for i in range(k + 1):
            v = _trace_ABt_gen(P, W[i])
            D[i, k] = v
            D[k, i] = v
