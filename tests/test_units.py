"""Unit conversion to SI: factors, affine temperature, refusals."""

from __future__ import annotations

import math

import pytest
from strapcal.service.units import SI_UNIT, UNITS, UnitError, kind_of, to_si


@pytest.mark.parametrize(
    "value, unit, kind, expected",
    [
        (180.0, "deg", "angle", math.pi),
        (3600.0, "arcsec", "angle", math.pi / 180.0),
        (60.0, "arcmin", "angle", math.pi / 180.0),
        (1.0, "mrad", "angle", 1e-3),
        (1.0, "urad", "angle", 1e-6),
        (1.0, "deg/s", "angular-rate", math.pi / 180.0),
        (15.041, "deg/h", "angular-rate", 15.041 * math.pi / 180.0 / 3600.0),
        (1.0, "g", "acceleration", 9.80665),
        (1.0, "mg", "acceleration", 9.80665e-3),
        (1.0, "ug", "acceleration", 9.80665e-6),
        (1.5, "min", "time", 90.0),
        (2.0, "h", "time", 7200.0),
        (250.0, "ms", "time", 0.25),
        (1.2, "kHz", "frequency", 1200.0),
        (25.0, "mm", "length", 0.025),
        (20.0, "degC", "temperature", 293.15),
        (20.0, "degC", "temperature-interval", 20.0),
        (300.0, "K", "temperature", 300.0),
        (250.0, "ppm", "ratio", 2.5e-4),
        (1.0, "ug/sqrt(Hz)", "acceleration-noise-density", 9.80665e-6),
        (1.0, "deg/h/sqrt(Hz)", "rate-noise-density", math.pi / 180.0 / 3600.0),
        # 1 deg/sqrt(h) of angle random walk is 60 deg/h/sqrt(Hz)
        (1.0, "deg/sqrt(h)", "rate-noise-density", 60.0 * math.pi / 180.0 / 3600.0),
        (1.0, "deg/h/g", "g-sensitivity", math.pi / 180.0 / 3600.0 / 9.80665),
    ],
)
def test_to_si(value: float, unit: str, kind: str, expected: float) -> None:
    assert to_si(value, unit, kind) == pytest.approx(expected, rel=1e-12)


def test_every_kind_has_its_si_unit_with_factor_one() -> None:
    for kind, table in UNITS.items():
        assert table[SI_UNIT[kind]] == 1.0, kind


def test_unknown_unit_is_refused() -> None:
    with pytest.raises(UnitError, match="unknown unit 'furlong'"):
        to_si(1.0, "furlong", "length")


def test_wrong_kind_is_refused_and_named() -> None:
    with pytest.raises(UnitError, match="is a unit of acceleration, but a unit of angle"):
        to_si(1.0, "m/s^2", "angle")


def test_unknown_kind_is_refused() -> None:
    with pytest.raises(UnitError, match="unknown quantity kind"):
        to_si(1.0, "m", "mass")


def test_kind_of() -> None:
    assert kind_of("deg") == ["angle"]
    assert kind_of("nope") == []
