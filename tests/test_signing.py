"""PAdES signing: sign → verify; tampering detected; two signatures stay valid; pdfsig agrees."""

from __future__ import annotations

import datetime as dt
import shutil
import subprocess
from pathlib import Path

import pytest
from strapcal.errors import StrapcalError
from strapcal.render.signing import (
    DEMO_MARK,
    make_demo_identity,
    read_passphrase,
    sign_pdf,
    verify_pdf,
)
from strapcal.render.signing.clock import TEST_CLOCK_ENV
from strapcal.render.typst.compile import compile_pdf, signature_boxes

SECRET = b"correct horse"
T0 = dt.datetime(2025, 3, 4, 9, 30, tzinfo=dt.UTC)
SOURCE = """#import "lib.typ": *
#show: protocol.with(title: [Протокол], device-type: [BINS], serial: [1])
Text.
#approval-block(((role: [Инженер], name: [Иванов], date: [2025-03-04]),
                 (role: [QA], name: [Petrov], date: [2025-03-04])))
"""


def _at(when: dt.datetime) -> pytest.MonkeyPatch:
    """Pin the signing clock through the test-only variable (undo() to release)."""
    mp = pytest.MonkeyPatch()
    mp.setenv(TEST_CLOCK_ENV, when.isoformat())
    return mp


@pytest.fixture(scope="module")
def setup(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    d = tmp_path_factory.mktemp("sign")
    mp = _at(T0)
    pdf = d / "protocol.pdf"
    pdf.write_bytes(compile_pdf(SOURCE, date=T0))
    boxes = signature_boxes(SOURCE, date=T0)
    eng_p12, ca = make_demo_identity(d / "ids", "Иван Иванов", passphrase=SECRET)
    qa_p12, _ = make_demo_identity(d / "ids-qa", "QA", passphrase=SECRET)
    one, two = d / "one.pdf", d / "two.pdf"
    sign_pdf(
        pdf,
        one,
        eng_p12,
        SECRET,
        "engineer",
        "Калибровка",
        "Москва",
        "Инженер",
        box=boxes[0].box,
        page=boxes[0].page,
    )
    mp.setenv(TEST_CLOCK_ENV, (T0 + dt.timedelta(hours=2)).isoformat())
    sign_pdf(
        one,
        two,
        qa_p12,
        SECRET,
        "qa",
        "Approved",
        "Moscow",
        "QA",
        box=boxes[1].box,
        page=boxes[1].page,
    )
    mp.undo()
    return {
        "dir": d,
        "pdf": pdf,
        "one": one,
        "two": two,
        "ca": ca,
        "eng_p12": eng_p12,
        "qa_p12": qa_p12,
    }


def test_sign_then_verify_valid_and_trusted(setup: dict[str, Path]) -> None:
    (r,) = verify_pdf(setup["one"], setup["ca"])
    assert r.ok and r.intact and r.valid and r.trusted, r.reason
    assert r.field_name == "engineer"
    assert r.signer_cn == f"Иван Иванов ({DEMO_MARK})"
    assert r.signing_time == T0
    assert r.coverage == "whole document"
    assert r.reason == ""


def test_unsigned_pdf_has_no_reports(setup: dict[str, Path]) -> None:
    assert verify_pdf(setup["pdf"], setup["ca"]) == []


def test_tampered_byte_is_reported(setup: dict[str, Path], tmp_path: Path) -> None:
    data = bytearray(setup["one"].read_bytes())
    at = data.index(b"stream") + 40  # inside the first stream: covered by the signature
    data[at] ^= 0x01
    bad = tmp_path / "bad.pdf"
    bad.write_bytes(bytes(data))
    (r,) = verify_pdf(bad, setup["ca"])
    assert not r.ok and not r.intact
    assert "changed" in r.reason


def test_two_signatures_both_valid(setup: dict[str, Path]) -> None:
    eng, qa = verify_pdf(setup["two"], setup["ca"])
    assert (eng.field_name, qa.field_name) == ("engineer", "qa")
    assert eng.intact and eng.valid and eng.trusted and eng.ok, eng.reason
    assert eng.coverage == "earlier revision" and eng.modification == "form_filling"
    assert qa.intact and qa.valid and qa.coverage == "whole document"
    # QA's key comes from another demo CA: intact, but not trusted by the engineer's CA
    assert not qa.trusted and not qa.ok and "does not chain to a trusted CA" in qa.reason


@pytest.mark.skipif(shutil.which("pdfsig") is None, reason="poppler-utils missing")
def test_pdfsig_reports_both_signatures_valid(setup: dict[str, Path]) -> None:
    out = subprocess.run(["pdfsig", str(setup["two"])], capture_output=True, text=True).stdout
    assert out.count("Signature Validation: Signature is Valid.") == 2
    assert "Total document signed" in out  # the last signature covers the whole file
    # pdfsig's trust store (NSS) does not hold the demo CA
    assert "Certificate Validation: Certificate is Trusted." not in out
    assert "Иван Иванов" in out


def test_wrong_passphrase_is_a_user_error(setup: dict[str, Path], tmp_path: Path) -> None:
    with pytest.raises(StrapcalError, match="PKCS#12"):
        sign_pdf(setup["pdf"], tmp_path / "x.pdf", setup["eng_p12"], b"wrong", "f", "r", "l", "s")
    assert not (tmp_path / "x.pdf").exists()


def test_default_box_and_in_place_signing(setup: dict[str, Path], tmp_path: Path) -> None:
    target = tmp_path / "inplace.pdf"
    shutil.copy(setup["pdf"], target)
    sign_pdf(target, target, setup["eng_p12"], SECRET, "engineer", "r", "", "Eng")
    (r,) = verify_pdf(target, setup["ca"])
    assert r.ok, r.reason
    assert [p.name for p in tmp_path.iterdir()] == ["inplace.pdf"]  # no temp file left


def test_read_passphrase_from_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("STRAPCAL_SIGN_PASSPHRASE", "пароль")
    assert read_passphrase() == "пароль".encode()


def test_signing_time_is_the_clock(setup: dict[str, Path], tmp_path: Path) -> None:
    before = dt.datetime.now(dt.UTC).replace(microsecond=0)
    out = sign_pdf(setup["pdf"], tmp_path / "now.pdf", setup["eng_p12"], SECRET, "e", "r", "", "E")
    after = dt.datetime.now(dt.UTC)
    assert before <= out.signing_time <= after and out.timestamp is None
    (r,) = verify_pdf(tmp_path / "now.pdf", setup["ca"])
    assert r.ok and r.signing_time == out.signing_time, r.reason


def test_pinned_clock_is_the_recorded_time(setup: dict[str, Path], tmp_path: Path) -> None:
    mp = _at(T0 + dt.timedelta(days=3))
    try:
        out = sign_pdf(
            setup["pdf"], tmp_path / "a.pdf", setup["eng_p12"], SECRET, "e", "r", "", "E"
        )
    finally:
        mp.undo()
    assert out.signing_time == T0 + dt.timedelta(days=3)
    (r,) = verify_pdf(tmp_path / "a.pdf", setup["ca"])
    assert r.signing_time == out.signing_time and r.ok, r.reason


def test_wrong_passphrase_logs_nothing(setup, tmp_path, capfd) -> None:
    with pytest.raises(StrapcalError):
        sign_pdf(setup["pdf"], tmp_path / "x.pdf", setup["eng_p12"], b"bad", "f", "r", "", "s")
    captured = capfd.readouterr()
    assert "Traceback" not in captured.err + captured.out
