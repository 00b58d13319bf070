"""PAdES signatures on protocols: a demo identity, signing, verification.

Signing appends an incremental update, so the engineer's signature stays valid
when QA signs after. The visible stamp is typeset by Typst (the fonts
of the protocol, Cyrillic included) and imported as the field's appearance:
pyHanko's own text stamps need the base-14 fonts (no Cyrillic) or the optional
uharfbuzz dependency.
"""

from __future__ import annotations

import datetime as dt
import getpass
import io
import logging
import os
import sys
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from asn1crypto import x509 as asn1_x509
from cryptography import x509
from cryptography.hazmat.primitives import hashes, serialization
from cryptography.hazmat.primitives.asymmetric import rsa
from cryptography.hazmat.primitives.serialization import pkcs12
from cryptography.x509.oid import NameOID
from pyhanko import stamp
from pyhanko.pdf_utils import layout
from pyhanko.pdf_utils.incremental_writer import IncrementalPdfFileWriter
from pyhanko.pdf_utils.misc import PdfError
from pyhanko.pdf_utils.reader import PdfFileReader
from pyhanko.pdf_utils.writer import BasePdfFileWriter
from pyhanko.sign import fields, signers
from pyhanko.sign.general import SigningError
from pyhanko.sign.signers.pdf_signer import PdfSigningSession
from pyhanko.sign.validation import validate_pdf_signature
from pyhanko.sign.validation.errors import SignatureValidationError
from pyhanko.sign.validation.pdf_embedded import EmbeddedPdfSignature
from pyhanko.sign.validation.status import PdfSignatureStatus
from pyhanko.sign.validation.status import SignatureCoverageLevel as Level
from pyhanko_certvalidator import ValidationContext
from strapcal.atomic import write_bytes
from strapcal.errors import StrapcalError
from strapcal.render.typst.compile import compile_pdf
from strapcal.render.typst.escape import markup

DEMO_MARK = "DEMO \u2014 not for release"
# A fixed validity window: a demo certificate must not depend on the clock.
_VALID_FROM = dt.datetime(2020, 1, 1, tzinfo=dt.UTC)
_VALID_UNTIL = dt.datetime(2050, 1, 1, tzinfo=dt.UTC)
_BOX_SIZE = (230.0, 56.0)  # pt: default stamp box when the caller gives none


def read_passphrase(env: str = "STRAPCAL_SIGN_PASSPHRASE") -> bytes:
    """The PKCS#12 passphrase from the environment variable `env`, else a prompt.

    Never from the command line (it would show in `ps` and shell history).
    Raises StrapcalError when neither is available (no terminal).
    """
    value = os.environ.get(env)
    if value is not None:
        return value.encode("utf-8")
    if not sys.stdin.isatty():
        raise StrapcalError(env, "", "passphrase not set and no terminal to ask on")
    return getpass.getpass("PKCS#12 passphrase: ").encode("utf-8")


def _name(common_name: str, unit: str) -> x509.Name:
    """A subject marked as a demo identity (X.520 limits CN and OU to 64 characters)."""
    if not 0 < len(common_name) <= 64 or len(unit) > 64:
        raise StrapcalError(
            "", "demo identity", f"name too long for a certificate: {common_name!r}"
        )
    attrs = [
        x509.NameAttribute(NameOID.COMMON_NAME, common_name),
        x509.NameAttribute(NameOID.ORGANIZATION_NAME, f"strapcal {DEMO_MARK}"),
    ]
    if unit:
        attrs.append(x509.NameAttribute(NameOID.ORGANIZATIONAL_UNIT_NAME, unit))
    return x509.Name(attrs)


def _certificate(
    subject: x509.Name,
    issuer: x509.Name,
    key: rsa.RSAPrivateKey,
    signing_key: rsa.RSAPrivateKey,
    ca: bool,
    serial: int,
) -> x509.Certificate:
    """A certificate for `key`, signed by `signing_key`; CA or end-entity signer."""
    usage = x509.KeyUsage(
        digital_signature=not ca,
        content_commitment=not ca,
        key_encipherment=False,
        data_encipherment=False,
        key_agreement=False,
        key_cert_sign=ca,
        crl_sign=ca,
        encipher_only=False,
        decipher_only=False,
    )
    builder = (
        x509.CertificateBuilder()
        .subject_name(subject)
        .issuer_name(issuer)
        .public_key(key.public_key())
        .serial_number(serial)
        .not_valid_before(_VALID_FROM)
        .not_valid_after(_VALID_UNTIL)
        .add_extension(x509.BasicConstraints(ca=ca, path_length=0 if ca else None), critical=True)
        .add_extension(usage, critical=True)
        .add_extension(x509.SubjectKeyIdentifier.from_public_key(key.public_key()), critical=False)
    )
    return builder.sign(signing_key, hashes.SHA256())


def make_demo_identity(
    out_dir: Path, name: str, passphrase: bytes | None = None
) -> tuple[Path, Path]:
    """Create a demo CA and signer: returns (PKCS#12 path, CA certificate PEM path).

    The signer's subject is "`name` (DEMO — not for release)". The keys are new
    random RSA-2048 keys each call (key generation cannot be seeded); the
    certificates are valid 2020–2050. `passphrase` defaults to `read_passphrase()`.
    """
    secret = read_passphrase() if passphrase is None else passphrase
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    ca_key = rsa.generate_private_key(public_exponent=65537, key_size=2048)
    key = rsa.generate_private_key(public_exponent=65537, key_size=2048)
    # A CA of its own per identity, named after the signer, so two demo CAs
    # never share a subject (path building would confuse them).
    ca_name = _name("strapcal demo CA", f"for {name}")
    ca_cert = _certificate(ca_name, ca_name, ca_key, ca_key, ca=True, serial=1)
    cert = _certificate(
        _name(f"{name} ({DEMO_MARK})", ""), ca_name, key, ca_key, ca=False, serial=2
    )
    p12 = pkcs12.serialize_key_and_certificates(
        name.encode("utf-8"), key, cert, [ca_cert], serialization.BestAvailableEncryption(secret)
    )
    stem = "".join(c if c.isalnum() else "-" for c in name).strip("-").lower() or "signer"
    p12_path, pem_path = out_dir / f"{stem}.p12", out_dir / f"{stem}-ca.pem"
    write_bytes(p12_path, p12)
    write_bytes(pem_path, ca_cert.public_bytes(serialization.Encoding.PEM))
    return p12_path, pem_path


def _stamp_pdf(
    lines: list[str], box: tuple[float, float, float, float], when: dt.datetime
) -> bytes:
    """A one-page PDF of the box's size holding the stamp text (first line bold)."""
    w, h = box[2] - box[0], box[3] - box[1]
    body = " \\\n".join([f"*{markup(lines[0])}*"] + [markup(x) for x in lines[1:]])
    # The margin keeps the frame's stroke (centred on the edge) on the page.
    src = (
        f"#set page(width: {w:.3f}pt, height: {h:.3f}pt, margin: 0.6pt)\n"
        f'#set text(font: "Libertinus Serif", size: {min(8.0, h / 6.2):.2f}pt)\n'
        f'#rect(width: 100%, height: 100%, inset: 4pt, stroke: 0.8pt + rgb("#1f3b73"))[{body}]\n'
    )
    return compile_pdf(src, date=when)


def _stamp_style(
    lines: list[str], box: tuple[float, float, float, float], when: dt.datetime, workdir: Path
) -> stamp.StaticStampStyle:
    """The visible stamp as a static appearance imported from a Typst page."""
    path = workdir / "stamp.pdf"
    path.write_bytes(_stamp_pdf(lines, box, when))
    # No margins: the Typst page already has the box's size, so it fills it 1:1.
    fit = layout.SimpleBoxLayoutRule(
        x_align=layout.AxisAlignment.ALIGN_MID,
        y_align=layout.AxisAlignment.ALIGN_MID,
        margins=layout.Margins.uniform(0),
    )
    return stamp.StaticStampStyle.from_pdf_file(str(path), border_width=0, background_layout=fit)


def _default_box(n_existing: int) -> tuple[float, float, float, float]:
    """Stamp box (pt) for a PDF without approval-block boxes: page bottom, two per row."""
    w, h = _BOX_SIZE
    x = 57.0 + (n_existing % 2) * (w + 12.0)
    y = 70.0 + (n_existing // 2) * (h + 8.0)
    return (x, y, x + w, y + h)


def _load_signer(p12: Path, passphrase: bytes) -> signers.SimpleSigner:
    """The signer from a PKCS#12 file; a wrong passphrase is a user error."""
    try:
        signer = signers.SimpleSigner.load_pkcs12(str(p12), passphrase=passphrase)
    except (OSError, ValueError) as err:
        raise StrapcalError(str(p12), "", f"cannot open the PKCS#12 file: {err}") from None
    if signer is None:  # pyHanko logs and returns None on a bad passphrase
        raise StrapcalError(str(p12), "", "cannot open the PKCS#12 file (wrong passphrase?)")
    return signer


class _FixedTimePdfSigner(signers.PdfSigner):
    """PdfSigner with an explicit signing time (pyHanko takes the clock otherwise)."""

    def __init__(self, *args: object, signing_time: dt.datetime, **kwargs: object) -> None:
        super().__init__(*args, **kwargs)  # type: ignore[arg-type]
        self._signing_time = signing_time

    def init_signing_session(
        self, pdf_out: BasePdfFileWriter, existing_fields_only: bool = False
    ) -> PdfSigningSession:
        session = super().init_signing_session(pdf_out, existing_fields_only)
        # The session's system_time becomes the CMS signingTime and the stamp's
        # time; pyHanko has no public way to set it.
        session.system_time = self._signing_time
        return session


def _read_pdf(path: Path) -> bytes:
    """The bytes of a PDF file, or StrapcalError."""
    try:
        return Path(path).read_bytes()
    except OSError as err:
        raise StrapcalError(str(path), "", f"cannot read: {err.strerror}") from None


def _count_signatures(data: bytes, path: Path) -> int:
    """How many signatures the PDF already has (to place a default stamp box)."""
    try:
        return len(PdfFileReader(io.BytesIO(data)).embedded_signatures)
    except PdfError as err:
        raise StrapcalError(str(path), "", f"not a readable PDF: {err}") from None


def sign_pdf(
    pdf_in: Path,
    pdf_out: Path,
    p12: Path,
    passphrase: bytes,
    field_name: str,
    reason: str,
    location: str,
    signer_label: str,
    timestamp: dt.datetime,
    box: tuple[float, float, float, float] | None = None,
    page: int = -1,
) -> None:
    """Add a PAdES signature (incremental update) with a visible stamp.

    `box` is (x1, y1, x2, y2) in pt from the page's bottom-left (e.g. from
    `typst_compile.signature_boxes`); `page` is 0-based, -1 the last page.
    `timestamp` is the signing time written into the signature (naive = UTC),
    never the clock. Writes `pdf_out` atomically; it may be `pdf_in`.
    """
    when = timestamp if timestamp.tzinfo else timestamp.replace(tzinfo=dt.UTC)
    signer = _load_signer(p12, passphrase)
    data = _read_pdf(pdf_in)
    meta = signers.PdfSignatureMetadata(
        field_name=field_name,
        reason=reason,
        location=location,
        name=signer_label,
        md_algorithm="sha256",
        subfilter=fields.SigSeedSubFilter.PADES,
    )
    rect = box or _default_box(_count_signatures(data, pdf_in))
    # pyHanko hints the box as ints; a PDF rectangle takes reals, and the stamp's is.
    spec = fields.SigFieldSpec(field_name, on_page=page, box=rect)  # type: ignore[arg-type]
    assert signer.signing_cert is not None  # _load_signer keeps the PKCS#12 certificate
    cn = signer.signing_cert.subject.native.get("common_name", "")
    lines = [
        signer_label,
        cn,
        when.astimezone(dt.UTC).strftime("%Y-%m-%d %H:%M:%S UTC"),
        f"{reason} \u2014 {location}" if location else reason,
    ]
    out = io.BytesIO()
    with tempfile.TemporaryDirectory(prefix="strapcal-sign-") as tmp:
        style = _stamp_style(lines, rect, when, Path(tmp))
        pdf_signer = _FixedTimePdfSigner(
            meta, signer, stamp_style=style, new_field_spec=spec, signing_time=when
        )
        try:
            pdf_signer.sign_pdf(IncrementalPdfFileWriter(io.BytesIO(data)), output=out)
        except (PdfError, SigningError) as err:
            raise StrapcalError(str(pdf_in), f"field {field_name}", f"cannot sign: {err}") from None
    Path(pdf_out).parent.mkdir(parents=True, exist_ok=True)
    write_bytes(Path(pdf_out), out.getvalue())


@dataclass(frozen=True)
class SignatureReport:
    """What verification found for one signature.

    `coverage` is "whole document", "earlier revision" (later incremental
    updates follow it; `modification` says what kind) or "partial".
    `ok` is the bottom line; `reason` says why not (empty when ok).
    """

    field_name: str
    signer_cn: str
    signing_time: dt.datetime | None
    intact: bool
    valid: bool
    trusted: bool
    coverage: str
    modification: str
    ok: bool
    reason: str


def _coverage(status: PdfSignatureStatus) -> str:
    """The coverage level in words."""
    names: dict[Level | None, str] = {
        Level.ENTIRE_FILE: "whole document",
        Level.ENTIRE_REVISION: "earlier revision",
    }
    return names.get(getattr(status, "coverage", None), "partial")


def _failure(status: PdfSignatureStatus) -> str:
    """Why a signature is not OK, in words (empty when it is)."""
    reasons = []
    if not status.intact:
        reasons.append("the signed bytes were changed (digest mismatch)")
    elif not status.valid:
        reasons.append("the cryptographic signature does not verify")
    if not status.trusted:
        reasons.append("the signer's certificate does not chain to the trusted certificate")
    if _coverage(status) == "partial":
        reasons.append("the signature does not cover the whole revision")
    if status.docmdp_ok is False:
        level = getattr(status.modification_level, "name", "unknown")
        reasons.append(f"later changes are not allowed ({level})")
    return "; ".join(reasons)


def _report(sig: EmbeddedPdfSignature, context: ValidationContext) -> SignatureReport:
    """Validate one embedded signature into a SignatureReport."""
    try:
        status = validate_pdf_signature(sig, context)
    except (SignatureValidationError, PdfError, ValueError) as err:
        return SignatureReport(
            sig.field_name,
            "",
            None,
            False,
            False,
            False,
            "partial",
            "",
            False,
            f"cannot validate: {err}",
        )
    reason = _failure(status)
    cn = status.signing_cert.subject.native.get("common_name", "")
    mod = status.modification_level.name.lower() if status.modification_level else ""
    return SignatureReport(
        sig.field_name,
        cn,
        status.signer_reported_dt,
        status.intact,
        status.valid,
        status.trusted,
        _coverage(status),
        mod,
        not reason and status.bottom_line,
        reason,
    )


def _anchor(pem: Path) -> asn1_x509.Certificate:
    try:
        cert = x509.load_pem_x509_certificate(Path(pem).read_bytes())
    except (OSError, ValueError) as err:
        raise StrapcalError(str(pem), "", f"not a PEM certificate: {err}") from None
    return asn1_x509.Certificate.load(cert.public_bytes(serialization.Encoding.DER))


def verify_pdf(pdf: Path, trust_pem: Path | Sequence[Path]) -> list[SignatureReport]:
    """Verify every signature of `pdf` against the trusted certificate(s) `trust_pem`.

    Several anchors (the engineer's and QA's CAs) are checked together, once per
    signature. Offline: no revocation fetching. An unsigned PDF gives an empty
    list. Raises StrapcalError when the files cannot be read.
    """
    anchors = [trust_pem] if isinstance(trust_pem, (str, Path)) else list(trust_pem)
    if not anchors:
        raise StrapcalError(str(pdf), "", "give at least one trusted certificate")
    context = ValidationContext(trust_roots=[_anchor(t) for t in anchors], allow_fetching=False)
    try:
        reader = PdfFileReader(io.BytesIO(_read_pdf(pdf)), strict=False)
        sigs = reader.embedded_signatures
    except PdfError as err:
        raise StrapcalError(str(pdf), "", f"not a readable PDF: {err}") from None
    # pyHanko logs a traceback when a path cannot be built; the report says it in words.
    log = logging.getLogger("pyhanko")
    level = log.level
    log.setLevel(logging.CRITICAL)
    try:
        return [_report(sig, context) for sig in sigs]
    finally:
        log.setLevel(level)
