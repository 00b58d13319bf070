"""RFC 3161: `--tsa URL` embeds a timestamp token (PAdES B-T) from a local TSA on 127.0.0.1.

The TSA is pyHanko's DummyTimeStamper (a real RFC 3161 responder: it signs a
TSTInfo over the request's message imprint) behind http.server; its certificate
has the critical timeStamping EKU under a CA of its own.
"""

from __future__ import annotations

import datetime as dt
import shutil
import subprocess
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import pytest
from asn1crypto import keys, tsp
from asn1crypto import x509 as asn1_x509
from cryptography.hazmat.primitives import serialization
from pyhanko.sign.timestamps import DummyTimeStamper
from strapcal.cli.app import main
from strapcal.errors import StrapcalError
from strapcal.render.signing import make_demo_identity, sign_pdf, verify_pdf
from strapcal.render.signing.identity import (
    CA_PROFILE,
    CertProfile,
    issue_certificate,
    new_key,
    subject_name,
)
from strapcal.render.typst.compile import compile_pdf

SECRET = b"tsa test"


def _asn1(cert) -> asn1_x509.Certificate:
    return asn1_x509.Certificate.load(cert.public_bytes(serialization.Encoding.DER))


@pytest.fixture(scope="module")
def tsa(tmp_path_factory: pytest.TempPathFactory):
    d = tmp_path_factory.mktemp("tsa")
    ca_key, key = new_key(), new_key()
    ca_name = subject_name("TSA root")
    ca = issue_certificate(ca_name, ca_name, ca_key, ca_key, 1, CA_PROFILE)
    cert = issue_certificate(
        subject_name("Local TSA"),
        ca_name,
        key,
        ca_key,
        2,
        CertProfile(non_repudiation=False, time_stamping=True),
    )
    der_key = key.private_bytes(
        serialization.Encoding.DER,
        serialization.PrivateFormat.PKCS8,
        serialization.NoEncryption(),
    )
    stamper = DummyTimeStamper(_asn1(cert), keys.PrivateKeyInfo.load(der_key), [_asn1(ca)])

    class Handler(BaseHTTPRequestHandler):
        def do_POST(self) -> None:  # noqa: N802 - http.server's name
            body = self.rfile.read(int(self.headers["Content-Length"]))
            resp = stamper.request_tsa_response(tsp.TimeStampReq.load(body)).dump()
            self.send_response(200)
            self.send_header("Content-Type", "application/timestamp-reply")
            self.send_header("Content-Length", str(len(resp)))
            self.end_headers()
            self.wfile.write(resp)

        def log_message(self, *args: object) -> None:
            pass

    server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    ca_pem = d / "tsa-ca.pem"
    ca_pem.write_bytes(ca.public_bytes(serialization.Encoding.PEM))
    p12, signer_ca = make_demo_identity(d / "eng", "Engineer", SECRET)
    pdf = d / "doc.pdf"
    pdf.write_bytes(compile_pdf("A protocol.", date=dt.date(2025, 1, 1)))
    url = f"http://127.0.0.1:{server.server_port}/"
    signed = d / "signed.pdf"
    before = dt.datetime.now(dt.UTC).replace(microsecond=0)
    outcome = sign_pdf(pdf, signed, p12, SECRET, "engineer", "r", "", "Eng", tsa_url=url)
    yield {
        "url": url,
        "ca": ca_pem,
        "signer_ca": signer_ca,
        "p12": p12,
        "pdf": pdf,
        "signed": signed,
        "outcome": outcome,
        "dir": d,
        "window": (before, dt.datetime.now(dt.UTC) + dt.timedelta(seconds=1)),
    }
    server.shutdown()


def test_timestamp_is_embedded_and_recorded(tsa) -> None:
    lo, hi = tsa["window"]
    stamped = tsa["outcome"].timestamp
    assert stamped is not None and lo <= stamped <= hi and tsa["outcome"].tsa_url == tsa["url"]
    (r,) = verify_pdf(tsa["signed"], [tsa["signer_ca"], tsa["ca"]])
    assert r.ok, r.reason
    assert r.timestamp == stamped and r.signing_time == tsa["outcome"].signing_time


def test_untrusted_tsa_is_reported(tsa) -> None:
    (r,) = verify_pdf(tsa["signed"], [tsa["signer_ca"]])
    assert not r.ok and "timestamp token broken or its TSA untrusted" in r.reason


def test_unreachable_tsa_is_a_user_error(tsa, tmp_path) -> None:
    with pytest.raises(StrapcalError, match="--tsa http://127.0.0.1:9/"):
        sign_pdf(
            tsa["pdf"],
            tmp_path / "x.pdf",
            tsa["p12"],
            SECRET,
            "e",
            "r",
            "",
            "E",
            tsa_url="http://127.0.0.1:9/",
        )
    assert not (tmp_path / "x.pdf").exists()


def test_cli_sign_with_tsa_and_verify(tsa, tmp_path, monkeypatch, capsys) -> None:
    monkeypatch.setenv("STRAPCAL_SIGN_PASSPHRASE", SECRET.decode())
    out = tmp_path / "cli.pdf"
    args = ["sign", str(tsa["pdf"]), "--key", str(tsa["p12"]), "--out", str(out)]
    assert main([*args, "--tsa", tsa["url"]]) == 0
    assert f" from {tsa['url']}" in capsys.readouterr().out
    trust = ["--trust", str(tsa["signer_ca"]), "--trust", str(tsa["ca"])]
    assert main(["verify", str(out), *trust]) == 0
    printed = capsys.readouterr().out
    assert ", timestamp 20" in printed and "all signatures valid" in printed


@pytest.mark.skipif(shutil.which("pdfsig") is None, reason="poppler-utils missing")
def test_pdfsig_accepts_the_timestamped_signature(tsa) -> None:
    out = subprocess.run(["pdfsig", str(tsa["signed"])], capture_output=True, text=True).stdout
    assert "Signature Validation: Signature is Valid." in out
    assert "ETSI.CAdES.detached" in out
