"""The results plot (offscreen Qt is enough)."""
from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pytestqt")

from PySide6.QtGui import QImage  # noqa: E402

import pyqtgraph as pg  # noqa: E402

from raums_gui.app.panels.results_plot import MAX_BINS, Envelope, ResultsPlot, envelope_range  # noqa: E402
from raums_gui.problems.results import Column  # noqa: E402
from plot_checks import check_svg, rendered_svg  # noqa: E402  (the exported plots' checks)
from test_results_table import make_table  # noqa: E402




# ----------------------------------------------------------------------------- envelope


def test_envelope_keeps_the_extremes_and_grows_incrementally():
    n = 1_000_003
    data = np.full((n, 3), np.nan)
    data[:, 0] = np.arange(n) * 1e-4
    data[:, 1] = np.sin(data[:, 0] * 3.0)
    data[:, 2] = np.where(np.arange(n) == 777_777, 5.0, 0.0)  # a one-sample spike
    whole = Envelope()
    whole.update(data, n)
    rng = np.random.default_rng(1)
    inc = Envelope()
    rows = 0
    while rows < n:
        rows = min(n, rows + int(rng.integers(1, 40_000)))
        inc.update(data, rows)
    for env in (whole, inc):
        x, y = env.xy(data, 1)
        assert len(x) <= 2 * MAX_BINS + 2 * env.step
        assert np.all(np.diff(x) >= 0)
        assert y.max() == pytest.approx(data[:, 1].max()) and y.min() == pytest.approx(data[:, 1].min())
        x2, y2 = env.xy(data, 2)
        assert y2.max() == 5.0  # the spike is not lost
        assert x[-1] == data[-1, 0]
    # small tables are drawn raw
    small = Envelope()
    small.update(data, 1000)
    x, y = small.xy(data, 1)
    assert np.array_equal(x, data[:1000, 0])


def test_envelope_range_of_a_zoomed_view():
    data = np.column_stack([np.arange(100_000) * 1.0, np.cos(np.arange(100_000) / 500.0)])
    x, ys = envelope_range(data, 10_000, 60_000, [1])
    assert len(x) <= 2 * MAX_BINS + 100
    assert x[0] == 10_000 and x[-1] == 59_999
    assert ys[1].max() == pytest.approx(data[10_000:60_000, 1].max())


# ----------------------------------------------------------------------------- plot


def _plot(qtbot):
    plot = ResultsPlot()
    qtbot.addWidget(plot)
    plot.resize(900, 700)
    plot.show()
    qtbot.waitExposed(plot)
    return plot


def test_plot_shows_curves_of_the_result_columns(qtbot):
    plot = _plot(qtbot)
    table = make_table(300, n=3)
    plot.set_table(table)
    assert plot.objectName() == "resultsPlot"
    q_curves = plot.curves("q")
    assert [c.name() for c in q_curves] == ["q1", "q2", "q3"]
    for j, c in enumerate(q_curves):
        x, y = c.getData()
        assert len(x) == 300
        np.testing.assert_allclose(y, table.column(f"q{j + 1}"))
    assert [c.name() for c in plot.curves("tau")] == ["τ1", "τ2", "τ3"]
    # findChild(PlotWidget) finds a plot whose curves have data
    pw = plot.findChild(pg.PlotWidget)
    assert pw is not None
    items = pw.getPlotItem().listDataItems()
    assert items and all(len(i.getData()[0]) == 300 for i in items)
    assert pw.getPlotItem().legend is not None
    assert "rad" in pw.getPlotItem().getAxis("left").labelText or "q" in pw.getPlotItem().getAxis("left").labelText


def test_plot_chooser_quantities_and_joints(qtbot):
    plot = _plot(qtbot)
    plot.set_table(make_table(300, n=3))
    plot.set_quantities(["qd", "energy"])
    assert plot.visible_quantities() == ["qd", "energy"]
    assert not plot.plots["q"].isVisible() and plot.plots["qd"].isVisible() and plot.plots["energy"].isVisible()
    assert [c.name() for c in plot.curves("energy")] == ["kinetic energy", "potential energy", "total energy"]
    assert all(len(c.getData()[0]) == 300 for c in plot.curves("qd"))
    plot.set_joints([1])
    visible = [c.name() for c in plot.curves("qd") if c.isVisible()]
    assert visible == ["qd2"]
    # the check boxes and the joints menu drive the same
    plot.quantity_boxes["qdd"].setChecked(True)
    plot.joint_actions[0].setChecked(True)
    assert "qdd" in plot.visible_quantities()
    assert sorted(c.name() for c in plot.curves("qdd") if c.isVisible()) == ["qdd1", "qdd2"]
    plot.set_joints(None)
    assert all(a.isChecked() for a in plot.joint_actions)
    assert len([c for c in plot.curves("qd") if c.isVisible()]) == 3


def test_extra_numeric_columns_show_as_other(qtbot):
    plot = _plot(qtbot)
    table = make_table(100, n=2)
    table.add_column(Column("clearance", "m"), values=np.linspace(0.5, 0.1, 100))
    plot.set_table(table)
    plot.set_quantities(["other"])
    curves = plot.curves("other")
    assert [c.name() for c in curves] == ["clearance"]
    assert curves[0].getData()[1][-1] == pytest.approx(0.1)


def test_live_updates_are_throttled_and_finish_draws_everything(qtbot):
    plot = _plot(qtbot)
    table = make_table(50_000, capacity=50_000)
    plot.set_table(table, rows=0, live=True)
    before = plot.refresh_count
    for rows in range(100, 50_001, 100):  # 500 reports in a burst
        plot.update_rows(rows)
    assert plot.refresh_count == before  # nothing drawn synchronously
    qtbot.wait(plot.min_interval_ms + 150)
    assert 1 <= plot.refresh_count - before <= 2
    plot.finish(50_000)
    x, y = plot.curves("q")[0].getData()
    assert x[-1] == table.data[49_999, 0]
    assert len(x) <= 2 * MAX_BINS + 64  # enveloped, peaks kept
    assert y.max() == pytest.approx(table.column("q1").max())


def test_cursor_and_readout(qtbot):
    plot = _plot(qtbot)
    table = make_table(1000)
    plot.set_table(table)
    moved = []
    plot.cursorMoved.connect(moved.append)
    plot.set_cursor(0.25)
    assert plot.cursor_value() == 0.25
    for cursor in plot._cursors.values():
        assert cursor.value() == 0.25
    assert not moved  # set_cursor does not echo
    text = plot.readout_text("q", 0.25)
    assert text.startswith("t = 0.25 s") and "q1 = " in text
    # dragging a cursor moves the others and reports
    plot._cursors["tau"].setValue(0.5)
    plot._on_cursor_dragged("tau", plot._cursors["tau"])
    assert moved == [0.5] and plot._cursors["q"].value() == 0.5


def test_zoomed_view_of_a_large_table_gets_detail(qtbot):
    plot = _plot(qtbot)
    table = make_table(400_000)
    plot.set_table(table)
    x, _ = plot.curves("q")[0].getData()
    assert len(x) <= 2 * MAX_BINS + 64
    plot.plots["q"].getPlotItem().vb.setXRange(100.0, 101.0, padding=0)
    qtbot.waitUntil(lambda: plot.curves("q")[0].getData()[0][0] >= 99.9, timeout=5000)  # after the first paint
    x, y = plot.curves("q")[0].getData()
    assert x[0] >= 99.9 and x[-1] <= 101.1
    assert len(x) >= 900 and np.diff(x).max() < 1.01e-3  # that second's samples, drawn one by one
    plot.plots["q"].getPlotItem().enableAutoRange()  # back to all of it: the envelope again
    plot._refresh()
    x, _ = plot.curves("q")[0].getData()
    assert x[-1] == table.data[399_999, 0] and len(x) <= 2 * MAX_BINS + 64


COLOUR_ATOL = 12  # per channel: antialiasing blends a curve's edge pixels with the background
MIN_CURVE_PIXELS = 50  # a drawn curve covers at least this many pixels of its colour


def test_export_png_and_svg(qtbot, tmp_path):
    from raums_gui.app.widgets.plot_export import EXPORT_MIN_SIZE, EXPORT_SCALE
    from raums_gui.app.panels.results_plot import joint_color

    plot = _plot(qtbot)
    plot.set_table(make_table(400))
    shown = plot._export_plots()
    assert [p.objectName() for p in shown] == ["resultsPlot_q", "resultsPlot_tau"]
    sizes = [p.getPlotItem().geometry() for p in shown]
    png = plot.export(tmp_path / "plots.png")
    img = QImage(str(png))
    # each graph as large as on the screen, at least EXPORT_MIN_SIZE, at EXPORT_SCALE (a pixel of rounding a plot)
    np.testing.assert_allclose((img.width(), img.height()),
                               (EXPORT_SCALE * max(max(r.width(), EXPORT_MIN_SIZE[0]) for r in sizes),
                                EXPORT_SCALE * sum(max(r.height(), EXPORT_MIN_SIZE[1]) for r in sizes)), atol=2)
    arr = np.frombuffer(img.constBits(), dtype=np.uint8).reshape(img.height(), img.bytesPerLine())
    assert arr.std() > 5  # not a blank image
    svg = Path(plot.export(tmp_path / "plots.svg"))
    # ids unique, every url(#...) finds its element (the tau graph is clipped by its own clip path), QtSvg draws it
    root = check_svg(svg, min_lines=2 * 3)  # a curve per joint in each graph
    assert [el.get("id") for el in root.iter() if el.get("id")]
    # one drawing, the graphs stacked as groups: no nested <svg> (QtSvg skips those)
    assert not [el for el in root.iter() if el is not root and el.tag.endswith("}svg")]
    assert len([el for el in root if el.tag.endswith("}g")]) == 2  # q and tau
    # both graphs drawn: the first joint's curve in the upper and in the lower half
    px = rendered_svg(svg).astype(int)
    colour = np.array(joint_color(0)[:3])
    half = px.shape[0] // 2
    for band in (px[:half], px[half:]):
        near = np.all(np.abs(band - colour) <= COLOUR_ATOL, axis=2).sum()
        assert near >= MIN_CURVE_PIXELS
    with pytest.raises(ValueError):
        plot.export(tmp_path / "plots.bmp")
    # the graphs on the screen are as they were
    assert [p.getPlotItem().geometry() for p in shown] == sizes


def test_export_menu_asks_for_the_file_and_reports_failures(qtbot, tmp_path, fake_dialogs):
    plot = _plot(qtbot)
    plot.set_table(make_table(400))
    fake_dialogs.export_plot_path = tmp_path / "graphs.svg"
    svg_action = next(a for a in plot.export_button.menu().actions() if a.text().startswith("SVG"))
    svg_action.trigger()
    asked = [c[1] for c in fake_dialogs.calls if c[0] == "export_plot"]
    assert len(asked) == 1 and asked[0].endswith("results.svg")
    assert ET.parse(tmp_path / "graphs.svg").getroot().tag.endswith("svg") and not fake_dialogs.errors
    # a folder that does not exist: a message, not an exception out of the menu
    fake_dialogs.export_plot_path = tmp_path / "missing" / "graphs.png"
    next(a for a in plot.export_button.menu().actions() if a.text().startswith("PNG")).trigger()
    asked = [c[1] for c in fake_dialogs.calls if c[0] == "export_plot"]
    assert len(asked) == 2 and asked[1].endswith("results.png")
    (title, text), = fake_dialogs.errors
    assert title == "Cannot export the plot" and "does not exist" in text
    assert not (tmp_path / "missing").exists()


def test_in_russian_the_tick_labels_and_the_readout_take_a_decimal_comma(russian, qtbot):
    plot = _plot(qtbot)
    plot.set_table(make_table(100))
    axis = plot.plots["q"].getPlotItem().getAxis("bottom")
    plain = pg.AxisItem("bottom").tickStrings([0.0, 0.5, 1.0], 1.0, 0.5)  # pyqtgraph's own: "0.5"
    assert "0.5" in plain
    assert axis.tickStrings([0.0, 0.5, 1.0], 1.0, 0.5) == [t.replace(".", ",") for t in plain]
    text = plot.readout_text("q", 0.025)
    assert text.startswith("t = 0,025 с") and "q1 = " in text
