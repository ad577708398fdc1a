"""The one thread mechanism: a :class:`Job` runs a compute off the GUI thread, reports its
outcome on the GUI thread, stops cooperatively when cancelled, and :func:`shutdown` stops and
waits for every job and registered service.

Promptness is asserted in events (how many polls of the cancel flag the compute made after the
cancel), never in seconds; the waits' timeouts only keep a broken build from hanging.
"""
from __future__ import annotations

import threading

import pytest

pytest.importorskip("pytestqt")

from raums_gui.app import threads  # noqa: E402
from raums_gui.app.threads import Job  # noqa: E402
from raums_gui.problems.runner import Cancelled  # noqa: E402

WAIT_MS = 30000  # a hang, not a speed limit


def polling_compute(entered: threading.Event, polls: list):
    """A compute that polls the cancel flag until it is set (then raises Cancelled), counting
    the polls it makes after the flag went up."""

    def compute(token):
        entered.set()
        while True:
            if token.should_cancel():
                polls.append("seen")
                raise Cancelled(None)
            token.on_progress(0.5, "working")
            threading.Event().wait(0.001)

    return compute


def test_cancel_is_seen_at_the_next_poll_and_reported(qtbot):
    job = Job("poller")
    entered, polls = threading.Event(), []
    outcomes = []
    job.cancelled.connect(lambda partial: outcomes.append(("cancelled", partial)))
    job.finished.connect(lambda value: outcomes.append(("finished", value)))
    job.start(polling_compute(entered, polls))
    assert entered.wait(WAIT_MS / 1000)
    assert job in threads.running() and job.state == "running"
    assert job.cancel() and job.state == "cancelling"
    with qtbot.waitSignal(job.cancelled, timeout=WAIT_MS):
        pass
    assert outcomes == [("cancelled", None)] and job.state == "cancelled"
    assert polls == ["seen"]  # the first poll after the cancel stopped it
    assert job.token.text == "working" and job.token.fraction == 0.5
    qtbot.waitUntil(lambda: job not in threads.running(), timeout=WAIT_MS)
    assert not job.is_busy() and not job.cancel()  # nothing left to cancel


def test_outcomes_and_error_messages(qtbot):
    job = Job("outcomes")
    with qtbot.waitSignal(job.finished, timeout=WAIT_MS) as done:
        job.submit(lambda a, b: a + b, 2, 3)
    assert done.args == [5] and job.state == "finished" and job.value == 5
    with qtbot.waitSignal(job.failed, timeout=WAIT_MS) as failed:
        job.submit(int, "not a number")
    assert failed.args[0] == "invalid literal for int() with base 10: 'not a number'"  # a ValueError: its message
    with qtbot.waitSignal(job.failed, timeout=WAIT_MS) as failed:
        job.submit(lambda: 1 / 0)
    assert failed.args[0].startswith("ZeroDivisionError: division by zero") and "Traceback" in failed.args[0]
    assert job.state == "failed" and job.error == failed.args[0]


def test_a_new_start_cancels_the_running_one_and_only_its_outcome_is_reported(qtbot):
    job = Job("latest")
    entered, polls = threading.Event(), []
    got = []
    job.finished.connect(got.append)
    job.cancelled.connect(lambda partial: got.append("cancelled"))
    first = job.start(polling_compute(entered, polls))
    assert entered.wait(WAIT_MS / 1000)
    with qtbot.waitSignal(job.finished, timeout=WAIT_MS):
        job.submit(lambda: "second")
    assert first.should_cancel() and polls == ["seen"]  # the first stopped at its next poll
    assert got == ["second"]  # the superseded start reports nothing


def test_shutdown_stops_every_job_and_service_and_waits(qtbot):
    from raums_gui.app.viewport.mesh_loader import MeshLoader

    jobs = [Job(f"job{k}") for k in range(3)]
    entered = [threading.Event() for _ in jobs]
    polls: list = []
    for job, e in zip(jobs, entered):
        job.start(polling_compute(e, polls))
    assert all(e.wait(WAIT_MS / 1000) for e in entered)
    loader = MeshLoader()  # registers its reader thread
    qtbot.waitUntil(lambda: loader._pool is not None, timeout=WAIT_MS)  # the readers' import is under way
    assert set(jobs) <= set(threads.running())
    assert threads.shutdown(WAIT_MS)
    # when shutdown returns, every thread has ended: nothing is left to be destroyed while running
    assert all(job.token.should_cancel() and job._thread.isFinished() for job in jobs)
    assert polls == ["seen"] * 3
    assert loader._pool is None  # stopped; a later request reads on a new reader thread
    for job in jobs:
        if job.state != "cancelled":
            with qtbot.waitSignal(job.cancelled, timeout=WAIT_MS):
                pass
    qtbot.waitUntil(lambda: not set(jobs) & set(threads.running()), timeout=WAIT_MS)


def test_shutdown_dropping_outcomes_stops_the_jobs_and_reports_nothing(qtbot):
    jobs = [Job(f"dropped{k}") for k in range(2)]
    entered = [threading.Event() for _ in jobs]
    polls: list = []
    outcomes: list = []
    for job, e in zip(jobs, entered):
        for signal in (job.finished, job.cancelled, job.failed):
            signal.connect(outcomes.append)
        job.start(polling_compute(e, polls))
    assert all(e.wait(WAIT_MS / 1000) for e in entered)
    assert threads.shutdown(WAIT_MS, drop_outcomes=True)
    assert all(job._thread.isFinished() for job in jobs) and polls == ["seen"] * 2
    qtbot.waitUntil(lambda: not set(jobs) & set(threads.running()), timeout=WAIT_MS)  # their ends were delivered
    assert outcomes == [] and all(job.state == "idle" for job in jobs)
