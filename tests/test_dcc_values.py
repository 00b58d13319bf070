"""Every number in each example's DCC is the results file's: the DCC as the protocol
writes it (the certificate of the results header) validates against the official PTB
schema, and each of its numeric elements is matched to an attribute of the results
file read as raw XML (not through strapcal's reader): values, k, the conformity's
nominal and tolerance, the environment, the bias length groups. The one derived number,
U, is checked as the product of the file's k and σ; the one constant, the coverage
probability, as 0.9545. No numeric element is left unmatched."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import xmlschema
from conftest import EXAMPLES, ROOT
from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.render.dcc.write import DCC, SI, dcc_bytes
from strapcal.results.read import load_results

SCHEMA = ROOT.parent / "shared" / "dcc" / "dcc.xsd"
NS = {"dcc": DCC, "si": SI}
NUMERIC = ("si:value", "si:valueExpandedMU", "si:coverageFactor", "si:coverageProbability")
# influence condition name (its English text) → (results element, attribute)
ENVIRONMENT = {
    "Ambient temperature, lowest": ("environment", "temperature-min"),
    "Ambient temperature, highest": ("environment", "temperature-max"),
    "Relative humidity, lowest": ("environment", "humidity-min"),
    "Relative humidity, highest": ("environment", "humidity-max"),
    "Temperature logged in the data, lowest": ("logged-temperature", "minimum"),
    "Temperature logged in the data, mean": ("logged-temperature", "mean"),
    "Temperature logged in the data, highest": ("logged-temperature", "maximum"),
}
EN = "dcc:content[@lang='en']"  # every DCC here carries English (bib: ru, then en)
GROUP = ("shortest", "longest", "positions", "sigma", "sigma-data", "dof")
_DECLARATION = re.compile(r"^nominal (\S+), tolerance on \|value − nominal\| (\S+)(?: |$)")
_DECLARATION_RU = re.compile(r"^номинал (\S+), допуск на \|значение − номинал\| (\S+)(?: |$)")
EXAMPLE_NAMES = sorted(p.name for p in EXAMPLES.iterdir() if (p / "results.xml").is_file())


@pytest.fixture(scope="module")
def schema() -> xmlschema.XMLSchema:
    if not SCHEMA.is_file():
        pytest.skip(f"DCC schema not found at {SCHEMA}")
    return xmlschema.XMLSchema(str(SCHEMA), allow="local")  # local files only, no network


class Numbers:
    """The DCC's numeric elements, each to be matched once to the results file."""

    def __init__(self, root: etree._Element) -> None:
        self.left = {id(e): e for tag in NUMERIC for e in root.iterfind(f".//{tag}", NS)}
        assert self.left, "a DCC without numbers"

    def take(self, e: etree._Element | None, expected: float) -> None:
        assert e is not None
        assert float(e.text) == expected, (etree.QName(e).localname, e.text, expected)
        del self.left[id(e)]


def _one(parent: etree._Element, path: str) -> etree._Element:
    found = parent.findall(path, NS)
    assert len(found) == 1, (path, len(found))
    return found[0]


def _reals(q: etree._Element) -> list[etree._Element]:
    return q.findall("si:real", NS) or q.findall("si:hybrid/si:real", NS)


def _environment(mr, raw, numbers: Numbers) -> None:
    for cond in mr.findall("dcc:influenceConditions/dcc:influenceCondition", NS):
        tag, attr = ENVIRONMENT[cond.findtext(f"dcc:name/{EN}", namespaces=NS)]
        source = _one(raw, f"{{*}}header//{{*}}{tag}")
        real = _one(cond, "dcc:data/dcc:quantity/si:real")
        numbers.take(real.find("si:value", NS), float(source.get(attr)))


def _parameter(res, p, numbers: Numbers, rule: str) -> None:
    assert res.findtext("dcc:name/dcc:content", namespaces=NS) == p.get("name")
    q = _one(res, "dcc:data/dcc:quantity")
    real = _one(q, "si:real")
    k, sigma = float(p.get("coverage-factor", "2")), float(p.get("sigma"))
    numbers.take(real.find("si:value", NS), float(p.get("value")))
    mu = _one(real, "si:measurementUncertaintyUnivariate/si:expandedMU")
    numbers.take(mu.find("si:coverageFactor", NS), k)
    numbers.take(mu.find("si:valueExpandedMU", NS), k * sigma)  # U = k·u, GUM 6.2.1
    numbers.take(mu.find("si:coverageProbability", NS), 0.9545)  # the certificate's statement
    verdict = q.findtext(".//dcc:conformity", namespaces=NS)
    if p.get("tolerance") is None:
        assert verdict is None
        return
    text = q.findtext(f".//dcc:declaration/{EN}", namespaces=NS)
    nominal, tolerance = _DECLARATION.match(text).groups()
    assert float(nominal) == float(p.get("nominal"))
    assert float(tolerance) == float(p.get("tolerance"))
    # the Russian text: the same digits with the decimal comma (GOST 8.417)
    ru = q.findtext(".//dcc:declaration/dcc:content[@lang='ru']", namespaces=NS)
    ru_nominal, ru_tolerance = _DECLARATION_RU.match(ru).groups()
    assert "." not in ru_nominal + ru_tolerance, ru
    assert (ru_nominal.replace(",", "."), ru_tolerance.replace(",", ".")) == (nominal, tolerance)
    # the decision rule written out (ILAC-G8 4.2.1 simple / 4.2.2 guarded, w = U)
    d, U, T = abs(float(p.get("value")) - float(nominal)), k * sigma, float(tolerance)
    if rule == "guarded":
        expected = "pass" if d + U <= T else "fail"
    elif d - U <= T < d + U:
        expected = "conditionalPass" if d <= T else "conditionalFail"
    else:
        expected = "pass" if d <= T else "fail"
    assert verdict == expected
    if rule == "simple":  # inside the tolerance: the results file's own verdict
        assert (verdict in ("pass", "conditionalPass")) == (p.get("passed") == "true")


def _groups(mr, fit, numbers: Numbers) -> None:
    raw = fit.findall("{*}bias-length-groups/{*}bias-length-group")
    md = mr.findall("dcc:measurementMetaData/dcc:metaData", NS)
    if not raw:
        assert md == []
        return
    lists = _one(mr, "dcc:measurementMetaData/dcc:metaData").findall("dcc:data/dcc:list", NS)
    assert len(lists) == len(raw)
    for g, lst in zip(raw, lists, strict=True):
        qs = lst.findall("dcc:quantity", NS)
        assert len(qs) == len(GROUP)
        for attr, q in zip(GROUP, qs, strict=True):
            if g.get(attr) == "INF":
                assert q.find("dcc:noQuantity", NS) is not None and _reals(q) == []
                continue
            reals = _reals(q)
            assert reals
            for real in reals:
                numbers.take(real.find("si:value", NS), float(g.get(attr)))


@pytest.mark.parametrize("example", EXAMPLE_NAMES)
def test_every_number_in_the_dcc_is_the_results_files(schema, example) -> None:
    path = Path(str(EXAMPLES / example / "results.xml"))
    raw = etree.parse(str(path)).getroot()
    certificate = raw.find("{*}header/{*}certificate")
    if certificate is None:  # no certificate in the results: no DCC
        with pytest.raises(StrapcalError, match="no DCC"):
            dcc_bytes(load_results(path))
        return
    root = etree.fromstring(dcc_bytes(load_results(path)))
    errors = [f"{e.path}: {e.reason}" for e in schema.iter_errors(root)]
    assert not errors, errors[:5]
    numbers = Numbers(root)
    rule = certificate.get("decision-rule")
    fits = raw.findall("{*}fits/{*}channel-fit")
    results = root.findall("dcc:measurementResults/dcc:measurementResult", NS)
    assert len(results) == len(fits) > 0
    for fit, mr in zip(fits, results, strict=True):
        assert mr.findtext(f"dcc:name/{EN}", namespaces=NS).startswith(
            f"Channel {fit.get('channel')} ("
        )
        _environment(mr, raw, numbers)
        params = fit.findall("{*}parameters/{*}physical-parameter")
        res = mr.findall("dcc:results/dcc:result", NS)
        assert len(res) == len(params)
        for r, p in zip(res, params, strict=True):
            _parameter(r, p, numbers, rule)
        _groups(mr, fit, numbers)
    left = [f"{etree.QName(e).localname}={e.text}" for e in numbers.left.values()]
    assert not left, left[:5]
