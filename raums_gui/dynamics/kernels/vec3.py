"""3-vector arithmetic on scalars, compiled: the small products the Newton–Euler and
Lagrange–Euler kernels keep in registers (vectors passed and returned as three floats)."""
from __future__ import annotations

from numba import njit

from .work import JIT


@njit(**JIT)
def cross3(a0, a1, a2, b0, b1, b2):
    """a × b."""
    return a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0


@njit(**JIT)
def axpy3(s, x0, x1, x2, y0, y1, y2):
    """y + s x."""
    return y0 + s * x0, y1 + s * x1, y2 + s * x2


@njit(**JIT)
def mat3(A, x0, x1, x2):
    """A x for the upper-left 3x3 block of A."""
    return (A[0, 0] * x0 + A[0, 1] * x1 + A[0, 2] * x2, A[1, 0] * x0 + A[1, 1] * x1 + A[1, 2] * x2,
            A[2, 0] * x0 + A[2, 1] * x1 + A[2, 2] * x2)


@njit(**JIT)
def mat3_t(A, x0, x1, x2):
    """Aᵀ x for the upper-left 3x3 block of A."""
    return (A[0, 0] * x0 + A[1, 0] * x1 + A[2, 0] * x2, A[0, 1] * x0 + A[1, 1] * x1 + A[2, 1] * x2,
            A[0, 2] * x0 + A[1, 2] * x1 + A[2, 2] * x2)
