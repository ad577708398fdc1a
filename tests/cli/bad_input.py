"""Helpers of the bad-input tests: run the real ``raums`` command, mutate a bundled scene."""
import json
import subprocess
import sys
from pathlib import Path

SCENES = Path(__file__).resolve().parents[2] / "scenes"


def raums(*args, timeout=300):
    return subprocess.run([sys.executable, "-m", "raums_gui.cli", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout)


def bundled(name="planar_2link") -> dict:
    return json.loads((SCENES / f"{name}.json").read_text(encoding="utf-8"))


def write_scene(path: Path, doc) -> Path:
    path.write_text(doc if isinstance(doc, str) else json.dumps(doc), encoding="utf-8")
    return path


def assert_one_line(r, *needles):
    """Exit status 2, no traceback, one line on stderr holding every needle."""
    assert r.returncode == 2, (r.returncode, r.stderr[-2000:])
    assert "Traceback" not in r.stderr and "Warning" not in r.stderr, r.stderr[-2000:]
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr[-2000:]
    for needle in needles:
        assert needle in lines[0], (needle, lines[0])
    return lines[0]
