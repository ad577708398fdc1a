"""Which GUI toolkits a fresh interpreter loads when it imports some modules (for Qt-free checks)."""
from __future__ import annotations

import subprocess
import sys

GUI_TOOLKITS = ("PySide6", "pyqtgraph", "OpenGL", "shiboken6")


def gui_modules_loaded(modules, toolkits=GUI_TOOLKITS) -> list[str]:
    """The loaded modules of ``toolkits`` after a fresh interpreter imports ``modules``
    (names); fails the calling test when the import itself fails."""
    code = ("import importlib, sys\n"
            f"for m in {list(modules)!r}:\n"
            "    importlib.import_module(m)\n"
            f"print(','.join(sorted(k for k in sys.modules if k.split('.')[0] in {tuple(toolkits)!r})))\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return [m for m in r.stdout.strip().split(",") if m]
