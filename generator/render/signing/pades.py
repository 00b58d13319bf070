"""PAdES signing of a PDF: an incremental update with a visible stamp, optional RFC 3161.

Signing appends an incremental update, so the engineer's signature stays valid
when QA signs after. The signing time is the clock's (`clock.signing_clock`),
never the caller's; `tsa_url` adds an RFC 3161 timestamp token from a time
stamping authority (PAdES B-T), whose time is the trusted one.
"""

from __future__ import annotations

import datetime as dt
import io
import tempfile
from dataclasses import dataclass
from pathlib import Path

from asn1crypto import cms, tsp
from pyhanko.pdf_utils.misc import PdfError
from pyhanko.pdf_utils.reader import PdfFileReader
from pyhanko.pdf_utils.writer import BasePdfFileWriter
from pyhanko.sign import fields, signers
from pyhanko.sign.general import SigningError
from pyhanko.sign.signers.pdf_signer import PdfSigningSession
from pyhanko.sign.timestamps import TimestampRequestError
from pyhanko.sign.validation.pdf_embedded import EmbeddedPdfSignature
from strapcal.atomic import write_bytes
from strapcal.errors import StrapcalError
from strapcal.render.signing.checks import key_usage_problem, validity_problem
from strapcal.render.signing.clock import signing_clock
from strapcal.render.signing.determinism import deterministic_writer, seeded_names, signing_seed
from strapcal.render.signing.identity import load_signer
from strapcal.render.signing.stamp import Box, default_box, stamp_style


@dataclass(frozen=True)
class SignOutcome:
    """What a signature recorded: its field, the clock's time, the TSA's time (or None)."""

    field_name: str
    signing_time: dt.datetime
    timestamp: dt.datetime | None
    tsa_url: str


class _ClockPdfSigner(signers.PdfSigner):
    """PdfSigner that writes one time into both the CMS signingTime and the stamp."""

    def __init__(self, *args: object, signing_time: dt.datetime, **kwargs: object) -> None:
        super().__init__(*args, **kwargs)  # type: ignore[arg-type]
        self._signing_time = signing_time

    def init_signing_session(
        self, pdf_out: BasePdfFileWriter, existing_fields_only: bool = False
    ) -> PdfSigningSession:
        session = super().init_signing_session(pdf_out, existing_fields_only)
        # pyHanko reads its own clock here; one reading keeps stamp and CMS equal
        # (and lets a test pin the clock).
        session.system_time = self._signing_time
        return session


# What pyHanko's reader raises on a damaged file besides PdfError (a missing /Type key, a
# number where a dictionary belongs, an object stream pointing past its end).
UNREADABLE = (PdfError, KeyError, ValueError, TypeError, IndexError, AttributeError)


def read_pdf(path: Path) -> bytes:
    """The bytes of a PDF file, or StrapcalError."""
    try:
        return Path(path).read_bytes()
    except OSError as err:
        raise StrapcalError(str(path), "", f"cannot read: {err.strerror}") from None


def embedded_signatures(data: bytes, path: Path) -> list[EmbeddedPdfSignature]:
    """The PDF's signatures in revision order, or StrapcalError when it is not a PDF."""
    try:
        return list(PdfFileReader(io.BytesIO(data), strict=False).embedded_signatures)
    except UNREADABLE as err:  # pyHanko on a damaged file: a KeyError '/Type' too
        from strapcal.render.signing.places import pdf_place, pdf_reason

        where = pdf_place(data, str(err))
        raise StrapcalError(str(path), where, f"not a readable PDF: {pdf_reason(err)}") from None


def token_time(sig: EmbeddedPdfSignature) -> dt.datetime | None:
    """The genTime of the signature's RFC 3161 timestamp token, None without one."""
    attrs = sig.signer_info["unsigned_attrs"]
    if not attrs or attrs.native is None:
        return None
    for attr in attrs:
        if attr["type"].native == "signature_time_stamp_token":
            token: cms.ContentInfo = attr["values"][0]
            content = token["content"]["encap_content_info"]["content"]
            info = tsp.TSTInfo.load(content.parsed.dump() if content.parsed else content.native)
            return info["gen_time"].native
    return None


def sign_pdf(
    pdf_in: Path,
    pdf_out: Path,
    p12: Path,
    passphrase: bytes,
    field_name: str,
    reason: str,
    location: str,
    signer_label: str,
    box: Box | None = None,
    page: int = -1,
    tsa_url: str | None = None,
) -> SignOutcome:
    """Add a PAdES signature (incremental update) with a visible stamp, at the clock's time.

    `box` is (x1, y1, x2, y2) in pt from the page's bottom-left (e.g. from
    `typst_compile.signature_boxes`); `page` is 0-based, -1 the last page.
    Refuses a key whose certificate may not sign (key usage, CA) or is not
    valid now. `tsa_url` (http) embeds an RFC 3161 timestamp (PAdES B-T).
    Writes `pdf_out` atomically; it may be `pdf_in`.
    """
    signer = load_signer(p12, passphrase)
    when = signing_clock()
    problem = key_usage_problem(signer.signing_cert) or validity_problem(
        signer.signing_cert, when, "the signer's certificate"
    )
    if problem:
        raise StrapcalError(str(p12), "", f"cannot sign: {problem}")
    data = read_pdf(pdf_in)
    existing = embedded_signatures(data, pdf_in)
    meta = signers.PdfSignatureMetadata(
        field_name=field_name,
        reason=reason,
        location=location,
        name=signer_label,
        md_algorithm="sha256",
        subfilter=fields.SigSeedSubFilter.PADES,
    )
    rect = box or default_box(len(existing))
    # pyHanko hints the box as ints; a PDF rectangle takes reals, and the stamp's is.
    spec = fields.SigFieldSpec(field_name, on_page=page, box=rect)  # type: ignore[arg-type]
    assert signer.signing_cert is not None  # the PKCS#12 loader keeps the certificate
    cn = signer.signing_cert.subject.native.get("common_name", "")
    lines = [
        signer_label,
        cn,
        when.strftime("%Y-%m-%d %H:%M:%S UTC"),
        f"{reason} \u2014 {location}" if location else reason,
    ]
    stamper = None
    if tsa_url:  # only here: pyHanko's HTTP client loads `requests` (a dependency of ours)
        from pyhanko.sign.timestamps.requests_client import RequestsHTTPTimeStamper

        stamper = RequestsHTTPTimeStamper(tsa_url, timeout=20)
    out = io.BytesIO()
    with tempfile.TemporaryDirectory(prefix="strapcal-sign-") as tmp:
        style = stamp_style(lines, rect, when, Path(tmp))
        pdf_signer = _ClockPdfSigner(
            meta,
            signer,
            timestamper=stamper,
            stamp_style=style,
            new_field_spec=spec,
            signing_time=when,
        )
        seed = signing_seed(data, field_name, when)
        try:
            with seeded_names(seed):  # same inputs and time → same bytes
                pdf_signer.sign_pdf(deterministic_writer(io.BytesIO(data), seed, when), output=out)
        except (PdfError, SigningError) as err:
            raise StrapcalError(str(pdf_in), f"field {field_name}", f"cannot sign: {err}") from None
        except (TimestampRequestError, OSError) as err:
            raise StrapcalError(f"--tsa {tsa_url}", "", f"no timestamp: {err}") from None
    signed = out.getvalue()
    stamp_time = token_time(embedded_signatures(signed, pdf_in)[-1]) if tsa_url else None
    Path(pdf_out).parent.mkdir(parents=True, exist_ok=True)
    write_bytes(Path(pdf_out), signed)
    return SignOutcome(field_name, when, stamp_time, tsa_url or "")
