"""Units of the service file and their conversion to SI.

Every quantity in a service file names its unit; the loader converts it to SI
exactly once with `to_si`. A unit belongs to one quantity kind: an angle given in
m/s^2 is refused rather than silently reinterpreted.
"""

from __future__ import annotations

import math

STANDARD_GRAVITY = 9.80665  # m/s^2, the "g" of unit conversions (not the site's g)
ZERO_CELSIUS = 273.15  # K

_DEG = math.pi / 180.0
_HOUR = 3600.0

# kind -> unit -> factor to SI. Absolute temperature is affine and handled apart.
UNITS: dict[str, dict[str, float]] = {
    "angle": {
        "rad": 1.0,
        "mrad": 1e-3,
        "urad": 1e-6,
        "deg": _DEG,
        "arcmin": _DEG / 60.0,
        "arcsec": _DEG / 3600.0,
    },
    "angular-rate": {
        "rad/s": 1.0,
        "deg/s": _DEG,
        "deg/h": _DEG / _HOUR,
    },
    "acceleration": {
        "m/s^2": 1.0,
        "g": STANDARD_GRAVITY,
        "mg": 1e-3 * STANDARD_GRAVITY,
        "ug": 1e-6 * STANDARD_GRAVITY,
    },
    "time": {"s": 1.0, "ms": 1e-3, "min": 60.0, "h": _HOUR},
    "frequency": {"Hz": 1.0, "kHz": 1e3},
    "length": {"m": 1.0, "mm": 1e-3},
    "temperature": {"K": 1.0, "degC": 1.0},  # degC: + 273.15, see to_si
    "temperature-interval": {"K": 1.0, "degC": 1.0},
    "ratio": {"1": 1.0, "ppm": 1e-6},
    # white noise densities: SI of the quantity per sqrt(Hz)
    "acceleration-noise-density": {
        "m/s^2/sqrt(Hz)": 1.0,
        "ug/sqrt(Hz)": 1e-6 * STANDARD_GRAVITY,
    },
    "rate-noise-density": {
        "rad/s/sqrt(Hz)": 1.0,
        "deg/h/sqrt(Hz)": _DEG / _HOUR,
        # angle random walk: sigma_theta = N*sqrt(t); 1 deg/sqrt(h) = deg/sqrt(3600 s)
        "deg/sqrt(h)": _DEG / math.sqrt(_HOUR),
    },
    # gyro g-sensitivity (tau, rho, epsilon): rate per acceleration, SI rad*s/m
    "g-sensitivity": {
        "rad/s/(m/s^2)": 1.0,
        "deg/h/g": _DEG / _HOUR / STANDARD_GRAVITY,
        "deg/s/g": _DEG / STANDARD_GRAVITY,
    },
    "temperature-sensitivity": {"1/K": 1.0, "ppm/K": 1e-6},
    # accelerometer sensitivity to body rate (truth files): acceleration per rate
    "rate-sensitivity": {"m/s^2/(rad/s)": 1.0, "mg/(deg/s)": 1e-3 * STANDARD_GRAVITY / _DEG},
    # random walks of a bias: quantity per sqrt(time)
    "acceleration-random-walk": {
        "m/s^2/sqrt(s)": 1.0,
        "m/s^2/sqrt(h)": 1.0 / 60.0,
        "ug/sqrt(h)": 1e-6 * STANDARD_GRAVITY / 60.0,
    },
    "rate-random-walk": {"rad/s/sqrt(s)": 1.0, "deg/h/sqrt(h)": _DEG / _HOUR / 60.0},
    "temperature-random-walk": {"K/sqrt(s)": 1.0},
    "temperature-noise-density": {"K/sqrt(Hz)": 1.0},
}

SI_UNIT: dict[str, str] = {
    "angle": "rad",
    "angular-rate": "rad/s",
    "acceleration": "m/s^2",
    "time": "s",
    "frequency": "Hz",
    "length": "m",
    "temperature": "K",
    "temperature-interval": "K",
    "ratio": "1",
    "acceleration-noise-density": "m/s^2/sqrt(Hz)",
    "rate-noise-density": "rad/s/sqrt(Hz)",
    "g-sensitivity": "rad/s/(m/s^2)",
    "temperature-sensitivity": "1/K",
    "rate-sensitivity": "m/s^2/(rad/s)",
    "acceleration-random-walk": "m/s^2/sqrt(s)",
    "rate-random-walk": "rad/s/sqrt(s)",
    "temperature-random-walk": "K/sqrt(s)",
    "temperature-noise-density": "K/sqrt(Hz)",
}


class UnitError(ValueError):
    """An unknown unit, or a unit of another quantity kind than the one expected."""


def kind_of(unit: str) -> list[str]:
    """The quantity kinds `unit` belongs to (empty if the unit is unknown)."""
    return [kind for kind, table in UNITS.items() if unit in table]


def factor(unit: str, kind: str) -> float:
    """The factor taking a value in `unit` to the SI unit of `kind` (dimensionless).

    Raises UnitError for an unknown unit or kind, or a unit of another kind.
    """
    if kind not in UNITS:
        raise UnitError(f"unknown quantity kind {kind!r}")
    table = UNITS[kind]
    if unit in table:
        return table[unit]
    kinds = kind_of(unit)
    if not kinds:
        raise UnitError(f"unknown unit {unit!r} (expected a unit of {kind}: {', '.join(table)})")
    raise UnitError(
        f"unit {unit!r} is a unit of {' / '.join(kinds)}, but a unit of {kind} is "
        f"expected ({', '.join(table)})"
    )


def to_si(value: float, unit: str, quantity_kind: str) -> float:
    """`value` in `unit` converted to the SI unit of `quantity_kind` (SI_UNIT).

    Absolute temperatures in degC get + 273.15 K; every other conversion is a
    factor. Raises UnitError on an unknown unit or a unit of the wrong kind.
    """
    f = factor(unit, quantity_kind)
    if quantity_kind == "temperature" and unit == "degC":
        return value + ZERO_CELSIUS
    return value * f
