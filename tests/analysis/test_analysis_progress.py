"""The per-sample analyses tell their progress: ``on_progress(fraction)`` from 0 to 1, in order,
once per chunk of samples, the same numbers with or without it."""
from __future__ import annotations

import numpy as np
import pytest

from raums_gui.analysis import joint_reactions, torque_terms
from raums_gui.analysis._common import CHUNK
from raums_gui.io import load_scene
from raums_gui.problems.trajectories import Trajectory

from pathlib import Path

SCENES = Path(__file__).resolve().parents[2] / "scenes"


@pytest.mark.parametrize("analysis", [torque_terms, joint_reactions])
def test_progress_runs_from_zero_to_one_per_chunk(analysis):
    scene = load_scene(SCENES / "planar_2link.json")
    traj = Trajectory(scene.motion)
    t = np.linspace(0.0, float(scene.motion.duration), 3 * CHUNK + 7)
    q, qd, qdd = traj.evaluate(t)
    fractions = []
    with_progress = analysis(scene, t, q, qd, qdd, on_progress=fractions.append)
    assert fractions == [0.0, CHUNK / len(t), 2 * CHUNK / len(t), 3 * CHUNK / len(t), 1.0]
    without = analysis(scene, t, q, qd, qdd)
    first = with_progress["gravity"] if isinstance(with_progress, dict) else with_progress.force_joint
    again = without["gravity"] if isinstance(without, dict) else without.force_joint
    np.testing.assert_array_equal(first, again)
