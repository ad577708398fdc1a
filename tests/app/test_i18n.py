"""The interface language: which one is chosen, the Russian main window (menus, actions, toolbar,
status bar), View → Language, plural forms, Qt's own buttons, numbers, the validator's messages."""
from __future__ import annotations


import pytest
from PySide6.QtCore import QCoreApplication, QLocale
from PySide6.QtWidgets import QMessageBox

from raums_gui.app import i18n
from raums_gui.model.components import Inertia

from untranslated import english_words, leftovers, menu_texts, widget_texts

# names in Help → Examples' tips: the arms' makers and models
EXAMPLE_NAMES = {"SCARA", "Adept", "Cobra", "UR", "PUMA", "Stanford"}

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
    assert ("/fileMenu/recentMenu/Очистить список недавних файлов.text", "Очистить список недавних файлов") in items
    assert ("/viewMenu/actionShow_resultsPlotDock.text", "Графики результатов") in items
    assert ("/analysisMenu/actionShowTorqueTerms.text", "&Составляющие моментов") in items
    assert not leftovers(items, allowed=EXAMPLE_NAMES)


def test_the_analysis_views_names_are_all_translated(russian):
    """The analysis views' titles, menu texts and tips (analysis/controller.py VIEWS) each have
    their Russian text."""
    from PySide6.QtCore import QCoreApplication

    from raums_gui.app.analysis.controller import VIEWS

    for _attr, _dock, title, _action_name, text, _shortcut, tip in VIEWS:
        assert not english_words(QCoreApplication.translate("AnalysisViews", title)), title
        for source in (text, tip):
            assert not english_words(QCoreApplication.translate("Actions", source)), source


def test_the_undo_and_redo_actions_name_the_command_after_a_colon_in_russian(russian, window):
    doc = window.document
    assert window.actionUndo.text() == "&Отменить" and not window.actionUndo.isEnabled()
    window.tree_panel.add_link()
    assert window.actionUndo.text() == f"&Отменить: {doc.undo_stack.undoText()}"
    doc.undo_stack.undo()
    assert window.actionUndo.text() == "&Отменить"
    assert window.actionRedo.text() == f"&Повторить: {doc.undo_stack.redoText()}"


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
        assert not leftovers(menu_texts(again.menus["fileMenu"]))
    finally:
        i18n.install("en")


def test_view_language_says_when_the_environment_decides(window, fake_dialogs, monkeypatch):
    monkeypatch.setenv(i18n.ENV, "en")
    _language_actions(window)["actionLanguage_ru"].trigger()
    assert i18n.saved_language() == "ru"
    assert "RAUMS_LANG=en" in fake_dialogs.infos[-1][1]


def test_the_scene_readers_errors_are_russian_in_the_gui_and_english_in_the_core(russian, tmp_path, fake_dialogs,
                                                                                make_window):
    import json

    from raums_gui.io import load_scene
    from raums_gui.model.validation import SceneError

    path = tmp_path / "bad.json"
    path.write_text(json.dumps({"format": "raums-scene", "version": 1, "manipulator": {"links": "two"}}))
    with pytest.raises(SceneError) as info:
        load_scene(path)
    assert info.value.problem == "expected a list, got a string"
    assert i18n.scene_error_text(info.value) == f"{path}: manipulator.links: ожидался список, задано значение типа «строка»"
    window = make_window()
    assert not window.files.open_file(str(path))
    assert fake_dialogs.errors[-1] == ("Не удаётся открыть сцену", i18n.scene_error_text(info.value))


def test_a_number_that_is_not_one_is_refused_in_russian(russian):
    from raums_gui.model.expressions import parse_number, parse_vector

    with pytest.raises(ValueError) as info:
        parse_number("two")
    assert str(info.value) == "expected a number, got 'two'"
    assert i18n.error_text(info.value) == "ожидалось число, задано 'two'"
    with pytest.raises(ValueError) as info:
        parse_vector("1, x, 3")
    assert str(info.value) == "entry 2: expected a number, got 'x'"
    assert i18n.error_text(info.value) == "элемент 2: ожидалось число, задано 'x'"
    assert i18n.error_text(ValueError("no code")) == "no code"
