"""The report in Russian (``raums report --lang ru``, issue #14): the page's text walked for
English left (the scene's names, symbols, acronyms and file names allowed), the English page as
before, the study section, a bad ``--lang``; Qt-free (the catalogue is raums_gui/analysis/report_text.py)."""
import json
import os
import re
from html.parser import HTMLParser

import pytest

from raums_gui.analysis import build_report
from raums_gui.analysis.report_text import RU, Words
from raums_gui.cli import main
from raums_gui.io import load_scene

from test_report import SCENES, sized_scene

PLANAR = os.path.join(SCENES, "planar_2link.json")
# Latin letters a Russian page keeps: the scene's link names (sized_scene's, the planar arm's), symbols
# (Fx…Mz, Jm, max, dt), the integrators' names as the scene file writes them, acronyms, file and column names
KEPT = {"base", "upper", "fore", "link", "Fx", "Fy", "Fz", "Mx", "My", "Mz", "Jm", "max", "dt", "rk", "euler",
        "semi", "implicit", "RAUMS", "URDF", "RK", "LaTeX", "bmatrix", "CSV", "results", "csv", "report", "html",
        "drive", "sizing", "simulation", "raums", "gui", "world", "motion"}
_WORD = re.compile(r"[A-Za-z][A-Za-z]+")
CYRILLIC = re.compile(r"[А-Яа-яЁё]")


class _Text(HTMLParser):
    """(enclosing tag, text) of a page, without <style>, <pre> (the matrices) and the scene's own names."""

    def __init__(self):
        super().__init__()
        self.stack, self.items = [], []

    def handle_starttag(self, tag, attrs):
        if tag not in ("br", "meta", "line", "path", "rect", "circle", "polyline", "polygon"):
            self.stack.append(tag)

    def handle_endtag(self, tag):
        while self.stack and self.stack.pop() != tag:
            pass

    def handle_data(self, data):
        if data.strip() and not {"style", "pre"} & set(self.stack):
            self.items.append((self.stack[-1] if self.stack else "", data.strip()))


def page_text(html: str, drop=()) -> list:
    p = _Text()
    p.feed(html)
    items = []
    for tag, text in p.items:
        for name in filter(None, drop):
            text = text.replace(name, " ")
        items.append((tag, text))
    return items


def english_left(items) -> list:
    return [(tag, text) for tag, text in items if [w for w in _WORD.findall(text) if w not in KEPT]]


@pytest.fixture(scope="module")
def reports():
    """The sized two-link scene's report in English and in Russian (one analysis, two pages)."""
    r = build_report(sized_scene())
    en = r.html()
    r.language = "ru"
    return r, en, r.html()


def test_the_russian_report_has_no_english_left(reports):
    r, _, ru = reports
    items = page_text(ru, drop=[r.scene_name, r.scene_path or "", *r.joint_names])
    headings = [(tag, text) for tag, text in items if tag in ("title", "h1", "h2", "h3", "th", "a", "summary")]
    assert ("h2", "Подбор приводов") in headings and ("h2", "Реакции в сочленениях") in headings
    assert ("th", "Пиковая |F|, Н") in headings and ("th", "Итоговая невязка, Дж") in headings
    assert not english_left(headings)
    assert not english_left([(tag, text) for tag, text in items if tag != "li"])  # the warnings stay as the core says them
    assert '<html lang="ru">' in ru and "2 сочленения" in ru and "метод Лагранжа–Эйлера" in ru
    assert "<th>покой</th><th>разгон</th><th>торможение</th><th>равномерное</th><th>на упоре</th>" in ru


def test_the_english_report_is_the_default_and_all_english(reports):
    r, en, _ = reports
    assert '<html lang="en">' in en and not CYRILLIC.search(en.replace("«", "").replace("»", ""))
    for s in ("<h2>Drive sizing</h2>", "<th>rest</th><th>accelerating</th>", "<th>Peak |τ|</th>", "<h3>Integrator comparison</h3>", "2 joints · method lagrange-euler",
              "inverse dynamics (RAUMS: direct problem)"):
        assert s in en, s


def test_every_russian_entry_keeps_its_placeholders():
    for message, text in RU.items():
        message = message[1] if isinstance(message, tuple) else message
        assert sorted(re.findall(r"%\d", message)) == sorted(re.findall(r"%\d", text)), message


def test_russian_plural_forms():
    t = Words("ru")
    assert [t.count(n, "%n joint(s)") for n in (1, 2, 5, 11, 21, 22)] == [
        "1 сочленение", "2 сочленения", "5 сочленений", "11 сочленений", "21 сочленение", "22 сочленения"]
    assert Words().count(1, "%n sample(s)") == "1 sample" and Words().count(3, "%n sample(s)") == "3 samples"
    assert t.unit("kg·m² / kg") == "кг·м² / кг" and Words().unit("N·m") == "N·m"
    with pytest.raises(ValueError, match="unknown language 'de'"):
        Words("de")


def test_cli_report_lang_ru_and_a_bad_lang(tmp_path, capsys):
    out = tmp_path / "report"
    assert main(["report", PLANAR, "--out", str(out), "--lang", "ru", "--no-compare", "--quiet"]) == 0
    html = (out / "report.html").read_text(encoding="utf-8")
    scene = load_scene(PLANAR)
    assert '<html lang="ru">' in html and "<h2>Подбор приводов</h2>" in html
    assert (out / "results.csv").read_text().splitlines()[0].startswith("t,")  # the files stay English
    links = [link.name for link in scene.manipulator.links]
    assert not english_left([x for x in page_text(html, drop=[scene.name, PLANAR, *links]) if x[0] != "li"])
    capsys.readouterr()
    with pytest.raises(SystemExit) as exit_info:
        main(["report", PLANAR, "--out", str(tmp_path / "other"), "--lang", "de"])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "--lang" in err and "'de'" in err
    assert not (tmp_path / "other").exists()


def test_the_study_section_in_russian(tmp_path):
    spec = tmp_path / "spec.json"
    spec.write_text(json.dumps({"format": "raums-study", "version": 1, "problem": "inverse-dynamics", "mode": "grid",
                                "vary": [{"path": "manipulator.links[1].mass", "values": [1.0, 2.0]}]}))
    study = tmp_path / "study"
    assert main(["study", PLANAR, "--spec", str(spec), "--out", str(study), "--workers", "1"]) == 0
    out = tmp_path / "report"
    assert main(["report", PLANAR, "--out", str(out), "--study", str(study), "--no-compare", "--quiet",
                 "--lang", "ru"]) == 0
    html = (out / "report.html").read_text(encoding="utf-8")
    section = html[html.index('<section id="study">'):]
    section = section[:section.index("</section>")]
    assert "<h2>Исследование</h2>" in section and "2 варианта (успешно: 2, со сбоем: 0)" in section
    items = page_text(section, drop=["manipulator.links[1].mass", str(study)])
    assert not english_left(items)
