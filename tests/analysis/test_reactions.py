"""Joint reactions against hand-derived values (planar 2R) and Newton–Euler's laws for the whole arm."""
import numpy as np
import pytest

from arms import planar_2r, random_arm, scene_of
from raums_gui.analysis import add_reaction_columns, joint_reactions, torque_terms
from raums_gui.kinematics import body_transforms, link_transforms, point_jacobian
from raums_gui.model.components import Drive, Load, Motion
from raums_gui.model.robot import compile_manipulator
from raums_gui.problems import solve

G, M1, M2, L1, L2 = 9.81, 2.0, 1.5, 1.0, 0.8
I1, I2 = M1 * L1**2 / 12, M2 * L2**2 / 12  # about the centres of mass, about z
GRAVITY = (0.0, -G, 0.0)
RTOL = 1e-12
ATOL = 1e-12  # N, N·m; reactions here are O(10–100)
ATOL_NEWTON = 1e-6  # N, N·m; finite differences of momentum (5-point stencil, h = 1e-4 s)
RTOL_NEWTON = 1e-7


def e(a):
    return np.array([np.cos(a), np.sin(a)])


def eperp(a):
    return np.array([-np.sin(a), np.cos(a)])


def cross2(r, f):
    return r[0] * f[1] - r[1] * f[0]


def planar_by_hand(q, qd, qdd):
    """World-frame (F1, Mz1, F2, Mz2) of the planar 2R arm (joint 1 at the origin, axes along z)."""
    a1, a12 = q[0], q[0] + q[1]
    w1, w12 = qd[0], qd[0] + qd[1]
    al1, al12 = qdd[0], qdd[0] + qdd[1]
    g = np.array([0.0, -G])
    ac1 = L1 / 2 * (al1 * eperp(a1) - w1**2 * e(a1))
    ac2 = L1 * (al1 * eperp(a1) - w1**2 * e(a1)) + L2 / 2 * (al12 * eperp(a12) - w12**2 * e(a12))
    F2 = M2 * (ac2 - g)
    Mz2 = I2 * al12 + cross2(L2 / 2 * e(a12), F2)
    F1 = M1 * (ac1 - g) + F2
    Mz1 = I1 * al1 + cross2(L1 / 2 * e(a1), M1 * (ac1 - g)) + Mz2 + cross2(L1 * e(a1), F2)
    return F1, Mz1, F2, Mz2


def rot2(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s], [s, c]])


def test_static_stretched_arm_cantilever_values():
    r = joint_reactions(planar_2r(), None, [0.0, 0.0], [0.0, 0.0], [0.0, 0.0], gravity=GRAVITY)
    # joint 1 carries the weight of both links and their moment; joint 2 that of the forearm
    np.testing.assert_allclose(r.force_joint[0, 0], [0.0, (M1 + M2) * G, 0.0], rtol=RTOL, atol=ATOL)
    np.testing.assert_allclose(r.moment_joint[0, 0], [0.0, 0.0, G * (M1 * L1 / 2 + M2 * (L1 + L2 / 2))], rtol=RTOL, atol=ATOL)
    np.testing.assert_allclose(r.force_joint[0, 1], [0.0, M2 * G, 0.0], rtol=RTOL, atol=ATOL)
    np.testing.assert_allclose(r.moment_joint[0, 1], [0.0, 0.0, M2 * G * L2 / 2], rtol=RTOL, atol=ATOL)
    np.testing.assert_allclose(r.force_world, r.force_joint, rtol=RTOL, atol=ATOL)  # q = 0: frames = world


@pytest.mark.parametrize("case", ["static", "moving"])
def test_planar_arm_against_hand_derivation(case):
    rng = np.random.default_rng(11 if case == "static" else 12)
    for _ in range(10):
        q = rng.uniform(-np.pi, np.pi, 2)
        qd = np.zeros(2) if case == "static" else rng.normal(scale=2.0, size=2)
        qdd = np.zeros(2) if case == "static" else rng.normal(scale=3.0, size=2)
        r = joint_reactions(planar_2r(), None, q, qd, qdd, gravity=GRAVITY)
        F1, Mz1, F2, Mz2 = planar_by_hand(q, qd, qdd)
        for j, (F, Mz, angle) in enumerate(((F1, Mz1, q[0]), (F2, Mz2, q[0] + q[1]))):
            np.testing.assert_allclose(r.force_world[0, j, :2], F, rtol=RTOL, atol=ATOL)
            np.testing.assert_allclose(r.moment_world[0, j], [0, 0, Mz], rtol=RTOL, atol=ATOL)
            # joint frame j: x along link j (angle q1 [+ q2]), z the joint axis
            np.testing.assert_allclose(r.force_joint[0, j, :2], rot2(angle).T @ F, rtol=RTOL, atol=ATOL)
            np.testing.assert_allclose(r.force_joint[0, j, 2], 0.0, atol=ATOL)
            np.testing.assert_allclose(r.moment_joint[0, j], [0, 0, Mz], rtol=RTOL, atol=ATOL)


# --------------------------------------------------------------------------- Newton's laws, random arms


def _trajectory(rng, n):
    q0 = rng.uniform(-1, 1, n)
    A = rng.uniform(0.2, 0.8, n)
    w = rng.uniform(0.5, 2.0, n)
    ph = rng.uniform(0, 2 * np.pi, n)

    def at(t):
        s, c = np.sin(w * t + ph), np.cos(w * t + ph)
        return q0 + A * s, A * w * c, -A * w**2 * s

    return at


def _momenta(model, q, qd):
    """Linear momentum P and angular momentum L about the world origin (world axes), from the
    kinematics' Jacobians (independent of the Newton–Euler recursion)."""
    T = body_transforms(model, q)
    P = np.zeros(3)
    L = np.zeros(3)
    for i in range(model.n):
        J = point_jacobian(model, q, i, model.com[i])
        v, w = J[:3] @ qd, J[3:] @ qd
        R = T[i, :3, :3]
        c = R @ model.com[i] + T[i, :3, 3]
        P += model.mass[i] * v
        L += R @ model.inertia[i] @ R.T @ w + np.cross(c, model.mass[i] * v)
    return P, L


def _derivative(f, t, h=1e-4):
    return (-f(t + 2 * h) + 8 * f(t + h) - 8 * f(t - h) + f(t - 2 * h)) / (12 * h)


def _external(model, arm, loads, q):
    """Σ external forces and Σ moments about the world origin of the loads (world axes)."""
    T_link = link_transforms(model, q)
    F, M = np.zeros(3), np.zeros(3)
    for load in loads:
        b = arm.link_index(load.link)
        R = T_link[b][:3, :3]
        v = np.asarray(load.vector, float) if load.frame == "world" else R @ np.asarray(load.vector, float)
        if load.type == "force":
            p = R @ np.asarray(load.point, float) + T_link[b][:3, 3]
            F += v
            M += np.cross(p, v)
        else:
            M += v
    return F, M


@pytest.mark.parametrize("seed,style", [(21, "standard"), (22, "modified"), (23, "urdf"), (24, "mixed"), (25, "mixed")])
def test_base_reaction_is_the_rate_of_change_of_momentum(seed, style):
    rng = np.random.default_rng(seed)
    n = 5
    arm = random_arm(rng, n, style)
    model = compile_manipulator(arm)
    g = np.array([0.3, -1.2, -9.81])
    loads = [Load(name="f", type="force", link=arm.links[3].name, vector=tuple(rng.normal(size=3) * 5),
                  point=tuple(rng.normal(scale=0.2, size=3)), frame="world"),
             Load(name="fl", type="force", link=arm.links[4].name, vector=tuple(rng.normal(size=3) * 5),
                  point=tuple(rng.normal(scale=0.2, size=3)), frame="link"),
             Load(name="m", type="moment", link=arm.links[2].name, vector=tuple(rng.normal(size=3)), frame="link")]
    traj = _trajectory(rng, n)
    for t in (0.1, 0.77, 1.9):
        q, qd, qdd = traj(t)
        r = joint_reactions(arm, t, q, qd, qdd, gravity=g, loads=loads)
        f1, n1 = r.force_world[0, 0], r.moment_world[0, 0]
        o1 = body_transforms(model, q)[0, :3, 3]
        dP = _derivative(lambda s: _momenta(model, traj(s)[0], traj(s)[1])[0], t)
        dL = _derivative(lambda s: _momenta(model, traj(s)[0], traj(s)[1])[1], t)
        Fext, Mext = _external(model, arm, loads, q)
        T = body_transforms(model, q)
        coms = [T[i, :3, :3] @ model.com[i] + T[i, :3, 3] for i in range(n)]
        weight = sum(model.mass[i] * g for i in range(n))
        weight_moment = sum(np.cross(coms[i], model.mass[i] * g) for i in range(n))
        # Newton: f1 + Σ m g + F_ext = dP/dt ; Euler (about the fixed world origin):
        # n1 + o1 × f1 + Σ c × m g + M_ext = dL/dt
        np.testing.assert_allclose(f1, dP - weight - Fext, rtol=RTOL_NEWTON, atol=ATOL_NEWTON)
        np.testing.assert_allclose(n1 + np.cross(o1, f1), dL - weight_moment - Mext, rtol=RTOL_NEWTON, atol=ATOL_NEWTON)
        # linear part also from the analytic centre-of-mass accelerations: Σ m a_c = dP/dt
        acc = sum(model.mass[i] * _derivative(lambda s, i=i: point_jacobian(model, traj(s)[0], i, model.com[i])[:3] @ traj(s)[1], t)
                  for i in range(n))
        np.testing.assert_allclose(acc, dP, rtol=RTOL_NEWTON, atol=ATOL_NEWTON)


def test_every_joint_reaction_balances_the_outboard_links():
    """Cut the chain after joint k: the reaction of joint k equals the outboard links' momentum
    rate minus their weight (no loads), for every k."""
    rng = np.random.default_rng(31)
    n = 4
    arm = random_arm(rng, n, "mixed")
    model = compile_manipulator(arm)
    g = np.array([0.0, 0.0, -9.81])
    traj = _trajectory(rng, n)
    t = 0.4
    q, qd, qdd = traj(t)
    r = joint_reactions(arm, t, q, qd, qdd, gravity=g)

    def outboard_P(s, k):
        qq, qqd, _ = traj(s)
        return sum(model.mass[i] * point_jacobian(model, qq, i, model.com[i])[:3] @ qqd for i in range(k, n))

    for k in range(n):
        dP = _derivative(lambda s: outboard_P(s, k), t)
        weight = sum(model.mass[i] for i in range(k, n)) * g
        np.testing.assert_allclose(r.force_world[0, k], dP - weight, rtol=RTOL_NEWTON, atol=ATOL_NEWTON)


@pytest.mark.parametrize("method", ["lagrange-euler", "newton-euler"])
def test_drive_component_is_tau_without_drive_terms_and_frames_agree(method):
    rng = np.random.default_rng(41)
    arm = random_arm(rng, 6, "mixed")
    for link in arm.links:
        link.drive = Drive(gear_ratio=50.0, rotor_inertia=1e-4, viscous_friction=0.7, coulomb_friction=1.5)
    loads = [Load(name="f", type="force", link=arm.links[5].name, vector=(0, 0, -20.0), point=(0.05, 0, 0.1), frame="world")]
    scene = scene_of(arm, motion=Motion(type="quintic", duration=1.0, dt=0.02, start=list(rng.uniform(-1, 1, 6)),
                                        goal=list(rng.uniform(-1, 1, 6))), gravity=(0, 0, -9.81), loads=loads)
    table = solve(scene, "inverse-dynamics", method=method)
    r = add_reaction_columns(table, scene)
    n = 6
    terms = torque_terms(scene, table.column("t"), table.block("q", n), table.block("qd", n), table.block("qdd", n))
    np.testing.assert_allclose(r.drive_component(), table.block("tau", n) - terms["friction"] - terms["rotor"],
                               rtol=1e-11, atol=1e-11)
    T = body_transforms(compile_manipulator(arm), table.block("q", n))
    np.testing.assert_allclose(r.force_world, np.einsum("sjab,sjb->sja", T[:, :, :3, :3], r.force_joint), rtol=RTOL, atol=1e-11)
    np.testing.assert_allclose(r.moment_world, np.einsum("sjab,sjb->sja", T[:, :, :3, :3], r.moment_joint), rtol=RTOL, atol=1e-11)
    for j in (1, 6):
        for c in ("Fx", "Fy", "Fz", "Mx", "My", "Mz"):
            assert f"{c}{j}" in table.column_names and f"{c}{j}_world" in table.column_names
    np.testing.assert_array_equal(table.column("My3"), r.moment_joint[:, 2, 1])
    np.testing.assert_array_equal(table.column("Fz2_world"), r.force_world[:, 1, 2])
    peaks = r.peaks()
    assert len(peaks) == n and peaks[0]["force_magnitude"] > 0
