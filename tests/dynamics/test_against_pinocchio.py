"""Random arms against Pinocchio's rnea, crba and aba (skipped where Pinocchio is absent)."""
import numpy as np
import pytest

from arms import random_arm, random_state
from raums_gui.dynamics import forward_dynamics, inverse_dynamics, mass_matrix
from raums_gui.io.pinocchio_bridge import to_pinocchio

pin = pytest.importorskip("pinocchio", reason="Pinocchio (pip install pin) is the external reference")


@pytest.mark.parametrize("style", ["standard", "modified", "urdf", "mixed"])
@pytest.mark.parametrize("method", ["lagrange-euler", "newton-euler"])
def test_random_arms_match_pinocchio(style, method):
    rng = np.random.default_rng(["standard", "modified", "urdf", "mixed"].index(style) + 100)
    for n in (2, 4, 7):
        arm = random_arm(rng, n, style)
        pm = to_pinocchio(arm)
        data = pm.createData()
        g = np.array([0.2, -0.4, -9.81])
        pm.gravity.linear[:] = g
        q, qd, qdd = random_state(rng, n, samples=10)
        tau = inverse_dynamics(arm, q, qd, qdd, gravity=g, method=method)
        M = mass_matrix(arm, q, method=method)
        qdd_ours = forward_dynamics(arm, q, qd, tau, gravity=g, method=method)
        for k in range(10):
            ref = pin.rnea(pm, data, q[k], qd[k], qdd[k])
            np.testing.assert_allclose(tau[k], ref, rtol=1e-10, atol=1e-10 * np.abs(ref).max())
            Mp = pin.crba(pm, data, q[k])
            Mp = np.triu(Mp) + np.triu(Mp, 1).T
            np.testing.assert_allclose(M[k], Mp, rtol=1e-10, atol=1e-10 * np.abs(Mp).max())
            a = pin.aba(pm, data, q[k], qd[k], tau[k])
            np.testing.assert_allclose(qdd_ours[k], a, rtol=1e-8, atol=1e-8 * np.abs(a).max())
