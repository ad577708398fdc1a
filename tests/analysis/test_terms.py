"""Torque terms: each term on its own, and their sum against the inverse-dynamics result table."""
import numpy as np
import pytest

from arms import planar_2r, random_arm, scene_of
from raums_gui.analysis import TERM_NAMES, add_torque_term_columns, torque_terms, torque_terms_of
from raums_gui.dynamics import inverse_dynamics, mass_matrix
from raums_gui.kinematics import link_transforms, point_jacobian
from raums_gui.model.components import Drive, Load, Motion
from raums_gui.model.robot import compile_manipulator
from raums_gui.problems import solve

RTOL = 1e-12
ATOL = 1e-12  # N·m; torques here are O(1–100)
ATOL_TERM = 1e-10  # N·m, a term against an independent evaluation (other summation order)


def drive_scene(seed, n=6, gravity=(0.0, 0.0, -9.81)):
    rng = np.random.default_rng(seed)
    arm = random_arm(rng, n, "mixed")
    for link in arm.links:
        link.drive = Drive(gear_ratio=float(rng.uniform(-120, 120)), rotor_inertia=float(rng.uniform(0, 3e-4)),
                           viscous_friction=float(rng.uniform(0, 2)), coulomb_friction=float(rng.uniform(0, 3)))
    loads = [
        Load(name="push", type="force", link=arm.links[n - 1].name, vector=(3.0, -2.0, 5.0), point=(0.1, 0.2, -0.05),
             frame="world", start=0.2, end=0.7),
        Load(name="twist", type="moment", link=arm.links[n - 2].name, vector=(0.5, 1.0, -0.7), frame="link"),
    ]
    motion = Motion(type="quintic", duration=1.0, dt=0.01, start=list(rng.uniform(-1, 1, n)), goal=list(rng.uniform(-1, 1, n)))
    return scene_of(arm, motion=motion, gravity=gravity, loads=loads)


@pytest.mark.parametrize("method", ["lagrange-euler", "newton-euler"])
@pytest.mark.parametrize("seed", [1, 2, 3])
def test_terms_sum_to_the_result_tables_tau(method, seed):
    scene = drive_scene(seed)
    table = solve(scene, "inverse-dynamics", method=method)
    terms = torque_terms_of(table, scene)
    assert list(terms) == list(TERM_NAMES)
    total = sum(terms.values())
    np.testing.assert_allclose(total, table.block("tau", 6), rtol=RTOL, atol=ATOL)
    assert all(np.any(terms[k] != 0) for k in TERM_NAMES)


def test_each_term_against_an_independent_evaluation():
    scene = drive_scene(4)
    table = solve(scene, "inverse-dynamics")
    n = 6
    t, q, qd, qdd = table.column("t"), table.block("q", n), table.block("qd", n), table.block("qdd", n)
    terms = torque_terms(scene, t, q, qd, qdd)
    g = scene.gravity
    np.testing.assert_allclose(terms["inertial"], np.einsum("sij,sj->si", mass_matrix(scene.manipulator, q), qdd),
                               rtol=RTOL, atol=ATOL_TERM)
    np.testing.assert_allclose(terms["coupling"], inverse_dynamics(scene.manipulator, q, qd, 0 * q, gravity=(0, 0, 0)),
                               rtol=RTOL, atol=ATOL_TERM)
    np.testing.assert_allclose(terms["gravity"], inverse_dynamics(scene.manipulator, q, 0 * q, 0 * q, gravity=g),
                               rtol=RTOL, atol=ATOL_TERM)
    model = compile_manipulator(scene.manipulator)
    d = [l.drive for l in scene.manipulator.links]
    b = np.array([x.viscous_friction for x in d])
    fc = np.array([x.coulomb_friction for x in d])
    G = np.array([x.gear_ratio for x in d])
    Jm = np.array([x.rotor_inertia for x in d])
    np.testing.assert_allclose(terms["friction"], b * qd + fc * np.sign(qd), rtol=RTOL, atol=ATOL)
    np.testing.assert_allclose(terms["rotor"], G**2 * Jm * qdd, rtol=RTOL, atol=ATOL)
    # loads: −Jᵀ F with the geometric Jacobian of the application point
    push, twist = scene.loads
    for k in (0, 10, 30, 50, 71, 100):
        expected = np.zeros(n)
        if 0.2 <= t[k] <= 0.7:
            bl = model.body_T_link[n - 1]
            Jp = point_jacobian(model, q[k], n - 1, bl[:3, :3] @ np.array(push.point) + bl[:3, 3])
            expected -= Jp[:3].T @ np.array(push.vector)
        R = link_transforms(model, q[k])[n - 2][:3, :3]
        Jt = point_jacobian(model, q[k], n - 2)
        expected -= Jt[3:].T @ (R @ np.array(twist.vector))
        np.testing.assert_allclose(terms["loads"][k], expected, rtol=1e-11, atol=1e-11)


def test_planar_arm_gravity_term_by_hand():
    """Planar 2R (a = 1.0, 0.8 m; m = 2.0, 1.5 kg; rods): c = g cos-sums, no coupling at rest."""
    arm = planar_2r()
    q = np.array([[0.3, -0.7]])
    terms = torque_terms(arm, None, q, np.zeros((1, 2)), np.zeros((1, 2)), gravity=(0, -9.81, 0))
    g, m1, m2, l1, l2 = 9.81, 2.0, 1.5, 1.0, 0.8
    c12 = np.cos(q[0, 0] + q[0, 1])
    expected = [(m1 * l1 / 2 + m2 * l1) * g * np.cos(q[0, 0]) + m2 * l2 / 2 * g * c12, m2 * l2 / 2 * g * c12]
    np.testing.assert_allclose(terms["gravity"][0], expected, rtol=RTOL)
    for k in ("inertial", "coupling", "friction", "loads", "rotor"):
        np.testing.assert_array_equal(terms[k], 0.0)


def test_columns_added_to_the_table():
    scene = drive_scene(5, n=3)
    table = solve(scene, "inverse-dynamics")
    terms = add_torque_term_columns(table, scene)
    for k in TERM_NAMES:
        np.testing.assert_array_equal(table.block(f"tau_{k}", 3), terms[k])
        assert table.columns[table.index(f"tau_{k}1")].unit in ("N·m", "N")
    width = len(table.column_names)
    add_torque_term_columns(table, scene)  # again: overwritten, not duplicated
    assert len(table.column_names) == width
    np.testing.assert_allclose(sum(table.block(f"tau_{k}", 3) for k in TERM_NAMES), table.block("tau", 3),
                               rtol=RTOL, atol=ATOL)


@pytest.mark.parametrize("method", ["lagrange-euler", "newton-euler"])
def test_asymmetric_coulomb_friction_term(method):
    """Drives with a Coulomb pair [c_pos, c_neg]: the friction term is b q̇ + c_pos where q̇ > 0,
    b q̇ − c_neg where q̇ < 0, b q̇ at rest — and the terms still sum to the run's τ."""
    scene = drive_scene(6, n=4)
    pairs = [(0.5, 2.0), (1.5, 0.25), (0.0, 1.0), (3.0, 3.0)]
    for link, pair in zip(scene.manipulator.links, pairs):
        link.drive.coulomb_friction = pair
    scene.motion.goal = [-g if k % 2 else g for k, g in enumerate(scene.motion.goal)]  # both directions
    table = solve(scene, "inverse-dynamics", method=method)
    terms = torque_terms_of(table, scene)
    qd = table.block("qd", 4)
    b = np.array([l.drive.viscous_friction for l in scene.manipulator.links])
    c_pos, c_neg = np.array(pairs).T
    np.testing.assert_allclose(terms["friction"], b * qd + np.where(qd > 0, c_pos, np.where(qd < 0, -c_neg, 0.0)),
                               rtol=RTOL, atol=ATOL)
    assert (qd[1:-1] > 0).any() and (qd[1:-1] < 0).any()
    np.testing.assert_allclose(sum(terms.values()), table.block("tau", 4), rtol=RTOL, atol=ATOL)
