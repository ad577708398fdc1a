"""Help → Examples (every bundled scene, with a sentence, opened through File → Open's path) and
Help → User Guide (the Markdown guide rendered in a window, or a plain word that it is missing)."""
from __future__ import annotations

import pytest

pytest.importorskip("pytestqt")

from PySide6.QtCore import QUrl  # noqa: E402
from PySide6.QtGui import QImage, QTextDocument  # noqa: E402
from PySide6.QtWidgets import QApplication  # noqa: E402

from raums_gui.app import SCENES  # noqa: E402
from raums_gui.app.dialogs.user_guide import UserGuideWindow  # noqa: E402
from raums_gui.model.edits import AttrChange  # noqa: E402


def examples_menu(window):
    menu = window.examples_menu
    menu.aboutToShow.emit()  # what opening it does
    return menu


def test_examples_lists_every_bundled_scene_with_a_sentence(window):
    help_menu = window.menus["helpMenu"]
    assert window.examples_menu.menuAction() in help_menu.actions()
    actions = {a.objectName(): a for a in examples_menu(window).actions()}
    for path in SCENES.glob("*.json"):
        a = actions[f"example_{path.stem}"]
        assert a.text() and a.toolTip().endswith(".") and len(a.toolTip().split()) >= 6
        assert a.statusTip() == a.toolTip()


def test_an_example_opens_through_open_with_save_discard_cancel(window, fake_dialogs, qtbot):
    doc = window.document
    link = doc.scene.manipulator.links[0]
    assert doc.apply_edit([AttrChange(link, "mass", 4.5)], "Change the mass") == []
    assert doc.dirty
    before = doc.path
    example = next(a for a in examples_menu(window).actions() if a.objectName() == "example_planar_2link")
    fake_dialogs.save_changes_answer = "cancel"
    example.trigger()
    assert fake_dialogs.asked("ask_save_changes") == 1
    assert doc.path == before and doc.dirty  # cancelled: nothing replaced
    fake_dialogs.save_changes_answer = "discard"
    example.trigger()
    assert fake_dialogs.asked("ask_save_changes") == 2
    assert doc.path == str(SCENES / "planar_2link.json") and not doc.dirty
    assert len(doc.scene.manipulator.links) == 2


def test_user_guide_renders_the_markdown_with_its_images(window, tmp_path, monkeypatch, qtbot):
    docs = tmp_path / "docs"
    (docs / "images").mkdir(parents=True)
    img = QImage(8, 6, QImage.Format.Format_RGB32)
    img.fill(0x3366CC)
    assert img.save(str(docs / "images" / "arm.png"))
    (docs / "guide.en.md").write_text("# Getting started\n\nOpen a scene.\n\n![The arm](images/arm.png)\n",
                                      encoding="utf-8")
    monkeypatch.setenv("RAUMS_GUI_DOCS", str(docs))
    window.actionUserGuide.trigger()
    guide = window.findChild(UserGuideWindow, "userGuide")
    assert guide is not None and guide.isVisible() and guide.isWindow()
    assert guide.path == docs / "guide.en.md"
    text = guide.toPlainText()
    assert "Getting started" in text and "Open a scene." in text and "#" not in text  # rendered, not raw
    picture = guide.document().resource(QTextDocument.ResourceType.ImageResource, QUrl("images/arm.png"))
    assert picture is not None and not picture.isNull() and picture.width() == 8  # the image beside the guide
    window.actionUserGuide.trigger()  # a second time: the same window, raised
    assert window.findChildren(UserGuideWindow) == [guide]


def test_user_guide_says_plainly_when_it_is_missing(qtbot, tmp_path):
    guide = UserGuideWindow(lang="ru", folders=[tmp_path])
    qtbot.addWidget(guide)
    assert guide.path is None
    text = guide.toPlainText()
    assert "No user guide" in text and "guide.ru.md" in text and str(tmp_path) in text
    QApplication.processEvents()
