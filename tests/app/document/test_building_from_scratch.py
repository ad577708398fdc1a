"""Building an arm from scratch in the application: File ▸ New, links added in the tree, DH
lengths typed in the property editor, Save As. The new links' collision geometry follows their
DH parameters (they have no shapes until the user gives them some); the scene takes its file's
name on its first save."""
from __future__ import annotations

import json

from PySide6.QtCore import Qt

from raums_gui.io import load_scene
from raums_gui.model import edits
from raums_gui.model.components import Pose
from raums_gui.problems.contacts import collision_report


def type_into(qtbot, field, text: str):
    field.setFocus()
    field.selectAll()
    field.clear()
    qtbot.keyClicks(field, text)
    qtbot.keyClick(field, Qt.Key.Key_Return)


def new_arm(window, links: int):
    assert window.files.new_file()
    doc = window.document
    for _ in range(links - 1):
        doc.select(doc.scene.manipulator.links[-1])
        window.tree_panel.add_link()
    return doc


def set_a(window, qtbot, index: int, a: str):
    doc = window.document
    doc.select(doc.scene.manipulator.links[index])
    type_into(qtbot, window.property_editor.field("joint_dh_a"), a)


def test_a_new_links_collision_geometry_follows_its_dh_length(make_window, qtbot):
    window = make_window(None)
    doc = new_arm(window, 1)
    assert doc.scene.manipulator.links[0].shapes == []  # derived from the joint, not a fixed box
    ball = window.tree_panel.add_object("sphere")
    assert not doc.apply_edit([edits.AttrChange(ball, "pose", Pose((0.6, 0.0, 0.0)))], "place")
    assert not doc.apply_edit([edits.AttrChange(ball.shape, "radius", 0.05)], "size")
    assert collision_report(doc.scene).first_contacts == []  # a = 0.3 m: the ball is out of reach
    set_a(window, qtbot, 0, "1.5")  # now the ball is midway along the link (a fixed 0.3 m box would end at 1.2 m)
    assert doc.scene.manipulator.links[0].joint.dh.a == 1.5
    contacts = collision_report(doc.scene).first_contacts
    assert [(c["link"], c["object"]) for c in contacts] == [("link1", ball.name)]
    doc.undo_stack.undo()  # back to 0.3 m: out of reach again
    assert collision_report(doc.scene).first_contacts == []


def test_shapes_the_user_gave_stay_as_they_are(window, qtbot):
    """A link that lists its shapes (every scene file written before, the test arm here) keeps
    them when its DH length changes."""
    doc = window.document
    link = doc.scene.manipulator.links[0]
    before = [(s.type, s.size, s.origin) for s in link.shapes]
    set_a(window, qtbot, 0, "0.9")
    assert link.joint.dh.a == 0.9 and [(s.type, s.size, s.origin) for s in link.shapes] == before


def test_a_new_scene_takes_its_files_name_on_save_as(make_window, fake_dialogs, tmp_path, qtbot):
    window = make_window(None)
    doc = new_arm(window, 3)
    for i in range(3):
        set_a(window, qtbot, i, "0.4")
    path = tmp_path / "planar3.json"
    fake_dialogs.save_scene_path = str(path)
    window.actionSaveAs.trigger()
    assert doc.path == str(path) and not doc.dirty
    assert doc.scene.name == "planar3" and load_scene(path).name == "planar3"
    assert "planar3.json[*]" in window.windowTitle() and "Untitled" not in window.windowTitle()
    # a scene that has a name keeps it under any file name
    fake_dialogs.save_scene_path = str(tmp_path / "other.json")
    window.actionSaveAs.trigger()
    assert json.loads((tmp_path / "other.json").read_text())["name"] == "planar3"
