"""ISO/IEC 17025:2017 §7.8.2 and §7.8.4: each item a certificate must state is found
in the PDF's text layer, in English and Russian; an overdue reference is marked."""

from __future__ import annotations

import dataclasses
import subprocess

import pytest
from strapcal.render import i18n
from strapcal.render.protocol.certificate import overdue, references_table
from strapcal.render.protocol.format import Formatter
from strapcal.results.read import load_results
from test_protocol import files, pdf_text, rendered  # noqa: F401 - shared fixtures

LANGS = ["en", "ru"]


@pytest.fixture(scope="module")
def texts(rendered, tmp_path_factory) -> dict[str, str]:  # noqa: F811
    tmp = tmp_path_factory.mktemp("cert-text")
    return {lang: " ".join(pdf_text(rendered[lang].pdf, tmp).split()) for lang in LANGS}


@pytest.fixture(scope="module")
def cert(files):  # noqa: F811
    c = load_results(files["hostile"]).header.certificate
    assert c is not None
    return c


def _has(text: str, *parts: str) -> None:
    for p in parts:
        assert " ".join(p.split()) in text, p


@pytest.mark.parametrize("lang", LANGS)
def test_a_title(texts, lang) -> None:
    _has(texts[lang], i18n.word("certificate", lang))


@pytest.mark.parametrize("lang", LANGS)
def test_b_c_laboratory_and_place(texts, cert, lang) -> None:
    w = i18n.word
    _has(texts[lang], w("laboratory", lang), cert.laboratory.name, cert.laboratory.address)
    _has(texts[lang], cert.laboratory.accreditation, w("test-location", lang), cert.location)


@pytest.mark.parametrize("lang", LANGS)
def test_d_unique_number_and_pages(texts, cert, lang) -> None:
    assert cert.number == "SC-2025-0001-0017"  # SC-{year}-{serial}-{seq:04d}, sequence 17
    _has(texts[lang], i18n.word("certificate-number", lang), cert.number)
    _has(texts[lang], f"{i18n.word('page', lang)} 1 {i18n.word('of', lang)} ")


@pytest.mark.parametrize("lang", LANGS)
def test_e_customer(texts, cert, lang) -> None:
    _has(texts[lang], i18n.word("customer", lang), cert.customer.name, cert.customer.address)


@pytest.mark.parametrize("lang", LANGS)
def test_f_method(texts, files, lang) -> None:  # noqa: F811
    h = load_results(files["hostile"]).header
    _has(texts[lang], i18n.word("procedure", lang), h.service_file.path, h.service_file.sha256)


@pytest.mark.parametrize("lang", LANGS)
def test_g_item(texts, files, lang) -> None:  # noqa: F811
    d = load_results(files["hostile"]).header.device
    _has(texts[lang], i18n.word("unit-under-test", lang), d.type, d.model, d.serial)


@pytest.mark.parametrize("lang", LANGS)
def test_i_j_dates_of_test_and_issue(texts, cert, lang) -> None:
    # the data's date (2025-02-03) wins over the service file's; issue date as stated
    _has(texts[lang], i18n.word("test-dates", lang), "2025-02-03")
    _has(texts[lang], i18n.word("issue-date", lang), cert.issued)
    assert "1970" not in texts[lang]


@pytest.mark.parametrize("lang", LANGS)
def test_l_scope_statement(texts, lang) -> None:
    _has(texts[lang], i18n.word("scope-statement", lang))


@pytest.mark.parametrize("lang", LANGS)
def test_n_deviations(texts, cert, lang) -> None:
    _has(texts[lang], i18n.word("deviations", lang), cert.deviations[0])
    _has(texts[lang], i18n.word("exclusions-deviation", lang))  # the NaN faults


@pytest.mark.parametrize("lang", LANGS)
def test_o_people_and_roles(texts, files, lang) -> None:  # noqa: F811
    p = load_results(files["hostile"]).header.protocol
    _has(texts[lang], i18n.word("people", lang), p.approvers[0].name, p.approvers[0].role)


@pytest.mark.parametrize("lang", LANGS)
def test_7_8_4_environment_uncertainty_traceability(texts, cert, lang) -> None:
    numbers = ["293.6", "294.9", "38.0", "45.0"]  # K and %RH: 20.5…21.8 °C, 38…45 %
    if lang == "ru":
        numbers = [n.replace(".", ",") for n in numbers]  # decimal comma, GOST 8.417
    _has(texts[lang], i18n.word("environment", lang), *numbers)
    _has(texts[lang], i18n.word("coverage", lang), i18n.word("decision-rule", lang))
    _has(texts[lang], i18n.word("references", lang))
    for ref in cert.references:
        _has(texts[lang], ref.name, ref.serial, ref.certificate, ref.due)
    assert i18n.word("ref-overdue", lang) not in texts[lang]


def test_overdue_reference_is_marked(files) -> None:  # noqa: F811
    r = load_results(files["hostile"])
    c = r.header.certificate
    late = dataclasses.replace(c.references[1], due="2025-02-02")
    r = dataclasses.replace(
        r,
        header=dataclasses.replace(
            r.header, certificate=dataclasses.replace(c, references=(c.references[0], late))
        ),
    )
    tab = references_table(r, Formatter(), lambda k: i18n.word(k, "en"))
    assert tab is not None and "OVERDUE at the date of test" in str(tab.rows)
    assert str(tab.rows).count("OVERDUE") == 1
    assert overdue("2025-02-02", "2025-02-03") and not overdue("2025-02-03", "2025-02-03")


def test_attachments_extract_to_the_same_bytes(rendered, files, tmp_path) -> None:  # noqa: F811
    from strapcal.render.dcc.write import dcc_bytes

    (tmp_path / "p.pdf").write_bytes(rendered["en"].pdf)
    subprocess.run(
        ["pdfdetach", "-saveall", "p.pdf"], cwd=tmp_path, check=True, capture_output=True
    )
    assert (tmp_path / "results.xml").read_bytes() == files["hostile"].read_bytes()
    dcc = (tmp_path / "dcc.xml").read_bytes()
    r = load_results(files["hostile"])  # the English protocol attaches an English-first DCC
    r = dataclasses.replace(
        r,
        header=dataclasses.replace(
            r.header, protocol=dataclasses.replace(r.header.protocol, language="en")
        ),
    )
    assert dcc == rendered["en"].dcc == dcc_bytes(r)


@pytest.mark.parametrize("lang", LANGS)
def test_pdf_a_3b(rendered, lang) -> None:  # noqa: F811
    pdf = rendered[lang].pdf
    assert b"<pdfaid:part>3</pdfaid:part>" in pdf and b"<pdfaid:conformance>B<" in pdf
