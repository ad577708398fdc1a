"""The whole main window in Russian: on the PUMA 560 example after a run (F5), so that the
results table and plot have their headers, every menu, action, dock title, tab, label, button,
combo item, column header and tool tip holds no English word — units, symbols, acronyms, the
gains kp, kd and the scene's own names allowed (tests/app/untranslated.py)."""
from __future__ import annotations

import json
import re
from pathlib import Path

from PySide6.QtWidgets import QDockWidget, QWidget

from untranslated import leftovers, menu_texts, widget_texts

PUMA = Path(__file__).resolve().parents[2] / "scenes" / "puma560.json"
RUN_TIMEOUT_MS = 600_000  # a first run may compile the kernels
# the contents of the analysis views and of the study dock are walked by the Russian tests of
# tests/app/analysis and tests/app/studies; their docks' titles, tabs and menu entries are walked here
OWN_WALKERS = {"torqueTermsDock", "jointReactionsDock", "driveSizingDock", "energyDock", "innerWorkingsDock",
               "runHistoryDock", "studyDock"}
SYMBOLS = {"kp", "kd", "qd", "qdd", "dt"}  # the PD gains, the plot's q̇ and q̈ (plain: not every font has the dots), the step
# what the 3D view's note without OpenGL names: the platform, the programs, a command line
PROGRAMS = {"offscreen", "xcb", "Xvfb", "Mesa"}
COMMANDS = ("xvfb-run",)
PLACES = {"manipulator", "environment", "loads"}  # places in the scene file (the property editor's subtitle)
# names in Help → Examples' tips: the arms' makers and models
EXAMPLE_NAMES = {"SCARA", "Adept", "Cobra", "UR", "Stanford"}


def scene_names(path) -> set:
    """The words of every name in the scene file (the scene's, the links', the objects')."""
    names = []

    def walk(x):
        if isinstance(x, dict):
            names.extend(v for k, v in x.items() if k == "name" and isinstance(v, str))
            for v in x.values():
                walk(v)
        elif isinstance(x, list):
            for v in x:
                walk(v)

    walk(json.loads(Path(path).read_text(encoding="utf-8")))
    return {w for n in names for w in re.findall(r"[A-Za-z]+", n)}


def own_walker(widget: QWidget) -> bool:
    """Whether ``widget`` lies inside a dock that has its own walker (the dock itself does not)."""
    w = widget.parentWidget()
    while w is not None:
        if isinstance(w, QDockWidget) and w.objectName() in OWN_WALKERS:
            return True
        w = w.parentWidget()
    return False


def _without_commands(text: str) -> str:
    for command in COMMANDS:
        text = text.replace(command, "")
    return text


def window_texts(window) -> list:
    """(where, text) of the menus, and of every widget of the window outside :data:`OWN_WALKERS`."""
    return menu_texts(window.menuBar()) + widget_texts(window, skip=own_walker)


def test_every_text_of_the_main_window_is_russian_after_a_run(russian, make_window, qtbot):
    window = make_window(PUMA)
    window.resize(1600, 1000)
    window.show()
    qtbot.waitExposed(window)
    with qtbot.waitSignal(window.dynamics_panel.runFinished, timeout=RUN_TIMEOUT_MS):
        window.actionRun.trigger()
    items = [(where, _without_commands(t)) for where, t in window_texts(window)]
    tabs = {t for where, t in items if ".tab" in where and "Tip" not in where}
    assert {"Графики", "Вклады", "Серии"} <= tabs, tabs  # the bottom docks' tabs
    headers = [t for where, t in items if where.startswith("resultsTable.header")]
    assert "τ₂ [Н·м]" in headers and "q̇₃ [рад/с]" in headers and "движение₁" in headers
    assert window.dynamics_panel.status.text().startswith("Готово: 201 отсчёт за ")
    left = leftovers(items, allowed=scene_names(PUMA) | SYMBOLS | PLACES | PROGRAMS | EXAMPLE_NAMES)
    assert not left, "\n".join(f"{w}: {t!r}" for w, t in left)


def test_a_runs_warnings_are_russian(russian, make_window, qtbot):
    """The arm sweeping into a wall: the run's notes (contacts, …) in the status line and its tool
    tip are Russian, the names of links and objects as in the scene."""
    scene = PUMA.parent / "environment_demo.json"
    window = make_window(scene)
    window.dynamics_panel.set_problem("inverse-dynamics")
    with qtbot.waitSignal(window.dynamics_panel.runFinished, timeout=RUN_TIMEOUT_MS) as blocker:
        window.actionRun.trigger()
    table = blocker.args[0]
    assert table.warnings and all(getattr(w, "code", None) for w in table.warnings)
    status = window.dynamics_panel.status
    assert "контакт" in status.text() and "при t = " in status.toolTip()
    left = leftovers([("status", status.text()), ("status.toolTip", status.toolTip())], allowed=scene_names(scene))
    assert not left, left
