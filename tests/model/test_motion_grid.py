"""A via-point or table motion as a grid: conversion both ways, cells and spreadsheet text read
as the fields read them, and the validator's places located in the grid."""
from __future__ import annotations

import math

import pytest

from arms import planar_2r, scene_of
from raums_gui.model.components import Motion
from raums_gui.model.motion_grid import (
    GridError, cell_of_place, grid_changes, is_header, motion_grid, parse_grid, split_cells, table_from_text,
)
from raums_gui.model.validation import validate_scene


def test_a_motion_and_its_grid_both_ways():
    via = Motion(type="via-points", dt=0.01, points=[(0.0, [0.0, 0.0]), (1.0, [1.0, -1.0])])
    table = Motion(type="table", t=[0.0, 0.5, 1.0], q=[[0.0, 0.0], [0.5, 0.1], [1.0, 0.2]])
    assert motion_grid(via) == [[0.0, 0.0, 0.0], [1.0, 1.0, -1.0]]
    assert motion_grid(table) == [[0.0, 0.0, 0.0], [0.5, 0.5, 0.1], [1.0, 1.0, 0.2]]
    rows = [[0.0, 0.1, 0.2], [0.4, 0.3, 0.4], [2.0, 0.5, 0.6]]
    changes = grid_changes(via, rows)
    for c in changes:
        c.apply(True)
    assert via.points == [(0.0, [0.1, 0.2]), (0.4, [0.3, 0.4]), (2.0, [0.5, 0.6])]
    for c in changes:
        c.apply(False)
    assert via.points == [(0.0, [0.0, 0.0]), (1.0, [1.0, -1.0])]
    for c in grid_changes(table, rows):
        c.apply(True)
    assert table.t == [0.0, 0.4, 2.0] and table.q == [[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]]
    with pytest.raises(ValueError):
        motion_grid(Motion(type="quintic"))


def test_cells_read_as_number_fields_read_them():
    rows = parse_grid([["0", "pi/2", "30deg"], ["0,5", "-1.5e-3", "1"]], 2)
    assert rows[0] == pytest.approx([0.0, math.pi / 2, math.radians(30)])
    assert rows[1] == [0.5, -1.5e-3, 1.0]
    with pytest.raises(GridError) as bad:
        parse_grid([["0", "1", "2"], ["1", "nan", "2"]], 2)
    assert (bad.value.row, bad.value.column, bad.value.kind, bad.value.text) == (1, 1, "number", "nan")
    with pytest.raises(GridError) as short:
        parse_grid([["0", "1"]], 2)
    assert (short.value.row, short.value.column, short.value.kind) == (0, None, "columns")
    assert (short.value.expected, short.value.got) == (3, 2)


@pytest.mark.parametrize("text, cells", [
    ("0\t0,5\t1\n1\t1,5\t2\n", [["0", "0,5", "1"], ["1", "1,5", "2"]]),  # a spreadsheet with decimal commas
    ("0;0,5;1\r\n\r\n1;1,5;2", [["0", "0,5", "1"], ["1", "1,5", "2"]]),  # ; separated, a blank line
    ("0,0.5,1\n1,1.5,2", [["0", "0.5", "1"], ["1", "1.5", "2"]]),  # CSV
    ("0 0.5 1\n1  1.5 2", [["0", "0.5", "1"], ["1", "1.5", "2"]]),  # spaces
    ("", []),
])
def test_spreadsheet_text_split_into_cells(text, cells):
    assert split_cells(text) == cells


def test_a_csv_table_with_or_without_a_header():
    assert table_from_text("0;0,5;1\n1;1,5;2\n", 2) == [["0", "0,5", "1"], ["1", "1,5", "2"]]
    assert table_from_text("time,a,b\n0,1,2\n", 2) == [["0", "1", "2"]]
    assert is_header(["t", "q1"]) and not is_header(["t", "0"])
    # a results export: its t and q columns, in order, the rest left out
    export = "t,q2,q1,qd1,qd2,tau1\n0,0.2,0.1,0,0,5\n0.5,0.4,0.3,1,1,6\n"
    assert table_from_text(export, 2) == [["0", "0.1", "0.2"], ["0.5", "0.3", "0.4"]]
    with pytest.raises(GridError) as bad:
        table_from_text("0,1,2\n1,2\n", 2)
    assert (bad.value.row, bad.value.kind, bad.value.expected, bad.value.got) == (1, "columns", 3, 2)
    with pytest.raises(GridError) as cut:
        table_from_text(export + "1,0.5\n", 2)
    assert (cut.value.row, cut.value.expected, cut.value.got) == (3, 6, 2)


@pytest.mark.parametrize("place, cell", [
    ("motion.points[2].t", (2, 0)), ("motion.points[2].q", (2, None)), ("motion.points[2].q[1]", (2, 2)),
    ("motion.t[3]", (3, 0)), ("motion.q[3]", (3, None)), ("motion.q[3][0]", (3, 1)),
    ("motion.points", (None, None)), ("motion.t", (None, None)), ("motion.dt", None), ("simulation.dt", None),
])
def test_places_in_the_grid(place, cell):
    assert cell_of_place(place) == cell


def test_the_validators_findings_land_on_their_cells():
    table = Motion(type="table", t=[0.0, 0.5, 0.4], q=[[0.0, 0.0], [0.1, 0.1], [0.2, 0.2]])
    via = Motion(type="via-points", dt=0.01, points=[(0.0, [0.0, 0.0]), (1.0, [math.inf, 0.0])])
    for motion, cell in ((table, (2, 0)), (via, (1, 1))):
        errors = [f for f in validate_scene(scene_of(planar_2r(), motion)) if f.severity == "error"]
        assert [cell_of_place(f.place) for f in errors] == [cell]
