"""The report: its content, its files, the ``raums report`` command, Qt-freedom."""
import csv
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from arms import planar_2r, scene_of
from qt_free import GUI_TOOLKITS, gui_modules_loaded
from raums_gui.analysis import build_report
from raums_gui.io import save_scene
from raums_gui.model.components import Drive, Limits, Load, Motion, Simulation, TorqueInput

SCENES = Path(__file__).resolve().parents[2] / "scenes"


def raums(*args):
    return subprocess.run([sys.executable, "-m", "raums_gui.cli", *map(str, args)], capture_output=True, text=True,
                          timeout=600)


def sized_scene():
    arm = planar_2r()
    arm.links[0].drive = Drive(gear_ratio=80.0, rotor_inertia=1e-4, viscous_friction=0.4, coulomb_friction=0.5,
                               torque_limit=60.0, velocity_limit=3.0)
    arm.links[1].joint.limits = Limits(lower=-6.3, upper=6.3, effort=5.0, velocity=4.0)  # joint 2 too weak
    return scene_of(arm, motion=Motion(type="quintic", duration=1.0, dt=0.01, start=[0, 0], goal=[1.0, -1.0]),
                    simulation=Simulation(duration=0.5, dt=1e-3, integrator="euler", initial_q=[0, 0], initial_qd=[0, 0],
                                          torques=TorqueInput(type="zero")),
                    loads=[Load(name="f", type="force", link="fore", vector=(0, -5.0, 0), frame="world")])


def test_build_report_content(tmp_path):
    scene = sized_scene()
    r = build_report(scene)
    assert r.sized_problem == "inverse-dynamics" and r.results.n_rows == 101
    assert r.sizing.joints[0].ok is True and r.sizing.joints[1].torque_ok is False
    assert any("joint 2" in w and "exceeds" in w for w in r.warnings)
    assert any("gains energy" in w for w in r.warnings)  # the paper's Euler on the free swing
    assert r.cross_check.max_abs < 1e-10 and r.round_trip is not None and r.round_trip_smooth is not None
    for c in ("tau_inertial1", "tau_rotor2", "Fx1", "Mz2", "Fy1_world", "Mz2_world"):
        assert c in r.results.column_names
    assert "energy_residual" in r.simulation.column_names
    html = r.html()
    assert html.startswith("<!DOCTYPE html>") and html.count("<svg") >= 2 * r.n + 6
    for s in ("Drive sizing", "Torque terms", "Joint reactions", "Energy", "Integrator comparison",
              "Lagrange–Euler matrices", r"\begin{bmatrix}", "badge fail", "badge pass"):
        assert s in html, s
    # self-contained: no scripts, no external resources
    assert "<script" not in html and "src=" not in html and "<link" not in html
    assert "http" not in html.replace('xmlns="http://www.w3.org/2000/svg"', "")
    paths = r.write(tmp_path / "out")
    assert sorted(Path(p).name for p in paths) == ["drive_sizing.csv", "report.html", "results.csv", "simulation.csv"]


def test_report_without_a_motion_sizes_the_simulation():
    scene = sized_scene()
    scene.motion = None
    scene.simulation.integrator = "rk4"
    r = build_report(scene, compare=False)
    assert r.sized_problem == "forward-dynamics" and r.round_trip is None and r.comparison is None
    assert r.results is r.simulation and r.balance.verdict == "balanced"
    assert "<svg" in r.html()


@pytest.fixture
def scene_file(tmp_path):
    path = tmp_path / "arm.json"
    save_scene(sized_scene(), path)
    return path


def test_cli_report_writes_the_files(tmp_path, scene_file):
    out = tmp_path / "rep"
    r = raums("report", scene_file, "--out", out, "--method", "newton-euler", "--no-compare")
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr
    for name in ("report.html", "drive_sizing.csv", "results.csv", "simulation.csv"):
        assert (out / name).is_file()
    rows = list(csv.DictReader((out / "drive_sizing.csv").open()))
    assert len(rows) == 2 and rows[1]["torque_ok"] == "fail"
    head = next(csv.reader((out / "results.csv").open()))
    assert head[:9] == ["t", "q1", "q2", "qd1", "qd2", "qdd1", "qdd2", "tau1", "tau2"]
    assert "tau_gravity1" in head and "Mz2" in head and "Fx1_world" in head
    data = np.genfromtxt(out / "results.csv", delimiter=",", skip_header=1, usecols=range(9))
    assert data.shape == (101, 9) and np.all(np.isfinite(data))
    assert "method newton-euler" in (out / "report.html").read_text(encoding="utf-8")
    assert not list(out.glob(".*.tmp"))  # atomic writes leave no temporaries


def test_cli_report_bad_input_exit_2_one_line_nothing_written(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "raums-scene", "version": 1, "manipulator": {"links": [{"name": "l", "mass": -1, '
                   '"com": [0, 0, 0], "inertia": {"ixx": 1, "iyy": 1, "izz": 1, "ixy": 0, "ixz": 0, "iyz": 0}, '
                   '"joint": {"type": "revolute", "dh": {"a": 0, "alpha": 0, "d": 0, "theta": 0}}}]}}')
    out = tmp_path / "rep"
    r = raums("report", bad, "--out", out)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and "bad.json" in r.stderr
    assert not out.exists()
    # a valid scene with neither motion nor simulation
    empty = tmp_path / "empty.json"
    save_scene(scene_of(planar_2r()), empty)
    r = raums("report", empty, "--out", out)
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "motion" in r.stderr
    assert not out.exists()
    r = raums("report", tmp_path / "missing.json", "--out", out)
    assert r.returncode == 2 and not out.exists()
    afile = tmp_path / "file.txt"
    afile.write_text("x")
    r = raums("report", empty, "--out", afile)
    assert r.returncode == 2 and afile.read_text() == "x"


def test_analysis_is_qt_free():
    modules = ["raums_gui.analysis", "raums_gui.analysis.report", "raums_gui.dynamics.reactions"]
    assert gui_modules_loaded(modules, GUI_TOOLKITS + ("matplotlib",)) == []


@pytest.mark.parametrize("name", ["planar_2link", "scara"])
def test_example_scenes_report(name, tmp_path):
    from raums_gui.io import load_scene

    r = build_report(load_scene(SCENES / f"{name}.json"), compare=False)
    assert r.cross_check.max_rel < 1e-12
    r.write(tmp_path)
    assert (tmp_path / "report.html").stat().st_size > 10_000
