"""The results table model and view (offscreen Qt is enough)."""
from __future__ import annotations


import numpy as np
import pytest

pytest.importorskip("pytestqt")

from PySide6.QtCore import QModelIndex, Qt  # noqa: E402
from PySide6.QtGui import QGuiApplication  # noqa: E402

from raums_gui.app.panels.results_table import ResultsTableModel, ResultsTableView  # noqa: E402
from raums_gui.model.components import DH, Inertia, Joint, Link, Manipulator  # noqa: E402
from raums_gui.model.robot import compile_manipulator  # noqa: E402
from raums_gui.problems.results import Column, ResultTable, classify_motion  # noqa: E402


def _model(n=3, prismatic_last=True):
    links = []
    for i in range(n):
        kind = "prismatic" if (prismatic_last and i == n - 1) else "revolute"
        links.append(Link(name=f"l{i + 1}", joint=Joint(type=kind, dh=DH(a=0.3, d=0.1)), mass=1.0,
                          inertia=Inertia(0.01, 0.01, 0.01)))
    return compile_manipulator(Manipulator(links=links))


def make_table(rows=500, n=3, capacity=None, fill=None):
    """A table like a run's: t, q, qd, qdd, tau, energies, motion labels."""
    model = _model(n)
    table = ResultTable.for_model(model, capacity or rows, problem="inverse-dynamics")
    fill = rows if fill is None else fill
    t = np.arange(fill) * 1e-3
    k = np.arange(1, n + 1)
    q = np.sin(t[:, None] * k)
    qd = k * np.cos(t[:, None] * k)
    qdd = -(k**2) * np.sin(t[:, None] * k)
    table.append({
        "t": t, "q": q, "qd": qd, "qdd": qdd, "tau": 2 * q, "kinetic_energy": t, "potential_energy": -t,
        "total_energy": 0 * t, "motion": classify_motion(qd, qdd),
    })
    return table


# ----------------------------------------------------------------------------- table model


def test_model_passes_qtmodeltester(qtmodeltester):
    model = ResultsTableModel(make_table(200))
    qtmodeltester.check(model, force_py=True)


def test_model_stays_consistent_while_rows_stream_in(qtmodeltester):
    table = make_table(1000, capacity=1000)
    model = ResultsTableModel()
    model.set_table(table, rows=0)
    qtmodeltester.check(model, force_py=True)  # the tester keeps watching the signals below
    inserted = []
    model.rowsInserted.connect(lambda parent, first, last: inserted.append((first, last)))
    for rows in (10, 10, 250, 999, 1000):
        model.set_row_count(rows)
        assert model.rowCount() == rows
    assert inserted == [(0, 9), (10, 249), (250, 998), (999, 999)]
    qtmodeltester.check(model, force_py=True)


def test_headers_carry_units_and_labels_show_text():
    table = make_table(50, n=3)
    model = ResultsTableModel(table)
    headers = [model.headerData(c, Qt.Orientation.Horizontal) for c in range(model.columnCount())]
    assert headers[0] == "t [s]"
    assert "q₁ [rad]" in headers and "q₃ [m]" in headers
    assert "q̇₁ [rad/s]" in headers and "q̈₂ [rad/s²]" in headers
    assert "τ₁ [N·m]" in headers and "τ₃ [N]" in headers
    assert "kinetic energy [J]" in headers
    assert "motion₁" in headers
    assert model.headerData(0, Qt.Orientation.Vertical) == "1"
    assert model.headerData(10**6, Qt.Orientation.Horizontal) is None
    c = table.index("motion2")
    texts = {model.data(model.index(r, c)) for r in range(50)}
    assert texts <= {"rest", "accelerating", "decelerating", "uniform", "at-limit", "blocked"}
    assert "decelerating" in texts and "" not in texts
    # numbers as text, the raw value in UserRole, full precision in the tooltip
    k = table.index("q2")
    idx = model.index(7, k)
    assert float(model.data(idx)) == pytest.approx(table.data[7, k], rel=1e-6)
    assert model.data(idx, Qt.ItemDataRole.UserRole) == table.data[7, k]
    assert repr(float(table.data[7, k])) in model.data(idx, Qt.ItemDataRole.ToolTipRole)
    assert model.data(QModelIndex()) is None


def test_model_only_shows_the_reported_rows():
    table = make_table(100, capacity=1000)  # the table holds 100, the worker reported 40
    model = ResultsTableModel()
    model.set_table(table, rows=40)
    assert model.rowCount() == 40
    assert model.data(model.index(39, 0)) is not None
    assert model.data(model.index(40, 0)) is None  # not a valid index


def test_model_grows_to_100000_rows_in_steps():
    # how long growing and reading take is measured by benchmarks/bench_event_loop.py
    table = make_table(100_000)
    model = ResultsTableModel()
    model.set_table(table, rows=0)
    inserted = []
    model.rowsInserted.connect(lambda parent, first, last: inserted.append((first, last)))
    for rows in range(1000, 100_001, 1000):  # 100 partial results
        model.set_row_count(rows)
    assert model.rowCount() == 100_000
    assert inserted == [(r - 1000, r - 1) for r in range(1000, 100_001, 1000)]  # each step announces its rows
    t_col = table.index("t")
    assert float(model.data(model.index(99_999, t_col))) == pytest.approx(table.data[99_999, t_col], rel=1e-3)


def test_view_with_100000_rows_shows_and_scrolls(qtbot):
    view = ResultsTableView()
    qtbot.addWidget(view)
    view.resize(800, 400)
    view.show()
    qtbot.waitExposed(view)
    table = make_table(100_000)
    view.model().set_table(table, rows=0)
    for rows in range(5000, 100_001, 5000):
        view.model().set_row_count(rows)
        QGuiApplication.processEvents()
    view.select_row(99_999)
    QGuiApplication.processEvents()
    assert view.objectName() == "resultsTable"
    assert view.currentIndex().row() == 99_999
    assert view.model().rowCount() == 100_000


def test_ctrl_c_copies_the_selection_as_tsv(qtbot):
    view = ResultsTableView()
    qtbot.addWidget(view)
    table = make_table(20)
    view.model().set_table(table)
    view.show()
    qtbot.waitExposed(view)
    sm = view.selectionModel()
    from PySide6.QtCore import QItemSelection, QItemSelectionModel

    sel = QItemSelection(view.model().index(2, 0), view.model().index(4, 2))
    sm.select(sel, QItemSelectionModel.SelectionFlag.ClearAndSelect)
    view.setFocus()
    QGuiApplication.clipboard().clear()
    qtbot.keyClick(view, Qt.Key.Key_C, Qt.KeyboardModifier.ControlModifier)
    text = QGuiApplication.clipboard().text()
    lines = text.rstrip("\n").split("\n")
    assert len(lines) == 3
    for r, line in zip(range(2, 5), lines):
        cells = line.split("\t")
        assert [float(c) for c in cells] == [table.data[r, c] for c in range(3)]
    with_headers = view.selection_tsv(with_headers=True)
    assert with_headers.split("\n")[0] == "t [s]\tq1 [rad]\tq2 [rad]"
    # label columns copy as text; two separate ranges: the cells between stay empty
    c = table.index("motion1")
    sel = QItemSelection(view.model().index(0, 0), view.model().index(0, 0))
    sel.select(view.model().index(1, c), view.model().index(1, c))
    sm.select(sel, QItemSelectionModel.SelectionFlag.ClearAndSelect)
    rows = view.selection_tsv().rstrip("\n").split("\n")
    assert rows[0].split("\t")[0] == repr(float(table.data[0, 0]))
    assert rows[0].split("\t")[-1] == ""
    assert rows[1].split("\t")[-1] in ("rest", "accelerating", "decelerating", "uniform")


def test_label_columns_may_gain_labels_during_a_run():
    table = make_table(10)
    table.add_column(Column("contact_pair", "", "label", ("",)))
    k = table.index("contact_pair")
    table.data[:10, k] = 0
    model = ResultsTableModel(table)
    assert model.data(model.index(3, k)) == ""
    table.columns[k] = Column("contact_pair", "", "label", ("", "hand/wall"))  # as the runner does
    table.data[3, k] = 1
    assert model.data(model.index(3, k)) == "hand/wall"
    table.data[4, k] = 7  # a code without a label yet: shown as the number, never an error
    assert model.data(model.index(4, k)) == "7"


def test_cells_round_noise_beside_their_unit_to_zero_and_follow_the_locale():
    """One formatting for every view (:func:`raums_gui.app.i18n.number`): a torque of 2.776e−17 N·m
    beside torques of order 1 N·m reads 0, a typographic minus, the locale's decimal comma."""
    from PySide6.QtCore import QLocale

    table = make_table(50)
    tau1, tau2 = table.index("tau1"), table.index("tau2")
    table.data[:50, tau1] = 2.776e-17
    table.data[:50, tau2] = -1.25
    model = ResultsTableModel(table)
    assert model.data(model.index(10, tau1)) == "0"
    assert model.data(model.index(10, tau2)) == "−1.25"
    assert model.cell_copy_text(10, tau1) == "2.776e-17"  # copying keeps the full number
    before = QLocale()
    try:
        QLocale.setDefault(QLocale(QLocale.Language.Russian, QLocale.Country.Russia))
        assert model.data(model.index(10, tau2)) == "−1,25"
    finally:
        QLocale.setDefault(before)


def test_noise_scale_follows_rows_streaming_in():
    """While a run streams, the scale is that of the rows shown: a tiny value alone is a number;
    once torques of order 1 N·m arrive beside it, it reads 0."""
    table = make_table(100, capacity=100)
    tau1, tau2 = table.index("tau1"), table.index("tau2")
    table.data[:100, tau1] = 3e-15
    table.data[:100, tau2] = 0.0
    table.data[50:100, tau2] = 2.0
    model = ResultsTableModel()
    model.set_table(table, rows=0)
    model.set_row_count(10)
    assert model.data(model.index(5, tau1)) == "3.000000e−15"
    model.set_row_count(100)
    assert model.data(model.index(5, tau1)) == "0"


def test_in_russian_headers_follow_the_glossary_motion_is_in_words_and_numbers_take_a_comma(russian):
    table = make_table(50, n=3)
    model = ResultsTableModel(table)
    headers = [model.headerData(c, Qt.Orientation.Horizontal) for c in range(model.columnCount())]
    assert headers[0] == "t [с]"
    assert {"q₁ [рад]", "q₃ [м]", "q̇₃ [м/с]", "q̇₁ [рад/с]", "q̈₁ [рад/с²]", "τ₂ [Н·м]", "τ₃ [Н]",
            "кинетическая энергия [Дж]", "движение₁"} <= set(headers)
    c = table.index("motion2")
    words = {"rest": "покой", "accelerating": "разгон", "decelerating": "торможение", "uniform": "равномерное",
             "at-limit": "на упоре", "blocked": "заблокировано"}
    for r in range(50):
        code = int(table.data[r, c])
        assert model.data(model.index(r, c)) == words[table.columns[c].labels[code]]
    q1 = table.index("q1")
    value = float(table.data[7, q1])
    assert model.data(model.index(7, q1)) == f"{value:.7g}".replace(".", ",")
    # a copy keeps the table's own names, words and numbers (as the CSV export)
    assert model.tsv(7, 7, 0, 1, headers=True).split("\n")[0] == "t [s]\tq1 [rad]"
    assert model.tsv(7, 7, q1, q1) == f"{value!r}\n"
    assert model.tsv(7, 7, c, c).strip() in words


def test_every_column_is_as_wide_as_its_header(russian, qtbot):
    view = ResultsTableView()
    qtbot.addWidget(view)
    view.model().set_table(make_table(5, n=2))
    hh, fm = view.horizontalHeader(), view.horizontalHeader().fontMetrics()
    model = view.model()
    for c in range(model.columnCount()):
        text = model.headerData(c, Qt.Orientation.Horizontal)
        assert hh.sectionSize(c) >= fm.horizontalAdvance(text), text
    assert hh.sectionSize(model.table.index("q1")) == hh.defaultSectionSize()  # short ones keep the default
