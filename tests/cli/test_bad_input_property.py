"""Property: whatever is done to a bundled scene — keys dropped, types changed, huge, tiny or
non-finite numbers, long strings, odd Unicode — ``raums check`` and ``raums solve`` give a
finite result (exit 0) or exit 2 with one line naming the file, writing nothing and leaving the
input as it was.

The command's ``main()`` runs in-process here (the real processes are in test_bad_input.py).
Profiles: ``ci`` (default: fixed seed, 100 examples) and ``release`` (fixed seed, 2,000
examples; ``HYPOTHESIS_PROFILE=release``, see docs/limits.md).
"""
import contextlib
import csv
import io
import json
import math
import os
import tempfile
from pathlib import Path

from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from bad_input import SCENES
from raums_gui.cli import main

settings.register_profile("ci", max_examples=100, derandomize=True, deadline=None, database=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("release", max_examples=2000, derandomize=True, deadline=None, database=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

NAMES = sorted(p.stem for p in SCENES.glob("*.json"))
ODD = [None, True, False, "", "x" * 10_000, "\udfffwall", "\u202eevil", "名前", "\U0001F916", [], {}, [[[]]],
       0, -1, 1, 10**400, -(10**30), 1e308, -1e308, 5e-324, float("nan"), float("inf"), -float("inf"), 1e15, 2.0**63]


def _paths(doc):
    """Every place in a JSON document, as a list of keys and indices (the root excluded)."""
    out, stack = [], [()]
    while stack:
        path = stack.pop()
        node = doc
        for k in path:
            node = node[k]
        items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
        for k, _ in items:
            out.append(path + (k,))
            stack.append(path + (k,))
    return out


@st.composite
def mutated_scene(draw):
    name = draw(st.sampled_from(NAMES))
    doc = json.loads((SCENES / f"{name}.json").read_text(encoding="utf-8"))
    for _ in range(draw(st.integers(1, 3))):
        paths = _paths(doc)
        if not paths:
            break
        path = draw(st.sampled_from(paths))
        parent = doc
        for k in path[:-1]:
            parent = parent[k]
        if draw(st.booleans()):
            del parent[path[-1]]
        else:
            parent[path[-1]] = draw(st.sampled_from(ODD) | st.floats(allow_nan=True, allow_infinity=True)
                                    | st.floats(-10.0, 10.0))  # plausible numbers too: results must be finite
    return name, doc


def _run(args):
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        code = main([str(a) for a in args])
    return code, err.getvalue()


def _finite_table(path: Path) -> bool:
    with open(path, encoding="utf-8") as f:
        rows = list(csv.reader(f))
    head = rows[0]
    numeric = [k for k, h in enumerate(head) if not h.startswith("motion") and not h.startswith("contact")]
    return all(math.isfinite(float(row[k])) for row in rows[1:] for k in numeric if row[k] != "")


@given(mutated_scene(), st.sampled_from(["check", "inverse-dynamics", "forward-dynamics"]))
def test_mutated_scene_gets_a_clear_answer(case, command):
    name, doc = case
    with tempfile.TemporaryDirectory() as folder:
        scene = Path(folder) / f"{name}.json"
        scene.write_text(json.dumps(doc), encoding="utf-8")
        before = scene.read_bytes()
        out = Path(folder) / "r.csv"
        args = ["check", scene] if command == "check" else ["solve", scene, "--problem", command, "--out", out,
                                                              "--quiet"]
        code, err = _run(args)
        event(f"{command}: exit {code}")  # --hypothesis-show-statistics shows the mix
        assert scene.read_bytes() == before
        assert code in (0, 2), err
        if code == 2:
            lines = err.strip().splitlines()
            assert len(lines) == 1 and str(scene) in lines[0], err
            assert sorted(os.listdir(folder)) == [scene.name]  # nothing written, no temporaries
        elif command != "check":
            assert _finite_table(out)
