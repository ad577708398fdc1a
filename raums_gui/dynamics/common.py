"""What users of the dynamics name without loading its compiled kernels (see :mod:`raums_gui.lazy`):
the methods' names and labels, the error of an undefined configuration."""
from __future__ import annotations

DEFAULT_METHOD = "lagrange-euler"
# how people name each method: (title, abbreviation)
METHOD_LABELS = {"lagrange-euler": ("Lagrange–Euler", "LE"), "newton-euler": ("Newton–Euler", "NE")}


class DynamicsError(ValueError):
    """A configuration in which the dynamics are undefined (singular mass matrix, NaN input)."""
