"""A variant set on the parsed scene equals the parsed variant document, wherever it is used."""
import json
from pathlib import Path

import numpy as np
import pytest

from raums_gui.io import scene_from_dict
from raums_gui.studies.patch import can_patch, keeps_geometry, patched
from raums_gui.studies.spec import Entry, parse_path, variant_document
from scene_paths import number_paths

SCENES = sorted((Path(__file__).resolve().parents[2] / "scenes").glob("*.json"))


def _entry(path):
    return Entry(path, parse_path(path), "values", (0.0,))


def _check_every_number(doc, file):
    base = scene_from_dict(doc, file, validate=False)
    before = scene_from_dict(doc, file, validate=False)
    rng = np.random.default_rng(3)
    entries = [_entry(p) for p in number_paths(doc) if p != "version"]  # the format's version: no scene field
    assert entries and not can_patch(doc, base, [_entry("version")])
    for e in entries:
        assert can_patch(doc, base, [e]), e.path
        value = float(rng.uniform(-2.0, 5.0))
        expected = scene_from_dict(variant_document(doc, [e], [value]), file, validate=False)
        assert patched(base, [e], [value]) == expected, e.path
    for _ in range(20):  # several paths at once
        chosen = [entries[k] for k in rng.choice(len(entries), size=min(4, len(entries)), replace=False)]
        values = rng.uniform(-2.0, 5.0, len(chosen)).tolist()
        expected = scene_from_dict(variant_document(doc, chosen, values), file, validate=False)
        assert patched(base, chosen, values) == expected
    assert base == before  # the parsed scene itself is left as it was


@pytest.mark.parametrize("scene_file", SCENES, ids=lambda p: p.stem)
def test_every_number_of_a_scene_set_on_the_parsed_scene_equals_the_parsed_document(scene_file):
    _check_every_number(json.loads(scene_file.read_text()), str(scene_file))


def test_via_points_table_rows_and_torque_tables():
    doc = json.loads((SCENES[0].parent / "planar_2link.json").read_text())
    doc["motion"] = {"type": "via-points", "points": [{"t": 0, "q": [0, 0]}, {"t": 1.5, "q": [0.5, -0.25]}],
                     "t": [0, 1], "q": [[0, 0], [1, 2]], "dt": 0.01}
    doc["simulation"] = {"duration": 1, "dt": 0.01, "initial": {"q": [0.1, 0.2], "qd": [0, 0]},
                         "torques": {"type": "table", "t": [0, 1], "tau": [[1, 2], [3, 4]]}}
    _check_every_number(doc, None)


def test_paths_the_parser_reads_differently_are_parsed():
    doc = json.loads(SCENES[0].read_text())
    link = doc["manipulator"]["links"][0]
    link.update({"mass": 0.0, "x-note": {"weight": 1.0}})
    link.pop("com", None)
    link.pop("inertia", None)
    link.get("drive", {}).pop("velocity_limit", None)
    scene = scene_from_dict(doc, None, validate=False)
    # a mass set on a link that gives no com nor inertia: the parser then asks for them
    assert not can_patch(doc, scene, [_entry("manipulator.links[0].mass")])
    # an extension key (not read by the parser); a key the document does not hold
    assert not can_patch(doc, scene, [_entry("manipulator.links[0].x-note.weight")])
    assert not can_patch(doc, scene, [_entry("manipulator.links[0].drive.velocity_limit")])
    assert can_patch(doc, scene, [_entry("manipulator.links[1].mass")])


def test_geometry_free_paths():
    assert keeps_geometry([_entry("manipulator.links[2].mass"), _entry("motion.duration"),
                           _entry("manipulator.links[1].inertia.ixx"), _entry("manipulator.links[0].joint.limits.upper"),
                           _entry("simulation.torques.kp[1]"), _entry("gravity[2]"), _entry("loads[0].vector[1]")])
    for path in ("manipulator.links[2].joint.dh.a", "manipulator.links[1].shapes[0].radius", "environment[0].pose.xyz[0]",
                 "manipulator.base.xyz[2]", "manipulator.tool.rpy[0]"):
        assert not keeps_geometry([_entry(path)]), path
