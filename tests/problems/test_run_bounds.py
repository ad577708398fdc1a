"""Runs the validator refuses are refused by the run itself (the GUI's path), with the same
message as the command line; failures say what happened."""
import numpy as np
import pytest

from arms import planar_2r, scene_of
from raums_gui.model.components import Motion, Simulation, TorqueInput
from raums_gui.model.validation import MAX_SAMPLES, SceneError
from raums_gui.problems import solve
from raums_gui.problems.results import Column, ResultTable
from raums_gui.problems.runner import RunError


@pytest.mark.parametrize("problem,scene", [
    ("inverse-dynamics", scene_of(planar_2r(), motion=Motion(type="quintic", duration=1.0, dt=1e-300, start=[0, 0],
                                                             goal=[1, 1]))),
    ("forward-dynamics", scene_of(planar_2r(), simulation=Simulation(duration=1e7, dt=1e-3,
                                                                     torques=TorqueInput(type="zero")))),
])
def test_unbounded_run_cannot_start(problem, scene):
    with pytest.raises(SceneError) as info:
        solve(scene, problem)
    assert f"the limit is {MAX_SAMPLES:,}" in str(info.value) and info.value.place.endswith(".dt")


def test_rk4_divergence_is_not_told_to_use_rk4():
    sim = Simulation(duration=1.0, dt=0.01, integrator="rk4",
                     torques=TorqueInput(type="pd", kp=[1e11, 1e11], kd=[0.0, 0.0], target=[1.0, 1.0],
                                         gravity_compensation=False))
    with pytest.raises(RunError) as info:
        solve(scene_of(planar_2r(), simulation=sim), "forward-dynamics", check_contacts=False)
    message = str(info.value)
    assert "diverged" in message and "reduce simulation.dt" in message and "rk4 integrator" not in message


def test_first_non_finite_names_the_sample_and_column():
    table = ResultTable(columns=[Column("t", "s"), Column("q1", "rad"), Column("clearance", "m")], capacity=4)
    table.append({"t": np.arange(4.0), "q1": np.array([0.0, 1.0, np.inf, np.nan]),
                  "clearance": np.full(4, np.nan)})  # NaN there means "not checked", not an overflow
    assert table.first_non_finite() == (2, "q1")
    table.truncate(2)
    assert table.first_non_finite() is None
