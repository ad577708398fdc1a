"""The ``raums`` command: solve, check, bad input (exit 2, one line, nothing written)."""
import csv
import json
import subprocess
import sys

import numpy as np
import pytest

from arms import planar_2r, scene_of
from raums_gui.io import save_scene
from raums_gui.model.components import Motion, Simulation, TorqueInput


def raums(*args):
    return subprocess.run([sys.executable, "-m", "raums_gui.cli", *map(str, args)], capture_output=True, text=True, timeout=300)


@pytest.fixture
def scene_file(tmp_path):
    scene = scene_of(planar_2r(), motion=Motion(type="quintic", duration=1.0, dt=0.01, start=[0, 0], goal=[1, -1]),
                     simulation=Simulation(duration=0.5, dt=1e-3, torques=TorqueInput(type="zero")))
    path = tmp_path / "two.json"
    save_scene(scene, path)
    return path


@pytest.mark.parametrize("problem", ["inverse-dynamics", "forward-dynamics"])
@pytest.mark.parametrize("method", ["lagrange-euler", "newton-euler"])
def test_solve_writes_the_contract_columns(tmp_path, scene_file, problem, method):
    out = tmp_path / "r.csv"
    r = raums("solve", scene_file, "--problem", problem, "--out", out, "--method", method)
    assert r.returncode == 0, r.stderr
    rows = list(csv.reader(out.open()))
    head = rows[0]
    need = ["t"] + [f"{c}{j}" for c in ("q", "qd", "qdd", "tau") for j in (1, 2)]
    assert head[: len(need)] == need
    assert len(rows) - 1 == (101 if problem == "inverse-dynamics" else 501)
    values = np.array([[float(x) for x in row[: len(need)]] for row in rows[1:]])
    assert np.all(np.isfinite(values))


def test_solve_xlsx(tmp_path, scene_file):
    out = tmp_path / "r.xlsx"
    assert raums("solve", scene_file, "--problem", "inverse-dynamics", "--out", out).returncode == 0
    from openpyxl import load_workbook

    ws = load_workbook(out).active
    assert ws.cell(1, 1).value == "t [s]" and ws.max_row == 102


def test_bad_scene_exit_2_one_line_nothing_written(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "raums-scene", "version": 1, "manipulator": {"links": [{"name": "l", "mass": -1, '
                   '"com": [0, 0, 0], "inertia": {"ixx": 1, "iyy": 1, "izz": 1, "ixy": 0, "ixz": 0, "iyz": 0}, '
                   '"joint": {"type": "revolute", "dh": {"a": 0, "alpha": 0, "d": 0, "theta": 0}}}]}}')
    out = tmp_path / "x.csv"
    r = raums("solve", bad, "--problem", "inverse-dynamics", "--out", out)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and str(bad) in lines[0] and "manipulator.links[0].mass" in lines[0]
    assert not out.exists()


def test_problem_needs_its_input(tmp_path):
    scene = scene_of(planar_2r())
    path = tmp_path / "bare.json"
    save_scene(scene, path)
    r = raums("solve", path, "--problem", "forward-dynamics", "--out", tmp_path / "x.csv")
    assert r.returncode == 2 and "simulation" in r.stderr and "Traceback" not in r.stderr


def test_bad_arguments_exit_2(tmp_path, scene_file):
    r = raums("solve", scene_file, "--problem", "sideways", "--out", tmp_path / "x.csv")
    assert r.returncode == 2
    r = raums("solve", scene_file, "--problem", "inverse-dynamics", "--out", tmp_path / "x.pdf")
    assert r.returncode == 2 and "format" in r.stderr
    assert not (tmp_path / "x.pdf").exists()


def test_diverging_simulation_exit_2(tmp_path):
    scene = scene_of(planar_2r(), simulation=Simulation(duration=50.0, dt=0.5, integrator="euler", initial_qd=[30.0, -40.0]))
    path = tmp_path / "wild.json"
    save_scene(scene, path)
    out = tmp_path / "x.csv"
    r = raums("solve", path, "--problem", "forward-dynamics", "--out", out)
    assert r.returncode == 2 and "diverged" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert not out.exists()


def test_check_json(scene_file):
    r = raums("check", scene_file, "--json")
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout)
    assert report["valid"] is True and report["collisions"] == []


def test_check_bad_scene_exit_2(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("[1, 2]")
    r = raums("check", bad, "--json")
    assert r.returncode == 2 and "bad.json" in r.stderr


def test_export_urdf_of_the_bundled_puma_560(tmp_path):
    """The PUMA 560's asymmetric Coulomb friction is exported as its mean, with a warning per joint."""
    from pathlib import Path

    scene = Path(__file__).resolve().parents[2] / "scenes" / "puma560.json"
    out = tmp_path / "p.urdf"
    r = raums("export-urdf", scene, "--out", out)
    assert r.returncode == 0, r.stderr
    assert out.read_text().startswith("<?xml")
    warned = [line for line in r.stderr.splitlines() if "coulomb_friction" in line]
    assert len(warned) == 6 and all("mean" in line for line in warned)
