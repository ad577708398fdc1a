"""A real Dask distributed cluster on loopback for the tests: a scheduler and single-thread
workers started as processes (no nanny, so a worker's process id is the worker), stopped by
process id when the requesting fixture ends."""
import os
import signal
import socket
import subprocess
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
DASK = os.path.join(os.path.dirname(sys.executable), "dask")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_cluster(request, n_workers: int = 2):
    """(address, worker processes) of a new cluster; skips the test when the ``dask`` command
    is not installed next to this Python."""
    if not os.path.exists(DASK):
        pytest.skip("the dask command is not installed next to this Python")
    env = dict(os.environ, PYTHONPATH=ROOT)
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    procs = []

    def stop():
        for p in reversed(procs):
            if p.poll() is None:
                os.kill(p.pid, signal.SIGKILL)
            p.wait()

    request.addfinalizer(stop)
    quiet = dict(env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    procs.append(subprocess.Popen([DASK, "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"], **quiet))
    workers = [subprocess.Popen([DASK, "worker", address, "--nthreads", "1", "--no-nanny", "--no-dashboard"], **quiet)
               for _ in range(n_workers)]
    procs.extend(workers)
    from distributed import Client

    with Client(address, timeout="60s") as client:
        client.wait_for_workers(n_workers, timeout=120)
    return address, workers
