"""Bad scenes through the real ``raums`` command: exit status 2, one line naming the file, the
place and the problem; nothing written; never a traceback, a hang or a silent zero."""
import os
import sys

import pytest

from bad_input import assert_one_line, bundled, raums, write_scene


def _scene(tmp_path, edit=None, name="s.json"):
    doc = bundled()
    if edit is not None:
        edit(doc)
    return write_scene(tmp_path / name, doc)


def _link(doc, k=0):
    return doc["manipulator"]["links"][k]


# ----------------------------------------------------------------- numbers the parser cannot hold


@pytest.mark.parametrize("digits", ["9" * 5000, "1" + "0" * 400])
def test_huge_integer(tmp_path, digits):
    scene = _scene(tmp_path)
    scene.write_text(scene.read_text().replace('"mass": 2,', f'"mass": {digits},', 1))
    assert_one_line(raums("check", scene), str(scene), "manipulator.links[0].mass")


def test_deeply_nested_json(tmp_path):
    scene = write_scene(tmp_path / "deep.json", "[" * 100_000)
    assert_one_line(raums("check", scene), str(scene), "nested too deeply")


def test_lone_surrogate_in_a_name(tmp_path):
    scene = _scene(tmp_path)
    scene.write_text(scene.read_text().replace('"name": "floor"', '"name": "\\udfffwall"'))
    out = tmp_path / "r.csv"
    line = assert_one_line(raums("solve", scene, "--problem", "inverse-dynamics", "--out", out),
                           str(scene), "environment[0].name", "surrogate")
    assert not out.exists() and "\\udfff" in line


def test_huge_centre_of_mass_gives_no_numpy_warning(tmp_path):
    scene = _scene(tmp_path, lambda d: _link(d).update(com=[1e308, 0, 0]))
    assert_one_line(raums("check", scene), "manipulator.links[0].com[0]", "bound")


# ----------------------------------------------------------------- sizes beyond a sane bound


@pytest.mark.parametrize("key,value", [("length", 1e308), ("length", 1e15), ("radius", 2.0**63)])
def test_huge_cylinder_is_refused_not_checked(tmp_path, key, value):
    def edit(d):
        d["environment"][0]["shape"] = {"type": "cylinder", "radius": 0.1, "length": 1.0, key: value}

    scene = _scene(tmp_path, edit)
    assert_one_line(raums("check", scene, timeout=120), f"environment[0].shape.{key}", "bound of ±1e+06")


def test_huge_position_is_refused(tmp_path):
    scene = _scene(tmp_path, lambda d: d["environment"][0]["pose"].update(xyz=[0, 0, 1e9]))
    assert_one_line(raums("check", scene), "environment[0].pose.xyz[2]")


# ----------------------------------------------------------------- runs without bounds


@pytest.mark.parametrize("key,value,place,needle", [
    ("dt", 1e-300, "motion.dt", "2e+300 samples; the limit is 5,000,000"),
    ("duration", 1e6, "motion.dt", "100,000,001 samples; the limit is 5,000,000"),
    ("duration", 1e300, "motion.duration", "beyond the bound of ±1e+12"),
])
def test_motion_sample_count_is_limited(tmp_path, key, value, place, needle):
    scene = _scene(tmp_path, lambda d: d["motion"].update({key: value}))
    out = tmp_path / "r.csv"
    assert_one_line(raums("solve", scene, "--problem", "inverse-dynamics", "--out", out, timeout=120),
                    str(scene), place, needle)
    assert not out.exists()


@pytest.mark.parametrize("key,value", [("dt", 1e-300), ("duration", 1e7)])
def test_simulation_sample_count_is_limited(tmp_path, key, value):
    scene = _scene(tmp_path, lambda d: d["simulation"].update({key: value}))
    out = tmp_path / "r.csv"
    assert_one_line(raums("solve", scene, "--problem", "forward-dynamics", "--out", out, timeout=120),
                    "simulation.dt", "samples", "5,000,000")
    assert not out.exists()


@pytest.mark.skipif(sys.platform == "win32", reason="FIFOs and /dev/zero are POSIX")
@pytest.mark.parametrize("kind", ["fifo", "zero"])
def test_only_regular_files_are_read(tmp_path, kind):
    path = tmp_path / "pipe.json"
    if kind == "fifo":
        os.mkfifo(path)
    else:
        path = "/dev/zero"
    assert_one_line(raums("check", path, timeout=60), str(path), "not a regular file")


# ----------------------------------------------------------------- silent wrong physics


@pytest.mark.parametrize("key", ["a", "alpha", "d", "theta"])
def test_missing_dh_parameter(tmp_path, key):
    scene = _scene(tmp_path, lambda d: _link(d)["joint"]["dh"].pop(key))
    assert_one_line(raums("check", scene), f"manipulator.links[0].joint.dh.{key}", "missing")


@pytest.mark.parametrize("key", ["mass", "com", "inertia"])
def test_missing_mass_data(tmp_path, key):
    scene = _scene(tmp_path, lambda d: _link(d, 1).pop(key))
    assert_one_line(raums("check", scene), f"manipulator.links[1].{key}", "missing")


def test_missing_principal_moment(tmp_path):
    scene = _scene(tmp_path, lambda d: _link(d)["inertia"].pop("iyy"))
    assert_one_line(raums("check", scene), "manipulator.links[0].inertia.iyy", "missing")


def test_a_massless_link_may_leave_out_com_and_inertia(tmp_path):
    def edit(d):
        link = _link(d, 1)
        del link["com"], link["inertia"]
        link["mass"] = 0

    r = raums("check", _scene(tmp_path, edit))
    assert r.returncode == 0, r.stderr


def test_duplicate_key(tmp_path):
    scene = _scene(tmp_path)
    scene.write_text(scene.read_text().replace('"mass": 2,', '"mass": 2000, "mass": 2,', 1))
    assert_one_line(raums("check", scene), "manipulator.links[0].mass", "given twice")


@pytest.mark.parametrize("edit,place", [
    (lambda d: _link(d)["joint"]["dh"].update(d=1e308), "manipulator.links[0].joint.dh.d"),
    (lambda d: d["motion"].update(goal=[1e200, 0]), "motion.goal[0]"),
    (lambda d: d.update(gravity=[0, 0, -1e200]), "gravity[2]"),
    (lambda d: d["simulation"].update(torques={"type": "constant", "tau": [1e300, 0]}), "simulation.torques.tau[0]"),
])
def test_magnitudes_that_overflow_are_refused(tmp_path, edit, place):
    scene = _scene(tmp_path, edit)
    out = tmp_path / "r.csv"
    assert_one_line(raums("solve", scene, "--problem", "inverse-dynamics", "--out", out), place, "bound")
    assert not out.exists()


def test_solve_warns_of_the_coarse_euler_energy_gain(tmp_path):
    scene = _scene(tmp_path, lambda d: d["simulation"].update(integrator="euler", dt=0.05))
    r = raums("solve", scene, "--problem", "forward-dynamics", "--out", tmp_path / "r.csv")
    assert r.returncode == 0, r.stderr
    assert "warning: energy balance:" in r.stderr and "gains energy" in r.stderr
