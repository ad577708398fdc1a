"""URDF <material> colours: read onto the visual shapes (inline or by a top-level name), kept
through merged fixed joints, saved in the scene file and loaded back; bad colours refused."""
from __future__ import annotations

import json

import pytest

from raums_gui.io import load_scene, save_scene
from raums_gui.io.urdf import import_urdf_with_report
from raums_gui.model import SceneError

COLOURED = """<?xml version="1.0"?>
<robot name="coloured">
  <material name="blue"><color rgba="0 0 0.8 1"/></material>
  <link name="base"><visual><geometry><box size="0.2 0.2 0.1"/></geometry><material name="blue"/></visual></link>
  <link name="arm">
    <inertial><mass value="1.0"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><cylinder radius="0.03" length="0.4"/></geometry>
      <material name="orange"><color rgba="1 0.42 0.04 1"/></material></visual>
    <visual><geometry><sphere radius="0.05"/></geometry><material name="blue"/></visual>
    <visual><geometry><sphere radius="0.02"/></geometry><material name="wood"><texture filename="wood.png"/></material></visual>
    <visual><geometry><sphere radius="0.01"/></geometry></visual>
  </link>
  <link name="flange"><visual><geometry><box size="0.05 0.05 0.01"/></geometry>
    <material name="bright"><color rgba="1.5 0.2 0.2 1"/></material></visual></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="2"/></joint>
  <joint name="fix" type="fixed"><parent link="arm"/><child link="flange"/><origin xyz="0 0 0.4"/></joint>
</robot>
"""


def imported(tmp_path):
    path = tmp_path / "coloured.urdf"
    path.write_text(COLOURED)
    return import_urdf_with_report(str(path))


def test_material_colours_are_read_onto_the_visual_shapes(tmp_path):
    scene, warnings = imported(tmp_path)
    arm = scene.manipulator.links[0]
    colours = [s.color for s in arm.visual_shapes]
    # inline, by the top-level name, a texture only, none; then the merged flange, clipped into 0..1
    assert colours == [(1.0, 0.42, 0.04, 1.0), (0.0, 0.0, 0.8, 1.0), None, None, (1.0, 0.2, 0.2, 1.0)]
    assert any("clipped" in w.problem for w in warnings)
    base = [s.color for o in scene.environment for s in [o.shape]]
    assert (0.0, 0.0, 0.8, 1.0) in base


def test_colours_survive_save_and_load(tmp_path):
    scene, _ = imported(tmp_path)
    path = tmp_path / "coloured.json"
    save_scene(scene, path)
    back = load_scene(path)
    assert [s.color for s in back.manipulator.links[0].visual_shapes] == \
        [s.color for s in scene.manipulator.links[0].visual_shapes]
    saved = json.loads(path.read_text())
    assert saved["manipulator"]["links"][0]["visual_shapes"][0]["color"] == [1.0, 0.42, 0.04, 1.0]
    assert "color" not in saved["manipulator"]["links"][0]["visual_shapes"][2]


@pytest.mark.parametrize("colour, message", [([1, 0, 0], "expected 4 numbers"), ([0, 0, 2, 1], "within 0..1"),
                                             ([0, -0.1, 0, 1], "must not be negative")])
def test_a_bad_colour_in_a_scene_file_is_refused_where_it_stands(tmp_path, colour, message):
    scene, _ = imported(tmp_path)
    path = tmp_path / "coloured.json"
    save_scene(scene, path)
    data = json.loads(path.read_text())
    data["manipulator"]["links"][0]["visual_shapes"][0]["color"] = colour
    path.write_text(json.dumps(data))
    with pytest.raises(SceneError, match=message) as info:
        load_scene(path)
    assert "links[0].visual_shapes[0].color" in str(info.value)


def test_colours_survive_urdf_export_and_import(tmp_path):
    from raums_gui.io.urdf import export_urdf

    scene, _ = imported(tmp_path)
    out = tmp_path / "exported.urdf"
    export_urdf(scene, out)
    back, _ = import_urdf_with_report(str(out))
    assert [s.color for s in back.manipulator.links[0].visual_shapes] == \
        [s.color for s in scene.manipulator.links[0].visual_shapes]
