"""The user guides (docs/guide.en.md, docs/guide.ru.md) as the Help viewer shows them: Qt's
Markdown renders them with no comment text showing, and both use the same screenshots, listed in
their opening comments, under screenshots/<language>/."""
from __future__ import annotations

import re
from pathlib import Path

import pytest
from PySide6.QtGui import QTextDocument

DOCS = Path(__file__).resolve().parents[2] / "docs"


def listed_and_used(language: str):
    text = (DOCS / f"guide.{language}.md").read_text(encoding="utf-8")
    opening = "".join(re.findall(r"^<!--(.*)-->$", text.split("\n#", 1)[0], flags=re.M))
    listed = [name.strip() for name in opening.split(":", 1)[1].split(".", 1)[0].split(",")]
    used = re.findall(r"!\[[^\]]*\]\(screenshots/([a-z]+)/([a-z0-9_]+)\.png\)", text)
    return text, listed, used


@pytest.mark.parametrize("language", ["en", "ru"])
def test_the_guide_renders_without_comment_text(language, qapp):
    text, _, _ = listed_and_used(language)
    doc = QTextDocument()
    doc.setMarkdown(text)
    shown = doc.toPlainText()
    assert "-->" not in shown and "<!--" not in shown
    assert shown.startswith({"en": "RAUMS user guide", "ru": "Руководство пользователя RAUMS"}[language])


def test_both_guides_use_the_listed_screenshots():
    _, listed_en, used_en = listed_and_used("en")
    _, listed_ru, used_ru = listed_and_used("ru")
    assert listed_en == listed_ru and len(listed_en) == 15
    assert {lang for lang, _ in used_en} == {"en"} and {lang for lang, _ in used_ru} == {"ru"}
    assert [name for _, name in used_en] == [name for _, name in used_ru]
    assert set(name for _, name in used_en) == set(listed_en)
