"""Lagrange–Euler (fast kernels and the paper's term-by-term sums) and Newton–Euler agree."""
import numpy as np
import pytest

from arms import random_arm, random_state
from raums_gui.dynamics import forward_dynamics, inverse_dynamics, mass_matrix
from raums_gui.dynamics.lagrange_euler import terms

STYLES = ["standard", "modified", "urdf", "mixed"]
RTOL = 1e-10


def _rel(a, b):
    return np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1.0)


@pytest.mark.parametrize("style", STYLES)
@pytest.mark.parametrize("n", range(2, 8))
def test_tau_mass_qdd_agree(style, n):
    rng = np.random.default_rng(1000 * n + STYLES.index(style))
    arm = random_arm(rng, n, style)
    q, qd, qdd = random_state(rng, n, samples=20)
    g = rng.normal(scale=9.81, size=3)
    tau_le = inverse_dynamics(arm, q, qd, qdd, gravity=g, method="lagrange-euler")
    tau_ne = inverse_dynamics(arm, q, qd, qdd, gravity=g, method="newton-euler")
    assert _rel(tau_le, tau_ne) < RTOL
    D_le = mass_matrix(arm, q, method="lagrange-euler")
    D_ne = mass_matrix(arm, q, method="newton-euler")
    assert _rel(D_le, D_ne) < RTOL
    np.testing.assert_allclose(D_le, np.swapaxes(D_le, 1, 2), rtol=0, atol=1e-12 * np.abs(D_le).max())
    assert np.all(np.linalg.eigvalsh(D_le) > 0)
    qdd_le = forward_dynamics(arm, q, qd, tau_le, gravity=g, method="lagrange-euler")
    qdd_ne = forward_dynamics(arm, q, qd, tau_le, gravity=g, method="newton-euler")
    assert _rel(qdd_le, qdd) < 1e-8  # conditioning of D enters here
    assert _rel(qdd_ne, qdd_le) < 1e-8


@pytest.mark.parametrize("method", ["lagrange-euler", "newton-euler"])
@pytest.mark.parametrize("style", STYLES)
def test_identity_M_qdd_plus_h_plus_c_equals_tau(method, style):
    rng = np.random.default_rng(7 + STYLES.index(style))
    n = 6
    arm = random_arm(rng, n, style)
    q, qd, qdd = random_state(rng, n, samples=30)
    g = (0.0, 0.0, -9.81)
    tau = inverse_dynamics(arm, q, qd, qdd, gravity=g, method=method)
    bias = inverse_dynamics(arm, q, qd, np.zeros_like(qdd), gravity=g, method=method)  # h + c
    M = mass_matrix(arm, q, method=method)
    np.testing.assert_allclose(np.einsum("sij,sj->si", M, qdd) + bias, tau, rtol=1e-11, atol=1e-11 * np.abs(tau).max())


@pytest.mark.parametrize("style", STYLES)
def test_paper_sums_equal_kernels(style):
    """D, h = Σ h_ikm q̇_k q̇_m and c from the literal eqs. (3), (4), (6) equal the kernels'."""
    rng = np.random.default_rng(42 + STYLES.index(style))
    n = 4
    arm = random_arm(rng, n, style)
    g = (0.3, -1.0, -9.81)
    for _ in range(3):
        q, qd, qdd = random_state(rng, n)
        L = terms(arm, q, qd, gravity=g)
        np.testing.assert_allclose(L.D, mass_matrix(arm, q), rtol=1e-12, atol=1e-12)
        c = inverse_dynamics(arm, q, 0 * qd, 0 * qdd, gravity=g)
        np.testing.assert_allclose(L.c, c, rtol=1e-12, atol=1e-12)
        h = inverse_dynamics(arm, q, qd, 0 * qdd, gravity=(0, 0, 0))
        np.testing.assert_allclose(L.h, h, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(L.tau(qdd), inverse_dynamics(arm, q, qd, qdd, gravity=g), rtol=1e-12, atol=1e-11)
        # h_ikm is symmetric in k, m and h_iii-type terms vanish for revolute joints (∂D_ii/∂q_i = 0 ... )
        np.testing.assert_allclose(L.h_ikm, np.swapaxes(L.h_ikm, 1, 2), rtol=0, atol=1e-12)


def test_batch_and_single_shapes():
    rng = np.random.default_rng(3)
    arm = random_arm(rng, 5)
    q, qd, qdd = random_state(rng, 5, samples=7)
    for method in ("lagrange-euler", "newton-euler"):
        assert inverse_dynamics(arm, q, qd, qdd, method=method).shape == (7, 5)
        assert inverse_dynamics(arm, q[0], qd[0], qdd[0], method=method).shape == (5,)
        assert mass_matrix(arm, q, method=method).shape == (7, 5, 5)
        assert mass_matrix(arm, q[0], method=method).shape == (5, 5)
        tau = inverse_dynamics(arm, q, qd, qdd, method=method)
        assert forward_dynamics(arm, q, qd, tau, method=method).shape == (7, 5)
        # one row against the batch
        np.testing.assert_allclose(inverse_dynamics(arm, q[3], qd[3], qdd[3], method=method), tau[3], rtol=1e-14, atol=0)


def test_bad_arguments_are_clear():
    from raums_gui.dynamics import DynamicsError

    rng = np.random.default_rng(5)
    arm = random_arm(rng, 3)
    with pytest.raises(ValueError, match="shape"):
        inverse_dynamics(arm, np.zeros(4), np.zeros(4), np.zeros(4))
    with pytest.raises(DynamicsError, match="not finite"):
        inverse_dynamics(arm, [0, np.nan, 0], np.zeros(3), np.zeros(3))
    with pytest.raises(ValueError, match="unknown method"):
        mass_matrix(arm, np.zeros(3), method="euler-lagrange")


def test_massless_tip_gives_clear_singular_error():
    from raums_gui.dynamics import DynamicsError
    from raums_gui.model.components import Inertia

    rng = np.random.default_rng(9)
    arm = random_arm(rng, 3, prismatic_share=0.0)
    arm.links[-1].mass = 0.0
    arm.links[-1].inertia = Inertia()
    for method in ("lagrange-euler", "newton-euler"):
        with pytest.raises(DynamicsError, match="singular.*link3"):
            forward_dynamics(arm, np.zeros(3), np.zeros(3), np.zeros(3), method=method)
