"""One symbol table for every renderer: the protocol's and the docs' legend, the tables'
math names, the figures' labels and the budget CLI print the same symbol and unit;
the reference paper is cited in full in the protocol and the docs."""

from __future__ import annotations

import re

import pytest
from conftest import EXAMPLES
from strapcal.render import i18n
from strapcal.render.docs.document import DocsInput, section_sources
from strapcal.render.protocol.cells import math, parameter_name, stand_name
from strapcal.render.protocol.document import protocol_source
from strapcal.render.symbols import ALL_SYMBOLS, BY_KEY, REFERENCE, mathtext, symbol_text
from strapcal.render.typst.escape import markup
from strapcal.results import STAND_PARAMETERS, Results
from strapcal.results.read import load_results

LANGS = ["en", "ru"]


@pytest.fixture(scope="module")
def bib() -> Results:
    return load_results(EXAMPLES / "bib" / "results.xml")


@pytest.fixture(autouse=True)
def _no_figures(monkeypatch) -> None:
    """The figures take seconds and are not what these tests look at."""
    import strapcal.render.protocol.context as C

    monkeypatch.setattr(C, "_figures", lambda r, word, w: ([], {}))


def test_every_results_name_has_one_symbol() -> None:
    names = set(STAND_PARAMETERS)
    for ex in ("bib", "bdus-d", "bdus-v"):
        r = load_results(EXAMPLES / ex / "results.xml")
        names |= {p.name for fit in r.fits for p in fit.parameters}
    missing = sorted(n for n in names if n not in BY_KEY)
    assert not missing
    for n in names:
        # the tables and the figures print the symbol of the one table
        name = stand_name(n) if n in STAND_PARAMETERS else parameter_name(n)
        assert name == math(BY_KEY[n].typst)
        assert mathtext(n) == BY_KEY[n].mathtext and "_" not in symbol_text(n)


def test_every_symbol_has_a_meaning_in_both_languages() -> None:
    for s in ALL_SYMBOLS:
        en, ru = i18n.word(f"sym:{s.key}", "en"), i18n.word(f"sym:{s.key}", "ru")
        assert en and re.search("[а-яё]", ru), s.key
        assert "_" not in en + ru, s.key  # no raw underscore in a printed meaning


@pytest.mark.parametrize("lang", LANGS)
def test_protocol_prints_the_legend_and_the_reference(bib, lang) -> None:
    source = protocol_source(bib, "0" * 64, lang)[0]
    assert markup(i18n.word("legend", lang)) in source
    for key in ("psi_i", "chi", "rate", "mu", "beta"):
        assert markup(i18n.word(f"sym:{key}", lang)) in source, key
    assert markup(REFERENCE[1 if lang == "ru" else 0]) in source
    assert "145" in REFERENCE[0] and "Ilyushin" in REFERENCE[0] and "Илюшин" in REFERENCE[1]


@pytest.mark.parametrize("lang", LANGS)
def test_docs_print_the_legend_and_the_reference(bib, lang) -> None:
    model = section_sources(DocsInput(bib, None), lang, None)["model.typ"]
    assert markup(REFERENCE[1 if lang == "ru" else 0]) in model
    assert markup(i18n.word("sym:psi_m", lang)) in model


def test_budget_cli_prints_symbols_and_display_units(monkeypatch) -> None:
    import math as m

    import strapcal.analysis.nuisance_plan as NP
    import strapcal.analysis.stand_requirements as SR
    from strapcal.cli.budget import budget_tables
    from strapcal.results import StandRequirement
    from strapcal.service.loader import load_service_file

    # The budget's numbers are tested elsewhere (test_stand_requirements); here only
    # how they print: stand-ins of the right type keep this test fast.
    reqs = [StandRequirement(n, 2e-5, 1e-5, "G1", "beta") for n in STAND_PARAMETERS]
    tols = [SR.ToleranceBudget("G1", "beta", "1", 0.01, 1e-6, 2e-6, 3e-6, 0.001)]
    monkeypatch.setattr(SR, "nominal_analyses", lambda service: [])
    monkeypatch.setattr(SR, "stand_requirements", lambda service, a, declared=None: reqs)
    monkeypatch.setattr(SR, "tolerance_budget", lambda service, a: tols)
    # the CLI's budget goes through the joint-fit view, which imports it by name
    monkeypatch.setattr(NP, "tolerance_budget", lambda service, a: tols)
    req, tol = budget_tables(load_service_file(str(EXAMPLES / "bdus-v" / "service.xml")))
    by_name = {r[0]: r for r in req}
    arcsec = 180 / m.pi * 3600
    assert by_name["psi_m"][1:4] == ["ψM", "″", f"{1e-5 * arcsec:.4g}"]  # as §2.1
    assert by_name["rate"][1:4] == ["Ωc", "ppm", "10"]  # relative, never °/h
    assert by_name["earth_rate"][2] == "°/h" and by_name["g"][2] == "m/s²"
    assert req[0][-1] == "G1 β"
    assert tol[0][2:5] == ["β", "ppm", "1e+04"]
