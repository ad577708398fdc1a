"""Cancelling the long analyses mid-way: the integrator comparison and the round trip poll a
``should_cancel`` callable (passed down to the solver), the per-sample analyses poll it between
chunks of samples, and all end with a clean ``Cancelled``."""
import numpy as np
import pytest

from arms import planar_2r, random_arm, random_state, scene_of
from raums_gui.analysis import compare_integrators, joint_reactions, method_cross_check, round_trip, torque_terms
from raums_gui.analysis._common import CHUNK
from raums_gui.analysis.energy import ComparisonCancelled
from raums_gui.model.components import Motion, Simulation, TorqueInput
from raums_gui.problems.runner import Cancelled

CANCEL_AFTER = 3  # calls of should_cancel that answer False before it answers True


def swing(duration, dt):
    sim = Simulation(duration=duration, dt=dt, integrator="rk4", initial_q=[0.0, 0.0], initial_qd=[0.0, 0.0],
                     torques=TorqueInput(type="zero"))
    return scene_of(planar_2r(), simulation=sim)


class CancelAfter:
    """should_cancel: False for the first ``n`` calls, then True."""

    def __init__(self, n):
        self.n, self.calls = n, 0

    def __call__(self):
        self.calls += 1
        return self.calls > self.n


def full_comparison_rows(duration, dt):
    # the runs of the default comparison: rk4 at dt and dt/2, euler and semi-implicit at dt, rk4 at dt/4
    return sum(int(np.floor(duration / d + 1e-9)) + 1 for d in (dt, dt / 2, dt, dt, dt / 4))


def test_cancelled_comparison_stops_early():
    duration, dt = 5.0, 1e-3
    total = full_comparison_rows(duration, dt)  # 45,005 solver steps
    cancel = CancelAfter(CANCEL_AFTER)
    fractions = []
    with pytest.raises(ComparisonCancelled) as info:
        compare_integrators(swing(duration, dt), should_cancel=cancel,
                            on_progress=lambda f, label: fractions.append((f, label)))
    exc = info.value
    assert isinstance(exc, Cancelled)  # what solve raises: one except clause catches both
    assert cancel.calls == CANCEL_AFTER + 1  # it stopped at the first True
    done = sum(r.table.n_rows for r in exc.runs) + (exc.table.n_rows if exc.table is not None else 0)
    assert 0 < done < total
    assert len(exc.runs) < 5
    f = [x for x, _ in fractions]
    assert f == sorted(f) and 0.0 <= f[0] and f[-1] < 1.0
    assert f[-1] == pytest.approx(done / total, abs=1e-12)  # progress counts solver steps
    assert all(label.startswith(("rk4", "euler", "semi-implicit-euler")) for _, label in fractions)


def test_comparison_cancelled_before_it_starts_runs_nothing():
    fractions = []
    with pytest.raises(ComparisonCancelled) as info:
        compare_integrators(swing(1.0, 1e-2), should_cancel=lambda: True,
                            on_progress=lambda f, label: fractions.append(f))
    assert info.value.runs == [] and info.value.table is None and fractions == []


def test_uncancelled_comparison_reports_progress_to_the_end():
    fractions = []
    calls = CancelAfter(10**9)
    c = compare_integrators(swing(1.0, 1e-2), should_cancel=calls, on_progress=lambda f, label: fractions.append(f))
    assert [r.status for r in c.runs] == ["complete"] * 5
    assert calls.calls >= 5  # at least once before each run
    assert fractions == sorted(fractions) and fractions[0] == 0.0 and fractions[-1] == 1.0


def test_cancelled_round_trip_stops_early():
    motion = Motion(type="quintic", duration=20.0, dt=1e-3, start=[0.0, 0.0], goal=[1.0, -1.0])
    scene = scene_of(planar_2r(), motion=motion)
    rows = int(np.floor(20.0 / 1e-3 + 1e-9)) + 1
    cancel = CancelAfter(1)
    fractions = []
    with pytest.raises(Cancelled) as info:
        round_trip(scene, should_cancel=cancel, on_progress=fractions.append)
    assert cancel.calls == 2
    assert 0 < info.value.table.n_rows < rows
    assert fractions and fractions[-1] == pytest.approx(info.value.table.n_rows / rows, abs=1e-12)
    # not cancelled: the whole motion, progress to the end
    fractions.clear()
    rt = round_trip(scene_of(planar_2r(), motion=Motion(type="quintic", duration=1.0, dt=1e-2, start=[0.0, 0.0],
                                                        goal=[1.0, -1.0])),
                    should_cancel=lambda: False, on_progress=fractions.append)
    assert rt.status == "complete" and rt.table.n_rows == 101 and fractions[-1] == 1.0


@pytest.mark.parametrize("analysis", ["torque_terms", "joint_reactions", "method_cross_check"])
def test_per_sample_analyses_stop_between_chunks(analysis):
    """The per-sample analyses poll should_cancel before each chunk of samples: cancelled after
    two chunks, they raise Cancelled at the third poll; never cancelled, they give what one call
    on all the samples gives (the chunks are a partition)."""
    rng = np.random.default_rng(7)
    arm = random_arm(rng, 4)
    S = 3 * CHUNK + 5  # four chunks
    q, qd, qdd = random_state(rng, 4, S)
    t = np.linspace(0.0, 1.0, S)
    fn = {"torque_terms": torque_terms, "joint_reactions": joint_reactions, "method_cross_check": method_cross_check}[analysis]
    cancel = CancelAfter(2)
    with pytest.raises(Cancelled):
        fn(arm, t, q, qd, qdd, should_cancel=cancel)
    assert cancel.calls == 3
    polled = CancelAfter(10)
    chunked = fn(arm, t, q, qd, qdd, should_cancel=polled)
    assert polled.calls == 4  # one poll a chunk
    tail = fn(arm, t[-5:], q[-5:], qd[-5:], qdd[-5:])  # the last chunk alone
    if analysis == "torque_terms":
        for name, v in chunked.items():
            np.testing.assert_allclose(v[-5:], tail[name], rtol=1e-12, atol=1e-12)
    elif analysis == "joint_reactions":
        np.testing.assert_allclose(chunked.wrench_joint()[-5:], tail.wrench_joint(), rtol=1e-12, atol=1e-12)
    else:
        np.testing.assert_allclose(chunked.tau_le[-5:], tail.tau_le, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(chunked.tau_ne[-5:], tail.tau_ne, rtol=1e-12, atol=1e-12)


def test_report_stops_at_its_first_poll_after_a_cancel():
    from raums_gui.analysis import build_report

    arm = planar_2r()
    scene = scene_of(arm, motion=Motion(type="quintic", duration=1.0, dt=1e-3, start=[0.0, 0.0], goal=[1.0, -0.5]),
                     simulation=Simulation(duration=1.0, dt=1e-3, integrator="rk4", initial_q=[0.0, 0.0],
                                           initial_qd=[0.0, 0.0], torques=TorqueInput(type="zero")))
    stages = []
    cancel = CancelAfter(1)  # the first poll says go on, the second stop
    with pytest.raises(Cancelled):
        build_report(scene, on_progress=stages.append, should_cancel=cancel)
    assert stages == ["inverse dynamics"]  # stopped inside the inverse run, before the next stage
    assert cancel.calls == 2
