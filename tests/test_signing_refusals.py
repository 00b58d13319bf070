"""`verify` names the real reason a signature fails; `sign` refuses keys that may not sign.

Bad signatures are made by pyHanko through the signer class without strapcal's
refusals, as a forger would: signed before the certificate's notBefore, after its
notAfter, QA before the engineer, with a CA's own key or a keyEncipherment-only
key, against a leaf or an expired anchor, and revoked by a CRL.
"""

from __future__ import annotations

import datetime as dt
import io
from pathlib import Path

import pytest
from cryptography import x509
from cryptography.hazmat.primitives import hashes, serialization
from pyhanko.pdf_utils.incremental_writer import IncrementalPdfFileWriter
from pyhanko.sign import fields, signers
from strapcal.errors import StrapcalError
from strapcal.render.signing import sign_pdf, verify_pdf
from strapcal.render.signing.clock import TEST_CLOCK_ENV
from strapcal.render.signing.identity import (
    CA_PROFILE,
    CertProfile,
    issue_certificate,
    load_signer,
    new_key,
    subject_name,
    write_identity,
)
from strapcal.render.signing.pades import _ClockPdfSigner
from strapcal.render.typst.compile import compile_pdf

SECRET = b"pw"
T0 = dt.datetime(2025, 3, 4, 9, 30, tzinfo=dt.UTC)
UTC = dt.UTC


def _y(year: int, month: int = 1) -> dt.datetime:
    return dt.datetime(year, month, 1, tzinfo=UTC)


@pytest.fixture(scope="module")
def pki(tmp_path_factory: pytest.TempPathFactory) -> dict:
    """One CA; signers good, not-yet-valid, expired, keyEncipherment-only; an expired CA."""
    d = tmp_path_factory.mktemp("pki")
    ca_key = new_key()
    ca_name = subject_name("Test CA")
    ca = issue_certificate(ca_name, ca_name, ca_key, ca_key, 1, CA_PROFILE)
    profiles = {
        "good": CertProfile(),
        "late": CertProfile(valid_from=_y(2025, 6)),
        "expired": CertProfile(valid_until=_y(2024)),
        "encipher": CertProfile(
            digital_signature=False, non_repudiation=False, key_encipherment=True
        ),
    }
    out: dict = {"dir": d, "ca_key": ca_key, "ca": ca}
    for serial, (name, prof) in enumerate(profiles.items(), start=10):
        key = new_key()
        cert = issue_certificate(subject_name(name), ca_name, key, ca_key, serial, prof)
        out[name], out["ca_pem"] = write_identity(d / name, name, SECRET, key, cert, ca)
        out[f"{name}_cert"] = cert
    out["ca_p12"], _ = write_identity(d / "ca", "ca", SECRET, ca_key, ca, ca)
    # A CA valid 2020–2024 with a signer valid to 2030: the anchor has expired by 2025.
    old_key, old_name = new_key(), subject_name("Old CA")
    old = issue_certificate(
        old_name,
        old_name,
        old_key,
        old_key,
        2,
        CertProfile(ca=True, digital_signature=False, non_repudiation=False, valid_until=_y(2024)),
    )
    key = new_key()
    cert = issue_certificate(subject_name("under old"), old_name, key, old_key, 3, CertProfile())
    out["under_old"], out["old_pem"] = write_identity(
        d / "old", "under-old", SECRET, key, cert, old
    )
    leaf = d / "leaf.pem"
    leaf.write_bytes(out["good_cert"].public_bytes(serialization.Encoding.PEM))
    out["leaf_pem"] = leaf
    pdf = d / "doc.pdf"
    pdf.write_bytes(compile_pdf("A protocol.", date=T0))
    out["pdf"] = pdf
    return out


def _forge(pdf: Path, out: Path, p12: Path, when: dt.datetime, field: str = "sig") -> Path:
    """Sign as pyHanko would with any key at any claimed time (no strapcal refusal)."""
    signer = load_signer(p12, SECRET)
    meta = signers.PdfSignatureMetadata(
        field_name=field, md_algorithm="sha256", subfilter=fields.SigSeedSubFilter.PADES
    )
    spec = fields.SigFieldSpec(field, box=(50, 50, 150, 90))
    buf = io.BytesIO()
    _ClockPdfSigner(meta, signer, new_field_spec=spec, signing_time=when).sign_pdf(
        IncrementalPdfFileWriter(io.BytesIO(pdf.read_bytes())), output=buf
    )
    out.write_bytes(buf.getvalue())
    return out


def _reason(pki: dict, p12: Path, tmp_path: Path, trust: str = "ca_pem", **kw) -> str:
    signed = _forge(pki["pdf"], tmp_path / "s.pdf", p12, kw.pop("when", T0))
    (r,) = verify_pdf(signed, [pki[trust]], **kw)
    assert not r.ok
    return r.reason


def test_good_signature_is_ok(pki, tmp_path) -> None:
    (r,) = verify_pdf(_forge(pki["pdf"], tmp_path / "s.pdf", pki["good"], T0), pki["ca_pem"])
    assert r.ok and r.trusted and r.reason == "", r.reason


def test_time_before_not_before(pki, tmp_path) -> None:
    assert _reason(pki, pki["late"], tmp_path).startswith("not yet valid: the signer's certificate")


def test_expired_signer(pki, tmp_path) -> None:
    assert _reason(pki, pki["expired"], tmp_path).startswith("expired: the signer's certificate")


def test_ca_key_as_signer(pki, tmp_path) -> None:
    assert "key usage: 'Test CA' is a CA certificate" in _reason(pki, pki["ca_p12"], tmp_path)


def test_key_encipherment_only(pki, tmp_path) -> None:
    reason = _reason(pki, pki["encipher"], tmp_path)
    assert reason.startswith("key usage: 'encipher' allows key_encipherment"), reason


def test_leaf_as_anchor(pki, tmp_path) -> None:
    reason = _reason(pki, pki["good"], tmp_path, trust="leaf_pem")
    assert reason == "untrusted anchor: 'good' is not a CA certificate"


def test_expired_anchor(pki, tmp_path) -> None:
    reason = _reason(pki, pki["under_old"], tmp_path, trust="old_pem")
    assert reason.startswith("untrusted anchor: expired: the trust anchor 'Old CA'"), reason


def test_qa_before_engineer(pki, tmp_path) -> None:
    one = _forge(pki["pdf"], tmp_path / "1.pdf", pki["good"], T0, "engineer")
    two = _forge(one, tmp_path / "2.pdf", pki["good"], T0 - dt.timedelta(hours=1), "qa")
    eng, qa = verify_pdf(two, pki["ca_pem"])
    assert eng.ok, eng.reason
    assert not qa.ok and qa.reason.startswith("out of order: signed 2025-03-04T08:30:00"), qa.reason


def test_revoked_by_crl(pki, tmp_path) -> None:
    revoked = (
        x509.RevokedCertificateBuilder()
        .serial_number(pki["good_cert"].serial_number)
        .revocation_date(_y(2025))
        .build()
    )
    crl = (
        x509.CertificateRevocationListBuilder()
        .issuer_name(pki["ca"].subject)
        .last_update(_y(2025))
        .next_update(_y(2026))
        .add_revoked_certificate(revoked)
        .sign(pki["ca_key"], hashes.SHA256())
    )
    path = tmp_path / "ca.crl"
    path.write_bytes(crl.public_bytes(serialization.Encoding.PEM))
    assert _reason(pki, pki["good"], tmp_path, crl_files=[path]).startswith("revoked: 'good'")
    # signed before the revocation: the signature stands
    signed = _forge(pki["pdf"], tmp_path / "e.pdf", pki["good"], _y(2024, 6))
    (r,) = verify_pdf(signed, [pki["ca_pem"]], crl_files=[path])
    assert r.ok, r.reason


@pytest.mark.parametrize("name", ["ca_p12", "encipher", "expired", "late"])
def test_sign_refuses(pki, tmp_path, monkeypatch, name) -> None:
    monkeypatch.setenv(TEST_CLOCK_ENV, T0.isoformat())
    with pytest.raises(StrapcalError, match="cannot sign: (key usage|expired|not yet valid)"):
        sign_pdf(pki["pdf"], tmp_path / "x.pdf", pki[name], SECRET, "f", "r", "", "s")
    assert not (tmp_path / "x.pdf").exists()
