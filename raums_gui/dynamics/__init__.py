"""Manipulator dynamics: Lagrange–Euler (the seed paper's method) and recursive Newton–Euler."""
from .rigid import (
    DEFAULT_METHOD, METHOD_LABELS, METHODS, DynamicsError, forward_dynamics, inverse_dynamics, mass_matrix,
)

__all__ = ["inverse_dynamics", "forward_dynamics", "mass_matrix", "DynamicsError", "METHODS", "DEFAULT_METHOD",
           "METHOD_LABELS"]
