"""Playing back a run's motion: a time slider and play/pause.

:class:`PlaybackBar` moves through the rows of a :class:`ResultTable`. Each frame puts the
viewport in that row's configuration (``viewport.set_configuration(q)``; when the table records
contacts, its ``contact_pair`` column, the touching pair goes red: ``viewport.set_colliding``), the graphs' time
cursor at its time (``plot.set_cursor(t)``) and selects the row in the table
(``table_view.select_row(row)``). Dragging the graphs' cursor or picking a table row seeks.
Playing runs in real time (times a speed factor) on a ~30 frames a second timer.
"""
from __future__ import annotations

import time
from typing import Optional

import numpy as np
from PySide6.QtCore import QLocale, Qt, QTimer, Signal
from PySide6.QtWidgets import QComboBox, QHBoxLayout, QLabel, QSlider, QToolButton, QWidget

from ..i18n import number

SPEEDS = (0.1, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0)
FRAME_MS = 33


class PlaybackBar(QWidget):
    """Slider + play/pause over the rows of a result table (objectName ``playback``)."""

    frameChanged = Signal(int)  # row
    timeChanged = Signal(float)  # s

    def __init__(self, parent=None):
        super().__init__(parent)
        self.setObjectName("playback")
        self._table = None
        self._rows = 0
        self._n = 0
        self._row = 0
        self._guard = False
        self._contact_shown = False
        self._play_t0 = 0.0  # table time at the moment play was pressed
        self._play_wall = 0.0
        self.viewport = None
        self.plot = None
        self.table_view = None

        lay = QHBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        self.play_button = QToolButton(self)
        self.play_button.setObjectName("playButton")
        self.play_button.setCheckable(True)
        self.play_button.setToolTip(self.tr("Play / pause the motion of the last run"))
        self.play_button.toggled.connect(self._on_play_toggled)
        lay.addWidget(self.play_button)
        self.slider = QSlider(Qt.Orientation.Horizontal, self)
        self.slider.setObjectName("playbackSlider")
        self.slider.setRange(0, 0)
        self.slider.valueChanged.connect(self._on_slider)
        lay.addWidget(self.slider, 1)
        self.time_label = QLabel(self)
        self.time_label.setObjectName("playbackTime")
        self.time_label.setMinimumWidth(150)
        lay.addWidget(self.time_label)
        self.speed = QComboBox(self)
        self.speed.setObjectName("playbackSpeed")
        for s in SPEEDS:
            self.speed.addItem(self.tr("%1×").replace("%1", number(s)), s)
        self.speed.setCurrentIndex(SPEEDS.index(1.0))
        self.speed.setToolTip(self.tr("Playback speed (times real time)"))
        self.speed.currentIndexChanged.connect(self._restart_clock)
        lay.addWidget(self.speed)
        self._timer = QTimer(self)
        self._timer.setInterval(FRAME_MS)
        self._timer.timeout.connect(self._tick)
        self._update_button()
        self._update_label()
        self.setEnabled(False)

    # ---------------------------------------------------------------- wiring
    def attach(self, viewport=None, plot=None, table_view=None) -> None:
        """Drive these views (any may be None)."""
        if viewport is not None:
            self.viewport = viewport
        if plot is not None and plot is not self.plot:
            self.plot = plot
            if hasattr(plot, "cursorMoved"):
                plot.cursorMoved.connect(self.seek_time)
        if table_view is not None and table_view is not self.table_view:
            self.table_view = table_view
            sm = table_view.selectionModel()
            if sm is not None:
                sm.currentRowChanged.connect(self._on_table_row)

    def set_table(self, table, rows: Optional[int] = None) -> None:
        self.pause()
        self._table = table
        self._rows = 0 if table is None else int(table.n_rows if rows is None else rows)
        self._n = 0
        if table is not None:
            names = set(table.column_names)
            while f"q{self._n + 1}" in names:
                self._n += 1
        self.slider.blockSignals(True)
        self.slider.setRange(0, max(self._rows - 1, 0))
        self.slider.setValue(0)
        self.slider.blockSignals(False)
        self._row = 0
        self.setEnabled(self._rows > 0)
        self._update_label()

    def set_rows(self, rows: int) -> None:
        """More rows arrived (a live run)."""
        self._rows = int(rows)
        self.slider.blockSignals(True)
        self.slider.setRange(0, max(self._rows - 1, 0))
        self.slider.blockSignals(False)
        self.setEnabled(self._rows > 0)
        self._update_label()

    # ---------------------------------------------------------------- state
    @property
    def row(self) -> int:
        return self._row

    @property
    def rows(self) -> int:
        return self._rows

    def is_playing(self) -> bool:
        return self._timer.isActive()

    def time_at(self, row: int) -> float:
        return float(self._table.data[row, 0])

    def configuration_at(self, row: int) -> np.ndarray:
        k = self._table.index("q1")
        return np.array(self._table.data[row, k : k + self._n])

    def seek_row(self, row: int) -> None:
        if self._table is None or self._rows == 0:
            return
        row = int(np.clip(row, 0, self._rows - 1))
        if self.slider.value() != row:
            self.slider.setValue(row)  # -> _on_slider -> _show
        else:
            self._show(row)

    def seek_time(self, t: float) -> None:
        if self._table is None or self._rows == 0:
            return
        self.seek_row(self._row_at(float(t)))

    def _row_at(self, t: float) -> int:
        times = self._table.data[: self._rows, 0]
        k = int(np.searchsorted(times, t, side="right")) - 1
        return int(np.clip(k, 0, self._rows - 1))

    # ---------------------------------------------------------------- play
    def play(self) -> None:
        if self._table is None or self._rows < 2:
            return
        if self._row >= self._rows - 1:
            self.seek_row(0)
        self._restart_clock()
        self._timer.start()
        self._update_button()

    def pause(self) -> None:
        self._timer.stop()
        self._update_button()

    def toggle(self) -> None:
        self.pause() if self.is_playing() else self.play()

    def _restart_clock(self, *_):
        if self._table is not None and self._rows:
            self._play_t0 = self.time_at(self._row)
        self._play_wall = time.perf_counter()

    def _tick(self):
        if self._table is None or self._rows == 0:
            self.pause()
            return
        speed = float(self.speed.currentData() or 1.0)
        t = self._play_t0 + (time.perf_counter() - self._play_wall) * speed
        row = self._row_at(t)
        self.seek_row(row)
        if row >= self._rows - 1:
            self.pause()

    def _on_play_toggled(self, checked):
        if checked and not self.is_playing():
            self.play()
        elif not checked and self.is_playing():
            self.pause()
        self._update_button()

    def _update_button(self):
        playing = self._timer.isActive()
        self.play_button.blockSignals(True)
        self.play_button.setChecked(playing)
        self.play_button.blockSignals(False)
        self.play_button.setText("⏸" if playing else "▶")

    # ---------------------------------------------------------------- frames
    def _on_slider(self, value):
        self._show(int(value))

    def _on_table_row(self, current, previous):
        if self._guard or not current.isValid():
            return
        if self.table_view is not None and self.table_view.model() is not None and \
                getattr(self.table_view.model(), "table", None) is self._table:
            self.seek_row(current.row())

    def _show(self, row: int):
        if self._table is None or not (0 <= row < self._rows):
            return
        self._row = row
        t = self.time_at(row)
        self._guard = True
        try:
            if self.viewport is not None and self._n:
                self.viewport.set_configuration(self.configuration_at(row))
                self._show_contact(row)
            if self.plot is not None:
                self.plot.set_cursor(t)
            if self.table_view is not None:
                self.table_view.select_row(row)
        finally:
            self._guard = False
        self._update_label()
        self.frameChanged.emit(row)
        self.timeChanged.emit(t)

    def contact_at(self, row: int):
        """The names of the touching pair recorded at ``row`` (the table's ``contact_pair``
        column, "a/b"), or () when nothing touches or the table has no such column."""
        try:
            k = self._table.index("contact_pair")
        except KeyError:
            return ()
        v = self._table.data[row, k]
        labels = self._table.columns[k].labels
        if v != v or not (0 <= int(v) < len(labels)) or not labels[int(v)]:
            return ()
        return tuple(labels[int(v)].split("/"))

    def _show_contact(self, row: int):
        if not hasattr(self.viewport, "set_colliding"):
            return
        names = self.contact_at(row)
        model = getattr(self.viewport, "robot_model", None)
        links = set(model.link_names) if model is not None else set()
        if names or self._contact_shown:
            self.viewport.set_colliding([x for x in names if x in links], [x for x in names if x not in links])
        self._contact_shown = bool(names)

    def _update_label(self):
        if self._table is None or self._rows == 0:
            self.time_label.setText(self.tr("t = — s"))
            return
        t = self.time_at(self._row)
        t_end = self.time_at(self._rows - 1)
        loc = QLocale()
        self.time_label.setText(self.tr("t = %1 s / %2 s").replace("%1", loc.toString(float(t), "f", 4)).replace(
            "%2", loc.toString(float(t_end), "f", 4)))


__all__ = ["PlaybackBar"]
