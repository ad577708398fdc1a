"""Energy balance residual and the integrator comparison."""
import dataclasses
from pathlib import Path

import numpy as np

from arms import planar_2r, random_arm, scene_of
from raums_gui.analysis import add_energy_columns, compare_integrators, energy_balance
from raums_gui.io import load_scene
from raums_gui.model.components import Drive, Load, Motion, Simulation, TorqueInput
from raums_gui.problems import solve

REL_FINE = 1e-6  # RK4 at dt = 1 ms: integration and trapezoid errors far below this share of the energy scale
REL_COARSE = 1e-2  # explicit Euler at dt = 10 ms gains more than this
REL_PUMA = 1e-4  # PUMA 560 inverse run at dt = 10 ms: the trapezoid rule's O(dt²) error is ~1e-5 of the scale
PUMA_560 = Path(__file__).resolve().parents[2] / "scenes" / "puma560.json"


def swing(integrator, dt, duration=2.0, **kw):
    sim = Simulation(duration=duration, dt=dt, integrator=integrator, initial_q=[0.0, 0.0], initial_qd=[0.0, 0.0],
                     torques=TorqueInput(type="zero"))
    return scene_of(planar_2r(), simulation=sim, **kw)


def test_rk4_fine_step_balances():
    scene = swing("rk4", 1e-3)
    table = solve(scene, "forward-dynamics")
    b = energy_balance(table, scene)
    assert b.relative_residual < REL_FINE
    assert b.verdict == "balanced" and b.warnings("rk4", 1e-3) == []
    np.testing.assert_allclose(b.work, 0.0, atol=0)  # no torques, friction or loads: no work
    assert b.scale > 1.0  # the arm falls from horizontal: tens of joules of kinetic energy


def test_paper_euler_coarse_step_gains_energy():
    scene = swing("euler", 1e-2)
    b = energy_balance(solve(scene, "forward-dynamics"), scene)
    assert b.relative_residual > REL_COARSE
    assert b.residual[-1] > 0 and b.verdict == "gains energy"
    (w,) = b.warnings("euler", 1e-2)
    assert "gains energy" in w and "refine simulation.dt" in w and "rk4" in w


def test_friction_torque_and_loads_enter_the_balance():
    """A driven, damped arm with an external force: only with the friction and load powers in
    the books does the residual vanish."""
    arm = planar_2r()
    for link in arm.links:
        link.drive = Drive(gear_ratio=30.0, rotor_inertia=2e-4, viscous_friction=0.8)
    load = Load(name="f", type="force", link="fore", vector=(4.0, 6.0, 0.0), point=(0.0, 0.0, 0.0), frame="world")
    sim = Simulation(duration=2.0, dt=1e-3, integrator="rk4", initial_q=[0.2, -0.4], initial_qd=[0.0, 1.0],
                     torques=TorqueInput(type="constant", tau=[15.0, -3.0]))
    scene = scene_of(arm, simulation=sim, loads=[load])
    table = solve(scene, "forward-dynamics")
    b = energy_balance(table, scene)
    assert b.relative_residual < REL_FINE
    assert np.all(b.friction_power >= 0) and b.friction_power.max() > 0.1
    assert np.abs(b.load_power).max() > 0.1 and np.abs(b.input_power).max() > 1.0
    # leaving either power out breaks the balance
    E = b.total - b.total[0]
    from raums_gui.analysis._common import cumtrapz

    assert np.abs(E - cumtrapz(b.input_power + b.load_power, b.t)).max() / b.scale > 100 * REL_FINE
    assert np.abs(E - cumtrapz(b.input_power - b.friction_power, b.t)).max() / b.scale > 100 * REL_FINE
    add_energy_columns(table, b)
    np.testing.assert_array_equal(table.column("energy_residual"), b.residual)
    for c in ("input_power", "friction_power", "load_power", "work", "power_residual"):
        assert c in table.column_names


def test_inverse_dynamics_run_balances_with_coulomb_friction():
    rng = np.random.default_rng(7)
    arm = random_arm(rng, 4, "mixed")
    for link in arm.links:
        link.drive = Drive(gear_ratio=20.0, rotor_inertia=1e-4, viscous_friction=0.5, coulomb_friction=1.2)
    load = Load(name="m", type="moment", link=arm.links[3].name, vector=(0.3, -0.2, 0.5), frame="link")
    scene = scene_of(arm, motion=Motion(type="quintic", duration=1.0, dt=1e-3, start=list(rng.uniform(-1, 1, 4)),
                                        goal=list(rng.uniform(-1, 1, 4))), loads=[load], gravity=(0, 0, -9.81))
    b = energy_balance(solve(scene, "inverse-dynamics"), scene)
    assert b.relative_residual < REL_FINE


def test_puma_560_inverse_run_balances_with_asymmetric_coulomb_friction():
    """The bundled PUMA 560 has Corke's asymmetric Coulomb pairs [c_pos, c_neg]: the friction
    power must use the torque of the direction of motion (the mean left a 3.9 % residual and the
    verdict "loses energy"). What remains is the trapezoid rule's O(dt²) error."""
    scene = load_scene(PUMA_560)
    assert scene.manipulator.links[1].drive.coulomb_pair[0] != scene.manipulator.links[1].drive.coulomb_pair[1]
    b = energy_balance(solve(scene, "inverse-dynamics"), scene)
    assert b.relative_residual < REL_PUMA and b.verdict == "balanced"
    assert b.friction_power.max() > 1.0  # the friction is in the books: watts of it
    scene.motion = dataclasses.replace(scene.motion, dt=scene.motion.dt / 2)
    half = energy_balance(solve(scene, "inverse-dynamics"), scene)
    np.testing.assert_allclose(b.relative_residual / half.relative_residual, 4.0, rtol=0.1)  # second order


def test_symmetric_coulomb_friction_power_is_c_abs_qd():
    rng = np.random.default_rng(11)
    arm = random_arm(rng, 3, "mixed")
    for link in arm.links:
        link.drive = Drive(viscous_friction=0.3, coulomb_friction=0.7)
    scene = scene_of(arm, motion=Motion(type="quintic", duration=1.0, dt=1e-2, start=list(rng.uniform(-1, 1, 3)),
                                        goal=list(rng.uniform(-1, 1, 3))))
    table = solve(scene, "inverse-dynamics")
    qd = table.block("qd", 3)
    b = energy_balance(table, scene)
    np.testing.assert_array_equal(b.friction_power, (0.3 * qd**2 + 0.7 * np.abs(qd)).sum(axis=1))


def test_compare_integrators_step_halving_and_methods():
    scene = swing("rk4", 1e-2, duration=1.0)
    c = compare_integrators(scene)
    labels = [r.label for r in c.runs]
    assert labels == ["rk4, dt = 0.01 s", "rk4, dt = 0.005 s", "euler, dt = 0.01 s", "semi-implicit-euler, dt = 0.01 s",
                      "rk4, dt = 0.0025 s"]
    assert c.reference == "rk4, dt = 0.0025 s"
    ref = c.run(c.reference)
    assert ref.max_dq == 0.0
    rk, rk2, eu, si = (c.run(x) for x in labels[:4])
    assert all(r.status == "complete" for r in c.runs)
    assert rk.max_dq < 1e-4 and rk2.max_dq < rk.max_dq / 8  # fourth order: ~16x per halving (vs the reference)
    assert eu.max_dq > 100 * rk.max_dq and si.max_dq > 100 * rk.max_dq
    assert eu.balance.verdict == "gains energy" and rk.balance.verdict == "balanced"
    assert any(w.startswith("euler, dt = 0.01 s") for w in c.warnings)
    summary = c.summary()
    assert [s["label"] for s in summary] == labels and summary[2]["verdict"] == "gains energy"
    assert summary[0]["samples"] == 101 and summary[-1]["samples"] == 401


def test_a_diverging_run_is_kept_with_its_message():
    arm = planar_2r()
    sim = Simulation(duration=2.0, dt=0.05, integrator="euler", initial_q=[0.0, 0.0], initial_qd=[0.0, 0.0],
                     torques=TorqueInput(type="pd", kp=[1e6, 1e6], kd=[0.0, 0.0], target=[1.0, 1.0],
                                         gravity_compensation=False))
    c = compare_integrators(scene_of(arm, simulation=sim), integrators=("euler",), halvings=0, reference_halvings=0)
    (run,) = [r for r in c.runs if r.integrator == "euler"]
    assert run.status == "failed" and "diverged" in run.message and run.table.n_rows > 0
    assert any("diverged" in w for w in c.warnings)
