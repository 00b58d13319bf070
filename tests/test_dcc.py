"""The Digital Calibration Certificate (PTB DCC 3.3.0) of each example validates offline
against the official schema; its values are the results file's, bit for bit."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest
import xmlschema
from conftest import EXAMPLES, ROOT
from lxml import etree
from strapcal.cli.demo import example_file
from strapcal.errors import StrapcalError
from strapcal.render.dcc.write import DCC, SI, dcc_bytes
from strapcal.results.decision import decide
from strapcal.results.read import load_results
from strapcal.service.loader import load_service_file

SCHEMA = ROOT.parent / "shared" / "dcc" / "dcc.xsd"
NS = {"dcc": DCC, "si": SI}
_OUTCOME = {"pass": "pass", "fail": "fail"}
_OUTCOME |= {"conditional-pass": "conditionalPass", "conditional-fail": "conditionalFail"}


@pytest.fixture(scope="module")
def schema() -> xmlschema.XMLSchema:
    if not SCHEMA.is_file():
        pytest.skip(f"DCC schema not found at {SCHEMA}")
    return xmlschema.XMLSchema(str(SCHEMA), allow="local")  # local files only, no network


def _results(example: str):
    """The example's results with the certificate its service file states."""
    r = load_results(Path(str(EXAMPLES / example / "results.xml")))
    s = load_service_file(str(example_file(example, "service.xml")))
    return dataclasses.replace(r, header=dataclasses.replace(r.header, certificate=s.certificate))


# Not mpu6050-handheld: a DCC needs the service file's <certificate>, which it has not.
@pytest.mark.parametrize("example", ["bib", "bdus-d", "bdus-v"])
def test_dcc_is_valid_and_equals_the_results(schema, example, tmp_path) -> None:
    r = _results(example)
    data = dcc_bytes(r)
    assert data == dcc_bytes(r)  # same results, same bytes
    errors = [f"{e.path}: {e.reason}" for e in schema.iter_errors(etree.fromstring(data))]
    assert not errors, errors[:5]
    root = etree.fromstring(data)
    core = root.find("dcc:administrativeData/dcc:coreData", NS)
    assert core.findtext("dcc:uniqueIdentifier", namespaces=NS) == r.header.certificate.number
    groups = root.findall("dcc:measurementResults/dcc:measurementResult", NS)
    assert len(groups) == len(r.fits)
    for fit, group in zip(r.fits, groups, strict=True):
        results = group.findall("dcc:results/dcc:result", NS)
        assert [x.findtext("dcc:name/dcc:content", namespaces=NS) for x in results] == [
            p.name for p in fit.parameters
        ]
        for p, x in zip(fit.parameters, results, strict=True):
            real = x.find("dcc:data/dcc:quantity/si:real", NS)
            assert float(real.findtext("si:value", namespaces=NS)) == p.value
            mu = real.find("si:measurementUncertaintyUnivariate/si:expandedMU", NS)
            # U = k·u with the parameter's own k (2, or t_95.45(ν_eff): results.coverage)
            U = p.coverage_factor * p.sigma
            assert float(mu.findtext("si:valueExpandedMU", namespaces=NS)) == U
            assert float(mu.findtext("si:coverageFactor", namespaces=NS)) == p.coverage_factor
            verdict = x.findtext(".//dcc:conformity", namespaces=NS)
            if p.tolerance is None:
                assert verdict is None
            else:
                rule = r.header.certificate.decision_rule
                assert verdict == _OUTCOME[decide(p.value - p.nominal, U, p.tolerance, rule)]


def test_no_certificate_no_dcc() -> None:
    r = load_results(Path(str(EXAMPLES / "bdus-d" / "results.xml")))
    r = dataclasses.replace(r, header=dataclasses.replace(r.header, certificate=None))
    with pytest.raises(StrapcalError, match="no DCC"):
        dcc_bytes(r)


def test_an_inadequate_channel_is_stated(schema) -> None:
    """A channel the results file marks inadequate is named in a statement, in both
    languages, and the DCC stays valid; the shipped example has none."""
    r = _results("bib")
    name = "dcc:administrativeData/dcc:statements/dcc:statement/dcc:name/dcc:content"
    texts = [e.text for e in etree.fromstring(dcc_bytes(r)).iterfind(name, NS)]
    assert "Model adequacy" not in texts
    fits = [dataclasses.replace(f, adequate=False) if f.channel == "A2" else f for f in r.fits]
    root = etree.fromstring(dcc_bytes(dataclasses.replace(r, fits=tuple(fits))))
    assert not list(schema.iter_errors(root))
    st = next(
        s
        for s in root.iterfind("dcc:administrativeData/dcc:statements/dcc:statement", NS)
        if s.findtext("dcc:name/dcc:content[@lang='en']", namespaces=NS) == "Model adequacy"
    )
    for lang in ("en", "ru"):
        text = st.findtext(f"dcc:declaration/dcc:content[@lang='{lang}']", namespaces=NS)
        assert text.endswith(": A2"), text
