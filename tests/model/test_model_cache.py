"""A manipulator given to the dynamics API is compiled once and reused while it is unchanged;
every kind of edit (through model/edits.py changes or by assignment) gives a fresh model."""
import numpy as np
import pytest

from arms import random_arm, random_state, scene_of
from raums_gui.dynamics import inverse_dynamics, mass_matrix
from raums_gui.model import edits
from raums_gui.model.components import DH, Drive, Inertia, Pose
from raums_gui.model.edits import AttrChange
from raums_gui.model.robot import as_model, compile_manipulator


def arm(seed=3, n=4):
    return random_arm(np.random.default_rng(seed), n, "standard")


def apply(changes, forward=True):
    for c in (changes if forward else reversed(changes)):
        c.apply(forward)


def assert_fresh(m, before):
    """as_model(m) is not ``before`` and equals a model compiled now, array by array."""
    model = as_model(m)
    assert model is not before
    fresh = compile_manipulator(m)
    for name in ("joint_type", "parent_T_joint", "body_T_link", "mass", "com", "inertia", "pseudo_inertia",
                 "gear_ratio", "rotor_inertia", "q_lower", "q_upper"):
        np.testing.assert_array_equal(getattr(model, name), getattr(fresh, name), err_msg=name)
    assert model.link_names == fresh.link_names
    return model


def test_an_unchanged_manipulator_is_compiled_once():
    m = arm()
    model = as_model(m)
    assert as_model(m) is model
    assert as_model(model) is model
    m2 = arm()  # equal content, another object: its own model
    assert as_model(m2) is not model


@pytest.mark.parametrize("edit", [
    lambda m: [AttrChange(m.links[1], "mass", m.links[1].mass + 1.0)],
    lambda m: [AttrChange(m.links[0].joint.dh, "a", 0.7)],
    lambda m: [AttrChange(m.links[2].joint, "dh", DH(d=0.2))],
    lambda m: [AttrChange(m.links[2].joint, "type", "prismatic")],
    lambda m: [AttrChange(m.links[3], "com", (0.1, 0.2, 0.3))],
    lambda m: [AttrChange(m.links[3].inertia, "izz", 0.5)],
    lambda m: [AttrChange(m.links[0], "drive", Drive(gear_ratio=50.0, rotor_inertia=1e-4))],
    lambda m: [AttrChange(m.links[1].drive, "rotor_inertia", 2e-4)],
    lambda m: [AttrChange(m.links[1].joint.limits, "upper", 1.0)],
    lambda m: [AttrChange(m.base, "xyz", (0.0, 0.0, 1.0))],
    lambda m: [AttrChange(m, "dh_convention", "modified")],
    lambda m: [AttrChange(m, "tool", Pose((0.0, 0.0, 0.1)))],
], ids=["mass", "dh-a", "dh-object", "joint-type", "com", "inertia", "drive-object", "rotor", "limit", "base",
        "convention", "tool"])
def test_every_attribute_change_and_its_undo_give_a_fresh_model(edit):
    m = arm()
    before = as_model(m)
    changes = edit(m)
    apply(changes)
    after = assert_fresh(m, before)
    apply(changes, forward=False)
    assert_fresh(m, after)


def test_structural_edits_give_a_fresh_model():
    scene = scene_of(arm())
    m = scene.manipulator
    model = as_model(m)
    for build in (lambda: edits.add_link(scene), lambda: edits.remove_link(scene, m.links[1]),
                  lambda: edits.move_link(scene, m.links[0], 1), lambda: edits.duplicate_link(scene, m.links[0])):
        edit = build()
        apply(edit.changes)
        model = assert_fresh(m, model)
        assert model.n == len(m.links)


def test_direct_assignment_and_list_mutation_give_a_fresh_model():
    m = arm()
    model = as_model(m)
    m.links[0].mass = 9.0
    model = assert_fresh(m, model)
    m.links[2].inertia.ixy = 0.001
    model = assert_fresh(m, model)
    m.links[1].joint.dh.theta = 0.3
    model = assert_fresh(m, model)
    m.links.append(arm(seed=4, n=1).links[0])
    model = assert_fresh(m, model)
    m.links[0] = arm(seed=5, n=1).links[0]
    model = assert_fresh(m, model)
    m.links.pop()
    assert_fresh(m, model)


def test_a_value_held_in_a_list_is_read_at_every_call():
    """A com given as a list can change in place, without an assignment: never served stale."""
    m = arm()
    m.links[1].com = [0.0, 0.1, 0.0]
    model = as_model(m)
    m.links[1].com[2] = 0.4
    assert_fresh(m, model)


def test_the_api_given_a_manipulator_follows_its_edits():
    m = arm()
    rng = np.random.default_rng(11)
    q, qd, qdd = random_state(rng, 4)
    for method in ("lagrange-euler", "newton-euler"):
        tau0 = inverse_dynamics(m, q, qd, qdd, method=method)
        m.links[3].mass += 2.0
        tau1 = inverse_dynamics(m, q, qd, qdd, method=method)
        assert not np.allclose(tau0, tau1)
        np.testing.assert_array_equal(tau1, inverse_dynamics(compile_manipulator(m), q, qd, qdd, method=method))
        m.links[2].inertia = Inertia(0.2, 0.3, 0.4)
        np.testing.assert_array_equal(mass_matrix(m, q, method=method), mass_matrix(compile_manipulator(m), q, method=method))
