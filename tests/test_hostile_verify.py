"""`verify` on damaged files (h55): every refusal names the byte offset or the line
where the PDF or the trusted certificate stops being readable."""

from __future__ import annotations

from pathlib import Path

from clifuzz_run import run


def _verify(tmp_path: Path, pdf: bytes, pem: bytes | None = None) -> str:
    p, c = tmp_path / "p.pdf", tmp_path / "ca.pem"
    p.write_bytes(pdf)
    if pem is None:
        from strapcal.render.signing import make_demo_identity

        _, ca = make_demo_identity(tmp_path / "ids", "Engineer", passphrase=b"x")
        pem = Path(ca).read_bytes()
    c.write_bytes(pem)
    o = run(["verify", str(p), "--trust", str(c)], tmp_path)
    assert o.code == 1 and "internal error" not in o.stderr, o.stderr
    return o.stderr


def test_a_pdf_with_a_wrong_header_is_refused_at_byte_0(tmp_path: Path) -> None:
    err = _verify(tmp_path, b"\xef\xbb\xbf%PDF-1.7\n%%EOF\n")
    assert "p.pdf: byte 0 (the file starts b'\\xef\\xbb\\xbf%PDF-'" in err, err


def test_a_truncated_pdf_is_refused_at_its_end(tmp_path: Path) -> None:
    err = _verify(tmp_path, b"%PDF-1.7\n" + b"1 0 obj\n<< >>\nendobj\n" * 100)
    assert "p.pdf: byte 2109 (the end of the file: no %%EOF" in err, err


def test_a_pdf_whose_startxref_points_wrong_names_both_offsets(tmp_path: Path) -> None:
    head = b"%PDF-1.7\n1 0 obj\n<< >>\nendobj\nstartxref\n"
    err = _verify(tmp_path, head + b"20\n%%EOF\n")
    assert "p.pdf: byte 30 (its startxref points to byte 20): not a readable PDF" in err, err
    # pyHanko raised KeyError('/Type') on this one: an internal error before (h55)
    err = _verify(tmp_path, head + b"9\n%%EOF\n")
    assert "byte 30 (its startxref points to byte 9): not a readable PDF: a required" in err, err


def test_a_damaged_certificate_names_its_line(tmp_path: Path) -> None:
    from strapcal.render.signing import make_demo_identity

    _, ca = make_demo_identity(tmp_path / "ids", "Engineer", passphrase=b"x")
    lines = Path(ca).read_bytes().split(b"\n")
    lines[2] = lines[2][:10] + b"*" + lines[2][11:]
    err = _verify(tmp_path, b"%PDF-1.7\n%%EOF\n", b"\n".join(lines))
    assert "ca.pem: line 3 (not base64): not a PEM certificate" in err, err
