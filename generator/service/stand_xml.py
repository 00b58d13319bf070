"""XML to `Stand`: site, g, Earth rate, lever arm, kinematics and stand accuracy, in SI."""

from __future__ import annotations

import math
from typing import Literal

from lxml import etree
from strapcal.errors import StrapcalError
from strapcal.service import DEFAULT_SEQUENCE, AxisRotation, Stand, StandAccuracy
from strapcal.service.xmlsafe import (
    child,
    children,
    opt_quantity,
    quantity,
    quantity_list,
    req_quantity,
    where,
)


def stand_from_xml(elem: etree._Element, path: str) -> Stand:
    """The `Stand` of a validated <stand> element; angles rad, g m/s^2, rates rad/s."""
    earth_rate = req_quantity(elem, "earth-rate", "angular-rate", path)
    lat_elem = child(elem, "latitude")
    if lat_elem is None:
        if earth_rate != 0.0:
            raise StrapcalError(
                path,
                where(child(elem, "earth-rate")),
                f"earth-rate is {earth_rate:g} rad/s but the stand has no <latitude>: "
                "give the site latitude, or earth-rate 0 to leave the Earth rate out",
            )
        latitude = 0.0  # unused: Ω_E = 0 makes R_G0 = 0 whatever φ is (eq. 2)
    else:
        latitude = quantity(lat_elem, "angle", path)
    if abs(latitude) > math.pi / 2 * (1 + 1e-12):
        raise StrapcalError(path, where(lat_elem), "latitude must lie within +-90 deg")
    g = req_quantity(elem, "g", "acceleration", path)
    if g <= 0.0:
        raise StrapcalError(path, where(child(elem, "g")), "g must be positive")
    arm = child(elem, "lever-arm")
    lever = (0.0, 0.0, 0.0) if arm is None else quantity_list(arm, "length", path)
    if len(lever) != 3:
        raise StrapcalError(path, where(arm), "lever-arm needs exactly three lengths x y z")
    kin = child(elem, "kinematics")
    return Stand(
        elem.get("name", ""),
        latitude,
        g,
        earth_rate,
        lever,
        *_kinematics(kin, path),
        accuracy=_accuracy(child(elem, "accuracy"), path),
        time_base_accuracy=_time_base(child(elem, "time-base-accuracy"), path),
    )


# Beyond this the rate is not "off by a small relative error" (the linearised σ): a
# time base 5 % off is a wrong sample rate, to be stated as such.
TIME_BASE_MAX = 0.05


def _time_base(elem: etree._Element | None, path: str) -> float:
    """The relative 1σ of <time-base-accuracy> (0 where absent); StrapcalError with the
    line for a negative value or one of 5 % or more."""
    if elem is None:
        return 0.0
    value = quantity(elem, "ratio", path)
    if not 0.0 <= value < TIME_BASE_MAX:
        raise StrapcalError(
            path,
            where(elem),
            f"time-base-accuracy is {value:g}: a relative 1σ at least 0 and below "
            f"{TIME_BASE_MAX:g} (a clock further off is a wrong sample rate: state the rate "
            "it runs at)",
        )
    return value


def _kinematics(
    kin: etree._Element | None, path: str
) -> tuple[tuple[AxisRotation, ...], Literal["gravity", "specific-force"]]:
    if kin is None:
        return DEFAULT_SEQUENCE, "gravity"
    seq = tuple(
        AxisRotation(
            "xyz".index(r.get("axis", "x")) + 1,
            r.get("angle", "I"),
            -1 if r.get("sign", "+") == "-" else 1,
        )
        for r in children(kin, "rotation")
    )
    if sorted(r.angle for r in seq) != ["I", "M", "O"]:
        raise StrapcalError(path, where(kin), "kinematics must use each table angle I, M, O once")
    return seq, kin.get("gravity-convention", "gravity")


def _accuracy(elem: etree._Element | None, path: str) -> StandAccuracy:
    if elem is None:
        return StandAccuracy()
    kinds = {
        "g": "acceleration",
        "earth-rate": "angular-rate",
        "rate": "ratio",
        "latitude": "angle",
        "psi-i": "angle",
        "psi-m": "angle",
        "psi-o": "angle",
        "chi": "ratio",
    }
    values = {
        name.replace("-", "_"): opt_quantity(elem, name, kind, path, 0.0) or 0.0
        for name, kind in kinds.items()
    }
    for name, value in values.items():
        if value < 0.0:
            raise StrapcalError(path, where(elem), f"accuracy {name} must not be negative")
    return StandAccuracy(**values)
