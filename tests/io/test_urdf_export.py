"""URDF export (issue #5): import(export(scene)) has the same dynamics (1e-12), the file parses in
Pinocchio and Pinocchio's rnea/crba on it match ours (1e-10); DH (standard and modified),
URDF-style and mixed chains, base and tool poses, limits and drives, shapes and meshes."""
from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from raums_gui.dynamics import inverse_dynamics, mass_matrix
from raums_gui.io import load_scene, save_scene
from raums_gui.io.urdf import export_urdf, import_urdf, import_urdf_with_report, rebase_mesh_paths, urdf_text
from raums_gui.kinematics import link_transforms, tool_transform
from raums_gui.model import (
    DH, Drive, EnvironmentObject, Inertia, Joint, Limits, Link, Manipulator, Pose, Scene, SceneError, Shape,
)

DATA = os.path.join(os.path.dirname(__file__), "data", "urdf")
FEATURE_ARM = os.path.join(DATA, "feature_arm.urdf")
TETRA = os.path.normpath(os.path.join(DATA, "meshes", "tetra.stl"))

RTOL_ROUND_TRIP = 1e-12  # import(export(scene)) vs scene
RTOL_PINOCCHIO = 1e-10  # Pinocchio on the exported file vs ours
ATOL_POSE = 1e-12
GRAVITY = (0.3, 0.8, -9.6)
SEED = 5


def rel(a, b) -> float:
    a, b = np.asarray(a), np.asarray(b)
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1e-300))


def states(n, count=6, seed=SEED):
    rng = np.random.default_rng(seed)
    return rng.uniform(-1.5, 1.5, (count, n)), rng.uniform(-2, 2, (count, n)), rng.uniform(-3, 3, (count, n))


def inertia(rng, scale):
    A = rng.normal(size=(3, 3))
    R, _ = np.linalg.qr(A)
    d = rng.uniform(0.3, 1.0, 3) * scale
    d[2] = min(d[2], d[0] + d[1])
    return Inertia.from_matrix(R @ np.diag(d) @ R.T)


def dh_arm(convention: str, seed=1) -> Scene:
    """A 6-joint DH arm (one prismatic joint, offsets everywhere), base and tool poses, drives."""
    rng = np.random.default_rng(seed)
    dh = [
        DH(a=0.0, alpha=-math.pi / 2, d=0.35, theta=0.1),
        DH(a=0.43, alpha=0.0, d=0.15, theta=-0.2),
        DH(a=0.02, alpha=math.pi / 2, d=0.0, theta=0.3),  # prismatic below
        DH(a=0.0, alpha=-math.pi / 2, d=0.43, theta=0.0),
        DH(a=0.1, alpha=math.pi / 2, d=0.0, theta=0.05),
        DH(a=0.0, alpha=0.0, d=0.06, theta=0.0),
    ]
    links = []
    for i, p in enumerate(dh):
        kind = "prismatic" if i == 2 else "revolute"
        limits = Limits(-2.5, 2.5, 3.0, 80.0) if i % 2 == 0 else Limits()
        links.append(Link(
            name=f"link{i + 1}",
            joint=Joint(type=kind, dh=p, limits=limits),
            mass=float(rng.uniform(0.5, 10)),
            com=tuple(rng.uniform(-0.1, 0.1, 3)),
            inertia=inertia(rng, 0.05),
            shapes=[Shape("box", size=(0.1, 0.05, 0.2), origin=Pose(tuple(rng.uniform(-0.1, 0.1, 3)), (0.1, 0.2, 0.3))),
                    Shape("capsule", radius=0.03, length=0.2, origin=Pose((0, 0, 0.1), (0.4, 0, 0)))],
            drive=Drive(gear_ratio=1.0, viscous_friction=0.2 * i, coulomb_friction=0.1 * i,
                        torque_limit=None if i % 2 == 0 else 40.0 + i, velocity_limit=None if i % 2 == 0 else 2.0),
        ))
    m = Manipulator(name=f"dh-{convention}", base=Pose((0.1, -0.2, 0.5), (0.05, -0.1, 0.7)), dh_convention=convention,
                    links=links, tool=Pose((0.0, 0.01, 0.12), (0.0, 0.3, -0.2)))
    return Scene(name=m.name, manipulator=m)


def mixed_arm() -> Scene:
    """Standard DH and URDF-style joints in one chain (and a non-unit axis)."""
    rng = np.random.default_rng(3)
    links = [
        Link("a", Joint("revolute", dh=DH(a=0.3, alpha=0.5, d=0.2, theta=0.1)), mass=2.0, com=(0.1, 0, 0), inertia=inertia(rng, 0.02)),
        Link("b", Joint("revolute", dh=None, origin=Pose((0.1, 0.2, 0.0), (0.3, 0.2, 0.1)), axis=(0.0, 2.0, 1.0)),
             mass=1.5, com=(0, 0.1, 0.02), inertia=inertia(rng, 0.02)),
        Link("c", Joint("prismatic", dh=None, origin=Pose((0.0, 0.0, 0.3)), axis=(1.0, 0.0, 0.0),
                        limits=Limits(None, 0.5)), mass=1.0, com=(0.05, 0, 0), inertia=inertia(rng, 0.01)),
        Link("d", Joint("revolute", dh=DH(a=0.2, alpha=-1.0, d=0.0, theta=0.0)), mass=0.7, com=(0, 0, 0.05),
             inertia=inertia(rng, 0.01)),
    ]
    m = Manipulator(name="mixed", links=links, tool=Pose((0, 0, 0.1)))
    return Scene(name="mixed", manipulator=m)


def assert_same_dynamics(a: Manipulator, b: Manipulator, rtol=RTOL_ROUND_TRIP):
    q, qd, qdd = states(a.n)
    assert rel(inverse_dynamics(b, q, qd, qdd, gravity=GRAVITY), inverse_dynamics(a, q, qd, qdd, gravity=GRAVITY)) < rtol
    assert rel(mass_matrix(b, q), mass_matrix(a, q)) < rtol
    np.testing.assert_allclose(tool_transform(b, q), tool_transform(a, q), rtol=0, atol=ATOL_POSE)


def pinocchio_errors(urdf_path, manipulator):
    pin = pytest.importorskip("pinocchio")
    model = pin.buildModelFromUrdf(str(urdf_path))
    assert model.nv == manipulator.n
    data = model.createData()
    model.gravity.linear = np.asarray(GRAVITY, dtype=float)
    q, qd, qdd = states(manipulator.n)
    tau = inverse_dynamics(manipulator, q, qd, qdd, gravity=GRAVITY)
    M = mass_matrix(manipulator, q)
    e_tau = e_M = 0.0
    for k in range(len(q)):
        qp = pin.integrate(model, pin.neutral(model), q[k])
        e_tau = max(e_tau, rel(tau[k], pin.rnea(model, data, qp, qd[k], qdd[k])))
        Mp = pin.crba(model, data, qp)
        e_M = max(e_M, rel(M[k], np.triu(Mp) + np.triu(Mp, 1).T))
    return e_tau, e_M


def world_shape_poses(manipulator, q):
    W = link_transforms(manipulator, q)
    return [W[i] @ s.origin.matrix() for i, l in enumerate(manipulator.links) for s in l.shapes]


# --------------------------------------------------------------------------- round trips


@pytest.mark.parametrize("make", [lambda: dh_arm("standard"), lambda: dh_arm("modified"), mixed_arm],
                         ids=["standard-dh", "modified-dh", "mixed"])
def test_round_trip_and_pinocchio(tmp_path, make):
    scene = make()
    out = tmp_path / "robot.urdf"
    warnings = export_urdf(scene, out)
    assert not any("gear" in str(w) for w in warnings)
    back, _ = import_urdf_with_report(out)
    assert [l.name for l in back.manipulator.links] == [l.name for l in scene.manipulator.links]
    assert_same_dynamics(scene.manipulator, back.manipulator)
    e_tau, e_M = pinocchio_errors(out, scene.manipulator)
    assert e_tau < RTOL_PINOCCHIO and e_M < RTOL_PINOCCHIO


def test_round_trip_keeps_limits_and_drives(tmp_path):
    scene = dh_arm("standard")
    export_urdf(scene, tmp_path / "r.urdf")
    back = import_urdf(tmp_path / "r.urdf")
    for a, b in zip(scene.manipulator.links, back.manipulator.links):
        la, lb = a.joint.limits, b.joint.limits
        assert (lb.lower, lb.upper) == (la.lower, la.upper)
        assert lb.effort == (la.effort if la.effort is not None else a.drive.torque_limit)
        assert lb.velocity == (la.velocity if la.velocity is not None else a.drive.velocity_limit)
        assert (b.drive.viscous_friction, b.drive.coulomb_friction) == (a.drive.viscous_friction, a.drive.coulomb_friction)
        assert b.joint.type == a.joint.type


def test_joint_kinds_in_the_file(tmp_path):
    scene = dh_arm("standard")
    root = ET.fromstring(urdf_text(scene, tmp_path / "r.urdf")[0])
    kinds = [j.get("type") for j in root.iter("joint")]
    # revolute with bounds, continuous without, prismatic, and the fixed tool joint
    assert kinds == ["revolute", "continuous", "prismatic", "continuous", "revolute", "continuous", "fixed"]
    # the prismatic joint had bounds; an unbounded prismatic gets the +-1e16 "no limit"
    mixed = ET.fromstring(urdf_text(mixed_arm(), tmp_path / "m.urdf")[0])
    (lim,) = [j.find("limit") for j in mixed.iter("joint") if j.get("type") == "prismatic"]
    assert float(lim.get("lower")) == -1e16 and float(lim.get("upper")) == 0.5


def test_urdf_style_numbers_are_written_as_given(tmp_path):
    """For URDF-style joints the exported link frames are the scene's: origins, axes and the
    inertial data are the scene's own numbers."""
    scene = import_urdf(FEATURE_ARM, tip="flange")
    root = ET.fromstring(urdf_text(scene, tmp_path / "x.urdf")[0])
    j2 = next(j for j in root.iter("joint") if j.find("child").get("link") == "link2")
    assert j2.find("origin").get("xyz") == "0.05 0.0 0.25"
    assert j2.find("origin").get("rpy") == "1.5707963267948966 0.0 0.0"
    axis = np.array([float(v) for v in j2.find("axis").get("xyz").split()])
    np.testing.assert_allclose(axis, np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8]), rtol=0, atol=1e-16)
    link1 = next(l for l in root.iter("link") if l.get("name") == "link1")
    assert link1.find("inertial/origin").get("xyz") == "0.01 0.02 0.12"


def test_imported_arm_round_trip_with_meshes(tmp_path):
    scene = import_urdf(FEATURE_ARM, tip="flange")
    out_dir = tmp_path / "deep" / "out"
    out_dir.mkdir(parents=True)
    out = out_dir / "feature.urdf"
    warnings = export_urdf(scene, out)
    assert any(w.place == "environment" and "world_base" in w.problem for w in warnings)
    text = out.read_text()
    root = ET.fromstring(text)
    files = {m.get("filename") for m in root.iter("mesh")}
    assert files == {os.path.relpath(TETRA, out_dir).replace(os.sep, "/")}
    back = import_urdf(out)  # the tool link is the one leaf
    assert_same_dynamics(scene.manipulator, back.manipulator)
    for a, b in zip(scene.manipulator.links, back.manipulator.links):
        assert [(s.type, s.file, s.scale) for s in b.shapes] == [(s.type, s.file, s.scale) for s in a.shapes]
        assert [(s.type, s.file, s.scale) for s in b.visual_shapes] == [(s.type, s.file, s.scale) for s in a.visual_shapes]
    q = states(scene.manipulator.n, 1)[0][0]
    np.testing.assert_allclose(world_shape_poses(back.manipulator, q), world_shape_poses(scene.manipulator, q),
                               rtol=0, atol=ATOL_POSE)
    e_tau, e_M = pinocchio_errors(out, scene.manipulator)
    assert e_tau < RTOL_PINOCCHIO and e_M < RTOL_PINOCCHIO


def test_shapes_re_expressed_for_standard_dh(tmp_path):
    """Standard DH links with a != 0 are exported in their body frames: the shapes must still be
    where they were (world poses at random q), capsules as a cylinder and two spheres."""
    scene = dh_arm("standard")
    export_urdf(scene, tmp_path / "r.urdf")
    back = import_urdf(tmp_path / "r.urdf")
    q = states(6, 1)[0][0]
    W_a = link_transforms(scene.manipulator, q)
    W_b = link_transforms(back.manipulator, q)
    for i, (a, b) in enumerate(zip(scene.manipulator.links, back.manipulator.links)):
        assert [s.type for s in b.shapes] == ["box", "cylinder", "sphere", "sphere"]
        box_a, cap = a.shapes
        np.testing.assert_allclose(W_b[i] @ b.shapes[0].origin.matrix(), W_a[i] @ box_a.origin.matrix(), atol=ATOL_POSE)
        C = W_a[i] @ cap.origin.matrix()
        np.testing.assert_allclose(W_b[i] @ b.shapes[1].origin.matrix(), C, atol=ATOL_POSE)
        for s, sign in zip(b.shapes[2:], (1, -1)):
            np.testing.assert_allclose((W_b[i] @ s.origin.matrix())[:3, 3], C[:3, 3] + sign * 0.1 * C[:3, 2], atol=ATOL_POSE)
        assert (b.shapes[1].radius, b.shapes[1].length, b.shapes[2].radius) == (0.03, 0.2, 0.03)


def test_relative_mesh_of_a_saved_scene_is_re_based(tmp_path):
    scene = import_urdf(FEATURE_ARM, tip="flange")
    (tmp_path / "scenes").mkdir()
    (tmp_path / "urdf").mkdir()
    rebase_mesh_paths(scene, tmp_path / "scenes" / "s.json")
    save_scene(scene, tmp_path / "scenes" / "s.json")
    loaded = load_scene(tmp_path / "scenes" / "s.json")
    assert not os.path.isabs(loaded.manipulator.links[1].shapes[1].file)
    export_urdf(loaded, tmp_path / "urdf" / "r.urdf")
    back = import_urdf(tmp_path / "urdf" / "r.urdf")
    assert back.manipulator.links[1].shapes[1].file == TETRA


def test_no_tool_link_when_the_tool_is_the_last_link_frame(tmp_path):
    scene = mixed_arm()
    del scene.manipulator.links[3]  # ends with a URDF-style joint: exported frame = link frame
    scene.manipulator.tool = Pose()
    export_urdf(scene, tmp_path / "r.urdf")
    root = ET.parse(tmp_path / "r.urdf").getroot()
    assert [l.get("name") for l in root.iter("link")] == ["base_link", "a", "b", "c"]
    back = import_urdf(tmp_path / "r.urdf")
    assert back.manipulator.tool.is_identity()
    assert_same_dynamics(scene.manipulator, back.manipulator)


def test_tool_link_keeps_the_dh_link_frame_as_tool(tmp_path):
    """A standard-DH last link (a != 0) is exported in its body frame, so even an identity tool
    needs a tool link: the re-imported tool point is the original last DH frame."""
    scene = mixed_arm()
    scene.manipulator.tool = Pose()
    export_urdf(scene, tmp_path / "r.urdf")
    root = ET.parse(tmp_path / "r.urdf").getroot()
    assert [l.get("name") for l in root.iter("link")] == ["base_link", "a", "b", "c", "d", "tool"]
    assert_same_dynamics(scene.manipulator, import_urdf(tmp_path / "r.urdf").manipulator)


def test_root_link_name_avoids_link_names(tmp_path):
    scene = mixed_arm()
    scene.manipulator.links[0].name = "base_link"
    root = ET.fromstring(urdf_text(scene)[0])
    assert [l.get("name") for l in root.iter("link")][:2] == ["base_link_1", "base_link"]


def test_warnings_for_what_urdf_cannot_hold(tmp_path):
    scene = mixed_arm()
    scene.manipulator.links[1].drive = Drive(gear_ratio=100.0, rotor_inertia=1e-4)
    scene.environment = [EnvironmentObject("table", Shape("box", size=(1, 1, 0.1)))]
    warnings = export_urdf(scene, tmp_path / "r.urdf")
    text = "\n".join(str(w) for w in warnings)
    assert "manipulator.links[1].drive" in text and "gear_ratio" in text and "rotor_inertia" in text
    assert "table" in text


def test_invalid_scene_writes_nothing(tmp_path):
    scene = mixed_arm()
    scene.manipulator.links[2].mass = -1.0
    out = tmp_path / "r.urdf"
    with pytest.raises(SceneError) as info:
        export_urdf(scene, out)
    assert info.value.place == "manipulator.links[2].mass"
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_export_overwrites_atomically(tmp_path):
    out = tmp_path / "r.urdf"
    out.write_text("old")
    export_urdf(mixed_arm(), out)
    assert out.read_text().startswith("<?xml")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.urdf"]


def test_a_manipulator_alone_can_be_exported(tmp_path):
    m = mixed_arm().manipulator
    export_urdf(m, tmp_path / "m.urdf")
    assert_same_dynamics(m, import_urdf(tmp_path / "m.urdf").manipulator)


PUMA_560 = os.path.join(os.path.dirname(__file__), "..", "..", "scenes", "puma560.json")


def test_asymmetric_coulomb_friction_is_written_as_its_mean(tmp_path):
    """The bundled PUMA 560 has Corke's asymmetric Coulomb pairs; URDF has one friction value per
    joint, so the export writes their mean and says so (it raised a TypeError on the pair)."""
    scene = load_scene(PUMA_560)
    out = tmp_path / "puma.urdf"
    warnings = export_urdf(scene, out)
    assert out.exists()
    back = import_urdf(out)
    for i, (a, b) in enumerate(zip(scene.manipulator.links, back.manipulator.links)):
        c_pos, c_neg = a.drive.coulomb_pair
        assert c_pos != c_neg
        assert b.drive.coulomb_friction == 0.5 * (c_pos + c_neg)  # repr() round trip: exact
        assert b.drive.viscous_friction == a.drive.viscous_friction
        place = f"manipulator.links[{i}].drive.coulomb_friction"
        found = [w for w in warnings if w.place == place]
        assert len(found) == 1 and found[0].severity == "warning"
        assert "asymmetric" in found[0].problem and "mean" in found[0].problem
    q = states(6)[0]
    np.testing.assert_allclose(tool_transform(back.manipulator, q), tool_transform(scene.manipulator, q), rtol=0, atol=ATOL_POSE)


def test_symmetric_coulomb_friction_gives_no_warning(tmp_path):
    scene = dh_arm("standard")
    scene.manipulator.links[2].drive.coulomb_friction = (0.4, 0.4)  # a pair of equal values
    warnings = export_urdf(scene, tmp_path / "r.urdf")
    assert not any("coulomb" in w.place for w in warnings)
    assert import_urdf(tmp_path / "r.urdf").manipulator.links[2].drive.coulomb_friction == 0.4
