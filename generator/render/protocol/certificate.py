"""The certificate section of a protocol: ISO/IEC 17025 §7.8.2 items from the results file.

Every item comes from the results header (the service file's <certificate>
element, copied there) through the Formatter, so a test can trace it back. A
reference whose calibration is due before the last date of test is marked
overdue; a protocol with no date of test is a draft, never a certificate.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from strapcal.render.protocol.cells import Table, kv_rows, table
from strapcal.render.protocol.format import Formatter
from strapcal.render.typst.escape import TypstSafe
from strapcal.results import Results
from strapcal.results.certificate import CertificateRecord
from strapcal.results.coverage import NORMAL_FACTOR

Words = Callable[[str], TypstSafe]
_C = "header.certificate"


def any_factor(r: Results) -> bool:
    """Whether some printed U has a coverage factor other than 2 (the statement then
    explains k = t(ν_eff))."""
    return any(p.coverage_factor != NORMAL_FACTOR for fit in r.fits for p in fit.parameters)


def last_test_date(r: Results) -> str:
    """The last date of test (YYYY-MM-DD): the data's, else the certificate's end ("" none)."""
    if r.header.test_date:
        return r.header.test_date[:10]
    c = r.header.certificate
    return c.test_end if c is not None else ""


def test_period(r: Results) -> tuple[str, str]:
    """(first, last) date of test, YYYY-MM-DD: the data's date for both, else the
    certificate's start and end; ("", "") when neither is known."""
    if r.header.test_date:
        return r.header.test_date[:10], r.header.test_date[:10]
    c = r.header.certificate
    return (c.test_start, c.test_end or c.test_start) if c is not None else ("", "")


def overdue(due: str, tested: str) -> bool:
    """True when a reference due on `due` had expired by `tested` (ISO dates compare as text)."""
    return bool(due and tested) and due < tested


def _party(p: Any, source: str, f: Formatter, w: Words) -> TypstSafe:
    parts = [f.text(p.name, f"{source}.name")]
    if p.address:
        parts.append(f.text(p.address, f"{source}.address"))
    if p.accreditation:
        parts.append(
            TypstSafe(f"{w('accreditation')} {f.text(p.accreditation, f'{source}.accreditation')}")
        )
    return TypstSafe(", ".join(parts))


def _environment(c: CertificateRecord, f: Formatter, w: Words) -> TypstSafe:
    e, src = c.environment, f"{_C}.environment"
    parts = []
    if e.temperature_min is not None and e.temperature_max is not None:
        lo = f.num(e.temperature_min, f"{src}.temperature_min", "K")
        hi = f.num(e.temperature_max, f"{src}.temperature_max", "K")
        parts.append(TypstSafe(f"{w('ambient-temperature')} {lo} … {hi} K"))
    if e.humidity_min is not None and e.humidity_max is not None:
        lo = f.num(e.humidity_min, f"{src}.humidity_min", "", 3)
        hi = f.num(e.humidity_max, f"{src}.humidity_max", "", 3)
        parts.append(TypstSafe(f"{w('humidity')} {lo} … {hi} %"))
    return TypstSafe("; ".join(parts)) if parts else w("not-recorded")


def logged_temperature(r: Results, f: Formatter, w: Words) -> TypstSafe | None:
    """'temperature logged in the data … 293.1 / 293.4 / 293.9 K (n samples)'; None
    when the data log no temperature."""
    t, src = r.header.logged_temperature, "header.logged_temperature"
    if t is None:
        return None
    values = " / ".join(
        str(f.num(getattr(t, k), f"{src}.{k}", "K")) for k in ("minimum", "mean", "maximum")
    )
    count = f.count(t.samples, f"{src}.samples")
    return TypstSafe(f"{w('logged-temperature')} {values} K ({count} {w('samples-word')})")


def certificate_dates(r: Results, f: Formatter) -> TypstSafe:
    """The date(s) of test: the data's, else the certificate's start (… end)."""
    c = r.header.certificate
    if r.header.test_date or c is None:
        return f.text(r.header.test_date or "", "header.test_date")
    if c.test_end and c.test_end != c.test_start:
        return TypstSafe(
            f"{f.text(c.test_start, f'{_C}.test_start')} … {f.text(c.test_end, f'{_C}.test_end')}"
        )
    return f.text(c.test_start, f"{_C}.test_start")


def references_table(r: Results, f: Formatter, w: Words) -> Table | None:
    """The stand and reference instruments with certificate, due date and status."""
    c = r.header.certificate
    if c is None or not c.references:
        return None
    tested = last_test_date(r)
    rows = []
    for k, ref in enumerate(c.references):
        src = f"{_C}.references[{k}]"
        late = overdue(ref.due, tested)
        status = TypstSafe(f"*{w('ref-overdue')}*") if late else w("ref-valid")
        rows.append(
            [
                f.text(ref.role, f"{src}.role"),
                f.text(ref.name, f"{src}.name"),
                f.text(ref.serial, f"{src}.serial"),
                f.text(ref.certificate, f"{src}.certificate"),
                f.text(ref.due, f"{src}.due"),
                status,
            ]
        )
    head = ["ref-role", "ref-name", "ref-serial", "ref-certificate", "ref-due", "ref-status"]
    return table([w(h) for h in head], rows, ["left"] * 6)


def _people(r: Results, f: Formatter, w: Words) -> TypstSafe:
    p = r.header.protocol
    people = [f"{w('engineer')}: {f.text(p.operator, 'header.protocol.operator')}"]
    people += [
        f"{f.text(a.role, f'header.protocol.approvers[{k}].role')}: "
        f"{f.text(a.name, f'header.protocol.approvers[{k}].name')}"
        for k, a in enumerate(p.approvers)
    ]
    return TypstSafe("; ".join(people))


def _environment_row(r: Results, c: CertificateRecord, f: Formatter, w: Words) -> TypstSafe:
    """The lab's stated conditions and the temperature the data log (both when known)."""
    stated, logged = _environment(c, f, w), logged_temperature(r, f, w)
    if logged is None:
        return stated
    if stated == w("not-recorded"):
        return logged
    return TypstSafe(f"{stated}; {logged}")


def certificate_section(
    r: Results, f: Formatter, w: Words, has_exclusions: bool
) -> dict[str, Any] | None:
    """Rows of the certificate table and the references table; None without a <certificate>."""
    c = r.header.certificate
    if c is None:
        return None
    h = r.header
    deviations = [f.text(d, f"{_C}.deviations[{k}]") for k, d in enumerate(c.deviations)]
    deviations += [f.text(d, f"warnings[{k}]") for k, d in enumerate(r.warnings or ())]
    if r.warnings and w("defects-verbatim-short"):
        deviations.append(w("defects-verbatim-short"))
    if has_exclusions:
        deviations.append(w("exclusions-deviation"))
    unit = (
        f"{f.text(h.device.type, 'header.device.type')} "
        f"{f.text(h.device.model, 'header.device.model')}, {w('serial-word')} "
        f"{f.text(h.device.serial, 'header.device.serial')}"
    )
    issued = f.text(c.issued, f"{_C}.issued") if c.issued else f.text(c.test_end, f"{_C}.test_end")
    procedure = (
        f"{f.text(h.service_file.path, 'header.service_file.path')}, "
        '#text(font: "DejaVu Sans Mono", size: 7pt)'
        f"[{f.text(h.service_file.sha256, 'header.service_file.sha256')}]"
    )
    pairs = [
        (w("certificate-number"), f.text(c.number, f"{_C}.number")),
        (w("issue-date"), issued),
        (w("received-date"), f.text(c.received, f"{_C}.received") if c.received else ""),
        (w("test-dates"), certificate_dates(r, f)),
        (w("unit-under-test"), TypstSafe(unit)),
        (w("customer"), _party(c.customer, f"{_C}.customer", f, w)),
        (w("laboratory"), _party(c.laboratory, f"{_C}.laboratory", f, w)),
        (w("test-location"), f.text(c.location, f"{_C}.location") if c.location else ""),
        (w("procedure"), TypstSafe(procedure)),
        (w("environment"), _environment_row(r, c, f, w)),
        (w("decision-rule"), w(f"rule-{c.decision_rule}")),
        (w("deviations"), TypstSafe("; ".join(deviations)) if deviations else w("no-deviations")),
        (w("people"), _people(r, f, w)),
    ]
    return {
        "rows": kv_rows([(k, v) for k, v in pairs if v]),
        "references": references_table(r, f, w),
        "coverage": w("coverage-t" if any_factor(r) else "coverage"),
    }
