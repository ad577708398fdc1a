"""The interface language: which one is chosen, the Russian main window (menus, actions, toolbar,
status bar), View → Language, plural forms, Qt's own buttons, numbers, the validator's messages."""
from __future__ import annotations

import re

import pytest
from PySide6.QtCore import QCoreApplication, QLocale
from PySide6.QtWidgets import QMessageBox

from raums_gui.app import i18n
from raums_gui.model.components import Inertia

from untranslated import english_words, leftovers, menu_texts, widget_texts

# entries of the menus and the toolbar that other modules make (the docks' show/hide actions, the
# recent-files menu): their texts are
# translated in the pass over those modules; this list then shrinks to nothing
MADE_ELSEWHERE = [
    r"/viewMenu/actionShow_(?!studyDock|torqueTermsDock|jointReactionsDock|driveSizingDock|energyDock|innerWorkingsDock"
    r"|runHistoryDock)\w+Dock\.",
    r"/fileMenu/recentMenu/Clear Recent Files\.",
]


def made_elsewhere(where: str) -> bool:
    return any(re.search(p, where) for p in MADE_ELSEWHERE)


@pytest.fixture
def no_override(monkeypatch):
    monkeypatch.delenv(i18n.ENV, raising=False)


def test_the_option_beats_the_environment_beats_the_saved_choice_beats_the_system(monkeypatch, no_override):
    assert i18n.saved_language() is None
    assert i18n.choose_language() == i18n.system_language()
    i18n.save_language("ru")
    assert i18n.choose_language() == "ru"
    monkeypatch.setenv(i18n.ENV, "en")
    assert i18n.choose_language() == "en"
    assert i18n.choose_language("ru") == "ru"
    monkeypatch.setenv(i18n.ENV, "de")  # not a language of RAUMS: ignored
    assert i18n.choose_language() == "ru"
    with pytest.raises(ValueError, match="unknown language 'de'"):
        i18n.choose_language("de")


def test_the_system_locale_decides_russian_or_else_english():
    assert i18n.system_language() == ("ru" if QLocale.system().language() == QLocale.Language.Russian else "en")


def test_raums_gui_takes_lang():
    from raums_gui.cli import _parser

    args = _parser().parse_args(["gui", "--lang", "ru", "arm.json"])
    assert (args.lang, args.scene) == ("ru", "arm.json")
    assert _parser().parse_args(["gui"]).lang is None
    with pytest.raises(SystemExit) as exit_info:
        _parser().parse_args(["gui", "--lang", "de"])
    assert exit_info.value.code == 2


def test_application_installs_the_language_asked_for():
    from raums_gui.app.application import application

    try:
        application("ru")
        assert i18n.language() == "ru"
        assert QCoreApplication.translate("Actions", "&File") == "&Файл"
    finally:
        application("en")
    assert QCoreApplication.translate("Actions", "&File") == "&File"


def test_menus_actions_and_toolbar_are_russian(russian, window):
    items = menu_texts(window.menuBar()) + widget_texts(window.toolbar)
    assert ("/fileMenu.title", "&Файл") in items
    assert not [(w, t) for w, t in leftovers(items) if not made_elsewhere(w)]


def test_the_entries_made_elsewhere_are_the_ones_still_english(russian, window):
    """When the pass over the other modules translates one, its line in MADE_ELSEWHERE goes."""
    items = menu_texts(window.menuBar()) + widget_texts(window.toolbar)
    for pattern in MADE_ELSEWHERE:
        matched = [(w, t) for w, t in items if re.search(pattern, w)]
        assert matched, pattern
        assert all(english_words(t) for w, t in matched if w.endswith(".text") or w.endswith(".title")), matched


@pytest.fixture
def warned_scene_file(scene_file):
    """The test scene with two warnings (ixx > iyy + izz on the first two links)."""
    from raums_gui.io import load_scene, save_scene

    scene = load_scene(scene_file)
    scene.manipulator.links[0].inertia = Inertia(0.2, 0.05, 0.05)
    scene.manipulator.links[1].inertia = Inertia(0.2, 0.05, 0.05)
    save_scene(scene, scene_file)
    return scene_file


TRIANGLE_RU = ("manipulator.links[0].inertia: ixx = 0.2 больше суммы двух других осевых моментов инерции (нарушено "
               "неравенство треугольника): у реального тела так не бывает, в упрощённых опубликованных моделях — "
               "встречается")


def test_the_status_bar_is_russian_with_plural_forms(russian, make_window, warned_scene_file):
    window = make_window(warned_scene_file)
    indicator = window.findChild(object, "problemsIndicator")
    assert indicator.text() == "2 предупреждения"
    assert indicator.toolTip().startswith(f"предупреждение: {TRIANGLE_RU}\n")
    assert not leftovers(widget_texts(window.statusBar()), allowed={"arm"})


@pytest.mark.parametrize("n, error, warning", [
    (1, "1 ошибка", "1 предупреждение"), (2, "2 ошибки", "2 предупреждения"), (5, "5 ошибок", "5 предупреждений"),
    (11, "11 ошибок", "11 предупреждений"), (21, "21 ошибка", "21 предупреждение"), (22, "22 ошибки", "22 предупреждения"),
])
def test_russian_has_three_plural_forms(russian, n, error, warning):
    assert QCoreApplication.translate("StatusBar", "%n error(s)", None, n) == error
    assert QCoreApplication.translate("StatusBar", "%n warning(s)", None, n) == warning
    runs = {1: "отсчёт", 2: "отсчёта", 5: "отсчётов", 11: "отсчётов", 21: "отсчёт", 22: "отсчёта"}
    assert QCoreApplication.translate("StatusBar", "Run complete: %n sample(s)", None, n) == \
        f"Расчёт завершён: {n} {runs[n]}"


def test_english_plurals_come_from_the_english_catalogue():
    assert QCoreApplication.translate("StatusBar", "%n warning(s)", None, 1) == "1 warning"
    assert QCoreApplication.translate("StatusBar", "%n warning(s)", None, 2) == "2 warnings"
    assert QCoreApplication.translate("StatusBar", "Run complete: %n sample(s)", None, 101) == "Run complete: 101 samples"


def test_qt_message_box_buttons_are_russian(russian, qtbot):
    box = QMessageBox()
    qtbot.addWidget(box)
    buttons = {QMessageBox.StandardButton.Save: "Сохранить", QMessageBox.StandardButton.Cancel: "Отмена",
               QMessageBox.StandardButton.Yes: "Да", QMessageBox.StandardButton.No: "Нет",
               QMessageBox.StandardButton.Open: "Открыть"}
    for which in buttons:
        box.addButton(which)
    assert {b: box.button(b).text().replace("&", "") for b in buttons} == buttons


def test_numbers_are_shown_with_a_decimal_comma_in_russian(russian):
    assert i18n.number(0.25) == "0,25"
    assert i18n.number(1234.5) == "1234,5"
    i18n.install("en")
    assert i18n.number(0.25) == "0.25"
    assert i18n.number(1234.5) == "1234.5"


def test_a_validator_message_in_russian(russian, scene):
    from raums_gui.model.validation import validate_scene

    scene.manipulator.links[0].mass = -1.0
    (finding,) = [f for f in validate_scene(scene) if f.severity == "error"]
    assert finding.problem == "must not be negative, got -1.0"
    assert i18n.finding_text(finding) == "manipulator.links[0].mass: значение не может быть отрицательным, задано -1.0"
    assert i18n.severity_text(finding.severity) == "ошибка"


def test_check_scene_shows_the_findings_in_russian(russian, make_window, warned_scene_file, fake_dialogs):
    window = make_window(warned_scene_file)
    window.actionCheckScene.trigger()
    title, text = fake_dialogs.infos[-1]
    assert title == "Проверка сцены"
    assert text.splitlines()[0] == f"ПРЕДУПРЕЖДЕНИЕ: {TRIANGLE_RU}"


def test_a_finding_without_a_code_stays_english(russian):
    from raums_gui.model.validation import Finding

    f = Finding("warning", "environment", "objects of type mesh are left out")
    assert i18n.finding_text(f) == "environment: objects of type mesh are left out"


def _language_actions(window):
    window.language_menu.aboutToShow.emit()
    return {a.objectName(): a for a in window.language_menu.actions()}


def test_view_language_saves_the_choice_for_the_next_start(window, fake_dialogs, no_override, make_window):
    actions = _language_actions(window)
    assert [a.text() for a in actions.values()] == ["English", "Русский"]
    assert actions["actionLanguage_en"].isChecked()
    actions["actionLanguage_ru"].trigger()
    assert i18n.saved_language() == "ru"
    assert fake_dialogs.infos[-1] == ("Language", "The interface will be in Русский from the next start of RAUMS.")
    assert _language_actions(window)["actionLanguage_ru"].isChecked()
    assert window.menus["fileMenu"].title() == "&File"  # the open window stays as it is
    try:  # the next start
        i18n.install(i18n.choose_language())
        again = make_window()
        assert again.menus["fileMenu"].title() == "&Файл"
        assert not [(w, t) for w, t in leftovers(menu_texts(again.menus["fileMenu"])) if not made_elsewhere(w)]
    finally:
        i18n.install("en")


def test_view_language_says_when_the_environment_decides(window, fake_dialogs, monkeypatch):
    monkeypatch.setenv(i18n.ENV, "en")
    _language_actions(window)["actionLanguage_ru"].trigger()
    assert i18n.saved_language() == "ru"
    assert "RAUMS_LANG=en" in fake_dialogs.infos[-1][1]
