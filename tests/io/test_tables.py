"""Result-table text: each number's shortest round-trip text (Python's repr), labels, chunks."""
import math

import numpy as np

from raums_gui.io.tables import table_text, write_table
from raums_gui.problems.results import Column, ResultTable


def _awkward_doubles(rng, n):
    """Doubles of every kind: random bit patterns (subnormals, huge and tiny exponents), the
    neighbours of each power of ten, signed zeros, NaN, infinities, integers, rounded decimals."""
    bits = rng.integers(0, 2**64, n, dtype=np.uint64).view(np.float64)
    tens = np.array([10.0**e for e in range(-325, 309)])
    edges = np.concatenate([tens, np.nextafter(tens, 0), np.nextafter(tens, np.inf), 1.5 * tens])
    special = np.array([0.0, -0.0, np.nan, np.inf, -np.inf, 5e-324, -5e-324, 2.2250738585072014e-308,
                        1.7976931348623157e308, 1e16, 1e-4, 1e-5, 9999999999999998.0])
    decimals = np.round(rng.standard_normal(n) * 1000, 3)
    integers = rng.integers(-10**12, 10**12, n).astype(float)
    return np.concatenate([bits, edges, -edges, special, decimals, integers])


def _rows(text_blocks, sep=","):
    return [line.split(sep) for line in "".join(text_blocks).splitlines()]


def test_numbers_are_reprs_and_read_back_as_the_same_doubles():
    rng = np.random.default_rng(7)
    values = _awkward_doubles(rng, 60_000)
    values = values[: len(values) // 7 * 7].reshape(-1, 7)
    rows = _rows(table_text(values, {}))
    assert len(rows) == len(values)
    for line, row in zip(rows, values.tolist()):
        assert line == [repr(v) for v in row]
        back = [float(t) for t in line]
        assert all((math.isnan(a) and math.isnan(b)) or math.copysign(1, a) == math.copysign(1, b) and a == b
                   for a, b in zip(back, row))


def test_label_columns_and_blocks_longer_than_one_chunk():
    rng = np.random.default_rng(11)
    n_rows = 40_000  # x 30 columns: more cells than one formatted chunk
    data = rng.standard_normal((n_rows, 30)) * 10.0 ** rng.integers(-12, 12, (n_rows, 30))
    codes = rng.integers(0, 3, n_rows).astype(float)
    codes[::5] = np.nan
    data[:, 4] = codes
    texts = ("rest", "uniform", "at-limit")
    rows = _rows(table_text(data, {4: texts}, sep="\t"), sep="\t")
    assert len(rows) == n_rows
    for line, row in zip(rows, data.tolist()):
        assert line[4] == ("" if row[4] != row[4] else texts[int(row[4])])
        assert line[:4] + line[5:] == [repr(v) for v in row[:4] + row[5:]]


def test_empty_table_has_a_header_only(tmp_path):
    table = ResultTable(columns=[Column("t", "s"), Column("q1", "rad")], capacity=4)
    assert list(table_text(table.data[:0], {})) == []
    write_table(table, tmp_path / "r.tsv")
    assert (tmp_path / "r.tsv").read_text() == "t\tq1\n"
