"""Inner workings: the Lagrange–Euler matrices, their text/LaTeX, the method cross-check, the round trip."""
import re

import numpy as np
import pytest

from arms import planar_2r, random_arm, random_state, scene_of
from raums_gui.analysis import (format_latex, format_text, inner_workings, inner_workings_at, method_cross_check,
                                method_cross_check_of, round_trip)
from raums_gui.dynamics import inverse_dynamics, mass_matrix
from raums_gui.kinematics import link_transforms
from raums_gui.model.components import Drive, Load, Motion
from raums_gui.problems import solve

RTOL = 1e-12
ATOL = 1e-12  # kg·m², N·m
ATOL_METHODS = 1e-10  # N·m: the two methods on the same samples
ATOL_ROUND_TRIP = 1e-6  # rad: RK4 at the motion's dt (10 ms) on a smooth quintic


@pytest.mark.parametrize("seed,style", [(1, "standard"), (2, "modified"), (3, "urdf"), (4, "mixed")])
def test_matrix_view_D_is_the_mass_matrix(seed, style):
    rng = np.random.default_rng(seed)
    arm = random_arm(rng, 5, style)
    q, qd, qdd = random_state(rng, 5)
    g = (0.1, -0.3, -9.81)
    iw = inner_workings(arm, q, qd, qdd, gravity=g)
    for method in ("lagrange-euler", "newton-euler"):
        np.testing.assert_allclose(iw.get("D").value, mass_matrix(arm, q, method=method), rtol=RTOL, atol=1e-11)
    np.testing.assert_allclose(iw.get("h").value, inverse_dynamics(arm, q, qd, 0 * q, gravity=(0, 0, 0)), rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(iw.get("c").value, inverse_dynamics(arm, q, 0 * q, 0 * q, gravity=g), rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(iw.get("tau").value, inverse_dynamics(arm, q, qd, qdd, gravity=g), rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(np.stack([iw.get(f"A0_{i + 1}").value for i in range(5)]), link_transforms(arm, q),
                               rtol=RTOL, atol=ATOL)
    # Uᵢⱼ = ∂⁰Aᵢ/∂qⱼ by central differences
    h = 1e-6
    for i, j in ((4, 0), (4, 3), (2, 2)):
        dq = np.zeros(5)
        dq[j] = h
        fd = (link_transforms(arm, q + dq)[i] - link_transforms(arm, q - dq)[i]) / (2 * h)
        np.testing.assert_allclose(iw.get(f"U_{i + 1}_{j + 1}").value, fd, rtol=1e-7, atol=1e-7)
    keys = [m.key for m in iw.matrices]
    assert "U_2_3" not in keys and "h_1km" not in keys  # Uᵢⱼ = 0 for j > i; hᵢₖₘ only on request
    assert iw.groups() == ["A0", "U", "J", "D", "h", "c", "tau"]
    full = inner_workings(arm, q, qd, gravity=g, include_h_ikm=True)
    H = np.stack([full.get(f"h_{i + 1}km").value for i in range(5)])
    np.testing.assert_allclose(np.einsum("ikm,k,m->i", H, qd, qd), iw.get("h").value, rtol=1e-10, atol=1e-10)
    assert "tau" not in [m.key for m in full.matrices]


def test_text_and_latex():
    arm = planar_2r()
    iw = inner_workings(arm, [0.3, -0.2], [1.0, 0.5], [0.1, 0.2], gravity=(0, -9.81, 0))
    tex = iw.latex(["D", "c"])
    assert tex.count(r"\begin{bmatrix}") == 2 and tex.count(r"\end{bmatrix}") == 2
    assert tex.startswith("D = ")
    D = iw.get("D").value
    body = re.search(r"\\begin\{bmatrix\} (.*) \\end\{bmatrix\}", tex.split("\n\n")[0]).group(1)
    parsed = np.array([[float(x) for x in row.split("&")] for row in body.split(r"\\")])
    np.testing.assert_allclose(parsed, D, rtol=1e-5)  # 6 significant digits
    txt = iw.text(["D"])
    assert txt.splitlines()[0] == "D =" and len(txt.splitlines()) == 3
    assert format_latex([1.5e-7, 2.0]) == r"\begin{bmatrix} 1.5 \times 10^{-7} \\ 2 \end{bmatrix}"
    assert format_text([[1.0, 2.0]]) == "[ 1  2 ]"
    assert format_text([1e-20, 1.0], zero_tol=1e-12) == "⎡ 0 ⎤\n⎣ 1 ⎦"
    assert "⁰A₁" in iw.text(["A0"]) and "U₂₁" in iw.text(["U"]) and r"{}^{0}A_{2}" in iw.latex(["A0"])


def test_inner_workings_at_a_table_row():
    arm = planar_2r()
    scene = scene_of(arm, motion=Motion(type="quintic", duration=1.0, dt=0.1, start=[0, 0], goal=[1, 1]))
    table = solve(scene, "inverse-dynamics")
    iw = inner_workings_at(table, 4, scene)
    assert iw.t == pytest.approx(0.4)
    np.testing.assert_allclose(iw.get("tau").value, table.block("tau", 2)[4], rtol=RTOL, atol=ATOL)


def test_cross_check_with_loads():
    rng = np.random.default_rng(9)
    arm = random_arm(rng, 6, "mixed")
    loads = [Load(name="f", type="force", link=arm.links[5].name, vector=(1, -2, 3), point=(0.1, 0.0, 0.2), frame="link"),
             Load(name="m", type="moment", link=arm.links[2].name, vector=(0.4, 0.1, -0.3), frame="world")]
    q, qd, qdd = random_state(rng, 6, samples=50)
    c = method_cross_check(arm, np.linspace(0, 1, 50), q, qd, qdd, gravity=(0, 0, -9.81), loads=loads)
    assert c.max_abs < ATOL_METHODS and c.max_abs_mass < ATOL_METHODS
    assert c.per_joint.shape == (6,) and 1 <= c.joint <= 6 and 0 <= c.sample < 50
    assert np.abs(c.tau_le).max() > 1.0  # a real comparison, not of zeros
    scene = scene_of(arm, motion=Motion(type="quintic", duration=1.0, dt=0.05, start=[0] * 6, goal=[1] * 6), loads=loads)
    assert method_cross_check_of(solve(scene, "inverse-dynamics"), scene).max_abs < ATOL_METHODS


def test_round_trip_recovers_the_motion():
    arm = planar_2r()
    arm.links[0].drive = Drive(gear_ratio=40.0, rotor_inertia=1e-4, viscous_friction=0.3)
    scene = scene_of(arm, motion=Motion(type="quintic", duration=1.0, dt=0.01, start=[0, 0], goal=[1.2, -0.8]),
                     loads=[Load(name="f", type="force", link="fore", vector=(0, -5.0, 0), frame="world")])
    rt = round_trip(scene)
    assert rt.status == "complete" and rt.dt == 0.01 and len(rt.t) == 101
    assert rt.max_error < ATOL_ROUND_TRIP
    np.testing.assert_allclose(rt.q_simulated[0], [0, 0])
    assert rt.max_error == pytest.approx(np.abs(rt.error).max())


def test_round_trip_separates_coulomb_chatter():
    """A joint the motion holds still chatters under Coulomb friction in the open-loop replay;
    without Coulomb friction the round trip is exact again."""
    arm = planar_2r()
    for link in arm.links:
        link.drive = Drive(coulomb_friction=3.0)
    scene = scene_of(arm, motion=Motion(type="quintic", duration=1.0, dt=0.01, start=[0, 0], goal=[1.0, 0.0]))
    smooth = round_trip(scene, coulomb=False)
    assert smooth.max_error < ATOL_ROUND_TRIP and not smooth.coulomb
    assert round_trip(scene).max_error > 10 * smooth.max_error
