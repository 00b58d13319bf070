"""Write a results file's certificate as a PTB Digital Calibration Certificate (DCC 3.3.0).

Values are the results file's floats written the same way (repr: bit-exact), in
SI with D-SI 2.2.1 units; each parameter carries its expanded uncertainty
U = k·u (k the results file's coverage factor: 2, or t_95.45(ν_eff) where σ rests on
few degrees of freedom; coverage probability 0.9545) and, where toleranced, the conformity
under the certificate's decision rule. A channel whose fit has bias length groups states
them as measurement metadata (render.dcc.length_groups, text in English and Russian).
Only a results file with a certificate (number, laboratory with a country, dates of
test) can have a DCC.
"""

from __future__ import annotations

import re
from pathlib import Path

from lxml import etree
from strapcal.atomic import write_bytes
from strapcal.errors import StrapcalError
from strapcal.render.dcc.element import DCC, SI
from strapcal.render.dcc.element import el as _el
from strapcal.render.dcc.length_groups import has_groups, languages, length_groups_metadata
from strapcal.render.dcc.units import d_si_unit
from strapcal.render.marks import MARK_WORDS, data_marks, deviations
from strapcal.render.protocol.certificate import test_period
from strapcal.render.protocol.conformity import decision_rule
from strapcal.results import Results
from strapcal.results.certificate import CertificateRecord
from strapcal.results.coverage import COVERAGE_PROBABILITY
from strapcal.results.decision import decide, expanded
from strapcal.results.write import format_float
from strapcal.service.certificate import Party

_D = f"{{{DCC}}}"
_CONFORMITY = {
    "pass": "pass",
    "fail": "fail",
    "conditional-pass": "conditionalPass",
    "conditional-fail": "conditionalFail",
}
_DATE = re.compile(r"^\d{4}-\d{2}-\d{2}$")


def _text(parent: etree._Element, tag: str, text: str) -> etree._Element:
    """A dcc:textType / richContentType element holding one content."""
    e = _el(parent, tag)
    _el(e, "content", text)
    return e


def _location(parent: etree._Element, p: Party) -> None:
    loc = _el(parent, "location")
    if p.country:
        _el(loc, "countryCode", p.country)
    _text(loc, "further", p.address or "—")


def _contact(parent: etree._Element, tag: str, p: Party) -> None:
    c = _el(parent, tag)
    _text(c, "name", p.name)
    _location(c, p)


def _real(parent: etree._Element, value: float, unit: str, U: float | None, k: float = 2.0) -> None:
    real = _el(parent, "si:real")
    _el(real, "si:value", format_float(value))
    _el(real, "si:unit", unit)
    if U is not None:
        mu = _el(_el(real, "si:measurementUncertaintyUnivariate"), "si:expandedMU")
        _el(mu, "si:valueExpandedMU", format_float(U))
        _el(mu, "si:coverageFactor", format_float(k))
        _el(mu, "si:coverageProbability", format_float(COVERAGE_PROBABILITY))


def _core(admin: etree._Element, r: Results, c: CertificateRecord, lang: str) -> None:
    start, end = test_period(r)
    if not (_DATE.match(start) and _DATE.match(end)):
        raise StrapcalError("results", "date of test", f"not YYYY-MM-DD: {start!r} … {end!r}")
    core = _el(admin, "coreData")
    _el(core, "countryCodeISO3166_1", c.laboratory.country)
    for used in languages(lang) if has_groups(r) else (lang,):  # the groups' text: en and ru
        _el(core, "usedLangCodeISO639_1", used)
    _el(core, "mandatoryLangCodeISO639_1", lang)
    _el(core, "uniqueIdentifier", c.number)
    if _DATE.match(c.received):
        _el(core, "receiptDate", c.received)
    _el(core, "beginPerformanceDate", start)
    _el(core, "endPerformanceDate", end)
    _el(core, "performanceLocation", "laboratory")
    _el(core, "issueDate", c.issued or end)


def _administrative(root: etree._Element, r: Results, c: CertificateRecord, lang: str) -> None:
    h = r.header
    admin = _el(root, "administrativeData")
    sw = _el(_el(admin, "dccSoftware"), "software")
    _text(sw, "name", "strapcal")
    _el(sw, "release", h.tool_version)
    _core(admin, r, c, lang)
    item = _el(_el(admin, "items"), "item")
    _text(item, "name", f"{h.device.type} {h.device.model}".strip())
    ids = _el(item, "identifications")
    for issuer, value, name in (
        ("manufacturer", h.device.serial, "serial number"),
        ("customer", h.device.id, "device identifier"),
    ):
        i = _el(ids, "identification")
        _el(i, "issuer", issuer)
        _el(i, "value", value)
        _text(i, "name", name)
    _contact(_el(admin, "calibrationLaboratory"), "contact", c.laboratory)
    persons = _el(admin, "respPersons")
    people = [("calibration engineer", h.protocol.operator)]
    people += [(a.role, a.name) for a in h.protocol.approvers]
    for k, (role, name) in enumerate(people):
        rp = _el(persons, "respPerson")
        _text(_el(rp, "person"), "name", name)
        _el(rp, "role", role)
        _el(rp, "mainSigner", "true" if k == len(people) - 1 else "false")
    cust = _el(admin, "customer")
    _text(cust, "name", c.customer.name)
    _location(cust, c.customer)
    statements = _el(admin, "statements")
    st = _el(statements, "statement")
    _text(st, "name", "decision rule")
    rule = "guarded acceptance, w = U" if c.decision_rule == "guarded" else "simple acceptance"
    _text(
        st,
        "declaration",
        f"ILAC-G8:09/2019 {rule}; U = k·u, k = 2 or t_95.45(ν_eff) (GUM G.4, EA-4/02 M:2022 "
        "Annex E), per result; "
        f"procedure {h.service_file.path} SHA-256 {h.service_file.sha256}",
    )
    _mark_statements(statements, r)


def _mark_statements(statements: etree._Element, r: Results) -> None:
    """What the results file records about its data (simulated, edited, accepted
    defects), stated in the DCC as the protocol prints it on every page."""
    for key in data_marks(r):
        st = _el(statements, "statement")
        _text(st, "name", "data status")
        _text(st, "declaration", MARK_WORDS[key][0])
    for d in deviations(r):
        st = _el(statements, "statement")
        _text(st, "name", "deviation from the procedure")
        _text(st, "declaration", f"{MARK_WORDS['accepted-defects'][0]}: {d}")


def _equipment(mr: etree._Element, c: CertificateRecord) -> None:
    if not c.references:
        return
    eqs = _el(mr, "measuringEquipments")
    for ref in c.references:
        eq = _el(eqs, "measuringEquipment")
        _text(eq, "name", f"{ref.role}: {ref.name}")
        _text(eq, "description", f"calibration certificate {ref.certificate}, due {ref.due}")
        i = _el(_el(eq, "identifications"), "identification")
        _el(i, "issuer", "calibrationLaboratory")
        _el(i, "value", ref.serial or "—")


def _environment(mr: etree._Element, r: Results, c: CertificateRecord) -> None:
    e = c.environment
    pairs = [
        ("ambient temperature, lowest", e.temperature_min, r"\kelvin"),
        ("ambient temperature, highest", e.temperature_max, r"\kelvin"),
        ("relative humidity, lowest", e.humidity_min, r"\percent"),
        ("relative humidity, highest", e.humidity_max, r"\percent"),
    ]
    t = r.header.logged_temperature  # measured during the run (the unit's sensor)
    if t is not None:
        pairs += [
            ("temperature logged in the data, lowest", t.minimum, r"\kelvin"),
            ("temperature logged in the data, mean", t.mean, r"\kelvin"),
            ("temperature logged in the data, highest", t.maximum, r"\kelvin"),
        ]
    pairs = [p for p in pairs if p[1] is not None]
    if not pairs:
        return
    conds = _el(mr, "influenceConditions")
    for name, value, unit in pairs:
        cond = _el(conds, "influenceCondition")
        _text(cond, "name", name)
        _real(_el(_el(cond, "data"), "quantity"), float(value), unit, None)  # type: ignore[arg-type]


def dcc_tree(r: Results) -> etree._ElementTree:
    """The DCC of `r` as an lxml tree; StrapcalError when `r` has no certificate."""
    c = r.header.certificate
    if c is None:
        raise StrapcalError("results", "header", "no <certificate> in the service file: no DCC")
    if not c.laboratory.country:
        raise StrapcalError("results", "header.certificate.laboratory", "no country: no DCC")
    lang = r.header.protocol.language
    root = etree.Element(_D + "digitalCalibrationCertificate", nsmap={"dcc": DCC, "si": SI})
    root.set("schemaVersion", "3.3.0")
    _administrative(root, r, c, lang)
    rule = decision_rule(r)
    results = _el(root, "measurementResults")
    for i, fit in enumerate(r.fits):
        mr = _el(results, "measurementResult")
        _text(mr, "name", f"channel {fit.channel} ({fit.kind})")
        _equipment(mr, c)
        _environment(mr, r, c)
        lst = _el(mr, "results")
        for k, p in enumerate(fit.parameters):
            res = _el(lst, "result")
            _text(res, "name", p.name)
            q = _el(_el(res, "data"), "quantity")
            U = expanded(p.sigma, p.coverage_factor)
            unit = d_si_unit(p.unit, f"fits[{i}].parameters[{k}].unit")
            _real(q, p.value, unit, U, p.coverage_factor)
            if p.tolerance is None:
                continue
            md = _el(_el(q, "measurementMetaData"), "metaData")
            _text(md, "name", "conformity")
            _text(
                md,
                "declaration",
                f"nominal {format_float(p.nominal)}, tolerance on |value − nominal| "
                f"{format_float(p.tolerance)} ({p.unit or '1'})",
            )
            _el(md, "conformity", _CONFORMITY[decide(p.value - p.nominal, U, p.tolerance, rule)])
        length_groups_metadata(mr, fit, i, lang)
    return etree.ElementTree(root)


def dcc_bytes(r: Results) -> bytes:
    """The DCC XML document (UTF-8, declaration, pretty-printed): same results, same bytes."""
    return etree.tostring(dcc_tree(r), xml_declaration=True, encoding="UTF-8", pretty_print=True)


def write_dcc(r: Results, out: Path) -> bytes:
    """Write the DCC of `r` atomically to `out`; returns its bytes."""
    data = dcc_bytes(r)
    write_bytes(Path(out), data)
    return data
