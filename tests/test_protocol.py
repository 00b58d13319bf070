"""The calibration protocol: every printed number traces to the results file,
hostile strings print literally, same results → same bytes, both languages.

One results file per session (the bib example, simulated with NaN faults so the
quality table has exclusions), extended with hostile device and operator names
and the pipeline's error budget (a synthetic one, test input, if it has none),
rendered once per language per module.
"""

from __future__ import annotations

import dataclasses
import re
import subprocess
from pathlib import Path

import pytest
from strapcal.analysis.pipeline import calibrate
from strapcal.cli.demo import example_file
from strapcal.cli.faults import parse_faults
from strapcal.readers import read_data
from strapcal.render import i18n
from strapcal.render.protocol.document import Rendered, protocol_date, render_protocol
from strapcal.render.protocol.format import format_again, plain, resolve
from strapcal.render.protocol.sign import protocol_marks
from strapcal.render.typst.compile import missing_glyphs
from strapcal.results import (
    STAND_PARAMETERS,
    Budget,
    BudgetEntry,
    ParameterErrors,
    Results,
    StandRequirement,
)
from strapcal.results.read import load_results
from strapcal.results.write import write_results
from strapcal.service.loader import load_service_file
from strapcal.simulate.files import simulate
from strapcal.simulate.truth import load_truth

HOSTILE_TYPE = '#read("x")'
HOSTILE_OPERATOR = "$_*@<\\`"


def _budget(r: Results) -> Budget:
    """A synthetic budget with values of plausible size, derived from the fit (test input)."""
    entries = []
    for fit in r.fits:
        for res in fit.residuals:
            stand = tuple(res.rms * (j + 1) / 10 for j in range(len(STAND_PARAMETERS)))
            chan = tuple(res.rms * (j + 1) / 20 for j in range(7))
            total = (sum(x * x for x in stand + chan) + fit.noise_sigma**2) ** 0.5
            entries.append(
                BudgetEntry(
                    res.position,
                    fit.channel,
                    sum(stand),
                    stand,
                    sum(chan),
                    chan,
                    fit.noise_sigma,
                    total,
                )
            )
    params = tuple(
        ParameterErrors(
            fit.channel,
            p.name,
            p.unit,
            p.sigma,
            2 * p.sigma,
            3 * p.sigma,
            None if k % 2 else 4 * p.sigma,
            1.1 * p.sigma,
        )
        for fit in r.fits
        for k, p in enumerate(fit.parameters)
    )
    reqs = tuple(
        StandRequirement(
            name,
            getattr(r.header.stand.accuracy, name) * 3 + 1e-9,
            getattr(r.header.stand.accuracy, name),
            r.fits[0].channel,
            "beta",
        )
        for name in STAND_PARAMETERS
    )
    return Budget(tuple(entries), params, reqs, monte_carlo_runs=200, monte_carlo_seed=7)


def results_files(base: Path) -> dict[str, Path]:
    """Results files shared by the protocol, docs and CLI tests (made once per session)."""
    out = {
        "hostile": base / "hostile.xml",
        "plain": base / "plain.xml",
        "service": Path(str(example_file("bib", "service.xml"))),
    }
    if out["hostile"].exists():
        return out
    sf = load_service_file(str(out["service"]))
    # Accept the injected NaNs (the bib service file allows 0.1 %): they are what
    # the quality table must list.
    limits = dataclasses.replace(sf.interface.quality, max_nonfinite_fraction=0.05)
    sf = dataclasses.replace(sf, interface=dataclasses.replace(sf.interface, quality=limits))
    truth = load_truth(str(example_file("bib", "truth.xml")), sf)
    simulate(sf, truth, base / "data", 3, parse_faults(["nan=2"], 3))
    r = calibrate(sf, read_data(sf, str(base / "data")), True)
    write_results(dataclasses.replace(r, budget=None), out["plain"])
    h = r.header
    header = dataclasses.replace(
        h,
        device=dataclasses.replace(h.device, type=HOSTILE_TYPE, model="M<1>_[2]"),
        protocol=dataclasses.replace(h.protocol, operator=HOSTILE_OPERATOR),
        test_date="2025-02-03",
    )
    budget = r.budget if r.budget is not None and r.budget.entries else _budget(r)
    write_results(dataclasses.replace(r, header=header, budget=budget), out["hostile"])
    return out


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    base = tmp_path_factory.getbasetemp() / "protocol-results"
    base.mkdir(exist_ok=True)
    return results_files(base)


_RENDERED: dict[str, dict[str, Rendered]] = {}  # shared with test_certificate: render once


@pytest.fixture(scope="module")
def rendered(files: dict[str, Path]) -> dict[str, Rendered]:
    if "hostile" not in _RENDERED:
        _RENDERED["hostile"] = {
            lang: render_protocol(files["hostile"], lang) for lang in ("en", "ru")
        }
    return _RENDERED["hostile"]


def pdf_text(pdf: bytes, tmp: Path) -> str:
    path = tmp / "p.pdf"
    path.write_bytes(pdf)
    text = subprocess.run(
        ["pdftotext", str(path), "-"], capture_output=True, text=True, check=True
    ).stdout
    return text.replace("\u200b", "")


_NUMBER = re.compile(r"(?<![\w.,·])[−-]?\d+(?:[.,]\d+)?(?:·10[−-]?\d+)?(?![\w])")  # ru: comma


def _tokens(text: str) -> list[str]:
    return [
        m.group(0).replace("-", "−") if m.group(0).startswith("-") else m.group(0)
        for m in _NUMBER.finditer(text)
    ]


def _layout_lines(text: str, lang: str) -> str:
    """The text without page furniture: footers, figure captions, heading numbers."""
    page, of = i18n.word("page", lang), i18n.word("of", lang)
    fig = "Figure" if lang == "en" else r"Рис\."
    keep = []
    for line in text.splitlines():
        if re.fullmatch(rf"{re.escape(page)} \d+ {re.escape(of)} \d+", line.strip()):
            continue
        line = re.sub(rf"^{fig} \d+[:.]", "", line)
        line = re.sub(r"^\d+(\.\d+)*\.\s", "", line)  # numbered headings "3.2. "
        keep.append(line)
    return "\n".join(keep)


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_every_number_in_the_text_was_formatted_from_results(rendered, lang, tmp_path) -> None:
    rnd = rendered[lang]
    text = _layout_lines(pdf_text(rnd.pdf, tmp_path), lang)
    allowed = rnd.formatter.printed()
    for source in [t.text for t in rnd.formatter.texts] + list(i18n.words(lang).values()):
        allowed.update(_tokens(source))
    stray = sorted({t for t in _tokens(text) if t not in allowed})
    assert not stray, f"numbers printed without the formatter: {stray[:20]}"
    assert len(rnd.formatter.numbers) > 500


def test_every_formatted_value_is_its_results_field(rendered, files) -> None:
    r = load_results(files["hostile"])
    for f in rendered["en"].formatter.numbers:
        value = float(resolve(r, f.source))
        assert value == f.value, f.source
        assert format_again(f, value) == f.text, f.source
    for t in rendered["en"].formatter.texts:
        if not t.source.startswith(("sha256", "code file", "SOURCE_DATE_EPOCH")):
            value = resolve(r, t.source)
            if t.source.startswith("header.raw_files"):  # the annex prints 16 hex digits
                value = value[: len(t.text)]
            assert value == t.text, t.source


def test_hostile_strings_print_literally(rendered, tmp_path) -> None:
    text = pdf_text(rendered["en"].pdf, tmp_path)
    assert HOSTILE_TYPE in text and HOSTILE_OPERATOR in text and "M<1>_[2]" in text
    assert "#read(" not in rendered["en"].source.replace("\\#read(", "")


def test_same_results_same_bytes(rendered, files) -> None:
    assert render_protocol(files["hostile"], "en").pdf == rendered["en"].pdf


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_no_missing_glyph_and_words_of_the_language(rendered, lang, tmp_path) -> None:
    assert missing_glyphs(rendered[lang].pdf) == 0
    text = pdf_text(rendered[lang].pdf, tmp_path)
    for key in ("protocol-title", "traceability", "approval", "stand-requirements"):
        assert i18n.word(key, lang) in text


def test_sections_from_the_data(rendered, files, tmp_path) -> None:
    text = pdf_text(rendered["en"].pdf, tmp_path)
    r = load_results(files["hostile"])
    used = r.canonical.usage[0]
    assert f"positions used: {used.used} of {used.total}" in text
    assert "Positions with exclusions" in text  # the NaN faults
    assert "2025-02-03" in text and "date not recorded" not in text
    assert r.header.raw_files[5].sha256[:16] in text and r.header.service_file.sha256 in text
    names = {name for name in rendered["en"].files}
    assert {
        "fig-budget-gyro.svg",
        "fig-contributions-gyro.svg",
        "fig-noise-gyro.svg",
        "fig-residuals-accelerometer.svg",
    } <= names


def test_absent_budget_is_a_note(files, tmp_path) -> None:
    rnd = render_protocol(files["plain"], "en")
    text = pdf_text(rnd.pdf, tmp_path)
    assert "no error budget: section left out" in text
    assert not any(name.startswith("fig-budget") for name in rnd.files)
    path = tmp_path / "p.pdf"
    marks = protocol_marks(path)
    assert marks.date is not None and len(marks.boxes) == 2 and marks.signatures == 0


def _undated(r: Results) -> Results:
    h = dataclasses.replace(r.header, test_date=None, certificate=None)
    return dataclasses.replace(r, header=h)


def test_protocol_date_rules(files, monkeypatch) -> None:
    r = load_results(files["plain"])
    # the service file's <test> element when the data has no date
    d = protocol_date(r)
    assert d.recorded and d.source == "header.certificate.test_start"
    assert d.text == "2025-02-03 … 2025-02-04"
    # the data's date wins
    dated = dataclasses.replace(
        r, header=dataclasses.replace(r.header, test_date="2024-05-06 10:00")
    )
    assert protocol_date(dated).text == "2024-05-06 10:00"
    # neither: no date at all, SOURCE_DATE_EPOCH is not a date of test
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")
    d = protocol_date(_undated(r))
    assert not d.recorded and d.when is None


def test_undated_protocol_is_a_marked_draft(files, tmp_path, monkeypatch) -> None:
    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    path = tmp_path / "undated.xml"
    write_results(_undated(load_results(files["plain"])), path)
    rnd = render_protocol(path, "en")
    text = " ".join(pdf_text(rnd.pdf, tmp_path).split())
    assert "DRAFT — no date of test is known" in text and "1970" not in text
    assert "this is a protocol, not a certificate" in text
    (tmp_path / "u.pdf").write_bytes(rnd.pdf)
    info = subprocess.run(["pdfinfo", str(tmp_path / "u.pdf")], capture_output=True, text=True)
    assert "CreationDate" not in info.stdout
    assert protocol_marks(tmp_path / "u.pdf").date is None


def test_plain_matches_number_rendering() -> None:
    from strapcal.render.typst.escape import number

    assert plain(number(-1.23456e-5)) == "−1.235·10−5"
    assert plain(number(12.5)) == "12.50"
