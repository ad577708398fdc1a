"""``raums study SCENE --spec STUDY.json --out DIR [--scheduler ADDRESS] [--workers N] [--catalog DRIVES.json]
[--keep-tables]``.

Everything is checked before anything runs or is written: a bad spec or catalog ends with exit
status 2 and one line naming the file, the entry and the problem. On a terminal a progress line
shows the variants done, the rate and the time left.
"""
from __future__ import annotations

import os
import sys
import time

EXIT_BAD_INPUT = 2


def add_study_parser(sub) -> None:
    """The ``study`` subcommand on the ``raums`` subparsers ``sub``."""
    s = sub.add_parser("study", help="many variants of a scene (here or on a Dask cluster), and drives from a catalog")
    s.add_argument("scene")
    s.add_argument("--spec", required=True, help="the study (raums-study JSON)")
    s.add_argument("--out", required=True, help="folder for variants.csv, study.json, selection.csv")
    s.add_argument("--scheduler", help="a Dask distributed scheduler, tcp://HOST:PORT (default: this machine)")
    s.add_argument("--workers", type=int, help="workers on this machine (default: all cores)")
    s.add_argument("--catalog", help="drive catalog (raums-drives JSON): choose a motor and gear per joint")
    s.add_argument("--drive-masses", action="store_true",
                   help="with --catalog: add the chosen drives' masses to their links and choose again until the choice holds")
    s.add_argument("--pool", choices=["process", "thread"], default="process",
                   help="local workers as processes (default, measured faster) or threads")
    s.add_argument("--keep-tables", action="store_true",
                   help="also write each variant's result table (DIR/tables/variant_00000.csv, as raums solve writes it)")


class Progress:
    """``done/total variants, rate, time left`` on one rewritten terminal line (stderr)."""

    def __init__(self, stream=sys.stderr):
        self.stream = stream
        self.start = time.perf_counter()
        self.shown = False

    def __call__(self, done: int, total: int) -> None:
        elapsed = time.perf_counter() - self.start
        rate = done / elapsed if elapsed > 0 else 0.0
        left = (total - done) / rate if rate > 0 else float("nan")
        eta = f"{int(left) // 60}:{int(left) % 60:02d} left" if left == left else "--:-- left"
        self.stream.write(f"\r{done}/{total} variants  {rate:.1f}/s  {eta}   ")
        self.stream.flush()
        self.shown = True

    def close(self) -> None:
        if self.shown:
            self.stream.write("\n")


def _fail(message: str) -> int:
    print(message.splitlines()[0], file=sys.stderr)
    return EXIT_BAD_INPUT


def run_study_command(a) -> int:
    """The ``study`` subcommand (SceneError from the scene file is left to the caller)."""
    from .catalog import load_catalog
    from .output import table_writer, write_study
    from .spec import SpecError, load_spec
    from .study import prepare, run_study

    if a.workers is not None and a.workers < 1:
        return _fail(f"raums study: --workers must be at least 1, got {a.workers}")
    if a.drive_masses and not a.catalog:
        return _fail("raums study: --drive-masses needs --catalog")
    if os.path.exists(a.out) and not os.path.isdir(a.out):
        return _fail(f"{a.out}: exists and is not a folder")
    try:
        spec = load_spec(a.spec)
        catalog = load_catalog(a.catalog) if a.catalog else None
        study = prepare(a.scene, spec, a.spec, catalog)
    except SpecError as e:
        return _fail(str(e))
    progress = Progress() if sys.stderr.isatty() else None
    tables = table_writer(os.path.join(a.out, "tables")) if a.keep_tables else None
    try:
        result = run_study(study, scheduler=a.scheduler, workers=a.workers, pool=a.pool,
                           drive_masses=a.drive_masses, on_progress=progress, on_results=tables,
                           keep_tables=a.keep_tables)
    except OSError as e:  # no scheduler at that address
        return _fail(f"{a.scheduler or 'raums study'}: {e}")
    finally:
        if progress is not None:
            progress.close()
    write_study(result, a.out)
    total = len(result.results)
    line = (f"{a.out}: {total} variants ({result.ok_count} ok, {total - result.ok_count} failed) in "
            f"{result.wall_time_s:.3g} s on {result.ran_on}")
    if result.rounds:
        line += f"; drive choice {'settled' if result.converged else 'not settled'} after {len(result.rounds)} rounds"
    print(line)
    return 0
