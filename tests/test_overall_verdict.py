"""The certificate's overall verdict follows the per-parameter decisions (decide) under
the stated rule: any fail ⇒ FAIL, any conditional ⇒ conditional, else PASS; the
results file's stored pass flag is not what the protocol prints."""

from __future__ import annotations

import dataclasses

import pytest
from conftest import EXAMPLES
from strapcal.render import i18n
from strapcal.render.protocol.format import Formatter
from strapcal.render.protocol.verdict import verdict_context
from strapcal.render.typst.escape import markup
from strapcal.results import Results
from strapcal.results.overall import combine, overall_outcome, parameter_outcomes
from strapcal.results.read import load_results


@pytest.fixture(scope="module")
def bib() -> Results:
    return load_results(EXAMPLES / "bib" / "results.xml")


def _with(r: Results, fit: int, par: int, value: float, rule: str = "simple") -> Results:
    """`r` with one parameter's value moved and the certificate's rule set (test input)."""
    fits = list(r.fits)
    pars = list(fits[fit].parameters)
    pars[par] = dataclasses.replace(pars[par], value=value)
    fits[fit] = dataclasses.replace(fits[fit], parameters=tuple(pars))
    c = r.header.certificate
    assert c is not None
    header = dataclasses.replace(r.header, certificate=dataclasses.replace(c, decision_rule=rule))
    return dataclasses.replace(r, fits=tuple(fits), header=header)


def _first_toleranced(r: Results) -> tuple[int, int]:
    o = parameter_outcomes(r)[0]
    return o.fit, o.parameter


@pytest.mark.parametrize(
    ("outcomes", "want"),
    [
        ((), None),  # nothing toleranced: no verdict, never a default pass
        (("pass", "pass"), "pass"),
        (("pass", "conditional-pass"), "conditional-pass"),
        (("conditional-pass", "conditional-fail", "pass"), "conditional-fail"),
        (("conditional-fail", "fail", "conditional-pass"), "fail"),
        (("fail", "pass"), "fail"),
    ],
)
def test_worst_outcome_wins(outcomes, want) -> None:
    assert combine(outcomes) == want


def test_shipped_example_passes(bib) -> None:
    assert all(o.outcome == "pass" for o in parameter_outcomes(bib))
    assert overall_outcome(bib) == "pass"


@pytest.mark.parametrize(
    ("where", "rule", "want"),
    [
        # offset from nominal in units of (tolerance, U): inside, straddling, outside
        ((0.0, 0.0), "simple", "pass"),
        ((1.0, -0.5), "simple", "conditional-pass"),
        ((1.0, 0.5), "simple", "conditional-fail"),
        ((1.0, 3.0), "simple", "fail"),
        ((1.0, -0.5), "guarded", "fail"),  # inside the tolerance, but not by U
        ((1.0, -1.5), "guarded", "pass"),
    ],
)
def test_overall_follows_one_parameter(bib, where, rule, want) -> None:
    i, k = _first_toleranced(bib)
    p = bib.fits[i].parameters[k]
    U = 2 * p.sigma
    assert p.tolerance is not None and p.tolerance > 2 * U
    r = _with(bib, i, k, p.nominal + where[0] * p.tolerance + where[1] * U, rule)
    assert overall_outcome(r) == want
    # the stored flag says PASS for every value inside the tolerance: not what is printed
    ctx = verdict_context(r, Formatter(), lambda key: markup(i18n.word(key, "en")))
    assert ctx["word"] == markup(i18n.word(want, "en"))
    assert ctx["passed"] == want.endswith("pass")
    assert ctx["conditional"] == want.startswith("conditional")
    if want != "pass":
        assert r.fits[i].channel in ctx["verdict_text"]


def test_protocol_source_prints_the_decided_verdict(bib, monkeypatch) -> None:
    import strapcal.render.protocol.context as C
    from strapcal.render.protocol.document import protocol_source

    monkeypatch.setattr(C, "_figures", lambda r, word, w: ([], {}))  # seconds, not looked at

    i, k = _first_toleranced(bib)
    p = bib.fits[i].parameters[k]
    assert p.tolerance is not None
    r = _with(bib, i, k, p.nominal + p.tolerance - p.sigma, "guarded")
    assert r.verdict.passed  # the stored flag (no uncertainty) still says PASS
    for lang in ("en", "ru"):
        source = protocol_source(r, "0" * 64, lang)[0]
        fail = markup(i18n.word("fail", lang))
        assert f"pass-word: [{fail}], fail-word: [{fail}]" in source
        assert "#verdict(false," in source
        assert markup(i18n.word("overall-rule", lang)) in source


def test_no_tolerance_no_verdict() -> None:
    """The hand-held MPU-6050 example declares no tolerance: nothing is decided, and
    neither the protocol nor the demo may print a PASS."""
    r = load_results(EXAMPLES / "mpu6050-handheld" / "results.xml")
    assert parameter_outcomes(r) == ()
    assert overall_outcome(r) is None
    for lang in ("en", "ru"):
        ctx = verdict_context(r, Formatter(), lambda key, lg=lang: markup(i18n.word(key, lg)))
        assert ctx["decided"] is False and ctx["passed"] is False
        assert ctx["word"] == markup(i18n.word("no-verdict", lang))
        assert ctx["word"] != markup(i18n.word("pass", lang))


def test_an_inadequate_channel_is_named_beside_the_verdict(bib, monkeypatch) -> None:
    """A channel the results file marks inadequate (p < 0.001) is named in the verdict
    box and its fit table says NOT adequate with the χ², ν and p; the outcome itself
    stays the rule's. The shipped example's channels all read adequate."""
    import strapcal.render.protocol.context as C
    from strapcal.render.protocol.document import protocol_source

    monkeypatch.setattr(C, "_figures", lambda r, word, w: ([], {}))
    fits = list(bib.fits)
    g2 = next(i for i, f in enumerate(fits) if f.channel == "G2")
    fits[g2] = dataclasses.replace(
        fits[g2], adequacy_chi2=388.5, adequacy_p=1.07e-51, adequate=False
    )
    r = dataclasses.replace(bib, fits=tuple(fits))
    for lang in ("en", "ru"):
        w = lambda key, lg=lang: markup(i18n.word(key, lg))  # noqa: E731
        assert w("inadequate-channels") not in verdict_context(bib, Formatter(), w)["verdict_text"]
        ctx = verdict_context(r, Formatter(), w)
        assert ctx["word"] == markup(i18n.word("pass", lang))
        assert f"{w('inadequate-channels')}: G2." in ctx["verdict_text"]
        source = protocol_source(r, "0" * 64, lang)[0]
        assert source.count(w("model-inadequate")) == 1
        assert source.count(w("model-adequate")) == len(fits) - 1
        decimal = "," if lang == "ru" else "."
        assert f"χ² 388{decimal}5, ν" in source and f"1{decimal}1·10" in source
