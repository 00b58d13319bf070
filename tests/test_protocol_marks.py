"""What a results file records about its data shows on every page of the protocol and
in the DCC (issues 14, 15): simulated data, a file accepted with --accept-edited, and
the defects --allow-incomplete accepted (the deviations). A normal file shows none.

Two files, each rendered once per language (four renders, about 25 s): a normal one,
and one with simulated data and accepted defects whose seal was then broken (accepted
with --accept-edited), so each mark is found on every page independently.
"""

from __future__ import annotations

import dataclasses
import re
import subprocess
from pathlib import Path

import pytest
import xmlschema
from conftest import EXAMPLES, ROOT
from lxml import etree
from strapcal.render import i18n
from strapcal.render.dcc.write import DCC
from strapcal.render.marks import MARK_WORDS, data_marks
from strapcal.render.protocol.document import Rendered, render_protocol
from strapcal.results.read import load_results
from strapcal.results.trust import accept_edited, checked_results
from strapcal.results.write import write_results

SCHEMA = ROOT.parent / "shared" / "dcc" / "dcc.xsd"
LANGS = ("en", "ru")
SIMULATED = {
    "en": "SIMULATED DATA — not a measurement",
    "ru": "МОДЕЛИРОВАННЫЕ ДАННЫЕ — не измерение",
}
EDITED = {"en": "EDITED — results file failed its seal/consistency check"}
EDITED["ru"] = MARK_WORDS["mark-edited"][1]
# Accepted defects with Typst-special characters: they must print literally.
WARNINGS = (
    'position S003: 3 of 100 planned samples #read("x")',
    "spin S020: 0.33 of a whole turn $x_1$ <b>",
)


def _render(path: Path, edited: bool = False) -> dict[str, Rendered]:
    accept_edited(edited)
    try:
        return {lang: render_protocol(path, lang) for lang in LANGS}
    finally:
        accept_edited(False)


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """normal.xml, marked.xml (simulated, accepted defects, sealed) and edited.xml
    (marked.xml with its serial changed: the seal no longer matches)."""
    base = tmp_path_factory.mktemp("marks")
    r = load_results(Path(str(EXAMPLES / "bib" / "results.xml")))
    assert r.header.certificate is not None  # the deviations row is in the certificate
    normal = dataclasses.replace(r, simulated=False, warnings=None)
    write_results(normal, base / "normal.xml")
    write_results(dataclasses.replace(r, simulated=True, warnings=WARNINGS), base / "marked.xml")
    data = (base / "marked.xml").read_bytes()
    edited = data.replace(b'serial="0001"', b'serial="0002"', 1)
    assert edited != data
    (base / "edited.xml").write_bytes(edited)
    return {name: base / f"{name}.xml" for name in ("normal", "marked", "edited")}


@pytest.fixture(scope="module")
def rendered(files: dict[str, Path]) -> dict[str, dict[str, Rendered]]:
    return {"normal": _render(files["normal"]), "marked": _render(files["edited"], edited=True)}


def pages(pdf: bytes, tmp: Path) -> list[str]:
    """The text of every page (pdftotext -f i -l i), whitespace collapsed."""
    path = tmp / "p.pdf"
    path.write_bytes(pdf)
    info = subprocess.run(["pdfinfo", str(path)], capture_output=True, text=True, check=True)
    n = int(re.search(r"^Pages:\s+(\d+)", info.stdout, re.M).group(1))
    out = []
    for i in range(1, n + 1):
        text = subprocess.run(
            ["pdftotext", "-f", str(i), "-l", str(i), str(path), "-"],
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        out.append(" ".join(text.replace("\u200b", "").split()))
    return out


def _statements(dcc: bytes, lang: str) -> list[tuple[str, str]]:
    """The DCC's statements (name, declaration) in `lang`."""
    ns = {"dcc": DCC}
    root = etree.fromstring(dcc)
    text = f"dcc:content[@lang='{lang}']"
    return [
        (
            s.findtext(f"dcc:name/{text}", namespaces=ns),
            s.findtext(f"dcc:declaration/{text}", namespaces=ns),
        )
        for s in root.findall("dcc:administrativeData/dcc:statements/dcc:statement", ns)
    ]


def _schema_errors(dcc: bytes) -> list[str]:
    if not SCHEMA.is_file():
        pytest.skip(f"DCC schema not found at {SCHEMA}")
    schema = xmlschema.XMLSchema(str(SCHEMA), allow="local")  # local files only
    return [f"{e.path}: {e.reason}" for e in schema.iter_errors(etree.fromstring(dcc))]


@pytest.mark.parametrize("lang", LANGS)
def test_simulated_mark_on_every_page(rendered, lang, tmp_path) -> None:
    texts = pages(rendered["marked"][lang].pdf, tmp_path)
    assert len(texts) > 5
    missing = [i + 1 for i, t in enumerate(texts) if SIMULATED[lang] not in t]
    assert not missing, f"pages without the SIMULATED mark: {missing}"


@pytest.mark.parametrize("lang", LANGS)
def test_edited_mark_on_every_page(rendered, lang, tmp_path) -> None:
    texts = pages(rendered["marked"][lang].pdf, tmp_path)
    missing = [i + 1 for i, t in enumerate(texts) if EDITED[lang] not in t]
    assert not missing, f"pages without the EDITED mark: {missing}"


def test_marks_follow_the_file(files) -> None:
    """Sealed simulated results are marked simulated only; the edited file both."""
    sealed = checked_results(files["marked"].read_bytes(), "marked.xml")
    assert data_marks(sealed) == ("mark-simulated",)
    assert data_marks(checked_results(files["normal"].read_bytes(), "normal.xml")) == ()
    accept_edited(True)
    try:
        edited = checked_results(files["edited"].read_bytes(), "edited.xml")
    finally:
        accept_edited(False)
    assert data_marks(edited) == ("mark-simulated", "mark-edited")


@pytest.mark.parametrize("lang", LANGS)
def test_accepted_defects_are_deviations(rendered, lang, tmp_path) -> None:
    text = " ".join(pages(rendered["marked"][lang].pdf, tmp_path))
    row = MARK_WORDS["accepted-defects"][LANGS.index(lang)]
    deviations = ("Deviations from the procedure", "Отступления от методики")[LANGS.index(lang)]
    assert row in text  # the section in the data-quality chapter
    # Printed literally (escaped), in the certificate's deviations row and the section.
    for w in WARNINGS:
        assert text.count(w) == 2, (w, text.count(w))
    after = text[text.index(deviations) :]
    assert after.index(WARNINGS[0]) < after.index(row)  # the certificate row comes first
    # The warnings are the run's English text: a Russian document says so, in both places.
    verbatim = [
        MARK_WORDS[k][LANGS.index(lang)] for k in ("defects-verbatim", "defects-verbatim-short")
    ]
    if lang == "ru":
        assert all(v and v in text for v in verbatim)
    else:
        assert verbatim == ["", ""]


@pytest.mark.parametrize("lang", LANGS)
def test_normal_results_have_no_marks(rendered, lang, tmp_path) -> None:
    text = " ".join(pages(rendered["normal"][lang].pdf, tmp_path))
    i = LANGS.index(lang)
    for key in MARK_WORDS:
        assert not MARK_WORDS[key][i] or MARK_WORDS[key][i] not in text
    assert "EDITED" not in text
    names = [i18n.word("decision-rule", lang), i18n.word("dcc-scope", lang)]
    assert [n for n, _ in _statements(rendered["normal"][lang].dcc, lang)] == names


@pytest.mark.parametrize("lang", LANGS)
def test_dcc_states_the_marks_and_stays_valid(rendered, lang) -> None:
    marked = rendered["marked"][lang].dcc
    normal = rendered["normal"][lang].dcc
    assert marked is not None and normal is not None
    for dcc in (marked, normal):
        errors = _schema_errors(dcc)
        assert not errors, errors[:5]
    st = _statements(marked, lang)
    i, status = LANGS.index(lang), i18n.word("dcc-data-status", lang)
    assert (status, MARK_WORDS["mark-simulated"][i]) in st
    assert (status, MARK_WORDS["mark-edited"][i]) in st
    devs = [d for n, d in st if n == i18n.word("deviations", lang)]
    assert [d.split(": ", 1)[1] for d in devs] == list(WARNINGS)
    verbatim = MARK_WORDS["defects-verbatim-short"][i]  # a Russian statement says it is English
    assert all((f"({verbatim}): " in d) == bool(verbatim) for d in devs)
