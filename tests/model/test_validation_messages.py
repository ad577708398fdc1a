"""Every message of the validator has a stable code, arguments, and an English template that
gives the message word for word as the validator has always written it (the command line and
the tests read ``Finding.problem``)."""
from __future__ import annotations

import re

import pytest

from raums_gui.model.components import (
    DH, Drive, EnvironmentObject, Inertia, Joint, Limits, Link, Load, Manipulator, Motion, Pose, Scene, Shape,
    Simulation, TorqueInput,
)
from raums_gui.model.validation import validate_scene
from raums_gui.model.validation_messages import MESSAGES, fill


def valid_scene() -> Scene:
    """Two links, an obstacle, a load, a motion and a simulation, without any finding."""
    def link(name):
        return Link(name=name, joint=Joint("revolute", dh=DH(a=0.5), limits=Limits(-3.0, 3.0, 2.0, 40.0)),
                    mass=2.0, com=(-0.25, 0.0, 0.0), inertia=Inertia(0.01, 0.05, 0.05),
                    shapes=[Shape("box", size=(0.5, 0.1, 0.1))], drive=Drive(gear_ratio=50.0))

    return Scene(
        manipulator=Manipulator(links=[link("upper"), link("fore")]),
        environment=[EnvironmentObject("table", Shape("sphere", radius=0.2), Pose((1.0, 0.0, 0.0)))],
        loads=[Load("payload", "force", "fore", (0.0, 0.0, -5.0))],
        motion=Motion(type="quintic", duration=1.0, dt=0.01, start=[0.0, 0.0], goal=[1.0, 1.0]),
        simulation=Simulation(duration=0.5, dt=0.01, torques=TorqueInput(type="zero")),
    )


def _links(s):
    return s.manipulator.links


def _set(obj_of, attr, value):
    return lambda s: setattr(obj_of(s), attr, value)


# code -> (how to break the valid scene, the place, the message as the validator writes it)
CASES = {
    "not-a-number": (_set(lambda s: _links(s)[0], "mass", "heavy"), "manipulator.links[0].mass",
                     "expected a number, got 'heavy'"),
    "not-finite": (_set(lambda s: _links(s)[0], "mass", float("inf")), "manipulator.links[0].mass",
                   "must be finite, got inf"),
    "beyond-length-bound": (_set(lambda s: _links(s)[0].joint.dh, "a", 2e6), "manipulator.links[0].joint.dh.a",
                            "2e+06 is beyond the bound of ±1e+06 for sizes, positions and joint values"),
    "beyond-value-bound": (_set(lambda s: _links(s)[0], "mass", 5e12), "manipulator.links[0].mass",
                           "5e+12 is beyond the bound of ±1e+12 for numbers"),
    "not-positive": (_set(lambda s: s.motion, "duration", 0.0), "motion.duration", "must be positive, got 0.0"),
    "negative": (_set(lambda s: _links(s)[0], "mass", -1.5), "manipulator.links[0].mass",
                 "must not be negative, got -1.5"),
    "zero": (_set(lambda s: _links(s)[0].drive, "gear_ratio", 0.0), "manipulator.links[0].drive.gear_ratio",
             "must not be zero"),
    "wrong-length": (_set(lambda s: s, "gravity", (0.0, -9.81)), "gravity", "expected 3 numbers, got (0.0, -9.81)"),
    "not-a-choice": (_set(lambda s: s.simulation, "integrator", "leapfrog"), "simulation.integrator",
                     "must be one of 'euler', 'semi-implicit-euler', 'rk4', got 'leapfrog'"),
    "too-many-samples": (_set(lambda s: s.motion, "dt", 1e-7), "motion.dt",
                         "a step of 1e-07 s over 1 s asks for 10,000,001 samples; the limit is 5,000,000 "
                         "(raise the step or shorten the duration)"),
    "box-size": (_set(lambda s: _links(s)[0].shapes[0], "size", (0.5, 0.1)), "manipulator.links[0].shapes[0].size",
                 "a box needs size [lx, ly, lz], got (0.5, 0.1)"),
    "mesh-no-file": (lambda s: setattr(s.environment[0], "shape", Shape("mesh")), "environment[0].shape.file",
                     "a mesh needs a file"),
    "mesh-not-found": (None, "environment[0].shape.file", None),  # the path depends on the folder: below
    "negative-moment": (_set(lambda s: _links(s)[0].inertia, "iyy", -0.5), "manipulator.links[0].inertia.iyy",
                        "a principal moment must not be negative, got -0.5"),
    "inertia-not-psd": (_set(lambda s: _links(s)[0].inertia, "ixy", 0.2), "manipulator.links[0].inertia",
                        "the inertia tensor is not positive semi-definite (eigenvalues "
                        "[-0.170997512422, 0.05, 0.230997512422])"),
    "triangle-inequality": (_set(lambda s: _links(s)[0].inertia, "ixx", 0.2), "manipulator.links[0].inertia",
                            "ixx = 0.2 exceeds the sum of the other two principal moments (triangle inequality): "
                            "no real body has it, lumped published models do"),
    "link-no-name": (_set(lambda s: _links(s)[0], "name", ""), "manipulator.links[0].name",
                     "a link needs a non-empty name"),
    "dh-and-origin": (_set(lambda s: _links(s)[0].joint, "axis", (0.0, 0.0, 1.0)), "manipulator.links[0].joint",
                      "give either 'dh' or 'origin'/'axis', not both"),
    "no-axis": (_set(lambda s: _links(s)[0].joint, "dh", None), "manipulator.links[0].joint.axis",
                "a joint without 'dh' needs an 'axis'"),
    "zero-axis": (lambda s: setattr(_links(s)[0], "joint", Joint("revolute", dh=None, axis=(0.0, 0.0, 0.0))),
                  "manipulator.links[0].joint.axis", "the axis must not be the zero vector"),
    "limits-reversed": (_set(lambda s: _links(s)[0].joint.limits, "lower", 3.5), "manipulator.links[0].joint.limits",
                        "lower (3.5) is above upper (3.0)"),
    "coulomb-pair": (_set(lambda s: _links(s)[0].drive, "coulomb_friction", (0.1, 0.2, 0.3)),
                     "manipulator.links[0].drive.coulomb_friction",
                     "expected a number c or a pair [c_pos, c_neg] (the magnitudes while q̇ > 0 and while q̇ < 0), "
                     "got 3 numbers"),
    "missing-joint-values": (_set(lambda s: s.motion, "goal", None), "motion.goal", "missing: expected 2 joint values"),
    "step-over-duration": (_set(lambda s: s.motion, "dt", 2.0), "motion.dt",
                           "the step (2.0 s) is longer than the duration (1.0 s)"),
    "too-few-points": (lambda s: setattr(s, "motion", Motion(type="via-points", dt=0.01, points=[(0.0, [0.0, 0.0])])),
                       "motion.points", "needs at least 2 points, got 1"),
    "times-not-increasing": (
        lambda s: setattr(s, "motion", Motion(type="via-points", dt=0.01,
                                              points=[(0.0, [0.0, 0.0]), (1.0, [1.0, 1.0]), (0.5, [0.0, 0.0])])),
        "motion.points[2].t", "times must increase (0.5 after 1.0)"),
    "too-few-times": (lambda s: setattr(s, "motion", Motion(type="table", t=[0.0], q=[[0.0, 0.0]])), "motion.t",
                      "needs at least 2 times, got 1"),
    "row-count": (lambda s: setattr(s, "motion", Motion(type="table", t=[0.0, 1.0], q=[[0.0, 0.0]])), "motion.q",
                  "expected 2 rows (one per time), got 1"),
    "negative-gains": (lambda s: setattr(s.simulation, "torques", TorqueInput(type="pd", kp=[10.0, -1.0],
                                                                            kd=[1.0, 1.0], target=[0.0, 0.0])),
                       "simulation.torques.kp", "gains must not be negative"),
    "no-links": (lambda s: (setattr(s.manipulator, "links", []), setattr(s, "loads", []), setattr(s, "motion", None),
                            setattr(s, "simulation", None)), "manipulator.links", "the manipulator has no links"),
    "duplicate-link": (_set(lambda s: _links(s)[1], "name", "upper"), "manipulator.links[1].name",
                       "duplicate link name 'upper' (also links[0])"),
    "object-no-name": (_set(lambda s: s.environment[0], "name", ""), "environment[0].name",
                       "an environment object needs a non-empty name"),
    "duplicate-object": (lambda s: s.environment.append(EnvironmentObject("table", Shape("sphere", radius=0.1))),
                         "environment[1].name", "duplicate object name 'table' (also environment[0])"),
    "object-named-like-link": (_set(lambda s: s.environment[0], "name", "fore"), "environment[0].name",
                               "'fore' is also the name of manipulator.links[1]: objects and links need different names"),
    "unknown-collision-name": (_set(lambda s: s.manipulator, "allowed_collisions", [("upper", "wall")]),
                               "manipulator.allowed_collisions[0][1]", "no link or environment object named 'wall'"),
    "object-pair": (_set(lambda s: s.manipulator, "allowed_collisions", [("table", "table")]),
                    "manipulator.allowed_collisions[0]",
                    "a pair needs at least one link (objects never collide with each other here)"),
    "unknown-load-link": (_set(lambda s: s.loads[0], "link", "hand"), "loads[0].link",
                          "no link named 'hand' (links: upper, fore)"),
    "unknown-load-link-no-links": (
        lambda s: (setattr(s.manipulator, "links", []), setattr(s, "motion", None), setattr(s, "simulation", None)),
        "loads[0].link", "no link named 'fore' (links: none)"),
    "colour-length": (_set(lambda s: s.environment[0].shape, "color", (1.0, 0.0, 0.0)), "environment[0].shape.color",
                      "a colour is [r, g, b, a], got [1.0, 0.0, 0.0]"),
    "colour-range": (_set(lambda s: s.environment[0].shape, "color", (1.0, 0.0, 2.0, 1.0)),
                     "environment[0].shape.color[2]", "must be within 0..1, got 2.0"),
    "load-ends-before-start": (lambda s: (setattr(s.loads[0], "start", 0.5), setattr(s.loads[0], "end", 0.2)),
                               "loads[0].end", "ends (0.2 s) before it starts (0.5 s)"),
}


def test_the_valid_scene_has_no_findings():
    assert validate_scene(valid_scene()) == []


@pytest.mark.parametrize("code", [c for c in CASES if c != "mesh-not-found"])
def test_every_code_gives_the_message_word_for_word(code):
    breaks, place, expected = CASES[code]
    scene = valid_scene()
    breaks(scene)
    found = [f for f in validate_scene(scene) if f.code == code]
    assert found, [(f.code, f.place, f.problem) for f in validate_scene(scene)]
    f = found[0]
    assert (f.place, f.problem) == (place, expected)
    assert fill(MESSAGES[code], f.args) == expected
    assert all(isinstance(a, str) for a in f.args)


def test_mesh_not_found_names_the_path(tmp_path):
    scene = valid_scene()
    scene.source_path = str(tmp_path / "arm.json")
    scene.environment[0].shape = Shape("mesh", file="parts/gone.stl")
    (f,) = [f for f in validate_scene(scene) if f.code == "mesh-not-found"]
    assert f.place == "environment[0].shape.file"
    assert f.problem == f"mesh file not found: {tmp_path / 'parts' / 'gone.stl'}"
    assert f.args == (str(tmp_path / "parts" / "gone.stl"),)


def test_every_message_has_a_case_and_numbered_placeholders():
    assert set(CASES) == set(MESSAGES)
    for code, template in MESSAGES.items():
        numbers = sorted({int(k) for k in re.findall(r"%(\d)", template)})
        assert numbers == list(range(1, len(numbers) + 1)), code


def test_fill_replaces_in_one_pass():
    assert fill("%1 then %2", ("a %2", "b")) == "a %2 then b"


def test_a_note_is_its_english_text_and_keeps_its_code_through_pickling():
    import pickle

    from raums_gui.model.validation_messages import RUN, Note

    note = Note("run-contact", "link2", "wall", "0.86")
    assert note == "contact link2 – wall first at t = 0.86 s" and note.code == "run-contact"
    assert note.params == ("link2", "wall", "0.86") and "run-contact" in RUN
    back = pickle.loads(pickle.dumps(note))
    assert back == note and back.code == note.code and back.params == note.params
    assert "; ".join([note, Note("run-no-geometry")]).startswith("contact link2")
