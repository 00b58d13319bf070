"""The DCC carries each channel's bias length groups (results: channel-fit/bias-length-groups)
as measurement metadata: valid against the official PTB schema, every value the results
file's read back bit for bit, the text in English and Russian; without groups nothing
is added."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import pytest
import xmlschema
from conftest import EXAMPLES, ROOT
from lxml import etree
from strapcal.cli.demo import example_file
from strapcal.render import i18n
from strapcal.render.dcc.write import DCC, SI, dcc_bytes
from strapcal.results.read import load_results
from strapcal.service.loader import load_service_file

SCHEMA = ROOT.parent / "shared" / "dcc" / "dcc.xsd"
NS = {"dcc": DCC, "si": SI}
TITLE = {lang: i18n.word("bias-length-groups", lang) for lang in i18n.LANGUAGES}
# the order of a group's quantities, and the results-file field each one holds
FIELDS = ("shortest", "longest", "positions", "sigma", "sigma_data", "dof")
# bdus-d:tick-ratio — bdus-d's fits read as tick ratios (no example has a tick-ratio channel
# with groups): σ in \one alone
GROUPED = ["bdus-d", "bdus-d:tick-ratio"]
# the main path pools their undetermined groups to one (strapcal.analysis.bias_pooling):
# no channel records groups, and the DCC carries none
UNGROUPED = ["bib", "bdus-v"]


@pytest.fixture(scope="module")
def schema() -> xmlschema.XMLSchema:
    if not SCHEMA.is_file():
        pytest.skip(f"DCC schema not found at {SCHEMA}")
    return xmlschema.XMLSchema(str(SCHEMA), allow="local")  # local files only, no network


def _results(example: str):
    """The example's results with the certificate its service file states (`:tick-ratio`:
    every channel read as a tick ratio)."""
    example, _, reading = example.partition(":")
    r = load_results(Path(str(EXAMPLES / example / "results.xml")))
    s = load_service_file(str(example_file(example, "service.xml")))
    r = dataclasses.replace(r, header=dataclasses.replace(r.header, certificate=s.certificate))
    if reading:
        r = dataclasses.replace(
            r, fits=tuple(dataclasses.replace(f, reading=reading) for f in r.fits)
        )
    return r


def _without_groups(r):
    fits = tuple(dataclasses.replace(f, bias_length_groups=None) for f in r.fits)
    return dataclasses.replace(r, fits=fits)


def _group_metadata(result: etree._Element) -> list[etree._Element]:
    """The measurementResult's metaData elements that hold length groups."""
    return [
        md
        for md in result.findall("dcc:measurementMetaData/dcc:metaData", NS)
        if md.findtext("dcc:name/dcc:content[@lang='en']", namespaces=NS) == TITLE["en"]
    ]


def _languages(text: etree._Element) -> list[str | None]:
    return [c.get("lang") for c in text.findall("dcc:content", NS)]


def _value(q: etree._Element, used: list[str | None]) -> float:
    """The quantity's value: si:real, or every real of an si:hybrid (all equal), or ∞
    where it is stated in words (in every language `used`)."""
    words = q.find("dcc:noQuantity", NS)
    if words is not None:
        assert _languages(words) == used
        assert all(c.text.startswith("∞") for c in words.findall("dcc:content", NS))
        return math.inf
    reals = q.findall("si:real", NS) or q.findall("si:hybrid/si:real", NS)
    values = {float(x.findtext("si:value", namespaces=NS)) for x in reals}
    assert len(values) == 1, values
    return values.pop()


def _units(q: etree._Element) -> list[str]:
    return [u.text for u in q.iterfind(".//si:unit", NS)]


@pytest.mark.parametrize("example", GROUPED + UNGROUPED)
def test_groups_in_the_dcc_are_valid_and_the_results_values(schema, example) -> None:
    r = _results(example)
    root = etree.fromstring(dcc_bytes(r))
    errors = [f"{e.path}: {e.reason}" for e in schema.iter_errors(root)]
    assert not errors, errors[:5]
    lang = r.header.protocol.language
    core = root.find("dcc:administrativeData/dcc:coreData", NS)
    used = [x.text for x in core.findall("dcc:usedLangCodeISO639_1", NS)]
    assert used == [lang] + [x for x in ("en", "ru") if x != lang]
    results = root.findall("dcc:measurementResults/dcc:measurementResult", NS)
    seen = 0
    for fit, mr in zip(r.fits, results, strict=True):
        found = _group_metadata(mr)
        if not fit.bias_length_groups:
            assert found == []
            continue
        (md,) = found
        seen += 1
        name = md.find("dcc:name", NS)
        assert _languages(name) == used
        assert [c.text for c in name.findall("dcc:content", NS)] == [TITLE[x] for x in used]
        assert _languages(md.find("dcc:description", NS)) == used
        lists = md.findall("dcc:data/dcc:list", NS)
        assert len(lists) == len(fit.bias_length_groups)
        for g, lst in zip(fit.bias_length_groups, lists, strict=True):
            assert _languages(lst.find("dcc:name", NS)) == used
            qs = lst.findall("dcc:quantity", NS)
            assert len(qs) == len(FIELDS)
            for field, q in zip(FIELDS, qs, strict=True):
                assert _languages(q.find("dcc:name", NS)) == used
                assert _value(q, used) == getattr(g, field), (fit.channel, field)
            reading = ["\\one", "LSB"] if fit.reading == "lsb" else ["\\one"]
            assert _units(qs[0]) == _units(qs[1]) == ["\\second"]
            assert _units(qs[2]) == ["\\one"]
            assert _units(qs[3]) == _units(qs[4]) == reading
            assert _units(qs[5]) == ([] if math.isinf(g.dof) else ["\\one"])
    assert seen == sum(1 for f in r.fits if f.bias_length_groups)
    assert (seen > 0) == (example in GROUPED), (example, seen)


@pytest.mark.parametrize("example", GROUPED)
def test_without_groups_the_dcc_is_the_one_with_them_less_the_groups(example) -> None:
    """The groups only add: removing their metadata from the DCC with groups gives,
    byte for byte, the DCC of the same results without them."""
    r = _results(example)
    bare = dcc_bytes(_without_groups(r))
    assert b"measurementMetaData>\n      <dcc:metaData" not in bare
    root = etree.fromstring(dcc_bytes(r))
    for mr in root.findall("dcc:measurementResults/dcc:measurementResult", NS):
        for md in _group_metadata(mr):
            mr.remove(md.getparent())
    core = root.find("dcc:administrativeData/dcc:coreData", NS)
    etree.indent(root, space="  ")
    stripped = etree.tostring(root, xml_declaration=True, encoding="UTF-8", pretty_print=True)
    assert stripped == bare
    assert core.findtext("dcc:usedLangCodeISO639_1", namespaces=NS) == r.header.protocol.language
