"""URDF import (issue #5) on test files written for it (tests/io/data/urdf/).

feature_arm.urdf uses every feature the importer reads: rotated inertial frames, off-axis joint
axes, a fixed joint in the middle of the chain, a branch, a mimic joint, meshes with scale
(package:// and relative), a continuous and a prismatic joint, a tool past the last joint.
Its imported dynamics are compared with the same arm written directly as a scene here (the
links lumped by summing 4x4 pseudo-inertias, not by the parallel-axis code under test) and
with Pinocchio's own URDF parser.
"""
from __future__ import annotations

import math
import os
import shutil
import time

import numpy as np
import pytest

from raums_gui.dynamics import inverse_dynamics, mass_matrix
from raums_gui.io import import_urdf as import_urdf_public
from raums_gui.io import load_scene, save_scene
from raums_gui.io.urdf import import_urdf, import_urdf_with_report, load_mesh, rebase_mesh_paths, resolve_shape_file
from raums_gui.kinematics import link_transforms, tool_transform
from raums_gui.model import Inertia, Joint, Limits, Link, Manipulator, Pose, SceneError
from raums_gui.spatial import matrix_to_rpy, pose_matrix

DATA = os.path.join(os.path.dirname(__file__), "data", "urdf")
FEATURE_ARM = os.path.join(DATA, "feature_arm.urdf")
TWO_LINK = os.path.join(DATA, "two_link.urdf")
TETRA = os.path.normpath(os.path.join(DATA, "meshes", "tetra.stl"))

RTOL_SAME_ARM = 1e-12  # imported arm vs the same arm written as a scene
RTOL_PINOCCHIO = 1e-10  # ours vs Pinocchio's URDF model
ATOL_POSE = 1e-12  # frame and shape poses (m, and rotation-matrix entries)
GRAVITY = (0.4, -1.1, -9.7)
SEED = 20261213


def rel(a, b) -> float:
    a, b = np.asarray(a), np.asarray(b)
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1e-300))


def T(xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0)):
    return pose_matrix(xyz, rpy)


def pose_of(M) -> Pose:
    return Pose(tuple(M[:3, 3]), tuple(matrix_to_rpy(M[:3, :3])))


def lumped(parts):
    """(mass, com, inertia about the com) in a link frame of bodies given as
    [(link_T_urdf_link, mass, inertial xyz, inertial rpy, (ixx, iyy, izz, ixy, ixz, iyz))],
    by summing pseudo-inertias J = T J0 T^T (J0 about each body's own centre of mass)."""
    J = np.zeros((4, 4))
    for Tb, m, xyz, rpy, (ixx, iyy, izz, ixy, ixz, iyz) in parts:
        I = np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])
        J0 = np.zeros((4, 4))
        J0[:3, :3] = 0.5 * np.trace(I) * np.eye(3) - I
        J0[3, 3] = m
        Ti = Tb @ T(xyz, rpy)
        J += Ti @ J0 @ Ti.T
    m = J[3, 3]
    c = J[:3, 3] / m
    S = J[:3, :3] - m * np.outer(c, c)
    return m, tuple(c), Inertia.from_matrix(np.trace(S) * np.eye(3) - S)


def urdf_link(name, joint_origin, axis, joint_type, parts, limits=Limits()):
    m, c, I = lumped(parts)
    return Link(name=name, joint=Joint(type=joint_type, dh=None, origin=pose_of(joint_origin), axis=axis, limits=limits),
                mass=m, com=c, inertia=I)


# the URDF's numbers, once
COVER = T((0.3, 0.02, -0.01), (0.2, 0.5, -0.4))
SENSOR = T((0, 0.1, 0.05), (0, 0, 1))
SENSOR_CAP = SENSOR @ T((0, 0, 0.02), (0, 0.2, 0))


def feature_arm_in_code() -> Manipulator:
    """feature_arm.urdf's chain world_base -> flange, written directly as a scene."""
    I4 = np.eye(4)
    links = [
        urdf_link("link1", T((0.01, -0.02, 0.1), (0, 0, 0.3)) @ T((0, 0, 0.2), (0.1, -0.05, 0.2)), (0, 0, 1), "revolute",
                  [(I4, 3.7, (0.01, 0.02, 0.12), (0.4, -0.3, 1.1), (0.05, 0.04, 0.02, 0.003, -0.002, 0.001))]),
        urdf_link("link2", T((0.05, 0, 0.25), (math.pi / 2, 0, 0)), (0.3, -0.5, 0.8), "revolute",
                  [(I4, 2.5, (0.15, 0.01, -0.02), (-0.7, 0.2, 0.35), (0.01, 0.09, 0.085, -0.001, 0.002, 0.0005)),
                   (COVER, 1.1, (0.02, -0.01, 0.03), (1.2, 0.1, -0.6), (0.004, 0.003, 0.002, 0.0002, 0.0001, -0.0003))]),
        urdf_link("link3", COVER @ T((0.1, 0, 0), (0, 0.3, 0)), (1, 1, 0), "prismatic",
                  [(I4, 1.6, (0.05, 0, 0.01), (0, 0, 0.25), (0.003, 0.02, 0.021, 0, 0.0004, 0)),
                   (SENSOR, 0.4, (0.01, 0.01, 0), (0.5, 0.5, 0.5), (0.0004, 0.0003, 0.0002, 0, 0, 0.00001)),
                   (SENSOR_CAP, 0.1, (0, 0, 0.005), (0, 0, 0), (0.00002, 0.00002, 0.00003, 0, 0, 0))]),
        urdf_link("link4", T((0.2, 0, 0), (0, -1.2, 0.7)), (0, -0.6, 0.8), "revolute",
                  [(I4, 0.9, (0, 0.01, 0.04), (0.1, 0.2, 0.3), (0.002, 0.0021, 0.0009, 0.0001, 0, 0)),
                   (T((0, 0.01, 0.09)), 0.05, (0, 0, 0.02), (0, 0, 0), (0.00001, 0.00001, 0.000005, 0, 0, 0)),
                   (T((0, -0.01, 0.09)), 0.05, (0, 0, 0.02), (0, 0, 0), (0.00001, 0.00001, 0.000005, 0, 0, 0))]),
    ]
    return Manipulator(name="feature_arm", links=links, tool=Pose((0, 0, 0.1), (0, 0, 0.5)))


def random_states(n, count=6, seed=SEED):
    rng = np.random.default_rng(seed)
    return rng.uniform(-1.0, 1.0, (count, n)), rng.uniform(-2.0, 2.0, (count, n)), rng.uniform(-3.0, 3.0, (count, n))


@pytest.fixture(scope="module")
def feature():
    return import_urdf_with_report(FEATURE_ARM, tip="flange")


# --------------------------------------------------------------------------- structure


def test_public_entry_point_is_the_same_import():
    a = import_urdf_public(FEATURE_ARM, tip="flange")
    b = import_urdf(FEATURE_ARM, tip="flange")
    assert a == b
    assert [str(w) for w in a.scene_warnings] == [str(w) for w in b.scene_warnings]


def test_chain_links_joints_and_limits(feature):
    scene, _ = feature
    m = scene.manipulator
    assert scene.name == m.name == "feature_arm"
    assert [l.name for l in m.links] == ["link1", "link2", "link3", "link4"]
    assert [l.joint.type for l in m.links] == ["revolute", "revolute", "prismatic", "revolute"]
    assert all(l.joint.dh is None for l in m.links)
    assert m.base.is_identity()
    # the first joint's origin is the accumulated fixed transform from the root link
    np.testing.assert_allclose(m.links[0].joint.origin.matrix(),
                               T((0.01, -0.02, 0.1), (0, 0, 0.3)) @ T((0, 0, 0.2), (0.1, -0.05, 0.2)), atol=ATOL_POSE)
    # no fixed joint before it: the URDF numbers exactly
    assert m.links[1].joint.origin == Pose((0.05, 0.0, 0.25), (1.5707963267948966, 0.0, 0.0))
    assert m.links[1].joint.axis == (0.3, -0.5, 0.8)
    assert m.links[2].joint.axis == (1.0, 1.0, 0.0)
    l1 = m.links[0]
    assert l1.joint.limits == Limits(lower=-2.9, upper=2.9, velocity=2.1, effort=150.0)
    assert (l1.drive.torque_limit, l1.drive.velocity_limit) == (150.0, 2.1)
    assert (l1.drive.viscous_friction, l1.drive.coulomb_friction) == (0.5, 1.2)
    assert l1.drive.gear_ratio == 1.0  # the transmission is not read (a warning says so)
    # continuous: no position limits, effort and velocity kept
    assert m.links[1].joint.limits == Limits(lower=None, upper=None, velocity=1.5, effort=90.0)
    assert m.links[2].joint.limits == Limits(lower=-0.1, upper=0.4, velocity=0.5, effort=300.0)
    np.testing.assert_allclose(m.tool.matrix(), T((0, 0, 0.1), (0, 0, 0.5)), atol=ATOL_POSE)
    assert scene.source_path is None


def test_rotated_inertial_frame_of_a_single_link(feature):
    """link1 merges nothing: com = inertial xyz, I = R I R^T with R from the inertial rpy."""
    l1 = feature[0].manipulator.links[0]
    assert l1.mass == 3.7
    assert l1.com == (0.01, 0.02, 0.12)
    R = T(rpy=(0.4, -0.3, 1.1))[:3, :3]
    I = Inertia(0.05, 0.04, 0.02, 0.003, -0.002, 0.001).matrix()
    np.testing.assert_allclose(l1.inertia.matrix(), R @ I @ R.T, rtol=0, atol=1e-15)


def test_merged_masses(feature):
    m = feature[0].manipulator
    np.testing.assert_allclose([l.mass for l in m.links], [3.7, 2.5 + 1.1, 1.6 + 0.4 + 0.1, 0.9 + 0.05 + 0.05], rtol=1e-15)
    code = feature_arm_in_code()
    for a, b in zip(m.links, code.links):
        np.testing.assert_allclose(a.com, b.com, rtol=0, atol=1e-14)
        np.testing.assert_allclose(a.inertia.matrix(), b.inertia.matrix(), rtol=0, atol=1e-14)


def test_warnings_mimic_branch_transmission(feature):
    scene, warnings = feature
    assert scene.scene_warnings == warnings
    text = "\n".join(str(w) for w in warnings)
    assert "joint 'finger_right_joint'" in text and "mimic" in text and "locked at 0" in text
    assert "joint 'sensor_joint'" in text and "off the chain" in text
    assert "joint 'finger_left_joint'" in text
    assert "transmission" in text and "j1_trans" in text
    # fixed joints are merged without a warning
    assert "cover_mount" not in text and "flange_mount" not in text


def test_shapes_collision_else_visual_and_visual_kept(feature):
    m = feature[0].manipulator
    kinds = [[(s.type, s.file) for s in l.shapes] for l in m.links]
    assert kinds == [
        [("cylinder", None)],  # link1 has only a visual: it is used
        [("box", None), ("mesh", TETRA)],  # link2's collision box (not its visual mesh), the cover's mesh
        [("sphere", None), ("box", None)],  # link3, the sensor branch
        [("cylinder", None), ("box", None)],  # link4, finger_left's visual box (it has no collision)
    ]
    cover_mesh = m.links[1].shapes[1]
    assert cover_mesh.scale == (0.1, 0.2, -0.15)
    assert os.path.isabs(cover_mesh.file) and os.path.isfile(cover_mesh.file)
    # visual shapes, merged the same way, in a side attribute
    assert [(s.type, s.file, s.scale) for s in m.links[1].visual_shapes] == [("mesh", TETRA, (0.3, 0.05, 0.05))]
    assert [s.type for s in m.links[0].visual_shapes] == ["cylinder"]
    assert m.links[2].visual_shapes == []


EXPECTED_SHAPE_POSES = {
    # scene link index -> [(URDF link frame in the scene link frame, geometry origin)]
    0: [(np.eye(4), T((0, 0, 0.12)))],
    1: [(np.eye(4), T((0.15, 0, 0), (0, 0.1, 0))), (COVER, T((0.01, 0.02, 0.03), (0.3, -0.2, 0.1)))],
    2: [(np.eye(4), T((0.05, 0, 0))), (SENSOR, np.eye(4))],
    3: [(np.eye(4), T((0, 0, 0.04))), (T((0, 0.01, 0.09)), T((0, 0, 0.02)))],
}


def test_shape_poses_re_expressed(feature):
    m = feature[0].manipulator
    for k, expected in EXPECTED_SHAPE_POSES.items():
        assert len(m.links[k].shapes) == len(expected)
        for s, (L, G) in zip(m.links[k].shapes, expected):
            np.testing.assert_allclose(s.origin.matrix(), L @ G, rtol=0, atol=ATOL_POSE)


def test_base_group_becomes_environment_objects(feature):
    scene = feature[0]
    assert [(o.name, o.shape.type) for o in scene.environment] == [("world_base", "box"), ("pedestal", "cylinder")]
    wb, ped = scene.environment
    np.testing.assert_allclose(wb.pose.matrix() @ wb.shape.origin.matrix(), T((0, 0, 0.05)), atol=ATOL_POSE)
    np.testing.assert_allclose(ped.pose.matrix() @ ped.shape.origin.matrix(),
                               T((0.01, -0.02, 0.1), (0, 0, 0.3)) @ T((0, 0, 0.1)), atol=ATOL_POSE)
    assert ped.shape.radius == 0.08 and ped.shape.length == 0.2
    assert scene.base_objects == ["world_base", "pedestal"]


# --------------------------------------------------------------------------- dynamics


def test_dynamics_equal_the_arm_written_in_code(feature):
    imported = feature[0].manipulator
    code = feature_arm_in_code()
    q, qd, qdd = random_states(4)
    for method in ("lagrange-euler", "newton-euler"):
        tau_i = inverse_dynamics(imported, q, qd, qdd, gravity=GRAVITY, method=method)
        tau_c = inverse_dynamics(code, q, qd, qdd, gravity=GRAVITY, method=method)
        assert rel(tau_i, tau_c) < RTOL_SAME_ARM
        assert rel(mass_matrix(imported, q, method=method), mass_matrix(code, q, method=method)) < RTOL_SAME_ARM
    # and the same kinematics (links and tool)
    np.testing.assert_allclose(link_transforms(imported, q), link_transforms(code, q), rtol=0, atol=ATOL_POSE)
    np.testing.assert_allclose(tool_transform(imported, q), tool_transform(code, q), rtol=0, atol=ATOL_POSE)


def test_default_tip_is_the_one_leaf():
    scene, warnings = import_urdf_with_report(TWO_LINK)
    m = scene.manipulator
    assert [l.name for l in m.links] == ["upper", "slider"]
    assert [l.joint.type for l in m.links] == ["revolute", "prismatic"]
    assert m.tool.is_identity()
    assert [(o.name, o.shape.type, o.shape.file) for o in scene.environment] == [("base", "mesh", TETRA)]
    assert warnings == []
    # a plain arm: the scene written by hand
    code = Manipulator(links=[
        Link("upper", Joint("revolute", dh=None, origin=Pose((0, 0, 0.3)), axis=(0, 0, 1)),
             mass=2.0, com=(0.2, 0, 0), inertia=Inertia(0.001, 0.03, 0.03)),
        Link("slider", Joint("prismatic", dh=None, origin=Pose((0.4, 0, 0), (0, math.pi / 2, 0)), axis=(0, 0, 1)),
             mass=0.5, com=(0, 0, 0.05), inertia=Inertia(0.0005, 0.0005, 0.0001)),
    ])
    q, qd, qdd = random_states(2)
    assert rel(inverse_dynamics(m, q, qd, qdd, gravity=GRAVITY), inverse_dynamics(code, q, qd, qdd, gravity=GRAVITY)) < RTOL_SAME_ARM
    assert rel(mass_matrix(m, q), mass_matrix(code, q)) < RTOL_SAME_ARM


def test_tip_on_a_branch():
    """Ending the chain at the sensor: sensor_joint becomes the 4th joint, j4 and the gripper
    are locked and merged into link3."""
    scene, warnings = import_urdf_with_report(FEATURE_ARM, tip="sensor_cap")
    m = scene.manipulator
    assert [l.name for l in m.links] == ["link1", "link2", "link3", "sensor"]
    np.testing.assert_allclose(m.links[2].mass, 1.6 + 0.9 + 0.05 + 0.05)
    np.testing.assert_allclose(m.links[3].mass, 0.4 + 0.1)
    np.testing.assert_allclose(m.tool.matrix(), T((0, 0, 0.02), (0, 0.2, 0)), atol=ATOL_POSE)
    assert any("joint 'j4'" in str(w) for w in warnings)


def test_import_is_fast():
    t = time.perf_counter()
    for _ in range(10):
        import_urdf(FEATURE_ARM, tip="flange")
    assert (time.perf_counter() - t) / 10 < 0.2


# --------------------------------------------------------------------------- Pinocchio


def pinocchio_chain(path, scene):
    """Pinocchio's model of the URDF at ``path``, reduced to the scene's chain (the other joints
    locked at 0), with the map from our q to Pinocchio's."""
    pin = pytest.importorskip("pinocchio")
    full = pin.buildModelFromUrdf(path)
    chain = set()
    for link in scene.manipulator.links:
        chain.add(full.frames[full.getFrameId(link.name)].parentJoint)
    lock = [j for j in range(1, full.njoints) if j not in chain]
    model = pin.buildReducedModel(full, lock, pin.neutral(full)) if lock else full
    assert model.nv == scene.manipulator.n
    to_pin = lambda q: pin.integrate(model, pin.neutral(model), np.asarray(q, dtype=float))  # noqa: E731
    return pin, full, model, to_pin


def compare_with_pinocchio(path, scene, gravity=GRAVITY, seed=SEED, count=6):
    """Max relative differences (tau, M) between ours and Pinocchio on random states."""
    pin, _, model, to_pin = pinocchio_chain(path, scene)
    data = model.createData()
    model.gravity.linear = np.asarray(gravity, dtype=float)
    q, qd, qdd = random_states(scene.manipulator.n, count, seed)
    tau = inverse_dynamics(scene.manipulator, q, qd, qdd, gravity=gravity)
    M = mass_matrix(scene.manipulator, q)
    e_tau = e_M = 0.0
    for k in range(count):
        qp = to_pin(q[k])
        tp = pin.rnea(model, data, qp, qd[k], qdd[k])
        Mp = pin.crba(model, data, qp)
        Mp = np.triu(Mp) + np.triu(Mp, 1).T
        e_tau = max(e_tau, rel(tau[k], tp))
        e_M = max(e_M, rel(M[k], Mp))
    return e_tau, e_M


def test_feature_arm_matches_pinocchio(feature):
    e_tau, e_M = compare_with_pinocchio(FEATURE_ARM, feature[0])
    assert e_tau < RTOL_PINOCCHIO and e_M < RTOL_PINOCCHIO


def test_two_link_matches_pinocchio():
    e_tau, e_M = compare_with_pinocchio(TWO_LINK, import_urdf(TWO_LINK))
    assert e_tau < RTOL_PINOCCHIO and e_M < RTOL_PINOCCHIO


def test_shape_and_tool_poses_match_pinocchio_frames(feature):
    """Each merged shape sits where Pinocchio puts its URDF link frame times the geometry origin."""
    scene = feature[0]
    pin, full, model, to_pin = pinocchio_chain(FEATURE_ARM, scene)
    q = random_states(4, 1)[0][0]
    # the full model's configuration: chain joints at q, the others at 0
    v = np.zeros(full.nv)
    for k, link in enumerate(scene.manipulator.links):
        jid = full.frames[full.getFrameId(link.name)].parentJoint
        v[full.joints[jid].idx_v] = q[k]
    data = full.createData()
    pin.framesForwardKinematics(full, data, pin.integrate(full, pin.neutral(full), v))

    def oMf(name):
        return data.oMf[full.getFrameId(name)].homogeneous

    W = link_transforms(scene.manipulator, q)
    urdf_links = {0: ["link1"], 1: ["link2", "link2_cover"], 2: ["link3", "sensor"], 3: ["link4", "finger_left"]}
    for k, names in urdf_links.items():
        for s, name, (_, G) in zip(scene.manipulator.links[k].shapes, names, EXPECTED_SHAPE_POSES[k]):
            np.testing.assert_allclose(W[k] @ s.origin.matrix(), oMf(name) @ G, rtol=0, atol=ATOL_POSE)
    np.testing.assert_allclose(tool_transform(scene.manipulator, q), oMf("flange"), rtol=0, atol=ATOL_POSE)


# --------------------------------------------------------------------------- meshes and packages

PKG_URDF = """<robot name="pkg">
  <link name="base"/>
  <joint name="j" type="continuous">
    <parent link="base"/><child link="l"/><axis xyz="0 0 1"/>
  </joint>
  <link name="l">
    <inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><mesh filename="{uri}" scale="2 3 4"/></geometry></collision>
  </link>
</robot>
"""


def write_pkg_urdf(tmp_path, uri):
    path = tmp_path / "pkg.urdf"
    path.write_text(PKG_URDF.format(uri=uri))
    return str(path)


PACKAGED = os.path.normpath(os.path.join(DATA, "raums_test_meshes", "tetra.stl"))


@pytest.mark.parametrize("package_dir", [DATA, os.path.join(DATA, "raums_test_meshes")],
                         ids=["dir-holding-package", "package-dir-itself"])
def test_package_uri_through_package_dirs(tmp_path, package_dir):
    path = write_pkg_urdf(tmp_path, "package://raums_test_meshes/tetra.stl")
    scene, warnings = import_urdf_with_report(path, package_dirs=[package_dir])
    s = scene.manipulator.links[0].shapes[0]
    assert (s.type, s.file, s.scale) == ("mesh", PACKAGED, (2.0, 3.0, 4.0))
    assert warnings == []


def test_package_dirs_may_be_one_string(tmp_path):
    path = write_pkg_urdf(tmp_path, "package://raums_test_meshes/tetra.stl")
    assert import_urdf(path, package_dirs=DATA).manipulator.links[0].shapes[0].file == PACKAGED


def test_package_uri_through_ros_package_path(tmp_path, monkeypatch):
    monkeypatch.setenv("ROS_PACKAGE_PATH", os.pathsep.join([str(tmp_path / "nowhere"), DATA]))
    path = write_pkg_urdf(tmp_path, "package://raums_test_meshes/tetra.stl")
    assert import_urdf(path).manipulator.links[0].shapes[0].file == PACKAGED


def test_package_uri_found_beside_the_urdf():
    """feature_arm.urdf's package://raums_test_meshes is found in its own folder without package_dirs."""
    _, warnings = import_urdf_with_report(FEATURE_ARM, tip="flange")
    assert not any("not found" in str(w) for w in warnings)


def test_unresolved_package_is_a_warning_naming_the_fix(tmp_path, monkeypatch):
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    path = write_pkg_urdf(tmp_path, "package://no_such_package/tetra.stl")
    scene, warnings = import_urdf_with_report(path)
    assert scene.manipulator.links[0].shapes == []
    (w,) = warnings
    assert w.place == "link 'l'.collision[0].geometry.mesh"
    assert "no_such_package" in w.problem and "package_dirs" in w.problem and "left out" in w.problem


@pytest.mark.parametrize("kind", ["relative", "file-uri", "absolute"])
def test_plain_and_file_uri_mesh_paths(tmp_path, kind):
    shutil.copy(TETRA, tmp_path / "m.stl")
    uri = {"relative": "m.stl", "file-uri": f"file://{tmp_path / 'm.stl'}", "absolute": str(tmp_path / "m.stl")}[kind]
    scene = import_urdf(write_pkg_urdf(tmp_path, uri))
    assert scene.manipulator.links[0].shapes[0].file == os.path.normpath(str(tmp_path / "m.stl"))


def test_missing_relative_mesh_is_a_warning(tmp_path):
    scene, warnings = import_urdf_with_report(write_pkg_urdf(tmp_path, "meshes/gone.stl"))
    assert scene.manipulator.links[0].shapes == []
    assert "gone.stl" in str(warnings[0]) and "not found" in str(warnings[0])


def test_meshes_are_referenced_and_load_cached(feature):
    s = feature[0].manipulator.links[1].shapes[1]
    a = load_mesh(s.file)
    assert load_mesh(s.file) is a  # cached
    scaled = load_mesh(s.file, s.scale)
    np.testing.assert_allclose(scaled.vertices, np.asarray(a.vertices) * np.array(s.scale))
    assert scaled.is_winding_consistent
    assert abs(scaled.volume - a.volume * abs(np.prod(s.scale))) < 1e-12  # mirrored, still outward


def test_rebase_mesh_paths_then_save_and_load(tmp_path):
    scene = import_urdf(FEATURE_ARM, tip="flange")
    out = tmp_path / "scenes" / "arm.json"
    out.parent.mkdir()
    rebase_mesh_paths(scene, out)
    f = scene.manipulator.links[1].shapes[1].file
    assert not os.path.isabs(f)
    save_scene(scene, out)
    back = load_scene(out)
    assert resolve_shape_file(back.manipulator.links[1].shapes[1].file, back.source_path) == TETRA
    q, qd, qdd = random_states(4)
    assert rel(inverse_dynamics(back.manipulator, q, qd, qdd), inverse_dynamics(scene.manipulator, q, qd, qdd)) < 1e-15


def test_absolute_mesh_paths_survive_save_and_load(tmp_path):
    scene = import_urdf(FEATURE_ARM, tip="flange")
    save_scene(scene, tmp_path / "a.json")
    back = load_scene(tmp_path / "a.json")
    assert resolve_shape_file(back.manipulator.links[1].shapes[1].file, back.source_path) == TETRA


# --------------------------------------------------------------------------- errors

MINIMAL = """<?xml version="1.0"?>
<robot name="m">
  <link name="base"/>
  <joint name="{jname}" type="{jtype}">
    <parent link="base"/><child link="a"/>
    <origin xyz="{xyz}"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="a">
    <inertial><mass value="{mass}"/><inertia ixx="{ixx}" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="a"/><child link="b"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="b">
    <inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  {extra}
</robot>
"""


def write_minimal(tmp_path, **kw):
    values = dict(jname="shoulder", jtype="revolute", xyz="0 0 0.1", mass="1", ixx="0.1", extra="")
    values.update(kw)
    path = tmp_path / "m.urdf"
    path.write_text(MINIMAL.format(**values))
    return str(path)


def raises(path, **kw) -> SceneError:
    with pytest.raises(SceneError) as info:
        import_urdf(path, **kw)
    assert info.value.file == path
    return info.value


def test_minimal_template_imports(tmp_path):
    assert [l.name for l in import_urdf(write_minimal(tmp_path)).manipulator.links] == ["a", "b"]


def test_unknown_tip(tmp_path):
    e = raises(write_minimal(tmp_path), tip="hand")
    assert e.place == "link 'hand'" and "no such link" in e.problem and "base, a, b" in e.problem


def test_several_leaves_without_tip():
    e = raises(FEATURE_ARM)
    for leaf in ("sensor_cap", "finger_left", "finger_right", "flange"):
        assert leaf in e.problem
    assert "tip" in e.problem


@pytest.mark.parametrize("jtype", ["floating", "planar"])
def test_floating_or_planar_joint_on_the_chain(tmp_path, jtype):
    e = raises(write_minimal(tmp_path, jtype=jtype))
    assert e.place == "joint 'shoulder'" and jtype in e.problem and "not supported" in e.problem
    assert "line 4" in e.problem


def test_floating_joint_off_the_chain_is_locked(tmp_path):
    extra = ('<joint name="loose" type="floating"><parent link="a"/><child link="c"/></joint>'
             '<link name="c"><inertial><mass value="2"/>'
             '<inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>')
    scene, warnings = import_urdf_with_report(write_minimal(tmp_path, extra=extra), tip="b")
    assert scene.manipulator.links[0].mass == 3.0
    assert any("joint 'loose'" in str(w) and "locked" in str(w) for w in warnings)


def test_missing_file(tmp_path):
    path = str(tmp_path / "absent.urdf")
    e = raises(path)
    assert "cannot read" in e.problem and path in str(e)


def test_malformed_xml(tmp_path):
    path = tmp_path / "bad.urdf"
    path.write_text('<robot name="x">\n  <link name="a">\n</robot>\n')
    e = raises(str(path))
    assert "not well-formed XML" in e.problem and e.place.startswith("line 3")


def test_not_a_robot(tmp_path):
    path = tmp_path / "x.urdf"
    path.write_text("<sdf/>")
    assert "expected <robot>" in raises(str(path)).problem


def test_xacro_file_is_named(tmp_path):
    path = tmp_path / "x.urdf.xacro"
    path.write_text('<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="x"><xacro:property name="a" value="1"/></robot>')
    assert "xacro" in raises(str(path)).problem


def test_bad_number_names_the_place_and_line(tmp_path):
    e = raises(write_minimal(tmp_path, xyz="0 0 abc"))
    assert e.place == "joint 'shoulder'.origin.xyz" and "'abc'" in e.problem and "line 6" in e.problem


def test_bad_inertia_and_mass(tmp_path):
    e = raises(write_minimal(tmp_path, ixx="-0.1"))
    assert e.place == "link 'a'.inertial.inertia" and "positive semi-definite" in e.problem
    e = raises(write_minimal(tmp_path, mass="-1"))
    assert e.place == "link 'a'.inertial.mass"


def test_joint_naming_an_unknown_link(tmp_path):
    extra = '<joint name="x" type="fixed"><parent link="a"/><child link="ghost"/></joint>'
    e = raises(write_minimal(tmp_path, extra=extra))
    assert e.place == "joint 'x'.child" and "ghost" in e.problem


def test_two_roots(tmp_path):
    e = raises(write_minimal(tmp_path, extra='<link name="stray"/>'))
    assert "root" in e.problem and "stray" in e.problem


def test_unknown_joint_type(tmp_path):
    e = raises(write_minimal(tmp_path, jtype="ball"))
    assert e.place == "joint 'shoulder'.type" and "ball" in e.problem


def test_no_movable_joint(tmp_path):
    path = tmp_path / "fixed.urdf"
    path.write_text('<robot name="f"><link name="a"/><link name="b"/>'
                    '<joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>')
    assert "no movable joint" in raises(str(path)).problem
    assert "no movable joint" in raises(str(path), tip="b").problem


def test_mimic_joint_on_the_chain_is_locked(tmp_path):
    extra = ('<joint name="follower" type="revolute"><parent link="b"/><child link="c"/><axis xyz="1 0 0"/>'
             '<limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="elbow" multiplier="2"/></joint>'
             '<link name="c"><inertial><mass value="0.5"/>'
             '<inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>')
    scene, warnings = import_urdf_with_report(write_minimal(tmp_path, extra=extra))
    assert [l.name for l in scene.manipulator.links] == ["a", "b"]
    assert scene.manipulator.links[1].mass == 1.5
    assert any("joint 'follower'" in str(w) and "mimic" in str(w) for w in warnings)


def test_ignored_elements_are_reported(tmp_path):
    extra = '<gazebo reference="a"><material>Gazebo/Grey</material></gazebo>'
    _, warnings = import_urdf_with_report(write_minimal(tmp_path, extra=extra))
    assert any("<gazebo>" in str(w) and "ignored" in str(w) for w in warnings)


def test_every_import_warning_has_a_code_that_gives_it_word_for_word(tmp_path):
    """The warnings carry codes (the GUI says them in its language); their English is the template's."""
    from raums_gui.model.validation_messages import TEMPLATES, message

    extra = ('<joint name="follower" type="revolute"><parent link="b"/><child link="c"/><axis xyz="1 0 0"/>'
             '<limit lower="-1" upper="1" effort="-2" velocity="1"/><mimic joint="elbow" multiplier="2"/></joint>'
             '<link name="c"><visual><geometry><mesh filename="package://nowhere/m.stl"/></geometry></visual>'
             '<collision><geometry><box size="0 1 1"/></geometry></collision><visual/></link>'
             '<joint name="slider" type="prismatic"><parent link="base"/><child link="d"/><axis xyz="1 0 0"/>'
             '</joint><link name="d"/>'
             '<transmission name="t1"/><gazebo reference="a"/>')
    _, warnings = import_urdf_with_report(write_minimal(tmp_path, extra=extra), tip="b")
    codes = {w.code for w in warnings}
    assert {"urdf-mimic-into-link", "urdf-off-chain-into-base", "urdf-massless", "urdf-mesh-missing-package",
            "urdf-not-positive", "urdf-no-geometry", "urdf-negative-limit", "urdf-no-limit", "urdf-transmissions",
            "urdf-ignored-at-top"} <= codes, [str(w) for w in warnings]
    for w in warnings:
        assert w.code in TEMPLATES and w.problem == message(w.code, w.args), str(w)
