"""Inverse kinematics of the tool point: forward-kinematics round trips on several arms with
seeded random targets, joint limits respected, and unreachable targets reported as such."""
import importlib.metadata
import os

import numpy as np
import pytest

from arms import random_arm, standing_links
from raums_gui.kinematics import tool_transform
from raums_gui.kinematics.ik import rotation_log, solve_ik
from raums_gui.model.components import Limits, Manipulator
from raums_gui.spatial import pose_matrix, rpy_to_matrix

SEED = 23
ATOL_POSITION = 1e-6  # m: the solver's tolerance
ATOL_ROTATION = 1e-6  # rad


def ur5():
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        pytest.skip("example-robot-data is not installed")
    path = str(dist.locate_file("cmeel.prefix/share/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf"))
    if not os.path.isfile(path):
        pytest.skip("ur5_robot.urdf is not in this version of example-robot-data")
    from raums_gui.io.urdf import import_urdf

    return import_urdf(path, tip="tool0").manipulator


def assert_reaches(arm, q, target, orientation=True):
    T = tool_transform(arm, q)
    np.testing.assert_allclose(T[:3, 3], target[:3, 3], rtol=0, atol=ATOL_POSITION)
    if orientation:
        assert np.linalg.norm(rotation_log(target[:3, :3] @ T[:3, :3].T)) <= ATOL_ROTATION


@pytest.mark.parametrize("style", ["standard", "modified", "urdf"])
def test_random_six_joint_arms_round_trip(style):
    rng = np.random.default_rng(SEED)
    for _ in range(4):
        arm = random_arm(rng, 6, style=style, prismatic_share=0.0)
        q_true = rng.uniform(-np.pi, np.pi, 6)
        target = tool_transform(arm, q_true)
        result = solve_ik(arm, target, q_true + rng.normal(scale=0.3, size=6))
        assert result.converged, result
        assert result.residual <= ATOL_POSITION
        assert_reaches(arm, result.q, target)


def test_ur5_reaches_random_poses_from_a_bent_start_and_keeps_its_limits():
    arm = ur5()
    lower = np.array([l.joint.limits.lower for l in arm.links])
    upper = np.array([l.joint.limits.upper for l in arm.links])
    rng = np.random.default_rng(SEED)
    bent = np.array([0.0, -1.0, 1.0, -1.5, -1.5, 0.0])  # elbow and wrist away from their singularities
    for _ in range(8):
        target = tool_transform(arm, rng.uniform(-1.5, 1.5, 6))
        result = solve_ik(arm, target, bent)
        assert result.converged, result
        assert np.all(result.q >= lower) and np.all(result.q <= upper)
        assert_reaches(arm, result.q, target)


def test_position_only_on_a_three_joint_arm():
    arm = Manipulator(name="standing", links=standing_links())
    rng = np.random.default_rng(SEED)
    for _ in range(5):
        q_true = rng.uniform(-1.0, 1.0, 3)
        target = pose_matrix(tool_transform(arm, q_true)[:3, 3], rng.uniform(-np.pi, np.pi, 3))
        full = solve_ik(arm, target, q_true + 0.2)
        position = solve_ik(arm, target, q_true + 0.2, orientation=False)
        assert position.converged and position.rotation_error == 0.0
        assert_reaches(arm, position.q, target, orientation=False)
        assert not full.converged and full.rotation_error > 1e-3  # three joints cannot also turn freely


def test_limits_hold_and_a_target_behind_a_limit_is_not_reached():
    arm = Manipulator(name="standing", links=standing_links())
    for link in arm.links:
        link.joint.limits = Limits(-0.5, 0.5)
    target = tool_transform(arm, [0.0, 1.2, 0.0])  # joint 2 would have to pass its limit
    result = solve_ik(arm, target, np.zeros(3), orientation=False)
    assert not result.converged and result.position_error > 0.05
    assert np.all(np.abs(result.q) <= 0.5)


def test_an_unreachable_target_is_reported_with_its_distance():
    arm = Manipulator(name="standing", links=standing_links())  # 1.1 m tall, reach 0.7 m about the shoulder
    target = pose_matrix((3.0, 0.0, 0.4))
    result = solve_ik(arm, target, np.zeros(3), orientation=False)
    assert not result.converged
    # the nearest the arm gets is its full reach along the line to the target
    np.testing.assert_allclose(result.position_error, 3.0 - 0.7, rtol=0, atol=1e-3)


def test_rotation_log_near_pi():
    rng = np.random.default_rng(SEED)
    for _ in range(20):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        angle = np.pi - rng.uniform(0.0, 1e-7)
        K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
        R = np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K
        w = rotation_log(R)
        assert abs(np.linalg.norm(w) - angle) < 1e-9
        assert abs(abs(w @ axis) - angle) < 1e-6
    np.testing.assert_allclose(rotation_log(rpy_to_matrix((0.3, 0.0, 0.0))), [0.3, 0, 0], atol=1e-12)
