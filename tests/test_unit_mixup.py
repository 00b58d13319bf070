"""A channel logged in the wrong unit (or sign) in one position (`strapcal.fit.unit_mixup`):
the refusal names the mix-up, whichever check meets it first (the stuck-reading check
for rad/s logged as deg/s on integer counts, plausibility for the rest), while a stuck
channel and swapped files keep their own causes."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from conftest import EXAMPLES
from planted_edit import RunFiles
from strapcal.errors import StrapcalError
from strapcal.fit.channels import specs_from_service
from strapcal.fit.collect import collect
from strapcal.fit.plausibility import check_plausible
from strapcal.fit.unit_mixup import STANDARD_GRAVITY, unit_factor
from strapcal.readers import read_data
from strapcal.service.loader import load_service_file

DEG = 180.0 / math.pi


def _scaled(example: str, position: str, channel: str, factor: float, tmp: Path):
    """The example's data with one channel's readings × `factor` in one position."""
    sf = load_service_file(str(EXAMPLES / example / "service.xml"))
    run = RunFiles.read(sf, EXAMPLES / example / "data")
    i = run.column(channel)
    recs = run.records(position)
    edit = lambda r: run.put(r, {i: factor * run.get(r, i, reading=True)}, reading=True)  # noqa: E731
    run.set_records(position, [edit(r) if run.is_data(r) else r for r in recs])
    run.write(tmp / "data")
    return sf, tmp / "data"


def _refusal(sf, data: Path) -> StrapcalError:
    """The first refusal of the checks before the fit: collect, then plausibility."""
    with pytest.raises(StrapcalError) as err:
        got = collect(sf, read_data(sf, data), specs_from_service(sf), quiet=True)
        sources = {q.position: q.source for q in got.quality}
        check_plausible(sf, got.means, got.mean_inputs, sources)
    return err.value


@pytest.mark.parametrize(
    ("factor", "ratio", "cause"),
    [
        (1 / DEG, "1/57.3×", "rad/s logged for deg/s?"),  # counts barely move: a long run
        (DEG, "57.3×", "deg/s logged for rad/s?"),
        (-1.0, "−1×", "its sign flipped"),
    ],
)
def test_a_gyro_in_the_wrong_unit_in_one_turn_is_named(
    factor: float, ratio: str, cause: str, tmp_path: Path
) -> None:
    sf, data = _scaled("bdus-v", "D063", "G1", factor, tmp_path)
    err = _refusal(sf, data)
    text = str(err)
    assert err.file == "pos087.bin" and "position D063" in text, text
    assert f"G1 in D063 reads {ratio} what the plan expects" in text, text
    assert cause in text and "its other 77 positions with a clear input read as planned" in text
    assert "stuck, frozen or clipped" not in text and "along" not in text, text


@pytest.mark.parametrize(
    ("factor", "ratio", "cause"),
    [
        (1 / STANDARD_GRAVITY, "1/9.81×", "g logged for m/s^2?"),
        (STANDARD_GRAVITY, "9.81×", "m/s^2 logged for g?"),
    ],
)
def test_an_accelerometer_in_the_wrong_unit_in_one_static_is_named(
    factor: float, ratio: str, cause: str, tmp_path: Path
) -> None:
    sf, data = _scaled("bib", "S090", "A1", factor, tmp_path)
    err = _refusal(sf, data)
    text = str(err)
    assert err.file == "bib_090.csv" and f"A1 in S090 reads {ratio} what the plan" in text, text
    assert cause in text and "gravity along" not in text, text


def test_a_channel_stuck_in_a_static_keeps_its_cause(tmp_path: Path) -> None:
    # At rest a gyro's expected level (the Earth rate) is inside the allowance: no scale
    # can be told from it, so the run is a stuck channel's.
    sf, data = _scaled("bdus-v", "S09", "G1", 0.0, tmp_path)
    text = str(_refusal(sf, data))
    assert "channel G1 repeats one reading" in text and "stuck, frozen or clipped" in text, text


def test_the_rule_needs_a_clear_level_and_one_factor() -> None:
    f = DEG
    # 1 rad/s expected, scale 1e-3 rad/s per count: the reading 1000 counts is right,
    # 57296 is deg/s, 17.45 rad/s for deg/s.
    args = dict(mu=0.0, beta=1e-3, expected=1.0, limit=0.12)
    assert unit_factor("gyro", "G1", 1000.0, **args) is None  # fits as logged
    m = unit_factor("gyro", "G1", 1000.0 * f, **args)
    assert m is not None and m.factor == f and m.meant == pytest.approx(1000.0)
    m = unit_factor("gyro", "G1", 1000.0 / f, **args)
    assert m is not None and m.ratio == "1/57.3×"
    assert unit_factor("gyro", "G1", 3000.0, **args) is None  # 3× is no unit
    # A near-zero input cannot tell a scale: a reading off it is left to the other causes.
    assert unit_factor("gyro", "G1", 50.0, mu=0.0, beta=1e-3, expected=0.01, limit=0.02) is None
    # Accelerometers have their own factors.
    assert unit_factor("accelerometer", "A1", 1000.0 * f, **args) is None
    m = unit_factor("accelerometer", "A1", 1000.0 / STANDARD_GRAVITY, **args)
    assert m is not None and m.cause == "g logged for m/s^2?"


def test_a_twin_positions_file_names_both_causes(tmp_path: Path) -> None:
    """bdus-v's D001 and D002 (±20 deg/s, same angles) exchanged: every gyro reads −1×,
    which a flipped sign and the twin's file explain alike: the message says both."""
    sf = load_service_file(str(EXAMPLES / "bdus-v" / "service.xml"))
    run = RunFiles.read(sf, EXAMPLES / "bdus-v" / "data")
    a, b = run.records("D001"), run.records("D002")
    run.set_records("D001", b)
    run.set_records("D002", a)
    run.write(tmp_path / "data")
    text = str(_refusal(sf, tmp_path / "data"))
    # D009 (the opposite face at the opposite rate) has D002's body rate: both are named
    assert "D001's data look like D002's or D009's (a swapped or mislabelled file?), or G1" in text
    assert "reads −1× what the plan expects" in text, text
