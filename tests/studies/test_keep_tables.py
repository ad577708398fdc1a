"""``raums study --keep-tables``: one result table per variant, byte for byte the table that
``raums solve`` writes for the variant's scene; a refused variant has none."""
import json
import os

import pytest

from raums_gui.cli import main
from raums_gui.studies import load_spec
from raums_gui.studies.spec import variant_document

SCENES = os.path.join(os.path.dirname(__file__), "..", "..", "scenes")
PLANAR = os.path.join(SCENES, "planar_2link.json")


def write_spec(tmp_path, vary, method="newton-euler"):
    p = tmp_path / "study.json"
    p.write_text(json.dumps({"format": "raums-study", "version": 1, "problem": "inverse-dynamics", "method": method,
                             "mode": "grid", "vary": vary}))
    return p


@pytest.mark.parametrize("workers", ["1", "2"])
def test_each_variant_table_is_what_solve_writes(tmp_path, workers):
    spec = write_spec(tmp_path, [{"path": "manipulator.links[1].mass", "values": [0.5, -1.0, 1.5]},
                                 {"path": "motion.duration", "values": [0.5, 0.7]}])
    out = tmp_path / "out"
    assert main(["study", PLANAR, "--spec", str(spec), "--out", str(out), "--workers", workers, "--pool", "thread",
                 "--keep-tables"]) == 0
    with open(PLANAR, encoding="utf-8") as f:
        document = json.load(f)
    entries = load_spec(spec).entries
    variants = load_spec(spec).variants()
    kept = sorted(os.listdir(out / "tables"))
    assert kept == [f"variant_{k:05d}.csv" for k in (0, 1, 4, 5)]  # variants 2, 3 (a negative mass) are refused
    for name in kept:
        k = int(name[8:13])
        scene = tmp_path / f"variant_{k}.json"
        scene.write_text(json.dumps(variant_document(document, entries, variants[k])))
        solved = tmp_path / f"solved_{k}.csv"
        assert main(["solve", str(scene), "--problem", "inverse-dynamics", "--method", "newton-euler",
                     "--out", str(solved), "--quiet"]) == 0
        assert (out / "tables" / name).read_bytes() == solved.read_bytes(), name


def test_without_the_option_there_are_no_tables(tmp_path):
    spec = write_spec(tmp_path, [{"path": "motion.duration", "values": [0.5]}])
    assert main(["study", PLANAR, "--spec", str(spec), "--out", str(tmp_path / "out"), "--workers", "1"]) == 0
    assert not (tmp_path / "out" / "tables").exists()
