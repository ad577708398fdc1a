"""The single-sample path of the rigid-body API equals the batch path bit for bit, and checks
its inputs as the batch path does."""
import threading

import numpy as np
import pytest

from arms import random_arm, random_state
from raums_gui.dynamics import DynamicsError, forward_dynamics, inverse_dynamics, mass_matrix
from raums_gui.model.components import Inertia, Link
from raums_gui.model.robot import compile_manipulator

METHODS = ["lagrange-euler", "newton-euler"]


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("n, style", [(1, "standard"), (3, "modified"), (6, "mixed"), (9, "urdf")])
def test_one_sample_equals_the_batch_bit_for_bit(method, n, style):
    rng = np.random.default_rng(100 + n)
    model = compile_manipulator(random_arm(rng, n, style))
    q, qd, qdd = random_state(rng, n, samples=8)
    g = rng.normal(scale=9.81, size=3)
    tau = inverse_dynamics(model, q, qd, qdd, g, method)
    M = mass_matrix(model, q, method)
    acc = forward_dynamics(model, q, qd, tau, g, method)
    for k in range(8):
        assert np.array_equal(inverse_dynamics(model, q[k], qd[k], qdd[k], g, method), tau[k])
        assert np.array_equal(mass_matrix(model, q[k], method), M[k])
        assert np.array_equal(forward_dynamics(model, q[k], qd[k], tau[k], g, method), acc[k])
    # lists, a column (not contiguous), read-only arrays: the same numbers
    ro = q[0].copy()
    ro.setflags(write=False)
    assert np.array_equal(inverse_dynamics(model, list(ro), qd[:, :].T.copy().T[0], qdd[0], tuple(g), method), tau[0])
    assert np.array_equal(mass_matrix(model, ro, method), M[0])
    # one sample mixed with a batch broadcasts as before
    np.testing.assert_array_equal(inverse_dynamics(model, q[0], qd, qdd, g, method)[3],
                                  inverse_dynamics(model, q[0], qd[3], qdd[3], g, method))


def test_default_gravity_and_shapes():
    rng = np.random.default_rng(5)
    model = compile_manipulator(random_arm(rng, 4))
    q, qd, qdd = random_state(rng, 4)
    tau = inverse_dynamics(model, q, qd, qdd)
    assert tau.shape == (4,)
    assert np.array_equal(tau, inverse_dynamics(model, q, qd, qdd, gravity=[0.0, 0.0, -9.81]))
    assert mass_matrix(model, q).shape == (4, 4)
    with pytest.raises(ValueError, match="expected shape"):
        inverse_dynamics(model, q[:3], qd, qdd)


@pytest.mark.parametrize("method", METHODS)
def test_non_finite_inputs_are_named(method):
    rng = np.random.default_rng(6)
    model = compile_manipulator(random_arm(rng, 3))
    q, qd, qdd = random_state(rng, 3)
    qd[1] = np.nan
    with pytest.raises(DynamicsError, match="qd: sample 0, joint 2 is not finite"):
        inverse_dynamics(model, q, qd, qdd, method=method)
    with pytest.raises(DynamicsError, match="gravity must be finite"):
        forward_dynamics(model, q, np.zeros(3), qdd, gravity=(0.0, np.inf, 0.0), method=method)


@pytest.mark.parametrize("method", METHODS)
def test_a_singular_mass_matrix_is_reported(method):
    rng = np.random.default_rng(7)
    arm = random_arm(rng, 3)
    arm.links.append(Link(name="ghost", inertia=Inertia()))
    model = compile_manipulator(arm)
    with pytest.raises(DynamicsError, match="singular.*ghost"):
        forward_dynamics(model, np.zeros(4), np.zeros(4), np.ones(4), method=method)


def test_threads_each_use_their_own_workspace():
    rng = np.random.default_rng(8)
    model = compile_manipulator(random_arm(rng, 6))
    q, qd, qdd = random_state(rng, 6, samples=200)
    expected = inverse_dynamics(model, q, qd, qdd, method="newton-euler")
    results = {}

    def run(name):
        results[name] = np.array([inverse_dynamics(model, q[k], qd[k], qdd[k], method="newton-euler")
                                  for k in range(200)])

    threads = [threading.Thread(target=run, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for i in range(4):
        assert np.array_equal(results[i], expected)


def test_other_argument_types_are_converted_not_compiled():
    """After its first call each single-sample kernel has one compiled type: integers, lists,
    read-only, strided or big-endian arrays are converted to it (the same numbers), never
    compiled anew (a compile takes minutes on a loaded machine)."""
    from raums_gui.dynamics.kernels.single import one_forward, one_mass, one_tau

    rng = np.random.default_rng(9)
    model = compile_manipulator(random_arm(rng, 3))
    q, qd, qdd = random_state(rng, 3)
    tau = inverse_dynamics(model, q, qd, qdd, method="newton-euler")
    mass_matrix(model, q)
    forward_dynamics(model, q, qd, tau)
    q_int = np.array([1, 0, -1])
    strided = np.repeat(q_int.astype(float), 2)[::2]
    for x in (q_int, [1, 0, -1], strided, q_int.astype(">f8"), q_int.astype(np.float32)):
        assert np.array_equal(inverse_dynamics(model, x, qd, qdd, method="newton-euler"),
                              inverse_dynamics(model, q_int.astype(float), qd, qdd, method="newton-euler"))
        assert np.array_equal(mass_matrix(model, x), mass_matrix(model, q_int.astype(float)))
    for kernel in (one_tau, one_mass, one_forward):
        assert len(kernel.signatures) == 1
    with pytest.raises(ValueError, match="unknown method"):
        inverse_dynamics(model, q, qd, qdd, method="euler-lagrange")
    with pytest.raises(ValueError, match="expected shape"):
        mass_matrix(model, np.zeros(4))
