"""The numba cache folder follows every kernel source (raums_gui/kernel_cache.py)."""
import os
import shutil
import subprocess
import sys

from raums_gui import kernel_cache
from raums_gui.kernel_cache import KERNEL_SOURCES, PACKAGE, source_hash


def _copy_sources(tmp_path):
    root = tmp_path / "raums_gui"
    for entry in KERNEL_SOURCES + ("io/scene_json.py",):
        src = PACKAGE / entry
        if src.is_dir():
            shutil.copytree(src, root / entry, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            (root / entry).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(src, root / entry)
    return root


def test_the_hash_changes_with_any_kernel_source_and_only_with_them(tmp_path):
    root = _copy_sources(tmp_path)
    base = source_hash(root)
    assert base == source_hash(PACKAGE)
    with open(root / "io" / "scene_json.py", "a") as f:  # not a kernel source
        f.write("\n# edited\n")
    assert source_hash(root) == base
    for entry in ("kinematics/frames.py", "dynamics/kernels/newton_euler.py", "collision/kernels/gjk.py",
                  "model/robot.py"):
        text = (root / entry).read_text()
        (root / entry).write_text(text + "\n# edited\n")
        assert source_hash(root) != base, entry
        (root / entry).write_text(text)
        assert source_hash(root) == base


def _numba_cache_dir(env) -> str:
    code = "import raums_gui, numba; print(numba.config.CACHE_DIR)"
    r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    return r.stdout.strip()


def test_numba_caches_in_the_keyed_folder_unless_the_user_chose_one(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    env["XDG_CACHE_HOME"] = str(tmp_path / "cache")
    assert _numba_cache_dir(env) == str(tmp_path / "cache" / "raums_gui" / f"kernels-{source_hash()}")
    env["NUMBA_CACHE_DIR"] = str(tmp_path / "mine")
    assert _numba_cache_dir(env) == str(tmp_path / "mine")
    assert kernel_cache.cache_dir().name == f"kernels-{source_hash()}"


def test_a_compile_is_told_once_and_a_cached_kernel_not_at_all(tmp_path):
    """on_first_compile: told at the first real compile in a process; a kernel loaded from the
    cache is not a compile."""
    (tmp_path / "kern.py").write_text("import numba\n\n@numba.njit(cache=True)\ndef f(x):\n    return x + 1\n")
    script = ("import sys; sys.path.insert(0, sys.argv[1]); from raums_gui import kernel_cache\n"
              "told = []\nkernel_cache.on_first_compile(lambda: told.append(1))\n"
              "kernel_cache.on_first_compile(lambda: told.append(2))\n"
              "import kern; kern.f(1); kern.f(2.5); print(len(told), told[:1])\n")
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache")}
    runs = [subprocess.run([sys.executable, "-c", script, str(tmp_path)], capture_output=True, text=True, env=env,
                           timeout=300) for _ in range(2)]
    assert [r.stdout.split() for r in runs] == [["1", "[1]"], ["0", "[]"]], [r.stderr[-2000:] for r in runs]
