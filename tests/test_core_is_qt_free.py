"""Everything outside raums_gui/app imports no Qt, pyqtgraph or OpenGL."""
import pkgutil
import subprocess
import sys

import raums_gui


def test_core_modules_import_no_gui_toolkit():
    core = [m.name for m in pkgutil.walk_packages(raums_gui.__path__, "raums_gui.") if not m.name.startswith("raums_gui.app")]
    code = (
        "import importlib, sys\n"
        f"for m in {core!r}:\n"
        "    importlib.import_module(m)\n"
        "bad = sorted(k for k in sys.modules if k.split('.')[0] in ('PySide6', 'pyqtgraph', 'OpenGL', 'shiboken6'))\n"
        "print(','.join(bad))\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "", f"GUI toolkits imported by the core: {r.stdout.strip()}"
    assert len(core) > 10
