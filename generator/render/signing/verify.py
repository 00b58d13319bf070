"""Verification of a PDF's signatures, with the reason in words when one fails.

Each signature is checked at its own time — the RFC 3161 token's genTime when
it has one (PAdES B-T), else the signer's claimed signingTime: the signer's
certificate must be valid then and allowed to sign documents (key usage), the
trust anchors must be CA certificates valid then, no given CRL may list the
certificate as revoked by then, and each signature must be no earlier than the
one before it (QA signs after the engineer). Offline: nothing is fetched.
"""

from __future__ import annotations

import dataclasses
import datetime as dt
import logging
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from asn1crypto import x509 as asn1_x509
from pyhanko.pdf_utils.misc import PdfError
from pyhanko.sign.validation import validate_pdf_signature
from pyhanko.sign.validation.errors import SignatureValidationError
from pyhanko.sign.validation.pdf_embedded import EmbeddedPdfSignature
from pyhanko.sign.validation.settings import KeyUsageConstraints
from pyhanko.sign.validation.status import PdfSignatureStatus
from pyhanko.sign.validation.status import SignatureCoverageLevel as Level
from pyhanko_certvalidator import ValidationContext
from strapcal.errors import StrapcalError
from strapcal.render.signing.checks import (
    SIGNING_USAGES,
    Crl,
    anchor_problem,
    common_name,
    key_usage_problem,
    load_crl,
    load_pem,
    revocation_problem,
    validity_problem,
)
from strapcal.render.signing.pades import embedded_signatures, read_pdf, token_time

_USAGE = KeyUsageConstraints(key_usage=set(SIGNING_USAGES), match_all_key_usages=False)
_FUTURE_SLACK = dt.timedelta(minutes=5)  # clock skew tolerated between signer and verifier


@dataclass(frozen=True)
class SignatureReport:
    """What verification found for one signature.

    `signing_time` is the signer's claim, `timestamp` the TSA's genTime (None
    without a token). `coverage` is "whole document", "earlier revision" (later
    incremental updates follow it; `modification` says what kind) or "partial".
    `ok` is the bottom line; `reason` says why not (empty when ok).
    """

    field_name: str
    signer_cn: str
    signing_time: dt.datetime | None
    timestamp: dt.datetime | None
    intact: bool
    valid: bool
    trusted: bool
    coverage: str
    modification: str
    ok: bool
    reason: str


def _coverage(status: PdfSignatureStatus) -> str:
    names: dict[Level | None, str] = {
        Level.ENTIRE_FILE: "whole document",
        Level.ENTIRE_REVISION: "earlier revision",
    }
    return names.get(getattr(status, "coverage", None), "partial")


def _anchor_reason(
    sig: EmbeddedPdfSignature, rejected: list[tuple[asn1_x509.Certificate, str]]
) -> str:
    """The reason of a refused anchor the signature would have chained to, else ""."""
    issuers = {sig.signer_cert.issuer.dump()} | {c.issuer.dump() for c in sig.other_embedded_certs}
    for cert, problem in rejected:
        if cert.dump() == sig.signer_cert.dump() or cert.subject.dump() in issuers:
            return problem
    return ""


def _issuer(
    sig: EmbeddedPdfSignature, anchors: list[asn1_x509.Certificate]
) -> asn1_x509.Certificate | None:
    for cert in list(sig.other_embedded_certs) + anchors:
        if cert.subject.dump() == sig.signer_cert.issuer.dump():
            return cert
    return None


def _check(
    sig: EmbeddedPdfSignature, anchors: list[asn1_x509.Certificate], crls: list[Crl]
) -> SignatureReport:
    """Validate one embedded signature at its own time into a SignatureReport."""
    claimed, stamped = sig.self_reported_timestamp, token_time(sig)
    when = stamped or claimed or dt.datetime.now(dt.UTC)
    rejected = [(a, anchor_problem(a)) for a in anchors]
    rejected = [(a, p or validity_problem(a, when, "the trust anchor")) for a, p in rejected]
    usable = [a for a, p in rejected if not p]
    rejected = [
        (a, p if p.startswith("untrusted anchor") else f"untrusted anchor: {p}")
        for a, p in rejected
        if p
    ]
    context = ValidationContext(trust_roots=usable, allow_fetching=False, moment=when)
    cn = common_name(sig.signer_cert)
    try:
        status = validate_pdf_signature(sig, context, context, key_usage_settings=_USAGE)
    except (SignatureValidationError, PdfError, ValueError) as err:
        return SignatureReport(
            sig.field_name,
            cn,
            claimed,
            stamped,
            False,
            False,
            False,
            "partial",
            "",
            False,
            f"cannot validate: {err}",
        )
    reasons = []
    if not status.intact:
        from strapcal.render.signing.places import byte_ranges

        signed = byte_ranges(sig.sig_object.get("/ByteRange"))
        reasons.append(
            "the signed bytes were changed (digest mismatch"
            + (f" over {signed}, its /ByteRange)" if signed else ")")
        )
    elif not status.valid:
        reasons.append("the cryptographic signature does not verify")
    own = [
        key_usage_problem(sig.signer_cert),
        validity_problem(sig.signer_cert, when, "the signer's certificate"),
        revocation_problem(sig.signer_cert, _issuer(sig, anchors), crls, when),
    ]
    reasons += [p for p in own if p]
    if when > dt.datetime.now(dt.UTC) + _FUTURE_SLACK:
        reasons.append(f"time in the future: signed {when.isoformat()}")
    if not status.trusted and not any(own):
        reasons.append(
            _anchor_reason(sig, rejected) or "does not chain to a trusted CA certificate"
        )
    ts = status.timestamp_validity
    if stamped is not None and (ts is None or not (ts.intact and ts.valid and ts.trusted)):
        reasons.append("timestamp token broken or its TSA untrusted")
    if _coverage(status) == "partial":
        reasons.append("the signature does not cover the whole revision")
    if status.docmdp_ok is False:
        level = getattr(status.modification_level, "name", "unknown")
        reasons.append(f"later changes are not allowed ({level})")
    mod = status.modification_level.name.lower() if status.modification_level else ""
    ok = not reasons and status.bottom_line
    return SignatureReport(
        sig.field_name,
        cn,
        claimed,
        stamped,
        status.intact,
        status.valid,
        status.trusted and not any(own),
        _coverage(status),
        mod,
        ok,
        "; ".join(reasons),
    )


def _in_order(reports: list[SignatureReport]) -> list[SignatureReport]:
    """Mark a signature whose time precedes the previous signature's (revision order)."""
    out: list[SignatureReport] = []
    for r in reports:
        if out:
            prev = out[-1]
            t, tp = r.timestamp or r.signing_time, prev.timestamp or prev.signing_time
            if t is not None and tp is not None and t < tp:
                why = f"out of order: signed {t.isoformat()}, before {prev.field_name}"
                why += f" ({tp.isoformat()})"
                reason = "; ".join(x for x in (r.reason, why) if x)
                r = dataclasses.replace(r, ok=False, reason=reason)
        out.append(r)
    return out


def verify_pdf(
    pdf: Path, trust_pem: Path | Sequence[Path], crl_files: Sequence[Path] = ()
) -> list[SignatureReport]:
    """Verify every signature of `pdf` against the trusted CA certificate(s) `trust_pem`.

    Several anchors (the engineer's, QA's and the TSA's CAs) are checked together;
    `crl_files` (PEM or DER) are consulted for revocation. An unsigned PDF gives an
    empty list. Raises StrapcalError when the files cannot be read.
    """
    paths = [trust_pem] if isinstance(trust_pem, (str, Path)) else list(trust_pem)
    if not paths:
        raise StrapcalError(str(pdf), "", "give at least one trusted certificate")
    anchors = [load_pem(Path(t)) for t in paths]
    crls = [load_crl(Path(c)) for c in crl_files]
    sigs = embedded_signatures(read_pdf(pdf), Path(pdf))
    # pyHanko logs a traceback when a path cannot be built; the report says it in words.
    log = logging.getLogger("pyhanko")
    level = log.level
    log.setLevel(logging.CRITICAL)
    try:
        return _in_order([_check(sig, anchors, crls) for sig in sigs])
    finally:
        log.setLevel(level)


__all__ = ["SignatureReport", "verify_pdf"]
