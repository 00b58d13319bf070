"""`strapcal segment --plot` (issue 12, item 5): the PNG of a continuous log's signals
with the found sections shaded, on the shipped MPU-6050 hand-held session."""

from __future__ import annotations

import dataclasses
import struct
import zlib
from pathlib import Path

import pytest
from conftest import EXAMPLES
from strapcal.cli.app import main
from strapcal.cli.segment_plot import DPI, SIZE_IN

EXAMPLE = EXAMPLES / "mpu6050-handheld"
SERVICE = str(EXAMPLE / "service.xml")
LOG = str(EXAMPLE / "data" / "example_data_calibration.csv")


def _png_chunks(data: bytes) -> list[tuple[bytes, bytes]]:
    """(type, body) of every chunk, each CRC checked: a structurally valid PNG."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, out = 8, []
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind, body = data[pos + 4 : pos + 8], data[pos + 8 : pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length : pos + 12 + length])
        assert zlib.crc32(kind + body) == crc, kind
        out.append((kind, body))
        pos += 12 + length
    assert out[0][0] == b"IHDR" and out[-1][0] == b"IEND"
    return out


def _run(plot: Path, capsys: pytest.CaptureFixture[str]) -> bytes:
    assert main(["segment", SERVICE, "--data", LOG, "--plot", str(plot)]) == 0
    capsys.readouterr()
    return plot.read_bytes()


def test_plot_is_a_png_of_the_stated_size_and_repeats_byte_for_byte(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    first = _run(tmp_path / "a" / "seg.png", capsys)
    chunks = _png_chunks(first)
    width, height = struct.unpack(">II", chunks[0][1][:8])
    assert (width, height) == (round(SIZE_IN[0] * DPI), round(SIZE_IN[1] * DPI))
    # No text chunk naming the software (its version would change the bytes).
    assert all(b"Software" not in body for kind, body in chunks if kind in (b"tEXt", b"iTXt"))
    pixels = zlib.decompress(b"".join(body for kind, body in chunks if kind == b"IDAT"))
    assert len(set(pixels)) > 10  # something was drawn, not a blank canvas
    import matplotlib

    # A user's matplotlib settings do not reach the picture.
    with matplotlib.rc_context({"figure.facecolor": "red", "font.size": 20.0}):
        assert _run(tmp_path / "b" / "seg.png", capsys) == first
    assert not [p for p in (tmp_path / "a").iterdir() if p.name != "seg.png"]  # no temp left


@pytest.mark.parametrize(
    "where, message",
    [
        ("dir.png", "is a directory"),
        ("under-a-file/seg.png", "cannot write the plot"),
        ("seg.txt", "ending .png"),
    ],
)
def test_a_bad_plot_path_is_a_clean_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], where: str, message: str
) -> None:
    (tmp_path / "dir.png").mkdir()
    (tmp_path / "under-a-file").write_text("x", encoding="utf-8")
    out = tmp_path / "frag.xml"
    rc = main(
        ["segment", SERVICE, "--data", LOG, "--out", str(out), "--plot", str(tmp_path / where)]
    )
    err = capsys.readouterr().err
    assert rc == 1 and message in err and str(tmp_path / where) in err, err
    assert "Traceback" not in err
    assert (tmp_path / "under-a-file").read_text(encoding="utf-8") == "x"  # not replaced
    assert not out.exists()  # checked before anything is written


def test_the_plot_never_overwrites_the_log(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    log = tmp_path / "log.png"  # a log that happens to end .png
    log.write_bytes(Path(LOG).read_bytes())
    rc = main(["segment", SERVICE, "--data", str(log), "--plot", str(log)])
    assert rc == 1 and "overwrite its own input" in capsys.readouterr().err
    assert log.read_bytes() == Path(LOG).read_bytes()


def test_inspect_draws_the_kept_sections(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    plot = tmp_path / "kept.png"
    assert main(["inspect", SERVICE, "--data", str(EXAMPLE / "data"), "--plot", str(plot)]) == 0
    capsys.readouterr()
    chunks = _png_chunks(plot.read_bytes())
    assert struct.unpack(">II", chunks[0][1][:8]) == (1200, 550)


def test_inspect_plot_needs_a_log_cut_into_ranges(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bib = str(EXAMPLES / "bib" / "service.xml")
    plot = tmp_path / "p.png"
    assert main(["inspect", bib, "--data", str(tmp_path), "--plot", str(plot)]) == 1
    assert "layout must be <sections> of sample ranges" in capsys.readouterr().err
    assert not plot.exists()


def test_kept_sections_cover_the_log_with_transitions_between_ranges() -> None:
    from strapcal.cli.inspect_plot import kept_sections
    from strapcal.service.loader import load_service_file

    service = load_service_file(SERVICE)
    sections = kept_sections(service, 10245)
    assert sum(s.count for s in sections) == 10245
    assert [s.position for s in sections[:3]] == ["S1", "T1", "S2"]
    assert [s.kind for s in sections[:3]] == ["static", "motion", "static"]
    ranges = service.interface.layout.ranges
    gapped = dataclasses.replace(
        service,
        interface=dataclasses.replace(
            service.interface,
            layout=dataclasses.replace(service.interface.layout, ranges=ranges[:1] + ranges[2:]),
        ),
    )
    cut = kept_sections(gapped, 10245)
    assert (cut[1].kind, cut[1].position, cut[1].first, cut[1].count) == ("motion", "", 3761, 416)
