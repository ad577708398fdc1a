"""Drive selection against a brute force of the rule; nothing-fits reasons; Apply and the re-run;
re-selection with the drives' masses on their links."""
import csv
import itertools
import json

import numpy as np
import pytest

from raums_gui.analysis import drive_sizing
from raums_gui.cli import main
from raums_gui.io import load_scene, save_scene
from raums_gui.problems import solve
from raums_gui.studies import (apply_selection, parse_catalog, parse_spec, prepare, run_study, with_drive_masses,
                               write_study)

from test_study import PLANAR, closed_form

SPEC = {"format": "raums-study", "version": 1, "problem": "inverse-dynamics", "mode": "grid",
        "vary": [{"path": "manipulator.links[1].mass", "values": [0.5, 1.5]},
                 {"path": "motion.duration", "values": [1.0, 1.6]}]}
VARIANTS = [(m, T) for m in (0.5, 1.5) for T in (1.0, 1.6)]


def motor(name, rated, peak, speed, J, mass):
    return {"name": name, "rated_torque": rated, "peak_torque": peak, "max_speed": speed, "rotor_inertia": J, "mass": mass}


def gear(name, ratio, rated, peak, speed, eta, J, mass):
    return {"name": name, "ratio": ratio, "rated_torque": rated, "peak_torque": peak, "max_input_speed": speed,
            "efficiency": eta, "inertia": J, "mass": mass}


CATALOG = {"format": "raums-drives", "version": 1,
           "motors": [motor("A", 0.05, 0.15, 600.0, 1e-5, 0.3), motor("B0", 0.2, 0.6, 500.0, 3e-5, 0.6),
                      motor("B", 0.2, 0.6, 500.0, 3e-5, 0.6), motor("C", 1.0, 3.0, 800.0, 1e-4, 1.2), motor("D", 3.0, 9.0, 900.0, 4e-4, 2.5)],
           "gears": [gear("g50", 50, 8.0, 20.0, 400.0, 0.8, 1e-6, 0.2), gear("g100", 100, 25.0, 60.0, 600.0, 0.7, 5e-6, 0.5),
                     gear("g160", 160, 40.0, 90.0, 800.0, 0.75, 1e-5, 0.8)]}

CHECKS = ["gear_peak", "gear_rms", "gear_speed", "motor_peak", "motor_rms", "motor_speed"]


def brute_force(catalog, j):
    """The rule, by plain loops over the pairs and the variants (closed-form τ of the planar arm)."""
    runs = [closed_form(m2, T) for m2, T in VARIANTS]
    passing = []
    every_fails = {c: True for c in CHECKS}
    for m, g in itertools.product(catalog["motors"], catalog["gears"]):
        G, eta, J = g["ratio"], g["efficiency"], m["rotor_inertia"] + g["inertia"]
        used = {c: 0.0 for c in CHECKS}
        for tau, qd, qdd in runs:
            t, w, a = tau[:, j], qd[:, j], qdd[:, j]
            tm = t / (G * eta) + J * G * a
            need = {"gear_peak": max(abs(t)) / g["peak_torque"], "gear_rms": np.sqrt(np.mean(t**2)) / g["rated_torque"],
                    "gear_speed": G * max(abs(w)) / g["max_input_speed"], "motor_peak": max(abs(tm)) / m["peak_torque"],
                    "motor_rms": np.sqrt(np.mean(tm**2)) / m["rated_torque"], "motor_speed": G * max(abs(w)) / m["max_speed"]}
            used = {c: max(used[c], need[c]) for c in CHECKS}
        for c in CHECKS:
            every_fails[c] &= used[c] > 1
        if all(used[c] <= 1 for c in CHECKS):
            passing.append((m["mass"] + g["mass"], m["name"], g["name"], G, used))
    if not passing:
        return None, next((c for c in CHECKS if every_fails[c]), None)
    light = min(p[0] for p in passing)
    return min((p for p in passing if p[0] <= light + 1e-9), key=lambda p: (p[1], p[2])), None


def run_cli(tmp_path, catalog, *extra):
    (tmp_path / "spec.json").write_text(json.dumps(SPEC))
    (tmp_path / "drives.json").write_text(json.dumps(catalog))
    out = tmp_path / "out"
    assert main(["study", PLANAR, "--spec", str(tmp_path / "spec.json"), "--out", str(out), "--workers", "1",
                 "--catalog", str(tmp_path / "drives.json"), *extra]) == 0
    with open(out / "selection.csv", newline="") as f:
        return list(csv.DictReader(f))


def test_the_choice_is_the_brute_force_of_the_rule(tmp_path):
    rows = run_cli(tmp_path, CATALOG)
    assert list(rows[0]) == ["joint", "motor", "gear", "ratio", "mass", "motor_peak_used", "motor_rms_used",
                             "motor_speed_used", "gear_peak_used", "gear_rms_used", "gear_speed_used", "reason"]
    chosen = set()
    for j, row in enumerate(rows):
        best, _ = brute_force(CATALOG, j)
        assert best is not None
        mass, m, g, G, used = best
        assert (row["joint"], row["motor"], row["gear"], row["reason"]) == (str(j + 1), m, g, "")
        assert float(row["ratio"]) == G and float(row["mass"]) == pytest.approx(mass, abs=1e-12)
        for c in CHECKS:
            assert float(row[f"{c}_used"]) == pytest.approx(used[c], rel=1e-9, abs=1e-15)
        chosen.add(m)
    assert "B0" not in chosen  # B and B0 tie on mass: B by name


def test_when_nothing_fits_the_reason_names_the_first_check_every_pair_fails(tmp_path):
    weak = dict(CATALOG, gears=[dict(g, peak_torque=1.0) for g in CATALOG["gears"]])
    slow = dict(CATALOG, motors=[dict(m, max_speed=1.0) for m in CATALOG["motors"]])
    for catalog, words in ((weak, "gear peak torque"), (slow, "motor speed")):
        rows = run_cli(tmp_path, catalog)
        for j, row in enumerate(rows):
            best, first = brute_force(catalog, j)
            assert best is None and first is not None
            assert row["reason"].startswith(words)
            assert row["motor"] == row["gear"] == row["motor_peak_used"] == row["gear_speed_used"] == ""


def test_bad_catalogs_get_one_line(tmp_path, capsys):
    bad = dict(CATALOG, gears=[dict(CATALOG["gears"][0], efficiency=1.5)])
    (tmp_path / "spec.json").write_text(json.dumps(SPEC))
    (tmp_path / "drives.json").write_text(json.dumps(bad))
    assert main(["study", PLANAR, "--spec", str(tmp_path / "spec.json"), "--out", str(tmp_path / "out"),
                 "--catalog", str(tmp_path / "drives.json")]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"{tmp_path / 'drives.json'}: gears[0].efficiency") and len(err.splitlines()) == 1
    assert not (tmp_path / "out").exists()


def test_apply_writes_the_drives_and_the_re_run_shows_the_new_limits():
    catalog = parse_catalog(CATALOG)
    result = run_study(prepare(PLANAR, parse_spec(SPEC), catalog=catalog), workers=1)
    scene = load_scene(PLANAR)
    applied = apply_selection(scene, result.selection, catalog)
    assert scene.manipulator.links[0].drive.torque_limit is None  # the given scene is unchanged
    sizing = drive_sizing(applied, solve(applied, "inverse-dynamics", method="newton-euler"))
    for c, link, joint in zip(result.selection, applied.manipulator.links, sizing.joints):
        m = next(x for x in CATALOG["motors"] if x["name"] == c.motor)
        g = next(x for x in CATALOG["gears"] if x["name"] == c.gear)
        G = g["ratio"]
        assert link.drive.gear_ratio == G and link.drive.rotor_inertia == m["rotor_inertia"] + g["inertia"]
        limit = min(g["peak_torque"], G * g["efficiency"] * m["peak_torque"])
        assert joint.torque_limit == limit and joint.speed_limit == min(m["max_speed"], g["max_input_speed"]) / G
        assert joint.gear_ratio == G


def test_drive_masses_sit_on_the_parent_link_at_the_joint_axis():
    scene = load_scene(PLANAR)
    catalog = parse_catalog(CATALOG)
    result = run_study(prepare(PLANAR, parse_spec(SPEC), catalog=catalog), workers=1)
    heavy = with_drive_masses(scene, result.selection)
    M = result.selection[1].mass
    old, new = scene.manipulator.links[0], heavy.manipulator.links[0]
    assert new.mass == pytest.approx(old.mass + M)
    # joint 2's axis is link frame 1's origin (standard DH): first and second moments about it gain nothing
    assert np.allclose(new.mass * np.array(new.com), old.mass * np.array(old.com))

    def about_origin(link):
        c = np.array(link.com)
        return link.inertia.matrix() + link.mass * (c @ c * np.eye(3) - np.outer(c, c))

    assert np.allclose(about_origin(new), about_origin(old))
    assert heavy.manipulator.links[1].mass == scene.manipulator.links[1].mass  # the base carries joint 1's drive


def test_re_selection_with_drive_masses_settles_on_a_choice_that_holds(tmp_path):
    catalog = parse_catalog(CATALOG)
    result = run_study(prepare(PLANAR, parse_spec(SPEC), catalog=catalog), workers=1, drive_masses=True)
    assert result.converged and 2 <= len(result.rounds) <= 10
    final = result.rounds[-1]
    assert [(c.motor, c.gear) for c in final] == [(c.motor, c.gear) for c in result.rounds[-2]]
    heavy = tmp_path / "heavy.json"
    save_scene(with_drive_masses(load_scene(PLANAR), final), heavy)
    again = run_study(prepare(str(heavy), parse_spec(SPEC), catalog=catalog), workers=1)
    assert [(c.motor, c.gear) for c in again.selection] == [(c.motor, c.gear) for c in final]
    study = run_cli(tmp_path, CATALOG, "--drive-masses")
    assert [(r["motor"], r["gear"]) for r in study] == [(c.motor, c.gear) for c in final]
    doc = json.loads((tmp_path / "out" / "study.json").read_text())
    assert doc["drive_masses"]["rounds"] == len(result.rounds) and doc["drive_masses"]["converged"] is True


def test_with_no_ok_variant_every_joint_says_so(tmp_path):
    bad = dict(SPEC, vary=[{"path": "manipulator.links[1].mass", "values": [-1.0, -2.0]}])
    catalog = parse_catalog(CATALOG)
    result = run_study(prepare(PLANAR, parse_spec(bad), catalog=catalog), workers=1, drive_masses=True)
    assert result.ok_count == 0 and not result.rounds
    assert [c.reason.startswith("no variant ran ok") for c in result.selection] == [True, True]
    write_study(result, tmp_path)
    with open(tmp_path / "selection.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [r["motor"] for r in rows] == ["", ""] and rows[0]["reason"].startswith("no variant ran ok")
    assert json.loads((tmp_path / "study.json").read_text())["envelope"] == {}
