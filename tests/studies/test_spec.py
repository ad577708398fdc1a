"""Study specs: grid and random expansion, paths into a scene document, and every bad spec's one line."""
import json
import os

import numpy as np
import pytest

from raums_gui.cli import main
from raums_gui.studies.spec import parse_path, parse_spec, variant_document

SCENES = os.path.join(os.path.dirname(__file__), "..", "..", "scenes")
PUMA = os.path.join(SCENES, "puma560.json")


def spec(mode="grid", vary=None, **extra):
    doc = {"format": "raums-study", "version": 1, "problem": "inverse-dynamics", "mode": mode,
           "vary": vary if vary is not None else [{"path": "motion.duration", "values": [1.0, 2.0]}]}
    doc.update(extra)
    return doc


def test_grid_is_the_product_with_the_last_entry_fastest():
    s = parse_spec(spec(vary=[{"path": "manipulator.links[5].mass", "values": [0.0, 1.0, 2.5]},
                              {"path": "motion.duration", "range": [1.0, 3.0, 5]}]))
    durations = np.linspace(1.0, 3.0, 5)
    expected = [(m, float(d)) for m in (0.0, 1.0, 2.5) for d in durations]
    assert s.variants() == expected
    assert s.total == 15


def test_random_draws_every_entry_in_order_from_the_seeded_generator():
    vary = [{"path": "manipulator.links[2].mass", "uniform": [4.0, 5.0]},
            {"path": "manipulator.links[1].com[0]", "normal": [0.02, 0.001]},
            {"path": "manipulator.links[5].mass", "values": [0.0, 1.0, 2.5]}]
    s = parse_spec(spec("random", vary, samples=50, seed=7))
    rng = np.random.default_rng(7)
    expected = [(rng.uniform(4.0, 5.0), rng.normal(0.02, 0.001), rng.choice([0.0, 1.0, 2.5])) for _ in range(50)]
    assert s.variants() == expected
    assert parse_spec(spec("random", vary, samples=50, seed=7)).variants() == expected
    assert parse_spec(spec("random", vary, samples=3)).variants()[0] != expected[0]  # seed 0 by default
    assert parse_spec(spec("random", vary, samples=3)).seed == 0


def test_paths_parse_as_error_messages_name_places():
    assert parse_path("manipulator.links[2].inertia.ixx") == ("manipulator", "links", 2, "inertia", "ixx")
    assert parse_path("environment[3].pose.xyz[0]") == ("environment", 3, "pose", "xyz", 0)
    for bad in ("", "[0]", "a..b", "a.[0]", "a b", 3, None):
        assert parse_path(bad) is None


def test_a_variant_copies_only_what_it_changes():
    doc = json.load(open(PUMA))
    before = json.dumps(doc)
    s = parse_spec(spec(vary=[{"path": "manipulator.links[5].mass", "values": [3.0]},
                              {"path": "manipulator.links[5].drive.torque_limit", "values": [9.0]}]))
    out = variant_document(doc, s.entries, s.variants()[0])
    assert json.dumps(doc) == before
    assert out["manipulator"]["links"][5]["mass"] == 3.0
    assert out["manipulator"]["links"][5]["drive"]["torque_limit"] == 9.0
    assert out["manipulator"]["links"][4] is doc["manipulator"]["links"][4]
    assert out["environment"] is doc["environment"]


def _write(tmp_path, doc):
    p = tmp_path / "study.json"
    p.write_text(json.dumps(doc) if not isinstance(doc, str) else doc)
    return p


BAD = [
    (spec(vary=[{"path": "manipulator.links[9].mass", "values": [1.0]}]), "vary[0] (manipulator.links[9].mass)", "not in the scene"),
    (spec(vary=[{"path": "motion.duration", "values": [1.0]}, {"path": "manipulator.links[0].masss", "values": [1.0]}]),
     "vary[1] (manipulator.links[0].masss)", "not in the scene"),
    (spec(vary=[{"path": "manipulator.links[0].name", "values": [1.0]}]), "vary[0] (manipulator.links[0].name)", "no number"),
    (spec(vary=[{"path": "manipulator.links[0].com[3]", "values": [1.0]}]), "vary[0] (manipulator.links[0].com[3])", "not in the scene"),
    (spec(vary=[{"path": "manipulator.links[0].joint.origin", "values": [1.0]}]), "vary[0] (manipulator.links[0].joint.origin)",
     "not in the scene"),
    (spec(vary=[{"path": "motion.duration", "range": [1.0, 3.0, 0]}]), "vary[0] (motion.duration).range", "count"),
    (spec(mode="sobol"), "mode", "unknown mode"),
    (spec(vary=[{"path": "motion.duration", "uniform": [1.0, 2.0]}]), "vary[0] (motion.duration)", "not allowed in grid mode"),
    (spec("random", [{"path": "motion.duration", "range": [1.0, 2.0, 3]}], samples=4), "vary[0] (motion.duration)",
     "not allowed in random mode"),
    (spec("random", [{"path": "motion.duration", "uniform": [1.0, 2.0]}]), "samples", "whole number"),
    (spec(problem="statics"), "problem", "unknown problem"),
    (spec(vary=[]), "vary", "non-empty"),
    (spec(vary=[{"path": "motion.duration", "values": [1.0]}, {"path": "motion.duration", "values": [2.0]}]),
     "vary[1] (motion.duration)", "same path"),
    ("{not json", "", "not valid JSON"),
]


@pytest.mark.parametrize("doc,place,problem", BAD)
def test_each_bad_spec_gets_one_line_and_nothing_is_written(tmp_path, capsys, doc, place, problem):
    path = _write(tmp_path, doc)
    out = tmp_path / "out"
    assert main(["study", PUMA, "--spec", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1
    assert err.startswith(f"{path}: {place}" if place else f"{path}: ")
    assert problem in err
    assert not out.exists()


def test_an_optional_key_the_scene_format_defines_may_be_varied(tmp_path, capsys):
    # the PUMA's drives give no torque_limit: the scene format defines it, so it may be set
    path = _write(tmp_path, spec(vary=[{"path": "manipulator.links[1].drive.torque_limit", "values": [50.0, 60.0]}]))
    out = tmp_path / "out"
    assert main(["study", PUMA, "--spec", str(path), "--out", str(out), "--workers", "1"]) == 0, capsys.readouterr().err
    assert (out / "variants.csv").read_text().splitlines()[0].split(",")[1] == "manipulator.links[1].drive.torque_limit"


def test_the_progress_line_shows_done_total_rate_and_time_left():
    import io

    from raums_gui.studies.cli import Progress

    buf = io.StringIO()
    p = Progress(buf)
    p(3, 12)
    p(12, 12)
    p.close()
    lines = buf.getvalue().split("\r")
    assert lines[1].startswith("3/12 variants ") and "/s" in lines[1] and "left" in lines[1]
    assert lines[2].startswith("12/12 variants ") and "0:00 left" in lines[2] and buf.getvalue().endswith("\n")


def test_a_study_can_be_cancelled_between_batches():
    from raums_gui.problems import Cancelled
    from raums_gui.studies import prepare, run_study

    s = parse_spec(spec(vary=[{"path": "motion.duration", "range": [1.0, 2.0, 200]}]))
    seen = []
    with pytest.raises(Cancelled):
        run_study(prepare(PUMA, s), workers=1, on_progress=lambda done, total: seen.append(done),
                  should_cancel=lambda: bool(seen))
    assert seen == [seen[0]] and seen[0] < 200


def test_workers_must_be_at_least_one(tmp_path, capsys):
    path = _write(tmp_path, spec())
    assert main(["study", PUMA, "--spec", str(path), "--out", str(tmp_path / "out"), "--workers", "0"]) == 2
    assert "--workers" in capsys.readouterr().err and not (tmp_path / "out").exists()


def test_a_problem_the_scene_cannot_pose_is_a_bad_spec(tmp_path, capsys):
    doc = json.load(open(PUMA))
    del doc["simulation"]
    scene = tmp_path / "no_sim.json"
    scene.write_text(json.dumps(doc))
    path = _write(tmp_path, spec(problem="forward-dynamics"))
    assert main(["study", str(scene), "--spec", str(path), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"{path}: problem: forward-dynamics needs the scene's simulation") and not (tmp_path / "out").exists()
