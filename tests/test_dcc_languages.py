"""Every text of the DCC is in every language it declares (dcc:usedLangCodeISO639_1), the
mandatory one included: one dcc:content lang="…" per language, in the declared order; a
string the service file or the data gives (a name, an address) is written once, as
given. Checked on each example's DCC as an English and as a Russian certificate, with
and without bias length groups (which decide whether the second language is declared);
a Russian text is Russian (words of the i18n table, written out here), and the numbers do
not depend on the language."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import pytest
import xmlschema
from conftest import EXAMPLES, ROOT
from lxml import etree
from strapcal.cli.demo import example_file
from strapcal.render.dcc.write import DCC, SI, dcc_bytes
from strapcal.results.read import load_results
from strapcal.service.loader import load_service_file

SCHEMA = ROOT.parent / "shared" / "dcc" / "dcc.xsd"
NS = {"dcc": DCC, "si": SI}
CYRILLIC = re.compile("[а-яА-ЯёЁ]")
LATIN = re.compile("[A-Za-z]{2,}")
# Latin words a Russian text may hold: references' codes, a subscript (t_95.45(ν_eff)), a
# citation's URL
CODES = {"ILAC", "GUM", "EA", "SHA", "eff", "URL"}
ADDRESS = re.compile(r"https?://\S+")
_EXAMPLES = ("bib", "bdus-d", "bdus-v")
# the examples whose results record bias length groups (the others have one σ per channel)
_GROUPED = [
    x
    for x in _EXAMPLES
    if any(f.bias_length_groups for f in load_results(EXAMPLES / x / "results.xml").fits)
]
# (example, certificate language, with the bias length groups)
CASES = [
    (x, lang, g)
    for x in _EXAMPLES
    for lang in ("en", "ru")
    for g in ((1, 0) if x in _GROUPED else (0,))
]


@pytest.fixture(scope="module")
def schema() -> xmlschema.XMLSchema:
    if not SCHEMA.is_file():
        pytest.skip(f"DCC schema not found at {SCHEMA}")
    return xmlschema.XMLSchema(str(SCHEMA), allow="local")  # local files only, no network


def _results(example: str, lang: str, groups: int):
    """The example's results with its service file's certificate, in `lang`, with or
    without its bias length groups."""
    r = load_results(Path(str(EXAMPLES / example / "results.xml")))
    s = load_service_file(str(example_file(example, "service.xml")))
    protocol = dataclasses.replace(r.header.protocol, language=lang)
    header = dataclasses.replace(r.header, certificate=s.certificate, protocol=protocol)
    r = dataclasses.replace(r, header=header)
    if not groups:
        fits = tuple(dataclasses.replace(f, bias_length_groups=None) for f in r.fits)
        r = dataclasses.replace(r, fits=fits)
    return r


def _given(r) -> set[str]:
    """Every string the DCC may write untranslated: the service file's and the data's."""
    h, c = r.header, r.header.certificate
    out = {"strapcal", "—", f"{h.device.type} {h.device.model}".strip(), h.protocol.operator}
    out |= {a.name for a in h.protocol.approvers}
    for party in (c.laboratory, c.customer):
        out |= {party.name, party.address or "—"}
    out |= {f"{ref.role}: {ref.name}" for ref in c.references}
    out |= {p.name for fit in r.fits for p in fit.parameters}
    return out


def _codes(r) -> list[str]:
    """Identifiers the DCC's texts quote as given: the procedure's file and digest, the
    references' certificates."""
    h = r.header
    return [h.service_file.path, h.service_file.sha256] + [
        ref.certificate for ref in h.certificate.references
    ]


def _untranslated(text: str, codes: list[str]) -> set[str]:
    """The Latin words of a Russian `text` that are not a code it may quote."""
    for code in codes:
        text = text.replace(code, "")
    return set(LATIN.findall(ADDRESS.sub("", text))) - CODES


def _texts(root: etree._Element) -> list[etree._Element]:
    """Every element holding dcc:content children (a dcc:textType / richContentType)."""
    parents = [c.getparent() for c in root.iter(f"{{{DCC}}}content")]
    return list(dict.fromkeys(parents))  # document order, each once


@pytest.mark.parametrize(("example", "lang", "groups"), CASES)
def test_every_text_in_every_declared_language(schema, example, lang, groups) -> None:
    r = _results(example, lang, groups)
    assert any(f.bias_length_groups for f in r.fits) == bool(groups)  # two cases, not one
    root = etree.fromstring(dcc_bytes(r))
    errors = [f"{e.path}: {e.reason}" for e in schema.iter_errors(root)]
    assert not errors, errors[:5]
    core = root.find("dcc:administrativeData/dcc:coreData", NS)
    used = [x.text for x in core.findall("dcc:usedLangCodeISO639_1", NS)]
    mandatory = core.findtext("dcc:mandatoryLangCodeISO639_1", namespaces=NS)
    # the rule: both languages, the certificate's first, with or without groups
    assert used == [lang, {"en": "ru", "ru": "en"}[lang]]
    assert mandatory == lang == used[0]
    given, codes, translated = _given(r), _codes(r), 0
    for text in _texts(root):
        contents = text.findall("dcc:content", NS)
        langs = [c.get("lang") for c in contents]
        where = etree.QName(text.getparent()).localname + "/" + etree.QName(text).localname
        if langs == [None]:  # as given: only a string of the service file or the data
            assert contents[0].text in given, (where, contents[0].text)
            continue
        translated += 1
        assert langs == used, (where, langs)
        for c in contents:
            assert c.text and c.text.strip(), where
            # a Russian text has Russian words; an English one none
            assert bool(CYRILLIC.search(c.text)) == (c.get("lang") == "ru"), (where, c.text)
            if c.get("lang") == "ru":
                assert not _untranslated(c.text, codes), (where, c.text)
        if len(used) == 2:  # two languages: two different texts (ν, k … aside, words)
            assert contents[0].text != contents[1].text, (where, contents[0].text)
    assert translated > 10 * len(r.fits)


def test_a_russian_dcc_speaks_russian() -> None:
    """Known words of the i18n table (written out, not taken from the code) in the
    Russian DCC of bib (its own language), one per kind of text."""
    r = _results("bib", "ru", 0)
    root = etree.fromstring(dcc_bytes(r))
    ru = "dcc:content[@lang='ru']"
    admin = root.find("dcc:administrativeData", NS)
    names = [x.text for x in admin.findall(f".//dcc:identification/dcc:name/{ru}", NS)]
    assert names == ["Заводской номер", "Идентификатор прибора"]
    statement = admin.find("dcc:statements/dcc:statement", NS)
    assert statement.findtext(f"dcc:name/{ru}", namespaces=NS) == "Правило принятия решения"
    assert statement.findtext(f"dcc:declaration/{ru}", namespaces=NS).startswith(
        "простое принятие (ILAC-G8:09/2019, 4.2.1): СООТВЕТСТВУЕТ, если"
    )
    mr = root.find("dcc:measurementResults/dcc:measurementResult", NS)
    assert mr.findtext(f"dcc:name/{ru}", namespaces=NS) == "Канал A1 (акселерометр)"
    condition = mr.findtext(
        f"dcc:influenceConditions/dcc:influenceCondition/dcc:name/{ru}", namespaces=NS
    )
    assert condition == "Температура воздуха, наименьшая"
    result = mr.find("dcc:results/dcc:result", NS)
    assert result.findtext(f"dcc:description/{ru}", namespaces=NS) == "μ: нулевой сигнал канала"
    md = result.find(".//dcc:measurementMetaData/dcc:metaData", NS)
    assert md.findtext(f"dcc:name/{ru}", namespaces=NS) == "Заключение"
    assert md.findtext(f"dcc:declaration/{ru}", namespaces=NS).startswith(
        "номинал -15,0, допуск на"
    )
    assert md.findtext(f"dcc:declaration/{ru}", namespaces=NS).endswith(" м/с²")
    status = [
        s.findtext(f"dcc:name/{ru}", namespaces=NS) for s in admin.iterfind(".//dcc:statement", NS)
    ]
    assert "Статус данных" in status  # bib's data are simulated
    assert "Область действия результатов" in status
    assert (
        mr.findtext(f"dcc:usedMethods/dcc:usedMethod/dcc:name/{ru}", namespaces=NS) == "Регрессия"
    )
    assert root.find(".//dcc:respPerson/dcc:role", NS).text == "Инженер по калибровке"


@pytest.mark.parametrize("example", ["bib", "bdus-d"])
def test_the_numbers_do_not_depend_on_the_language(example) -> None:
    """The D-SI data (every si: element) and the conformity of the English and the Russian
    DCC of the same results are the same, element for element."""

    def data(lang: str) -> list[tuple[str, str | None]]:
        root = etree.fromstring(dcc_bytes(_results(example, lang, 1)))
        found = [e for e in root.iter() if etree.QName(e).namespace == SI]
        found += root.findall(".//dcc:conformity", NS)
        return [(etree.QName(e).localname, e.text) for e in found]

    en = data("en")
    assert len(en) > 100 and en == data("ru")


@pytest.mark.parametrize("lang", ["en", "ru"])
def test_the_attached_dcc_is_in_the_protocols_language_first(lang) -> None:
    """`strapcal protocol --lang` sets the attached DCC's mandatory language, whatever the
    language the results file was written for (bib's is ru)."""
    from strapcal.render.protocol.attach import attachments

    r = _results("bib", {"en": "ru", "ru": "en"}[lang], 1)  # the other language's results
    root = etree.fromstring(attachments(r, b"<results/>", lang).dcc)
    core = root.find("dcc:administrativeData/dcc:coreData", NS)
    assert core.findtext("dcc:mandatoryLangCodeISO639_1", namespaces=NS) == lang
    assert [x.text for x in core.findall("dcc:usedLangCodeISO639_1", NS)][0] == lang
