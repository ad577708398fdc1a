"""The exceptions of a run, named without loading the compiled kernels (see :mod:`raums_gui.lazy`)."""
from __future__ import annotations


class Cancelled(Exception):
    """The run was cancelled; ``table`` holds the rows computed so far."""

    def __init__(self, table):
        super().__init__("cancelled")
        self.table = table


class RunError(ValueError):
    """A run that cannot go on (singular mass matrix, divergence); ``table`` holds the rows so far."""

    def __init__(self, message, table=None):
        super().__init__(message)
        self.table = table
