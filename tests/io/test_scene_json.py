"""Scene files: round trip, located errors for every kind of bad input, atomic saves."""
import copy
import json
import os

import numpy as np
import pytest

from arms import planar_2r, random_arm, scene_of
from raums_gui.io import load_scene, save_scene
from raums_gui.io.scene_json import scene_to_dict
from raums_gui.model.components import EnvironmentObject, Load, Motion, Pose, Shape, Simulation, TorqueInput
from raums_gui.model.validation import SceneError, validate_scene
from raums_gui.model.validation_messages import TEMPLATES, message


def _good_doc():
    rng = np.random.default_rng(4)
    arm = random_arm(rng, 3, "mixed")
    arm.links[0].shapes = [Shape(type="capsule", radius=0.05, length=0.3, origin=Pose((0, 0, 0.1), (0, 0.2, 0)))]
    scene = scene_of(
        arm,
        motion=Motion(type="quintic", duration=1.0, dt=0.01, start=[0, 0, 0], goal=[0.5, 0.1, -0.2]),
        simulation=Simulation(duration=1.0, dt=1e-3, torques=TorqueInput(type="pd", kp=[1, 2, 3], kd=[0.1, 0.2, 0.3], target=[0, 0, 0])),
        loads=[Load(name="f", type="force", link=arm.links[2].name, vector=(0, 0, -5), point=(0.1, 0, 0), frame="world", start=0.1, end=0.2)],
    )
    scene.environment = [EnvironmentObject(name="table", shape=Shape(type="box", size=(1, 1, 0.1)), pose=Pose((1, 0, 0)))]
    return scene_to_dict(scene)


def _write(tmp_path, doc, name="scene.json"):
    p = tmp_path / name
    p.write_text(json.dumps(doc) if not isinstance(doc, str) else doc)
    return str(p)


def test_round_trip_is_exact(tmp_path):
    doc = _good_doc()
    path = _write(tmp_path, doc)
    scene = load_scene(path)
    out = tmp_path / "again.json"
    save_scene(scene, out)
    assert json.loads(out.read_text()) == doc
    assert load_scene(out).manipulator == scene.manipulator


def _set(doc, place, value):
    """Set ``place`` (a.b[2].c) in a JSON document; value ... deletes the key."""
    parts = place.replace("[", ".[").replace("..", ".").split(".")
    obj = doc
    for p in parts[:-1]:
        obj = obj[int(p[1:-1])] if p.startswith("[") else obj[p]
    last = parts[-1]
    key = int(last[1:-1]) if last.startswith("[") else last
    if value is ...:
        del obj[key]
    else:
        obj[key] = value


BAD = [
    ("manipulator.links.[1].mass", -1.0, "manipulator.links[1].mass", "negative"),
    ("manipulator.links.[2].inertia.ixx", "heavy", "manipulator.links[2].inertia.ixx", "expected a number"),
    ("manipulator.links.[0].inertia", {"ixx": 1, "iyy": 1, "izz": 1, "ixy": 5}, "manipulator.links[0].inertia", "positive semi-definite"),
    ("manipulator.links.[0].inertia", {"ixx": -1, "iyy": 1, "izz": 1}, "manipulator.links[0].inertia.ixx", "negative"),
    ("manipulator.links.[0].inertia", {"Ixx": 1}, "manipulator.links[0].inertia.Ixx", "unknown key"),
    ("manipulator.links.[1].joint.type", "spherical", "manipulator.links[1].joint.type", "must be one of"),
    ("manipulator.links.[0].joint", {"type": "revolute"}, "manipulator.links[0].joint", "needs 'dh'"),
    ("manipulator.links.[0].com", [0, 0], "manipulator.links[0].com", "expected 3 numbers"),
    ("manipulator.links.[0].shapes", [{"type": "box", "size": [1, 0, 1]}], "manipulator.links[0].shapes[0].size[1]", "positive"),
    ("manipulator.links.[0].shapes", [{"type": "sphere", "radius": -1}], "manipulator.links[0].shapes[0].radius", "positive"),
    ("manipulator.links.[0].shapes", [{"type": "mesh"}], "manipulator.links[0].shapes[0].file", "needs a file"),
    ("manipulator.links.[0].shapes", [{"type": "cone"}], "manipulator.links[0].shapes[0].type", "must be one of"),
    ("manipulator.links.[0].joint.limits", {"lower": 1, "upper": -1}, "manipulator.links[0].joint.limits", "above upper"),
    ("manipulator.links.[0].drive", {"gear_ratio": 0}, "manipulator.links[0].drive.gear_ratio", "zero"),
    ("manipulator.links.[0].drive", {"viscous_friction": -0.1}, "manipulator.links[0].drive.viscous_friction", "negative"),
    ("manipulator.links.[2].drive", {"coulomb_friction": -0.5}, "manipulator.links[2].drive.coulomb_friction", "negative"),
    ("manipulator.links.[2].drive", {"coulomb_friction": [0.1, 0.2, 0.3]}, "manipulator.links[2].drive.coulomb_friction",
     "a pair [c_pos, c_neg]"),
    ("manipulator.links.[2].drive", {"coulomb_friction": [0.4]}, "manipulator.links[2].drive.coulomb_friction",
     "got a list of 1"),
    ("manipulator.links.[2].drive", {"coulomb_friction": [0.1, -0.2]}, "manipulator.links[2].drive.coulomb_friction[1]",
     "must not be negative"),
    ("manipulator.links.[1].drive", {"coulomb_friction": [-0.1, 0.2]}, "manipulator.links[1].drive.coulomb_friction[0]",
     "must not be negative"),
    ("manipulator.links.[1].drive", {"coulomb_friction": [0.1, "high"]}, "manipulator.links[1].drive.coulomb_friction[1]",
     "expected a number"),
    ("manipulator.links.[1].drive", {"coulomb_friction": {"pos": 1}}, "manipulator.links[1].drive.coulomb_friction",
     "expected a number"),
    ("manipulator.links.[1].name", "link1", "manipulator.links[1].name", "duplicate"),
    ("manipulator.dh_convention", "craig", "manipulator.dh_convention", "must be one of"),
    ("manipulator.links", [], "manipulator.links", "no links"),
    ("gravity", [0, 0], "gravity", "expected 3 numbers"),
    ("motion.goal", [1, 2], "motion.goal", "expected 3 numbers"),
    ("motion.dt", 0, "motion.dt", "positive"),
    ("motion.type", "spline", "motion.type", "must be one of"),
    ("simulation.integrator", "verlet", "simulation.integrator", "must be one of"),
    ("simulation.torques.kp", [1, 2], "simulation.torques.kp", "expected 3 numbers"),
    ("simulation.on_contact", "bounce", "simulation.on_contact", "must be one of"),
    ("loads.[0].link", "nowhere", "loads[0].link", "no link named"),
    ("loads.[0].end", 0.0, "loads[0].end", "before it starts"),
    ("environment.[0].shape.size", [1, 1], "environment[0].shape.size", "size"),
    ("environment.[0].name", "", "environment[0].name", "non-empty"),
    ("format", "urdf", "format", "raums-scene"),
    ("version", 7, "version", "not supported"),
    ("manipulator", ..., "manipulator", "missing"),
    ("extra", 1, "extra", "unknown key"),
    ("environment.[0].name", "link1", "environment[0].name", "also the name of manipulator.links[0]"),
    ("manipulator.links.[0].shapes", [{"type": "mesh", "file": "absent.stl"}], "manipulator.links[0].shapes[0].file",
     "mesh file not found"),
    ("manipulator.allowed_collisions", [["table", "table"]], "manipulator.allowed_collisions[0]", "at least one link"),
    ("manipulator.allowed_collisions", [["link1", "nothing"]], "manipulator.allowed_collisions[0][1]", "no link or environment"),
    ("manipulator.allowed_collisions", [["link1"]], "manipulator.allowed_collisions[0]", "pair of names"),
]


@pytest.mark.parametrize("place, value, where, problem", BAD, ids=[b[2] + ":" + b[3] for b in BAD])
def test_bad_values_name_file_place_and_problem(tmp_path, place, value, where, problem):
    doc = copy.deepcopy(_good_doc())
    _set(doc, place, value)
    path = _write(tmp_path, doc)
    with pytest.raises(SceneError) as info:
        load_scene(path)
    msg = str(info.value)
    assert msg.startswith(path + ": "), msg
    assert where in msg and problem in msg, msg
    # a stable code, whose template gives the problem word for word (the GUI says it in its language)
    e = info.value
    assert e.code in TEMPLATES and e.problem == message(e.code, e.params), (e.code, e.problem)
    assert "\n" not in msg


def test_nan_and_infinity_are_refused(tmp_path):
    text = json.dumps(_good_doc()).replace('"mass": ', '"mass": NaN, "x-was": ', 1)
    path = _write(tmp_path, text)
    with pytest.raises(SceneError, match=r"links\[0\].mass: must be finite"):
        load_scene(path)


@pytest.mark.parametrize("value, where", [("NaN", "coulomb_friction"), ("[0.2, NaN]", "coulomb_friction[1]"),
                                          ("[Infinity, 0.2]", "coulomb_friction[0]")])
def test_nan_coulomb_friction_is_refused_where_it_stands(tmp_path, value, where):
    doc = _good_doc()
    doc["manipulator"]["links"][1]["drive"] = {"coulomb_friction": "here"}
    path = _write(tmp_path, json.dumps(doc).replace('"here"', value))
    with pytest.raises(SceneError) as info:
        load_scene(path)
    assert str(info.value).startswith(f"{path}: manipulator.links[1].drive.{where}: must be finite"), str(info.value)


@pytest.mark.parametrize("value, where, problem", [
    ((0.1, float("nan")), "coulomb_friction[1]", "must be finite"),
    (float("nan"), "coulomb_friction", "must be finite"),
    ((0.1, 0.2, 0.3), "coulomb_friction", "got 3 numbers"),
    ((), "coulomb_friction", "got 0 numbers"),
    ((-1.0, 0.0), "coulomb_friction[0]", "must not be negative"),
    (-2.0, "coulomb_friction", "must not be negative"),
    ("0.3", "coulomb_friction", "expected a number"),
])
def test_coulomb_friction_edited_in_memory_is_validated_where_it_stands(value, where, problem):
    """The GUI edits components, not files: the same located findings."""
    arm = planar_2r()
    arm.links[1].drive.coulomb_friction = value
    errors = [f for f in validate_scene(scene_of(arm)) if f.severity == "error"]
    assert [f.place for f in errors] == [f"manipulator.links[1].drive.{where}"], errors
    assert problem in errors[0].problem


def test_coulomb_friction_number_and_pair_round_trip(tmp_path):
    """A number stays a number and a pair a pair (even of equal values), through save and load."""
    doc = _good_doc()
    links = doc["manipulator"]["links"]
    links[0]["drive"] = {"coulomb_friction": 0.5}
    links[1]["drive"] = {"gear_ratio": 20, "coulomb_friction": [0.3, 0.75]}
    links[2]["drive"] = {"coulomb_friction": [0.4, 0.4]}
    scene = load_scene(_write(tmp_path, doc))
    drives = [l.drive for l in scene.manipulator.links]
    assert [d.coulomb_friction for d in drives] == [0.5, (0.3, 0.75), (0.4, 0.4)]
    assert [d.coulomb_asymmetric for d in drives] == [False, True, True]
    assert [d.coulomb_pair for d in drives] == [(0.5, 0.5), (0.3, 0.75), (0.4, 0.4)]
    out = tmp_path / "again.json"
    save_scene(scene, out)
    saved = json.loads(out.read_text())
    assert saved == doc
    assert [l["drive"]["coulomb_friction"] for l in saved["manipulator"]["links"]] == [0.5, [0.3, 0.75], [0.4, 0.4]]
    again = load_scene(out)
    assert again.manipulator == scene.manipulator
    # a scene of old files (numbers only, or no friction at all) saves as it was
    scene.manipulator.links[1].drive.coulomb_friction = 0.0
    scene.manipulator.links[2].drive.coulomb_friction = 2
    save_scene(scene, out)
    saved = json.loads(out.read_text())["manipulator"]["links"]
    assert saved[1]["drive"] == {"gear_ratio": 20} and saved[2]["drive"] == {"coulomb_friction": 2}


def test_broken_json_and_missing_file(tmp_path):
    path = _write(tmp_path, '{"format": "raums-scene", "version": 1,\n  "name": }')
    with pytest.raises(SceneError, match=r"scene.json: line 2, column 11: not valid JSON"):
        load_scene(path)
    with pytest.raises(SceneError, match="cannot read the file"):
        load_scene(tmp_path / "absent.json")


def test_extension_keys_are_accepted(tmp_path):
    doc = _good_doc()
    doc["x-author"] = "me"
    doc["manipulator"]["links"][0]["x-note"] = {"anything": [1, 2]}
    assert load_scene(_write(tmp_path, doc)).manipulator.n == 3


def test_triangle_inequality_is_a_warning_not_an_error():
    arm = planar_2r()
    arm.links[0].inertia.ixx = 1.0  # iyy = izz = 1/6
    findings = validate_scene(scene_of(arm))
    assert [f.severity for f in findings] == ["warning"]
    assert "triangle inequality" in findings[0].problem


def test_atomic_save_keeps_the_old_file_when_writing_fails(tmp_path, monkeypatch):
    path = tmp_path / "mine.json"
    save_scene(load_scene(_write(tmp_path, _good_doc(), "src.json")), path)
    before = path.read_text()
    scene = load_scene(path)
    scene.name = "changed"
    import raums_gui.io.scene_json as sj

    def boom(*a, **k):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(sj.json, "dumps", lambda *a, **k: "{" * 10)
    real_replace = os.replace
    monkeypatch.setattr(os, "replace", boom)
    with pytest.raises(OSError):
        save_scene(scene, path)
    monkeypatch.setattr(os, "replace", real_replace)
    assert path.read_text() == before
    assert [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")] == []


def test_invalid_scene_is_not_saved(tmp_path):
    scene = load_scene(_write(tmp_path, _good_doc()))
    scene.manipulator.links[0].mass = -3.0
    with pytest.raises(SceneError, match="mass"):
        save_scene(scene, tmp_path / "out.json")
    assert not (tmp_path / "out.json").exists()
