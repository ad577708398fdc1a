"""The scene's chosen problem and method (top-level ``problem`` and ``method``): read, written
only when not the defaults, round-tripped; a file without them (as every older file) means
inverse dynamics by Lagrange–Euler; an unknown value is an error naming its place."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from raums_gui.io import load_scene, save_scene
from raums_gui.model.components import METHOD_NAMES, PROBLEM_NAMES
from raums_gui.model.validation import SceneError
from raums_gui.dynamics import METHOD_LABELS
from raums_gui.problems.runner import PROBLEMS

SCENES = Path(__file__).resolve().parents[2] / "scenes"


def _doc(**keys) -> dict:
    doc = json.loads((SCENES / "planar_2link.json").read_text(encoding="utf-8"))
    doc.update(keys)
    return doc


def _write(tmp_path, doc) -> str:
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(doc), encoding="utf-8")
    return str(path)


def test_the_names_are_those_the_solvers_know():
    assert PROBLEM_NAMES == tuple(PROBLEMS) and METHOD_NAMES == tuple(METHOD_LABELS)


def test_a_file_without_the_keys_means_the_defaults(tmp_path):
    doc = _doc()
    assert "problem" not in doc and "method" not in doc
    scene = load_scene(_write(tmp_path, doc))
    assert (scene.problem, scene.method) == ("inverse-dynamics", "lagrange-euler")
    save_scene(scene, tmp_path / "again.json")
    written = json.loads((tmp_path / "again.json").read_text(encoding="utf-8"))
    assert "problem" not in written and "method" not in written  # the defaults are not written


@pytest.mark.parametrize("problem", PROBLEM_NAMES)
@pytest.mark.parametrize("method", METHOD_NAMES)
def test_round_trip(tmp_path, problem, method):
    scene = load_scene(_write(tmp_path, _doc(problem=problem, method=method)))
    assert (scene.problem, scene.method) == (problem, method)
    save_scene(scene, tmp_path / "again.json")
    again = load_scene(tmp_path / "again.json")
    assert (again.problem, again.method) == (problem, method) and again == scene


@pytest.mark.parametrize("key, value, message", [
    ("problem", "dynamics", "must be one of 'inverse-dynamics', 'forward-dynamics', got 'dynamics'"),
    ("method", "euler", "must be one of 'lagrange-euler', 'newton-euler', got 'euler'"),
    ("problem", 3, "expected a string"),
])
def test_an_unknown_choice_is_an_error_at_its_place(tmp_path, key, value, message):
    path = _write(tmp_path, _doc(**{key: value}))
    with pytest.raises(SceneError) as err:
        load_scene(path)
    assert err.value.place == key and message in str(err.value) and path in str(err.value)
