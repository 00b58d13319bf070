"""The three example service files load into the right SI values; the schema is
documented throughout; plans expand as written; the stand program adds up."""

from __future__ import annotations

import csv
import hashlib
import importlib.resources
import io
import math
import re
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.service import DEFAULT_SEQUENCE, ServiceFile
from strapcal.service.loader import load_service_file
from strapcal.service.program import stand_program, total_time, write_program_csv, write_program_xml
from strapcal.service.table_angles import body_up, direction_angles
from strapcal.service.xmlsafe import parse_xml, validate

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
DEG = math.pi / 180.0
XS = "{http://www.w3.org/2001/XMLSchema}"
FACES = {
    "+x": (1, 0, 0),
    "-x": (-1, 0, 0),
    "+y": (0, 1, 0),
    "-y": (0, -1, 0),
    "+z": (0, 0, 1),
    "-z": (0, 0, -1),
}


@pytest.fixture(scope="module")
def bib() -> ServiceFile:
    return load_service_file(str(EXAMPLES / "bib" / "service.xml"))


@pytest.fixture(scope="module")
def bdus_d() -> ServiceFile:
    return load_service_file(str(EXAMPLES / "bdus-d" / "service.xml"))


@pytest.fixture(scope="module")
def bdus_v() -> ServiceFile:
    return load_service_file(str(EXAMPLES / "bdus-v" / "service.xml"))


def axis(alpha_x: float, alpha_z: float) -> np.ndarray:
    # Eq. 7
    return np.array(
        [
            math.cos(alpha_z),
            -math.sin(alpha_z) * math.cos(alpha_x),
            math.sin(alpha_z) * math.sin(alpha_x),
        ]
    )


# ---------------------------------------------------------------- schema


def test_every_declaration_is_documented() -> None:
    xsd = importlib.resources.files("strapcal.schema").joinpath("servicefile.xsd").read_bytes()
    tree = etree.fromstring(xsd)
    decls = tree.iter(f"{XS}element", f"{XS}attribute")
    undocumented = [
        d.get("name")
        for d in decls
        if not (d.findtext(f"{XS}annotation/{XS}documentation") or "").strip()
    ]
    assert undocumented == []
    assert len(list(tree.iter(f"{XS}element"))) > 60


@pytest.mark.parametrize("name", ["bib", "bdus-d", "bdus-v", "mpu6050-handheld"])
def test_examples_validate_with_the_reusable_helpers(name: str) -> None:
    path = str(EXAMPLES / name / "service.xml")
    validate(parse_xml(path), "servicefile.xsd", path)


# ---------------------------------------------------------------- bib


def test_bib_counts_and_sha(bib: ServiceFile) -> None:
    assert [c.id for c in bib.device.channels] == ["A1", "A2", "A3", "G1", "G2", "G3"]
    assert Counter(p.kind for p in bib.plan.positions) == {"static": 146, "dynamic": 64}
    assert [p.index for p in bib.plan.positions] == list(range(1, 211))
    assert len({p.name for p in bib.plan.positions}) == 210
    data = (EXAMPLES / "bib" / "service.xml").read_bytes()
    assert bib.sha256 == hashlib.sha256(data).hexdigest()


def test_bib_stand_in_si(bib: ServiceFile) -> None:
    st = bib.stand
    assert st.latitude == pytest.approx(55.7558 * DEG, rel=1e-15)
    assert (st.g, st.earth_rate) == (9.81552, 7.292115e-5)
    assert st.sequence == DEFAULT_SEQUENCE and st.gravity_convention == "gravity"
    acc = st.accuracy
    assert acc.psi_i == acc.psi_m == acc.psi_o == pytest.approx(3 / 3600 * DEG)
    assert acc.latitude == pytest.approx(DEG / 3600)
    assert (acc.rate, acc.chi, acc.g, acc.earth_rate) == (1e-5, 1e-6, 2e-5, 1e-10)


def test_bib_channels_in_si(bib: ServiceFile) -> None:
    a1, g1 = bib.device.channel("A1"), bib.device.channel("G1")
    assert (a1.reading, a1.scale, a1.bias) == ("tick-ratio", 30.0, -15.0)
    assert a1.alpha_z == pytest.approx(54.7356 * DEG)
    assert (g1.reading, g1.scale, g1.noise_density) == ("lsb", 1e-6, 3e-7)
    tol = {t.parameter: t.limit for t in g1.tolerances}
    assert tol["beta"] == pytest.approx(0.01)
    assert tol["tau"] == pytest.approx(2 * DEG / 3600 / 9.80665)
    # the skewed triad is orthogonal to the printed precision of 54.7356 deg
    e = [
        axis(bib.device.channel(c).alpha_x, bib.device.channel(c).alpha_z)
        for c in ("A1", "A2", "A3")
    ]
    assert abs(e[0] @ e[1]) < 1e-5 and abs(e[1] @ e[2]) < 1e-5


def test_bib_interface(bib: ServiceFile) -> None:
    text = bib.interface.text
    assert bib.interface.sample_rate == 10.0 and text is not None and text.delimiter == ","
    cols = {c.name: c for c in text.columns}
    assert cols["t_ms"].scale == pytest.approx(1e-3)
    assert cols["psi_i_udeg"].scale == pytest.approx(1e-6 * DEG)
    assert cols["T_ticks"].role == "time-ticks" and cols["T_ticks"].channel is None
    assert bib.interface.layout.file_pattern.format(index=7) == "bib_007.csv"
    assert bib.interface.quality.max_nonfinite_fraction == 0.001


def test_bib_canonical_faces_and_dynamics(bib: ServiceFile) -> None:
    pos = bib.plan.positions
    faces = [tuple(np.round(body_up(bib.stand, p), 12)) for p in pos[:24:4]]
    assert faces == [FACES[f] for f in ("+x", "-x", "+y", "-y", "+z", "-z")]
    assert [round(p.psi_i / DEG) for p in pos[:4]] == [0, 90, 180, 270]
    d = [p for p in pos if p.kind == "dynamic"]
    assert d[0].name == "D01" and d[0].rate == pytest.approx(30 * DEG)
    assert d[1].rate == pytest.approx(-30 * DEG) and d[0].duration == pytest.approx(12.0)
    assert [tuple(np.round(body_up(bib.stand, p), 12)) for p in d[:12:2]] == [
        FACES[f] for f in ("+x", "+y", "+z", "-x", "-y", "-z")
    ]
    slow = [p for p in d if abs(p.rate) < 11 * DEG]
    assert len(slow) == 26 and all(p.duration == pytest.approx(36.0) for p in slow)


def test_bib_model(bib: ServiceFile) -> None:
    for cm in bib.model.channels:
        assert (cm.degree, cm.max_degree, cm.nonlinear) == (None, 2, ("w",))
    assert bib.model.averaging_time == 10.0
    assert bib.protocol.language == "ru"


# ---------------------------------------------------------------- bdus-d, bdus-v


def test_bdus_d(bdus_d: ServiceFile) -> None:
    ch = bdus_d.device.channels
    e = {c.id: axis(c.alpha_x, c.alpha_z) for c in ch}
    r = math.sqrt(0.5)
    assert np.allclose(e["G1"], [r, -r, 0]) and np.allclose(e["G3"], [r, r, 0])
    assert np.allclose(e["G2"], [0, 0, 1]) and np.allclose(e["G4"], [0, 0, 1])
    assert all(c.scale == 5e-6 for c in ch)
    assert Counter(p.kind for p in bdus_d.plan.positions) == {"static": 24, "dynamic": 104}
    slow = [p for p in bdus_d.plan.positions if abs(p.rate) == pytest.approx(5 * DEG)]
    assert len(slow) == 26 and all(p.duration == pytest.approx(72.0) for p in slow)
    layout = bdus_d.interface.layout
    assert layout.kind == "blocks" and layout.blocks is not None
    m = re.match(layout.blocks.start, layout.blocks.template[0].format(index=17))
    assert m is not None and m.group("position") == "17"
    temp = bdus_d.interface.text.columns[-1]
    assert (temp.role, temp.scale, temp.offset) == ("temperature", 1.0, 273.15)
    assert bdus_d.interface.text.delimiter is None


def test_bdus_v(bdus_v: ServiceFile) -> None:
    b = bdus_v.interface.binary
    assert b is not None and bdus_v.interface.text is None
    assert (b.sync, b.byte_order, b.checksum) == (b"\xa5\x5a", "big", "crc16-ccitt")
    assert (b.checksum_from, b.counter_modulo) == (2, 65536)
    assert [f.name for f in b.fields] == [
        "counter",
        "G1",
        "G2",
        "G3",
        "G4",
        "temperature",
        "status",
    ]
    temp = b.fields[5]
    assert temp.scale == pytest.approx(0.01) and temp.offset == pytest.approx(273.15)
    assert bdus_v.interface.sample_rate == 50.0
    rates = sorted({round(abs(p.rate) / DEG, 9) for p in bdus_v.plan.positions if p.rate})
    assert rates == [20, 60, 120, 200]
    e = np.array([axis(c.alpha_x, c.alpha_z) for c in bdus_v.device.channels])
    assert np.linalg.matrix_rank(e[[0, 1, 2]]) == 3


# ---------------------------------------------------------------- plan expansion


@pytest.mark.parametrize("text", ["+x+y", "-x+y", "+y-z", "+x+y+z", "-x-y+z", "+x-y-z"])
def test_direction_angles_reproduce_the_direction(text: str) -> None:
    d = np.array(
        [
            sum(1.0 if s == "+" else -1.0 for s, a in re.findall(r"([+-])([xyz])", text) if a == ax)
            for ax in "xyz"
        ]
    )
    d /= np.linalg.norm(d)
    psi_m, psi_o = direction_angles(d)
    back = [math.cos(psi_m), math.sin(psi_o) * math.sin(psi_m), math.cos(psi_o) * math.sin(psi_m)]
    assert np.allclose(back, d, atol=1e-15)


def _variant(tmp_path: Path, old: str, new: str) -> Path:
    text = (EXAMPLES / "bdus-v" / "service.xml").read_text("utf-8")
    assert old in text
    out = tmp_path / "service.xml"
    out.write_text(text.replace(old, new), "utf-8")
    return out


def test_explicit_positions_and_tumble(tmp_path: Path) -> None:
    extra = """<settle-time unit="s">5</settle-time>
    <position kind="rotation" name="ROT1" direction="+z">
      <total-angle unit="deg">-360</total-angle><dwell unit="s">20</dwell>
    </position>
    <position kind="dynamic" revolutions="2"><psi-m unit="deg">90</psi-m>
      <psi-o unit="deg">0</psi-o><rate unit="deg/s">45</rate></position>
    <tumble axis="x"><step unit="deg">90</step><dwell unit="s">3</dwell></tumble>"""
    sf = load_service_file(str(_variant(tmp_path, '<settle-time unit="s">5</settle-time>', extra)))
    rot, dyn = sf.plan.positions[0], sf.plan.positions[1]
    assert (rot.name, rot.kind, rot.total_angle) == (
        "ROT1",
        "rotation",
        pytest.approx(-2 * math.pi),
    )
    assert (dyn.name, dyn.duration) == ("D001", pytest.approx(16.0))
    tumble = [tuple(np.round(body_up(sf.stand, p), 12)) for p in sf.plan.positions[2:6]]
    assert tumble == [FACES[f] for f in ("+y", "+z", "-y", "-z")]
    assert sf.plan.positions[2].name == "S01"  # 28 statics: two digits; numbered in document order


def test_directions_need_default_kinematics(tmp_path: Path) -> None:
    old = '<rotation axis="x" angle="I"/>'
    with pytest.raises(StrapcalError, match="directions need the default kinematics"):
        load_service_file(str(_variant(tmp_path, old, old.replace("/>", ' sign="-"/>'))))


# ---------------------------------------------------------------- stand program


def test_stand_program_csv_adds_up(bdus_d: ServiceFile) -> None:
    steps = stand_program(bdus_d)
    assert len(steps) == 128 and steps[0].start_s == 5.0
    buf = io.StringIO()
    write_program_csv(bdus_d, buf)
    lines = buf.getvalue().splitlines()
    rows = list(csv.DictReader(lines[:-1]))
    assert len(rows) == 128 and rows[24]["rate_dps"] == "5"
    dwell = sum(float(r["dwell_s"]) + float(r["settle_s"]) for r in rows)
    assert lines[-1] == f"# total_time_s,{total_time(bdus_d):.10g}"
    assert dwell == pytest.approx(total_time(bdus_d)) and dwell == pytest.approx(2814.0 + 128 * 5)


def test_stand_program_xml_is_deterministic(bib: ServiceFile) -> None:
    a, b = io.StringIO(), io.StringIO()
    write_program_xml(bib, a)
    write_program_xml(bib, b)
    assert a.getvalue() == b.getvalue()
    root = etree.fromstring(a.getvalue().encode())
    steps = root.findall("{urn:strapcal:stand-program:1}step")
    assert len(steps) == 210 and root.get("total-time-s") == f"{total_time(bib):.10g}"
    assert steps[146].get("rate-dps") == "30" and steps[146].get("dwell-s") == "12"
