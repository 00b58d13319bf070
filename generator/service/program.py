"""The test plan as the stand's program: table angles, rates, settle and dwell times.

`strapcal plan SERVICE --format csv|xml` writes this. Angles in deg and rates in
deg/s (what a stand operator types), times in s; the total test time closes it.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from typing import IO

from lxml import etree
from strapcal.service import ServiceFile

PROGRAM_NS = "urn:strapcal:stand-program:1"
COLUMNS = (
    "step",
    "name",
    "kind",
    "psi_i_deg",
    "psi_m_deg",
    "psi_o_deg",
    "rate_dps",
    "total_angle_deg",
    "settle_s",
    "dwell_s",
    "start_s",
)


@dataclass(frozen=True)
class Step:
    """One step of the stand program. Angles deg, rates deg/s, times s.

    `start_s` is when recording starts, counted from the start of the run
    (after this step's settle time).
    """

    step: int
    name: str
    kind: str
    psi_i_deg: float
    psi_m_deg: float
    psi_o_deg: float
    rate_dps: float
    total_angle_deg: float
    settle_s: float
    dwell_s: float
    start_s: float


def _deg(rad: float) -> float:
    # 12 significant digits: keeps 30.0 from printing as 29.999999999999996
    return float(f"{math.degrees(rad):.12g}") + 0.0


def stand_program(service: ServiceFile) -> list[Step]:
    """The plan's positions in run order as stand steps (deg, deg/s, s)."""
    settle = service.plan.settle_time
    clock = 0.0
    steps = []
    for p in service.plan.positions:
        clock += settle
        steps.append(
            Step(
                p.index,
                p.name,
                p.kind,
                _deg(p.psi_i),
                _deg(p.psi_m),
                _deg(p.psi_o),
                _deg(p.rate),
                _deg(p.total_angle),
                settle,
                p.duration,
                round(clock, 9),
            )
        )
        clock += p.duration
    return steps


def total_time(service: ServiceFile) -> float:
    """Total test time in s: every settle time plus every dwell."""
    return sum(service.plan.settle_time + p.duration for p in service.plan.positions)


def _fmt(value: object) -> str:
    return f"{value:.10g}" if isinstance(value, float) else str(value)


def write_program_csv(service: ServiceFile, out: IO[str]) -> None:
    """Write the stand program as CSV to the text stream `out` (one header line, a
    row per step, then a '# total_time_s' comment line)."""
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(COLUMNS)
    for s in stand_program(service):
        writer.writerow([_fmt(getattr(s, c)) for c in COLUMNS])
    out.write(f"# total_time_s,{_fmt(total_time(service))}\n")


def program_tree(service: ServiceFile) -> etree._ElementTree:
    """The stand program as an XML tree in namespace PROGRAM_NS."""
    root = etree.Element(f"{{{PROGRAM_NS}}}stand-program", nsmap={None: PROGRAM_NS})
    root.set("device", service.device.id)
    root.set("serial", service.device.serial)
    root.set("service-sha256", service.sha256)
    root.set("steps", str(len(service.plan.positions)))
    root.set("total-time-s", _fmt(total_time(service)))
    for s in stand_program(service):
        elem = etree.SubElement(root, f"{{{PROGRAM_NS}}}step")
        for c in COLUMNS:
            elem.set(c.replace("_", "-"), _fmt(getattr(s, c)))
    return root.getroottree()


def write_program_xml(service: ServiceFile, out: IO[str]) -> None:
    """Write the stand program as XML (UTF-8 text) to the text stream `out`."""
    text = etree.tostring(
        program_tree(service), pretty_print=True, xml_declaration=False, encoding="unicode"
    )
    out.write('<?xml version="1.0" encoding="UTF-8"?>\n' + text)
