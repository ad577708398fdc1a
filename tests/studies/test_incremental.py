"""A variant solved from the base scene's validated, compiled parts (studies/incremental.py) gives
what ``solve`` gives for the variant's scene, to the last bit, and a variant is never served a
model, samples or validation kept for other values."""
import json
from pathlib import Path

import numpy as np
import pytest

from raums_gui.studies import engine, parse_catalog, parse_spec, prepare
from raums_gui.studies.incremental import QD_BOUND

SCENES = Path(__file__).resolve().parents[2] / "scenes"
CATALOG = parse_catalog(json.loads((SCENES.parent / "resources" / "catalogs" / "example_drives.json").read_text()))


def _spec(vary, samples=30, seed=11, method="newton-euler"):
    return parse_spec({"format": "raums-study", "version": 1, "problem": "inverse-dynamics", "method": method,
                       "mode": "random", "samples": samples, "seed": seed, "vary": vary})


def _same(a, b, where):
    assert a.status == b.status, where
    if not a.ok:
        return
    assert a.figures.tobytes() == b.figures.tobytes(), where
    assert np.array_equal(a.min_distance, b.min_distance, equal_nan=True) and a.contact == b.contact, where
    assert a.pairs.keys() == b.pairs.keys(), where
    for k in a.pairs:
        assert np.asarray(a.pairs[k]).tobytes() == np.asarray(b.pairs[k]).tobytes(), (where, k)


def _check(scene, spec, variants=None):
    """Every variant through the plan against ``solve`` (the same job keeping tables, which the
    plan leaves to ``solve``); returns the statuses."""
    study = prepare(str(SCENES / scene), spec, catalog=CATALOG)
    fast, slow = study.job(), study.job(keep_tables=True)
    assert engine._base(fast).plan is not None and engine._base(slow).plan is None
    statuses = []
    for k, values in enumerate(variants if variants is not None else spec.variants()):
        a, b = engine.evaluate(fast, values), engine.evaluate(slow, values)
        _same(a, b, (k, values))
        statuses.append(a.status)
    return statuses


def test_masses_inertias_drives_limits_gravity_and_motion_of_the_puma():
    statuses = _check("puma560.json", _spec([
        {"path": "manipulator.links[5].mass", "uniform": [-0.2, 2.5]},
        {"path": "manipulator.links[1].com[0]", "normal": [0.02, 0.05]},
        {"path": "manipulator.links[3].inertia.ixx", "uniform": [-0.02, 0.3]},
        {"path": "manipulator.links[3].inertia.iyy", "uniform": [0.0, 0.3]},
        {"path": "manipulator.links[0].drive.gear_ratio", "values": [0.0, -62.6, 62.6]},
        {"path": "manipulator.links[2].drive.rotor_inertia", "uniform": [0.0, 2e-4]},
        {"path": "manipulator.links[2].joint.limits.upper", "uniform": [-1.0, 3.0]},
        {"path": "gravity[2]", "uniform": [-12.0, -8.0]},
        {"path": "motion.goal[1]", "uniform": [-1.0, 1.0]},
        {"path": "motion.duration", "values": [0.0, -0.0, 1.0, 2.0]}], samples=80))
    assert "ok" in statuses and any(s != "ok" for s in statuses)  # both kinds were compared


def test_lagrange_euler_loads_and_contacts():
    statuses = _check("environment_demo.json", _spec([
        {"path": "loads[0].vector[1]", "uniform": [-30.0, 0.0]},
        {"path": "loads[0].start", "uniform": [0.0, 2.0]},
        {"path": "manipulator.links[1].mass", "uniform": [-0.5, 5.0]},
        {"path": "manipulator.links[1].drive.viscous_friction", "uniform": [-0.1, 1.0]},
        {"path": "motion.goal[0]", "uniform": [0.5, 2.0]}], method="lagrange-euler"))
    assert statuses.count("ok") > 10


def test_paths_that_move_joint_frames_compile_the_whole_model():
    _check("payload_cell.json", _spec([
        {"path": "manipulator.links[1].joint.origin.xyz[2]", "uniform": [0.0, 0.2]},
        {"path": "manipulator.links[5].mass", "values": [0.5, 1.0]},
        {"path": "environment[0].pose.xyz[0]", "uniform": [0.3, 0.8]}], samples=12))


def test_a_variant_is_never_served_what_was_kept_for_other_values():
    """Values repeated, alternating, 0.0 against -0.0 and neighbours one bit apart: each variant
    gets its own model, samples and validation."""
    spec = _spec([{"path": "manipulator.links[2].mass", "values": [1.0]},
                  {"path": "motion.goal[0]", "values": [0.0]}])
    m = 17.4
    bit = np.nextafter(m, np.inf)
    variants = [(m, 0.5), (bit, 0.5), (m, 0.5), (m, 0.0), (m, -0.0), (bit, -0.0), (-1.0, 0.5), (m, 0.5),
                (0.0, 0.0), (-0.0, 0.0), (m, 0.5)]
    statuses = _check("puma560.json", spec, variants)
    assert statuses[6] != "ok" and statuses.count("ok") == len(variants) - 1
    study = prepare(str(SCENES / "puma560.json"), spec)
    a, b = (engine.evaluate(study.job(), v) for v in variants[:2])
    assert a.figures.tobytes() != b.figures.tobytes()  # one bit of mass apart: another model


def test_outside_the_bounds_the_variant_goes_through_solve():
    """A motion beyond the bounds under which the energies are known finite (here |q̇| over
    QD_BOUND: a motion of 1e-120 s) is solved by ``solve``: the
    same status and figures."""
    spec = _spec([{"path": "motion.goal[0]", "values": [0.0]}, {"path": "motion.duration", "values": [1.0]},
                  {"path": "motion.dt", "values": [0.01]}])
    study = prepare(str(SCENES / "puma560.json"), spec)
    plan = engine._base(study.job()).plan
    quick = (1.0, 1e-120, 3e-121)
    scene, _ = engine._variant(study.job(), quick)
    assert np.abs(plan._motion_samples(lambda: scene, quick).qd).max() > QD_BOUND
    assert plan.run(lambda: scene, quick) is None
    statuses = _check("puma560.json", spec, [quick, (1e5, 1e-150, 3e-151), (1e-3, 1e-120, 3e-121), (0.5, 1.0, 0.01)])
    assert statuses[-1] == "ok" and statuses[1] != "ok"


@pytest.mark.parametrize("scene", ["scara.json", "stanford.json", "planar_2link.json"])
def test_other_arms(scene):
    _check(scene, _spec([{"path": "manipulator.links[1].mass", "uniform": [0.0, 3.0]},
                         {"path": "manipulator.links[0].inertia.izz", "uniform": [0.0, 0.5]},
                         {"path": "motion.duration", "uniform": [0.5, 2.0]}], samples=10))
