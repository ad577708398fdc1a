"""ResultTable's storage: a table sized for a long run allocates its rows but initialises only
those written, and reads the same as a table filled with NaN from the start."""
from __future__ import annotations

import numpy as np

from raums_gui.problems.results import Column, ResultTable


def _table(capacity):
    return ResultTable(columns=[Column("t", "s"), Column("q1", "rad"), Column("x", "")], capacity=capacity)


def test_rows_read_as_written_and_unwritten_columns_are_nan():
    rng = np.random.default_rng(7)
    table = _table(1_000_000)
    assert table._filled == 0  # nothing touched yet
    t = np.arange(5.0)
    q = rng.normal(size=5)
    table.append({"t": t, "q": q[:, None]})  # "x" is not written
    assert table._filled == 5
    np.testing.assert_array_equal(table.column("t"), t)
    np.testing.assert_array_equal(table.column("q1"), q)
    assert np.isnan(table.column("x")).all()


def test_added_columns_copy_only_the_initialised_rows_and_start_as_nan():
    table = _table(1_000_000)
    table.append({"t": np.arange(3.0)})
    table.set_columns([Column("c", ""), Column("x", "")], np.array([[1.0, 2.0], [3.0, 4.0]]))
    assert table.column_names == ["t", "q1", "x", "c"]
    assert table.data.shape == (1_000_000, 4)
    np.testing.assert_array_equal(table.column("c"), [1.0, 3.0, np.nan])
    np.testing.assert_array_equal(table.column("x"), [2.0, 4.0, np.nan])
    table.append({"t": np.array([3.0, 4.0])})
    np.testing.assert_array_equal(table.column("t"), np.arange(5.0))
    assert np.isnan(table.column("c")[3:]).all() and np.isnan(table.column("q1")).all()


def test_growing_past_the_capacity_keeps_the_rows():
    table = _table(2)
    for k in range(5):
        table.append({"t": np.array([float(k)]), "x": np.array([10.0 * k])})
    assert table.data.shape[0] >= 5
    np.testing.assert_array_equal(table.column("t"), np.arange(5.0))
    np.testing.assert_array_equal(table.column("x"), 10.0 * np.arange(5.0))
    assert np.isnan(table.column("q1")).all()


def test_a_table_given_its_data_reads_all_of_it():
    data = np.arange(6.0).reshape(2, 3)
    table = ResultTable(columns=[Column("t", "s"), Column("q1", "rad"), Column("x", "")], capacity=2, data=data,
                        n_rows=2)
    table.set_columns([Column("y", "")])
    np.testing.assert_array_equal(table.data[:, :3], data)
    assert np.isnan(table.column("y")).all()
