"""A motion converted to a via-point or table motion follows the motion it was."""
from __future__ import annotations

import numpy as np
import pytest

from arms import planar_2r, scene_of
from raums_gui.model.components import Motion
from raums_gui.model.edits import converted_motion
from raums_gui.model.validation import validate_scene
from raums_gui.problems.motion_samples import (
    TABLE_INTERVALS, VIA_POINT_COUNT, motion_type_changes, sampled_motion,
)
from raums_gui.problems.trajectories import Trajectory

QUINTIC = Motion(type="quintic", duration=1.0, dt=0.01, start=[0.0, 0.2], goal=[1.0, -0.5])


def test_a_table_made_from_a_quintic_runs_at_its_samples():
    table = sampled_motion(QUINTIC, "table", 2)
    quintic = Trajectory(QUINTIC)
    assert table.type == "table" and len(table.t) == 101
    assert table.t == pytest.approx(list(quintic.times), abs=1e-12)
    np.testing.assert_allclose(table.q, quintic.evaluate(table.t)[0], atol=1e-10)
    assert len(Trajectory(table).times) == len(quintic.times)  # as many samples as before, not 2
    assert not [f for f in validate_scene(scene_of(planar_2r(), table)) if f.severity == "error"]
    assert QUINTIC.type == "quintic"  # the original is left as it was


def test_a_long_fine_motion_gives_a_table_of_at_most_the_interval_limit():
    long = Motion(type="trapezoidal", duration=5.0, dt=0.001, start=[0.0, 0.0], goal=[1.0, 1.0])
    table = sampled_motion(long, "table", 2)
    assert len(table.t) == TABLE_INTERVALS + 1
    assert table.t[0] == 0.0 and table.t[-1] == 5.0
    assert np.diff(table.t) == pytest.approx(0.05)


def test_via_points_made_from_a_quintic_or_from_a_table():
    via = sampled_motion(QUINTIC, "via-points", 2)
    assert len(via.points) == VIA_POINT_COUNT and via.dt == QUINTIC.dt
    assert via.points[0] == (0.0, [0.0, 0.2]) and via.points[-1] == (1.0, [1.0, -0.5])
    t = np.linspace(0.0, 1.0, 41)
    np.testing.assert_allclose(Trajectory(via).evaluate(t)[0], Trajectory(QUINTIC).evaluate(t)[0], atol=0.02)
    table = Motion(type="table", t=[0.0, 0.3, 1.0], q=[[0.0, 0.0], [0.5, 0.1], [1.0, 0.2]])
    from_table = sampled_motion(table, "via-points", 2)
    assert from_table.points == [(0.0, [0.0, 0.0]), (0.3, [0.5, 0.1]), (1.0, [1.0, 0.2])]


def test_an_incomplete_motion_converts_by_its_ends():
    partial = Motion(type="quintic", duration=1.0, dt=0.01, start=None, goal=[1.0, 1.0])
    assert sampled_motion(partial, "table", 2) == converted_motion(partial, "table", 2)
    assert sampled_motion(QUINTIC, "trapezoidal", 2) == converted_motion(QUINTIC, "trapezoidal", 2)


def test_the_changes_of_a_motion_type_make_a_motion_where_there_was_none():
    scene = scene_of(planar_2r())
    [change] = motion_type_changes(scene, "via-points")
    change.apply(True)
    assert scene.motion.type == "via-points" and len(scene.motion.points) == VIA_POINT_COUNT
    change.apply(False)
    assert scene.motion is None
