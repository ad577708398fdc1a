"""Manipulator dynamics: Lagrange–Euler (the seed paper's method) and recursive Newton–Euler.

The functions load the compiled kernels: they are imported at their first use (:mod:`raums_gui.lazy`)."""
from ..lazy import lazy_attributes
from .common import DEFAULT_METHOD, METHOD_LABELS, DynamicsError

__getattr__ = lazy_attributes(__name__, {name: ".rigid" for name in (
    "METHODS", "forward_dynamics", "inverse_dynamics", "mass_matrix")})

__all__ = ["inverse_dynamics", "forward_dynamics", "mass_matrix", "DynamicsError", "METHODS", "DEFAULT_METHOD",
           "METHOD_LABELS"]
