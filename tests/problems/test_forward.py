"""The forward-dynamics problem: integrators, energy balance, round trip, limits, failures."""
import numpy as np
import pytest

from arms import planar_2r, random_arm, scene_of
from raums_gui.dynamics import forward_dynamics, inverse_dynamics
from raums_gui.model.components import Drive, Limits, Motion, Simulation, TorqueInput
from raums_gui.problems import RunError, solve


def test_euler_is_the_papers_equations_8_and_9_step_by_step():
    arm = planar_2r()
    tau = [3.0, -1.0]
    sim = Simulation(duration=0.05, dt=0.01, integrator="euler", initial_q=[0.3, -0.2], initial_qd=[0.1, 0.4],
                     torques=TorqueInput(type="constant", tau=tau))
    table = solve(scene_of(arm, simulation=sim), "forward-dynamics")
    q = np.array([0.3, -0.2])
    qd = np.array([0.1, 0.4])
    g = (0.0, -9.81, 0.0)
    for k in range(table.n_rows):
        np.testing.assert_allclose(table.block("q", 2)[k], q, rtol=0, atol=1e-15)
        np.testing.assert_allclose(table.block("qd", 2)[k], qd, rtol=0, atol=1e-15)
        qdd = forward_dynamics(arm, q, qd, tau, gravity=g)
        np.testing.assert_allclose(table.block("qdd", 2)[k], qdd, rtol=1e-13, atol=1e-13)
        q, qd = q + qd * 0.01, qd + qdd * 0.01  # (9) with the old velocity, (8)


def test_semi_implicit_euler_uses_the_new_velocity():
    arm = planar_2r()
    sim = Simulation(duration=0.02, dt=0.01, integrator="semi-implicit-euler", initial_q=[0.3, -0.2],
                     torques=TorqueInput(type="zero"))
    table = solve(scene_of(arm, simulation=sim), "forward-dynamics")
    qdd0 = table.block("qdd", 2)[0]
    qd1 = qdd0 * 0.01
    np.testing.assert_allclose(table.block("qd", 2)[1], qd1, rtol=1e-14)
    np.testing.assert_allclose(table.block("q", 2)[1], np.array([0.3, -0.2]) + qd1 * 0.01, rtol=1e-14)


def _energy_residual(table, n):
    """max |E(t) - E(0) - ∫ q̇·τ dt| (trapezoidal rule), J."""
    qd = table.block("qd", n)
    tau = table.block("tau", n)
    t = table.column("t")
    power = np.sum(qd * tau, axis=1)
    work = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(t))])
    E = table.column("total_energy")
    return np.max(np.abs(E - E[0] - work))


def test_energy_balance_holds_with_rk4_and_is_broken_by_coarse_euler():
    rng = np.random.default_rng(11)
    arm = random_arm(rng, 4, "standard", prismatic_share=0.25)
    sim = Simulation(duration=1.0, dt=1e-3, integrator="rk4", initial_q=list(rng.uniform(-1, 1, 4)),
                     initial_qd=list(rng.normal(size=4)), torques=TorqueInput(type="constant", tau=list(rng.normal(size=4))))
    scene = scene_of(arm, simulation=sim, gravity=(0, 0, -9.81))
    fine = solve(scene, "forward-dynamics")
    E_scale = np.ptp(fine.column("kinetic_energy")) + 1.0
    assert _energy_residual(fine, 4) < 1e-5 * E_scale
    scene.simulation.integrator = "euler"
    scene.simulation.dt = 1e-2
    coarse = solve(scene, "forward-dynamics")
    assert _energy_residual(coarse, 4) > 1e-2 * E_scale


def test_round_trip_motion_to_torques_to_motion():
    rng = np.random.default_rng(21)
    arm = random_arm(rng, 5, "mixed")
    start = list(rng.uniform(-1, 1, 5))
    goal = list(rng.uniform(-1, 1, 5))
    motion = Motion(type="quintic", duration=1.0, dt=1e-3, start=start, goal=goal)
    sim = Simulation(duration=1.0, dt=1e-3, integrator="rk4", torques=TorqueInput(type="from-motion"))
    scene = scene_of(arm, motion=motion, simulation=sim, gravity=(0, 0, -9.81))
    for method in ("lagrange-euler", "newton-euler"):
        inv = solve(scene, "inverse-dynamics", method=method)
        fwd = solve(scene, "forward-dynamics", method=method)
        assert fwd.n_rows == inv.n_rows
        np.testing.assert_allclose(fwd.block("q", 5), inv.block("q", 5), rtol=0, atol=1e-9)
        np.testing.assert_allclose(fwd.block("qd", 5), inv.block("qd", 5), rtol=0, atol=1e-8)
        np.testing.assert_allclose(fwd.block("tau", 5), inv.block("tau", 5), rtol=1e-12, atol=1e-12)


def test_round_trip_with_drives_and_loads():
    from raums_gui.model.components import Load

    arm = planar_2r()
    for link in arm.links:
        link.drive = Drive(gear_ratio=50.0, rotor_inertia=2e-4, viscous_friction=0.3)
    loads = [Load(name="push", type="force", link="fore", vector=(0.0, -20.0, 0.0), point=(0.0, 0.0, 0.0), frame="world",
                  start=0.2, end=0.6),
             Load(name="twist", type="moment", link="upper", vector=(0.0, 0.0, 1.5), frame="link")]
    motion = Motion(type="quintic", duration=1.0, dt=1e-3, start=[0.0, 0.0], goal=[1.0, -0.8])
    sim = Simulation(duration=1.0, dt=1e-3, integrator="rk4", torques=TorqueInput(type="from-motion"))
    scene = scene_of(arm, motion=motion, simulation=sim, loads=loads)
    inv = solve(scene, "inverse-dynamics")
    fwd = solve(scene, "forward-dynamics")
    # the force switches on and off inside the run: the torque table jumps there, so RK4 is
    # first order across those two steps only
    np.testing.assert_allclose(fwd.block("q", 2), inv.block("q", 2), rtol=0, atol=1e-5)


def test_joint_stops_at_its_limit_and_the_table_says_so():
    arm = planar_2r()
    arm.links[0].joint.limits = Limits(lower=-0.5, upper=0.5)
    sim = Simulation(duration=1.0, dt=1e-3, integrator="rk4", initial_q=[0.0, 0.0],
                     torques=TorqueInput(type="constant", tau=[60.0, 0.0]))
    table = solve(scene_of(arm, simulation=sim), "forward-dynamics")
    q1 = table.column("q1")
    assert q1.max() <= 0.5 + 1e-15
    held = table.column("motion1")[q1 >= 0.5]
    assert len(held) > 100
    assert np.all(held == 4)  # at-limit
    assert np.all(table.column("qd1")[q1 >= 0.5] == 0.0)
    last = [table.columns[table.index("motion1")].labels[int(v)] for v in table.column("motion1")[-1:]]
    assert last == ["at-limit"]


def test_singular_mass_matrix_is_a_clear_error():
    from raums_gui.model.components import Inertia

    arm = planar_2r()
    arm.links[1].mass = 0.0
    arm.links[1].inertia = Inertia()
    sim = Simulation(duration=0.1, dt=1e-3, torques=TorqueInput(type="zero"))
    with pytest.raises(RunError, match="singular.*fore"):
        solve(scene_of(arm, simulation=sim), "forward-dynamics")


def test_blow_up_is_reported_with_advice():
    arm = planar_2r()
    sim = Simulation(duration=50.0, dt=0.5, integrator="euler", initial_qd=[30.0, -40.0], torques=TorqueInput(type="zero"))
    with pytest.raises(RunError, match="diverged.*rk4") as info:
        solve(scene_of(arm, simulation=sim), "forward-dynamics")
    assert 0 < info.value.table.n_rows < 101


def test_pd_with_gravity_compensation_reaches_its_target():
    arm = planar_2r()
    target = [0.7, -0.4]
    sim = Simulation(duration=4.0, dt=1e-3, integrator="rk4",
                     torques=TorqueInput(type="pd", kp=[200.0, 100.0], kd=[40.0, 20.0], target=target))
    table = solve(scene_of(arm, simulation=sim), "forward-dynamics")
    np.testing.assert_allclose(table.block("q", 2)[-1], target, rtol=0, atol=1e-4)
    # at rest on target the commanded torque is the gravity torque
    np.testing.assert_allclose(table.block("tau", 2)[-1], inverse_dynamics(arm, target, [0, 0], [0, 0], gravity=(0, -9.81, 0)),
                               rtol=1e-3, atol=1e-3)


def test_cancel_and_chunks():
    from raums_gui.problems import Cancelled

    arm = planar_2r()
    sim = Simulation(duration=99.0, dt=1e-4, torques=TorqueInput(type="zero"))  # 990,001 samples: under the limit
    seen = []
    with pytest.raises(Cancelled) as info:
        solve(scene_of(arm, simulation=sim), "forward-dynamics",
              on_chunk=lambda table, fraction: seen.append((table.n_rows, fraction)),
              should_cancel=lambda: len(seen) >= 3)
    assert info.value.table.status == "cancelled"
    rows = [r for r, _ in seen]
    assert rows == sorted(rows) and 0 < rows[-1] < 990_001
