"""The installed (non-editable) wheel carries what the application reads besides its code: the user
guide with its screenshots and linked pages, the icons, style and translations, the drive catalog and
the example scenes; installed under a prefix of its own, Help → User Guide finds the guide there.

The wheel is built from a copy of the source tree by pip (its build isolation fetches setuptools
from the package registry); it is installed with ``--prefix`` into a temporary folder, never into
the running environment (``--ignore-installed``: without it pip first uninstalls the running
environment's own raums_gui).
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SHARE = "share/raums-gui"
TREE = ("pyproject.toml", "README.md", "raums_gui", "resources", "scenes", "docs")
OFFLINE = ("Could not find a version", "No matching distribution", "Failed to establish a new connection",
           "Temporary failure in name resolution")


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    src = tmp_path_factory.mktemp("src")
    for name in TREE:
        path = ROOT / name
        if path.is_dir():
            shutil.copytree(path, src / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        else:
            shutil.copy2(path, src / name)
    out = tmp_path_factory.mktemp("dist")
    done = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(out), str(src)],
                          capture_output=True, text=True, timeout=600)
    if done.returncode != 0 and any(s in done.stdout + done.stderr for s in OFFLINE):
        pytest.skip("the build backend could not be fetched from the package registry")
    assert done.returncode == 0, done.stdout + done.stderr
    (path,) = out.glob("raums_gui-*.whl")
    return path


def guide_images(language: str) -> set:
    text = (ROOT / "docs" / f"guide.{language}.md").read_text(encoding="utf-8")
    return set(re.findall(r"!\[[^\]]*\]\((screenshots/[a-z]+/[a-z0-9_]+\.png)\)", text))


def test_the_wheel_carries_the_guide_resources_and_scenes(wheel):
    names = zipfile.ZipFile(wheel).namelist()
    data = {n.split(f"/data/{SHARE}/", 1)[1] for n in names if f".data/data/{SHARE}/" in n}
    expected = {"docs/guide.en.md", "docs/guide.ru.md", "docs/glossary.md", "resources/style.qss",
                "resources/translations/raums_ru.qm", "resources/translations/raums_en.qm",
                "resources/catalogs/example_drives.json"}
    expected |= {f"resources/icons/{p.name}" for p in (ROOT / "resources" / "icons").glob("*.svg")}
    expected |= {f"scenes/{p.name}" for p in (ROOT / "scenes").glob("*.json")}
    # the guides' screenshots that exist in the tree (docs/screenshots/{en,ru}, made by scripts/screenshots.py)
    expected |= {f"docs/{p}" for lang in ("en", "ru") for p in guide_images(lang) if (ROOT / "docs" / p).is_file()}
    assert expected <= data, sorted(expected - data)
    assert not any(n.startswith(("docs/", "resources/", "scenes/")) for n in names)  # nothing loose at the top


def test_help_user_guide_works_from_the_installed_wheel(wheel, tmp_path):
    prefix = tmp_path / "prefix"
    done = subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-compile", "-q",
                           "--ignore-installed", "--prefix", str(prefix), str(wheel)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stdout + done.stderr
    site = Path(sysconfig.get_path("purelib", vars={"base": str(prefix), "platbase": str(prefix)}))
    probe = (
        "import raums_gui, raums_gui.app as app\n"
        "from PySide6.QtWidgets import QApplication\n"
        "from raums_gui.app.dialogs.user_guide import UserGuideWindow\n"
        "from raums_gui.app.dialogs.examples import example_scenes\n"
        "qapp = QApplication([])\n"
        "print(raums_gui.__file__)\n"
        "print(app.DATA_ROOT)\n"
        "for lang in ('en', 'ru'):\n"
        "    print(UserGuideWindow(lang=lang).path)\n"
        "print(len(example_scenes()))\n"
    )
    env = dict(os.environ, PYTHONPATH=str(site), QT_QPA_PLATFORM="offscreen")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=300, env=env,
                          cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    module, root, guide_en, guide_ru, scenes = done.stdout.split("\n")[:5]
    share = (prefix / SHARE).resolve()
    assert Path(module).resolve().is_relative_to(site.resolve())  # the wheel's code, not the source tree's
    assert Path(root) == share
    assert Path(guide_en) == share / "docs" / "guide.en.md" and Path(guide_ru) == share / "docs" / "guide.ru.md"
    assert int(scenes) == len(list((ROOT / "scenes").glob("*.json")))
