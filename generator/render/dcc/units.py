"""D-SI 2.2.1 unit strings of the results file's SI units.

A reading unit (LSB count or tick ratio) is a dimensionless count, so a scale
"rad/s per reading unit" is rad/s in SI; the quantity's name says per what.
"""

from __future__ import annotations

from strapcal.errors import StrapcalError

D_SI: dict[str, str] = {
    "m/s^2": r"\metre\second\tothe{-2}",
    "rad/s": r"\radian\second\tothe{-1}",
    "rad": r"\radian",
    "1": r"\one",
    "": r"\one",
    "relative": r"\one",
    # rad·s⁻¹ / (m·s⁻²) = rad·s·m⁻¹
    "rad/s/(m/s^2)": r"\radian\second\metre\tothe{-1}",
    # m·s⁻² / (rad·s⁻¹) = m·s⁻¹·rad⁻¹
    "(m/s^2)/(rad/s)": r"\metre\second\tothe{-1}\radian\tothe{-1}",
    "m/s^2/(rad/s)": r"\metre\second\tothe{-1}\radian\tothe{-1}",
    "rad/s per reading unit": r"\radian\second\tothe{-1}",
    "m/s^2 per reading unit": r"\metre\second\tothe{-2}",
    "K": r"\kelvin",
    "s": r"\second",
}


def d_si_unit(unit: str, where: str) -> str:
    """The D-SI unit of a results-file SI unit, or StrapcalError naming the field."""
    try:
        return D_SI[unit]
    except KeyError:
        raise StrapcalError(where, "", f"no D-SI unit for {unit!r}") from None
