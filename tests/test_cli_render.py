"""CLI: protocol --sign (engineer), sign (QA, incremental), verify, docs; tampering
and a wrong trust anchor make `verify` exit 1; pdfsig agrees the signatures are valid."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest
from strapcal.cli.app import main
from strapcal.render.signing import make_demo_identity
from test_protocol import results_files

SECRET = "test passphrase"


@pytest.fixture(scope="module")
def signed(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    base = tmp_path_factory.getbasetemp() / "protocol-results"
    base.mkdir(exist_ok=True)
    files = results_files(base)
    d = tmp_path_factory.mktemp("cli")
    eng, eng_ca = make_demo_identity(d / "eng", "Engineer", SECRET.encode())
    qa, qa_ca = make_demo_identity(d / "qa", "QA person", SECRET.encode())
    mp = pytest.MonkeyPatch()
    mp.setenv("STRAPCAL_SIGN_PASSPHRASE", SECRET)
    one, two = d / "one.pdf", d / "two.pdf"
    try:
        assert (
            main(
                [
                    "protocol",
                    str(files["hostile"]),
                    "--out",
                    str(one),
                    "--lang",
                    "en",
                    "--sign",
                    str(eng),
                    "--location",
                    "Lab 1",
                    "--code",
                    str(d / "eng"),
                ]
            )
            == 0
        )
        assert (
            main(["sign", str(one), "--key", str(qa), "--out", str(two), "--signer-label", "QA"])
            == 0
        )
    finally:
        mp.undo()
    return {"one": one, "two": two, "eng_ca": eng_ca, "qa_ca": qa_ca, "dir": d}


def test_protocol_sign_then_qa_both_verify(signed, capsys) -> None:
    capsys.readouterr()
    rc = main(
        [
            "verify",
            str(signed["two"]),
            "--trust",
            str(signed["eng_ca"]),
            "--trust",
            str(signed["qa_ca"]),
        ]
    )
    out = capsys.readouterr().out
    assert rc == 0, out
    assert "signature-1: signer 'Engineer" in out and "signature-2: signer 'QA person" in out
    assert "time 2025-02-03" not in out  # the clock's time, not the date of test
    assert ", no timestamp," in out
    assert SECRET not in out


def test_untrusted_signer_fails(signed, capsys) -> None:
    assert main(["verify", str(signed["one"]), "--trust", str(signed["qa_ca"])]) == 1
    assert "trust FAILED" in capsys.readouterr().out


def test_tampered_byte_fails(signed, tmp_path, capsys) -> None:
    data = bytearray(signed["one"].read_bytes())
    at = data.index(b"stream") + 60
    data[at] ^= 0x01
    bad = tmp_path / "bad.pdf"
    bad.write_bytes(bytes(data))
    assert main(["verify", str(bad), "--trust", str(signed["eng_ca"])]) == 1
    assert "FAILED" in capsys.readouterr().out


def test_unsigned_pdf_fails_verification(signed, tmp_path, capsys) -> None:
    from strapcal.render.typst.compile import compile_pdf

    out = tmp_path / "u.pdf"
    out.write_bytes(compile_pdf("Unsigned.", date=__import__("datetime").date(2025, 1, 1)))
    assert main(["verify", str(out), "--trust", str(signed["eng_ca"])]) == 1
    assert "no signatures" in capsys.readouterr().out


@pytest.mark.skipif(shutil.which("pdfsig") is None, reason="poppler-utils missing")
def test_pdfsig_reports_both_valid(signed) -> None:
    out = subprocess.run(["pdfsig", str(signed["two"])], capture_output=True, text=True).stdout
    assert out.count("Signature Validation: Signature is Valid.") == 2


def test_wrong_passphrase_is_a_user_error(signed, tmp_path, monkeypatch, capsys) -> None:
    monkeypatch.setenv("STRAPCAL_SIGN_PASSPHRASE", "wrong")
    key = next((signed["dir"] / "qa").glob("*.p12"))
    assert (
        main(["sign", str(signed["one"]), "--key", str(key), "--out", str(tmp_path / "x.pdf")]) == 1
    )
    err = capsys.readouterr().err
    assert "passphrase" in err and err.strip().count("\n") == 0, err  # one clean line


def test_docs_command(signed, tmp_path, capsys) -> None:
    from test_protocol import results_files as rf

    files = rf(signed["dir"].parent / "protocol-results")
    assert (
        main(["docs", str(files["service"]), "--out", str(tmp_path / "docs"), "--lang", "en"]) == 0
    )
    assert (tmp_path / "docs" / "docs.pdf").stat().st_size > 1000
    assert "docs.pdf" in capsys.readouterr().out
