"""Studies on a real Dask distributed cluster started on loopback: the same files as on this machine,
and no variant lost when a worker dies during the study."""
import json
import os
import signal

import numpy as np
import pytest

from raums_gui.cli import main
from raums_gui.studies import parse_catalog, parse_spec, prepare, run_study, write_study

from dask_cluster import free_port, start_cluster
from test_selection import CATALOG
from test_study import PLANAR

SPEC = {"format": "raums-study", "version": 1, "problem": "inverse-dynamics", "mode": "random", "samples": 24,
        "seed": 11, "vary": [{"path": "manipulator.links[1].mass", "uniform": [0.5, 2.0]},
                             {"path": "motion.duration", "uniform": [1.0, 2.0]},
                             {"path": "manipulator.links[0].com[0]", "values": [-0.5, -0.45]}]}


@pytest.fixture(scope="module")
def cluster(request):
    """(address, worker processes): a scheduler and two single-thread workers, shared by this
    module's tests (one of them kills a worker)."""
    return start_cluster(request)


def local_files(tmp_path, catalog=None):
    result = run_study(prepare(PLANAR, parse_spec(SPEC), catalog=catalog), workers=1)
    write_study(result, tmp_path / "local")
    return result


def same_files(a, b, names):
    for name in names:
        if name == "study.json":
            da, db = (json.loads((d / name).read_text()) for d in (a, b))
            for d in (da, db):
                d.pop("wall_time_s")
                d.pop("ran_on")
            assert da == db
        else:
            assert (a / name).read_bytes() == (b / name).read_bytes(), name


def test_the_cluster_writes_the_same_files_as_this_machine(tmp_path, cluster):
    address, _ = cluster
    local_files(tmp_path, parse_catalog(CATALOG))
    (tmp_path / "spec.json").write_text(json.dumps(SPEC))
    (tmp_path / "drives.json").write_text(json.dumps(CATALOG))
    assert main(["study", PLANAR, "--spec", str(tmp_path / "spec.json"), "--out", str(tmp_path / "dask"),
                 "--scheduler", address, "--catalog", str(tmp_path / "drives.json")]) == 0
    same_files(tmp_path / "local", tmp_path / "dask", ["variants.csv", "selection.csv", "study.json"])
    assert json.loads((tmp_path / "dask" / "study.json").read_text())["ran_on"] == address


def test_no_scheduler_at_the_address_is_one_line(tmp_path, capsys):
    (tmp_path / "spec.json").write_text(json.dumps(SPEC))
    address = f"tcp://127.0.0.1:{free_port()}"
    assert main(["study", PLANAR, "--spec", str(tmp_path / "spec.json"), "--out", str(tmp_path / "out"),
                 "--scheduler", address]) == 2
    err = capsys.readouterr().err
    assert err.startswith(address) and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists()


def test_a_study_on_the_cluster_can_be_cancelled(cluster):
    from raums_gui.problems import Cancelled

    address, _ = cluster
    seen = []
    with pytest.raises(Cancelled):
        run_study(prepare(PLANAR, parse_spec(SPEC)), scheduler=address,
                  on_progress=lambda done, total: seen.append(done), should_cancel=lambda: bool(seen))
    assert len(seen) == 1 and seen[0] < 24


def _busy_worker(address, workers):
    """The worker process that the scheduler has a task running on, or None."""
    from distributed import Client

    with Client(address, timeout="30s") as client:
        pids = client.run(os.getpid)
        busy = {pids.get(a) for a, keys in client.processing().items() if keys}
    return next((p for p in workers if p.pid in busy and p.poll() is None), None)


def test_a_worker_killed_during_a_study_loses_no_variant(tmp_path, cluster):
    """The worker killed is one the scheduler has a batch running on (50,001-100,001 samples a variant:
    batches take a while), so that batch is lost with it and must run again on the other."""
    address, workers = cluster
    spec = dict(SPEC, vary=SPEC["vary"] + [{"path": "motion.dt", "values": [2e-5]}])
    local = run_study(prepare(PLANAR, parse_spec(spec)), workers=1)
    write_study(local, tmp_path / "local")
    killed = []

    def kill_busy(done, total):
        victim = None if killed or done >= total else _busy_worker(address, workers)
        if victim is not None:
            os.kill(victim.pid, signal.SIGKILL)
            killed.append(victim)

    result = run_study(prepare(PLANAR, parse_spec(spec)), scheduler=address, on_progress=kill_busy)
    assert killed and killed[0].wait() == -signal.SIGKILL
    assert len(result.results) == 24 and all(r.ok for r in result.results)
    write_study(result, tmp_path / "dask")
    same_files(tmp_path / "local", tmp_path / "dask", ["variants.csv", "study.json"])
    assert local.variants == result.variants


def test_every_batch_comes_back_through_on_results(cluster):
    address, _ = cluster
    got = {}

    def keep(round_, start, results):
        assert round_ == 0
        for i, r in enumerate(results):
            assert start + i not in got
            got[start + i] = r

    result = run_study(prepare(PLANAR, parse_spec(SPEC)), scheduler=address, on_results=keep)
    assert sorted(got) == list(range(len(result.results)))
    for k, r in enumerate(result.results):
        assert got[k].status == r.status and np.array_equal(got[k].figures, r.figures)
