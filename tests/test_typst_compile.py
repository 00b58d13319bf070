"""compile_pdf: deterministic bytes, font and glyph checks, the layout library in ru and en."""

from __future__ import annotations

import datetime as dt
import shutil
import subprocess

import pytest
from strapcal.errors import StrapcalError
from strapcal.render import i18n
from strapcal.render.typst.compile import (
    compile_pdf,
    library_source,
    missing_glyphs,
    signature_boxes,
    string_list,
)
from strapcal.render.typst.escape import markup, string

DATE = dt.date(2025, 3, 4)
needs_poppler = pytest.mark.skipif(
    shutil.which("pdftotext") is None, reason="poppler-utils missing"
)


def demo_document(lang: str, rows: int = 70) -> str:
    """A protocol-like document that uses every function of lib.typ."""
    w = i18n.words(lang)
    m = {k: markup(v) for k, v in w.items()}
    table_rows = ", ".join(f"([A{i}], [{i * 0.25:.2f}], [1.000])" for i in range(rows))
    hash_ = "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855" * 2
    return f"""#import "lib.typ": *
#show: protocol.with(title: [{m["protocol-title"]}], device-type: [БИНС-3 / BINS-3],
  serial: [{markup("SN-0042")}], {i18n.lib_words(lang)})
#title-block([{m["protocol-title"]}], subtitle: [{m["device"]}],
  fields: (([{m["device-type"]}], [BINS-3]), ([{m["serial"]}], [SN\\-0042]),
           ([lib], [#strapcal-lib-version])))
#section([{m["conditions"]}])[
  #kv-table((([{m["latitude"]}], [55.75°]), ([{m["gravity"]}], [9.8156 m/s#super[2]])))
]
#section([{m["coefficients"]}])[
  #data-table(([{m["channel"]}], [$mu$], [$beta$]), ({table_rows},), align: (left, right, right))
]
#verdict(true, [ok], pass-word: [{m["pass"]}], fail-word: [{m["fail"]}])
#verdict(false, [bad], pass-word: [{m["pass"]}], fail-word: [{m["fail"]}])
#section([{m["figures"]}])[#svg-figure("fig.svg", caption: [{m["fig-noise"]}], width: 40%)]
#section([{m["traceability"]}])[#mono({string(hash_)})]
#approval-block(((role: [{m["engineer"]}], name: [Иванов И. И.], date: [2025-03-04]),
  (role: [{m["qa"]}], name: [Petrov P.], date: [2025-03-05])),
  role-word: [{m["role"]}], name-word: [{m["name"]}], signature-word: [{m["signature"]}],
  date-word: [{m["date"]}])
"""


SVG = (
    b'<svg xmlns="http://www.w3.org/2000/svg" width="100" height="50">'
    b'<rect width="100" height="50" fill="#36c"/></svg>'
)


def _pages_text(pdf: bytes, tmp_path) -> list[str]:
    path = tmp_path / "doc.pdf"
    path.write_bytes(pdf)
    out = subprocess.run(
        ["pdftotext", "-layout", str(path), "-"], check=True, capture_output=True, text=True
    ).stdout
    return [p for p in out.split("\f") if p.strip()]


def test_same_input_same_bytes() -> None:
    src = demo_document("en", rows=5)
    a = compile_pdf(src, files={"fig.svg": SVG}, date=DATE)
    b = compile_pdf(src, files={"fig.svg": SVG}, date=DATE)
    assert a == b
    assert a != compile_pdf(src, files={"fig.svg": SVG}, date=dt.date(2025, 3, 5))


def test_date_from_source_date_epoch(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1741046400")  # 2025-03-04 00:00 UTC
    assert compile_pdf("x") == compile_pdf("x", date=DATE)
    monkeypatch.delenv("SOURCE_DATE_EPOCH")
    with pytest.raises(StrapcalError, match="SOURCE_DATE_EPOCH"):
        compile_pdf("x")


def test_missing_glyph_is_refused() -> None:
    assert missing_glyphs(compile_pdf("Ёж", date=DATE)) == 0
    with pytest.raises(StrapcalError, match="glyph"):
        compile_pdf("中文", date=DATE)


def test_unknown_font_is_refused_even_when_not_strict() -> None:
    with pytest.raises(StrapcalError, match="unknown font"):
        compile_pdf('#text(font: "No Such Font")[x]', date=DATE, strict=False)


def test_typst_error_names_the_problem() -> None:
    with pytest.raises(StrapcalError, match="typst error"):
        compile_pdf("#let x = ", date=DATE)


def test_data_table_rejects_ragged_rows() -> None:
    src = '#import "lib.typ": *\n#data-table(([a], [b]), (([1], [2]), ([3],)))'
    with pytest.raises(StrapcalError, match="row 2 has 1 cells"):
        compile_pdf(src, date=DATE)


def test_files_may_not_escape_the_root() -> None:
    with pytest.raises(StrapcalError, match="escapes"):
        compile_pdf("x", files={"../evil.typ": b"x"}, date=DATE)


def test_library_has_a_version() -> None:
    assert b'#let strapcal-lib-version = "1.0"' in library_source()


def test_string_list() -> None:
    assert string_list(["a", 'b"']) == '("a", "b\\"", )'


@needs_poppler
@pytest.mark.parametrize("lang, page_word, of_word", [("en", "Page", "of"), ("ru", "Стр.", "из")])
def test_layout_library_in_both_languages(
    lang: str, page_word: str, of_word: str, tmp_path
) -> None:
    pdf = compile_pdf(demo_document(lang), files={"fig.svg": SVG}, date=DATE)
    pages = _pages_text(pdf, tmp_path)
    assert len(pages) >= 2, "the 70-row table must break across pages"
    for i, page in enumerate(pages, start=1):
        assert "SN-0042" in page and "БИНС-3" in page  # header on every page
        assert f"{page_word} {i} {of_word} {len(pages)}" in page  # footer on every page
    assert i18n.word("channel", lang) in pages[1]  # repeated table header
    words = i18n.words(lang)
    text = "".join(pages)
    assert words["pass"] in text and words["fail"] in text and "Иванов" in text


def test_signature_boxes_lie_on_the_page() -> None:
    boxes = signature_boxes(demo_document("ru", rows=5), files={"fig.svg": SVG}, date=DATE)
    assert [b.index for b in boxes] == [0, 1]
    for b in boxes:
        x1, y1, x2, y2 = b.box
        assert 0 < x1 < x2 < 595.3 and 0 < y1 < y2 < 841.9
        assert y2 - y1 == pytest.approx(14 / 25.4 * 72)
    assert boxes[0].box[1] > boxes[1].box[3]  # the second row is below the first
