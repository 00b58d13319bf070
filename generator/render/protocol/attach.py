"""The protocol's PDF attachments: the results file and its DCC twin (PDF/A-3 "Data").

PDF/A-3 allows embedded files when each has a MIME type and a relationship to
the document; a reader extracts them (pdfdetach) byte for byte.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Literal

from strapcal.render.dcc.write import dcc_bytes
from strapcal.render.typst.escape import string
from strapcal.results import Results

RESULTS_NAME = "results.xml"
DCC_NAME = "dcc.xml"
PDF_STANDARD = "a-3b"  # PDF/A-3b: archivable, with attachments


@dataclass(frozen=True)
class Attachments:
    """Files to embed (name → bytes), the Typst lines that embed them, the DCC (or None)."""

    files: dict[str, bytes]
    typst: str
    dcc: bytes | None


def _line(name: str, relationship: str, description: str) -> str:
    return (
        f"#pdf.attach({string(name)}, relationship: {string(relationship)}, "
        f'mime-type: "application/xml", description: {string(description)})\n'
    )


def attachments(r: Results, results_file: bytes, lang: str) -> Attachments:
    """The results file (the protocol's source) and, with a certificate, its DCC, whose
    mandatory language is the protocol's `lang` (a Russian protocol of an English
    results file attaches a DCC that is Russian first)."""
    c = r.header.certificate
    language: Literal["ru", "en"] = "ru" if lang == "ru" else "en"  # i18n has checked it
    protocol = replace(r.header.protocol, language=language)
    certified = replace(r, header=replace(r.header, protocol=protocol))
    dcc = dcc_bytes(certified) if c is not None and c.laboratory.country else None
    files = {RESULTS_NAME: results_file}
    lines = _line(RESULTS_NAME, "source", "strapcal results file")
    if dcc is not None:
        files[DCC_NAME] = dcc
        lines += _line(DCC_NAME, "data", f"Digital Calibration Certificate {c.number}")  # type: ignore[union-attr]
    return Attachments(files, lines, dcc)
