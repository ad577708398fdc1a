"""Where the variants of a study run: this machine (a pool of workers) or a Dask distributed cluster.

Variants go out in batches (:func:`batches`) so that the per-task overhead stays small, and come
back in variant order. Each batch is a pure function of (job, values): a batch lost with a dead
Dask worker is simply run again elsewhere, and the numbers never depend on where it ran.
``on_progress(done, total)`` is called as batches finish, and ``on_results(start, results)`` with
each finished batch (``results[i]`` is variant ``start + i``; batches may finish out of order);
``should_cancel()`` is polled at least every 0.2 s (:class:`~raums_gui.problems.Cancelled` is
raised at once, pending work cancelled, Dask futures too; batches already running in pool
processes finish unobserved).
"""
from __future__ import annotations

import math
import multiprocessing
import os
import threading
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, ThreadPoolExecutor, wait
from functools import partial

from ..problems import Cancelled
from .engine import Job, evaluate_batch

BATCHES_PER_WORKER = 4  # enough batches to balance the load, few enough to keep overhead small
MAX_BATCH = 64
SERIAL_BATCH = 8  # in the calling process: a cancel is seen after at most this many variants
POLL_S = 0.2  # how often a pool's or a cluster's wait looks at should_cancel
START_S = {"fork": 0.3, "spawn": 3.0, "forkserver": 3.0}  # s a pool of processes takes to start (a spawned one
# imports raums_gui and loads the kernels afresh); an upper estimate on a loaded machine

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


def _starts(parts: list) -> list:
    """The variant index of each batch's first variant."""
    return [sum(len(p) for p in parts[:k]) for k in range(len(parts))]


def _collect(futures: dict, parts: list, on_progress, should_cancel, cancel, on_results=None, wait_some=wait) -> list:
    """Wait for ``futures`` (future → batch index into ``parts``; ``wait_some`` is
    ``concurrent.futures.wait`` or its Dask equivalent) and return their results in variant order."""
    out = [None] * len(futures)
    starts = _starts(parts)
    total = sum(len(p) for p in parts)
    pending = set(futures)
    done = 0
    while pending:
        finished, pending = wait_some(pending, timeout=POLL_S, return_when=FIRST_COMPLETED)
        for f in finished:
            k = futures[f]
            out[k] = f.result()
            done += len(out[k])
            if on_results is not None:
                on_results(starts[k], out[k])
        if finished and on_progress is not None:
            on_progress(done, total)
        if should_cancel is not None and should_cancel():
            cancel()
            raise Cancelled(None)
    return [r for batch in out for r in batch]


def pool_pays_off(seconds_a_variant: float, remaining: int, workers: int, context) -> bool:
    """Whether ``workers`` pool processes finish ``remaining`` variants of ``seconds_a_variant``
    sooner than this process alone, counting their start (:data:`START_S`, by start method)."""
    serial = seconds_a_variant * remaining
    return serial / workers + START_S[context.get_start_method()] < serial


def run_local(job: Job, variants: list, workers=None, pool="process", on_progress=None, should_cancel=None,
              on_results=None) -> list:
    """The variants on this machine: in this process for one worker, else a pool of ``workers``
    processes (``pool="process"``, the default: the per-variant scene parsing and validation hold
    the interpreter lock) or threads (``"thread"``: the kernels release it). With ``workers``
    None (all cores) the first variant (the worker's setup) and the next batch (timed, in CPU
    time) run in this process, and the rest too unless a process pool pays off at the time
    measured (:func:`pool_pays_off`)."""
    probe = []
    if workers is None and pool == "process" and default_workers() > 1 and len(variants) > 1:
        probe = _collect_serial(job, variants[:1], None, should_cancel, on_results)
        timed = variants[1:1 + SERIAL_BATCH]
        t0 = time.thread_time()  # CPU time: what a variant costs whatever else loads the machine
        probe += evaluate_batch(job, timed)
        seconds = (time.thread_time() - t0) / len(timed)
        if on_results is not None:
            on_results(1, probe[1:])
        if on_progress is not None:
            on_progress(len(probe), len(variants))
        if should_cancel is not None and should_cancel():
            raise Cancelled(None)
        if len(probe) == len(variants):
            return probe
        if not pool_pays_off(seconds, len(variants) - len(probe), default_workers(), _process_context()):
            rest = _collect_serial(job, variants[len(probe):], _shifted(on_progress, len(probe), len(variants)),
                                   should_cancel, _shifted_results(on_results, len(probe)))
            return probe + rest
    workers = workers or default_workers()
    if workers == 1:
        return _collect_serial(job, variants, on_progress, should_cancel, on_results)
    if pool == "thread":
        executor, task = ThreadPoolExecutor(workers), partial(evaluate_batch, job)
    else:
        executor = ProcessPoolExecutor(workers, mp_context=_process_context(),
                                       initializer=_init_worker, initargs=(job,))
        task = _pool_batch
    rest = variants[len(probe):]
    parts = batches(rest, workers)
    try:
        futures = {executor.submit(task, b): k for k, b in enumerate(parts)}
        return probe + _collect(futures, parts, _shifted(on_progress, len(probe), len(variants)), should_cancel,
                                lambda: executor.shutdown(wait=False, cancel_futures=True),
                                _shifted_results(on_results, len(probe)))
    finally:  # every future is done, or the study was cancelled: nothing to wait for
        executor.shutdown(wait=False, cancel_futures=True)


def _shifted(on_progress, done: int, total: int):
    """``on_progress`` of the variants after the first ``done`` (of ``total`` in all)."""
    if on_progress is None or not done:
        return on_progress
    return lambda k, _rest: on_progress(done + k, total)


def _shifted_results(on_results, start: int):
    if on_results is None or not start:
        return on_results
    return lambda k, results: on_results(start + k, results)


def _collect_serial(job, variants, on_progress, should_cancel, on_results) -> list:
    out = []
    for k in range(0, len(variants), SERIAL_BATCH):
        results = evaluate_batch(job, variants[k:k + SERIAL_BATCH])
        out += results
        if on_results is not None:
            on_results(k, results)
        if on_progress is not None:
            on_progress(len(out), len(variants))
        if should_cancel is not None and should_cancel():
            raise Cancelled(None)
    return out


def run_dask(job: Job, variants: list, address: str, on_progress=None, should_cancel=None, on_results=None) -> list:
    """The variants on the Dask distributed cluster at ``address`` (``tcp://HOST:PORT``): the job is
    scattered to every worker once, then one task per batch; Dask reruns the tasks of a worker
    that dies. Its workers must be able to import raums_gui."""
    from distributed import Client, wait as dask_wait

    def wait_some(pending, timeout, return_when):
        try:
            done, pending = dask_wait(pending, timeout=timeout, return_when=return_when)
        except TimeoutError:  # nothing finished within the timeout
            return set(), pending
        return set(done), set(pending)

    with Client(address, timeout="5s") as client:
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        parts = batches(variants, workers)
        job_future = client.scatter(job, broadcast=True, hash=False)
        futures = {client.submit(evaluate_batch, job_future, b, pure=False, retries=2): k for k, b in enumerate(parts)}
        return _collect(futures, parts, on_progress, should_cancel, lambda: client.cancel(list(futures)),
                        on_results, wait_some)
