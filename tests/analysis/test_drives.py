"""Drive sizing on a hand-computed case, the limits' sources, the envelopes and the CSV."""
import csv

import numpy as np
import pytest

from arms import planar_2r, scene_of
from raums_gui.analysis import drive_sizing, envelope_polygon
from raums_gui.model.components import DH, Drive, Joint, Limits, Link, Manipulator, Motion
from raums_gui.model.robot import compile_manipulator
from raums_gui.problems import solve

RTOL = 1e-12


def one_joint(drive=None, limits=None):
    link = Link(name="l", joint=Joint(type="revolute", dh=DH(a=0.5), limits=limits or Limits()), mass=1.0,
                com=(-0.25, 0, 0), drive=drive or Drive())
    return Manipulator(name="one", links=[link])


# t = 0, 1, 2 s; τ = 2, −2, 4 N·m; q̇ = 1, 1, −1 rad/s  ->  p = τ q̇ = 2, −2, −4 W
T_ = np.array([0.0, 1.0, 2.0])
TAU = np.array([[2.0], [-2.0], [4.0]])
QD = np.array([[1.0], [1.0], [-1.0]])


def test_hand_computed_figures():
    arm = one_joint(Drive(gear_ratio=-10.0, torque_limit=5.0, velocity_limit=0.8))
    s = drive_sizing(arm, t=T_, qd=QD, tau=TAU)
    j = s.joints[0]
    assert (j.joint, j.name, j.torque_unit, j.speed_unit) == (1, "l", "N·m", "rad/s")
    assert j.peak_torque == 4.0 and j.t_peak_torque == 2.0
    assert j.peak_speed == 1.0 and j.t_peak_speed == 0.0
    # RMS: √(∫τ² dt / T) with the trapezoid rule: ∫ = (4+4)/2 + (4+16)/2 = 14, T = 2
    np.testing.assert_allclose(j.rms_torque, np.sqrt(7.0), rtol=RTOL)
    assert j.peak_power == 2.0 and j.peak_regen_power == 4.0
    # mean of the positive part: ∫max(p,0) = (2+0)/2 + 0 = 1 over 2 s
    np.testing.assert_allclose(j.mean_power, 0.5, rtol=RTOL)
    np.testing.assert_allclose(j.energy_abs, (2 + 2) / 2 + (2 + 4) / 2, rtol=RTOL)  # 5 J
    np.testing.assert_allclose(j.energy_net, (2 - 2) / 2 + (-2 - 4) / 2, rtol=RTOL)  # −3 J
    # motor side through |G| = 10: τ/G, G q̇
    np.testing.assert_allclose([j.motor_peak_torque, j.motor_rms_torque, j.motor_peak_speed],
                               [0.4, np.sqrt(7.0) / 10, 10.0], rtol=RTOL)
    np.testing.assert_allclose([j.motor_torque_limit, j.motor_speed_limit], [0.5, 8.0], rtol=RTOL)
    # margins: torque 1 − 4/5 = 0.2 (pass); speed 1 − 1/0.8 = −0.25 (fail)
    np.testing.assert_allclose([j.torque_margin, j.speed_margin], [0.2, -0.25], rtol=RTOL)
    assert j.torque_ok is True and j.speed_ok is False and j.ok is False
    # rectangle envelope: max over samples of max(|τ|/5, |q̇|/0.8) = 1.25
    np.testing.assert_allclose(j.envelope_utilization, 1.25, rtol=RTOL)
    assert j.envelope_ok is False
    np.testing.assert_allclose(s.peak_total_power, 2.0)
    np.testing.assert_allclose([s.energy_total_abs, s.energy_total_net], [5.0, -3.0], rtol=RTOL)
    assert s.ok is False and len(s.failures()) == 1 and "peak speed" in s.failures()[0]


def test_linear_envelope_and_polygons():
    arm = one_joint(Drive(torque_limit=5.0, velocity_limit=2.0))
    s = drive_sizing(arm, t=T_, qd=QD, tau=TAU, envelope="linear")
    j = s.joints[0]
    # |τ|/5 + |q̇|/2 per sample: 0.9, 0.9, 1.3
    np.testing.assert_allclose(j.envelope_utilization, 1.3, rtol=RTOL)
    assert j.torque_ok and j.speed_ok and j.envelope_ok is False and j.ok is False
    assert "envelope" in s.failures()[0]
    rect = s.torque_speed[0].polygon if s.envelope == "rectangle" else envelope_polygon(5.0, 2.0, "rectangle")
    np.testing.assert_array_equal(rect, [[-2, -5], [2, -5], [2, 5], [-2, 5], [-2, -5]])
    diamond = s.torque_speed[0].polygon
    np.testing.assert_array_equal(diamond, [[2, 0], [0, 5], [-2, 0], [0, -5], [2, 0]])
    assert envelope_polygon(np.nan, 2.0) is None
    motor = s.torque_speed[0].motor()
    np.testing.assert_array_equal(motor.speed, QD[:, 0]) and np.testing.assert_array_equal(motor.torque, TAU[:, 0])
    with pytest.raises(ValueError):
        drive_sizing(arm, t=T_, qd=QD, tau=TAU, envelope="circle")


def test_limit_sources_urdf_and_drive_the_smaller_counts():
    arm = one_joint(Drive(torque_limit=6.0), Limits(effort=4.5, velocity=3.0))
    j = drive_sizing(arm, t=T_, qd=QD, tau=TAU).joints[0]
    assert (j.torque_limit, j.torque_limit_source) == (4.5, "joint limits.effort")
    assert (j.speed_limit, j.speed_limit_source) == (3.0, "joint limits.velocity")
    assert j.torque_ok is True  # 4 <= 4.5
    # a RobotModel has no URDF limits: only the drive's
    j2 = drive_sizing(compile_manipulator(arm), t=T_, qd=QD, tau=TAU).joints[0]
    assert (j2.torque_limit, j2.torque_limit_source) == (6.0, "drive torque_limit")
    assert np.isnan(j2.speed_limit) and j2.speed_ok is None and np.isnan(j2.speed_margin)
    none = drive_sizing(one_joint(), t=T_, qd=QD, tau=TAU)
    assert none.joints[0].ok is None and none.ok is None and none.failures() == []


def test_sizing_of_a_result_table_and_csv(tmp_path):
    arm = planar_2r()
    arm.links[0].drive = Drive(gear_ratio=50.0, rotor_inertia=1e-4, torque_limit=80.0, velocity_limit=5.0)
    arm.links[1].joint.limits = Limits(lower=-6.3, upper=6.3, effort=1.0)  # too weak: fails
    scene = scene_of(arm, motion=Motion(type="quintic", duration=1.0, dt=0.01, start=[0, 0], goal=[1.0, -0.5]))
    table = solve(scene, "inverse-dynamics")
    s = drive_sizing(scene, table)
    tau, qd = table.block("tau", 2), table.block("qd", 2)
    np.testing.assert_allclose([j.peak_torque for j in s.joints], np.abs(tau).max(axis=0), rtol=RTOL)
    np.testing.assert_allclose([j.peak_speed for j in s.joints], np.abs(qd).max(axis=0), rtol=RTOL)
    assert s.joints[0].torque_ok and not s.joints[1].torque_ok
    path = tmp_path / "sizing.csv"
    s.write_csv(path)
    rows = list(csv.DictReader(path.open()))
    assert [r["joint"] for r in rows] == ["1", "2"]
    assert rows[0]["torque_ok"] == "pass" and rows[1]["torque_ok"] == "fail" and rows[1]["speed_ok"] == ""
    np.testing.assert_allclose(float(rows[0]["peak_torque"]), s.joints[0].peak_torque, rtol=RTOL)
    np.testing.assert_allclose(float(rows[0]["motor_peak_speed"]), 50 * s.joints[0].peak_speed, rtol=RTOL)
