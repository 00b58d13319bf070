"""Escaping: hostile strings print literally through Typst and never execute."""

from __future__ import annotations

import datetime as dt
import shutil
import subprocess

import jinja2
import pytest
from strapcal.render.typst.compile import compile_pdf
from strapcal.render.typst.escape import (
    TypstSafe,
    finalize,
    install_filters,
    markup,
    number,
    string,
)

HOSTILE = [
    '#read("secret.txt")',
    "$_*@<\\",
    '#import "lib.typ": *',
    "]",
    "[#panic()]",
    "`raw` ~nbsp~ // comment /* block */",
    "= not a heading",
    "- not a list",
    "+ not an enum",
    "1. not numbered",
    "<label> @ref 'quotes' \"dq\" ... -- ---",
    "Прибор БИНС-3 «Ёлка» №7",
    "μ α β ε ± ° ≤ √ · ⊥",
    "\\u{41} \\ # end",
]
DATE = dt.date(2025, 1, 2)


def _pdftotext(pdf: bytes, tmp_path) -> str:
    path = tmp_path / "out.pdf"
    path.write_bytes(pdf)
    return subprocess.run(
        ["pdftotext", "-raw", str(path), "-"], check=True, capture_output=True, text=True
    ).stdout


@pytest.mark.skipif(shutil.which("pdftotext") is None, reason="poppler-utils not installed")
def test_hostile_strings_print_literally(tmp_path) -> None:
    lines = [f"L{i}: {markup(s)} \\" for i, s in enumerate(HOSTILE)]
    lines += [f"#text({string(s)}) \\" for s in HOSTILE[:4]]
    src = "\n".join(lines) + "\nEND\n"
    pdf = compile_pdf(src, files={"secret.txt": b"TOPSECRET"}, date=DATE)
    text = _pdftotext(pdf, tmp_path)
    assert "TOPSECRET" not in text
    flat = text.replace("\n", " ")
    for s in HOSTILE:
        # pdftotext puts spaces where Typst's justification does: compare tokens
        assert " ".join(s.split()) in " ".join(flat.split()), s
    assert "END" in text


def test_markup_escapes_each_special_character() -> None:
    assert markup("#a") == "\\#a"
    assert markup("a_b*c") == "a\\_b\\*c"
    assert markup("x\ny") == "x\\\ny"
    assert markup("a\r\nb") == "a\\\nb"
    assert markup("Ёж") == "Ёж"
    assert markup("bell\x07") == "bell\ufffd"
    assert isinstance(markup("x"), TypstSafe)


def test_string_literal() -> None:
    assert string('a"b\\c\nd') == '"a\\"b\\\\c\\nd"'
    assert string("Ёж") == '"Ёж"'


@pytest.mark.parametrize(
    "x, digits, expected",
    [
        (1.23456, 4, "1.235"),
        (-0.5, 3, "\u22120.500"),
        (100.0, 3, "100"),
        (1234.5, 3, "1.23·10#super[3]"),
        (-2.5e-5, 2, "\u22122.5·10#super[\u22125]"),
        (0.001, 2, "0.0010"),
        (float("nan"), 3, "\u2014"),
        (float("-inf"), 3, "\u2212∞"),
        (0.0, 3, "0"),
        (-0.0, 4, "0"),  # a fixed or vanishing term: no sign, no digits it does not have
        (-1e-30, 2, "\u22121.0·10#super[\u221230]"),  # tiny but not zero keeps its sign
    ],
)
def test_number(x: float, digits: int, expected: str) -> None:
    assert number(x, digits) == expected


def test_number_rejects_zero_digits() -> None:
    with pytest.raises(ValueError):
        number(1.0, 0)


def test_jinja_finalize_escapes_by_default() -> None:
    env = jinja2.Environment(undefined=jinja2.StrictUndefined)
    install_filters(env)
    tpl = env.from_string("[{{ name }}] {{ x|num(3) }} {{ n }} #f({{ name|tstr }}) {{ m|typst }}")
    out = tpl.render(name='#read("x")', x=0.5, n=3, m="$ alpha $")
    assert out == '[\\#read(\\"x\\")] 0.500 3 #f("#read(\\"x\\")") $ alpha $'


def test_finalize_refuses_none() -> None:
    with pytest.raises(ValueError, match="None"):
        finalize(None)
