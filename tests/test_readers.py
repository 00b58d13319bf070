"""Fault corpus: every raw-file defect is counted, and beyond its limit reported
with the file, the position and the record, line or byte — never a traceback."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import numpy as np
import pytest
from strapcal.errors import StrapcalError
from strapcal.readers import read_data, scan
from strapcal.readers.binary import frame_dtype
from strapcal.readers.writers import Faults, write_raw
from strapcal.service import Field, Interface, QualityLimits
from test_writers_roundtrip import (
    bdus_d_interface,
    bdus_v_format,
    bdus_v_interface,
    bib_device,
    bib_interface,
    gyro_device,
    plan,
    random_values,
    service,
)

N = 200
FRAME = frame_dtype(bdus_v_format()).itemsize  # 25 bytes


def _binary(
    tmp: Path, faults: Faults | None = None, iface: Interface | None = None, n: int = N
) -> tuple[Interface, list[Path]]:
    iface = iface or bdus_v_interface()
    paths = write_raw(iface, plan(), tmp, random_values(iface, plan(), n), faults)
    return iface, paths


def _read(
    tmp: Path, iface: Interface, device=None, chunk: int = 64, limits: QualityLimits | None = None
):
    svc = service(
        device or gyro_device(),
        iface if limits is None else dataclasses.replace(iface, quality=limits),
        plan(),
    )
    return read_data(svc, tmp, chunk_samples=chunk)


def _fails(raw, pattern: str) -> StrapcalError:
    with pytest.raises(StrapcalError) as err:
        scan(raw)
    assert re.search(pattern, str(err.value)), str(err.value)
    return err.value


def _quality(raw, name: str = "S01"):
    for _ in raw.by_name(name).chunks():
        pass
    return raw.by_name(name).quality


# --- binary ----------------------------------------------------------------------


def test_truncated_last_frame_is_counted_not_fatal(tmp_path: Path) -> None:
    iface, paths = _binary(tmp_path, Faults(truncate_bytes=7))
    raw = _read(tmp_path, iface)
    qs = scan(raw)
    assert paths[-1].name == "pos003.bin"
    q = qs[-1]
    assert (q.truncated_bytes, q.frames, q.samples_kept, q.resyncs) == (FRAME - 7, N - 1, N - 1, 0)
    assert raw.places["D01"]["truncated"] == f"byte {(N - 1) * FRAME}"


def test_bad_crc_frames(tmp_path: Path) -> None:
    iface, _ = _binary(tmp_path, Faults(bad_checksum_frames={"S02": [10, 11, 150]}))
    raw = _read(tmp_path, iface)
    q = _quality(raw, "S02")
    assert (q.frames, q.bad_checksums, q.samples_kept, q.counter_gaps, q.resyncs) == (
        N,
        3,
        N - 3,
        0,
        0,
    )
    _fails(
        raw,
        r"^pos002\.bin: position S02: 1\.5 % frames with a bad CRC-16/CCITT-FALSE checksum "
        r"\(3 of 200\), limit 1 %, first at frame 11 at byte 250$",
    )


def test_bad_crc_within_limit_passes(tmp_path: Path) -> None:
    iface, _ = _binary(tmp_path, Faults(bad_checksum_frames={"S01": [5]}))
    assert scan(_read(tmp_path, iface))[0].bad_checksums == 1


def test_wrong_sync_word_resyncs_and_shows_as_counter_gap(tmp_path: Path) -> None:
    iface, paths = _binary(tmp_path)
    data = bytearray(paths[0].read_bytes())
    data[50 * FRAME] ^= 0xFF  # frame 51 loses its sync
    paths[0].write_bytes(bytes(data))
    raw = _read(tmp_path, iface, limits=QualityLimits(max_counter_gaps=0))
    q = _quality(raw)
    assert (q.frames, q.resyncs, q.counter_gaps, q.missing_frames, q.samples_kept) == (
        N - 1,
        1,
        1,
        1,
        N - 1,
    )
    got = raw.by_name("S01").load()
    assert got.time[50] == 51 / 50.0  # the slot of the lost frame stays empty
    _fails(
        raw,
        r"^pos001\.bin: position S01: 1 frame-counter gaps \(1 frames missing\), limit 0, "
        rf"first at byte {51 * FRAME}$",
    )


def test_dropped_frames_counter_gaps_beyond_limit(tmp_path: Path) -> None:
    drops = {"D01": list(range(5, 185, 15))}  # 12 separate gaps
    iface, _ = _binary(tmp_path, Faults(dropped_frames=drops))
    raw = _read(tmp_path, iface)
    q = _quality(raw, "D01")
    assert (q.counter_gaps, q.missing_frames, q.frames, q.resyncs) == (12, 12, N - 12, 0)
    _fails(
        raw,
        r"^pos003\.bin: position D01: 12 frame-counter gaps \(12 frames missing\), limit 10, "
        rf"first at byte {5 * FRAME}$",
    )


def test_garbage_bytes_resync(tmp_path: Path) -> None:
    iface, paths = _binary(tmp_path)
    data = paths[0].read_bytes()
    junk = b"garbage\xa5\x5a\x00\x01" * 3  # false sync words inside
    led = b"\xa5\x5a\x00\x01garbage"  # where a frame should start: a bad frame
    paths[0].write_bytes(junk + data[: 70 * FRAME] + led + data[70 * FRAME :])
    for chunk in (3, 64, 100000):
        q = scan(_read(tmp_path, iface, chunk=chunk))[0]
        assert (q.frames, q.samples_kept, q.resyncs, q.counter_gaps, q.bad_checksums) == (
            N + 1,
            N,
            2,
            0,
            1,
        )


def test_garbage_inside_a_frame(tmp_path: Path) -> None:
    iface, paths = _binary(tmp_path)
    data = paths[0].read_bytes()
    cut = 30 * FRAME + 9
    paths[0].write_bytes(data[:cut] + b"\x00\x11\x22" + data[cut:])
    q = scan(_read(tmp_path, iface, chunk=16))[0]
    assert (q.frames, q.bad_checksums, q.resyncs, q.counter_gaps, q.samples_kept) == (
        N,
        1,
        1,
        0,
        N - 1,
    )


def test_nan_in_float_field(tmp_path: Path) -> None:
    fmt = bdus_v_format()
    fields = tuple(
        dataclasses.replace(f, type="float32") if f.name == "G3" else f for f in fmt.fields
    )
    iface = dataclasses.replace(bdus_v_interface(), binary=dataclasses.replace(fmt, fields=fields))
    iface, _ = _binary(tmp_path, Faults(nan_samples={"S02": [3, 77]}), iface)
    raw = _read(tmp_path, iface, limits=QualityLimits(max_nonfinite_fraction=0.001))
    q = _quality(raw, "S02")
    assert (q.nonfinite, q.samples_kept, q.frames) == (2, N - 2, N)
    assert np.isfinite(raw.by_name("S02").load().readings).all()
    _fails(
        raw,
        r"^pos002\.bin: position S02: 2 non-finite samples \(1 %\), limit 0\.1 %, "
        rf"first at byte {3 * FRAME}$",
    )


def test_empty_file(tmp_path: Path) -> None:
    iface, paths = _binary(tmp_path)
    paths[1].write_bytes(b"")
    _fails(_read(tmp_path, iface), r"^pos002\.bin: position S02: no samples kept \(0 frames")


def test_missing_position_file(tmp_path: Path) -> None:
    iface, paths = _binary(tmp_path)
    paths[2].unlink()
    with pytest.raises(
        StrapcalError, match=r"^pos003\.bin: position D01: raw data file is missing$"
    ):
        _read(tmp_path, iface)


def test_too_few_samples_kept(tmp_path: Path) -> None:
    iface, _ = _binary(tmp_path, Faults(dropped_frames={"S01": list(range(100, 120))}))
    raw = _read(tmp_path, iface, limits=QualityLimits(max_counter_gaps=100))
    _fails(raw, r"^pos001\.bin: position S01: 90 % of the samples kept \(180 of 200\), limit 95 %$")


def test_quality_not_double_counted(tmp_path: Path) -> None:
    iface, _ = _binary(tmp_path, Faults(bad_checksum_frames={"S01": [1]}))
    raw = _read(tmp_path, iface)
    scan(raw)
    scan(raw)
    assert raw.positions[0].quality.bad_checksums == 1 and raw.positions[0].quality.frames == N


# --- delimited text ----------------------------------------------------------------


def _bib(tmp: Path, faults: Faults | None = None) -> list[Path]:
    return write_raw(
        bib_interface(), plan(), tmp, random_values(bib_interface(), plan(), N), faults
    )


def _edit_line(path: Path, line_no: int, edit) -> None:
    lines = path.read_text().splitlines(keepends=True)
    lines[line_no - 1] = edit(lines[line_no - 1])
    path.write_text("".join(lines))


def test_wrong_column_count(tmp_path: Path) -> None:
    paths = _bib(tmp_path)
    _edit_line(paths[1], 17, lambda s: s.rstrip("\n") + ",42\n")
    raw = _read(tmp_path, bib_interface(), bib_device())
    q = _quality(raw, "S02")
    assert (q.malformed, q.frames, q.samples_kept) == (1, N, N - 1)
    _fails(
        raw,
        r"^bib_002\.csv: position S02: 1 malformed records \(0\.5 %\), limit 0 %, "
        r"first at line 17 \(10 columns, expected 9\)$",
    )


def test_unparsable_number(tmp_path: Path) -> None:
    paths = _bib(tmp_path)
    _edit_line(paths[0], 123, lambda s: ",".join(["12x4"] + s.split(",")[1:]))
    raw = _read(tmp_path, bib_interface(), bib_device(), chunk=50)
    q = _quality(raw)
    assert (q.malformed, q.samples_kept) == (1, N - 1)
    got = raw.by_name("S01").load()
    assert got.time.size == N - 1
    _fails(
        raw,
        r"^bib_001\.csv: position S01: 1 malformed records .* first at line 123 "
        r"\(t_ms = '12x4' is not an integer\)$",
    )


def test_nan_in_text(tmp_path: Path) -> None:
    _bib(tmp_path, Faults(nan_samples={"D01": [40]}))
    raw = _read(tmp_path, bib_interface(), bib_device())
    q = _quality(raw, "D01")
    assert (q.nonfinite, q.malformed, q.samples_kept) == (1, 0, N - 1)
    _fails(raw, r"^bib_003\.csv: position D01: 1 non-finite samples .* first at line 42$")


def test_header_only_text_file(tmp_path: Path) -> None:
    paths = _bib(tmp_path)
    paths[0].write_text(paths[0].read_text().splitlines()[0] + "\n")
    _fails(
        _read(tmp_path, bib_interface(), bib_device()),
        r"^bib_001\.csv: position S01: no samples kept",
    )


def test_comments_and_blank_lines_are_not_records(tmp_path: Path) -> None:
    iface = dataclasses.replace(
        bib_interface(), text=dataclasses.replace(bib_interface().text, comment="#")
    )
    paths = write_raw(iface, plan(), tmp_path, random_values(iface, plan(), N))
    _edit_line(paths[0], 10, lambda s: "# operator paused\n\n" + s)
    _edit_line(paths[0], 30, lambda s: s.replace(",", ";", 1))  # the file's line 30
    raw = _read(tmp_path, iface, bib_device())
    q = _quality(raw)
    assert (q.frames, q.malformed, q.samples_kept) == (N, 1, N - 1)
    _fails(raw, r"first at line 30 \(8 columns, expected 9\)$")
    assert raw.by_name("S01").load().time.size == N - 1


# --- blocks and sections -------------------------------------------------------------


def _bdus_d(tmp: Path) -> Path:
    iface = bdus_d_interface()
    return write_raw(iface, plan(), tmp, random_values(iface, plan(), 30))[0]


def test_block_header_names_unknown_position(tmp_path: Path) -> None:
    path = _bdus_d(tmp_path)
    path.write_text(path.read_text().replace("=== POSITION 2 ===", "=== POSITION 9 ==="))
    with pytest.raises(
        StrapcalError,
        match=r"^bdus_d_run\.txt: line 36: names position '9', "
        r"which is not in the plan$",
    ):
        _read(tmp_path, bdus_d_interface())


def test_missing_block(tmp_path: Path) -> None:
    path = _bdus_d(tmp_path)
    text = path.read_text()
    path.write_text(text[: text.index("=== POSITION 3 ===")])
    with pytest.raises(
        StrapcalError, match=r"^bdus_d_run\.txt: position D01: no block for this position"
    ):
        _read(tmp_path, bdus_d_interface())


def test_duplicate_block(tmp_path: Path) -> None:
    path = _bdus_d(tmp_path)
    path.write_text(path.read_text().replace("=== POSITION 3 ===", "=== POSITION 1 ==="))
    with pytest.raises(
        StrapcalError,
        match=r"^bdus_d_run\.txt: line 71: second block for position S01 "
        r"\(first at bdus_d_run\.txt line 1\)$",
    ):
        _read(tmp_path, bdus_d_interface())


def test_block_without_data_start_line(tmp_path: Path) -> None:
    path = _bdus_d(tmp_path)
    text = path.read_text()
    k = text.index("=== POSITION 2 ===")
    path.write_text(text[:k] + text[k:].replace("--- data ---\n", "", 1))
    with pytest.raises(
        StrapcalError, match=r"^bdus_d_run\.txt: line 36: block of position '2' has no data-start"
    ):
        _read(tmp_path, bdus_d_interface())


def test_malformed_line_inside_block(tmp_path: Path) -> None:
    path = _bdus_d(tmp_path)
    _edit_line(path, 45, lambda s: s.replace(" ", "  oops ", 1))
    raw = _read(tmp_path, bdus_d_interface())
    assert _quality(raw, "S02").malformed == 1
    _fails(
        raw,
        r"^bdus_d_run\.txt line 36: position S02: 1 malformed records .* first at line 45 "
        r"\(7 columns, expected 6\)$",
    )


def test_missing_single_file(tmp_path: Path) -> None:
    with pytest.raises(StrapcalError, match=r"^bdus_d_run\.txt: raw data file is missing$"):
        _read(tmp_path, bdus_d_interface())


def test_sections_range_past_end_of_file(tmp_path: Path) -> None:
    ranges = (("S01", 0, 20), ("S02", 20, 20), ("D01", 40, 20))
    iface = dataclasses.replace(
        bib_interface(),
        layout=dataclasses.replace(
            bib_interface().layout, kind="sections", file="run.csv", ranges=ranges
        ),
    )
    write_raw(iface, plan(), tmp_path, random_values(iface, plan(), 20))
    bad = dataclasses.replace(
        iface, layout=dataclasses.replace(iface.layout, ranges=ranges[:2] + (("D01", 40, 25),))
    )
    with pytest.raises(
        StrapcalError,
        match=r"^run\.csv: position D01: section records 40\.\.64 run past "
        r"the end of the file \(60 records\)$",
    ):
        _read(tmp_path, bad, bib_device())


def test_reading_field_missing_for_channel(tmp_path: Path) -> None:
    iface = bdus_v_interface()
    fields = tuple(f for f in iface.binary.fields if f.name != "G4")
    bad = dataclasses.replace(iface, binary=dataclasses.replace(iface.binary, fields=fields))
    with pytest.raises(
        StrapcalError, match=r"^svc\.xml: interface: channel G4 has 0 reading fields"
    ):
        _read(tmp_path, bad)


def test_unused_field_type_sizes_match_frame() -> None:
    assert FRAME == 2 + 2 + 16 + 2 + 1 + 2
    assert Field("x", "int8", "ignore").type == "int8"


def test_random_damage_same_result_for_every_block_size(tmp_path: Path) -> None:
    """Garbage, sync-led junk and flipped bytes at random places: every block size
    gives the same samples and counts, and every kept frame is an original one."""
    iface, paths = _binary(tmp_path, n=600)
    data = bytearray(paths[0].read_bytes())
    rng = np.random.default_rng(11)
    for at in sorted(rng.choice(len(data), 12, replace=False).tolist(), reverse=True):
        kind = at % 3
        if kind == 0:
            data[at] ^= 0x10
        else:
            data[at:at] = (b"\xa5\x5a" if kind == 1 else b"") + rng.bytes(int(rng.integers(1, 40)))
    paths[0].write_bytes(bytes(data))
    results = []
    for chunk in (1, 2, 5, 64, 10**6):
        lax = QualityLimits(max_counter_gaps=100, max_bad_checksum_fraction=1.0)
        raw = _read(tmp_path, iface, chunk=chunk, limits=lax)
        got = raw.by_name("S01").load()
        results.append(
            (got.readings.tobytes(), got.time.tobytes(), dataclasses.astuple(scan(raw)[0]))
        )
    assert all(r == results[0] for r in results[1:])
    vals = random_values(iface, plan(), 600)["S01"]
    orig = {tuple(row) for row in np.stack([vals[f"G{i}"] for i in (1, 2, 3, 4)], 1).tolist()}
    kept = {
        tuple(row) for row in np.frombuffer(results[0][0]).reshape(-1, 4).astype(np.int64).tolist()
    }
    assert kept <= orig and len(kept) >= 600 - 30


def test_crlf_and_blank_lines_in_text(tmp_path: Path) -> None:
    paths = _bib(tmp_path)
    lines = paths[0].read_text().splitlines()
    paths[0].write_bytes(
        ("\r\n".join(lines[:50]) + "\r\n\r\n" + "\r\n".join(lines[50:]) + "\r\n").encode()
    )
    raw = _read(tmp_path, bib_interface(), bib_device())
    q = _quality(raw)
    assert (q.frames, q.malformed, q.samples_kept) == (N, 0, N)
    want = random_values(bib_interface(), plan(), N)["S01"]
    np.testing.assert_array_equal(raw.by_name("S01").load().readings[:, 3], want["G1"])
