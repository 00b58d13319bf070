"""Read the service file's <certificate> element into `CertificateSettings`.

The certificate number comes from the element's `number-pattern`, whose fields
are {year} (of the first date of test), {device} and {serial} (of the device)
and {seq} (the `sequence` attribute, with an optional format such as {seq:04d}).
"""

from __future__ import annotations

import dataclasses
import string

from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.service.certificate import (
    CertificateSettings,
    Party,
    ReferenceInstrument,
    StatedEnvironment,
)
from strapcal.service.settings import ServiceFile
from strapcal.service.xmlsafe import child, children, text_of, where

_FIELDS = frozenset({"year", "device", "serial", "seq"})
_ZERO_C = 273.15  # K at 0 °C


def _number(elem: etree._Element, year: str, device: str, serial: str, path: str) -> str:
    pattern = elem.get("number-pattern", "")
    try:
        names = {name for _, name, _, _ in string.Formatter().parse(pattern) if name is not None}
        unknown = names - _FIELDS
        if unknown:
            raise ValueError(f"unknown field(s) {', '.join(sorted(unknown))}")
        seq = int(elem.get("sequence", "1"))
        return pattern.format(year=year, device=device, serial=serial, seq=seq)
    except (ValueError, IndexError, KeyError) as err:
        raise StrapcalError(
            path, where(elem), f"number-pattern {pattern!r}: {err} (fields: year device serial seq)"
        ) from None


def _party(elem: etree._Element | None) -> Party:
    if elem is None:
        return Party("")
    return Party(
        elem.get("name", ""),
        elem.get("address", ""),
        elem.get("accreditation", ""),
        elem.get("country", ""),
    )


def _kelvin(value: str | None) -> float | None:
    return None if value is None else float(value) + _ZERO_C


def _environment(elem: etree._Element | None) -> StatedEnvironment:
    if elem is None:
        return StatedEnvironment()
    return StatedEnvironment(
        _kelvin(elem.get("temperature-min")),
        _kelvin(elem.get("temperature-max")),
        float(elem.get("humidity-min")) if elem.get("humidity-min") else None,
        float(elem.get("humidity-max")) if elem.get("humidity-max") else None,
    )


def certificate_from_xml(
    elem: etree._Element | None, device: str, serial: str, path: str
) -> CertificateSettings | None:
    """The certificate settings of the <certificate> element; None when it is absent."""
    if elem is None:
        return None
    test = child(elem, "test")
    start = test.get("start", "") if test is not None else ""
    end = (test.get("end") or start) if test is not None else ""
    if test is not None and end < start:
        raise StrapcalError(path, where(test), f"end {end} is before start {start}")
    received = elem.get("received", "")
    if received and start and received > start:
        # ISO dates compare as text; the schema has checked the format
        raise StrapcalError(
            path, where(elem), f"received {received} is after the first date of test {start}"
        )
    refs = tuple(
        ReferenceInstrument(
            r.get("role", ""),
            r.get("name", ""),
            r.get("serial", ""),
            r.get("certificate", ""),
            r.get("due", ""),
        )
        for r in children(elem, "reference")
    )
    return CertificateSettings(
        number=_number(elem, start[:4], device, serial, path),
        issued=elem.get("issued", ""),
        test_start=start,
        test_end=end,
        location=test.get("location", "") if test is not None else "",
        laboratory=_party(child(elem, "laboratory")),
        customer=_party(child(elem, "customer")),
        references=refs,
        environment=_environment(child(test, "environment") if test is not None else None),
        deviations=tuple(text_of(d) for d in children(elem, "deviation")),
        decision_rule=elem.get("decision-rule", "simple"),
        received=received,
    )


def with_certificate(service: ServiceFile, root: etree._Element, path: str) -> ServiceFile:
    """`service` with the certificate settings of the file's <certificate> element, if any."""
    dev = service.device
    cert = certificate_from_xml(child(root, "certificate"), dev.id, dev.serial, path)
    return dataclasses.replace(service, certificate=cert)
