"""Write → read roundtrips for every layout and format (and the fixtures the
reader tests share): the reader must give back exactly what the writer wrote."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
from strapcal.readers import read_data, scan
from strapcal.readers.checksums import compute
from strapcal.readers.writers import Faults, write_raw
from strapcal.service import (
    BinaryFormat,
    BlockPattern,
    Channel,
    ChannelModel,
    Device,
    Field,
    Interface,
    Layout,
    ModelSettings,
    Plan,
    Position,
    ProtocolSettings,
    ServiceFile,
    Stand,
    TextFormat,
)

DEG = math.pi / 180.0


def channels(ids: list[str], kind: str, reading: str = "lsb") -> tuple[Channel, ...]:
    return tuple(Channel(i, kind, 0.0, 54.7356 * DEG, 1e-6, reading, 1e-6, 0.0) for i in ids)


def plan(n_static: int = 2, n_dynamic: int = 1) -> Plan:
    ps = [
        Position(k + 1, f"S{k + 1:02d}", "static", 90 * k * DEG, 90 * DEG, 0.0, 10.0)
        for k in range(n_static)
    ]
    ps += [
        Position(
            n_static + k + 1,
            f"D{k + 1:02d}",
            "dynamic",
            0.0,
            0.0,
            0.0,
            12.0,
            rate=30 * DEG * (-1) ** k,
        )
        for k in range(n_dynamic)
    ]
    return Plan(tuple(ps))


def service(device: Device, iface: Interface, pl: Plan) -> ServiceFile:
    stand = Stand("stand", 55.7558 * DEG, 9.81552, 7.292115e-5)
    model = ModelSettings(tuple(ChannelModel(c.id) for c in device.channels))
    # The fixtures write any number of samples whatever the plan's dwell: completeness
    # has its own tests (test_completeness.py); values span their whole type (saturated).
    iface = dataclasses.replace(
        iface,
        quality=dataclasses.replace(
            iface.quality, sample_count_tolerance=100.0, max_saturated_fraction=1.0
        ),
    )
    return ServiceFile("svc.xml", "0" * 64, device, iface, stand, pl, model, ProtocolSettings())


# --- the three example interfaces -------------------------------------------------


def bib_interface() -> Interface:
    cols = (
        Field("t_ms", "uint32", "timestamp", scale=1e-3),
        Field("psi_i_udeg", "int64", "table-angle", scale=1e-6 * DEG),
    )
    cols += tuple(Field(f"A{i}_ticks", "uint32", "reading", channel=f"A{i}") for i in (1, 2, 3))
    cols += (Field("T_ticks", "uint32", "time-ticks"),)
    cols += tuple(Field(f"G{i}", "int32", "reading", channel=f"G{i}") for i in (1, 2, 3))
    return Interface(
        10.0,
        Layout("file-per-position", file_pattern="bib_{index:03d}.csv"),
        text=TextFormat(",", cols, header_lines=1),
    )


def bib_device() -> Device:
    return Device(
        "bib",
        "IMU",
        "BIB",
        "001",
        channels(["A1", "A2", "A3"], "accelerometer", "tick-ratio")
        + channels(["G1", "G2", "G3"], "gyro"),
    )


BDUS_D_TEMPLATE = (
    "=== POSITION {index} ===",
    "Name: {name}",
    "Table: I={psi_i_deg:.4f} M={psi_m_deg:.4f} O={psi_o_deg:.4f} rate={rate_dps:.4f}",
    "Operator: Demo",
    "--- data ---",
)


def bdus_d_interface() -> Interface:
    cols = (Field("t_s", "float64", "timestamp"),)
    cols += tuple(Field(f"n{i}", "int32", "reading", channel=f"G{i}") for i in (1, 2, 3, 4))
    cols += (Field("temp_c", "float64", "temperature", offset=273.15),)
    blocks = BlockPattern(
        r"^=== POSITION (?P<position>\d+) ===$",
        r"^--- data ---$",
        (("operator", r"^Operator: (.*)$"), ("name", r"^Name: (\S+)")),
        BDUS_D_TEMPLATE,
    )
    return Interface(
        20.0, Layout("blocks", file="bdus_d_run.txt", blocks=blocks), text=TextFormat(None, cols)
    )


def gyro_device(n: int = 4) -> Device:
    return Device(
        "bdus", "RSU", "BDUS", "002", channels([f"G{i}" for i in range(1, n + 1)], "gyro")
    )


def bdus_v_format(**kw: object) -> BinaryFormat:
    fields = (Field("counter", "uint16", "counter"),)
    fields += tuple(Field(f"G{i}", "int32", "reading", channel=f"G{i}") for i in (1, 2, 3, 4))
    fields += (
        Field("temp", "int16", "temperature", scale=0.01, offset=273.15),
        Field("status", "uint8", "status"),
    )
    args = dict(
        sync=b"\xa5\x5a",
        byte_order="big",
        fields=fields,
        checksum="crc16-ccitt",
        checksum_from=2,
        counter_modulo=65536,
    )
    args.update(kw)
    return BinaryFormat(**args)  # type: ignore[arg-type]


def bdus_v_interface(**kw: object) -> Interface:
    return Interface(
        50.0,
        Layout("file-per-position", file_pattern="pos{index:03d}.bin"),
        binary=bdus_v_format(**kw),
    )


# --- values the simulator would produce -------------------------------------------


def random_values(
    iface: Interface, pl: Plan, n: int, seed: int = 0
) -> dict[str, dict[str, np.ndarray]]:
    """Raw field values per position: ints in range of their type, floats with
    full precision, ticks and timestamps realistic."""
    rng = np.random.default_rng(seed)
    out: dict[str, dict[str, np.ndarray]] = {}
    for p in pl.positions:
        vals: dict[str, np.ndarray] = {}
        for f in iface.reading_fields():
            vals[f.name] = _one_field(f, n, rng, iface.sample_rate)
        out[p.name] = vals
    return out


def _one_field(f: Field, n: int, rng: np.random.Generator, rate: float) -> np.ndarray:
    if f.role == "counter":
        return (np.arange(n) + 65530) % 65536
    if f.role == "timestamp":
        t = 1234.5 + np.arange(n) / rate
        return t if f.type.startswith("float") else np.round(t / f.scale).astype(np.int64)
    if f.role == "time-ticks":
        hi = min(2_100_000, np.iinfo(np.dtype(f.type)).max)
        return rng.integers(hi // 2, hi, n)
    if f.role == "temperature":  # a unit's temperature (the readers refuse -100 … 200 °C out)
        raw = (rng.uniform(250.0, 350.0, n) - f.offset) / f.scale
        return raw.astype(f.type) if f.type.startswith("float") else np.round(raw).astype(np.int64)
    if f.role == "reading" and f.type == "uint32":
        return rng.integers(900_000, 1_100_000, n)
    if f.type.startswith("float"):
        return rng.normal(20.0, 5.0, n).astype(f.type)
    info = np.iinfo(np.dtype(f.type))
    return rng.integers(max(info.min, -(2**40)), min(info.max, 2**40), n, endpoint=True)


def expected(
    iface: Interface, device: Device, vals: dict[str, np.ndarray]
) -> dict[str, np.ndarray]:
    """What the reader must return, computed independently of the reader."""
    fields = {f.name: f for f in iface.reading_fields()}
    phys = {k: np.asarray(v, float) * fields[k].scale + fields[k].offset for k, v in vals.items()}
    cols = []
    ticks = next((k for k, f in fields.items() if f.role == "time-ticks"), None)
    for ch in device.channels:
        name = next(k for k, f in fields.items() if f.role == "reading" and f.channel == ch.id)
        cols.append(phys[name] / phys[ticks] if ch.reading == "tick-ratio" else phys[name])
    out = {"readings": np.stack(cols, axis=1)}
    for role, key in (
        ("timestamp", "time"),
        ("table-angle", "table_angle"),
        ("temperature", "temperature"),
    ):
        name = next((k for k, f in fields.items() if f.role == role), None)
        if name is not None:
            out[key] = phys[name] - (phys[name][0] if role == "timestamp" else 0.0)
    if "time" not in out:
        out["time"] = np.arange(len(cols[0])) / iface.sample_rate
    return out


def roundtrip(
    tmp: Path, iface: Interface, device: Device, pl: Plan, n: int = 57, chunk: int = 65536
) -> None:
    """Write random values, read them back, compare exactly, scan cleanly."""
    vals = random_values(iface, pl, n)
    write_raw(iface, pl, tmp, vals)
    raw = read_data(service(device, iface, pl), tmp, chunk_samples=chunk)
    assert [p.position for p in raw.positions] == [p.name for p in pl.positions]
    for p in pl.positions:
        got = raw.by_name(p.name).load()
        want = expected(iface, device, vals[p.name])
        for key, arr in want.items():
            np.testing.assert_array_equal(getattr(got, key), arr, err_msg=f"{p.name} {key}")
        assert (got.temperature is None) == ("temperature" not in want)
        assert (got.table_angle is None) == ("table_angle" not in want)
    for q in scan(raw):
        assert (q.frames, q.samples_kept, q.bad_checksums, q.counter_gaps) == (n, n, 0, 0)


# --- the tests -----------------------------------------------------------------------


def test_bib_csv_tick_ratios_timestamps_table_angle(tmp_path: Path) -> None:
    roundtrip(tmp_path, bib_interface(), bib_device(), plan())


def test_bdus_d_blocks_with_header_fields(tmp_path: Path) -> None:
    pl = plan()
    roundtrip(tmp_path, bdus_d_interface(), gyro_device(), pl)
    raw = read_data(service(gyro_device(), bdus_d_interface(), pl), tmp_path)
    assert raw.headers["S02"] == {"operator": "Demo", "name": "S02"}
    assert raw.positions[1].quality.source == f"bdus_d_run.txt line {5 + 57 + 1}"
    text = (tmp_path / "bdus_d_run.txt").read_text().splitlines()
    assert text[0] == "=== POSITION 1 ===" and text[4] == "--- data ---"


def test_bdus_v_binary_frames(tmp_path: Path) -> None:
    roundtrip(tmp_path, bdus_v_interface(), gyro_device(), plan())


@pytest.mark.parametrize("checksum", ["none", "crc16-ccitt", "crc32", "sum8", "xor8"])
@pytest.mark.parametrize("order", ["little", "big"])
def test_binary_checksums_and_byte_orders(tmp_path: Path, checksum: str, order: str) -> None:
    fields = (
        Field("tick", "uint64", "ignore"),
        Field("cnt", "uint8", "counter"),
        Field("ts", "float64", "timestamp"),
        Field("a", "float32", "reading", channel="G1"),
        Field("b", "int8", "reading", channel="G2"),
        Field("c", "int64", "reading", channel="G3"),
        Field("ang", "float32", "table-angle"),
        Field("tt", "uint16", "time-ticks"),
    )
    fmt = BinaryFormat(b"\xeb\x90\x7e", order, fields, checksum, checksum_from=0)  # type: ignore[arg-type]
    iface = Interface(100.0, Layout("file-per-position", file_pattern="{name}.dat"), binary=fmt)
    dev = Device(
        "d", "t", "m", "s", channels(["G1", "G2"], "gyro") + channels(["G3"], "gyro", "tick-ratio")
    )
    roundtrip(tmp_path, iface, dev, plan(1, 1), n=300, chunk=13)


def test_frames_straddling_every_block_boundary(tmp_path: Path) -> None:
    for chunk in (1, 2, 7):
        roundtrip(
            tmp_path / str(chunk), bdus_v_interface(), gyro_device(), plan(1, 0), n=40, chunk=chunk
        )


def test_text_in_small_blocks(tmp_path: Path) -> None:
    roundtrip(tmp_path, bib_interface(), bib_device(), plan(), n=100, chunk=1)


def _sections(iface: Interface, pl: Plan, n: int) -> Interface:
    ranges = tuple((p.name, k * n, n) for k, p in enumerate(pl.positions))
    return dataclasses.replace(iface, layout=Layout("sections", file="run.dat", ranges=ranges))


def test_sections_by_ranges_text_and_binary(tmp_path: Path) -> None:
    pl = plan()
    text_iface = _sections(
        dataclasses.replace(
            bib_interface(),
            text=dataclasses.replace(bib_interface().text, delimiter=";", header_lines=2),
        ),
        pl,
        31,
    )
    roundtrip(tmp_path / "t", text_iface, bib_device(), pl, n=31)
    roundtrip(
        tmp_path / "b", _sections(bdus_v_interface(), pl, 31), gyro_device(), pl, n=31, chunk=5
    )


def test_sections_by_marker_lines_with_comments(tmp_path: Path) -> None:
    pl = plan()
    fmt = dataclasses.replace(bdus_d_interface().text, comment="#", header_lines=1)
    iface = Interface(
        20.0,
        Layout(
            "sections",
            file="run.txt",
            marker=r"^# position (?P<position>\S+)",
            marker_template="# position {name} ({kind}, {rate_dps:.1f} deg/s)",
        ),
        text=fmt,
    )
    roundtrip(tmp_path, iface, gyro_device(), pl)
    lines = (tmp_path / "run.txt").read_text().splitlines()
    assert lines[0] == "# position S01 (static, 0.0 deg/s)" and lines[1].startswith("t_s n1")


def test_decimal_comma_and_whitespace(tmp_path: Path) -> None:
    fmt = dataclasses.replace(bdus_d_interface().text, delimiter=";", decimal=",")
    iface = Interface(20.0, Layout("file-per-position", file_pattern="p{index}.txt"), text=fmt)
    roundtrip(tmp_path, iface, gyro_device(), plan())


def test_same_inputs_same_bytes(tmp_path: Path) -> None:
    iface, pl = bdus_v_interface(), plan()
    vals = random_values(iface, pl, 50)
    faults = Faults(bad_checksum_frames=2, dropped_frames=1, seed=3)
    a = [p.read_bytes() for p in write_raw(iface, pl, tmp_path / "a", vals, faults)]
    b = [p.read_bytes() for p in write_raw(iface, pl, tmp_path / "b", vals, faults)]
    assert a == b and len(a) == 3


def test_file_hashes(tmp_path: Path) -> None:
    import hashlib

    iface, pl = bdus_v_interface(), plan()
    paths = write_raw(iface, pl, tmp_path, random_values(iface, pl, 20))
    raw = read_data(service(gyro_device(), iface, pl), tmp_path)
    assert raw.file_sha256 == {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in paths}


def test_checksum_check_values() -> None:
    import binascii
    import zlib

    row = np.frombuffer(b"123456789", np.uint8).reshape(1, 9)
    assert compute("crc16-ccitt", row, 0, 9)[0] == 0x29B1  # CRC-16/CCITT-FALSE check value
    assert compute("crc32", row, 0, 9)[0] == 0xCBF43926
    rows = np.random.default_rng(5).integers(0, 256, (50, 20), dtype=np.uint8)
    for a, b in ((0, 20), (3, 18)):
        c16, c32 = compute("crc16-ccitt", rows, a, b), compute("crc32", rows, a, b)
        for i in range(50):
            data = rows[i, a:b].tobytes()
            assert c16[i] == binascii.crc_hqx(data, 0xFFFF) and c32[i] == zlib.crc32(data)
            assert compute("sum8", rows, a, b)[i] == sum(data) % 256
