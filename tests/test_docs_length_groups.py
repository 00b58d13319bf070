"""The documentation's channel parameters show each channel's bias length groups: the
protocol's budget table, one channel at a time, every number traced to its results path;
a results file without groups renders as before."""

from __future__ import annotations

import dataclasses
import subprocess

import pytest
from conftest import EXAMPLES
from strapcal.render import i18n
from strapcal.render.docs.document import DocsInput, section_sources, write_docs
from strapcal.render.protocol.budget_groups import length_groups_table
from strapcal.render.protocol.format import Formatter, format_again, resolve
from strapcal.render.typst.escape import markup
from strapcal.results import Results
from strapcal.results.read import load_results


def _w(lang: str):
    return lambda key: markup(i18n.word(key, lang))


def _formatter(lang: str) -> Formatter:
    return Formatter(decimal="," if lang == "ru" else ".")


@pytest.fixture(scope="module")
def bdus_d() -> Results:
    return load_results(EXAMPLES / "bdus-d" / "results.xml")


def _none(r: Results) -> Results:
    fits = tuple(dataclasses.replace(c, bias_length_groups=None) for c in r.fits)
    return dataclasses.replace(r, fits=fits)


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_one_channel_table_traces_every_number(bdus_d: Results, lang: str) -> None:
    grouped = [i for i, c in enumerate(bdus_d.fits) if c.bias_length_groups]
    assert grouped, "bdus-d's gyros use length groups"
    whole = length_groups_table(bdus_d, _formatter(lang), _w(lang))
    for i, fit in enumerate(bdus_d.fits):
        f = _formatter(lang)
        table = length_groups_table(bdus_d, f, _w(lang), channel=i)
        if i not in grouped:
            assert table is None and f.numbers == []
            continue
        assert table is not None
        assert str(_w(lang)("channel")) not in table.typst  # its heading names the channel
        assert str(_w(lang)("group-positions")) in table.typst
        # shortest, positions, σ used, σ data per group, longest where it differs (a
        # pooled group, strapcal.analysis.bias_pooling), ν where finite
        finite = sum(1 for g in fit.bias_length_groups if g.dof != float("inf"))
        spans = sum(1 for g in fit.bias_length_groups if g.longest != g.shortest)
        assert len(f.numbers) == 4 * len(fit.bias_length_groups) + spans + finite
        for n in f.numbers:
            assert n.source.startswith(f"fits[{i}].bias_length_groups[")
            assert float(resolve(bdus_d, n.source)) == n.value
            assert format_again(n, n.value) == n.text
            assert n.text in table.typst
    assert whole is not None and str(_w(lang)("channel")) in whole.typst
    assert length_groups_table(_none(bdus_d), _formatter(lang), _w(lang), channel=2) is None


def test_lengths_print_without_trailing_zeros() -> None:
    """A position length prints as "3", "10", "10.24", never "3.000" (and 99.999 s, at
    four digits 100.0, as "100")."""
    cases = {3.0: "3", 10.0: "10", 72.0: "72", 10.24: "10.24", 0.5: "0.5", 99.999: "100"}
    cases |= {120.0: "120", 12345.0: "12345", 10.123456: "10.12"}
    from strapcal.render.protocol.budget_groups import _seconds

    for value, text in cases.items():
        f = Formatter()
        assert _seconds(f, value, "x") == text
        assert format_again(f.numbers[0], value) == text


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_docs_parameters_show_the_groups_under_their_channel(bdus_d: Results, lang) -> None:
    title = str(markup(i18n.word("bias-length-groups", lang)))
    note = str(markup(i18n.word("bias-length-groups-note", lang)))
    text = section_sources(DocsInput(bdus_d, None), lang, None)["parameters.typ"]
    assert text.count(note) == 1  # the rule once, at the section's head
    parts = text.split("== ")[1:]  # one part per channel heading
    assert len(parts) == len(bdus_d.fits)
    for i, (fit, part) in enumerate(zip(bdus_d.fits, parts, strict=True)):
        assert part.startswith(f"{i18n.word('channel', lang)} {fit.channel} ")
        table = length_groups_table(bdus_d, _formatter(lang), _w(lang), channel=i)
        if table is None:
            assert title not in part
        else:
            assert part.count(title) == 1 and table.typst in part
    # without groups: the same text less the note and each channel's table block
    bare = section_sources(DocsInput(_none(bdus_d), None), lang, None)["parameters.typ"]
    less = text.replace(f'\n  #text(style: "italic")[{title}. {note}]\n', "")
    for i in range(len(bdus_d.fits)):
        table = length_groups_table(bdus_d, _formatter(lang), _w(lang), channel=i)
        if table is not None:
            block = f'  #v(0.4em)\n  #block(sticky: true, text(style: "italic")[{title}])\n'
            less = less.replace(block + f"  {table.typst}\n", "", 1)
    assert title not in bare and less == bare


def test_docs_pdf_prints_the_groups(bdus_d: Results, tmp_path) -> None:
    write_docs(EXAMPLES / "bdus-d" / "results.xml", tmp_path / "d", "en")
    text = subprocess.run(
        ["pdftotext", "-layout", str(tmp_path / "d" / "docs.pdf"), "-"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    assert text.count("Bias instability by position length") == 1 + sum(
        1 for c in bdus_d.fits if c.bias_length_groups
    )
    f = Formatter()
    for i in range(len(bdus_d.fits)):
        length_groups_table(bdus_d, f, _w("en"), channel=i)
    for n in f.numbers:
        assert n.text in text
