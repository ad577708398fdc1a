"""The translation catalogues: complete (nothing unfinished, obsolete or vanished), in step with
the sources (lupdate finds nothing new), compiled (the committed .qm files are lrelease's output
of the .ts files), with the placeholders and plural forms of their sources."""
from __future__ import annotations

import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from raums_gui.app.i18n import TRANSLATIONS
from raums_gui.model.validation_messages import MESSAGES

ROOT = Path(__file__).resolve().parents[2]
TOOLS = Path(sys.executable).parent
SOURCES = ["raums_gui/app", "raums_gui/model/validation_messages.py"]  # as scripts/update_translations.sh
FORMS = {"ru": 3, "en": 2}  # plural forms: 1 / 2–4 / 5–20 in Russian, 1 / more in English


def messages(language: str):
    """(context, source, translation element, numerus) of every message of raums_<language>.ts."""
    root = ET.parse(TRANSLATIONS / f"raums_{language}.ts").getroot()
    for context in root.iter("context"):
        name = context.find("name").text
        for m in context.iter("message"):
            yield name, m.find("source").text, m.find("translation"), m.get("numerus") == "yes"


def _tool(name: str) -> str:
    path = TOOLS / name
    if not path.exists():
        pytest.fail(f"{name} is not next to {sys.executable}: PySide6's tools are needed")
    return str(path)


@pytest.mark.parametrize("language", ["ru", "en"])
def test_every_entry_is_finished(language):
    entries = list(messages(language))
    assert entries
    for context, source, translation, numerus in entries:
        assert translation.get("type") is None, (context, source, translation.get("type"))
        texts = [f.text for f in translation.findall("numerusform")] if numerus else [translation.text]
        assert len(texts) == (FORMS[language] if numerus else 1), (context, source)
        for text in texts:
            assert text and text.strip(), (context, source)
            placeholders = sorted(set(re.findall(r"%\d", source)))
            assert sorted(set(re.findall(r"%\d", text))) == placeholders, (context, source, text)
            assert ("%n" in text) == numerus, (context, source, text)


def test_english_holds_only_the_plural_forms():
    assert all(numerus for *_, numerus in messages("en"))


def test_every_validator_message_has_a_russian_translation():
    russian = {source for context, source, *_ in messages("ru") if context == "Validation"}
    assert set(MESSAGES.values()) <= russian


@pytest.mark.parametrize("language", ["ru", "en"])
def test_the_catalogue_is_in_step_with_the_sources(tmp_path, language):
    """lupdate over the sources into a copy of the .ts changes nothing: every marked string is in
    it, and it holds none that the sources dropped (scripts/update_translations.sh writes it)."""
    ts = tmp_path / f"raums_{language}.ts"
    shutil.copy(TRANSLATIONS / ts.name, ts)
    extra = ["-pluralonly"] if language == "en" else []
    subprocess.run([_tool("pyside6-lupdate"), "-silent", "-extensions", "py", "-no-obsolete", "-locations", "none",
                    "-source-language", "en", "-target-language", language, *extra, *SOURCES, "-ts", str(ts)],
                   cwd=ROOT, check=True, capture_output=True, timeout=300)
    assert ts.read_text(encoding="utf-8") == (TRANSLATIONS / ts.name).read_text(encoding="utf-8")


@pytest.mark.parametrize("language", ["ru", "en"])
def test_the_compiled_catalogue_is_up_to_date(tmp_path, language):
    qm = tmp_path / f"raums_{language}.qm"
    subprocess.run([_tool("pyside6-lrelease"), "-silent", str(TRANSLATIONS / f"raums_{language}.ts"), "-qm", str(qm)],
                   check=True, capture_output=True, timeout=300)
    assert qm.read_bytes() == (TRANSLATIONS / qm.name).read_bytes(), "run scripts/update_translations.sh"
