"""Our rigid-body dynamics against published models and independent implementations.

- The PUMA 560 and the Stanford arm of Corke's Robotics Toolbox (roboticstoolbox-python): the
  bundled scenes must reproduce the toolbox's parameters, and ``inverse_dynamics`` /
  ``mass_matrix`` (both methods) must agree with the toolbox's ``rne`` / ``inertia``. The toolbox
  adds motor inertia and friction to those, so the rigid-body comparison uses a copy of its model
  with Jm = B = Tc = 0; a second comparison checks our drive fields (G²·Jm, joint-side viscous
  and asymmetric Coulomb friction) against the toolbox's full model.
- Every bundled scene against Pinocchio (``rnea``, ``crba``, ``aba``), both through our own
  bridge (the compiled model) and through a Pinocchio model built straight from the scene file's
  JSON (so that the compilation of DH and origin/axis joints is checked too).
- Every bundled scene loads, validates, and its joint vectors have length n.

Random states are seeded (``np.random.default_rng(seed)``).
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from raums_gui.dynamics import forward_dynamics, inverse_dynamics, kernels, mass_matrix
from raums_gui.dynamics.rigid import drive_arrays, method_code, model_arrays
from raums_gui.io import load_scene
from raums_gui.model.loads import compile_loads
from raums_gui.model.robot import REVOLUTE, compile_manipulator
from raums_gui.model.validation import validate_scene

SCENES_DIR = Path(__file__).resolve().parents[2] / "scenes"
ALL_SCENES = sorted(SCENES_DIR.glob("*.json"))
METHODS = ("lagrange-euler", "newton-euler")
SAMPLES = 16

# Tolerances, by name. Our numbers and the references agree to a few ulp of the largest entry;
# the absolute floors only matter for entries that are zero or nearly so.
RTOL = 1e-10
ATOL_TAU = 1e-10  # N·m (N for a prismatic joint)
ATOL_MASS = 1e-12  # kg·m² (kg)
ATOL_QDD = 1e-9  # rad/s² (m/s²); forward dynamics divides by small wrist inertias
RTOL_PARAM = 1e-11  # scene file values against the toolbox's (the files print 12 digits)

TOOLBOX_MODELS = {"puma560.json": "Puma560", "stanford.json": "Stanford"}


def scene_id(path: Path) -> str:
    return path.stem


# --------------------------------------------------------------------------- helpers


def random_states(model, seed, samples=SAMPLES):
    """q inside the joint limits (revolute joints also within ±π; an open prismatic range
    within ±0.5 m), q̇ and q̈ normal."""
    rng = np.random.default_rng(seed)
    revolute = model.joint_type == REVOLUTE
    span = np.where(revolute, math.pi, 0.5)
    lo = np.where(np.isfinite(model.q_lower), model.q_lower, -span)
    hi = np.where(np.isfinite(model.q_upper), model.q_upper, span)
    lo = np.where(revolute, np.maximum(lo, -math.pi), lo)
    hi = np.where(revolute, np.minimum(hi, math.pi), hi)
    q = rng.uniform(lo, hi, size=(samples, model.n))
    qd = rng.normal(0.0, 1.0, size=(samples, model.n))
    qdd = rng.normal(0.0, 2.0, size=(samples, model.n))
    return q, qd, qdd


@pytest.fixture(scope="module")
def rtb():
    return pytest.importorskip(
        "roboticstoolbox",
        reason="roboticstoolbox-python (pip install roboticstoolbox-python) is the reference for the PUMA 560 and Stanford arm",
    )


def toolbox_model(rtb, scene_file: str):
    return getattr(rtb.models.DH, TOOLBOX_MODELS[scene_file])()


def rigid_copy(rtb, robot):
    """The toolbox robot with its drive terms removed: Jm = B = Tc = 0, G = 1 (a fresh DHRobot,
    because the toolbox's compiled rne caches link data at its first call)."""
    links = []
    for L in robot.links:
        common = dict(a=L.a, alpha=L.alpha, offset=L.offset, m=L.m, r=L.r, I=L.I, qlim=L.qlim,
                      Jm=0.0, G=1.0, B=0.0, Tc=[0.0, 0.0])
        if L.isprismatic:
            links.append(rtb.PrismaticDH(theta=L.theta, **common))
        else:
            links.append(rtb.RevoluteDH(d=L.d, **common))
    return rtb.DHRobot(links, name=f"rigid {robot.name}", gravity=robot.gravity)


def toolbox_case(rtb, scene_file, seed):
    scene = load_scene(SCENES_DIR / scene_file)
    robot = toolbox_model(rtb, scene_file)
    model = compile_manipulator(scene.manipulator)  # its limits are the toolbox's (tested below)
    return (scene, robot, model, *random_states(model, seed))


# --------------------------------------------------------------------------- the toolbox models


@pytest.mark.parametrize("scene_file", sorted(TOOLBOX_MODELS))
def test_scene_reproduces_toolbox_parameters(rtb, scene_file):
    scene = load_scene(SCENES_DIR / scene_file)
    robot = toolbox_model(rtb, scene_file)
    m = scene.manipulator
    assert m.dh_convention == "standard" and not robot.mdh
    assert m.base.is_identity() and np.allclose(robot.base.A, np.eye(4))
    np.testing.assert_allclose(scene.gravity, robot.gravity, rtol=0, atol=0)
    assert m.n == robot.n
    for link, L in zip(m.links, robot.links):
        assert link.joint.type == ("prismatic" if L.isprismatic else "revolute"), link.name
        assert L.offset == 0
        dh = link.joint.dh
        np.testing.assert_allclose([dh.a, dh.alpha, dh.d, dh.theta], [L.a, L.alpha, L.d, L.theta],
                                   rtol=RTOL_PARAM, atol=1e-15, err_msg=link.name)
        np.testing.assert_allclose(link.mass, L.m, rtol=RTOL_PARAM, atol=0, err_msg=link.name)
        np.testing.assert_allclose(link.com, L.r, rtol=RTOL_PARAM, atol=0, err_msg=link.name)
        np.testing.assert_allclose(link.inertia.matrix(), L.I, rtol=RTOL_PARAM, atol=0, err_msg=link.name)
        np.testing.assert_allclose([link.joint.limits.lower, link.joint.limits.upper], L.qlim,
                                   rtol=RTOL_PARAM, atol=0, err_msg=link.name)


@pytest.mark.parametrize("scene_file", sorted(TOOLBOX_MODELS))
def test_drive_data_converted_from_toolbox(rtb, scene_file):
    """Corke's Jm, B and Tc are motor side; our rotor_inertia is motor side (reflected G²·Jm),
    our viscous and Coulomb friction joint side. The toolbox's Link.friction(q̇) is the joint-side
    friction torque, −(G²·B·q̇ + |G|·Tc⁺ for q̇ > 0, |G|·Tc⁻ for q̇ < 0) with Tc⁻ < 0; ours is
    b·q̇ + (c_pos for q̇ > 0, −c_neg for q̇ < 0), so b = G²·B, c_pos = |G|·Tc⁺, c_neg = |G|·|Tc⁻|."""
    scene = load_scene(SCENES_DIR / scene_file)
    robot = toolbox_model(rtb, scene_file)
    model = compile_manipulator(scene.manipulator)
    G = np.array([L.G for L in robot.links], dtype=float)
    Jm = np.array([L.Jm for L in robot.links], dtype=float)
    B = np.array([L.B for L in robot.links], dtype=float)
    Tc = np.array([L.Tc for L in robot.links], dtype=float)
    np.testing.assert_allclose(model.gear_ratio, G, rtol=RTOL_PARAM, atol=0)
    np.testing.assert_allclose(model.rotor_inertia, Jm, rtol=RTOL_PARAM, atol=0)
    np.testing.assert_allclose(model.reflected_inertia, G**2 * Jm, rtol=RTOL_PARAM, atol=0)
    np.testing.assert_allclose(model.viscous_friction, G**2 * B, rtol=RTOL_PARAM, atol=0)
    np.testing.assert_allclose(model.coulomb_pos, np.abs(G) * Tc[:, 0], rtol=RTOL_PARAM, atol=0)
    np.testing.assert_allclose(model.coulomb_neg, np.abs(G) * np.abs(Tc[:, 1]), rtol=RTOL_PARAM, atol=0)
    for qd in (1.0, -1.0, 0.0, 2.5, -0.3):
        theirs = np.array([-L.friction(qd) for L in robot.links])
        np.testing.assert_allclose(model.friction_torque(np.full(model.n, qd)), theirs, rtol=RTOL_PARAM, atol=1e-15,
                                   err_msg=f"qd = {qd}")
    if scene_file == "puma560.json":  # Corke's friction is asymmetric: kept as pairs in the file
        assert all(link.drive.coulomb_asymmetric for link in scene.manipulator.links)
        assert np.all(model.coulomb_pos != model.coulomb_neg)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("scene_file", sorted(TOOLBOX_MODELS))
def test_inverse_dynamics_matches_toolbox_rne(rtb, scene_file, method):
    scene, robot, model, q, qd, qdd = toolbox_case(rtb, scene_file, seed=560)
    reference = rigid_copy(rtb, robot).rne(q, qd, qdd, gravity=scene.gravity)
    tau = inverse_dynamics(model, q, qd, qdd, gravity=scene.gravity, method=method)
    np.testing.assert_allclose(tau, reference, rtol=RTOL, atol=ATOL_TAU)
    # gravity alone, where the toolbox's sign convention would show first
    reference = rigid_copy(rtb, robot).rne(q, 0 * q, 0 * q, gravity=scene.gravity)
    tau = inverse_dynamics(model, q, 0 * q, 0 * q, gravity=scene.gravity, method=method)
    np.testing.assert_allclose(tau, reference, rtol=RTOL, atol=ATOL_TAU)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("scene_file", sorted(TOOLBOX_MODELS))
def test_mass_matrix_matches_toolbox_inertia(rtb, scene_file, method):
    scene, robot, model, q, _, _ = toolbox_case(rtb, scene_file, seed=1986)
    reference = rigid_copy(rtb, robot).inertia(q)
    M = mass_matrix(model, q, method=method)
    np.testing.assert_allclose(M, reference, rtol=RTOL, atol=ATOL_MASS)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("scene_file", sorted(TOOLBOX_MODELS))
def test_drive_terms_match_toolbox(rtb, scene_file, method):
    """The toolbox's own model, motor inertia and its asymmetric Coulomb and viscous friction
    included, equals our drive torques (rigid body + G²·Jm·q̈ + b·q̇ + c_pos or −c_neg), with q̇ of
    both signs and zero on some joints; its inertia equals our D + G²·Jm."""
    scene, robot, model, q, qd, qdd = toolbox_case(rtb, scene_file, seed=1994)
    qd[::4, ::2] = 0.0  # at rest: no Coulomb friction
    reference = robot.rne(q, qd, qdd, gravity=scene.gravity)
    out = np.empty_like(q)
    kernels.batch_drive_torque(method_code(method), model_arrays(model), np.zeros(len(q)), q, qd, qdd,
                               np.asarray(scene.gravity, dtype=float), compile_loads([], model), drive_arrays(model),
                               out)
    np.testing.assert_allclose(out, reference, rtol=RTOL, atol=ATOL_TAU)
    if np.any(model.coulomb_pos):  # the PUMA: its Coulomb friction really is in the comparison
        no_coulomb = robot.nofriction(coulomb=True, viscous=False).rne(q, qd, qdd, gravity=scene.gravity)
        assert np.max(np.abs(no_coulomb - reference)) > 0.1
    M = mass_matrix(model, q, method=method) + np.diag(model.reflected_inertia)
    np.testing.assert_allclose(M, robot.inertia(q), rtol=RTOL, atol=ATOL_MASS)


# --------------------------------------------------------------------------- Pinocchio


@pytest.fixture(scope="module")
def pin():
    return pytest.importorskip("pinocchio", reason="Pinocchio (pip install pin) is the independent reference")


def _se3(pin, T):
    return pin.SE3(np.array(T[:3, :3]), np.array(T[:3, 3]))


def _pose(pose: dict | None) -> np.ndarray:
    """4x4 of a scene-file pose, written out here from docs/scene-format.md (R = Rz(yaw)·Ry(pitch)·Rx(roll))."""
    pose = pose or {}
    x, y, z = pose.get("xyz", [0.0, 0.0, 0.0])
    r, p, w = pose.get("rpy", [0.0, 0.0, 0.0])
    Rx = np.array([[1, 0, 0], [0, math.cos(r), -math.sin(r)], [0, math.sin(r), math.cos(r)]])
    Ry = np.array([[math.cos(p), 0, math.sin(p)], [0, 1, 0], [-math.sin(p), 0, math.cos(p)]])
    Rz = np.array([[math.cos(w), -math.sin(w), 0], [math.sin(w), math.cos(w), 0], [0, 0, 1]])
    T = np.eye(4)
    T[:3, :3] = Rz @ Ry @ Rx
    T[:3, 3] = (x, y, z)
    return T


def _rz(t):
    T = np.eye(4)
    T[:2, :2] = [[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]]
    return T


def _rx(t):
    T = np.eye(4)
    T[1:3, 1:3] = [[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]]
    return T


def _tz(d):
    T = np.eye(4)
    T[2, 3] = d
    return T


def _tx(a):
    T = np.eye(4)
    T[0, 3] = a
    return T


def pinocchio_from_file(pin, path: Path):
    """A Pinocchio model built from the scene file's JSON alone (not from our loader/compiler).

    Standard DH: joint i moves about z of link frame i−1; link frame i = joint frame after the
    motion · Rz(θ)·Tz(d)·Tx(a)·Rx(α). Modified DH: joint frame = link frame i−1 · Rx(α)·Tx(a), link
    frame = that after the motion · Rz(θ)·Tz(d). Origin/axis: joint frame = link frame i−1 ·
    origin, motion about/along the axis, link frame = the joint frame after the motion.
    """
    doc = json.loads(path.read_text(encoding="utf-8"))
    man = doc["manipulator"]
    convention = man.get("dh_convention", "standard")
    model = pin.Model()
    model.gravity.linear = np.array(doc.get("gravity", [0.0, 0.0, -9.81]), dtype=float)
    parent, placement = 0, _pose(man.get("base"))  # placement: parent joint frame -> this joint frame
    for k, link in enumerate(man["links"]):
        joint = link["joint"]
        prismatic = joint["type"] == "prismatic"
        if "dh" in joint:
            dh = {"a": 0.0, "alpha": 0.0, "d": 0.0, "theta": 0.0, **joint["dh"]}
            jm = pin.JointModelPZ() if prismatic else pin.JointModelRZ()
            if convention == "standard":
                pre, post = np.eye(4), _rz(dh["theta"]) @ _tz(dh["d"]) @ _tx(dh["a"]) @ _rx(dh["alpha"])
            else:
                pre, post = _rx(dh["alpha"]) @ _tx(dh["a"]), _rz(dh["theta"]) @ _tz(dh["d"])
        else:
            axis = np.array(joint["axis"], dtype=float)
            axis /= np.linalg.norm(axis)
            jm = pin.JointModelPrismaticUnaligned(axis) if prismatic else pin.JointModelRevoluteUnaligned(axis)
            pre, post = _pose(joint.get("origin")), np.eye(4)
        parent = model.addJoint(parent, jm, _se3(pin, placement @ pre), f"joint{k + 1}")
        I = {"ixx": 0.0, "iyy": 0.0, "izz": 0.0, "ixy": 0.0, "ixz": 0.0, "iyz": 0.0, **link.get("inertia", {})}
        tensor = np.array([[I["ixx"], I["ixy"], I["ixz"]], [I["ixy"], I["iyy"], I["iyz"]], [I["ixz"], I["iyz"], I["izz"]]])
        inertia = pin.Inertia(float(link.get("mass", 0.0)), np.array(link.get("com", [0.0, 0.0, 0.0]), dtype=float), tensor)
        model.appendBodyToJoint(parent, inertia, _se3(pin, post))
        placement = post
    return model


def pinocchio_reference(pin, pmodel, q, qd, qdd):
    data = pmodel.createData()
    tau = np.array([pin.rnea(pmodel, data, q[k], qd[k], qdd[k]).copy() for k in range(len(q))])
    M = np.array([pin.crba(pmodel, data, q[k]).copy() for k in range(len(q))])
    M = np.triu(M) + np.swapaxes(np.triu(M, 1), 1, 2)  # crba fills (at least) the upper triangle
    qdd_aba = np.array([pin.aba(pmodel, data, q[k], qd[k], tau[k]).copy() for k in range(len(q))])
    return tau, M, qdd_aba


def pinocchio_case(scene_path, seed):
    scene = load_scene(scene_path)
    model = compile_manipulator(scene.manipulator)
    return (scene, model, *random_states(model, seed))


@pytest.mark.parametrize("builder", ["bridge", "from-file"])
@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("scene_path", ALL_SCENES, ids=scene_id)
def test_against_pinocchio(pin, scene_path, method, builder):
    scene, model, q, qd, qdd = pinocchio_case(scene_path, seed=2017)
    if builder == "bridge":
        from raums_gui.io.pinocchio_bridge import to_pinocchio

        pmodel = to_pinocchio(model)
        pmodel.gravity.linear = np.array(scene.gravity, dtype=float)
    else:
        pmodel = pinocchio_from_file(pin, scene_path)
    tau_ref, M_ref, qdd_ref = pinocchio_reference(pin, pmodel, q, qd, qdd)
    np.testing.assert_allclose(inverse_dynamics(model, q, qd, qdd, gravity=scene.gravity, method=method),
                               tau_ref, rtol=RTOL, atol=ATOL_TAU)
    np.testing.assert_allclose(mass_matrix(model, q, method=method), M_ref, rtol=RTOL, atol=ATOL_MASS)
    np.testing.assert_allclose(forward_dynamics(model, q, qd, tau_ref, gravity=scene.gravity, method=method),
                               qdd_ref, rtol=RTOL, atol=ATOL_QDD)
    np.testing.assert_allclose(qdd_ref, qdd, rtol=1e-8, atol=ATOL_QDD)  # the reference is consistent


# --------------------------------------------------------------------------- the bundled scenes


def test_scenes_are_bundled():
    names = {p.name for p in ALL_SCENES}
    assert {"planar_2link.json", "puma560.json", "stanford.json", "scara.json", "payload_cell.json"} <= names


@pytest.mark.parametrize("scene_path", ALL_SCENES, ids=scene_id)
def test_scene_loads_and_validates(scene_path):
    text = scene_path.read_text(encoding="utf-8")
    assert text.startswith('{\n  "format": "raums-scene",\n  "version": 1,'), "pretty-printed, 2-space indent"
    scene = load_scene(scene_path)
    findings = validate_scene(scene)
    assert not [f for f in findings if f.severity == "error"]
    m = scene.manipulator
    n = m.n
    assert n >= 2
    for link in m.links:
        assert link.shapes, f"{link.name} has no shapes"
    motion, sim = scene.motion, scene.simulation
    assert motion is not None and sim is not None
    lower = np.array([-np.inf if l.joint.limits.lower is None else l.joint.limits.lower for l in m.links])
    upper = np.array([np.inf if l.joint.limits.upper is None else l.joint.limits.upper for l in m.links])

    def within_limits(q, what):
        q = np.asarray(q, dtype=float)
        assert q.shape == (n,), f"{what} has {q.shape} values, want {n}"
        assert np.all((q >= lower) & (q <= upper)), f"{what} is outside the joint limits"

    if motion.type in ("quintic", "trapezoidal"):
        within_limits(motion.start, "motion.start")
        within_limits(motion.goal, "motion.goal")
    elif motion.type == "via-points":
        for k, (_, q) in enumerate(motion.points):
            within_limits(q, f"motion.points[{k}].q")
    else:
        for k, q in enumerate(motion.q):
            within_limits(q, f"motion.q[{k}]")
    if sim.initial_q is not None:
        within_limits(sim.initial_q, "simulation.initial.q")
    if sim.initial_qd is not None:
        assert len(sim.initial_qd) == n
    tq = sim.torques
    for key in ("kp", "kd"):
        if getattr(tq, key) is not None:
            assert len(getattr(tq, key)) == n
    if tq.target is not None:
        within_limits(tq.target, "simulation.torques.target")
    if tq.type == "constant":
        assert len(tq.tau) == n
    if tq.type == "table":
        assert all(len(row) == n for row in tq.tau)
    names = {l.name for l in m.links}
    for load in scene.loads:
        assert load.link in names
    # the mass matrix is regular along the motion's ends, so forward dynamics is defined
    model = compile_manipulator(m)
    for q in ([motion.start, motion.goal] if motion.start is not None else []):
        assert np.linalg.cond(mass_matrix(model, np.asarray(q, dtype=float))) < 1e8


def test_puma_link1_inertia_only_warns():
    """Armstrong et al. lump link 1's inertia about the waist axis (Iyy = 0.35, Ixx = Izz = 0):
    it breaks the triangle inequality, which the loader reports as a warning, not an error."""
    scene = load_scene(SCENES_DIR / "puma560.json")
    findings = validate_scene(scene)
    assert not [f for f in findings if f.severity == "error"]
    assert any(f.severity == "warning" and f.place == "manipulator.links[0].inertia" for f in findings)


def test_payload_cell_exercises_origin_axis_joints_and_loads():
    scene = load_scene(SCENES_DIR / "payload_cell.json")
    m = scene.manipulator
    assert m.n == 6
    assert all(l.joint.dh is None and l.joint.axis is not None for l in m.links)
    assert {load.type for load in scene.loads} == {"force", "moment"}
    force = next(load for load in scene.loads if load.type == "force")
    assert force.link == m.links[-1].name and force.frame == "world" and force.start is not None
    np.testing.assert_allclose(force.point, m.tool.xyz, rtol=0, atol=1e-12)  # at the tool point
    assert {o.shape.type for o in scene.environment} >= {"box", "cylinder", "sphere", "capsule"}
