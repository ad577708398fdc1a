"""The Coulomb friction of a drive in the components and in the compiled model."""
import numpy as np

from arms import planar_2r
from raums_gui.model.components import Drive, coulomb_pair
from raums_gui.model.robot import compile_manipulator


def test_number_and_pair_forms():
    assert Drive().coulomb_pair == (0.0, 0.0) and not Drive().coulomb_asymmetric
    assert Drive(coulomb_friction=1.5).coulomb_pair == (1.5, 1.5)
    d = Drive(coulomb_friction=(0.2, 0.9))
    assert d.coulomb_asymmetric and d.coulomb_pair == (0.2, 0.9)
    assert coulomb_pair([1, 3]) == (1.0, 3.0) and all(type(x) is float for x in coulomb_pair([1, 3]))


def test_compiled_model_carries_both_magnitudes():
    arm = planar_2r()
    arm.links[0].drive = Drive(viscous_friction=0.5, coulomb_friction=(0.2, 0.9))
    arm.links[1].drive = Drive(coulomb_friction=0.3)
    model = compile_manipulator(arm)
    np.testing.assert_array_equal(model.coulomb_pos, [0.2, 0.3])
    np.testing.assert_array_equal(model.coulomb_neg, [0.9, 0.3])
    np.testing.assert_array_equal(model.coulomb_friction, [0.55, 0.3])  # the mean; exactly c when symmetric
    assert model.coulomb_asymmetric and model.has_drive_terms
    qd = np.array([[1.0, -2.0], [-1.0, 0.0], [0.0, 4.0]])
    np.testing.assert_array_equal(model.coulomb_torque(qd), [[0.2, -0.3], [-0.9, 0.0], [0.0, 0.3]])
    np.testing.assert_allclose(model.friction_torque(qd), [[0.7, -0.3], [-1.4, 0.0], [0.0, 0.3]], rtol=1e-15, atol=0)
    np.testing.assert_array_equal(model.coulomb_torque(qd[0]), [0.2, -0.3])


def test_one_sided_friction_counts_as_drive_terms():
    arm = planar_2r()
    arm.links[1].drive = Drive(coulomb_friction=(0.0, 0.4))
    model = compile_manipulator(arm)
    assert model.has_drive_terms
    assert not compile_manipulator(planar_2r()).has_drive_terms
