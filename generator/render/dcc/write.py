"""Write a results file's certificate as a PTB Digital Calibration Certificate (DCC 3.3.0).

Values are the results file's floats written the same way (repr: bit-exact), in
SI with D-SI 2.2.1 units; each parameter carries its expanded uncertainty
U = k·u (k the results file's coverage factor: 2, or t_95.45(ν_eff) where σ rests on
few degrees of freedom; coverage probability 0.9545) and, where toleranced, the conformity
under the certificate's decision rule. A channel whose fit has bias length groups states
them as measurement metadata (render.dcc.length_groups). Every text is given in each
language the DCC declares, in the protocol's words (render.dcc.text states the rule).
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
from strapcal.render.dcc.length_groups import length_groups_metadata
from strapcal.render.dcc.phrases import channel, condition, deviation, lower, meaning, model
from strapcal.render.dcc.text import given, say, used_languages, word
from strapcal.render.dcc.units import d_si_unit
from strapcal.render.i18n import word as i18n_word
from strapcal.render.marks import data_marks, deviations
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


def _location(parent: etree._Element, p: Party) -> None:
    loc = _el(parent, "location")
    if p.country:
        _el(loc, "countryCode", p.country)
    given(loc, "further", p.address or "—")


def _contact(parent: etree._Element, tag: str, p: Party) -> None:
    c = _el(parent, tag)
    given(c, "name", p.name)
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


def _core(admin: etree._Element, r: Results, c: CertificateRecord, langs: tuple[str, ...]) -> None:
    start, end = test_period(r)
    if not (_DATE.match(start) and _DATE.match(end)):
        raise StrapcalError("results", "date of test", f"not YYYY-MM-DD: {start!r} … {end!r}")
    core = _el(admin, "coreData")
    _el(core, "countryCodeISO3166_1", c.laboratory.country)
    for used in langs:  # render.dcc.text.used_languages: the certificate's first
        _el(core, "usedLangCodeISO639_1", used)
    _el(core, "mandatoryLangCodeISO639_1", langs[0])
    _el(core, "uniqueIdentifier", c.number)
    if _DATE.match(c.received):
        _el(core, "receiptDate", c.received)
    _el(core, "beginPerformanceDate", start)
    _el(core, "endPerformanceDate", end)
    _el(core, "performanceLocation", "laboratory")
    _el(core, "issueDate", c.issued or end)


def _administrative(
    root: etree._Element, r: Results, c: CertificateRecord, langs: tuple[str, ...]
) -> None:
    h = r.header
    admin = _el(root, "administrativeData")
    sw = _el(_el(admin, "dccSoftware"), "software")
    given(sw, "name", "strapcal")
    _el(sw, "release", h.tool_version)
    _core(admin, r, c, langs)
    item = _el(_el(admin, "items"), "item")
    given(item, "name", f"{h.device.type} {h.device.model}".strip())  # the service file's
    ids = _el(item, "identifications")
    for issuer, value, key in (
        ("manufacturer", h.device.serial, "serial"),
        ("customer", h.device.id, "device-id"),
    ):
        i = _el(ids, "identification")
        _el(i, "issuer", issuer)
        _el(i, "value", value)
        say(i, "name", langs, word(key))
    _contact(_el(admin, "calibrationLaboratory"), "contact", c.laboratory)
    persons = _el(admin, "respPersons")
    # dcc:role is one plain string: the engineer's in the certificate's language, the
    # approvers' roles as the service file gives them
    people = [(i18n_word("engineer", langs[0]), h.protocol.operator)]
    people += [(a.role, a.name) for a in h.protocol.approvers]
    for k, (role, name) in enumerate(people):
        rp = _el(persons, "respPerson")
        given(_el(rp, "person"), "name", name)
        _el(rp, "role", role)
        _el(rp, "mainSigner", "true" if k == len(people) - 1 else "false")
    cust = _el(admin, "customer")
    given(cust, "name", c.customer.name)
    _location(cust, c.customer)
    statements = _el(admin, "statements")
    st = _el(statements, "statement")
    say(st, "name", langs, word("decision-rule"))
    rule = "rule-guarded" if c.decision_rule == "guarded" else "rule-simple"
    procedure = f"{h.service_file.path}, {h.service_file.sha256}"

    def declaration(x: str) -> str:  # the protocol's rule; U; the procedure, as printed
        parts = (i18n_word(rule, x), i18n_word("dcc-coverage", x), i18n_word("procedure", x))
        return f"{parts[0]}; {parts[1]}; {lower(parts[2])}: {procedure}"

    say(st, "declaration", langs, declaration)
    _mark_statements(statements, r, langs)
    scope = _el(statements, "statement")  # the printed certificate's remark (ISO/IEC 17025)
    say(scope, "name", langs, word("dcc-scope"))
    say(scope, "declaration", langs, word("scope-statement"))


def _mark_statements(statements: etree._Element, r: Results, langs: tuple[str, ...]) -> None:
    """What the results file records about its data (simulated, edited, accepted
    defects), stated in the DCC as the protocol prints it on every page, and the
    channels whose model failed the adequacy test (as its verdict box names them)."""
    for key in data_marks(r):
        st = _el(statements, "statement")
        say(st, "name", langs, word("dcc-data-status"))
        say(st, "declaration", langs, word(key))
    for d in deviations(r):  # the defect as the results file records it
        st = _el(statements, "statement")
        say(st, "name", langs, word("deviations"))
        say(st, "declaration", langs, deviation(d))
    inadequate = [fit.channel for fit in r.fits if fit.adequate is False]
    if inadequate:  # as the protocol's verdict box names them
        st = _el(statements, "statement")
        say(st, "name", langs, word("model-adequacy"))
        names = ", ".join(inadequate)
        say(st, "declaration", langs, lambda x: f"{i18n_word('inadequate-channels', x)}: {names}")


def _equipment(mr: etree._Element, c: CertificateRecord, langs: tuple[str, ...]) -> None:
    if not c.references:
        return
    eqs = _el(mr, "measuringEquipments")
    for ref in c.references:
        eq = _el(eqs, "measuringEquipment")
        given(eq, "name", f"{ref.role}: {ref.name}")  # the service file's words
        say(
            eq,
            "description",
            langs,
            word("dcc-reference", certificate=ref.certificate, due=ref.due),
        )
        i = _el(_el(eq, "identifications"), "identification")
        _el(i, "issuer", "calibrationLaboratory")
        _el(i, "value", ref.serial or "—")


def _environment(
    mr: etree._Element, r: Results, c: CertificateRecord, langs: tuple[str, ...]
) -> None:
    e = c.environment
    # (quantity word, which word, value, unit): "ambient temperature, lowest"
    pairs = [
        ("ambient-temperature", "dcc-lowest", e.temperature_min, r"\kelvin"),
        ("ambient-temperature", "dcc-highest", e.temperature_max, r"\kelvin"),
        ("humidity", "dcc-lowest", e.humidity_min, r"\percent"),
        ("humidity", "dcc-highest", e.humidity_max, r"\percent"),
    ]
    t = r.header.logged_temperature  # measured during the run (the unit's sensor)
    if t is not None:
        pairs += [
            ("dcc-logged-temperature", "dcc-lowest", t.minimum, r"\kelvin"),
            ("dcc-logged-temperature", "dcc-mean", t.mean, r"\kelvin"),
            ("dcc-logged-temperature", "dcc-highest", t.maximum, r"\kelvin"),
        ]
    pairs = [p for p in pairs if p[2] is not None]
    if not pairs:
        return
    conds = _el(mr, "influenceConditions")
    for what, which, value, unit in pairs:
        cond = _el(conds, "influenceCondition")
        say(cond, "name", langs, condition(what, which))
        _real(_el(_el(cond, "data"), "quantity"), float(value), unit, None)  # type: ignore[arg-type]


def dcc_tree(r: Results) -> etree._ElementTree:
    """The DCC of `r` as an lxml tree; StrapcalError when `r` has no certificate."""
    c = r.header.certificate
    if c is None:
        raise StrapcalError("results", "header", "no <certificate> in the service file: no DCC")
    if not c.laboratory.country:
        raise StrapcalError("results", "header.certificate.laboratory", "no country: no DCC")
    langs = used_languages(r)
    root = etree.Element(_D + "digitalCalibrationCertificate", nsmap={"dcc": DCC, "si": SI})
    root.set("schemaVersion", "3.3.0")
    _administrative(root, r, c, langs)
    rule = decision_rule(r)
    results = _el(root, "measurementResults")
    for i, fit in enumerate(r.fits):
        mr = _el(results, "measurementResult")
        say(mr, "name", langs, channel(fit.channel, fit.kind))
        method = _el(_el(mr, "usedMethods"), "usedMethod")  # the fit of eq. (13), the paper's
        say(method, "name", langs, word("regression"))
        say(method, "description", langs, model)
        _equipment(mr, c, langs)
        _environment(mr, r, c, langs)
        lst = _el(mr, "results")
        for k, p in enumerate(fit.parameters):
            res = _el(lst, "result")
            given(res, "name", p.name)  # the results file's name of the parameter
            described = meaning(p.name)
            if described is not None:
                say(res, "description", langs, described)
            q = _el(_el(res, "data"), "quantity")
            U = expanded(p.sigma, p.coverage_factor)
            unit = d_si_unit(p.unit, f"fits[{i}].parameters[{k}].unit")
            _real(q, p.value, unit, U, p.coverage_factor)
            if p.tolerance is None:
                continue
            md = _el(_el(q, "measurementMetaData"), "metaData")
            say(md, "name", langs, word("verdict"))
            tolerance = word(
                "dcc-tolerance",
                nominal=float(p.nominal),
                tolerance=float(p.tolerance),
                unit=p.unit,
            )
            say(md, "declaration", langs, tolerance)
            _el(md, "conformity", _CONFORMITY[decide(p.value - p.nominal, U, p.tolerance, rule)])
        length_groups_metadata(mr, fit, i, langs[0])
    return etree.ElementTree(root)


def dcc_bytes(r: Results) -> bytes:
    """The DCC XML document (UTF-8, declaration, pretty-printed): same results, same bytes."""
    return etree.tostring(dcc_tree(r), xml_declaration=True, encoding="UTF-8", pretty_print=True)


def write_dcc(r: Results, out: Path) -> bytes:
    """Write the DCC of `r` atomically to `out`; returns its bytes."""
    data = dcc_bytes(r)
    write_bytes(Path(out), data)
    return data
