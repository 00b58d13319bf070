"""Certificate checks behind `verify` and `sign`, each returning the reason in words.

Every function takes asn1crypto certificates (what pyHanko hands out) and a
time (UTC) and returns "" when the check passes, else the reason — so a report
can say "expired" or "key usage" instead of a bare "does not chain".
"""

from __future__ import annotations

import datetime as dt
from dataclasses import dataclass
from pathlib import Path

from asn1crypto import x509 as asn1_x509
from cryptography import x509
from cryptography.exceptions import InvalidSignature
from cryptography.hazmat.primitives import serialization
from strapcal.errors import StrapcalError

# RFC 5280 4.2.1.3: a signature on a document needs one of these (ETSI EN 319 412-2 4.3.2).
SIGNING_USAGES = frozenset({"digital_signature", "non_repudiation"})


def common_name(cert: asn1_x509.Certificate) -> str:
    """The certificate subject's CN (empty when it has none)."""
    return str(cert.subject.native.get("common_name", ""))


def validity(cert: asn1_x509.Certificate) -> tuple[dt.datetime, dt.datetime]:
    """(notBefore, notAfter) of `cert`, UTC."""
    v = cert["tbs_certificate"]["validity"]
    return v["not_before"].native, v["not_after"].native


def _stamp(t: dt.datetime) -> str:
    return t.astimezone(dt.UTC).strftime("%Y-%m-%d %H:%M:%S UTC")


def validity_problem(cert: asn1_x509.Certificate, when: dt.datetime, what: str) -> str:
    """ "expired"/"not yet valid" when `when` lies outside `cert`'s validity, else ""."""
    start, end = validity(cert)
    if when < start:
        return (
            f"not yet valid: {what} {common_name(cert)!r} starts {_stamp(start)}, "
            f"signed {_stamp(when)}"
        )
    if when > end:
        return f"expired: {what} {common_name(cert)!r} ended {_stamp(end)}, signed {_stamp(when)}"
    return ""


def key_usage_problem(cert: asn1_x509.Certificate) -> str:
    """ "key usage: …" unless the certificate may sign documents (and is not a CA's)."""
    usages = set(cert.key_usage_value.native) if cert.key_usage_value is not None else set()
    if cert.ca:
        return f"key usage: {common_name(cert)!r} is a CA certificate, not a signer's"
    if not usages & SIGNING_USAGES:
        listed = ", ".join(sorted(usages)) or "none stated"
        return (
            f"key usage: {common_name(cert)!r} allows {listed}, "
            "not digitalSignature or nonRepudiation"
        )
    return ""


def anchor_problem(cert: asn1_x509.Certificate) -> str:
    """ "untrusted anchor: …" unless `cert` is a CA certificate allowed to sign certificates."""
    usages = set(cert.key_usage_value.native) if cert.key_usage_value is not None else set()
    if not cert.ca or (cert.key_usage_value is not None and "key_cert_sign" not in usages):
        return f"untrusted anchor: {common_name(cert)!r} is not a CA certificate"
    return ""


def load_pem(path: Path) -> asn1_x509.Certificate:
    """A PEM certificate as asn1crypto, or StrapcalError naming the file."""
    try:
        data = Path(path).read_bytes()
    except OSError as err:
        raise StrapcalError(str(path), "", f"cannot read the file: {err.strerror}") from None
    try:
        cert = x509.load_pem_x509_certificate(data)
    except ValueError:
        # the library's text is a link to its FAQ and a parser state: say what is wrong
        from strapcal.render.signing.places import pem_place

        raise StrapcalError(
            str(path),
            pem_place(data),
            "not a PEM certificate: no readable '-----BEGIN CERTIFICATE-----' block "
            "(damaged, truncated or another kind of file)",
        ) from None
    return asn1_x509.Certificate.load(cert.public_bytes(serialization.Encoding.DER))


@dataclass(frozen=True)
class Crl:
    """A certificate revocation list read from a file (RFC 5280 5)."""

    path: Path
    crl: x509.CertificateRevocationList


def load_crl(path: Path) -> Crl:
    """A CRL file (PEM or DER), or StrapcalError naming the file."""
    try:
        data = Path(path).read_bytes()
    except OSError as err:
        raise StrapcalError(str(path), "", f"cannot read: {err.strerror}") from None
    try:
        crl = (
            x509.load_pem_x509_crl(data)
            if data.lstrip().startswith(b"-----")
            else x509.load_der_x509_crl(data)
        )
    except ValueError as err:
        raise StrapcalError(str(path), "", f"not a CRL: {err}") from None
    return Crl(Path(path), crl)


def revocation_problem(
    cert: asn1_x509.Certificate,
    issuer: asn1_x509.Certificate | None,
    crls: list[Crl],
    when: dt.datetime,
) -> str:
    """ "revoked: …" when a CRL signed by `cert`'s issuer lists it as revoked by `when`."""
    if issuer is None:
        return ""
    issuer_c = x509.load_der_x509_certificate(issuer.dump())
    for c in crls:
        if c.crl.issuer != issuer_c.subject:
            continue
        try:
            if not c.crl.is_signature_valid(issuer_c.public_key()):  # type: ignore[arg-type]
                continue  # not this issuer's list: it says nothing about the certificate
        except (InvalidSignature, TypeError):
            continue
        entry = c.crl.get_revoked_certificate_by_serial_number(cert.serial_number)
        if entry is not None and entry.revocation_date_utc <= when:
            return (
                f"revoked: {common_name(cert)!r} since {_stamp(entry.revocation_date_utc)} "
                f"({c.path.name})"
            )
    return ""
