"""Where the variants of a study run: this machine (a pool of workers) or a Dask distributed cluster.

Variants go out in batches (:func:`batches`) so that the per-task overhead stays small, and come
back in variant order. Each batch is a pure function of (job, values): a batch lost with a dead
Dask worker is simply run again elsewhere, and the numbers never depend on where it ran.
``on_progress(done, total)`` is called as batches finish; ``should_cancel()`` is polled between
them (:class:`~raums_gui.problems.Cancelled` is raised, pending work cancelled, Dask futures too).
"""
from __future__ import annotations

import math
import multiprocessing
import os
import threading
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, ThreadPoolExecutor, wait
from functools import partial

from ..problems import Cancelled
from .engine import Job, evaluate_batch

BATCHES_PER_WORKER = 4  # enough batches to balance the load, few enough to keep overhead small
MAX_BATCH = 64

_JOB: Job | None = None  # the job of a pool worker process, set once by _init_worker


def default_workers() -> int:
    return os.cpu_count() or 1


def batches(variants: list, workers: int) -> list[list]:
    """Consecutive slices of ``variants``, about BATCHES_PER_WORKER per worker, at most MAX_BATCH long."""
    size = max(1, min(MAX_BATCH, math.ceil(len(variants) / (BATCHES_PER_WORKER * max(workers, 1)))))
    return [variants[k:k + size] for k in range(0, len(variants), size)]


def _init_worker(job: Job) -> None:
    global _JOB
    _JOB = job


def _process_context():
    """``fork`` where it is safe — a POSIX process running one thread (the command line): the
    workers start at once with the kernels already loaded; else ``spawn`` (the workers import
    raums_gui afresh, and a script calling this needs the ``if __name__ == "__main__"`` guard)."""
    if "fork" in multiprocessing.get_all_start_methods() and threading.active_count() == 1:
        return multiprocessing.get_context("fork")
    return multiprocessing.get_context("spawn")


def _pool_batch(batch):
    return evaluate_batch(_JOB, batch)


def _collect(futures: dict, total: int, on_progress, should_cancel, cancel) -> list:
    """Wait for ``futures`` (future → batch index) and return their results in batch order."""
    out = [None] * len(futures)
    pending = set(futures)
    done = 0
    while pending:
        finished, pending = wait(pending, timeout=0.2, return_when=FIRST_COMPLETED)
        for f in finished:
            out[futures[f]] = f.result()
            done += len(out[futures[f]])
        if finished and on_progress is not None:
            on_progress(done, total)
        if should_cancel is not None and should_cancel():
            cancel()
            raise Cancelled(None)
    return [r for batch in out for r in batch]


def run_local(job: Job, variants: list, workers=None, pool="process", on_progress=None, should_cancel=None) -> list:
    """The variants on this machine: in this process for one worker, else a pool of ``workers``
    processes (``pool="process"``, the default: the per-variant scene parsing and validation hold
    the interpreter lock) or threads (``"thread"``: the kernels release it)."""
    workers = workers or default_workers()
    if workers == 1:
        return _collect_serial(job, variants, on_progress, should_cancel)
    if pool == "thread":
        executor, task = ThreadPoolExecutor(workers), partial(evaluate_batch, job)
    else:
        executor = ProcessPoolExecutor(workers, mp_context=_process_context(),
                                       initializer=_init_worker, initargs=(job,))
        task = _pool_batch
    with executor:
        futures = {executor.submit(task, b): k for k, b in enumerate(batches(variants, workers))}
        return _collect(futures, len(variants), on_progress, should_cancel,
                        lambda: executor.shutdown(wait=False, cancel_futures=True))


def _collect_serial(job, variants, on_progress, should_cancel) -> list:
    out = []
    for batch in batches(variants, 1):
        out += evaluate_batch(job, batch)
        if on_progress is not None:
            on_progress(len(out), len(variants))
        if should_cancel is not None and should_cancel():
            raise Cancelled(None)
    return out


def run_dask(job: Job, variants: list, address: str, on_progress=None, should_cancel=None) -> list:
    """The variants on the Dask distributed cluster at ``address`` (``tcp://HOST:PORT``): the job is
    scattered to every worker once, then one task per batch; Dask reruns the tasks of a worker
    that dies. Its workers must be able to import raums_gui."""
    from distributed import Client, as_completed

    with Client(address, timeout="5s") as client:
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        parts = batches(variants, workers)
        job_future = client.scatter(job, broadcast=True, hash=False)
        futures = [client.submit(evaluate_batch, job_future, b, pure=False, retries=2) for b in parts]
        index = {f.key: k for k, f in enumerate(futures)}
        out = [None] * len(parts)
        done = 0
        for f in as_completed(futures):
            out[index[f.key]] = f.result()
            done += len(out[index[f.key]])
            if on_progress is not None:
                on_progress(done, len(variants))
            if should_cancel is not None and should_cancel():
                client.cancel(futures)
                raise Cancelled(None)
        return [r for batch in out for r in batch]
