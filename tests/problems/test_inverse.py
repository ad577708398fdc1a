"""The inverse-dynamics problem: loads through the Jacobian transpose, drive terms, columns."""
import numpy as np
import pytest

from arms import planar_2r, random_arm, scene_of
from raums_gui.dynamics import inverse_dynamics
from raums_gui.kinematics import link_transforms, point_jacobian
from raums_gui.model.components import Drive, Limits, Load, Motion
from raums_gui.problems import solve


def _motion(n, rng, duration=1.0, dt=0.01):
    return Motion(type="quintic", duration=duration, dt=dt, start=list(rng.uniform(-1, 1, n)), goal=list(rng.uniform(-1, 1, n)))


@pytest.mark.parametrize("method", ["lagrange-euler", "newton-euler"])
def test_rigid_inverse_dynamics_columns_match_the_api(method):
    rng = np.random.default_rng(1)
    arm = random_arm(rng, 6, "mixed")
    scene = scene_of(arm, motion=_motion(6, rng), gravity=(0, 0, -9.81))
    table = solve(scene, "inverse-dynamics", method=method)
    assert table.n_rows == 101
    expected = inverse_dynamics(arm, table.block("q", 6), table.block("qd", 6), table.block("qdd", 6), gravity=(0, 0, -9.81))
    np.testing.assert_allclose(table.block("tau", 6), expected, rtol=1e-12, atol=1e-12)
    names = table.column_names
    for key in ("t", "q1", "qd6", "qdd3", "tau6", "kinetic_energy", "potential_energy", "total_energy", "motion1"):
        assert key in names


@pytest.mark.parametrize("method", ["lagrange-euler", "newton-euler"])
@pytest.mark.parametrize("frame", ["world", "link"])
def test_loads_enter_through_the_jacobian_transpose(method, frame):
    rng = np.random.default_rng(2)
    arm = random_arm(rng, 5, "mixed")
    target = arm.links[3].name
    force = Load(name="f", type="force", link=target, vector=(3.0, -2.0, 5.0), point=(0.1, 0.2, -0.05), frame=frame)
    moment = Load(name="m", type="moment", link=target, vector=(0.5, 1.0, -0.7), frame=frame)
    scene = scene_of(arm, motion=_motion(5, rng), gravity=(0, 0, -9.81), loads=[force, moment])
    table = solve(scene, "inverse-dynamics", method=method)
    q = table.block("q", 5)
    rigid = inverse_dynamics(arm, q, table.block("qd", 5), table.block("qdd", 5), gravity=(0, 0, -9.81))
    from raums_gui.model.robot import compile_manipulator

    model = compile_manipulator(arm)
    for k in (0, 37, 100):
        T_link = link_transforms(model, q[k])[3]
        R = T_link[:3, :3]
        f = R @ force.vector if frame == "link" else np.array(force.vector)
        m = R @ moment.vector if frame == "link" else np.array(moment.vector)
        # the force's point, in the body frame, for the Jacobian
        body_T_link = model.body_T_link[3]
        point_body = body_T_link[:3, :3] @ np.array(force.point) + body_T_link[:3, 3]
        J = point_jacobian(model, q[k], 3, point_body)
        generalized = J[:3].T @ f + J[3:].T @ m
        np.testing.assert_allclose(table.block("tau", 5)[k], rigid[k] - generalized, rtol=1e-11, atol=1e-11)


def test_load_time_window():
    arm = planar_2r()
    load = Load(name="f", type="force", link="fore", vector=(0.0, -10.0, 0.0), frame="world", start=0.3, end=0.5)
    scene = scene_of(arm, motion=Motion(type="quintic", duration=1.0, dt=0.1, start=[0, 0], goal=[0, 0]), loads=[load])
    tau = solve(scene, "inverse-dynamics").block("tau", 2)
    still = inverse_dynamics(arm, [0, 0], [0, 0], [0, 0], gravity=(0, -9.81, 0))
    for k in range(11):
        t = 0.1 * k
        if 0.3 - 1e-9 <= t <= 0.5 + 1e-9:
            # 10 N down at the tip (the link-2 frame origin): the drives hold 18 and 8 N·m more
            np.testing.assert_allclose(tau[k], still + np.array([10 * 1.8, 10 * 0.8]), rtol=1e-12)
        else:
            np.testing.assert_allclose(tau[k], still, rtol=1e-12)


def test_drive_terms_rotor_inertia_and_friction():
    arm = planar_2r()
    arm.links[0].drive = Drive(gear_ratio=100.0, rotor_inertia=3e-5, viscous_friction=0.5, coulomb_friction=2.0)
    scene = scene_of(arm, motion=Motion(type="quintic", duration=1.0, dt=0.05, start=[0, 0], goal=[1.0, 0.5]))
    table = solve(scene, "inverse-dynamics")
    q, qd, qdd = table.block("q", 2), table.block("qd", 2), table.block("qdd", 2)
    rigid = inverse_dynamics(arm, q, qd, qdd, gravity=(0, -9.81, 0))
    drive = 100.0**2 * 3e-5 * qdd[:, 0] + 0.5 * qd[:, 0] + 2.0 * np.sign(qd[:, 0])
    np.testing.assert_allclose(table.block("tau", 2)[:, 0], rigid[:, 0] + drive, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(table.block("tau", 2)[:, 1], rigid[:, 1], rtol=1e-12, atol=1e-12)


def test_character_of_motion_along_a_quintic():
    arm = planar_2r()
    scene = scene_of(arm, motion=Motion(type="quintic", duration=2.0, dt=0.01, start=[0, 0], goal=[1.0, 0.0]))
    table = solve(scene, "inverse-dynamics")
    labels = table.columns[table.index("motion1")].labels
    m1 = [labels[int(v)] for v in table.column("motion1")]
    m2 = [labels[int(v)] for v in table.column("motion2")]
    assert m1[0] == "rest" and m1[-1] == "rest"
    assert m1[50] == "accelerating" and m1[150] == "decelerating"
    assert set(m2) == {"rest"}


def test_motion_outside_limits_gives_a_warning_and_at_limit():
    arm = planar_2r()
    arm.links[1].joint.limits = Limits(lower=-0.2, upper=0.2)
    scene = scene_of(arm, motion=Motion(type="quintic", duration=1.0, dt=0.01, start=[0, 0], goal=[0, 0.5]))
    table = solve(scene, "inverse-dynamics")
    assert any("joint 2" in w for w in table.warnings)
    assert 4 in set(table.column("motion2").astype(int))


def test_energies():
    arm = planar_2r()
    scene = scene_of(arm, motion=Motion(type="quintic", duration=1.0, dt=0.1, start=[0, 0], goal=[1.0, 0.5]))
    table = solve(scene, "inverse-dynamics")
    from raums_gui.dynamics import mass_matrix

    q, qd = table.block("q", 2), table.block("qd", 2)
    ke = 0.5 * np.einsum("si,sij,sj->s", qd, mass_matrix(arm, q), qd)
    np.testing.assert_allclose(table.column("kinetic_energy"), ke, rtol=1e-12, atol=1e-14)
    # potential: m g y of each centre of mass (gravity along -y)
    T = link_transforms(arm, q)
    y1 = (T[:, 0] @ np.array([-0.5, 0, 0, 1]))[:, 1]
    y2 = (T[:, 1] @ np.array([-0.4, 0, 0, 1]))[:, 1]
    np.testing.assert_allclose(table.column("potential_energy"), 9.81 * (2.0 * y1 + 1.5 * y2), rtol=1e-12, atol=1e-12)

