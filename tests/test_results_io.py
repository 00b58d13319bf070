"""Results file: dataclasses -> XML -> dataclasses, bit-exact and deterministic."""

from __future__ import annotations

import dataclasses
import hashlib
import math
import os
import struct
from pathlib import Path

import numpy as np
import pytest
from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.model.apply.spec import ApplyModel, ApplyRow, MaskTable
from strapcal.readers.samples import Quality
from strapcal.results import (
    CHANNEL_PARAMETERS,
    FORMAT_VERSION,
    STAND_PARAMETERS,
    Approver,
    Budget,
    BudgetEntry,
    Canonical,
    CanonicalChannel,
    CanonicalCheck,
    CanonicalParameter,
    CanonicalUsage,
    ChannelFit,
    ChannelVerdict,
    DegreeScore,
    DeviceInfo,
    FileHash,
    Header,
    Noise,
    NoiseChannel,
    NormalisedError,
    ParameterErrors,
    PhysicalParameter,
    PlanPosition,
    PositionQuality,
    PositionResidual,
    ProtocolInfo,
    Results,
    StandInfo,
    StandRequirement,
    Verdict,
)
from strapcal.results import write as results_write
from strapcal.results.read import load_results, results_from_bytes
from strapcal.results.write import results_to_bytes, write_results
from strapcal.service import DEFAULT_SEQUENCE, AxisRotation, StandAccuracy

# Floats that a decimal format with fewer than 17 digits, or str(), would break.
AWKWARD = (
    0.1,
    1 / 3,
    -0.0,
    5e-324,
    2.2250738585072014e-308,
    1.7976931348623157e308,
    math.inf,
    -math.inf,
    123456789.12345679,
    -7.25e-17,
)
SHA = "0123456789abcdef" * 4


def _floats(rng: np.random.Generator, n: int) -> tuple[float, ...]:
    return tuple(float(x) for x in rng.standard_normal(n) * 10.0 ** rng.integers(-12, 12, n))


def _header() -> Header:
    plan = (
        PlanPosition(1, "S1", "static", 0.0, math.pi, -math.pi / 2, 0.0, 0.0, 60.0),
        PlanPosition(2, "D1", "dynamic", 0.1, 0.2, 0.3, 0.17453292519943295, 0.0, 120.0, 298.15),
        PlanPosition(3, "R1", "rotation", 0.0, 0.0, 0.0, 0.0, -2 * math.pi, 30.0),
    )
    stand = StandInfo(
        name="УПГ-56 «стенд»",
        latitude=0.9599310885968813,
        g=9.8154,
        earth_rate=7.292115e-5,
        lever_arm=(0.01, -0.0, 1e-3),
        accuracy=StandAccuracy(1e-5, 1e-9, 1e-4, 1e-6, 4.8e-6, 4.8e-6, 4.8e-6, 1e-5),
        sequence=DEFAULT_SEQUENCE + (AxisRotation(3, "M", -1),),
        gravity_convention="specific-force",
        dynamic_kinematics="full-turn-average",
    )
    return Header(
        format_version=FORMAT_VERSION,
        tool_version="0.1.0",
        created_from="SOURCE_DATE_EPOCH=0",
        service_file=FileHash("examples/unit.xml", SHA),
        model_hash="m" * 16,
        raw_files=(FileHash("pos_001.bin", SHA), FileHash("dir with space/pos_002.bin", SHA)),
        device=DeviceInfo("bins1", "БИНС", "M-1", "SN 0042", 'line one\nline two\t& <tab> "q"'),
        stand=stand,
        plan=plan,
        protocol=ProtocolInfo("ru", "Иванов И.И.", "ОКБ", (Approver("QA", "Петров"),)),
        test_date="2025-03-14",
    )


def _fit(rng: np.random.Generator, channel: str) -> ChannelFit:
    features = ("1", "a_x", "a_y", "a_z", "w_x", "w_y", "w_z", "w_x^2*w_y")
    n = len(features)
    cov = rng.standard_normal((n, n))
    params = (
        PhysicalParameter("mu", 1e-3, 2e-6, "m/s^2", 0.0, 5e-3, True),
        PhysicalParameter("beta", 1.0001, 3e-6, "1", 1.0, 1e-4, False),
        PhysicalParameter("cross_w_1", AWKWARD[1], AWKWARD[3], "s", 0.0),
    )
    return ChannelFit(
        channel=channel,
        kind="gyro",
        reading="tick-ratio",
        nominal_scale=AWKWARD[0],
        nominal_alpha_x=math.pi / 2,
        nominal_alpha_z=-0.0,
        degree=3,
        degree_selection="cross-validation",
        features=features,
        coefficients=_floats(rng, n),
        covariance=tuple(tuple(float(x) for x in row) for row in cov @ cov.T),
        residual_sigma=AWKWARD[8],
        noise_sigma=AWKWARD[9],
        condition_number=math.inf,
        rank=n,
        n_samples=2_000_000_000_000,
        dof=-1,
        degree_table=(DegreeScore(1, 7, 0.5, 0.6, True), DegreeScore(3, 84, 0.1, None, False)),
        residuals=(
            PositionResidual("S1", 6000, 1e-3, 0.2, False),
            PositionResidual("D1", 0, 0.0, 0.0, True),
        ),
        flagged_positions=("D1", " padded "),
        parameters=params,
    )


def _apply_model(rng: np.random.Generator) -> ApplyModel:
    rows = (ApplyRow("g1", ("1", "w_x"), _floats(rng, 2)), ApplyRow("g2", (), ()))
    masks = (MaskTable(3, tuple(_floats(rng, 2) for _ in range(3))), MaskTable(2**70, ()))
    return ApplyModel(("g1", "g2"), ("w_x",), ("a_x", "a_y"), rows, masks, 3, True)


def _canonical(rng: np.random.Generator) -> Canonical:
    par = CanonicalParameter("beta", 1.0, 1e-6, 2e-6, 2.23606797749979e-06, "1", _floats(rng, 8))
    return Canonical(
        channels=(CanonicalChannel("g1", _floats(rng, 7), (par,)),),
        usage=(
            CanonicalUsage("gyro", 58, 217, ("D1", "D2")),
            CanonicalUsage("accelerometer", 0, 0, ()),
        ),
        checks=(CanonicalCheck("square-law", "a1", -1e-9, "m/s^2"),),
        table=(NormalisedError("g1", "beta", 1.0), NormalisedError("g1", "mu", 0.25)),
    )


def _budget(rng: np.random.Generator) -> Budget:
    entries = tuple(
        BudgetEntry(
            p,
            "g1",
            0.1,
            _floats(rng, len(STAND_PARAMETERS)),
            0.2,
            _floats(rng, len(CHANNEL_PARAMETERS)),
            0.3,
            0.374,
        )
        for p in ("S1", "D1")
    )
    errors = (
        ParameterErrors("g1", "beta", "1", 1e-6, 2e-6, 3e-6, 4e-6, 1.1e-6),
        ParameterErrors("g1", "mu", "rad/s", 1e-9, 2e-9, 3e-9),
    )
    req = (StandRequirement("psi_m", 1e-5, 4.8e-6, "g1", "alpha_z"),)
    return Budget(entries, errors, req, monte_carlo_runs=500, monte_carlo_seed=20250314)


def full_results() -> Results:
    """Every section filled with synthetic values (seeded)."""
    rng = np.random.default_rng(20250314)
    quality = (
        PositionQuality.from_quality(Quality("S1", "pos_001.bin", 6000, 1, 2, 3, 4, 5, 6, 7, 5990)),
        PositionQuality("D1", "", 0, 0, 0, 0, 0, 0, 0, 0, 0),
    )
    noise = Noise(
        (NoiseChannel("g1", (0.01, 0.1, 1.0, 50.0), _floats(rng, 4), _floats(rng, 4), 50.0, 1e-7),)
    )
    verdict = Verdict(False, (ChannelVerdict("g1", True), ChannelVerdict("g2", False, ("beta",))))
    return Results(
        header=_header(),
        quality=quality,
        fits=(_fit(rng, "g1"), _fit(rng, "g2")),
        apply_model=_apply_model(rng),
        verdict=verdict,
        canonical=_canonical(rng),
        noise=noise,
        budget=_budget(rng),
        generated_code=(FileHash("bins1_apply.c", SHA), FileHash("bins1_apply.ads", SHA)),
    )


def minimal_results() -> Results:
    """Only the required sections."""
    r = full_results()
    return dataclasses.replace(r, canonical=None, noise=None, budget=None, generated_code=None)


def _bits(obj: object) -> list[object]:
    """Every float as its IEEE bit pattern (so -0.0 != 0.0), other leaves as is."""
    if dataclasses.is_dataclass(obj):
        return [_bits(getattr(obj, f.name)) for f in dataclasses.fields(obj)]
    if isinstance(obj, tuple):
        return [_bits(x) for x in obj]
    if isinstance(obj, float):
        return ["f", struct.pack("<d", obj)]
    return [type(obj).__name__, obj]


# ---------------------------------------------------------------- roundtrip
@pytest.mark.parametrize("make", [full_results, minimal_results])
def test_roundtrip_equal_and_bit_exact(tmp_path: Path, make) -> None:
    original = make()
    path = tmp_path / "results.xml"
    digest = write_results(original, path)
    assert digest == hashlib.sha256(path.read_bytes()).hexdigest()
    loaded = load_results(path)
    assert loaded == original
    assert _bits(loaded) == _bits(original)


def test_awkward_floats_survive(tmp_path: Path) -> None:
    r = full_results()
    fit = dataclasses.replace(r.fits[0], coefficients=AWKWARD)
    r = dataclasses.replace(r, fits=(fit,) + r.fits[1:])
    write_results(r, tmp_path / "r.xml")
    back = load_results(tmp_path / "r.xml").fits[0].coefficients
    assert [struct.pack("<d", x) for x in back] == [struct.pack("<d", x) for x in AWKWARD]


def test_numpy_scalars_are_written_as_plain_numbers(tmp_path: Path) -> None:
    r = full_results()
    fit = dataclasses.replace(
        r.fits[0],
        residual_sigma=np.float64(0.1),
        rank=np.int64(8),
        coefficients=tuple(np.float64(x) for x in r.fits[0].coefficients),
    )
    r = dataclasses.replace(r, fits=(fit,) + r.fits[1:])
    text = results_to_bytes(r).decode()
    assert "np.float64" not in text
    assert load_results_bytes(text.encode()).fits[0] == fit


def load_results_bytes(data: bytes) -> Results:
    return results_from_bytes(data, "mem.xml")


def test_writing_twice_gives_same_bytes(tmp_path: Path) -> None:
    a, b = tmp_path / "a.xml", tmp_path / "b.xml"
    assert write_results(full_results(), a) == write_results(full_results(), b)
    assert a.read_bytes() == b.read_bytes()


def test_xml_shape() -> None:
    root = etree.fromstring(results_to_bytes(full_results()))
    ns = {"r": results_write.NS}
    assert root.tag == f"{{{results_write.NS}}}results"
    fit = root.find("r:fits/r:channel-fit", ns)
    assert list(fit.attrib)[:3] == ["channel", "kind", "reading"]  # field order
    assert fit.get("condition-number") == "INF"
    assert root.find("r:header/r:stand/r:lever-arm", ns).text == "0.01 -0.0 0.001"
    assert root.find("r:header", ns).get("test-date") == "2025-03-14"
    assert (
        root.find("r:fits/r:channel-fit/r:parameters/r:physical-parameter[3]", ns).get("passed")
        is None
    )


def test_quality_fields_match_samples_quality() -> None:
    names = [f.name for f in dataclasses.fields(Quality)]
    assert [f.name for f in dataclasses.fields(PositionQuality)] == names


def test_helpers() -> None:
    r = full_results()
    assert r.channel("g2").channel == "g2"
    assert r.channel("g1").parameter("beta").passed is False
    assert r.position_quality("S1").samples_kept == 5990
    assert r.budget_entry("D1", "g1").position == "D1"
    with pytest.raises(KeyError):
        r.channel("nope")
    with pytest.raises(KeyError):
        minimal_results().budget_entry("S1", "g1")


# ---------------------------------------------------------------- writer refuses
def test_writer_refuses_wrong_length_vector(tmp_path: Path) -> None:
    r = full_results()
    entry = dataclasses.replace(r.budget.entries[0], stand=(1.0, 2.0))
    r = dataclasses.replace(r, budget=dataclasses.replace(r.budget, entries=(entry,)))
    with pytest.raises(StrapcalError, match="schema"):
        write_results(r, tmp_path / "r.xml")
    assert not list(tmp_path.iterdir())


def test_writer_refuses_wrong_type(tmp_path: Path) -> None:
    r = full_results()
    fit = dataclasses.replace(r.fits[0], rank="eight")
    with pytest.raises(StrapcalError, match="rank"):
        write_results(dataclasses.replace(r, fits=(fit,)), tmp_path / "r.xml")


def test_writer_refuses_non_xml_characters(tmp_path: Path) -> None:
    r = full_results()
    dev = dataclasses.replace(r.header.device, serial="bad\x00serial")
    r = dataclasses.replace(r, header=dataclasses.replace(r.header, device=dev))
    with pytest.raises(StrapcalError) as err:
        write_results(r, tmp_path / "r.xml")
    assert err.value.file == str(tmp_path / "r.xml")


# ---------------------------------------------------------------- reader refuses
@pytest.fixture
def good_bytes() -> bytes:
    return results_to_bytes(full_results())


def _line_of(data: bytes, needle: bytes) -> int:
    return data[: data.index(needle)].count(b"\n") + 1


def test_bad_xml_names_file_and_line(tmp_path: Path, good_bytes: bytes) -> None:
    bad = good_bytes.replace(b"<verdict ", b"<verdict <", 1)
    path = tmp_path / "bad.xml"
    path.write_bytes(bad)
    with pytest.raises(StrapcalError) as err:
        load_results(path)
    assert err.value.file == str(path)
    assert err.value.where == f"line {_line_of(bad, b'<verdict ')}"


def test_truncated_file(tmp_path: Path, good_bytes: bytes) -> None:
    path = tmp_path / "cut.xml"
    path.write_bytes(good_bytes[: len(good_bytes) // 2])
    with pytest.raises(StrapcalError) as err:
        load_results(path)
    assert err.value.file == str(path)
    assert err.value.where.startswith("line ")
    assert int(err.value.where.split()[1]) > 1


def test_schema_violation_names_line(tmp_path: Path, good_bytes: bytes) -> None:
    wrong = b'kind="gyroscope"'
    bad = good_bytes.replace(b'kind="gyro"', wrong, 1)
    path = tmp_path / "v.xml"
    path.write_bytes(bad)
    with pytest.raises(StrapcalError, match="schema") as err:
        load_results(path)
    assert err.value.where == f"line {_line_of(bad, wrong)}"


def test_missing_required_element(tmp_path: Path, good_bytes: bytes) -> None:
    root = etree.fromstring(good_bytes)
    root.remove(root.find(f"{{{results_write.NS}}}verdict"))
    path = tmp_path / "m.xml"
    path.write_bytes(etree.tostring(root))
    with pytest.raises(StrapcalError, match="schema"):
        load_results(path)


def test_non_double_value_is_refused(good_bytes: bytes) -> None:
    bad = good_bytes.replace(b'nominal-scale="0.1"', b'nominal-scale="0,1"', 1)
    with pytest.raises(StrapcalError, match="nominal-scale"):
        load_results_bytes(bad)


def test_doctype_refused(good_bytes: bytes) -> None:
    decl, rest = good_bytes.split(b"\n", 1)
    evil = decl + b'\n<!DOCTYPE r [<!ENTITY x SYSTEM "file:///etc/passwd">]>\n' + rest
    with pytest.raises(StrapcalError, match="DOCTYPE") as err:
        load_results_bytes(evil)
    assert err.value.where == "line 2"


def test_wrong_root(good_bytes: bytes) -> None:
    with pytest.raises(StrapcalError, match="root element"):
        load_results_bytes(b'<?xml version="1.0"?>\n<results/>')


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(StrapcalError, match="cannot read"):
        load_results(tmp_path / "none.xml")


# ---------------------------------------------------------------- atomic write
def test_failure_mid_write_keeps_old_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    path = tmp_path / "results.xml"
    write_results(minimal_results(), path)
    old = path.read_bytes()

    def boom(fd: int) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(results_write.os, "fsync", boom)
    with pytest.raises(StrapcalError, match="No space left"):
        write_results(full_results(), path)
    assert path.read_bytes() == old
    assert [p.name for p in tmp_path.iterdir()] == ["results.xml"]  # no temp left over


def test_failure_at_rename_keeps_old_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    path = tmp_path / "results.xml"
    write_results(minimal_results(), path)
    old = path.read_bytes()

    def interrupted(src: str, dst: str) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(results_write.os, "replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        write_results(full_results(), path)
    assert path.read_bytes() == old
    assert load_results(path) == minimal_results()
    assert len(list(tmp_path.iterdir())) == 1


def test_overwrite_keeps_mode(tmp_path: Path) -> None:
    path = tmp_path / "results.xml"
    write_results(minimal_results(), path)
    os.chmod(path, 0o640)
    write_results(full_results(), path)
    assert path.stat().st_mode & 0o777 == 0o640
    assert load_results(path) == full_results()


def test_lowercase_doctype_refused(good_bytes: bytes) -> None:
    evil = good_bytes.replace(b"<results", b"<!doctype results>\n<results", 1)
    with pytest.raises(StrapcalError, match="DOCTYPE"):
        load_results_bytes(evil)
