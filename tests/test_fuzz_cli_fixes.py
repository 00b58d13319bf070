"""Regression tests for the failures `benchmarks/fuzz.py` found (issue h34): one test
per fix, each named for the input that broke it."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from clifuzz_run import EXAMPLES, run
from strapcal.readers import read_data
from strapcal.readers.blocks import crlf_tolerant
from strapcal.service.loader import load_service_file


def _copy(example: str, folder: Path) -> Path:
    shutil.copy(EXAMPLES / example / "service.xml", folder / "service.xml")
    shutil.copytree(EXAMPLES / example / "data", folder / "data")
    return folder / "service.xml"


def _readings(service: Path, data: Path) -> tuple[dict, dict]:
    sf = load_service_file(str(service))
    raw = read_data(sf, data)
    return {p.position: p.load().readings for p in raw.positions}, raw.headers


@pytest.mark.parametrize("damage", ["crlf", "bom", "crlf+bom"])
def test_blocks_file_with_windows_line_endings_or_bom_reads_as_the_original(
    tmp_path: Path, damage: str
) -> None:
    """bdus-d's block file saved with CRLF line endings and/or a UTF-8 BOM was
    refused ("position S01: no block for this position (128 positions missing)"):
    the start pattern's `$` did not match before "\\r\\n" and `^` not after a BOM."""
    service = _copy("bdus-d", tmp_path)
    ref, ref_headers = _readings(service, tmp_path / "data")
    blob = (tmp_path / "data" / "bdus_d_run.txt").read_bytes()
    if "crlf" in damage:
        blob = blob.replace(b"\n", b"\r\n")
    if "bom" in damage:
        blob = b"\xef\xbb\xbf" + blob
    (tmp_path / "data" / "bdus_d_run.txt").write_bytes(blob)
    got, headers = _readings(service, tmp_path / "data")
    assert list(got) == list(ref)
    for name in ref:
        np.testing.assert_array_equal(got[name], ref[name])
    assert headers == ref_headers
    assert "\r" not in repr(headers)


def test_crlf_tolerant_leaves_escaped_and_class_dollars() -> None:
    assert crlf_tolerant(r"^x$") == r"^x(?=\r?$)"
    assert crlf_tolerant(r"a\$b[$]c[]$]$") == r"a\$b[$]c[]$](?=\r?$)"
    assert crlf_tolerant(r"[^]$]x") == r"[^]$]x"


def test_cli_runner_reports_a_clean_validate(tmp_path: Path) -> None:
    """The fuzzer's in-process runner sees exit 0 and the one line of a valid file."""
    service = _copy("bib", tmp_path)
    o = run(["validate", str(service)], tmp_path)
    assert o.code == 0 and "valid" in o.stdout and o.stderr == ""


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        (  # was: budget, inspect, simulate "internal error … OverflowError"
            '<dwell unit="s">10</dwell>',
            '<dwell unit="s">1e308</dwell>',
            r"line \d+: position S001: dwell 1e\+308 s at 10 Hz gives inf samples",
        ),
        (
            '<sample-rate unit="Hz">10</sample-rate>',
            '<sample-rate unit="Hz">1e308</sample-rate>',
            r"line 95, /service-file/interface/sample-rate: sample rate 1e\+308 Hz is outside",
        ),
        (  # was: inspect "its samples span inf s", simulate OverflowError
            '<sample-rate unit="Hz">10</sample-rate>',
            '<sample-rate unit="Hz">4.9e-324</sample-rate>',
            r"position S001: dwell 10 s at 4.94066e-324 Hz gives 4.94e-323 samples",
        ),
        (  # was: valid, a plan of 2.1e302 s
            '<settle-time unit="s">5</settle-time>',
            '<settle-time unit="s">1e300</settle-time>',
            r"/service-file/plan: the plan takes 2.1e\+302 s",
        ),
    ],
)
def test_service_file_with_an_absurd_plan_is_refused_where_it_is_read(
    tmp_path: Path, old: str, new: str, message: str
) -> None:
    text = (EXAMPLES / "bib" / "service.xml").read_text("utf-8")
    assert old in text
    (tmp_path / "service.xml").write_text(text.replace(old, new), "utf-8")
    for argv in (["validate"], ["budget"], ["plan"]):
        o = run([*argv, str(tmp_path / "service.xml")], tmp_path)
        assert o.code == 1, (argv, o.stderr)
        assert re.search(message, o.stderr), o.stderr
        assert "internal error" not in o.stderr


def test_results_with_a_parameter_unit_edited_and_resealed_are_refused(tmp_path: Path) -> None:
    """bib's results with one parameter's unit set to '°' and the seal recomputed:
    `protocol` failed in the DCC writer with "fits[1].parameters[1].unit: no D-SI unit
    for '°'", naming no file; now every renderer refuses it, even with --accept-edited."""
    from lxml import etree
    from strapcal.results.seal import apply_seal

    root = etree.fromstring((EXAMPLES / "bib" / "results.xml").read_bytes())
    ns = {"r": "urn:strapcal:results:1"}
    p = root.findall(".//r:channel-fit", ns)[1].findall(".//r:physical-parameter", ns)[1]
    p.set("unit", "°")
    apply_seal(root)
    path = tmp_path / "results.xml"
    path.write_bytes(etree.tostring(root, xml_declaration=True, encoding="UTF-8"))
    for argv in (
        ["protocol", str(path), "--out", str(tmp_path / "p.pdf")],
        ["protocol", str(path), "--out", str(tmp_path / "p.pdf"), "--accept-edited"],
        ["codegen", str(path), "--lang", "c", "--out", str(tmp_path / "c")],
        ["docs", str(path), "--out", str(tmp_path / "d"), "--accept-edited"],
    ):
        o = run(argv, tmp_path)
        assert o.code == 1, (argv, o.stderr)
        assert f"{path}: refused: channel A2 " in o.stderr and "'°'" in o.stderr, o.stderr
    assert not (tmp_path / "p.pdf").exists() and not (tmp_path / "c").exists()


def test_blocks_file_with_time_and_reading_columns_swapped_says_why(tmp_path: Path) -> None:
    """bdus-d with columns t_s and n1 exchanged: every record of S01 is malformed. The
    refusal said only "no samples kept (200 frames or records found)" (inspect and
    calibrate); now calibrate's check names the malformed records first, and inspect
    (whose table lets every fraction pass) says why none was kept."""
    from strapcal.errors import StrapcalError
    from strapcal.readers import scan

    service = _copy("bdus-d", tmp_path)
    path = tmp_path / "data" / "bdus_d_run.txt"
    lines = path.read_bytes().split(b"\n")
    out = []
    for ln in lines:
        toks = ln.split(b" ")
        if len(toks) == 6:
            toks[0], toks[1] = toks[1], toks[0]
        out.append(b" ".join(toks))
    path.write_bytes(b"\n".join(out))
    o = run(["inspect", str(service), "--data", str(tmp_path / "data")], tmp_path)
    assert o.code == 1
    assert (
        "bdus_d_run.txt line 1: position S01: no samples kept (200 frames or records found: "
        "200 malformed, first at line 7 (n1 = '0.0' is not an integer))"
    ) in o.stderr, o.stderr
    sf = load_service_file(str(service))
    with pytest.raises(StrapcalError, match=r"position S01: 200 malformed records \(100 %\)"):
        scan(read_data(sf, tmp_path / "data"))


def _resealed(tmp_path: Path, example: str, edit) -> Path:
    from lxml import etree
    from strapcal.results.seal import apply_seal

    root = etree.fromstring((EXAMPLES / example / "results.xml").read_bytes())
    edit(root, {"r": "urn:strapcal:results:1"})
    apply_seal(root)
    path = tmp_path / "results.xml"
    path.write_bytes(etree.tostring(root, xml_declaration=True, encoding="UTF-8"))
    return path


def test_results_with_a_covariance_row_duplicated_and_resealed_are_refused(
    tmp_path: Path,
) -> None:
    """bdus-d's results with one row of G2's covariance repeated, seal recomputed:
    `docs` and `protocol` stopped with "internal error … TypeError: float() argument
    must be … not 'complex'" (the σ of a shifted diagonal entry < 0)."""
    import copy

    def edit(root, ns):
        row = root.findall(".//r:channel-fit", ns)[1].find(".//r:covariance", ns)[3]
        row.addnext(copy.deepcopy(row))

    path = _resealed(tmp_path, "bdus-d", edit)
    for argv in (
        ["docs", str(path), "--out", str(tmp_path / "d")],
        ["protocol", str(path), "--out", str(tmp_path / "p.pdf"), "--accept-edited"],
    ):
        o = run(argv, tmp_path)
        assert o.code == 1, (argv, o.stderr)
        assert f"{path}: refused: channel G2 has 23 features, 23 coefficients and a 24-row" in (
            o.stderr
        ), o.stderr


def test_results_with_a_negative_variance_are_refused(tmp_path: Path) -> None:
    def edit(root, ns):
        row = root.findall(".//r:channel-fit", ns)[0].find(".//r:covariance", ns)[0]
        vals = row.text.split()
        vals[0] = "-" + vals[0]
        row.text = " ".join(vals)

    path = _resealed(tmp_path, "bib", edit)
    o = run(["codegen", str(path), "--lang", "c", "--out", str(tmp_path / "c")], tmp_path)
    assert o.code == 1 and "channel A1's covariance is not symmetric with a diagonal" in o.stderr


@pytest.mark.parametrize(
    ("example", "name", "a", "b", "message"),
    [  # the hand-held triad fit failed with "did not converge", blaming the service file
        (
            "mpu6050-handheld",
            "example_data_calibration.csv",
            0,
            4,
            "example_data_calibration.csv: line 5: the header names the declared columns "
            "in another order (ax is headed 'gy', gy is headed 'ax')",
        ),
        (  # was refused only by the plausibility check after a whole read
            "bib",
            "bib_053.csv",
            2,
            5,
            "bib_053.csv: line 1: the header names the declared columns in another order "
            "(a1_ticks is headed 't_ticks', t_ticks is headed 'a1_ticks')",
        ),
    ],
)
def test_csv_with_two_columns_exchanged_header_and_all_is_refused_at_its_header(
    tmp_path: Path, example: str, name: str, a: int, b: int, message: str
) -> None:
    service = _copy(example, tmp_path)
    path = tmp_path / "data" / name
    out = []
    for ln in path.read_bytes().split(b"\n"):
        toks = ln.split(b",")
        if len(toks) > max(a, b):
            toks[a], toks[b] = toks[b], toks[a]
        out.append(b",".join(toks))
    path.write_bytes(b"\n".join(out))
    o = run(["inspect", str(service), "--data", str(tmp_path / "data")], tmp_path)
    assert o.code == 1 and message in o.stderr, o.stderr


def test_damaged_trust_certificate_is_named_without_library_noise(tmp_path: Path) -> None:
    """A truncated CA certificate given to `verify --trust` printed the library's
    "Unable to load PEM file. See https://cryptography.io/… MalformedFraming"."""
    pem = tmp_path / "ca.pem"
    pem.write_bytes(b"-----BEGIN CERTIFICATE-----\nMIIB")
    pdf = tmp_path / "x.pdf"
    pdf.write_bytes(b"%PDF-1.7\n%%EOF\n")
    o = run(["verify", str(pdf), "--trust", str(pem)], tmp_path)
    assert o.code == 1
    assert f"{pem}: not a PEM certificate: no readable '-----BEGIN CERTIFICATE-----' block" in (
        o.stderr
    ), o.stderr
    assert "cryptography.io" not in o.stderr


@pytest.mark.parametrize(
    ("old", "new", "message"),
    [  # budget and simulate stopped with "internal error … RuntimeWarning: overflow"
        (
            '<scale unit="m/s^2">30</scale>',
            '<scale unit="m/s^2">4.9e-324</scale>',
            r"line 12, /service-file/device/channel\[1\]/scale: <scale> 5e-324 m/s\^2 is "
            r"4.94e-324 in SI: outside the magnitudes 1e-30 … 1e\+12",
        ),
        (
            '<bias unit="m/s^2">-15</bias>',
            '<bias unit="m/s^2">1e308</bias>',
            r"/service-file/device/channel\[1\]/bias: <bias> 1e\+308 m/s\^2 is 1e\+308 in SI",
        ),
    ],
)
def test_service_file_with_a_denormal_or_huge_channel_number_is_refused(
    tmp_path: Path, old: str, new: str, message: str
) -> None:
    text = (EXAMPLES / "bib" / "service.xml").read_text("utf-8")
    (tmp_path / "service.xml").write_text(text.replace(old, new, 1), "utf-8")
    for argv in (["validate"], ["budget"]):
        o = run([*argv, str(tmp_path / "service.xml")], tmp_path)
        assert o.code == 1 and re.search(message, o.stderr), o.stderr


def test_service_file_with_a_negative_noise_density_is_refused(tmp_path: Path) -> None:
    """A noise density of −2e-5 validated and calibrated (its sign vanished in σ²)."""
    text = (EXAMPLES / "bib" / "service.xml").read_text("utf-8")
    old = '<noise-density unit="m/s^2/sqrt(Hz)">2e-5</noise-density>'
    (tmp_path / "service.xml").write_text(text.replace(old, old.replace(">2e", ">-2e"), 1))
    o = run(["validate", str(tmp_path / "service.xml")], tmp_path)
    assert o.code == 1
    assert "line 14, /service-file/device/channel[1]/noise-density: <noise-density> must not" in (
        o.stderr
    )


def test_archive_add_refuses_a_results_file_edited_after_it_was_written(tmp_path: Path) -> None:
    """bdus-d's results with one unit edited (seal left as written): `archive add`
    stored it without a word, while protocol, docs and codegen refuse it."""
    text = (EXAMPLES / "bdus-d" / "results.xml").read_text("utf-8")
    path = tmp_path / "results.xml"
    path.write_text(text.replace('unit="rad"', 'unit="deg"', 1), "utf-8")
    db = tmp_path / "a.sqlite"
    o = run(["archive", "add", str(path), "--archive", str(db)], tmp_path)
    assert o.code == 1
    assert f"{path}: seal: refused: its seal does not match its content" in o.stderr, o.stderr
    o = run(
        ["archive", "add", str(EXAMPLES / "bdus-d" / "results.xml"), "--archive", str(db)], tmp_path
    )
    assert o.code == 0, o.stderr
