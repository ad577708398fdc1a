"""The one formatting of displayed numbers: digits, typographic minus, rounding noise as 0."""
from __future__ import annotations

import math

from raums_gui.analysis.numbers import NOISE, column_scale, format_number, is_noise


def test_digits_and_exponents():
    assert format_number(27.1149) == "27.11"
    assert format_number(-0.5) == "−0.5"
    assert format_number(7.2183e-4) == "7.218e−4"
    assert format_number(1.5e-5, 3) == "1.50e−5"
    assert format_number(123456.0) == "1.235e5"
    assert format_number(0.00163941, 6) == "0.00163941"
    assert format_number(0.000163941, 6) == "1.63941e−4"


def test_noise_beside_its_scale_is_zero():
    assert format_number(2.776e-17, scale=156.8) == "0"
    assert format_number(-2.776e-17, scale=1.0) == "0"
    assert format_number(2.776e-17) == "2.776e−17"  # alone, it is a number like any other
    assert format_number(1e-9, scale=1.0) == "1.000e−9"  # small, but not noise
    assert is_noise(0.0, 0.0) and is_noise(NOISE, 1.0) and not is_noise(2 * NOISE, 1.0)


def test_missing_and_infinite():
    assert format_number(None) == "—" and format_number(math.nan) == "—"
    assert format_number(math.inf) == "∞" and format_number(-math.inf) == "−∞"
    assert format_number("n/a") == "n/a"


def test_column_scale():
    assert column_scale([1.0, -3.0, math.nan, None, math.inf]) == 3.0
    assert column_scale([]) == 0.0
