"""Probe the command line with mutated bundled scenes, as a careless or hostile user would.

Each case mutates one bundled scene (seeded): values replaced by huge, tiny, non-finite or
wrongly typed ones, keys dropped or doubled, the text truncated, bytes flipped. Then it runs
``raums check`` or ``raums solve`` on it in a real process with a timeout, and counts:

- clean: exit 0 with a finite result table, or exit 2 with one line naming the file (nothing
  written, the input untouched);
- crashes: a traceback, any other exit status, more than one line, a non-finite table, a
  changed input or a file written on refusal;
- hangs: no answer within the timeout.

    python scripts/probe_bad_input.py --cases 300 --seed 1 --jobs 2 --timeout 120
"""
from __future__ import annotations

import argparse
import csv
import json
import math
import os
import random
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ODD = [None, True, "", "x" * 5000, "\udfffwall", [], {}, 0, -1, 10**400, "9" * 5000, 1e308, -1e308, 5e-324, 1e-300,
       1e15, 2.0**63, float("nan"), float("inf"), 1e7, 1e200]


def _leaves(node, path=()):
    """(path, value) of every element below ``node``."""
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
    for k, v in items:
        yield path + (k,), v
        yield from _leaves(v, path + (k,))


def mutate(doc: dict, rng: random.Random) -> str:
    """The text of a mutated copy of the scene document ``doc``."""
    doc = json.loads(json.dumps(doc))
    for _ in range(rng.randint(1, 3)):
        places = [p for p, _ in _leaves(doc)]
        if not places:
            break
        path = rng.choice(places)
        parent = doc
        for k in path[:-1]:
            parent = parent[k]
        op = rng.random()
        if op < 0.3:
            del parent[path[-1]]
        else:
            parent[path[-1]] = rng.choice(ODD)
    text = json.dumps(doc, indent=1)
    op = rng.random()
    if op < 0.1:
        text = text[: rng.randrange(len(text))]  # truncated
    elif op < 0.2:
        k = text.find('"mass": ')
        text = text if k < 0 else text[:k] + '"mass": 1e3, ' + text[k:]  # a key twice
    elif op < 0.25:
        raw = bytearray(text.encode("utf-8"))
        raw[rng.randrange(len(raw))] = rng.randrange(256)  # a flipped byte
        return raw.decode("utf-8", "surrogateescape")
    return text


def _finite_table(path: Path) -> bool:
    with open(path, encoding="utf-8") as f:
        rows = list(csv.reader(f))
    numeric = [k for k, h in enumerate(rows[0]) if not h.startswith(("motion", "contact"))]
    return all(math.isfinite(float(row[k])) for row in rows[1:] for k in numeric if row[k] != "")


def run_case(k: int, seed: int, timeout: float) -> tuple[str, str]:
    """(outcome, detail) of case ``k``: outcome is clean, crash or hang."""
    rng = random.Random(seed * 1_000_003 + k)
    scene_name = rng.choice(sorted(p.name for p in (ROOT / "scenes").glob("*.json")))
    text = mutate(json.loads((ROOT / "scenes" / scene_name).read_text(encoding="utf-8")), rng)
    command = rng.choice(["check", "inverse-dynamics", "forward-dynamics"])
    with tempfile.TemporaryDirectory() as folder:
        scene = Path(folder) / scene_name
        scene.write_bytes(text.encode("utf-8", "surrogateescape"))
        before = scene.read_bytes()
        out = Path(folder) / "r.csv"
        args = ["check", scene] if command == "check" else ["solve", scene, "--problem", command, "--out", out, "--quiet"]
        env = dict(os.environ, PYTHONPATH=str(ROOT))
        try:
            r = subprocess.run([sys.executable, "-m", "raums_gui.cli", *map(str, args)], capture_output=True,
                               text=True, errors="backslashreplace", timeout=timeout, env=env, cwd=folder)
        except subprocess.TimeoutExpired:
            return "hang", f"case {k}: {command} {scene_name}"
        lines = r.stderr.strip().splitlines()
        where = f"case {k}: {command} {scene_name}: exit {r.returncode}: {r.stderr.strip()[-300:]}"
        if scene.read_bytes() != before or "Traceback" in r.stderr:
            return "crash", where
        if r.returncode == 2:
            ok = len(lines) == 1 and str(scene) in lines[0] and sorted(os.listdir(folder)) == [scene.name]
            return ("clean", "") if ok else ("crash", where)
        if r.returncode == 0:
            ok = command == "check" or _finite_table(out)
            return ("clean", "") if ok else ("crash", where)
        return "crash", where


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cases", type=int, default=300)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--timeout", type=float, default=120.0, help="seconds before a run counts as a hang")
    a = p.parse_args(argv)
    with ThreadPoolExecutor(a.jobs) as pool:
        results = list(pool.map(lambda k: run_case(k, a.seed, a.timeout), range(a.cases)))
    counts = {o: sum(1 for r, _ in results if r == o) for o in ("clean", "crash", "hang")}
    print(f"cases {a.cases}, clean {counts['clean']}, crashes {counts['crash']}, hangs {counts['hang']}")
    for outcome, detail in results:
        if outcome != "clean":
            print(f"  {outcome}: {detail}")
    return 0 if counts["clean"] == a.cases else 1


if __name__ == "__main__":
    sys.exit(main())
