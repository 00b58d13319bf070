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
    [  # 1e308 (budget, inspect, simulate: "internal error … OverflowError") is now refused
        # as a magnitude (next test); values inside the magnitudes that still make no plan:
        (
            '<dwell unit="s">10</dwell>',
            '<dwell unit="s">1e11</dwell>',
            r"line \d+: position S001: dwell 1e\+11 s at 10 Hz gives 1e\+12 samples",
        ),
        (
            '<sample-rate unit="Hz">10</sample-rate>',
            '<sample-rate unit="Hz">1e8</sample-rate>',
            r"line 95, /service-file/interface/sample-rate: sample rate 1e\+08 Hz is outside",
        ),
        (  # 4.9e-324 Hz: inspect "its samples span inf s", simulate OverflowError
            '<sample-rate unit="Hz">10</sample-rate>',
            '<sample-rate unit="Hz">1e-3</sample-rate>',
            r"position S001: dwell 10 s at 0.001 Hz gives 0.01 samples",
        ),
        (  # 1e300: valid, a plan of 2.1e302 s
            '<settle-time unit="s">5</settle-time>',
            '<settle-time unit="s">1e6</settle-time>',
            r"/service-file/plan: the plan takes 2.1e\+08 s",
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
            '<dwell unit="s">10</dwell>',
            '<dwell unit="s">1e308</dwell>',
            r"/service-file/plan/static-grid\[1\]/dwell: <dwell> 1e\+308 s is 1e\+308 in SI",
        ),
        (
            '<sample-rate unit="Hz">10</sample-rate>',
            '<sample-rate unit="Hz">4.9e-324</sample-rate>',
            r"/service-file/interface/sample-rate: <sample-rate> 5e-324 Hz is 4.94e-324 in SI",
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
