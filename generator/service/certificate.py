"""What a calibration certificate needs from the service file (ISO/IEC 17025 §7.8.2).

The laboratory, the customer, the date(s) and place of test, the stand and every
reference instrument with its own certificate and due date, the environment the
lab recorded, deviations from the procedure, the decision rule, and the pattern
that numbers the certificate. All dates ISO 8601 (YYYY-MM-DD); temperatures K.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

DecisionRule = Literal["simple", "guarded"]


@dataclass(frozen=True)
class Party:
    """A laboratory or a customer: name, address, accreditation (the lab's, may be empty),
    country (ISO 3166-1 alpha-2, may be empty; the DCC needs the lab's)."""

    name: str
    address: str = ""
    accreditation: str = ""
    country: str = ""


@dataclass(frozen=True)
class ReferenceInstrument:
    """The stand or a reference instrument with its own calibration certificate.

    `role` e.g. "stand", "thermometer"; `due` the date its calibration expires.
    """

    role: str
    name: str
    serial: str
    certificate: str
    due: str


@dataclass(frozen=True)
class StatedEnvironment:
    """Ambient conditions the lab recorded during the test: K and % relative humidity."""

    temperature_min: float | None = None
    temperature_max: float | None = None
    humidity_min: float | None = None
    humidity_max: float | None = None


@dataclass(frozen=True)
class CertificateSettings:
    """The <certificate> element: numbering, parties, test, references, deviations, rule.

    `number` is the certificate number already formatted from the pattern.
    `issued` is the date of issue ("" when the file gives none); `received` the date
    the item was received by the laboratory ("" when not stated).
    """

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
