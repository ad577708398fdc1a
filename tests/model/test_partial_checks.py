"""The validator restricted to some paths, and a model with some links compiled again, against
the whole validation and the whole compile of the same scene."""
import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

from raums_gui.io import scene_from_dict
from raums_gui.model.robot import compile_manipulator, recompile_links
from raums_gui.model.validation import check_places, validate_scene
from raums_gui.studies.patch import patched
from raums_gui.studies.spec import Entry, parse_path
from scene_paths import number_paths

SCENES = sorted((Path(__file__).resolve().parents[2] / "scenes").glob("*.json"))
BAD = (-1.0, 0.0, -0.0, 1e13, 2e6, float("nan"), float("inf"), 0.5, 3.0)  # each refused somewhere


def _entry(path):
    return Entry(path, parse_path(path), "values", (0.0,))


def _errors(findings):
    return [f for f in findings if f.severity == "error"]


@pytest.mark.parametrize("scene_file", SCENES, ids=lambda p: p.stem)
def test_the_checks_of_the_varied_paths_give_the_errors_of_the_whole_validation(scene_file):
    doc = json.loads(scene_file.read_text())
    base = scene_from_dict(doc, str(scene_file), validate=False)
    assert not _errors(validate_scene(base))
    paths = [p for p in number_paths(doc) if p != "version"]
    rng = np.random.default_rng(5)
    refused = 0
    for k in range(len(paths) * 2):
        chosen = [paths[k % len(paths)]] + list(rng.choice(paths, size=2, replace=False))
        chosen = list(dict.fromkeys(chosen))
        values = [float(rng.choice(BAD)) for _ in chosen]
        scene = patched(base, [_entry(p) for p in chosen], values)
        whole = _errors(validate_scene(scene))
        assert _errors(validate_scene(scene, chosen)) == whole, (chosen, values)
        assert check_places(scene, chosen) is not None
        refused += bool(whole)
    assert refused > len(paths) // 2  # the bad values were seen


def test_a_path_no_check_reads_runs_every_check():
    scene = scene_from_dict(json.loads(SCENES[0].read_text()), None, validate=False)
    scene.manipulator.links[0].mass = -1.0
    assert check_places(scene, ["x-nothing"]) is None
    assert validate_scene(scene, ["x-nothing"]) == validate_scene(scene)


def _same_model(a, b):
    for f in dataclasses.fields(a):
        x, y = getattr(a, f.name), getattr(b, f.name)
        if isinstance(x, np.ndarray):
            assert x.dtype == y.dtype and x.shape == y.shape and x.tobytes() == y.tobytes(), f.name
            assert not y.flags.writeable, f.name
        else:
            assert x == y, f.name


@pytest.mark.parametrize("scene_file", SCENES, ids=lambda p: p.stem)
def test_links_compiled_again_equal_the_whole_compile(scene_file):
    doc = json.loads(scene_file.read_text())
    base = scene_from_dict(doc, str(scene_file), validate=False)
    model = compile_manipulator(base.manipulator)
    before = {f.name: np.array(getattr(model, f.name)) for f in dataclasses.fields(model) if f.name not in ("name", "link_names")}
    rng = np.random.default_rng(9)
    free = [p for p in number_paths(doc) if p.startswith("manipulator.links[")
            and parse_path(p)[3] in ("mass", "com", "inertia", "drive", "joint") and "dh" not in p
            and "origin" not in p and "axis" not in p]
    assert free
    for _ in range(40):
        chosen = list(dict.fromkeys(rng.choice(free, size=3)))
        scene = patched(base, [_entry(p) for p in chosen], rng.uniform(0.1, 3.0, len(chosen)).tolist())
        links = sorted({parse_path(p)[2] for p in chosen})
        _same_model(compile_manipulator(scene.manipulator), recompile_links(model, scene.manipulator, links))
    assert recompile_links(model, base.manipulator, ()) is model
    for key, value in before.items():  # the base model is left as it was
        assert getattr(model, key).tobytes() == value.tobytes()
