"""Odd URDF files through the real ``raums import-urdf``: one located line or a warning."""
import json

from bad_input import assert_one_line, raums

INERTIAL = ('<inertial><mass value="{m}"/><inertia ixx="{ixx}" iyy="{iyy}" izz="{izz}" ixy="{ixy}" ixz="0" iyz="0"/>'
            '</inertial>')


def _inertial(m=1.0, ixx=0.1, iyy=0.1, izz=0.1, ixy=0.0):
    return INERTIAL.format(m=m, ixx=ixx, iyy=iyy, izz=izz, ixy=ixy)


def _joint(name, parent, child, kind="revolute"):
    return (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
            '<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>')


def _urdf(tmp_path, body, name="r.urdf"):
    path = tmp_path / name
    path.write_text(f'<robot name="r">{body}</robot>')
    return path


def test_deeply_nested_urdf(tmp_path):
    path = tmp_path / "deep.urdf"
    path.write_text('<robot name="r">' + "<a>" * 5000 + "</a>" * 5000 + "</robot>")
    assert path.stat().st_size < 40_000
    assert_one_line(raums("import-urdf", path, "--out", tmp_path / "s.json"), str(path), "no links")
    assert not (tmp_path / "s.json").exists()


def test_many_leaves_give_a_capped_line(tmp_path):
    body = '<link name="base"/>' + "".join(f'<link name="l{k}">{_inertial()}</link>' + _joint(f"j{k}", "base", f"l{k}")
                                           for k in range(20_000))
    path = _urdf(tmp_path, body)
    line = assert_one_line(raums("import-urdf", path, "--out", tmp_path / "s.json"), "20000 leaf links",
                           "… and 19,990 more")
    assert len(line) < 1000


def test_link_without_inertial_is_massless_with_a_warning(tmp_path):
    body = '<link name="base"/><link name="l1"/>' + _joint("j1", "base", "l1")
    out = tmp_path / "s.json"
    r = raums("import-urdf", _urdf(tmp_path, body), "--out", out)
    assert r.returncode == 0, r.stderr
    assert "link 'l1': has no <inertial>: taken as massless" in r.stderr
    assert json.loads(out.read_text())["manipulator"]["links"][0]["mass"] == 0


def test_indefinite_fixed_dummy_is_a_warning(tmp_path):
    """TIAGo's antenna links: 1 mg, eigenvalues ±3.5e-8, fixed to a moving link."""
    body = ('<link name="base"/>' + f'<link name="l1">{_inertial()}</link>' + _joint("j1", "base", "l1")
            + f'<link name="antenna">{_inertial(m=1e-6, ixx=0, iyy=0, izz=0, ixy=3.5e-8)}</link>'
            + _joint("fix", "l1", "antenna", "fixed"))
    out = tmp_path / "s.json"
    r = raums("import-urdf", _urdf(tmp_path, body), "--out", out)
    assert r.returncode == 0, r.stderr
    assert "link 'antenna'.inertial.inertia: not positive semi-definite" in r.stderr
    assert "merged into link 'l1'" in r.stderr and out.exists()


def test_indefinite_moving_link_is_refused(tmp_path):
    body = ('<link name="base"/>' + f'<link name="l1">{_inertial(ixx=0, iyy=0, izz=0, ixy=0.1)}</link>'
            + _joint("j1", "base", "l1"))
    path = _urdf(tmp_path, body)
    assert_one_line(raums("import-urdf", path, "--out", tmp_path / "s.json"), str(path),
                    "link 'l1'.inertial.inertia", "not positive semi-definite")
    assert not (tmp_path / "s.json").exists()


def test_bad_mesh_is_named_in_the_urdf(tmp_path):
    (tmp_path / "bad.stl").write_text("not a mesh")
    body = ('<link name="base"/>' + f'<link name="l1">{_inertial()}<collision><geometry><mesh filename="bad.stl"/>'
            '</geometry></collision></link>' + _joint("j1", "base", "l1"))
    path = _urdf(tmp_path, body)
    line = assert_one_line(raums("import-urdf", path, "--out", tmp_path / "s.json"), str(path),
                           "link 'l1'.collision[0]", "bad.stl")
    assert "manipulator.links" not in line and not (tmp_path / "s.json").exists()
