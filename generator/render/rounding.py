"""Rounding a result to its uncertainty (GUM 7.2.6, JCGM 100:2008).

U is rounded to two significant digits and the value to the same decimal place,
half away from zero in decimal (not binary) arithmetic. Both are printed with one
common power of ten when the larger of |value| and U is below 10⁻³ or from 10⁴ up,
so "value ± U" reads at a glance.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from decimal import ROUND_HALF_UP, Decimal, localcontext

_MINUS = "\u2212"
# A double holds 17 significant digits: a U below the value's last one (an angle the
# frame fixes exactly, σ ~1e-28 rad beside π) is rounded at that digit, not below it.
_DOUBLE_DIGITS = 17


@dataclass(frozen=True)
class Place:
    """Where a value and its U are rounded: the mantissa's decimals and the power of ten."""

    decimals: int
    exponent: int


def rounding_place(U: float, value: float = 0.0) -> Place | None:
    """The place of the second significant digit of `U`; None for U ≤ 0 or not finite.

    The power of ten is the larger magnitude's of |value| and U when that lies
    outside [10⁻³, 10⁴), else none (plain decimals).
    """
    if not math.isfinite(U) or U <= 0:
        return None
    lead = math.floor(math.log10(U))
    q = Decimal(repr(U)).quantize(Decimal(1).scaleb(lead - 1), ROUND_HALF_UP)
    if q >= Decimal(1).scaleb(lead + 1):  # 9.96 → 10: one more digit in front
        lead += 1
    mag = max(abs(value), U) if math.isfinite(value) else U
    exponent = 0 if 1e-3 <= mag < 1e4 else math.floor(math.log10(mag))
    last = math.floor(math.log10(mag)) - (_DOUBLE_DIGITS - 1)  # the double's last digit
    return Place(exponent - max(lead - 1, last), exponent)  # decimals < 0: tens, hundreds


def rounded_text(x: float, place: Place) -> str:
    """`x` rounded at `place`: the mantissa (U+2212 minus), then "·10^e" as "e" after "·10"."""
    m = Decimal(repr(float(x))).scaleb(-place.exponent)
    with localcontext(prec=80):  # the digits a place can ask for (Decimal's default: 28)
        q = m.quantize(Decimal(1).scaleb(-place.decimals), ROUND_HALF_UP)
    if q == 0:
        q = abs(q)  # no "−0.0"
    text = f"{q:f}".replace("-", _MINUS)
    return text if place.exponent == 0 else f"{text}·10^{place.exponent}"


def round_to_uncertainty(value: float, U: float) -> tuple[str, str] | None:
    """(value, U) as text rounded per GUM 7.2.6, e.g. (-1.53994e-10, 2.652e-10) →
    ("−1.5·10^-10", "2.7·10^-10"); None when U is not a positive number."""
    place = rounding_place(U, value)
    if place is None:
        return None
    return rounded_text(value, place), rounded_text(U, place)
