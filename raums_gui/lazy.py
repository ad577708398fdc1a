"""Package attributes imported at their first use (PEP 562): a package whose ``__init__``
re-exports names from modules that load compiled kernels (numba and what it pulls, ~0.3 s) serves
them through :func:`lazy_attributes`, so that importing the package for a light name (an
exception, a label) does not load the kernels. ``raums gui`` shows its window before the kernels
load (:mod:`raums_gui.app.threads.kernel_preload`)."""
from __future__ import annotations

import importlib
import sys


def lazy_attributes(package: str, where: dict):
    """The module ``__getattr__`` of ``package``: the attribute ``name`` is ``where[name]``'s (a
    module relative to ``package``, such as ".rigid"), imported at the first access and then kept
    in the package."""

    def __getattr__(name: str):
        module = where.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(module, package), name)
        setattr(sys.modules[package], name, value)
        return value

    return __getattr__
