"""Grid and random studies of the planar 2-link arm against its closed-form dynamics; bad variants;
the same files from every local pool; the report's study section."""
import csv
import json
import os

import numpy as np
import pytest

from raums_gui.cli import main
from raums_gui.studies import parse_spec, prepare, run_study, write_study

SCENES = os.path.join(os.path.dirname(__file__), "..", "..", "scenes")
PLANAR = os.path.join(SCENES, "planar_2link.json")
G = 9.81
L1, L2, M1 = 1.0, 0.8, 2.0
Q0 = np.array([-np.pi / 2, 0.0])
Q1 = np.array([np.pi / 4, np.pi / 2])


def closed_form(m2: float, T: float, dt=0.01):
    """τ, q̇, q̈ (S, 2) of the planar arm of uniform rods (link 2 of mass m2) along the scene's
    quintic from Q0 to Q1 in T s, sampled at 0, dt, … and T."""
    k = np.arange(int(np.floor(T / dt)) + 2) * dt
    t = np.append(k[k < T - 1e-9], T)
    u = (t / T)[:, None]
    d = Q1 - Q0
    q = Q0 + d * u**3 * (10 - 15 * u + 6 * u**2)
    qd = d * 30 * u**2 * (1 - u) ** 2 / T
    qdd = d * 60 * u * (1 - u) * (1 - 2 * u) / T**2
    c1, c2 = L1 / 2, L2 / 2
    I1, I2 = M1 * L1**2 / 12, 1.5 * L2**2 / 12  # the scene's inertias (of m2 = 1.5 kg) stay as they are
    cos2, sin2 = np.cos(q[:, 1]), np.sin(q[:, 1])
    m11 = I1 + I2 + M1 * c1**2 + m2 * (L1**2 + c2**2 + 2 * L1 * c2 * cos2)
    m12 = I2 + m2 * (c2**2 + L1 * c2 * cos2)
    m22 = I2 + m2 * c2**2
    h = m2 * L1 * c2 * sin2
    g2 = m2 * c2 * G * np.cos(q[:, 0] + q[:, 1])
    g1 = (M1 * c1 + m2 * L1) * G * np.cos(q[:, 0]) + g2
    tau1 = m11 * qdd[:, 0] + m12 * qdd[:, 1] - h * (2 * qd[:, 0] * qd[:, 1] + qd[:, 1] ** 2) + g1
    tau2 = m12 * qdd[:, 0] + m22 * qdd[:, 1] + h * qd[:, 0] ** 2 + g2
    return np.column_stack([tau1, tau2]), qd, qdd


def figures(m2, T) -> dict:
    tau, qd, qdd = closed_form(m2, T)
    out = {}
    for j in range(2):
        out.update({f"peak_tau{j + 1}": np.abs(tau[:, j]).max(), f"rms_tau{j + 1}": np.sqrt(np.mean(tau[:, j] ** 2)),
                    f"peak_qd{j + 1}": np.abs(qd[:, j]).max(), f"peak_qdd{j + 1}": np.abs(qdd[:, j]).max(),
                    f"peak_power{j + 1}": np.abs(tau[:, j] * qd[:, j]).max()})
    return out


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def write_spec(tmp_path, doc, name="study.json"):
    p = tmp_path / name
    p.write_text(json.dumps({"format": "raums-study", "version": 1, "problem": "inverse-dynamics", **doc}))
    return p


def check_rows(rows, spec_values):
    # the arm hangs straight down at t = 0 (tip 0.2 m above the floor, capsule radius 0.04 m) and only rises
    for k, (row, (m2, T)) in enumerate(zip(rows, spec_values)):
        assert row["variant"] == str(k) and row["status"] == "ok"
        assert float(row["manipulator.links[1].mass"]) == m2 and float(row["motion.duration"]) == T
        for name, value in figures(m2, T).items():
            assert float(row[name]) == pytest.approx(value, rel=1e-9, abs=1e-9), (k, name)
        assert float(row["min_distance"]) == pytest.approx(0.16, abs=1e-9)
        assert row["contact"] == "0"


def test_a_grid_study_matches_the_closed_form(tmp_path):
    spec = write_spec(tmp_path, {"mode": "grid", "vary": [{"path": "manipulator.links[1].mass", "values": [0.5, 1.5]},
                                                          {"path": "motion.duration", "range": [1.0, 2.0, 3]}]})
    assert main(["study", PLANAR, "--spec", str(spec), "--out", str(tmp_path / "out"), "--workers", "1"]) == 0
    rows = read_rows(tmp_path / "out" / "variants.csv")
    check_rows(rows, [(m, T) for m in (0.5, 1.5) for T in (1.0, 1.5, 2.0)])
    study = json.loads((tmp_path / "out" / "study.json").read_text())
    assert study["variants"] == {"total": 6, "ok": 6, "failed": 0}
    assert study["ran_on"] == "local" and study["scene"] == "Planar 2-link arm (uniform thin rods, vertical plane)"
    assert study["spec"]["mode"] == "grid"
    for name in figures(0.5, 1.0):
        col = [float(r[name]) for r in rows]
        assert study["envelope"][name] == {"value": max(col), "variant": int(np.argmax(col))}


def test_a_random_study_matches_the_closed_form():
    rng = np.random.default_rng(3)
    expected = [(rng.uniform(0.5, 2.0), float(rng.choice([1.0, 1.25]))) for _ in range(5)]
    spec = parse_spec({"format": "raums-study", "version": 1, "problem": "inverse-dynamics", "mode": "random",
                       "samples": 5, "seed": 3, "vary": [{"path": "manipulator.links[1].mass", "uniform": [0.5, 2.0]},
                                                         {"path": "motion.duration", "values": [1.0, 1.25]}]})
    result = run_study(prepare(PLANAR, spec), workers=1)
    assert result.variants == expected
    for (m2, T), r in zip(expected, result.results):
        want = figures(m2, T)
        got = {f"{f}{j + 1}": r.figures[k, j] for j in range(2) for k, f in enumerate(
            ("peak_tau", "rms_tau", "peak_qd", "peak_qdd", "peak_power"))}
        for name in want:
            assert got[name] == pytest.approx(want[name], rel=1e-9, abs=1e-9)


def test_a_refused_variant_gets_its_line_and_the_study_goes_on(tmp_path):
    spec = write_spec(tmp_path, {"mode": "grid", "vary": [{"path": "manipulator.links[1].mass", "values": [1.0, -2.0, 1.5]}]})
    assert main(["study", PLANAR, "--spec", str(spec), "--out", str(tmp_path / "out"), "--workers", "1"]) == 0
    rows = read_rows(tmp_path / "out" / "variants.csv")
    assert [r["status"] for r in rows][0::2] == ["ok", "ok"]
    bad = rows[1]
    assert "manipulator.links[1].mass" in bad["status"] and "\n" not in bad["status"]
    assert bad["peak_tau1"] == "" and bad["min_distance"] == ""
    study = json.loads((tmp_path / "out" / "study.json").read_text())
    assert study["variants"] == {"total": 3, "ok": 2, "failed": 1}
    assert study["envelope"]["peak_tau1"]["variant"] in (0, 2)


def test_a_variant_whose_figures_overflow_fails_instead_of_reporting_inf(tmp_path):
    """A motion of 1e-120 s: its torques are finite doubles (~1e240 N·m) whose squares are not; the
    variant's status says so and the study goes on (no inf RMS passed off as ok)."""
    spec = write_spec(tmp_path, {"mode": "grid", "vary": [{"path": "motion.duration", "values": [1e-120]},
                                                          {"path": "motion.dt", "values": [1e-120 / 4, 1e-120 / 2]}]})
    assert main(["study", PLANAR, "--spec", str(spec), "--out", str(tmp_path / "out"), "--workers", "1"]) == 0
    rows = read_rows(tmp_path / "out" / "variants.csv")
    for row in rows:
        assert row["status"].startswith("the variant's figures overflow"), row["status"]
        assert row["rms_tau1"] == "" and row["peak_tau1"] == ""
    study = json.loads((tmp_path / "out" / "study.json").read_text())
    assert study["variants"] == {"total": 2, "ok": 0, "failed": 2}


def test_every_local_pool_writes_the_same_files(tmp_path):
    spec = write_spec(tmp_path, {"mode": "random", "samples": 12, "seed": 5,
                                 "vary": [{"path": "manipulator.links[0].mass", "normal": [2.0, 0.2]},
                                          {"path": "motion.goal[1]", "uniform": [0.5, 2.0]}]})
    texts = []
    for args in (["--workers", "1"], ["--workers", "2", "--pool", "thread"], ["--workers", "2"], []):
        out = tmp_path / f"out{len(texts)}"
        assert main(["study", PLANAR, "--spec", str(spec), "--out", str(out), *args]) == 0
        texts.append((out / "variants.csv").read_text())
    assert texts[0] == texts[1] == texts[2] == texts[3]
    assert len(texts[0].splitlines()) == 13


@pytest.mark.parametrize("start_s", [0.0, 1e9])
def test_by_default_the_first_variants_decide_whether_a_pool_pays_off(monkeypatch, start_s):
    """With the default workers the first variant and the next batch run here, the batch timed; a pool starts
    for the rest only when it pays off (here: a pool that starts at once, or never in time): the
    same results, every batch reported once, either way."""
    from raums_gui.studies import runners

    context = runners._process_context()
    assert runners.pool_pays_off(1.0, 40, 2, context) and not runners.pool_pays_off(1e-6, 40, 2, context)
    monkeypatch.setattr(runners, "default_workers", lambda: 2)  # as on a 2-core machine
    monkeypatch.setitem(runners.START_S, context.get_start_method(), start_s)
    study = prepare(PLANAR, parse_spec({"format": "raums-study", "version": 1, "problem": "inverse-dynamics",
                                        "mode": "random", "samples": 40, "seed": 2,
                                        "vary": [{"path": "manipulator.links[1].mass", "uniform": [0.5, 2.0]}]}))
    got, progress = {}, []
    result = run_study(study, on_results=lambda r, start, results: got.update(
        {start + i: x for i, x in enumerate(results)}), on_progress=lambda done, total: progress.append(done))
    want = run_study(study, workers=1)
    assert sorted(got) == list(range(40)) and progress[-1] == 40 and progress == sorted(progress)
    for a, b in zip(result.results, want.results):
        assert a.figures.tobytes() == b.figures.tobytes()


def test_the_report_gains_a_study_section(tmp_path):
    spec = write_spec(tmp_path, {"mode": "grid", "vary": [{"path": "manipulator.links[1].mass", "values": [1.0, 2.0]}]})
    study = tmp_path / "study"
    assert main(["study", PLANAR, "--spec", str(spec), "--out", str(study), "--workers", "1"]) == 0
    assert main(["report", PLANAR, "--out", str(tmp_path / "report"), "--study", str(study), "--no-compare", "--quiet"]) == 0
    html = (tmp_path / "report" / "report.html").read_text()
    assert '<section id="study">' in html and "manipulator.links[1].mass" in html
    assert "2 variants (2 ok, 0 failed)" in html


def test_a_folder_that_is_no_study_is_refused_by_the_report(tmp_path, capsys):
    assert main(["report", PLANAR, "--out", str(tmp_path / "report"), "--study", str(tmp_path), "--no-compare"]) == 2
    assert "not a study folder" in capsys.readouterr().err
    assert not (tmp_path / "report").exists()


def test_written_files_read_back_as_the_same_doubles(tmp_path):
    spec = parse_spec({"format": "raums-study", "version": 1, "problem": "forward-dynamics", "mode": "grid",
                       "vary": [{"path": "simulation.duration", "values": [0.2]}]})
    result = run_study(prepare(PLANAR, spec), workers=1)
    write_study(result, tmp_path)
    row = read_rows(tmp_path / "variants.csv")[0]
    assert float(row["peak_qd2"]) == result.results[0].figures[2, 1]
