"""Signing identities: the passphrase, demo certificates, loading a PKCS#12 signer.

A demo identity is a CA of its own and an end-entity signer certificate marked
DEMO; `issue_certificate` also makes the odd certificates the tests need
(expired, CA-only, keyEncipherment-only) so `verify` can be shown refusing them.
"""

from __future__ import annotations

import datetime as dt
import getpass
import logging
import os
import sys
from dataclasses import dataclass
from pathlib import Path

from cryptography import x509
from cryptography.hazmat.primitives import hashes, serialization
from cryptography.hazmat.primitives.asymmetric import rsa
from cryptography.hazmat.primitives.serialization import pkcs12
from cryptography.x509.oid import ExtendedKeyUsageOID, NameOID
from pyhanko.sign import signers
from strapcal.atomic import write_bytes
from strapcal.errors import StrapcalError

DEMO_MARK = "DEMO \u2014 not for release"
# A fixed validity window: a demo certificate must not depend on the clock.
DEMO_VALID_FROM = dt.datetime(2020, 1, 1, tzinfo=dt.UTC)
DEMO_VALID_UNTIL = dt.datetime(2050, 1, 1, tzinfo=dt.UTC)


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


def subject_name(common_name: str, unit: str = "", organisation: str = "") -> x509.Name:
    """A subject marked as a demo identity (X.520 limits CN and OU to 64 characters)."""
    if not 0 < len(common_name) <= 64 or len(unit) > 64:
        raise StrapcalError(
            "", "demo identity", f"name too long for a certificate: {common_name!r}"
        )
    attrs = [
        x509.NameAttribute(NameOID.COMMON_NAME, common_name),
        x509.NameAttribute(NameOID.ORGANIZATION_NAME, organisation or f"strapcal {DEMO_MARK}"),
    ]
    if unit:
        attrs.append(x509.NameAttribute(NameOID.ORGANIZATIONAL_UNIT_NAME, unit))
    return x509.Name(attrs)


@dataclass(frozen=True)
class CertProfile:
    """What a certificate allows: CA or signer, key usages, extended usage, validity (UTC)."""

    ca: bool = False
    digital_signature: bool = True
    non_repudiation: bool = True
    key_encipherment: bool = False
    time_stamping: bool = False
    valid_from: dt.datetime = DEMO_VALID_FROM
    valid_until: dt.datetime = DEMO_VALID_UNTIL


CA_PROFILE = CertProfile(ca=True, digital_signature=False, non_repudiation=False)


def issue_certificate(
    subject: x509.Name,
    issuer: x509.Name,
    key: rsa.RSAPrivateKey,
    signing_key: rsa.RSAPrivateKey,
    serial: int,
    profile: CertProfile,
) -> x509.Certificate:
    """A certificate for `key`, signed by `signing_key`, as `profile` says (RFC 5280 4.2.1)."""
    usage = x509.KeyUsage(
        digital_signature=profile.digital_signature,
        content_commitment=profile.non_repudiation,
        key_encipherment=profile.key_encipherment,
        data_encipherment=False,
        key_agreement=False,
        key_cert_sign=profile.ca,
        crl_sign=profile.ca,
        encipher_only=False,
        decipher_only=False,
    )
    builder = (
        x509.CertificateBuilder()
        .subject_name(subject)
        .issuer_name(issuer)
        .public_key(key.public_key())
        .serial_number(serial)
        .not_valid_before(profile.valid_from)
        .not_valid_after(profile.valid_until)
        .add_extension(
            x509.BasicConstraints(ca=profile.ca, path_length=0 if profile.ca else None),
            critical=True,
        )
        .add_extension(usage, critical=True)
        .add_extension(x509.SubjectKeyIdentifier.from_public_key(key.public_key()), critical=False)
    )
    if profile.time_stamping:  # RFC 3161 2.3: the only EKU, critical
        builder = builder.add_extension(
            x509.ExtendedKeyUsage([ExtendedKeyUsageOID.TIME_STAMPING]), critical=True
        )
    return builder.sign(signing_key, hashes.SHA256())


def new_key() -> rsa.RSAPrivateKey:
    """A fresh RSA-2048 key (key generation cannot be seeded)."""
    return rsa.generate_private_key(public_exponent=65537, key_size=2048)


def _file_stem(name: str) -> str:
    return "".join(c if c.isalnum() else "-" for c in name).strip("-").lower() or "signer"


def write_identity(
    out_dir: Path,
    name: str,
    passphrase: bytes,
    key: rsa.RSAPrivateKey,
    cert: x509.Certificate,
    ca_cert: x509.Certificate,
) -> tuple[Path, Path]:
    """Write `name`.p12 (key, certificate, CA) and `name`-ca.pem; returns both paths."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    p12 = pkcs12.serialize_key_and_certificates(
        name.encode("utf-8"),
        key,
        cert,
        [ca_cert],
        serialization.BestAvailableEncryption(passphrase),
    )
    stem = _file_stem(name)
    p12_path, pem_path = out_dir / f"{stem}.p12", out_dir / f"{stem}-ca.pem"
    write_bytes(p12_path, p12)
    write_bytes(pem_path, ca_cert.public_bytes(serialization.Encoding.PEM))
    return p12_path, pem_path


def make_demo_identity(
    out_dir: Path, name: str, passphrase: bytes | None = None, profile: CertProfile | None = None
) -> tuple[Path, Path]:
    """Create a demo CA and signer: returns (PKCS#12 path, CA certificate PEM path).

    The signer's subject is "`name` (DEMO — not for release)". The keys are new
    random RSA-2048 keys each call; the certificates are valid 2020–2050 unless
    `profile` says otherwise. `passphrase` defaults to `read_passphrase()`.
    """
    secret = read_passphrase() if passphrase is None else passphrase
    ca_key, key = new_key(), new_key()
    # A CA of its own per identity, named after the signer, so two demo CAs
    # never share a subject (path building would confuse them).
    ca_name = subject_name("strapcal demo CA", f"for {name}")
    ca_cert = issue_certificate(ca_name, ca_name, ca_key, ca_key, 1, CA_PROFILE)
    subject = subject_name(f"{name} ({DEMO_MARK})")
    cert = issue_certificate(subject, ca_name, key, ca_key, 2, profile or CertProfile())
    return write_identity(out_dir, name, secret, key, cert, ca_cert)


def load_signer(p12: Path, passphrase: bytes) -> signers.SimpleSigner:
    """The signer from a PKCS#12 file; a wrong passphrase is one clean StrapcalError."""
    # pyHanko logs the decryption failure with a traceback before returning None.
    log = logging.getLogger("pyhanko")
    level = log.level
    log.setLevel(logging.CRITICAL)
    try:
        signer = signers.SimpleSigner.load_pkcs12(str(p12), passphrase=passphrase)
    except (OSError, ValueError) as err:
        raise StrapcalError(str(p12), "", f"cannot open the PKCS#12 file: {err}") from None
    finally:
        log.setLevel(level)
    if signer is None:
        raise StrapcalError(str(p12), "", "cannot open the PKCS#12 file (wrong passphrase?)")
    return signer
