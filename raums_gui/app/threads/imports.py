"""The modules that load compiled kernels (numba, llvmlite, scipy and our kernel modules), imported
once a process by one thread at a time.

``raums gui`` shows its window before importing them (~0.4 s); afterwards whichever thread needs
them first imports them: a job's worker (:class:`~.jobs.Job`), the mesh reader, the GUI thread
after the first paint. numba's first import is not safe in two threads at once (seen: one thread
waiting for good on llvmlite's lock, another given a partly imported module), so every such first
import goes through :func:`import_once`, under one lock."""
from __future__ import annotations

import importlib
import threading

# the core modules the window's parts use once it has painted (runs, studies, the Cartesian goal)
KERNEL_MODULES = (
    "raums_gui.problems.runner", "raums_gui.problems.contacts", "raums_gui.kinematics.ik",
    "raums_gui.studies.study", "raums_gui.studies.runners", "raums_gui.studies.catalog",
    "raums_gui.studies.apply", "raums_gui.studies.output", "raums_gui.studies.spec",
)
_LOCK = threading.Lock()
_DONE: set = set()


def import_once(names=KERNEL_MODULES) -> None:
    """Import the modules ``names`` (those not imported yet by this function), holding the
    process's one import lock; raises the ImportError of a module that cannot be imported."""
    if _DONE.issuperset(names):
        return
    with _LOCK:
        for name in names:
            if name not in _DONE:
                importlib.import_module(name)
                _DONE.add(name)


__all__ = ["import_once", "KERNEL_MODULES"]
