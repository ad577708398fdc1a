"""Run comparison: same grid, different grids (interpolation), label columns, errors."""
import numpy as np
import pytest

from arms import planar_2r, scene_of
from raums_gui.analysis import compare_runs
from raums_gui.model.components import Motion
from raums_gui.problems import solve
from raums_gui.problems.results import Column, ResultTable

RTOL = 1e-12
ATOL = 1e-12


def table(t, **cols):
    tab = ResultTable(columns=[Column("t", "s")] + [Column(k, "u") for k in cols], capacity=len(t))
    tab.append({"t": np.asarray(t, float), **{k: np.asarray(v, float) for k, v in cols.items()}})
    return tab


def test_same_grid_max_and_rms():
    t = np.linspace(0, 1, 5)
    a = table(t, x=[0, 1, 2, 3, 4], y=[1, 1, 1, 1, 1])
    b = table(t, x=[0, 1, 2, 3, 4], y=[1, 2, 1, 1, -1])
    d = compare_runs(a, b)
    assert not d.interpolated and d.names == ["x", "y"]
    assert d.column("x").max_abs == 0 and d.column("x").rms == 0
    y = d.column("y")
    assert y.max_abs == 2.0 and y.t_max == 1.0 and y.unit == "u"
    np.testing.assert_allclose(y.rms, np.sqrt((1 + 4) / 5), rtol=RTOL)
    np.testing.assert_array_equal(d.delta_of("y"), [0, 1, 0, 0, -2])
    assert d.largest(1)[0].name == "y"
    assert d.summary_csv().splitlines()[0].startswith("column,unit,max_abs")


def test_different_grids_are_interpolated_onto_the_overlap():
    ta = np.linspace(0, 2, 21)
    tb = np.linspace(0.5, 3, 11)
    a = table(ta, lin=3 * ta + 1, off=np.sin(ta))
    b = table(tb, lin=3 * tb + 1, off=np.sin(tb) + 0.25)
    d = compare_runs(a, b)
    assert d.interpolated and d.t[0] == pytest.approx(0.5) and d.t[-1] == pytest.approx(2.0)
    np.testing.assert_allclose(d.delta_of("lin"), 0.0, atol=ATOL)  # linear data: interpolation is exact
    # the offset, up to b's linear-interpolation error of sin on a 0.25 s grid (h²/8 max|f''| < 0.008)
    np.testing.assert_allclose(d.delta_of("off"), 0.25, atol=0.008)
    assert d.notes and "interpolation" in d.notes[0]
    g = compare_runs(a, b, grid=[1.0, 1.5])
    np.testing.assert_array_equal(g.t, [1.0, 1.5])
    with pytest.raises(ValueError, match="overlap"):
        compare_runs(a, table(np.array([5.0, 6.0]), lin=[0, 0], off=[0, 0]))
    with pytest.raises(ValueError, match="columns not in both"):
        compare_runs(a, b, columns=["nope"])


def test_two_methods_on_a_scene_and_label_columns():
    scene = scene_of(planar_2r(), motion=Motion(type="quintic", duration=1.0, dt=0.01, start=[0, 0], goal=[1, -1]))
    le = solve(scene, "inverse-dynamics", method="lagrange-euler")
    ne = solve(scene, "inverse-dynamics", method="newton-euler")
    d = compare_runs(le, ne)
    assert d.column("tau1").max_abs < 1e-12 and d.column("q1").max_abs == 0
    assert d.column("motion1").mismatch == 0.0 and np.isnan(d.column("motion1").max_abs)
    assert "motion1" not in d.names
    coarse = solve(scene_of(planar_2r(), motion=Motion(type="quintic", duration=1.0, dt=0.05, start=[0, 0], goal=[1, -1])),
                   "inverse-dynamics")
    d2 = compare_runs(le, coarse)
    assert d2.interpolated and len(d2.t) == 101
    assert 0 < d2.column("tau1").max_abs < 0.05 * d2.column("tau1").max_abs_a  # interpolation of a smooth run
