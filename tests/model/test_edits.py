"""The changes and edit builders of raums_gui.model.edits, without Qt: apply / undo, no-ops,
carrying a change over to a deep copy, and the builders' consistency rules."""
import copy
import math

import numpy as np
import pytest

from raums_gui.model import edits
from raums_gui.model.components import (
    DH, Inertia, Joint, Link, Load, Manipulator, Motion, Scene, Simulation, TorqueInput,
)
from raums_gui.model.edits import AttrChange, Binding, InputBinding, ListChange, input_changes


def arm(n=3) -> Scene:
    links = [Link(name=f"l{i + 1}", joint=Joint(dh=DH(a=0.3)), mass=1.0, inertia=Inertia(0.01, 0.01, 0.01))
             for i in range(n)]
    return Scene(
        manipulator=Manipulator(links=links),
        loads=[Load("push", "force", "l2", (0.0, 0.0, -5.0))],
        motion=Motion(type="quintic", duration=2.0, dt=0.01, start=[0.1, 0.2, 0.3], goal=[1.0, 2.0, 3.0]),
        simulation=Simulation(initial_q=[0.1, 0.2, 0.3], initial_qd=[0.0, 0.0, 0.0],
                              torques=TorqueInput(type="pd", kp=[1.0, 2.0, 3.0], kd=[4.0, 5.0, 6.0],
                                                  target=[7.0, 8.0, 9.0])),
    )


def apply_all(changes, forward=True):
    for c in (changes if forward else reversed(changes)):
        c.apply(forward)


# --------------------------------------------------------------------------- changes


def test_attr_change_applies_and_undoes():
    link = arm().manipulator.links[0]
    c = AttrChange(link, "mass", 2.5)
    assert c.old == 1.0 and not c.is_noop()
    c.apply(True)
    assert link.mass == 2.5
    c.apply(False)
    assert link.mass == 1.0


def test_attr_change_noop_needs_the_same_value_and_type():
    link = arm().manipulator.links[0]
    assert AttrChange(link, "mass", 1.0).is_noop()
    assert not AttrChange(link, "mass", 1).is_noop()  # 1 is written differently from 1.0
    assert not AttrChange(link, "mass", 1.5).is_noop()
    link.com = np.zeros(3)
    assert not AttrChange(link, "com", np.zeros(3)).is_noop()  # arrays: never taken for a no-op


def test_attr_change_mapped_acts_on_the_copy_only():
    scene = arm()
    link = scene.manipulator.links[1]
    c = AttrChange(link, "mass", 7.0)
    memo: dict = {}
    trial = copy.deepcopy(scene, memo)
    m = c.mapped(memo)
    m.apply(True)
    assert trial.manipulator.links[1].mass == 7.0
    assert link.mass == 1.0  # the original is untouched
    m.apply(False)
    assert trial.manipulator.links[1].mass == 1.0
    assert m.key() != c.key()  # a change of another object


def test_list_change_keeps_the_list_object():
    scene = arm()
    links = scene.manipulator.links
    a, b, c = links
    change = ListChange(links, [c, a])
    assert not change.is_noop()
    change.apply(True)
    assert scene.manipulator.links is links and links == [c, a]
    change.apply(False)
    assert links[0] is a and links[1] is b and links[2] is c
    assert ListChange(links, list(links)).is_noop()
    assert not ListChange(links, [a, copy.deepcopy(b), c]).is_noop()  # equal is not the same item


def test_list_change_mapped():
    scene = arm()
    memo: dict = {}
    trial = copy.deepcopy(scene, memo)
    change = ListChange(scene.manipulator.links, scene.manipulator.links[:1]).mapped(memo)
    change.apply(True)
    assert [l.name for l in trial.manipulator.links] == ["l1"]
    assert len(scene.manipulator.links) == 3


def test_binding_sets_one_entry_of_a_vector_and_keeps_its_type():
    link = arm().manipulator.links[0]
    link.com = (0.0, 0.0, 0.0)
    (c,) = Binding(link, "com", 1).changes(0.5)
    c.apply(True)
    assert link.com == (0.0, 0.5, 0.0)
    assert Binding(link, "com", 1).get() == 0.5
    assert Binding(link, "com", 1, tag="a").key() != Binding(link, "com", 1, tag="b").key()


# --------------------------------------------------------------------------- motion and simulation


def test_input_changes_of_an_existing_motion_and_simulation():
    scene = arm()
    m = scene.motion
    (c,) = input_changes(scene, "motion", "duration", 3.0)
    assert c.obj is m and c.new == 3.0
    (c,) = input_changes(scene, "torques", "kp", [9.0, 9.0, 9.0])
    assert c.obj is scene.simulation.torques


def test_a_scene_without_motion_gets_one_holding_the_value():
    scene = arm()
    scene.motion = None
    changes = input_changes(scene, "motion", "dt", 0.002)
    apply_all(changes)
    assert scene.motion == Motion(type="quintic", duration=1.0, dt=0.002, start=[0.0] * 3, goal=[0.0] * 3)
    apply_all(changes, False)
    assert scene.motion is None


def test_a_scene_without_simulation_gets_one():
    scene = arm()
    scene.simulation = None
    apply_all(input_changes(scene, "torques", "type", "constant"))
    assert scene.simulation.torques.type == "constant" and scene.simulation.torques.tau == [0.0] * 3
    scene.simulation = None
    apply_all(input_changes(scene, "simulation", "dt", 0.005))
    assert scene.simulation.dt == 0.005 and scene.simulation.duration == Simulation().duration


def test_motion_type_conversion_keeps_the_ends():
    scene = arm()
    apply_all(input_changes(scene, "motion", "type", "via-points"))
    m = scene.motion
    assert m.type == "via-points" and m.points == [(0.0, [0.1, 0.2, 0.3]), (2.0, [1.0, 2.0, 3.0])]
    apply_all(input_changes(scene, "motion", "type", "table"))
    assert scene.motion.t == [0.0, 2.0] and scene.motion.q == [[0.1, 0.2, 0.3], [1.0, 2.0, 3.0]]
    # back to point-to-point from a table only
    scene.motion = Motion(type="table", t=[0.0, 0.5, 4.0], q=[[0.0] * 3, [1.0] * 3, [2.0, 2.5, 3.0]])
    apply_all(input_changes(scene, "motion", "type", "trapezoidal"))
    m = scene.motion
    assert (m.type, m.start, m.goal, m.duration, m.dt) == ("trapezoidal", [0.0] * 3, [2.0, 2.5, 3.0], 4.0, 0.01)


def test_torque_type_fills_in_its_vectors_without_losing_good_ones():
    scene = arm()
    old = scene.simulation.torques
    (c,) = input_changes(scene, "torques", "type", "constant")
    c.apply(True)
    tq = scene.simulation.torques
    assert tq is not old and tq.type == "constant" and tq.tau == [0.0] * 3
    assert old.type == "pd"  # the old torques are kept for the undo
    c.apply(False)
    assert scene.simulation.torques is old
    scene.simulation.torques = TorqueInput(type="zero", kp=[5.0, 5.0, 5.0], kd=[1.0])
    apply_all(input_changes(scene, "torques", "type", "pd"))
    tq = scene.simulation.torques
    assert tq.kp == [5.0] * 3 and tq.kd == [20.0] * 3 and tq.target == [0.0] * 3


def test_input_binding_follows_the_scene_it_is_given():
    scenes = [arm()]
    b = InputBinding(lambda: scenes[0], "motion", "duration")
    assert b.get() == 2.0 and b.owner is scenes[0].motion
    scenes[0] = arm()
    scenes[0].motion = None
    assert b.owner is None and b.get() == 1.0  # what a new motion would hold
    assert InputBinding(lambda: scenes[0], "torques", "type").key() == ("input", "torques", "type")
    with pytest.raises(ValueError):
        InputBinding(lambda: scenes[0], "drive", "x")


# --------------------------------------------------------------------------- structural edits


def test_add_link_reindexes_the_per_joint_vectors_and_undoes():
    scene = arm()
    before = copy.deepcopy(scene)
    edit = edits.add_link(scene, 1)
    apply_all(edit.changes)
    assert [l.name for l in scene.manipulator.links] == ["l1", "link4", "l2", "l3"]
    assert edit.select is scene.manipulator.links[1] and edit.text == "Add link 'link4'"
    assert scene.motion.goal == [1.0, 0.0, 2.0, 3.0]
    assert scene.simulation.torques.kp == [1.0, 0.0, 2.0, 3.0]
    apply_all(edit.changes, False)
    assert scene == before


def test_remove_link_takes_its_loads_and_its_joint_values():
    scene = arm()
    l2 = scene.manipulator.links[1]
    edit = edits.remove_link(scene, l2)
    apply_all(edit.changes)
    assert [l.name for l in scene.manipulator.links] == ["l1", "l3"] and scene.loads == []
    assert scene.motion.start == [0.1, 0.3] and scene.simulation.initial_q == [0.1, 0.3]
    assert edit.select is scene.manipulator.links[1] and "1 load(s)" in edit.text


def test_move_and_duplicate():
    scene = arm()
    first = scene.manipulator.links[0]
    assert edits.move_link(scene, first, -1) is None  # the first link cannot move up
    apply_all(edits.move_link(scene, first, +1).changes)
    assert [l.name for l in scene.manipulator.links] == ["l2", "l1", "l3"]
    assert scene.motion.goal == [2.0, 1.0, 3.0]
    edit = edits.duplicate_link(scene, first)
    apply_all(edit.changes)
    assert [l.name for l in scene.manipulator.links] == ["l2", "l1", "l1_2", "l3"]
    assert edit.select.name == "l1_2" and edit.select is not first
    assert scene.motion.goal == [2.0, 1.0, 1.0, 3.0]


def test_item_edits():
    scene = arm()
    obj = edits.default_object(scene, "sphere")
    apply_all(edits.add_item(scene.environment, obj, "Add").changes)
    dup = edits.duplicate_item(scene.environment, obj, "Dup", names=[o.name for o in scene.environment])
    apply_all(dup.changes)
    assert [o.name for o in scene.environment] == ["sphere", "sphere_2"]
    assert dup.select.pose.xyz[1] == pytest.approx(obj.pose.xyz[1] + 0.3)
    assert edits.move_item(scene.environment, obj, -1, "Up") is None
    apply_all(edits.move_item(scene.environment, obj, +1, "Down").changes)
    assert scene.environment[1] is obj
    rm = edits.remove_item(scene.environment, obj, "Remove")
    apply_all(rm.changes)
    assert [o.name for o in scene.environment] == ["sphere_2"] and rm.select is scene.environment[0]


def test_rename_carries_the_loads_along():
    scene = arm()
    apply_all(edits.rename_link_changes(scene, scene.manipulator.links[1], "elbow"))
    assert scene.manipulator.links[1].name == "elbow" and scene.loads[0].link == "elbow"


def test_defaults():
    scene = edits.new_scene()
    assert scene.manipulator.n == 1 and scene.manipulator.links[0].name == "link1"
    assert edits.unique_name("link1", ["link1", "link1_2"]) == "link1_3"
    assert edits.default_load(scene, "moment").link == "link1"
    I = edits.box_inertia(12.0, (1.0, 2.0, 3.0))
    assert (I.ixx, I.iyy, I.izz) == pytest.approx((13.0, 10.0, 5.0))
    assert edits.shape_half_height(edits.default_shape("capsule")) == pytest.approx(0.3)
    assert edits.default_link(scene).joint.dh.a == pytest.approx(0.3)
    assert math.isclose(edits.default_object(scene, "box").pose.xyz[2], 0.2)
