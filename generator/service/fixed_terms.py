"""Fixed terms of a channel model: K-row coefficients held at a given value.

A `<fix term= value= unit=/>` child of `<channel-model>` gives one coefficient of the
channel's K row instead of fitting it. The value is the K-row coefficient itself, in
the K row's own unit: reading units per unit of the feature (the results file states K
in reading units per SI unit of each feature). `unit` is written "reading/U":

* "reading" alone for the constant term 1;
* for a term of degree 1, U is any unit of the input's quantity the service file
  already converts (acceleration: m/s^2, g, mg, ug; angular rate: rad/s, deg/s, deg/h;
  temperature: K, degC as an interval), e.g. "reading/g";
* for a higher-degree term, U is the feature's SI unit, per factor or with the
  factors of one quantity collected: "reading/(rad/s)^2*(rad/s)" and
  "reading/(rad/s)^3" for w_x^2*w_y alike, "reading/(m/s^2)*(rad/s)" for a_x*w_y (no
  conversion is guessed for products).

Every other unit is refused.
"""

from __future__ import annotations

from strapcal.service import units
from strapcal.service.features import INPUTS, Feature, parse_feature

_INPUT_KIND = {"a": "acceleration", "w": "angular-rate", "T": "temperature-interval"}
_INPUT_SI = {"a": "m/s^2", "w": "rad/s", "T": "K"}
READING = "reading"


def _factor_unit(k: int) -> str:
    return _INPUT_SI[INPUTS[k][0]]


def _per(factors: list[tuple[str, int]]) -> str:
    """ "reading/(u1)^e1*(u2)…" for (unit, power) factors; "reading" for none."""
    parts = [f"({u})" + (f"^{e}" if e > 1 else "") for u, e in factors]
    return READING if not parts else f"{READING}/" + "*".join(parts)


def si_unit(feature: Feature) -> str:
    """The K-row coefficient's SI unit for `feature`: "reading", "reading/(m/s^2)",
    "reading/(rad/s)^3", "reading/(m/s^2)*(rad/s)" (reading units per SI feature unit)."""
    return _per([(_factor_unit(k), e) for k, e in enumerate(feature.exponents) if e])


def collected_unit(feature: Feature) -> str:
    """`si_unit` with the factors of one quantity collected: "reading/(rad/s)^3" for
    w_x^2*w_y, "reading/(m/s^2)*(rad/s)" for a_x*w_y (the same unit, spelt as a
    datasheet spells it)."""
    powers: dict[str, int] = {}
    for k, e in enumerate(feature.exponents):
        if e:
            powers[_factor_unit(k)] = powers.get(_factor_unit(k), 0) + e
    return _per(list(powers.items()))


def _bare(text: str) -> str:
    """'(m/s^2)' → 'm/s^2' (one pair of enclosing parentheses removed)."""
    return text[1:-1] if text.startswith("(") and text.endswith(")") else text


def coefficient_si(term: str, value: float, unit: str) -> float:
    """The fixed coefficient of `term` given as `value` in `unit` ("reading/U", module
    doc), in reading units per SI unit of the feature; ValueError naming what is wrong."""
    feature = parse_feature(term)
    si = si_unit(feature)
    unit = unit.strip()
    if unit in (si, collected_unit(feature)):
        return float(value)
    if feature.degree == 0:
        raise ValueError(f"term 1 takes unit {READING!r} (reading units), not {unit!r}")
    if not unit.startswith(f"{READING}/"):
        raise ValueError(
            f"unit {unit!r} of term {term}: the value is a K-row coefficient, give its "
            f"unit as reading/U (e.g. {si!r})"
        )
    if feature.degree > 1:
        spelt = " or ".join(dict.fromkeys(repr(u) for u in (collected_unit(feature), si)))
        raise ValueError(f"unit {unit!r} of term {term}: a product term takes its SI unit {spelt}")
    per = _bare(unit[len(READING) + 1 :])
    k = feature.exponents.index(1)
    kind = _INPUT_KIND[INPUTS[k][0]]
    try:
        f = units.factor(per, kind)
    except units.UnitError as exc:
        raise ValueError(f"unit {unit!r} of term {term}: {exc}") from None
    # value reading units per `per`; one `per` is f SI units, so per SI unit: value / f
    return float(value) / f
