"""Where numba caches the compiled kernels: a folder keyed by a hash of every kernel source.

numba's own cache (``cache=True``) checks only the file that defines each compiled function, so a
kernel that calls a kernel of another file (the dynamics and collision kernels call
``kinematics/frames.py``; the kernel modules call each other) or reads another file's constants
(``model/robot.py``) would be loaded stale after that other file changed. With the cache folder
named by a hash of all of them, any change to any kernel source starts a fresh cache; numba
itself rejects a cache written by another numba version.

:func:`configure` runs when ``raums_gui`` is imported, before any kernel module; a
``NUMBA_CACHE_DIR`` set by the user is left alone. :func:`on_first_compile` lets a program say
why its first run waits (numba compiles a kernel missing from the cache at its first call).
"""
from __future__ import annotations

import hashlib
import os
import sys
from pathlib import Path
from typing import Callable

PACKAGE = Path(__file__).resolve().parent
# the files whose text the compiled kernels depend on (folders: every .py in them)
KERNEL_SOURCES = ("kinematics/frames.py", "dynamics/kernels", "dynamics/reactions.py", "collision/kernels",
                  "model/robot.py", "model/loads.py")


def source_hash(package: Path = PACKAGE) -> str:
    """SHA-256 (first 16 hex digits) of the names and bytes of the kernel sources under ``package``."""
    digest = hashlib.sha256()
    for entry in KERNEL_SOURCES:
        path = package / entry
        files = sorted(path.glob("*.py")) if path.is_dir() else [path]
        for file in files:
            digest.update(file.relative_to(package).as_posix().encode())
            digest.update(file.read_bytes())
    return digest.hexdigest()[:16]


def cache_dir() -> Path:
    """``$XDG_CACHE_HOME/raums_gui/kernels-<hash>`` (``~/.cache`` without XDG_CACHE_HOME)."""
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    return base / "raums_gui" / f"kernels-{source_hash()}"


def configure() -> None:
    """Point numba's cache at :func:`cache_dir` unless the user chose one (NUMBA_CACHE_DIR)."""
    if os.environ.get("NUMBA_CACHE_DIR"):
        return
    folder = cache_dir()
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:
        return  # no writable cache folder: numba's default (next to the sources) stays
    os.environ["NUMBA_CACHE_DIR"] = str(folder)  # also for worker processes started later
    numba = sys.modules.get("numba")
    if numba is not None:  # numba imported before raums_gui: its configuration is already read
        numba.config.CACHE_DIR = str(folder)


_WATCHED = []  # the one listener of this process, once on_first_compile has run


def on_first_compile(tell: Callable[[], None]) -> None:
    """Have ``tell()`` called once in this process, when numba starts compiling a kernel that it
    did not find in the cache (after an install, or after a kernel source changed; the compile
    takes from seconds to minutes). Imports numba. Only the first call's ``tell`` is kept."""
    if _WATCHED:
        return
    from numba.core import event

    class _Once(event.Listener):
        told = False

        def on_start(self, ev):
            if not self.told:
                self.told = True
                tell()

        def on_end(self, ev):
            pass

    _WATCHED.append(_Once())
    event.register("numba:compile", _WATCHED[0])
