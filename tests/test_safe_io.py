"""Issue 15: confined templates, bounded service files, text that displays as
stored, and outputs that never replace data or inputs."""

from __future__ import annotations

import resource
import time
from pathlib import Path

import pytest
from strapcal.errors import StrapcalError, printable
from strapcal.readers import SIMULATED_MARKER, read_data
from strapcal.service.loader import load_service_file

ROOT = Path(__file__).resolve().parent.parent
SERVICE = (ROOT / "examples" / "bdus-v" / "service.xml").read_text(encoding="utf-8")


def _svc(tmp_path: Path, text: str) -> str:
    path = tmp_path / "service.xml"
    path.write_text(text, encoding="utf-8")
    return str(path)


def test_user_template_cannot_reach_python(tmp_path: Path) -> None:
    from strapcal.render.typst.templates import render

    (tmp_path / "evil.typ.j2").write_text(
        '{{ cycler.__init__.__globals__.os.popen("id").read() }}', encoding="utf-8"
    )
    with pytest.raises(StrapcalError, match="template error: .*unsafe|template error: .*access"):
        render("evil.typ.j2", tmp_path)


def test_user_template_folder_is_confined(tmp_path: Path) -> None:
    import jinja2
    from strapcal.render.typst.templates import _UserLoader

    (tmp_path / "secret.txt").write_text("secret", encoding="utf-8")
    (tmp_path / "t").mkdir()
    with pytest.raises(jinja2.TemplateNotFound):
        _UserLoader(tmp_path / "t").get_source(None, "../secret.txt")  # type: ignore[arg-type]


def test_a_50_mb_service_file_is_refused_fast(tmp_path: Path) -> None:
    path = tmp_path / "big.xml"
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(SERVICE.replace("</service-file>", "<!--"))
        fh.write("x" * 50_000_000)
        fh.write("-->\n</service-file>\n")
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    t0 = time.perf_counter()
    with pytest.raises(
        StrapcalError, match=r"file of 5\d{7} bytes is larger than 8388608: refused"
    ):
        load_service_file(str(path))
    assert time.perf_counter() - t0 < 1.0
    grown_mb = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before) / 1024
    assert grown_mb < 200


def test_duplicate_tolerance_is_a_schema_error(tmp_path: Path) -> None:
    tol = '<tolerance parameter="mu" unit="deg/h">20</tolerance>'
    text = SERVICE.replace(tol, tol + '<tolerance parameter="mu" unit="deg/h">2000</tolerance>', 1)
    with pytest.raises(StrapcalError, match=r"tolerance\[2\]: schema violation: duplicated value"):
        load_service_file(_svc(tmp_path, text))


def test_bidi_override_in_a_serial_is_refused(tmp_path: Path) -> None:
    text = SERVICE.replace('serial="0001"', 'serial="abc\u202edcba\u202c"')
    with pytest.raises(StrapcalError) as err:
        load_service_file(_svc(tmp_path, text))
    msg = str(err.value)
    assert "attribute serial holds the control or bidi character U+202E at position 4" in msg
    assert "\u202e" not in msg and "abc\\u202edcba\\u202c" in msg


def test_c1_control_is_refused_and_never_echoed(tmp_path: Path, capsys) -> None:
    from strapcal.cli.app import main

    path = _svc(
        tmp_path,
        SERVICE.replace(
            "<description>FOG 1</description>", "<description>FOG\u009b2J 1</description>"
        ),
    )
    assert main(["validate", path]) == 1
    err = capsys.readouterr().err
    assert "U+009B" in err and "\u009b" not in err


def test_printable_escapes_controls() -> None:
    assert printable("a\u202eb\x1b[2Jc\td") == "a\\u202eb\\u001b[2Jc\td"


def test_simulate_refuses_a_folder_with_data(tmp_path: Path) -> None:
    from strapcal.simulate.files import simulate
    from strapcal.simulate.truth import load_truth

    sf = load_service_file(str(ROOT / "examples" / "bdus-v" / "service.xml"))
    truth = load_truth(str(ROOT / "examples" / "bdus-v" / "truth.xml"), sf)
    (tmp_path / "pos001.bin").write_bytes(b"measured")
    with pytest.raises(StrapcalError, match="is not an empty folder: simulate would write over"):
        simulate(sf, truth, tmp_path, 1)
    assert (tmp_path / "pos001.bin").read_bytes() == b"measured"


def test_simulated_marker_is_recorded(tmp_path: Path) -> None:
    sf = load_service_file(str(ROOT / "examples" / "bdus-v" / "service.xml"))
    data = ROOT / "examples" / "bdus-v" / "data"
    assert read_data(sf, data).simulated == (data / SIMULATED_MARKER).is_file()
    for f in data.iterdir():
        (tmp_path / f.name).write_bytes(f.read_bytes())
    (tmp_path / SIMULATED_MARKER).write_text("SIMULATED\n")
    assert read_data(sf, tmp_path).simulated
    (tmp_path / SIMULATED_MARKER).unlink()
    assert not read_data(sf, tmp_path).simulated


def test_stale_temporary_files_are_removed(tmp_path: Path) -> None:
    import os

    from strapcal.atomic import write_bytes

    stale = tmp_path / ".out.pdf.abc123.tmp"
    fresh = tmp_path / ".out.pdf.def456.tmp"
    stale.write_bytes(b"half")
    fresh.write_bytes(b"half")
    os.utime(stale, (0, 0))  # a killed run long ago
    write_bytes(tmp_path / "out.pdf", b"whole")
    assert not stale.exists() and fresh.exists()
    assert (tmp_path / "out.pdf").read_bytes() == b"whole"


def test_inspect_shows_an_incomplete_position_then_fails(tmp_path: Path, capsys) -> None:
    from strapcal.cli.app import main

    data = ROOT / "examples" / "bdus-v" / "data"
    for f in data.iterdir():
        (tmp_path / f.name).write_bytes(f.read_bytes())
    (tmp_path / "pos002.bin").write_bytes((data / "pos002.bin").read_bytes()[:2500])
    svc = str(ROOT / "examples" / "bdus-v" / "service.xml")
    assert main(["inspect", svc, "--data", str(tmp_path)]) == 1
    out = capsys.readouterr()
    assert "S02" in out.out
    assert "pos002.bin: position S02: incomplete: 100 samples where the plan's dwell" in out.err
