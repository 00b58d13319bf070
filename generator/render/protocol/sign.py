"""Signing protocols in their approval boxes, and verifying them.

A protocol PDF carries its own signature boxes and date in its keywords (see
`strapcal.render.protocol.document`), so a later signer (QA after the engineer) needs only the
PDF: the n-th signature goes into box n, as an incremental update that keeps
the earlier signatures valid. The signing time is the clock's at the moment of
signing (`strapcal.render.signing.clock`), never the protocol's date or the caller's.
"""

from __future__ import annotations

import datetime as dt
import io
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

with warnings.catch_warnings():  # pyHanko imports cryptography's deprecated DSA
    warnings.simplefilter("ignore")
    from pyhanko.pdf_utils.reader import PdfFileReader
    from strapcal.render.signing import SignatureReport, SignOutcome, sign_pdf, verify_pdf
    from strapcal.render.signing.pades import UNREADABLE


from strapcal.errors import StrapcalError


@dataclass(frozen=True)
class ProtocolMarks:
    """What a protocol PDF says about itself: its date and signature boxes (pt)."""

    date: dt.datetime | None
    boxes: dict[int, tuple[int, tuple[float, float, float, float]]]
    signatures: int


def _keywords(pdf: Path) -> tuple[str, int]:
    """The /Keywords of the PDF's info dictionary and its number of signatures."""
    data = b""
    try:
        data = Path(pdf).read_bytes()
        reader = PdfFileReader(io.BytesIO(data), strict=False)
        info = reader.trailer_view.get("/Info")
        info = info.get_object() if info is not None else None
        words = str(info.get("/Keywords", "")) if info is not None else ""
        return words, len(reader.embedded_signatures)
    except OSError as err:
        raise StrapcalError(str(pdf), "", f"cannot read: {err.strerror}") from None
    except UNREADABLE as err:
        from strapcal.render.signing.places import pdf_place, pdf_reason

        where = pdf_place(data, str(err))
        raise StrapcalError(str(pdf), where, f"not a readable PDF: {pdf_reason(err)}") from None


def protocol_marks(pdf: Path) -> ProtocolMarks:
    """The date and signature boxes a strapcal protocol recorded in its keywords."""
    words, n = _keywords(pdf)
    date, boxes = None, {}
    for item in (w.strip() for w in words.split(",")):
        if item.startswith("strapcal-date:"):
            date = dt.datetime.fromisoformat(item.split(":", 1)[1])
        elif item.startswith("strapcal-sig:"):
            parts = item.split(":")[1:]
            if len(parts) == 6:
                i, page, x0, y0, x1, y1 = parts
                boxes[int(i)] = (int(page), (float(x0), float(y0), float(x1), float(y1)))
    return ProtocolMarks(date, boxes, n)


@dataclass(frozen=True)
class SignRequest:
    """Who signs and why; `field` None names it after the box ("signature-1")."""

    p12: Path
    passphrase: bytes
    signer_label: str
    reason: str
    location: str
    field: str | None = None
    tsa_url: str | None = None


def sign_protocol(pdf_in: Path, pdf_out: Path, req: SignRequest) -> SignOutcome:
    """Sign the next free approval box of a protocol (incremental); returns what was signed."""
    marks = protocol_marks(pdf_in)
    n = marks.signatures
    page, box = marks.boxes.get(n, (-1, None))  # no box: stamp.default_box
    name = req.field or f"signature-{n + 1}"
    return sign_pdf(
        pdf_in,
        pdf_out,
        req.p12,
        req.passphrase,
        name,
        req.reason,
        req.location,
        req.signer_label,
        box=box,
        page=page,
        tsa_url=req.tsa_url,
    )


def verify_protocol(
    pdf: Path, trust: Sequence[Path], crls: Sequence[Path] = ()
) -> list[SignatureReport]:
    """Every signature checked once against all trusted certificates together (offline)."""
    return verify_pdf(pdf, trust, crls)
