"""Outputs through the real ``raums`` command: never over an input, never over a read-only file,
errors naming the path the user typed, temporaries of killed writes cleaned up."""
import os
import shutil
import subprocess
import sys

import pytest

from bad_input import SCENES, assert_one_line, raums

URDF = """<robot name="r"><link name="base"/><link name="l1"><inertial><mass value="1"/>
<inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
<limit lower="-1" upper="1" effort="10" velocity="1"/></joint></robot>
"""


@pytest.fixture
def scene(tmp_path):
    path = tmp_path / "s.json"
    shutil.copy(SCENES / "planar_2link.json", path)
    return path


def _unchanged(path, before: bytes):
    assert path.read_bytes() == before


@pytest.mark.parametrize("command", ["export-urdf", "solve"])
def test_output_equal_to_the_scene_is_refused(tmp_path, command):
    scene = tmp_path / "s.csv"  # a scene file may be named anything
    shutil.copy(SCENES / "planar_2link.json", scene)
    before = scene.read_bytes()
    extra = ["--problem", "inverse-dynamics"] if command == "solve" else []
    assert_one_line(raums(command, scene, *extra, "--out", scene), str(scene), "is the input file")
    _unchanged(scene, before)


def test_output_equal_to_the_urdf_is_refused(tmp_path):
    urdf = tmp_path / "r.urdf"
    urdf.write_text(URDF)
    assert_one_line(raums("import-urdf", urdf, "--out", urdf), "is the input file")
    assert urdf.read_text() == URDF


def test_output_that_is_a_hard_link_of_the_input_is_refused(tmp_path, scene):
    twin = tmp_path / "twin.json"
    os.link(scene, twin)
    before = scene.read_bytes()
    assert_one_line(raums("export-urdf", scene, "--out", twin), "is the input file")
    _unchanged(scene, before)


def test_report_into_the_scene_folder_keeps_the_scene(tmp_path):
    scene = tmp_path / "results.csv"  # the name of one of the report's files
    shutil.copy(SCENES / "planar_2link.json", scene)
    before = scene.read_bytes()
    assert_one_line(raums("report", scene, "--out", tmp_path), "is the input file")
    _unchanged(scene, before)
    assert not (tmp_path / "report.html").exists()


def test_read_only_output_is_not_replaced(tmp_path, scene):
    out = tmp_path / "r.csv"
    out.write_text("keep me\n")
    out.chmod(0o444)
    assert_one_line(raums("solve", scene, "--problem", "inverse-dynamics", "--out", out), str(out), "read-only")
    assert out.read_text() == "keep me\n"


def test_missing_output_folder_is_named_as_typed(tmp_path, scene):
    out = os.path.join("no", "such", "dir", "x.csv")
    r = subprocess.run([sys.executable, "-m", "raums_gui.cli", "solve", str(scene), "--problem", "inverse-dynamics",
                        "--out", out], capture_output=True, text=True, timeout=300, cwd=tmp_path)
    line = assert_one_line(r, out, "No such file or directory")
    assert ".tmp" not in line and not (tmp_path / "no").exists()


def test_temporaries_of_killed_writes_are_removed_by_the_next_write(tmp_path, scene):
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    pid = int(dead.stdout)  # that process has exited
    left = tmp_path / f".r.csv.{pid}.abc123.tmp"
    left.write_text("half a table")
    other = tmp_path / ".other.csv.1.abc123.tmp"  # another target's: not touched
    other.write_text("x")
    r = raums("solve", scene, "--problem", "inverse-dynamics", "--out", tmp_path / "r.csv")
    assert r.returncode == 0, r.stderr
    assert not left.exists() and other.exists()
    assert sorted(p.name for p in tmp_path.glob(".r.csv.*")) == []
