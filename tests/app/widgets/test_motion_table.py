"""The motion grid of the dynamics panel as a user meets it: switching a motion to a table or to
via points gives a grid that follows the motion it was; typing, adding and removing rows, pasting
from a spreadsheet and importing a CSV file each make one undoable edit; what the validator
refuses is said under the grid, naming the row and the column; Esc puts the rows back."""
from __future__ import annotations

import pytest

pytest.importorskip("pytestqt")

from PySide6.QtCore import Qt  # noqa: E402
from PySide6.QtGui import QGuiApplication  # noqa: E402
from PySide6.QtWidgets import QAbstractItemView, QLineEdit, QPushButton  # noqa: E402

from raums_gui.app.document.scene_document import SceneDocument  # noqa: E402
from raums_gui.app.panels.dynamics_panel import DynamicsPanel  # noqa: E402
from raums_gui.io import load_scene, save_scene  # noqa: E402
from raums_gui.model.components import Motion, Simulation  # noqa: E402
from arms import planar_2r, scene_of  # noqa: E402


def two_joint_scene():
    return scene_of(planar_2r(), Motion(type="quintic", duration=1.0, dt=0.01, start=[0.0, 0.0], goal=[1.0, 0.5]),
                    Simulation(duration=0.5, dt=0.001))


class Rig:
    def __init__(self, qtbot, kind):
        self.qtbot = qtbot
        self.document = SceneDocument(two_joint_scene())
        self.panel = DynamicsPanel(self.document)
        self.panel.show_error = lambda message: None  # no dialog in tests
        qtbot.addWidget(self.panel)
        self.panel.resize(520, 1000)
        self.panel.show()
        qtbot.waitExposed(self.panel)
        self.editor = self.panel.motionTable
        self.grid = self.editor.table
        self.messages = []
        self.panel.refused.connect(self.messages.append)
        assert not self.editor.isVisibleTo(self.panel)  # a quintic has no grid
        self.panel.motionType.choose(kind)  # as the user picks it in the Type box
        assert self.editor.isVisibleTo(self.panel)

    @property
    def motion(self):
        return self.document.scene.motion

    def type_into_cell(self, row, column, text):
        """Double-click-like editing: open the cell's editor, type, press Enter."""
        self.grid.setCurrentCell(row, column)
        self.grid.editItem(self.grid.item(row, column))
        [line] = [w for w in self.grid.viewport().findChildren(QLineEdit) if w.isVisible()]  # the open editor
        line.selectAll()
        self.qtbot.keyClicks(line, text)
        self.qtbot.keyClick(line, Qt.Key.Key_Return)
        # the item delegate commits and closes its editor on the next turn of the event loop
        self.qtbot.waitUntil(lambda: self.grid.state() != QAbstractItemView.State.EditingState)

    def click(self, name):
        self.qtbot.mouseClick(self.editor.findChild(QPushButton, name), Qt.MouseButton.LeftButton)

    def steps(self):
        return self.document.undo_stack.count()


@pytest.fixture
def table_rig(qtbot):
    return Rig(qtbot, "table")


@pytest.fixture
def via_rig(qtbot):
    return Rig(qtbot, "via-points")


def test_switching_to_a_table_samples_the_motion_and_runs_as_many_samples(table_rig):
    r = table_rig
    assert r.motion.type == "table" and len(r.motion.t) == 101
    assert r.grid.rowCount() == 101 and r.grid.columnCount() == 3
    headers = [r.grid.horizontalHeaderItem(j).text() for j in range(3)]
    assert headers == ["t (s)", "q1 (rad)", "q2 (rad)"]
    assert r.editor.texts()[0] == ["0", "0", "0"] and r.editor.texts()[-1] == ["1", "1", "0.5"]
    assert r.panel.motion_note.text() == ""  # no "edited in the scene file" any more
    with r.qtbot.waitSignal(r.panel.runFinished, timeout=120000) as blocker:
        r.qtbot.mouseClick(r.panel.runButton, Qt.MouseButton.LeftButton)
    assert blocker.args[0].n_rows == 101  # not a 2-sample run


def test_typing_into_a_cell_is_one_undoable_edit_and_reads_expressions(table_rig):
    r = table_rig
    before = r.steps()
    r.type_into_cell(50, 1, "pi/4")
    assert r.motion.q[50][0] == pytest.approx(0.7853981634)
    r.type_into_cell(50, 2, "0,3")  # a decimal comma
    assert r.motion.q[50] == [pytest.approx(0.7853981634), 0.3]
    assert r.grid.item(50, 2).text() == "0.3"
    assert r.steps() == before + 2
    assert r.document.undo_stack.undoText() == "Edit the motion table"
    r.document.undo_stack.undo()
    assert r.motion.q[50][1] == 0.25  # the quintic's q2 at t = 0.5 s
    assert r.grid.item(50, 2).text() == "0.25"  # the grid follows the undo


def test_a_time_out_of_order_is_refused_under_the_grid_and_esc_puts_it_back(table_rig):
    r = table_rig
    before, t = r.steps(), list(r.motion.t)
    r.type_into_cell(3, 0, "0.5")  # after 0.02, before 0.04
    assert r.motion.t == t and r.steps() == before
    message = "Row 5, column t: times must increase (0.04 after 0.5)"
    assert r.messages == [message] and r.editor.error_text == message
    assert r.editor.error_label.isVisibleTo(r.panel) and r.editor.error_label.text() == message
    assert r.grid.item(3, 0).text() == "0.5"  # kept to be corrected
    assert r.grid.item(4, 0).background().color().name() == "#ffcdd2"  # the cell the validator names
    r.grid.setFocus()
    r.qtbot.keyClick(r.grid, Qt.Key.Key_Escape)
    assert r.grid.item(3, 0).text() == "0.03" and r.editor.error_text is None
    assert not r.editor.error_label.isVisibleTo(r.panel)


def test_nan_or_text_in_a_cell_names_its_row_and_column(table_rig):
    r = table_rig
    before = r.steps()
    r.type_into_cell(1, 2, "NaN")
    assert r.editor.error_text == "Row 2, column q2: expected a number, got “NaN”"
    r.type_into_cell(1, 2, "inf")
    assert r.editor.error_text.startswith("Row 2, column q2: must be finite")
    assert r.steps() == before and all(v == v for row in r.motion.q for v in row)


def test_via_points_rows_added_and_removed_one_step_each(via_rig):
    r = via_rig
    assert r.motion.type == "via-points" and len(r.motion.points) == 5
    assert r.editor.texts()[0] == ["0", "0", "0"] and r.editor.texts()[-1] == ["1", "1", "0.5"]
    before = r.steps()
    r.grid.setCurrentCell(1, 0)
    r.click("motionAddRow")  # midway between rows 2 and 3
    assert [p[0] for p in r.motion.points] == [0.0, 0.25, 0.375, 0.5, 0.75, 1.0]
    r.grid.setCurrentCell(5, 0)
    r.click("motionAddRow")  # after the last: one step on
    assert r.motion.points[-1] == (1.25, [1.0, 0.5])
    assert r.steps() == before + 2 and r.document.undo_stack.undoText() == "Add a row to the motion"
    r.grid.clearSelection()
    r.grid.setCurrentCell(2, 0)
    r.click("motionRemoveRows")
    assert [p[0] for p in r.motion.points] == [0.0, 0.25, 0.5, 0.75, 1.0, 1.25]
    assert r.steps() == before + 3
    r.grid.selectAll()
    r.click("motionRemoveRows")  # fewer than 2 points: refused, said under the grid
    assert len(r.motion.points) == 6 and r.steps() == before + 3
    assert r.editor.error_text == "needs at least 2 points, got 0"
    for _ in range(3):
        r.document.undo_stack.undo()
    assert len(r.motion.points) == 5 and r.grid.rowCount() == 5


def test_paste_from_a_spreadsheet_with_decimal_commas(via_rig):
    r = via_rig
    before = r.steps()
    r.grid.setCurrentCell(1, 1)  # q1 of the second row
    QGuiApplication.clipboard().setText("q1\tq2\n0,1\t0,2\n0,3\t0,4\n")
    r.grid.setFocus()
    r.qtbot.keyClick(r.grid, Qt.Key.Key_V, Qt.KeyboardModifier.ControlModifier)
    assert [p[1] for p in r.motion.points[1:3]] == [[0.1, 0.2], [0.3, 0.4]]
    assert r.steps() == before + 1 and r.document.undo_stack.undoText() == "Paste into the motion"
    r.grid.setCurrentCell(0, 1)
    assert not r.editor.paste("1;2;3")  # three columns from q1 on: only two fit
    assert r.editor.error_text == "The pasted rows have 3 columns; from column q1 on there are 2"
    r.grid.setCurrentCell(4, 0)
    assert r.editor.paste("1;1;1\n1,5;0;0")  # past the end: a row is added
    assert r.motion.points[-2:] == [(1.0, [1.0, 1.0]), (1.5, [0.0, 0.0])]
    r.grid.setCurrentCell(5, 0)
    assert not r.editor.paste("1,5;0;0\n0,5;0;0")  # a row added before its time
    assert r.editor.error_text == "Row 7, column t: times must increase (0.5 after 1.5)"
    assert len(r.motion.points) == 6 and r.steps() == before + 2


def test_import_a_csv_file_or_a_results_export(via_rig, fake_dialogs, tmp_path):
    r = via_rig
    before = r.steps()
    good = tmp_path / "points.csv"
    good.write_text("t;q1;q2\n0;0;0\n0,5;1,5;-0,5\n2;1;0\n", encoding="utf-8")
    fake_dialogs.table_path = good
    r.click("motionImportCsv")
    assert r.motion.points == [(0.0, [0.0, 0.0]), (0.5, [1.5, -0.5]), (2.0, [1.0, 0.0])]
    assert r.steps() == before + 1 and r.document.undo_stack.undoText() == "Import the motion from a file"
    export = tmp_path / "results.csv"
    export.write_text("t,q1,q2,qd1,qd2,tau1,tau2\n0,0,0,0,0,1,1\n1,0.5,0.25,0,0,1,1\n", encoding="utf-8")
    assert r.editor.import_csv(str(export))
    assert r.motion.points == [(0.0, [0.0, 0.0]), (1.0, [0.5, 0.25])]
    short = tmp_path / "short.csv"
    short.write_text("0,0,0\n1,2\n", encoding="utf-8")
    assert not r.editor.import_csv(str(short))
    assert r.editor.error_text == f"Line 2 of {short}: expected 3 columns, got 2"
    assert r.motion.points == [(0.0, [0.0, 0.0]), (1.0, [0.5, 0.25])] and r.steps() == before + 2
    # the file format is unchanged: the edited points are saved and read back
    path = tmp_path / "scene.json"
    save_scene(r.document.scene, path)
    assert load_scene(path).motion.points == [(0.0, [0.0, 0.0]), (1.0, [0.5, 0.25])]


def test_an_edit_elsewhere_leaves_a_long_grid_as_it_is(table_rig):
    r = table_rig
    filled = []
    r.grid.itemChanged.connect(filled.append)
    r.panel.simDuration.setValue(0.25)  # the simulation's: the motion's rows stay as they are
    assert r.document.scene.simulation.duration == 0.25 and filled == []
    r.document.undo_stack.undo()
    r.type_into_cell(2, 1, "0,5")  # a real change refills the grid (with the canonical text)
    assert r.grid.item(2, 1).text() == "0.5" and filled
