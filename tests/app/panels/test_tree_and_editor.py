"""The component tree (model, selection, structural edits) and the property editor (edits
through its widgets, undo/redo, refusal of invalid values)."""
from __future__ import annotations

import math

import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QLineEdit

from raums_gui.io import scene_to_dict


def tree(window):
    return window.component_tree.tree_model


def editor_field(window, name):
    f = window.property_editor.field(name)
    assert f is not None, f"no field prop_{name}; have {sorted(window.property_editor.fields)}"
    return f


def select_link(window, index: int):
    """Select link ``index`` of the window's scene, as a click in the tree would; (document, link)."""
    doc = window.document
    link = doc.scene.manipulator.links[index]
    doc.select(link)
    return doc, link


def type_into(qtbot, field: QLineEdit, text: str):
    """Type like a user: select all, type, press Enter."""
    field.setFocus()
    field.selectAll()
    field.clear()
    qtbot.keyClicks(field, text)
    qtbot.keyClick(field, Qt.Key.Key_Return)


# --------------------------------------------------------------------------- model


def test_tree_model_passes_qtmodeltester(qtmodeltester, window):
    qtmodeltester.check(tree(window))


def test_tree_model_passes_qtmodeltester_after_structural_edits(qtmodeltester, window):
    doc = window.document
    panel = window.tree_panel
    doc.select(doc.scene.manipulator.links[0])
    panel.add_link()
    panel.add_object("sphere")
    panel.add_load("moment")
    doc.select(doc.scene.manipulator.links[1])
    panel.remove_selected()
    qtmodeltester.check(tree(window))
    doc.undo_stack.undo()
    doc.undo_stack.undo()
    qtmodeltester.check(tree(window))


def test_tree_shows_manipulator_environment_loads(window):
    m = tree(window)
    top = [m.kind(m.index(r, 0)) for r in range(m.rowCount())]
    assert top == ["scene", "manipulator", "environment", "loads"]
    man = m.index(1, 0)
    assert m.rowCount(man) == 3
    names = [m.data(m.index(r, 0, man)) for r in range(3)]
    assert names == ["upper", "fore", "hand"]
    link0 = m.index(0, 0, man)
    kinds = [m.kind(m.index(r, 0, link0)) for r in range(m.rowCount(link0))]
    assert kinds == ["joint", "shape", "drive"]
    env = m.index(2, 0)
    assert m.data(m.index(0, 0, env)) == "table"
    loads = m.index(3, 0)
    assert m.data(m.index(0, 0, loads)) == "payload"
    assert "force" in m.data(m.index(0, 1, loads))


def test_selecting_a_tree_item_selects_the_component(window):
    m = tree(window)
    view = window.component_tree
    link = window.document.scene.manipulator.links[1]
    view.setCurrentIndex(m.index_of(link))
    assert window.document.selection is link
    assert window.property_editor.component is link
    # and the other way: the document's selection selects the row
    obj = window.document.scene.environment[0]
    window.document.select(obj)
    assert m.component(view.currentIndex()) is obj


def test_tree_names_follow_edits(window, qtbot):
    _, link = select_link(window, 0)
    type_into(qtbot, editor_field(window, "name"), "shoulder")
    m = tree(window)
    assert m.data(m.index_of(link)) == "shoulder"


# --------------------------------------------------------------------------- property editor


def test_edit_mass_through_the_editor_then_undo_and_redo(window, qtbot):
    doc, link = select_link(window, 1)
    field = editor_field(window, "mass")
    assert field.text() == "2.5"
    type_into(qtbot, field, "3.75")
    assert link.mass == 3.75
    assert doc.dirty and window.isWindowModified()
    window.actionUndo.trigger()
    assert link.mass == 2.5
    assert field.text() == "2.5"
    assert not doc.dirty
    window.actionRedo.trigger()
    assert link.mass == 3.75
    assert field.text() == "3.75"


def test_vector_component_and_angles_in_degrees(window, qtbot):
    _, link = select_link(window, 0)
    alpha = editor_field(window, "joint_dh_alpha")
    assert alpha.text() == "90"  # pi/2 shown in degrees
    type_into(qtbot, alpha, "45")
    assert link.joint.dh.alpha == pytest.approx(math.pi / 4)
    type_into(qtbot, editor_field(window, "com_1"), "0.02")
    assert link.com == pytest.approx((-0.25, 0.02, 0.0))
    assert isinstance(link.com, tuple)
    window.actionDegrees.setChecked(False)
    assert editor_field(window, "joint_dh_alpha").text() == format(math.pi / 4, ".10g")
    window.actionDegrees.setChecked(True)


def test_expressions_are_accepted(window, qtbot):
    _, link = select_link(window, 0)
    type_into(qtbot, editor_field(window, "inertia_ixx"), "0.5*0.1**2/12")
    assert link.inertia.ixx == pytest.approx(0.5 * 0.01 / 12)


@pytest.mark.parametrize(
    "name, text, message",
    [
        ("mass", "-1", "must not be negative"),
        ("mass", "abc", "expected a number"),
        ("inertia_ixy", "10", "not positive semi-definite"),
        ("joint_limits_lower", "200", "is above upper"),
        ("drive_gear_ratio", "0", "must not be zero"),
        ("name", "fore", "duplicate link name"),
    ],
)
def test_invalid_value_is_refused_with_the_validators_message(window, qtbot, name, text, message):
    doc, link = select_link(window, 0)
    before = scene_to_dict(doc.scene)
    count = doc.undo_stack.count()
    field = editor_field(window, name)
    type_into(qtbot, field, text)
    assert scene_to_dict(doc.scene) == before  # the scene stays unchanged
    assert doc.undo_stack.count() == count
    assert not doc.dirty
    assert message in field.error_text
    assert field.property("invalid") is True
    assert field.row.error_label.isVisibleTo(window.property_editor)
    assert message in field.row.error_label.text()
    assert message in window.statusBar().currentMessage()
    # Esc puts the scene's value back
    qtbot.keyClick(field, Qt.Key.Key_Escape)
    assert field.error_text is None
    assert not field.row.error_label.isVisibleTo(window.property_editor)


def test_refused_then_corrected_value_is_taken(window, qtbot):
    _, link = select_link(window, 0)
    field = editor_field(window, "mass")
    type_into(qtbot, field, "-3")
    assert field.error_text
    type_into(qtbot, field, "3")
    assert link.mass == 3.0
    assert field.error_text is None


def test_consecutive_edits_of_one_field_merge_into_one_undo_step(window, qtbot):
    doc, link = select_link(window, 0)
    field = editor_field(window, "mass")
    type_into(qtbot, field, "5")
    type_into(qtbot, field, "6")
    assert doc.undo_stack.count() == 1
    type_into(qtbot, editor_field(window, "com_2"), "0.1")
    assert doc.undo_stack.count() == 2
    doc.undo_stack.undo()
    doc.undo_stack.undo()
    assert link.mass == 4.0 and link.com[2] == 0.0


def test_coulomb_friction_number_or_pair_with_undo(window, qtbot):
    """One magnitude, or one per direction of motion: the choice converts (c -> (c, c), a pair ->
    its mean), each side is edited and validated on its own, and every step undoes."""
    doc = window.document
    drive = doc.scene.manipulator.links[0].drive
    doc.select(drive)
    type_into(qtbot, editor_field(window, "coulomb_friction"), "1.5")
    assert drive.coulomb_friction == 1.5
    assert editor_field(window, "coulomb_kind").choose("asymmetric")
    assert drive.coulomb_friction == (1.5, 1.5)
    assert window.property_editor.field("coulomb_friction") is None
    type_into(qtbot, editor_field(window, "coulomb_friction_1"), "0.4")
    assert drive.coulomb_friction == (1.5, 0.4)
    negative = editor_field(window, "coulomb_friction_0")
    type_into(qtbot, negative, "-1")
    assert "must not be negative" in negative.error_text and drive.coulomb_friction == (1.5, 0.4)
    assert scene_to_dict(doc.scene)["manipulator"]["links"][0]["drive"]["coulomb_friction"] == [1.5, 0.4]
    doc.undo_stack.undo()
    assert drive.coulomb_friction == (1.5, 1.5)
    doc.undo_stack.undo()
    assert drive.coulomb_friction == 1.5 and editor_field(window, "coulomb_friction").text() == "1.5"
    assert editor_field(window, "coulomb_kind").currentData() == "symmetric"
    doc.undo_stack.redo()
    doc.undo_stack.redo()
    assert drive.coulomb_friction == (1.5, 0.4) and editor_field(window, "coulomb_friction_1").text() == "0.4"
    assert editor_field(window, "coulomb_kind").choose("symmetric")
    assert drive.coulomb_friction == pytest.approx(0.95) and not drive.coulomb_asymmetric
    # the link's page shows the drive's fields too
    doc.select(doc.scene.manipulator.links[0])
    assert editor_field(window, "drive_coulomb_friction").text() == "0.95"


def test_rename_link_renames_its_loads_and_undo(window, qtbot):
    doc = window.document
    hand = doc.scene.manipulator.links[2]
    doc.select(hand)
    type_into(qtbot, editor_field(window, "name"), "gripper")
    assert hand.name == "gripper"
    assert doc.scene.loads[0].link == "gripper"
    assert not doc.errors()
    window.actionUndo.trigger()
    assert hand.name == "hand" and doc.scene.loads[0].link == "hand"


def test_joint_type_and_representation(window):
    doc, link = select_link(window, 1)
    editor = window.property_editor
    assert editor.field("joint_type").choose("prismatic")
    assert link.joint.type == "prismatic"
    assert editor.field("joint_limits_lower").text() == format(-math.pi, ".10g")  # metres now
    assert editor.field("joint_kind").choose("origin")
    assert link.joint.dh is None and link.joint.axis == (0.0, 0.0, 1.0)
    assert editor.field("joint_axis_2") is not None
    doc.undo_stack.undo()
    doc.undo_stack.undo()
    assert link.joint.type == "revolute" and link.joint.dh is not None


def test_modified_dh_converts_exactly_to_origin_axis(make_window, tmp_path, scene):
    import numpy as np

    from raums_gui.io import save_scene
    from raums_gui.model import compile_manipulator
    from raums_gui.kinematics import link_transforms

    scene.manipulator.dh_convention = "modified"
    path = tmp_path / "mod.json"
    save_scene(scene, path)
    w = make_window(path)
    doc = w.document
    q = np.array([0.3, -0.4, 0.5])
    before = link_transforms(compile_manipulator(doc.scene.manipulator), q)
    for link in doc.scene.manipulator.links:
        doc.select(link)
        assert w.property_editor.field("joint_kind").choose("origin")
    after = link_transforms(compile_manipulator(doc.scene.manipulator), q)
    assert np.allclose(before, after, atol=1e-12)


def test_shape_and_object_editing(window, qtbot):
    doc = window.document
    obj = doc.scene.environment[0]
    doc.select(obj)
    editor = window.property_editor
    type_into(qtbot, editor.field("pose_xyz_2"), "0.45")
    assert obj.pose.xyz[2] == 0.45
    assert editor.field("shape_type").choose("cylinder")
    assert obj.shape.type == "cylinder" and obj.shape.radius > 0 and obj.shape.size is None
    type_into(qtbot, editor.field("shape_radius"), "0")
    assert obj.shape.radius > 0  # refused: must be positive
    assert "must be positive" in editor.field("shape_radius").error_text
    doc.undo_stack.undo()
    assert obj.shape.type == "box" and obj.shape.size == (1.0, 0.6, 0.05)


def test_load_editing(window, qtbot):
    doc = window.document
    load = doc.scene.loads[0]
    doc.select(load)
    editor = window.property_editor
    assert editor.field("link").choose("fore")
    assert load.link == "fore"
    type_into(qtbot, editor.field("vector_0"), "5")
    assert load.vector == (5.0, 0.0, -20.0)
    type_into(qtbot, editor.field("start"), "0.5")
    type_into(qtbot, editor.field("end"), "0.2")
    assert load.end is None and "before it starts" in editor.field("end").error_text
    editor.field("end").setText("")
    editor.field("end").editingFinished.emit()
    assert load.end is None


def test_scene_and_manipulator_editing(window, qtbot):
    doc = window.document
    doc.select(doc.scene)
    type_into(qtbot, window.property_editor.field("gravity_2"), "-1.62")
    assert doc.scene.gravity == (0.0, 0.0, -1.62)
    doc.select(doc.scene.manipulator)
    type_into(qtbot, window.property_editor.field("base_rpy_2"), "90")
    assert doc.scene.manipulator.base.rpy[2] == pytest.approx(math.pi / 2)
    assert window.property_editor.field("dh_convention").choose("modified")
    assert doc.scene.manipulator.dh_convention == "modified"


def test_every_component_kind_has_an_editor(window):
    doc = window.document
    s = doc.scene
    link = s.manipulator.links[0]
    for comp in (s, s.manipulator, link, link.joint, link.drive, link.shapes[0], s.environment[0], s.loads[0],
                 s.environment, s.loads):
        doc.select(comp)
        ed = window.property_editor
        assert ed.component is comp
        assert ed.title.text()
        if comp not in (s.environment, s.loads):
            assert ed.fields, type(comp).__name__


# --------------------------------------------------------------------------- structural edits


def link_names(doc):
    return [l.name for l in doc.scene.manipulator.links]


def test_add_remove_duplicate_reorder_links_and_undo(window):
    doc = window.document
    panel = window.tree_panel
    original = scene_to_dict(doc.scene)
    m = doc.scene.motion

    doc.select(doc.scene.manipulator.links[0])
    new = panel.add_link()
    assert link_names(doc) == ["upper", new.name, "fore", "hand"]
    assert doc.selection is new
    assert m.start == [0.0, 0.0, 0.1, 0.2]  # joint vectors follow the links
    assert not doc.errors()

    panel.actionDuplicate.trigger()
    assert link_names(doc) == ["upper", new.name, f"{new.name}_2", "fore", "hand"]

    doc.select(doc.scene.manipulator.links[3])  # fore
    panel.actionMoveUp.trigger()
    assert link_names(doc) == ["upper", new.name, "fore", f"{new.name}_2", "hand"]
    assert m.goal == [1.0, 0.0, 1.1, 0.0, 1.2]
    panel.actionMoveDown.trigger()
    panel.actionMoveDown.trigger()
    assert link_names(doc)[-1] == "fore"
    assert not panel.actionMoveDown.isEnabled()

    doc.select(doc.scene.manipulator.links[0])
    panel.actionRemove.trigger()
    assert "upper" not in link_names(doc)
    assert len(m.start) == len(doc.scene.manipulator.links)
    assert not doc.errors()

    while doc.undo_stack.canUndo():
        window.actionUndo.trigger()
    assert scene_to_dict(doc.scene) == original
    while doc.undo_stack.canRedo():
        window.actionRedo.trigger()
    assert link_names(doc)[0] == new.name
    assert len(link_names(doc)) == 4


def test_removing_a_link_removes_the_loads_on_it(window):
    doc = window.document
    doc.select(doc.scene.manipulator.links[2])
    window.tree_panel.remove_selected()
    assert doc.scene.loads == []
    assert not doc.errors()
    doc.undo_stack.undo()
    assert [l.name for l in doc.scene.loads] == ["payload"]


def test_add_environment_objects_of_every_kind(window, fake_dialogs, tmp_path):
    doc = window.document
    panel = window.tree_panel
    mesh = tmp_path / "scenes" / "meshes" / "fixture.stl"
    mesh.parent.mkdir(parents=True)
    mesh.write_text("solid x\nendsolid x\n")
    fake_dialogs.mesh_path = str(mesh)
    for kind in ("box", "sphere", "cylinder", "capsule", "mesh"):
        panel.object_actions[kind].trigger()
    kinds = [o.shape.type for o in doc.scene.environment]
    assert kinds == ["box", "box", "sphere", "cylinder", "capsule", "mesh"]
    assert doc.scene.environment[-1].shape.file == "meshes/fixture.stl"  # relative to the scene file
    assert len({o.name for o in doc.scene.environment}) == 6
    assert not doc.errors()
    fake_dialogs.mesh_path = None  # a cancelled file dialog adds nothing
    panel.object_actions["mesh"].trigger()
    assert len(doc.scene.environment) == 6
    for _ in range(5):
        doc.undo_stack.undo()
    assert [o.name for o in doc.scene.environment] == ["table"]


def test_objects_and_loads_duplicate_remove_reorder(window):
    doc = window.document
    panel = window.tree_panel
    doc.select(doc.scene.environment[0])
    dup = panel.duplicate_selected()
    assert [o.name for o in doc.scene.environment] == ["table", "table_2"]
    assert doc.selection is dup
    panel.move_selected(-1)
    assert [o.name for o in doc.scene.environment] == ["table_2", "table"]
    panel.remove_selected()
    assert [o.name for o in doc.scene.environment] == ["table"]
    doc.select(doc.scene.manipulator.links[1])
    force = panel.add_load("force")
    moment = panel.add_load("moment")
    assert force.link == "fore" and moment.type == "moment"
    assert [l.name for l in doc.scene.loads] == ["payload", "force", "moment"]
    assert not doc.errors()


def test_shapes_of_links(window, fake_dialogs):
    doc = window.document
    panel = window.tree_panel
    link = doc.scene.manipulator.links[0]
    doc.select(link.joint)  # the joint's link is the target
    panel.shape_actions["sphere"].trigger()
    assert [s.type for s in link.shapes] == ["box", "sphere"]
    assert doc.selection is link.shapes[1]
    panel.actionMoveUp.trigger()
    assert [s.type for s in link.shapes] == ["sphere", "box"]
    panel.actionRemove.trigger()
    assert [s.type for s in link.shapes] == ["box"]


def test_context_menus(window):
    doc = window.document
    m = tree(window)
    panel = window.tree_panel
    link_menu = panel.context_menu_for(m.node_of(doc.scene.manipulator.links[0]))
    texts = [a.text().replace("&", "") for a in link_menu.actions()]
    for t in ("Add Link", "Duplicate", "Remove", "Move Up", "Move Down"):
        assert t in texts
    env_menu = panel.context_menu_for(m.node_of(doc.scene.environment))
    sub = [a.menu() for a in env_menu.actions() if a.menu()]
    assert sub and [a.text().replace("…", "") for a in sub[0].actions()] == ["Box", "Sphere", "Cylinder", "Capsule", "Mesh"]


def test_structure_actions_enabled_by_selection(window):
    doc = window.document
    panel = window.tree_panel
    doc.select(doc.scene.manipulator)
    assert not panel.actionRemove.isEnabled()
    doc.select(doc.scene.manipulator.links[0])
    assert panel.actionRemove.isEnabled() and not panel.actionMoveUp.isEnabled() and panel.actionMoveDown.isEnabled()


# --------------------------------------------------------------------------- URDF-style arms, visual shapes


def urdf_style(scene, links=None):
    """``scene`` with the joints of ``links`` (indices; all when None) given URDF-style (origin + axis)."""
    from raums_gui.model.components import Pose

    for i, link in enumerate(scene.manipulator.links):
        if links is None or i in links:
            link.joint.dh = None
            link.joint.origin = Pose((0.1 * i, 0.0, 0.2))
            link.joint.axis = (0.0, 0.0, 1.0)
    return scene


def test_manipulator_row_says_how_the_joints_are_given(window, scene):
    import copy

    doc, m = window.document, tree(window)
    assert m.data(m.index(1, 1)) == "3 joints · standard DH"
    cases = [(None, "modified", "3 joints · modified DH"),
             ({1}, "standard", "3 joints · mixed joints"),  # the convention is not all there is to say
             ({0, 1, 2}, "standard", "3 joints · URDF-style joints")]  # it was "standard DH" for an imported URDF
    for links, convention, text in cases:
        s = copy.deepcopy(scene)
        s.manipulator.dh_convention = convention
        doc.reset(urdf_style(s, links) if links else s)
        assert m.kind(m.index(1, 0)) == "manipulator" and m.data(m.index(1, 1)) == text


def test_visual_shapes_are_shown_and_editable(make_window, tmp_path, scene, qtbot):
    """An imported URDF link carries collision ``shapes`` and display-only ``visual_shapes``: both
    show under the link, each saying which it is; a visual shape edits, duplicates, moves and
    is removed like the others (undoable), and adding a shape still adds a collision shape."""
    from raums_gui.io import save_scene
    from raums_gui.model.components import Shape

    link0 = urdf_style(scene).manipulator.links[0]
    link0.visual_shapes = [Shape("sphere", radius=0.05), Shape("cylinder", radius=0.02, length=0.3)]
    path = tmp_path / "visuals.json"
    save_scene(scene, path)
    w = make_window(path)
    doc, m, panel = w.document, tree(w), w.tree_panel
    link = doc.scene.manipulator.links[0]
    li = m.index_of(link)
    rows = [(m.kind(m.index(r, 0, li)), m.data(m.index(r, 0, li)), m.data(m.index(r, 1, li)))
            for r in range(m.rowCount(li))]
    assert rows == [("joint", "joint", "revolute · origin/axis"),
                    ("shape", "box", "collision · 0.5 × 0.08 × 0.08 m"),
                    ("shape", "sphere", "visual · r 0.05 m"),
                    ("shape", "cylinder", "visual · r 0.02, l 0.3 m"),
                    ("drive", "drive", "gear 50")]
    from raums_gui.app.panels.component_tree import PlaceRole

    sphere = link.visual_shapes[0]
    assert m.data(m.index_of(sphere), PlaceRole) == "manipulator.links[0].visual_shapes[0]"
    # a link without visual shapes: its shapes are both, as before
    other = m.index_of(doc.scene.manipulator.links[1])
    assert m.data(m.index(1, 1, other)) == "0.4 × 0.08 × 0.08 m"
    # edit through the property editor, whose header names the link and the kind of shape
    doc.select(sphere)
    assert w.property_editor.title.full_text() == f"Sphere of {link.name}"
    assert w.property_editor.subtitle.full_text().startswith("Visual shape (display only)")
    type_into(qtbot, editor_field(w, "radius"), "0.07")
    assert sphere.radius == 0.07 and m.data(m.index_of(sphere), Qt.ItemDataRole.DisplayRole) == "sphere"
    assert m.data(m.index_of(sphere, 1)) == "visual · r 0.07 m"
    doc.undo_stack.undo()
    assert sphere.radius == 0.05
    # duplicate, move, remove: in the visual list, the collision shapes untouched
    doc.select(sphere)
    panel.actionDuplicate.trigger()
    assert [s.type for s in link.visual_shapes] == ["sphere", "sphere", "cylinder"]
    doc.undo_stack.undo()
    doc.select(sphere)
    panel.actionMoveDown.trigger()
    assert [s.type for s in link.visual_shapes] == ["cylinder", "sphere"]
    panel.actionRemove.trigger()
    assert [s.type for s in link.visual_shapes] == ["cylinder"] and [s.type for s in link.shapes] == ["box"]
    assert "visual sphere" in doc.undo_stack.undoText()
    doc.undo_stack.undo()
    doc.undo_stack.undo()
    assert [s.type for s in link.visual_shapes] == ["sphere", "cylinder"]
    # adding a shape with a visual shape selected adds a collision shape to its link
    doc.select(link.visual_shapes[1])
    panel.shape_actions["box"].trigger()
    assert [s.type for s in link.shapes] == ["box", "box"] and len(link.visual_shapes) == 2
