"""``raums solve`` without ``--problem`` / ``--method`` runs the scene's chosen problem and method
(its ``problem`` and ``method`` keys; inverse dynamics by Lagrange–Euler without them);
``--problem`` and ``--method`` still choose."""
import csv

import pytest

from arms import planar_2r, scene_of
from bad_input import raums
from raums_gui.io import save_scene
from raums_gui.model.components import Motion, Simulation, TorqueInput


def _rows(path) -> int:
    with open(path, newline="") as f:
        return sum(1 for _ in csv.reader(f)) - 1


@pytest.fixture
def two_link(tmp_path):
    def make(**choice):
        scene = scene_of(planar_2r(), motion=Motion(type="quintic", duration=1.0, dt=0.01, start=[0, 0], goal=[1, -1]),
                         simulation=Simulation(duration=0.5, dt=1e-3, torques=TorqueInput(type="zero")))
        for key, value in choice.items():
            setattr(scene, key, value)
        path = tmp_path / "two.json"
        save_scene(scene, path)
        return path

    return make


def test_solve_runs_the_scenes_choice(tmp_path, two_link):
    inverse, forward = 101, 501  # samples: the motion's 1 s at 10 ms, the simulation's 0.5 s at 1 ms
    path = two_link()
    assert raums("solve", path, "--out", tmp_path / "a.csv").returncode == 0
    assert _rows(tmp_path / "a.csv") == inverse  # no choice in the file: inverse dynamics
    path = two_link(problem="forward-dynamics", method="newton-euler")
    r = raums("solve", path, "--out", tmp_path / "b.csv")
    assert r.returncode == 0, r.stderr
    assert _rows(tmp_path / "b.csv") == forward
    r = raums("solve", path, "--problem", "inverse-dynamics", "--out", tmp_path / "c.csv")
    assert r.returncode == 0 and _rows(tmp_path / "c.csv") == inverse  # --problem still chooses
