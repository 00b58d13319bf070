"""The results header's certificate record: what the service file's <certificate> said.

Copied verbatim (the number already formatted), so a renderer needs only the
results file to print a certificate (ISO/IEC 17025 §7.8.2) and its DCC twin.
"""

from __future__ import annotations

from dataclasses import dataclass

from strapcal.service import ServiceFile
from strapcal.service.certificate import (
    DecisionRule,
    Party,
    ReferenceInstrument,
    StatedEnvironment,
)


@dataclass(frozen=True)
class CertificateRecord:
    """Certificate number, dates (ISO 8601), parties, references, environment (K, %RH),
    deviations in words, the decision rule ("simple" or "guarded", ILAC-G8) and the
    date the item was received ("" when not stated)."""

    number: str
    issued: str
    test_start: str
    test_end: str
    location: str
    laboratory: Party
    customer: Party
    references: tuple[ReferenceInstrument, ...]
    environment: StatedEnvironment
    deviations: tuple[str, ...]
    decision_rule: DecisionRule = "simple"
    received: str = ""


def certificate_record(service: ServiceFile) -> CertificateRecord | None:
    """The record of the service file's certificate settings; None when it has none."""
    c = service.certificate
    if c is None:
        return None
    return CertificateRecord(
        c.number,
        c.issued,
        c.test_start,
        c.test_end,
        c.location,
        c.laboratory,
        c.customer,
        c.references,
        c.environment,
        c.deviations,
        c.decision_rule,
        c.received,
    )
