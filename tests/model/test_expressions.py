"""The one reader of number and vector fields (Qt-free)."""
import math

import pytest

from raums_gui.model.expressions import format_number, format_vector, parse_number, parse_vector, split_vector


@pytest.mark.parametrize("text, value", [
    ("1.5", 1.5), ("-1.5e-3", -1.5e-3), ("pi/2", math.pi / 2), ("2*pi", 2 * math.pi), (" π ", math.pi),
    ("0.3**2/12", 0.0075), ("sqrt(2)", math.sqrt(2)), ("-(1 + 2)", -3.0), ("30deg", math.radians(30)),
    ("45 °", math.radians(45)), ("inf", math.inf),
])
def test_parse_number(text, value):
    assert parse_number(text) == pytest.approx(value)


def test_a_field_in_degrees_scales_plain_numbers_but_not_marked_ones():
    deg = math.pi / 180
    assert parse_number("90", deg) == pytest.approx(math.pi / 2)
    assert parse_number("90deg", deg) == pytest.approx(math.pi / 2)
    assert parse_vector("90, 1.5deg", deg) == pytest.approx([math.pi / 2, math.radians(1.5)])


@pytest.mark.parametrize("text", ["", "a", "1,,5", "1/0", "nan", "inf-inf", "__import__('os')", "deg", "2**(1, 2)",
                                  "abs(-1)", "True"])
def test_parse_number_refuses(text):
    with pytest.raises(ValueError, match="expected a number"):
        parse_number(text)


def test_a_decimal_comma_is_a_decimal_point():
    assert parse_number("0,5") == 0.5
    assert parse_number("-1,25e-3") == -1.25e-3
    assert parse_vector("0,5; 1,5") == [0.5, 1.5]  # with ';' the comma between digits is decimal
    assert parse_vector("0,5; 1,5 2") == [0.5, 1.5, 2.0]
    assert parse_vector("0,5, 1,5") == [0.0, 5.0, 1.0, 5.0]  # without ';' every comma separates
    assert parse_vector("1, 2; 3") == [1.0, 2.0, 3.0]  # a comma before a space is no decimal comma


def test_parse_vector():
    assert parse_vector("") is None
    assert parse_vector("[1, 2; 3]") == [1.0, 2.0, 3.0]
    assert parse_vector("1 2 3") == [1.0, 2.0, 3.0]
    assert parse_vector("90deg")[0] == pytest.approx(math.pi / 2)
    assert parse_vector("pi/2, -1.5e-3 2*pi") == pytest.approx([math.pi / 2, -1.5e-3, 2 * math.pi])
    with pytest.raises(ValueError, match="entry 2"):
        parse_vector("1, a")
    with pytest.raises(ValueError, match="empty"):
        parse_vector("1,,2")


@pytest.mark.parametrize("text, items", [
    ("1 -2", ["1", "-2"]),  # a sign glued to a number starts one
    ("1 - 2", ["1 - 2"]),  # a binary minus does not
    ("pi / 2, 1", ["pi / 2", "1"]),
    ("30 deg 1", ["30 deg", "1"]),
    ("sqrt(2) (1+2)", ["sqrt(2)", "(1+2)"]),
    ("(1, 2)", ["1", "2"]),
    ("  ", []),
])
def test_split_vector(text, items):
    assert split_vector(text) == items


def test_format_round_trips():
    for v in (0.0, 1.5, -1.5e-3, math.pi / 2, 1e12):
        assert parse_number(format_number(v)) == pytest.approx(v, rel=1e-9)
    assert format_number(None) == "" and format_number(0.0) == "0"
    v = [0.0, math.pi, -2.5e-7]
    assert parse_vector(format_vector(v)) == pytest.approx(v, rel=1e-9)
    assert format_vector(None) == ""
